# Tests of harness/: backends, kernels, the oracle, the registry and the conformance runner.
add_subdirectory(reference)

# worker.hpp (the tests' child processes) writes its pipe with shadebook::io::write_all.
link_libraries(shadebook::io)

# GL tests make real contexts (Mesa llvmpipe and softpipe, offscreen) and never skip: a context
# that cannot be made is a failure that says why.
shadebook_test(harness_backend_test SOURCES backend_test.cpp LIBS shadebook::harness LABELS gl)
shadebook_test(harness_kernel_test SOURCES kernel_test.cpp oracle_test.cpp report_test.cpp LIBS shadebook::harness)
# The Vulkan, WebGL and WebGPU engines: bit-exact transfer in every stage, the validation layer, a
# missing driver, a browser that crashes or hangs; WGSL written by hand: Tint's messages, an endless
# kernel, a browser that is missing, too old or without WebGPU.
shadebook_test(harness_engines_test SOURCES engines_test.cpp LIBS shadebook::harness LABELS gl)

# Conformance suites: one gtest per function x backend x driver x target x stage, but each
# configuration runs once per process, so ctest runs each binary whole (one ctest entry) rather
# than discovering every case into its own process.
function(harness_suite name)
  add_executable(${name} ${ARGN})
  shadebook_warnings(${name})
  target_link_libraries(${name} PRIVATE shadebook::harness GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE SHADEBOOK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SHADEBOOK_BINARY_DIR="${PROJECT_BINARY_DIR}" SHADEBOOK_EXE="$<TARGET_FILE:shadebook>")
  add_test(NAME ${name} COMMAND ${name} --gtest_brief=1)
  # The Vulkan engine runs under VK_LAYER_KHRONOS_validation here: any message it sends fails the run.
  # The timeout only ends a hang: the library suite takes minutes on two idle cores and several
  # times that on a loaded machine.
  # No results cache unless a test names one (--cache DIR): each run is a run.
  set_tests_properties(${name} PROPERTIES LABELS gl TIMEOUT 1800 ENVIRONMENT "SHADEBOOK_VULKAN_VALIDATION=1;SHADEBOOK_NO_CACHE=1")
endfunction()
harness_suite(harness_toy_test toy_test.cpp)
harness_suite(harness_library_test library_test.cpp)
harness_suite(harness_planted_test planted_test.cpp)
add_dependencies(harness_planted_test shadebook)
harness_suite(harness_check_cli_test check_cli_test.cpp)
add_dependencies(harness_check_cli_test shadebook)
# The results cache of check and validate, through the program (docs/cache.md).
harness_suite(harness_cache_check_test cache_check_test.cpp)
add_dependencies(harness_cache_check_test shadebook)
# check --export against the plain check, cell for cell, on a subset (issue 12).
harness_suite(harness_export_check_test export_check_test.cpp)
add_dependencies(harness_export_check_test shadebook shadebook_export_index)

# The fixed-function proof (issue 7): Mesa's fixed-function pipeline against shadebook's GLSL.
shadebook_test(fixed_function_gl_test SOURCES fixed_function_gl_test.cpp LIBS shadebook::render LABELS gl)
shadebook_test(render_test SOURCES render_test.cpp LIBS shadebook::render LABELS gl)
add_dependencies(render_test shadebook)
target_compile_definitions(render_test PRIVATE SHADEBOOK_EXE="$<TARGET_FILE:shadebook>")
# HLSL exports on the GPU path: the matrix convention their comments give, in parameters that stay the caller's.
shadebook_test(harness_hlsl_gl_test SOURCES hlsl_gl_test.cpp LIBS shadebook::harness shadebook::export LABELS gl)
shadebook_test(harness_driver_include_test SOURCES driver_include_test.cpp LIBS shadebook::harness LABELS gl)
