# tests of tools/
add_subdirectory(validate)
