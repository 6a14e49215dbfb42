# harness/: CPU references (reference/) and the GPU conformance harness (shadebook::harness).
add_subdirectory(reference)

find_package(PkgConfig REQUIRED)
pkg_check_modules(SHADEBOOK_EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(SHADEBOOK_OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(nlohmann_json CONFIG REQUIRED)

add_library(shadebook_harness STATIC
  src/backend.cpp src/egl_backend.cpp src/osmesa_backend.cpp src/osmesa_api.cpp src/gl.cpp
  src/kernel.cpp src/generator.cpp src/executor.cpp src/oracle.cpp src/registry.cpp src/runner.cpp
  src/report.cpp src/hlsl_kernel.cpp)
add_library(shadebook::harness ALIAS shadebook_harness)
shadebook_warnings(shadebook_harness)
target_include_directories(shadebook_harness PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(shadebook_harness
  PUBLIC shadebook::preprocess shadebook::reference nlohmann_json::nlohmann_json
  PRIVATE shadebook::validate shadebook::export shadebook::io shadebook::syntax PkgConfig::SHADEBOOK_EGL ${CMAKE_DL_LIBS})
# OSMesa's header only: the library is opened at run time (src/osmesa_api.cpp), so that Mesa and
# LLVM are not loaded into every run of the shadebook program.
target_include_directories(shadebook_harness PRIVATE ${SHADEBOOK_OSMESA_INCLUDE_DIRS})
set_target_properties(shadebook_harness PROPERTIES EXPORT_NAME harness POSITION_INDEPENDENT_CODE ON)
include(render.cmake)
