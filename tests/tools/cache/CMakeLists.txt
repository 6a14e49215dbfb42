# tests of tools/cache: the results cache's store.
shadebook_test(cache_test SOURCES cache_test.cpp LIBS shadebook::cache LABELS cache SANITIZED)
