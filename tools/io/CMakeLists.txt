# shadebook::io: output files written atomically (temporary beside, then rename).
add_library(shadebook_io STATIC src/atomic_file.cpp src/known_deviations.cpp src/text.cpp)
add_library(shadebook::io ALIAS shadebook_io)
shadebook_warnings(shadebook_io)
target_include_directories(shadebook_io PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(shadebook_io PROPERTIES EXPORT_NAME io POSITION_INDEPENDENT_CODE ON)
if(SHADEBOOK_INSTALL)
  install(TARGETS shadebook_io EXPORT shadebookTargets)
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endif()
