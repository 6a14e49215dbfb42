# Tests of tools/docs (shadebook docs).
shadebook_test(docs_test SOURCES docs_test.cpp LIBS shadebook::docs)
target_include_directories(docs_test PRIVATE ${PROJECT_SOURCE_DIR}/tools/docs/src)

# shadebook docs as a user runs it; GL, since the pictures and plots come from llvmpipe. Its second
# run's site stays in the build folder: the fixture docs_site, which the tidy and browser tests read.
set(DOCS_SITE ${CMAKE_CURRENT_BINARY_DIR}/site)
add_executable(docs_cli_test docs_cli_test.cpp)
shadebook_warnings(docs_cli_test)
target_link_libraries(docs_cli_test PRIVATE GTest::gtest GTest::gtest_main)
target_compile_definitions(docs_cli_test PRIVATE SHADEBOOK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SHADEBOOK_EXE="$<TARGET_FILE:shadebook>" SHADEBOOK_DOCS_SITE="${DOCS_SITE}")
add_dependencies(docs_cli_test shadebook)
add_test(NAME docs_cli_test COMMAND docs_cli_test --gtest_brief=1)
set_tests_properties(docs_cli_test PROPERTIES LABELS gl TIMEOUT 600 FIXTURES_SETUP docs_site)

# Every page passes Debian's tidy with no error and no warning.
add_test(NAME docs.tidy COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/tidy_test.sh ${DOCS_SITE})
set_tests_properties(docs.tidy PROPERTIES LABELS docs FIXTURES_REQUIRED docs_site)

# The site in a real browser (chromium-headless-shell through shadebook::browser); the screenshots
# of the index and of a family page are kept in screenshots/ beside it.
add_executable(docs_browser_test docs_browser_test.cpp)
shadebook_warnings(docs_browser_test)
target_link_libraries(docs_browser_test PRIVATE shadebook::docs shadebook::browser GTest::gtest GTest::gtest_main)
target_compile_definitions(docs_browser_test PRIVATE SHADEBOOK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SHADEBOOK_DOCS_SITE="${DOCS_SITE}" SHADEBOOK_DOCS_SHOTS="${CMAKE_CURRENT_BINARY_DIR}/screenshots"
  SHADEBOOK_EXE="$<TARGET_FILE:shadebook>")
add_test(NAME docs_browser_test COMMAND docs_browser_test --gtest_brief=1)
set_tests_properties(docs_browser_test PROPERTIES LABELS browser TIMEOUT 600 FIXTURES_REQUIRED docs_site)
