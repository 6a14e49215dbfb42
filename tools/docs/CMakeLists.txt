# shadebook::docs: the reference site of `shadebook docs` (pages, search, plots, syntax highlighting,
# the notes' TeX as MathML), built from the harness's view of the library.
find_package(nlohmann_json CONFIG REQUIRED)
add_library(shadebook_docs STATIC src/site.cpp src/sources.cpp src/results.cpp src/plots.cpp src/highlight.cpp src/tex.cpp src/code.cpp)
add_library(shadebook::docs ALIAS shadebook_docs)
shadebook_warnings(shadebook_docs)
target_include_directories(shadebook_docs PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(shadebook_docs
  PUBLIC shadebook::harness shadebook::render
  PRIVATE shadebook::io nlohmann_json::nlohmann_json)
set_target_properties(shadebook_docs PROPERTIES EXPORT_NAME docs POSITION_INDEPENDENT_CODE ON)
