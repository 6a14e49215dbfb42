# The shadebook program: one executable, one file per subcommand (cmd_*.cpp).
add_executable(shadebook main.cpp
  cmd_include.cpp
  cmd_validate.cpp
  cmd_check.cpp
  cmd_bench.cpp cmd_bench_include.cpp cmd_bench_validate.cpp bench_support.cpp)
shadebook_warnings(shadebook)
target_link_libraries(shadebook PRIVATE shadebook::validate shadebook::preprocess shadebook::io)
target_link_libraries(shadebook PRIVATE shadebook::harness)  # shadebook check
if(SHADEBOOK_INSTALL)
  install(TARGETS shadebook EXPORT shadebookTargets)
endif()
