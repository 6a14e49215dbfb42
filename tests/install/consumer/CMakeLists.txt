# A project that uses an installed shadebook: the GLSL folder, the preprocessor library and
# shadebook_add_shaders (build-time validation, embedded shaders, per-shader tests).
cmake_minimum_required(VERSION 3.25)
project(shadebook_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
enable_testing()
find_package(shadebook REQUIRED)

shadebook_add_shaders(TARGET consumer_shaders
  SOURCES shaders/lit.frag shaders/sky.frag
  TARGETS gl330
  EMBED NAMESPACE consumer::shaders
  TESTS)

# An engine's copies of library functions (issue 12): renamed GL 3.30 text, and a C++ header with
# what sky.frag uses, both regenerated when the library changes.
shadebook_export(TARGET consumer_lighting ROOTS sb_blinnPhong "sb_safeNormalize(vec3,vec3)" PREFIX eng_
  GLSL_TARGET gl330 GUARD ENG_LIGHTING_GLSL OUTPUT export/eng_lighting.glsl)
shadebook_export(TARGET consumer_sky FROM shaders/sky.frag INCLUDE_DIRS shaders PREFIX ""
  EMIT cpp SYMBOL consumer::sky_library OUTPUT export/sky_library.hpp)
shadebook_export(TARGET consumer_lighting_hlsl ROOTS sb_blinnPhong PREFIX eng_ LANG hlsl SHADER_MODEL 6.0
  GUARD ENG_LIGHTING_HLSL OUTPUT export/eng_lighting.hlsl)
shadebook_export(TARGET consumer_lighting_wgsl ROOTS sb_blinnPhong "sb_safeNormalize(vec3,vec3)" PREFIX eng_ LANG wgsl
  OUTPUT export/eng_lighting.wgsl)

add_executable(consumer main.cpp)
add_dependencies(consumer consumer_lighting consumer_sky consumer_lighting_hlsl consumer_lighting_wgsl)
target_include_directories(consumer PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/export)
target_link_libraries(consumer PRIVATE consumer_shaders shadebook::preprocess shadebook::glsl)
# The installed library's folder, as the package gives it, and a shader that includes from it.
target_compile_definitions(consumer PRIVATE CONSUMER_GLSL_DIR="${shadebook_GLSL_DIR}"
  CONSUMER_ROOT_SHADER="${CMAKE_CURRENT_SOURCE_DIR}/flatten.frag")
