# shadebook export --lang wgsl: the writer's constructs, the whole library compiled by Chromium's
# Tint (WebGPU on SwiftShader) and run in a compute shader, the CLI's bad inputs.
shadebook_test(wgsl_export_test SOURCES wgsl_export_test.cpp LIBS shadebook::export shadebook::browser LABELS export browser)
add_dependencies(wgsl_export_test shadebook)
target_compile_definitions(wgsl_export_test PRIVATE SHADEBOOK_EXE="$<TARGET_FILE:shadebook>")
