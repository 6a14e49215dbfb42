# The embedded header is made at build time by the shadebook program itself, with a depfile, as
# engines would: editing data/embed_part.glsl regenerates it.
set(generated ${CMAKE_CURRENT_BINARY_DIR}/generated_shader.hpp)
add_custom_command(OUTPUT ${generated}
  COMMAND shadebook include -I ${CMAKE_CURRENT_SOURCE_DIR}/data --emit cpp --symbol test_data::embed_frag
          -o ${generated} -MD -MF ${generated}.d -MT ${generated} ${CMAKE_CURRENT_SOURCE_DIR}/data/embed.frag
  DEPFILE ${generated}.d
  DEPENDS shadebook ${CMAKE_CURRENT_SOURCE_DIR}/data/embed.frag
  COMMENT "shadebook include --emit cpp data/embed.frag")
shadebook_test(include_cli_test SOURCES include_cli_test.cpp ${generated} LIBS shadebook::preprocess LABELS cli)
target_include_directories(include_cli_test PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
add_dependencies(include_cli_test shadebook)

# The program starts small: GL (libEGL and its libGLdispatch; OSMesa, which pulls in Mesa and
# LLVM) and the Vulkan loader (libvulkan, README: "shadebook starts without it") are opened only
# by the commands that use them, so `shadebook include` in a build pays nothing for them.
add_test(NAME cli.no_gl_driver_linked
  COMMAND sh -c "! ldd '$<TARGET_FILE:shadebook>' | grep -E 'libEGL|libGLdispatch|libGL[.X]|libOpenGL|libOSMesa|libLLVM|libgallium|libvulkan'")
set_tests_properties(cli.no_gl_driver_linked PROPERTIES LABELS cli)
# ... and is a position-dependent executable (tools/cli/CMakeLists.txt), which has no relative
# relocations to apply at every start, where the toolchain links one.
if(CMAKE_CXX_LINK_NO_PIE_SUPPORTED)
  add_test(NAME cli.position_dependent
    COMMAND sh -c "readelf -h '$<TARGET_FILE:shadebook>' | grep -Eq 'Type: +EXEC' && ! readelf -r '$<TARGET_FILE:shadebook>' | grep -q R_X86_64_RELATIVE")
  set_tests_properties(cli.position_dependent PROPERTIES LABELS cli)
endif()
# ... with the C++ runtime linked in: no libstdc++ for the loader to bind at every start.
if(NOT SHADEBOOK_SANITIZE)
  add_test(NAME cli.cxx_runtime_linked_in
    COMMAND sh -c "ldd '$<TARGET_FILE:shadebook>' && ! ldd '$<TARGET_FILE:shadebook>' | grep -E 'libstdc[+][+]|libgcc_s'")
  set_tests_properties(cli.cxx_runtime_linked_in PROPERTIES LABELS cli)
endif()

# shadebook bench check --quick: every figure of its JSON report present and positive, for every
# driver (makes GL contexts, so label gl); never a timed assertion.
find_package(nlohmann_json CONFIG REQUIRED)
shadebook_test(bench_check_test SOURCES bench_check_test.cpp LIBS nlohmann_json::nlohmann_json LABELS gl)
add_dependencies(bench_check_test shadebook)
target_compile_definitions(bench_check_test PRIVATE SHADEBOOK_EXE="$<TARGET_FILE:shadebook>")

# shadebook bench include: start-up apart, beside /bin/true and the minimal C++ program
# (shadebook-startup-floor, built beside the program); never a timed assertion.
shadebook_test(bench_startup_test SOURCES bench_startup_test.cpp LIBS nlohmann_json::nlohmann_json LABELS cli)
add_dependencies(bench_startup_test shadebook shadebook-startup-floor)
target_compile_definitions(bench_startup_test PRIVATE SHADEBOOK_EXE="$<TARGET_FILE:shadebook>")

# The conventions every command shares (tools/cli/cli_support.hpp): --opt=value, -j4, --, the
# nearest option for a mistyped one, enumerated values in the error, exit status 2, one help layout.
shadebook_test(cli_conventions_test SOURCES conventions_test.cpp LABELS cli)
add_dependencies(cli_conventions_test shadebook)
target_compile_definitions(cli_conventions_test PRIVATE SHADEBOOK_EXE="$<TARGET_FILE:shadebook>")

# Bash completion, generated from the same definitions: every option of every command is offered,
# and enumerated values complete (tests/tools/cli/completion_test.sh sources it in bash).
add_test(NAME cli.bash_completion COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/completion_test.sh $<TARGET_FILE:shadebook>)
set_tests_properties(cli.bash_completion PROPERTIES LABELS cli)

# The byte-identical proof of a refactoring (tools/dev/compare-outputs, docs/contributing.md): the
# script catches a changed output; with SHADEBOOK_COMPARE_OLD naming an earlier build's program,
# every output of this one is compared with its (minutes: check, docs and render run twice).
add_test(NAME cli.compare_outputs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/compare_outputs_test.sh
  $<TARGET_FILE:shadebook> ${PROJECT_SOURCE_DIR}/tools/dev/compare-outputs)
set_tests_properties(cli.compare_outputs PROPERTIES LABELS cli TIMEOUT 1800)

# Sharding (tools/cli/shard.cpp, check_shard.cpp, validate_shard.cpp) and report merge: the shares
# (unit tests of shard.cpp), three shards merged against the unsharded run for validate (every
# format) and a small check, and every bad input. The check's cases make GL contexts: label gl.
shadebook_test(shard_test SOURCES shard_test.cpp ${PROJECT_SOURCE_DIR}/tools/cli/shard.cpp
  LIBS shadebook::io nlohmann_json::nlohmann_json LABELS gl)
add_dependencies(shard_test shadebook)
target_compile_definitions(shard_test PRIVATE SHADEBOOK_EXE="$<TARGET_FILE:shadebook>")

# Hostile input (issue 23): outputs that are inputs, links, read-only files and half outputs;
# /dev/zero, pipes and files over their limit; malformed JSON; a cut-short export index; globs;
# the messages that misled. Through the program, as users run it; no GL.
shadebook_test(hostile_input_test SOURCES hostile_input_test.cpp LABELS cli)
add_dependencies(hostile_input_test shadebook)
target_compile_definitions(hostile_input_test PRIVATE SHADEBOOK_EXE="$<TARGET_FILE:shadebook>"
  SHADEBOOK_EXPORT_INDEX_FILE="$<TARGET_FILE_DIR:shadebook>/export_index.txt")
