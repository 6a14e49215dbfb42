# tests of tools/validate (and of the glslang-differential proof of tools/preprocess).
find_package(nlohmann_json CONFIG REQUIRED)
find_package(Threads REQUIRED)
find_package(glslang CONFIG REQUIRED)
find_package(SPIRV-Tools CONFIG REQUIRED)
shadebook_test(validate_test SOURCES validate_test.cpp cli_test.cpp reuse_test.cpp webgl_test.cpp
  LIBS shadebook::validate shadebook::preprocess nlohmann_json::nlohmann_json)
add_dependencies(validate_test shadebook)
target_compile_definitions(validate_test PRIVATE SHADEBOOK_EXE="$<TARGET_FILE:shadebook>")

# The glslang differential proof of the preprocessor (issue 2); its source lives beside the
# preprocessor's tests, its corpus in tests/tools/preprocess/data/differential/.
find_package(SPIRV-Tools-opt CONFIG REQUIRED)
shadebook_test(glslang_differential_test SOURCES ${PROJECT_SOURCE_DIR}/tests/tools/preprocess/glslang_differential_test.cpp
  LIBS shadebook::preprocess glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits
  SPIRV-Tools-opt SPIRV-Tools-static)
# Its other side is glslangValidator itself, with its own includer (Debian package glslang-tools).
find_program(SHADEBOOK_GLSLANG_VALIDATOR glslangValidator REQUIRED)
target_compile_definitions(glslang_differential_test PRIVATE GLSLANG_VALIDATOR="${SHADEBOOK_GLSLANG_VALIDATOR}")
# The corpus's backslash.frag (include names written with '\\', as glslang's own Test/include.vert)
# compiles with glslangValidator's own includer too: the differential's includer does as glslang does.
add_test(NAME preprocess.glslang_own_includer_takes_backslashes
  COMMAND glslangValidator -V --target-env vulkan1.0 -o ${CMAKE_CURRENT_BINARY_DIR}/backslash.spv
          ${PROJECT_SOURCE_DIR}/tests/tools/preprocess/data/differential/backslash.frag)
set_tests_properties(preprocess.glslang_own_includer_takes_backslashes PROPERTIES LABELS validate)

# The installed package used by a consumer project (tests/install/): configures and builds a tiny
# project, so it runs serially and takes some seconds.
add_test(NAME install.consumer_project
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DWORK=${PROJECT_BINARY_DIR}/test-scratch/install-consumer
          -P ${PROJECT_SOURCE_DIR}/tests/install/consumer_test.cmake)
set_tests_properties(install.consumer_project PROPERTIES RUN_SERIAL TRUE TIMEOUT 300 LABELS install)
# The installed package on its own: check, export, docs and render from a fresh prefix, no warning.
add_test(NAME install.package_complete
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DWORK=${PROJECT_BINARY_DIR}/test-scratch/install-package -P ${PROJECT_SOURCE_DIR}/tests/install/package_test.cmake)
set_tests_properties(install.package_complete PROPERTIES RUN_SERIAL TRUE TIMEOUT 600 LABELS install)

# The library itself: every file, every target it claims, lint as errors, every function through
# the SPIR-V validator.
add_test(NAME validate.library
  COMMAND shadebook validate --werror --spirv-all-functions ${PROJECT_SOURCE_DIR}/glsl)
set_tests_properties(validate.library PROPERTIES LABELS validate)
