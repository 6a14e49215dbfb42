# tools/: the libraries behind the shadebook program, and the program itself.
add_subdirectory(io)
add_subdirectory(syntax)
add_subdirectory(browser)
add_subdirectory(preprocess)
add_subdirectory(validate)
add_subdirectory(export)
add_subdirectory(docs)
add_subdirectory(cli)
