# tests/ mirrors the tree: tests/tools/preprocess tests tools/preprocess, and so on.
find_package(GTest CONFIG REQUIRED)
include(GoogleTest)

# Tests that also run under ASan+UBSan (build-asan/) carry the label "sanitized"; the target
# sanitized_tests builds just those.
add_custom_target(sanitized_tests)

# shadebook_test(NAME SOURCES... [LIBS ...] [LABELS label] [SANITIZED])
function(shadebook_test name)
  cmake_parse_arguments(T "SANITIZED" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES} ${T_UNPARSED_ARGUMENTS})
  shadebook_warnings(${name})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name} PRIVATE
    SHADEBOOK_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SHADEBOOK_BINARY_DIR="${PROJECT_BINARY_DIR}")
  # One label per test (gtest_discover_tests flattens lists): its area, or "sanitized" for the
  # suites that the ASan+UBSan build runs again.
  set(label ${T_LABELS})
  if(T_SANITIZED)
    set(label sanitized)
    add_dependencies(sanitized_tests ${name})
  endif()
  # No results cache unless a test names one (--cache DIR): each run of the program is a run.
  gtest_discover_tests(${name} PROPERTIES LABELS "${label}" ENVIRONMENT SHADEBOOK_NO_CACHE=1 DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(tools)
add_subdirectory(harness)
add_subdirectory(docs)
