# The shadebook program: one executable, one file per subcommand (cmd_*.cpp).
add_executable(shadebook main.cpp cmd_include.cpp cmd_check.cpp)
shadebook_warnings(shadebook)
include(${PROJECT_SOURCE_DIR}/tools/validate/cli.cmake)  # shadebook validate, shadebook bench
target_link_libraries(shadebook PRIVATE shadebook::preprocess shadebook::io)
if(SHADEBOOK_INSTALL)
  install(TARGETS shadebook EXPORT shadebookTargets)
endif()
