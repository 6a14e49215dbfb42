# Tests of tools/docs (shadebook docs).
shadebook_test(docs_test SOURCES docs_test.cpp LIBS shadebook::docs)
target_include_directories(docs_test PRIVATE ${PROJECT_SOURCE_DIR}/tools/docs/src)
