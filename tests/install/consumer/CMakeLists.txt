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

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE consumer_shaders shadebook::preprocess shadebook::glsl)
