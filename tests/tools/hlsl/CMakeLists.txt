# shadebook export --lang hlsl: the translator, the whole library through glslang's HLSL front end
# and the SPIR-V validator for every shader model, the CLI's bad inputs.
find_package(nlohmann_json CONFIG REQUIRED)
shadebook_test(hlsl_export_test SOURCES hlsl_export_test.cpp LIBS shadebook::export shadebook::compile LABELS export)
add_dependencies(hlsl_export_test shadebook)
target_compile_definitions(hlsl_export_test PRIVATE SHADEBOOK_EXE="$<TARGET_FILE:shadebook>")
