# shadebook::preprocess: the shader-include preprocessor. Its core reads files and reports
# diagnostics only through a Host; FileSystemHost and MemoryHost ship with it.
add_library(shadebook_preprocess STATIC src/common.cpp src/hosts.cpp src/preprocessor.cpp src/source_map.cpp)
add_library(shadebook::preprocess ALIAS shadebook_preprocess)
shadebook_warnings(shadebook_preprocess)
target_include_directories(shadebook_preprocess PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(shadebook_preprocess PRIVATE shadebook::io  # JSON quoting for SourceMap::to_json
  shadebook::syntax)  # lines and directives
target_compile_definitions(shadebook_preprocess PRIVATE SHADEBOOK_SOURCE_GLSL_DIR="${PROJECT_SOURCE_DIR}/glsl")
set_target_properties(shadebook_preprocess PROPERTIES EXPORT_NAME preprocess POSITION_INDEPENDENT_CODE ON)
if(SHADEBOOK_INSTALL)
  install(TARGETS shadebook_preprocess EXPORT shadebookTargets)
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endif()
