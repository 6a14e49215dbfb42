# The docs' claims that come from the program stay true: docs/library.md's portability matrix is
# exactly what `shadebook validate --matrix --targets all glsl/` prints now (WebGL's columns through
# the headless browser).
add_test(NAME docs.portability_matrix
  COMMAND sh -c "'$<TARGET_FILE:shadebook>' validate --matrix --targets all glsl/ > '${CMAKE_CURRENT_BINARY_DIR}/matrix.md' && \
    sed -n '/<!-- matrix:begin -->/,/<!-- matrix:end -->/p' docs/library.md | sed '1d;$d' > '${CMAKE_CURRENT_BINARY_DIR}/readme-matrix.md' && \
    diff -u '${CMAKE_CURRENT_BINARY_DIR}/readme-matrix.md' '${CMAKE_CURRENT_BINARY_DIR}/matrix.md' || \
    { echo 'docs/library.md is out of date: paste the output of: shadebook validate --matrix --targets all glsl/'; exit 1; }"
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.portability_matrix PROPERTIES LABELS docs)

# docs/architecture.md's table of libraries is the CMake graph: every library target, its links.
add_test(NAME docs.architecture COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/architecture_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.architecture PROPERTIES LABELS docs)

# README.md's "Copying into an engine" examples, run as written (issue 12).
shadebook_test(readme_export_test SOURCES readme_export_test.cpp LIBS shadebook::validate shadebook::syntax LABELS docs)
add_dependencies(readme_export_test shadebook shadebook_export_index)
target_compile_definitions(readme_export_test PRIVATE SHADEBOOK_EXE="$<TARGET_FILE:shadebook>")

# The three.js examples (README.md, docs/engines.md) run as written by the real three.js (the
# pinned npm package tools/shadebook installs into build/npm) in headless Chromium, their pixels
# compared with the CPU references; and the data export --engine three ships, checked against it.
set(SHADEBOOK_THREE_DIR "${PROJECT_BINARY_DIR}/npm/node_modules/three" CACHE PATH
    "the three.js package the tests run (tools/shadebook installs tools/npm's pinned one here)")
shadebook_test(threejs_test SOURCES threejs_test.cpp LIBS shadebook::browser shadebook::export shadebook::reference LABELS docs)
add_dependencies(threejs_test shadebook shadebook_export_index)
target_compile_definitions(threejs_test PRIVATE SHADEBOOK_EXE="$<TARGET_FILE:shadebook>"
  SHADEBOOK_THREE_DIR="${SHADEBOOK_THREE_DIR}")
