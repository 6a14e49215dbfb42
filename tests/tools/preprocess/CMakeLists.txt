shadebook_test(preprocess_test SOURCES preprocessor_test.cpp fuzz/replay_test.cpp
  LIBS shadebook::preprocess LABELS preprocess SANITIZED)

# libFuzzer (clang, the asan preset): a bounded run in CI, on a scratch copy of the seed corpus.
if(SHADEBOOK_FUZZ AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  add_executable(preprocess_fuzz fuzz/preprocess_fuzz.cpp)
  target_link_libraries(preprocess_fuzz PRIVATE shadebook::preprocess)
  target_compile_options(preprocess_fuzz PRIVATE -fsanitize=fuzzer)
  target_link_options(preprocess_fuzz PRIVATE -fsanitize=fuzzer)
  add_dependencies(sanitized_tests preprocess_fuzz)
  set(SHADEBOOK_FUZZ_SECONDS 30 CACHE STRING "How long CI fuzzes the preprocessor")
  add_test(NAME preprocess_fuzz_bounded
    COMMAND sh -c "rm -rf corpus artifacts && mkdir -p artifacts && cp -r '${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus' corpus && \
      '$<TARGET_FILE:preprocess_fuzz>' -max_total_time=${SHADEBOOK_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048 \
      -artifact_prefix=artifacts/ corpus; status=$?; \
      for f in artifacts/*; do [ -e \"$f\" ] && echo \"fuzz input to save as a regression: ${CMAKE_CURRENT_BINARY_DIR}/$f\"; done; exit $status"
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(preprocess_fuzz_bounded PROPERTIES LABELS "sanitized;fuzz" TIMEOUT 300)
endif()
