# tests of tools/export: in-process (shadebook::export) and through the program, including the
# whole-library proof (every public function exported alone, renamed, compiled for every target).
find_package(nlohmann_json CONFIG REQUIRED)
shadebook_test(export_test SOURCES export_test.cpp
  LIBS shadebook::export shadebook::harness shadebook::validate shadebook::syntax nlohmann_json::nlohmann_json
  LABELS export)
add_dependencies(export_test shadebook shadebook_export_index)
target_compile_definitions(export_test PRIVATE SHADEBOOK_EXE="$<TARGET_FILE:shadebook>")

