# shadebook::validate: GLSL files checked for every target they claim, through shadebook::compile
# (glslang in-process; SPIR-V and the SPIRV-Tools validator for vk450) and ANGLE in a headless
# browser for webgl1 and webgl2: the planning of the checks, lint, and the CI report formats.
find_package(Threads REQUIRED)
add_library(shadebook_validate STATIC src/validate.cpp src/unit.cpp src/lint.cpp src/reuse.cpp src/report.cpp src/synthetic.cpp src/webgl.cpp)
add_library(shadebook::validate ALIAS shadebook_validate)
shadebook_warnings(shadebook_validate)
target_include_directories(shadebook_validate PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(shadebook_validate PUBLIC shadebook::preprocess shadebook::compile
  PRIVATE shadebook::library shadebook::io shadebook::cache shadebook::browser shadebook::syntax)
set_target_properties(shadebook_validate PROPERTIES EXPORT_NAME validate POSITION_INDEPENDENT_CODE ON)
if(SHADEBOOK_INSTALL)
  install(TARGETS shadebook_validate EXPORT shadebookTargets)
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  # shadebook_add_shaders, included by shadebookConfig.cmake
  install(FILES ${PROJECT_SOURCE_DIR}/cmake/ShadebookShaders.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/shadebook)
endif()
