# shadebook::export: engine-ready text from the library (only what the roots reach, renamed, with
# a banner and its measured proof), a language back end behind one interface (GLSL here).
find_package(nlohmann_json CONFIG REQUIRED)
find_package(Threads REQUIRED)
find_package(glslang CONFIG REQUIRED)

# The version, commit and licence line the banner states, refreshed at every build.
set(build_info ${CMAKE_CURRENT_BINARY_DIR}/generated/shadebook_build_info.hpp)
add_custom_target(shadebook_build_info
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${build_info} -DVERSION=${PROJECT_VERSION}
          -P ${PROJECT_SOURCE_DIR}/cmake/shadebook_build_info.cmake
  BYPRODUCTS ${build_info}
  COMMENT "shadebook version and commit")

add_library(shadebook_export STATIC src/library.cpp src/oracle.cpp src/select.cpp src/proof.cpp src/proof_read.cpp src/glsl_backend.cpp src/engine.cpp
  src/hlsl_backend.cpp src/translate.cpp src/hlsl_writer.cpp
  src/wgsl_backend.cpp src/wgsl_writer.cpp)
add_library(shadebook::export ALIAS shadebook_export)
add_dependencies(shadebook_export shadebook_build_info)
shadebook_warnings(shadebook_export)
target_include_directories(shadebook_export PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(shadebook_export PUBLIC shadebook::preprocess shadebook::syntax
  PRIVATE shadebook::library shadebook::compile shadebook::io nlohmann_json::nlohmann_json glslang::glslang)
set_target_properties(shadebook_export PROPERTIES EXPORT_NAME export POSITION_INDEPENDENT_CODE ON)
# Not installed as a library (the program and shadebook_export() in CMake are the installed
# interface); its users in the tree are the program, the tests and shadebook docs.
