# The shadebook program: one executable, one file per subcommand (cmd_*.cpp).
find_package(CLI11 CONFIG REQUIRED)
add_executable(shadebook main.cpp
  cmd_include.cpp
  cmd_export.cpp
  cmd_validate.cpp
  cmd_check.cpp
  cmd_render.cpp
  cmd_bench.cpp cmd_bench_export.cpp cmd_bench_include.cpp cmd_bench_validate.cpp cmd_bench_check.cpp bench_support.cpp)
shadebook_warnings(shadebook)
target_link_libraries(shadebook PRIVATE shadebook::validate shadebook::harness shadebook::render shadebook::preprocess
  shadebook::export shadebook::io CLI11::CLI11)
if(SHADEBOOK_INSTALL)
  install(TARGETS shadebook EXPORT shadebookTargets)
endif()

# glslang's answers about the library (every file's call graph per target, the built-in functions),
# recorded at build time so that `shadebook export` of library functions asks glslang only for what
# the record lacks (an entry counts only for the exact text it was made from: tools/export).
file(GLOB_RECURSE shadebook_library_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/glsl/*.glsl)
set(export_index ${CMAKE_CURRENT_BINARY_DIR}/export_index.txt)
add_custom_command(OUTPUT ${export_index}
  COMMAND shadebook export --glsl ${PROJECT_SOURCE_DIR}/glsl --write-index ${export_index}
  DEPENDS shadebook ${shadebook_library_files}
  COMMENT "shadebook export --write-index (glslang's call graphs of the library)")
add_custom_target(shadebook_export_index ALL DEPENDS ${export_index})
if(SHADEBOOK_INSTALL)
  install(FILES ${export_index} DESTINATION ${CMAKE_INSTALL_DATADIR}/shadebook)
endif()
