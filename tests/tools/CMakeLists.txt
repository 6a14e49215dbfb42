# tests of tools/
add_subdirectory(syntax)
add_subdirectory(preprocess)
add_subdirectory(cli)
add_subdirectory(entry)
add_subdirectory(validate)
add_subdirectory(export)
add_subdirectory(io)
add_subdirectory(hlsl)
