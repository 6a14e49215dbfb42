# The shadebook program: one executable, one file per subcommand (cmd_*.cpp).
find_package(CLI11 CONFIG REQUIRED)
add_executable(shadebook main.cpp
  cmd_include.cpp
  cmd_export.cpp
  cmd_validate.cpp
  cmd_check.cpp
  cmd_render.cpp
  cmd_bench.cpp cmd_bench_include.cpp cmd_bench_validate.cpp cmd_bench_check.cpp bench_support.cpp)
shadebook_warnings(shadebook)
target_link_libraries(shadebook PRIVATE shadebook::validate shadebook::harness shadebook::render shadebook::preprocess
  shadebook::export shadebook::io CLI11::CLI11)
if(SHADEBOOK_INSTALL)
  install(TARGETS shadebook EXPORT shadebookTargets)
endif()
