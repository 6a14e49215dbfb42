# The docs' claims that come from the program stay true: docs/library.md's portability matrix is
# exactly what `shadebook validate --matrix glsl/` prints now.
add_test(NAME docs.portability_matrix
  COMMAND sh -c "'$<TARGET_FILE:shadebook>' validate --matrix glsl/ > '${CMAKE_CURRENT_BINARY_DIR}/matrix.md' && \
    sed -n '/<!-- matrix:begin -->/,/<!-- matrix:end -->/p' docs/library.md | sed '1d;$d' > '${CMAKE_CURRENT_BINARY_DIR}/readme-matrix.md' && \
    diff -u '${CMAKE_CURRENT_BINARY_DIR}/readme-matrix.md' '${CMAKE_CURRENT_BINARY_DIR}/matrix.md' || \
    { echo 'docs/library.md is out of date: paste the output of: shadebook validate --matrix glsl/'; exit 1; }"
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.portability_matrix PROPERTIES LABELS docs)

# README.md's "Copying into an engine" examples, run as written (issue 12).
shadebook_test(readme_export_test SOURCES readme_export_test.cpp LIBS shadebook::validate shadebook::syntax LABELS docs)
add_dependencies(readme_export_test shadebook shadebook_export_index)
target_compile_definitions(readme_export_test PRIVATE SHADEBOOK_EXE="$<TARGET_FILE:shadebook>")
