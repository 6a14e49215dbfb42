shadebook_test(library_test SOURCES library_test.cpp LIBS shadebook::library LABELS library SANITIZED)
