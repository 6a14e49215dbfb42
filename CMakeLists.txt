# shadebook: a GLSL function library, its preprocessor, validator and GPU conformance harness.
cmake_minimum_required(VERSION 3.25)
project(shadebook VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SHADEBOOK_BUILD_TESTS "Build the test suites" ${PROJECT_IS_TOP_LEVEL})
option(SHADEBOOK_INSTALL "Generate the install and CMake package rules" ${PROJECT_IS_TOP_LEVEL})
option(SHADEBOOK_WERROR "Treat warnings in shadebook's own code as errors" ON)
option(SHADEBOOK_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SHADEBOOK_FUZZ "Build the libFuzzer targets (clang only)" OFF)

include(GNUInstallDirs)
include(cmake/shadebook_warnings.cmake)

if(SHADEBOOK_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# The library's GLSL include folder, as an INTERFACE target (like GLM's).
add_library(shadebook_glsl INTERFACE)
add_library(shadebook::glsl ALIAS shadebook_glsl)
target_include_directories(shadebook_glsl INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/glsl>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_DATADIR}/shadebook/glsl>)
set_target_properties(shadebook_glsl PROPERTIES EXPORT_NAME glsl)

add_subdirectory(tools)
add_subdirectory(harness)

if(SHADEBOOK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(SHADEBOOK_INSTALL)
  include(CMakePackageConfigHelpers)
  install(DIRECTORY glsl/ DESTINATION ${CMAKE_INSTALL_DATADIR}/shadebook/glsl)
  # The driver deviations shadebook check knows about, beside the library it checks; the cost
  # table check --shard deals its shares by (shadebook bench check --costs-out); what
  # `shadebook check --export` measured for each function's export: the banners' proof.
  install(FILES harness/known_deviations.txt harness/check_costs.json harness/export_proof.json
          DESTINATION ${CMAKE_INSTALL_DATADIR}/shadebook)
  # What `export --engine` knows of each engine (three.js's prefixes and names), beside glsl/.
  install(DIRECTORY tools/export/engines/ DESTINATION ${CMAKE_INSTALL_DATADIR}/shadebook/engines)
  # The CPU references the library's headers name as their mirrors (`shadebook docs` shows each
  # beside its GLSL), in the same place under the prefix as in the tree; shadebook::reference's
  # include folder for a project's own references.
  install(DIRECTORY harness/reference/ DESTINATION ${CMAKE_INSTALL_DATADIR}/shadebook/harness/reference
          FILES_MATCHING PATTERN "*.hpp")
  install(TARGETS shadebook_glsl shadebook_reference EXPORT shadebookTargets)
  install(EXPORT shadebookTargets NAMESPACE shadebook:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/shadebook)
  configure_package_config_file(cmake/shadebookConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/shadebookConfig.cmake
    INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/shadebook)
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/shadebookConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/shadebookConfig.cmake
    ${CMAKE_CURRENT_BINARY_DIR}/shadebookConfigVersion.cmake
    DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/shadebook)
endif()
