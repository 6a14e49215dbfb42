# shadebook::browser: a headless Chromium (Debian's chromium-headless-shell) driven over the
# DevTools protocol through --remote-debugging-pipe. Used by the harness's WebGL backend and the
# validator's webgl1/webgl2 targets; independent of both.
find_package(nlohmann_json CONFIG REQUIRED)
add_library(shadebook_browser STATIC src/browser.cpp)
add_library(shadebook::browser ALIAS shadebook_browser)
shadebook_warnings(shadebook_browser)
target_include_directories(shadebook_browser PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(shadebook_browser PUBLIC nlohmann_json::nlohmann_json PRIVATE shadebook::io)
set_target_properties(shadebook_browser PROPERTIES EXPORT_NAME browser POSITION_INDEPENDENT_CODE ON)
if(SHADEBOOK_INSTALL)
  # shadebook::validate links it (the webgl1/webgl2 targets), so it is part of the package.
  install(TARGETS shadebook_browser EXPORT shadebookTargets)
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endif()
