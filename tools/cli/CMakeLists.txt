# The shadebook program: one executable, one file per subcommand (cmd_*.cpp).
add_executable(shadebook main.cpp cmd_include.cpp cmd_check.cpp)
shadebook_warnings(shadebook)
target_link_libraries(shadebook PRIVATE shadebook::preprocess shadebook::io)
target_link_libraries(shadebook PRIVATE shadebook::harness)  # shadebook check
if(SHADEBOOK_INSTALL)
  install(TARGETS shadebook EXPORT shadebookTargets)
endif()
