# shadebook::syntax: how shadebook reads GLSL text (lines, tokens, top-level declarations, the
# library's file headers), shared by the preprocessor, the validator's lint and reuse scan, the
# harness's signature reader and export.
add_library(shadebook_syntax STATIC src/lexer.cpp src/parse.cpp src/header.cpp)
add_library(shadebook::syntax ALIAS shadebook_syntax)
shadebook_warnings(shadebook_syntax)
target_include_directories(shadebook_syntax PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(shadebook_syntax PROPERTIES EXPORT_NAME syntax POSITION_INDEPENDENT_CODE ON)
if(SHADEBOOK_INSTALL)
  install(TARGETS shadebook_syntax EXPORT shadebookTargets)
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endif()
