# tests of tools/validate (and of the glslang-differential proof of tools/preprocess).
find_package(nlohmann_json CONFIG REQUIRED)
shadebook_test(validate_test SOURCES validate_test.cpp cli_test.cpp
  LIBS shadebook::validate shadebook::preprocess nlohmann_json::nlohmann_json)
add_dependencies(validate_test shadebook)
target_compile_definitions(validate_test PRIVATE SHADEBOOK_EXE="$<TARGET_FILE:shadebook>")
