# shadebook::reference: the CPU mirrors of glsl/shadebook/, header-only templates over GLM.
find_package(glm CONFIG REQUIRED)
add_library(shadebook_reference INTERFACE)
add_library(shadebook::reference ALIAS shadebook_reference)
target_include_directories(shadebook_reference INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_DATADIR}/shadebook/harness/reference>)
target_link_libraries(shadebook_reference INTERFACE glm::glm)
set_target_properties(shadebook_reference PROPERTIES EXPORT_NAME reference)
