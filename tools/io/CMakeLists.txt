# shadebook::io: output files written atomically (temporary beside, then rename).
find_package(nlohmann_json CONFIG REQUIRED)
add_library(shadebook_io STATIC src/atomic_file.cpp src/file_set.cpp src/json_input.cpp src/known_deviations.cpp src/process.cpp
  src/text.cpp)
add_library(shadebook::io ALIAS shadebook_io)
shadebook_warnings(shadebook_io)
target_include_directories(shadebook_io PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(shadebook_io PUBLIC nlohmann_json::nlohmann_json)  # json_input.hpp
set_target_properties(shadebook_io PROPERTIES EXPORT_NAME io POSITION_INDEPENDENT_CODE ON)
if(SHADEBOOK_INSTALL)
  install(TARGETS shadebook_io EXPORT shadebookTargets)
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endif()
