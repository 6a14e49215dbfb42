# Included from tools/cli/CMakeLists.txt: the shadebook program's validate and bench commands.
target_sources(shadebook PRIVATE ${PROJECT_SOURCE_DIR}/tools/cli/cmd_validate.cpp ${PROJECT_SOURCE_DIR}/tools/cli/cmd_bench.cpp ${PROJECT_SOURCE_DIR}/tools/cli/cmd_bench_validate.cpp)
target_link_libraries(shadebook PRIVATE shadebook::validate)
