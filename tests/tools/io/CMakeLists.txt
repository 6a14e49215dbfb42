# tests of tools/io: the small formats and the output writes every tool shares.
shadebook_test(io_test SOURCES io_test.cpp LIBS shadebook::io LABELS io SANITIZED)
# Child processes: crashes, hangs, floods and early exits, descriptors and zombies.
shadebook_test(process_test SOURCES process_test.cpp LIBS shadebook::io LABELS io SANITIZED)

# The readers of untrusted JSON (io::json_input): report merge's shards and check's --costs
# (tools/cli/shard.cpp), a check result (harness/src/result_json.cpp), export's --proof
# (tools/export/src/proof_read.cpp) and docs' --results (tools/docs/src/results.cpp). Each is a file
# of its own so that they build here, under ASan and UBSan, without the engines, glslang or the
# browser their libraries bring; the replay test runs every seed and saved crash in every build.
add_library(sb_json_readers STATIC
  ${PROJECT_SOURCE_DIR}/tools/cli/shard.cpp ${PROJECT_SOURCE_DIR}/harness/src/result_json.cpp
  ${PROJECT_SOURCE_DIR}/tools/export/src/proof_read.cpp ${PROJECT_SOURCE_DIR}/tools/docs/src/results.cpp)
target_include_directories(sb_json_readers PUBLIC ${PROJECT_SOURCE_DIR}/tools/cli ${PROJECT_SOURCE_DIR}/harness/include
  ${PROJECT_SOURCE_DIR}/tools/export/include ${PROJECT_SOURCE_DIR}/tools/docs/include)
target_link_libraries(sb_json_readers PUBLIC shadebook::io shadebook::library shadebook::preprocess shadebook::syntax shadebook::reference)
shadebook_test(json_fuzz_replay_test SOURCES fuzz/replay_test.cpp LIBS sb_json_readers LABELS io SANITIZED)

# libFuzzer (clang, the asan preset): a bounded run of each reader in CI, on a scratch corpus of
# its seeds (the real files: the shipped cost table and proof record, shard and check reports).
if(SHADEBOOK_FUZZ AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  set(SHADEBOOK_JSON_FUZZ_SECONDS 15 CACHE STRING "How long CI fuzzes each JSON reader")
  foreach(kind merge costs proof results)
    add_executable(json_${kind}_fuzz fuzz/${kind}_fuzz.cpp)
    target_link_libraries(json_${kind}_fuzz PRIVATE sb_json_readers)
    target_compile_options(json_${kind}_fuzz PRIVATE -fsanitize=fuzzer)
    target_link_options(json_${kind}_fuzz PRIVATE -fsanitize=fuzzer)
    add_dependencies(sanitized_tests json_${kind}_fuzz)
    set(seeds "'${CMAKE_CURRENT_SOURCE_DIR}/fuzz/${kind}'/*")
    set(max_len 65536)
    if(kind STREQUAL "costs")
      set(seeds "${seeds} '${PROJECT_SOURCE_DIR}/harness/check_costs.json'")
    elseif(kind STREQUAL "proof")
      set(seeds "${seeds} '${PROJECT_SOURCE_DIR}/harness/export_proof.json'")
      set(max_len 300000)  # the shipped record whole (a quarter of a megabyte)
    endif()
    add_test(NAME json_${kind}_fuzz_bounded
      COMMAND sh -c "rm -rf corpus-${kind} artifacts-${kind} && mkdir -p corpus-${kind} artifacts-${kind} && cp ${seeds} corpus-${kind}/ && \
        '$<TARGET_FILE:json_${kind}_fuzz>' -max_total_time=${SHADEBOOK_JSON_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048 \
        -max_len=${max_len} -artifact_prefix=artifacts-${kind}/ corpus-${kind}; status=$?; \
        for f in artifacts-${kind}/*; do [ -e \"$f\" ] && echo \"fuzz input to save as a regression (tests/tools/io/fuzz/regressions/${kind}/): ${CMAKE_CURRENT_BINARY_DIR}/$f\"; done; exit $status"
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(json_${kind}_fuzz_bounded PROPERTIES LABELS "sanitized;fuzz" TIMEOUT 300)
  endforeach()
endif()
