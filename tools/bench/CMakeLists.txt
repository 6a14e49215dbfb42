# shadebook::bench: the benchmarks `shadebook bench` runs (check, export, include, validate), each
# measured side by side in one run; the program's cmd_bench_*.cpp are their options. Its GLSL
# (bench check's pass-through kernel and the notes' formulas) is read at run time from glsl/ here,
# or, installed, from share/shadebook/bench/ beside the library.
find_package(nlohmann_json CONFIG REQUIRED)
add_library(shadebook_bench STATIC src/check.cpp src/export.cpp src/include.cpp src/validate.cpp src/support.cpp)
add_library(shadebook::bench ALIAS shadebook_bench)
shadebook_warnings(shadebook_bench)
target_include_directories(shadebook_bench PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(shadebook_bench PRIVATE shadebook::harness shadebook::validate shadebook::export
  shadebook::preprocess shadebook::io nlohmann_json::nlohmann_json)
if(SHADEBOOK_INSTALL)
  install(DIRECTORY glsl/ DESTINATION ${CMAKE_INSTALL_DATADIR}/shadebook/bench)
endif()
