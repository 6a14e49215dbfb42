# shadebook::compile: the project's one glslang driver (glslang linked in-process, SPIRV-Tools'
# validator after it): SPIR-V for OpenGL and Vulkan, from GLSL and from HLSL, call graphs and
# built-ins for the export, and the unit compiles the validator plans. validate, export and the
# harness build on it.
find_package(Threads REQUIRED)  # glslang's config names Threads::Threads
find_package(glslang CONFIG REQUIRED)
find_package(SPIRV-Tools CONFIG REQUIRED)
add_library(shadebook_compile STATIC src/glslang_unit.cpp src/hlsl_unit.cpp)
add_library(shadebook::compile ALIAS shadebook_compile)
shadebook_warnings(shadebook_compile)
target_include_directories(shadebook_compile PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(shadebook_compile PUBLIC shadebook::preprocess
  PRIVATE shadebook::syntax glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits SPIRV-Tools-static)
set_target_properties(shadebook_compile PROPERTIES EXPORT_NAME compile POSITION_INDEPENDENT_CODE ON)
if(SHADEBOOK_INSTALL)
  install(TARGETS shadebook_compile EXPORT shadebookTargets)
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endif()
