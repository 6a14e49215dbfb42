# The README's claims that come from the program stay true: its portability matrix is exactly what
# `shadebook validate --matrix --targets all glsl/` prints now (WebGL's columns through the headless browser).
add_test(NAME readme.portability_matrix
  COMMAND sh -c "'$<TARGET_FILE:shadebook>' validate --matrix --targets all glsl/ > '${CMAKE_CURRENT_BINARY_DIR}/matrix.md' && \
    sed -n '/<!-- matrix:begin -->/,/<!-- matrix:end -->/p' README.md | sed '1d;$d' > '${CMAKE_CURRENT_BINARY_DIR}/readme-matrix.md' && \
    diff -u '${CMAKE_CURRENT_BINARY_DIR}/readme-matrix.md' '${CMAKE_CURRENT_BINARY_DIR}/matrix.md' || \
    { echo 'README.md is out of date: paste the output of: shadebook validate --matrix --targets all glsl/'; exit 1; }"
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(readme.portability_matrix PROPERTIES LABELS docs)
