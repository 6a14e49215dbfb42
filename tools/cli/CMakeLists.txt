# The shadebook program: one executable, one file per subcommand (cmd_*.cpp).
add_executable(shadebook main.cpp
  cmd_include.cpp
  cmd_validate.cpp
  cmd_check.cpp
  cmd_render.cpp
  cmd_bench.cpp cmd_bench_include.cpp cmd_bench_validate.cpp cmd_bench_check.cpp bench_support.cpp)
shadebook_warnings(shadebook)
target_link_libraries(shadebook PRIVATE shadebook::validate shadebook::harness shadebook::render shadebook::preprocess
  shadebook::io)
# Start-up (shadebook bench include): a build system runs `shadebook include` once per file, so
# the program is linked as a position-dependent executable where the toolchain can (-no-pie): a
# position-independent one of this size has about 25,000 relative relocations, and the pages they
# touch are copied and written at every start. The test cli.startup_properties guards it.
include(CheckPIESupported)
check_pie_supported(OUTPUT_VARIABLE pie_output LANGUAGES CXX)
set_target_properties(shadebook PROPERTIES POSITION_INDEPENDENT_CODE OFF)
# The floor the benchmarks measure that start-up against (bench_support.cpp finds it beside the
# program): a minimal C++ program with the same compiler and link options. Not installed.
add_executable(shadebook-startup-floor startup_floor.cpp)
set_target_properties(shadebook-startup-floor PROPERTIES POSITION_INDEPENDENT_CODE OFF)
add_dependencies(shadebook shadebook-startup-floor)
if(SHADEBOOK_INSTALL)
  install(TARGETS shadebook EXPORT shadebookTargets)
endif()
