# tests of tools/io: the small formats and the output writes every tool shares.
shadebook_test(io_test SOURCES io_test.cpp LIBS shadebook::io LABELS io SANITIZED)
