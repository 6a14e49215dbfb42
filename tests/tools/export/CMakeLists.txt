# tests of tools/export: in-process (shadebook::export) and through the program, including the
# whole-library proof (every public function exported alone, renamed, compiled for every target).
find_package(nlohmann_json CONFIG REQUIRED)
shadebook_test(export_test SOURCES export_test.cpp golden_test.cpp
  LIBS shadebook::export shadebook::harness shadebook::validate shadebook::compile shadebook::syntax nlohmann_json::nlohmann_json
  LABELS export)
add_dependencies(export_test shadebook shadebook_export_index)
target_compile_definitions(export_test PRIVATE SHADEBOOK_EXE="$<TARGET_FILE:shadebook>"
  SHADEBOOK_EXPORT_INDEX_FILE="$<TARGET_FILE_DIR:shadebook>/export_index.txt"
  SHADEBOOK_THREE_DIR="${PROJECT_BINARY_DIR}/npm/node_modules/three")


# The shipped proof record (harness/export_proof.json) still proves every public function's current
# export, for every target it claims: editing a function, its doc comment, a header line or
# anything it calls fails this test until the record is regenerated with
#   tools/shadebook check --export --proof-out harness/export_proof.json
add_test(NAME export.proof_record_current
  COMMAND shadebook export --glsl ${PROJECT_SOURCE_DIR}/glsl --verify-proof ${PROJECT_SOURCE_DIR}/harness/export_proof.json)
set_tests_properties(export.proof_record_current PROPERTIES LABELS export)
