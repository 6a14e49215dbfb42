# harness/: CPU references (reference/) and the GPU conformance harness (shadebook::harness).
add_subdirectory(reference)

find_package(PkgConfig REQUIRED)
pkg_check_modules(SHADEBOOK_EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(SHADEBOOK_OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(nlohmann_json CONFIG REQUIRED)
# Vulkan's headers only: the loader (libvulkan.so.1) is opened at run time (src/vulkan_engine.cpp).
find_package(Vulkan REQUIRED)

add_library(shadebook_harness STATIC
  src/backend.cpp src/egl_backend.cpp src/egl_api.cpp src/osmesa_backend.cpp src/osmesa_api.cpp src/gl.cpp
  src/generator.cpp src/executor.cpp src/oracle.cpp src/registry.cpp src/runner.cpp src/result_json.cpp
  src/report.cpp src/engine.cpp src/gl_engine.cpp src/vulkan_engine.cpp src/webgl_engine.cpp src/flatten.cpp src/staging.cpp
  src/hlsl_kernel.cpp src/result_cache.cpp src/wgsl_kernel.cpp src/kernel_language.cpp src/page_host.cpp src/webgpu_engine.cpp)
add_library(shadebook::harness ALIAS shadebook_harness)
shadebook_warnings(shadebook_harness)
target_include_directories(shadebook_harness PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(shadebook_harness
  PUBLIC shadebook::library shadebook::preprocess shadebook::reference shadebook::io shadebook::cache nlohmann_json::nlohmann_json
  PRIVATE shadebook::compile shadebook::export shadebook::browser shadebook::syntax ${CMAKE_DL_LIBS})
# The browser engines' page scripts, embedded as strings (webgl_page.hpp, generated from page_io.js,
# webgl_page.js and webgpu_page.js).
file(READ src/page_io.js SHADEBOOK_PAGE_IO_JS)
file(READ src/webgl_page.js SHADEBOOK_WEBGL_PAGE_JS)
file(READ src/webgpu_page.js SHADEBOOK_WEBGPU_PAGE_JS)
configure_file(src/webgl_page.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/webgl_page.hpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS src/page_io.js src/webgl_page.js src/webgpu_page.js)
target_include_directories(shadebook_harness PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
# EGL's, OSMesa's and Vulkan's headers only: the libraries are opened at run time (src/egl_api.cpp,
# src/osmesa_api.cpp, src/vulkan_engine.cpp), so that libEGL, Mesa, LLVM and the Vulkan loader are
# not loaded into every run of the shadebook program.
target_include_directories(shadebook_harness PRIVATE ${SHADEBOOK_EGL_INCLUDE_DIRS} ${SHADEBOOK_OSMESA_INCLUDE_DIRS}
  ${Vulkan_INCLUDE_DIRS})
# Vulkan's idiom: `VkXxxInfo info{VK_STRUCTURE_TYPE_XXX}` zero-initialises every other member.
set_source_files_properties(src/vulkan_engine.cpp PROPERTIES COMPILE_OPTIONS -Wno-missing-field-initializers)
set_target_properties(shadebook_harness PROPERTIES EXPORT_NAME harness POSITION_INDEPENDENT_CODE ON)
include(render.cmake)
