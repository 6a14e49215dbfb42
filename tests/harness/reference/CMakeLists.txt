# Tests of harness/reference/: the CPU mirrors of glsl/shadebook/, one executable per area.
shadebook_test(reference_transform_test SOURCES transform_test.cpp LIBS shadebook::reference SANITIZED)
shadebook_test(reference_interpolation_test SOURCES interpolation_test.cpp LIBS shadebook::reference SANITIZED)
shadebook_test(reference_geometry_test SOURCES geometry_test.cpp LIBS shadebook::reference SANITIZED)
shadebook_test(reference_lighting_test SOURCES lighting_test.cpp LIBS shadebook::reference SANITIZED)
shadebook_test(reference_mirror_test SOURCES mirror_test.cpp finite_test.cpp LIBS shadebook::reference SANITIZED)
shadebook_test(reference_fixed_function_test SOURCES fixed_function_test.cpp LIBS shadebook::reference SANITIZED)
