# shadebook::library: the one model of a GLSL library (its files, functions, overloads, structs and
# header contracts), read once on shadebook::syntax. The harness, export, docs and validate read
# the library through it; it links no GL, Vulkan or harness code.
add_library(shadebook_library STATIC src/library.cpp src/ops.cpp)
add_library(shadebook::library ALIAS shadebook_library)
shadebook_warnings(shadebook_library)
target_include_directories(shadebook_library PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(shadebook_library PUBLIC shadebook::preprocess PRIVATE shadebook::syntax shadebook::io)
set_target_properties(shadebook_library PROPERTIES EXPORT_NAME library POSITION_INDEPENDENT_CODE ON)
if(SHADEBOOK_INSTALL)
  install(TARGETS shadebook_library EXPORT shadebookTargets)
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endif()
