# harness/render.cmake: shadebook::render, the picture renderer (shadebook render) and the extra GL
# entry points of the fixed-function proof; included by harness/CMakeLists.txt.
add_library(shadebook_render STATIC src/render_gl.cpp src/render.cpp src/render_text.cpp)
add_library(shadebook::render ALIAS shadebook_render)
shadebook_warnings(shadebook_render)
target_include_directories(shadebook_render PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(shadebook_render
  PUBLIC shadebook::harness
  PRIVATE shadebook::io PkgConfig::SHADEBOOK_EGL)
target_include_directories(shadebook_render PRIVATE ${SHADEBOOK_OSMESA_INCLUDE_DIRS} ${CMAKE_CURRENT_SOURCE_DIR}/src)
set_target_properties(shadebook_render PROPERTIES EXPORT_NAME render POSITION_INDEPENDENT_CODE ON)
