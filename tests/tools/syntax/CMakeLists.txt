shadebook_test(syntax_test SOURCES syntax_test.cpp LIBS shadebook::syntax LABELS syntax SANITIZED)
