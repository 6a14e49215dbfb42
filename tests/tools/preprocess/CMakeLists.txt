shadebook_test(preprocess_test SOURCES preprocessor_test.cpp LIBS shadebook::preprocess LABELS preprocess SANITIZED)
