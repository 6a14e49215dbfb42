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

# The program starts small: GL drivers (OSMesa pulls in Mesa and LLVM) are opened only by the
# commands that use them, so `shadebook include` in a build pays nothing for them.
add_test(NAME cli.no_gl_driver_linked
  COMMAND sh -c "! ldd '$<TARGET_FILE:shadebook>' | grep -E 'libOSMesa|libLLVM|libGLX_mesa|libEGL_mesa'")
set_tests_properties(cli.no_gl_driver_linked PROPERTIES LABELS cli)

# shadebook bench check --quick: every figure of its JSON report present and positive, for every
# driver (makes GL contexts, so label gl); never a timed assertion.
find_package(nlohmann_json CONFIG REQUIRED)
shadebook_test(bench_check_test SOURCES bench_check_test.cpp LIBS nlohmann_json::nlohmann_json LABELS gl)
add_dependencies(bench_check_test shadebook)
target_compile_definitions(bench_check_test PRIVATE SHADEBOOK_EXE="$<TARGET_FILE:shadebook>")

# The conventions every command shares (tools/cli/cli_support.hpp): --opt=value, -j4, --, the
# nearest option for a mistyped one, enumerated values in the error, exit status 2, one help layout.
shadebook_test(cli_conventions_test SOURCES conventions_test.cpp LABELS cli)
add_dependencies(cli_conventions_test shadebook)
target_compile_definitions(cli_conventions_test PRIVATE SHADEBOOK_EXE="$<TARGET_FILE:shadebook>")

# Bash completion, generated from the same definitions: every option of every command is offered,
# and enumerated values complete (tests/tools/cli/completion_test.sh sources it in bash).
add_test(NAME cli.bash_completion COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/completion_test.sh $<TARGET_FILE:shadebook>)
set_tests_properties(cli.bash_completion PROPERTIES LABELS cli)
