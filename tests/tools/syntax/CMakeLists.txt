shadebook_test(syntax_test SOURCES syntax_test.cpp LIBS shadebook::syntax LABELS syntax SANITIZED)
# The reserved-word table against glslang itself (in-process, as tools/validate links it).
find_package(glslang CONFIG REQUIRED)
shadebook_test(reserved_glslang_test SOURCES reserved_glslang_test.cpp
  LIBS shadebook::syntax glslang::glslang glslang::glslang-default-resource-limits LABELS syntax)
