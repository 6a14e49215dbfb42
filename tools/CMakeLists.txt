# tools/: the libraries behind the shadebook program, and the program itself.
add_subdirectory(io)
