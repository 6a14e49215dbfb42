add_subdirectory(preprocess)
add_subdirectory(cli)
