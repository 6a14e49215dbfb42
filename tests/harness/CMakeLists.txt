# Tests of harness/: backends, kernels, the oracle, the registry and the conformance runner.
add_subdirectory(reference)

# GL tests: they make real contexts (Mesa llvmpipe and softpipe, offscreen) and never skip: a
# context that cannot be made is a failure that says why.
shadebook_test(harness_backend_test SOURCES backend_test.cpp LIBS shadebook::harness LABELS gl)
shadebook_test(harness_kernel_test SOURCES kernel_test.cpp oracle_test.cpp LIBS shadebook::harness)
shadebook_test(harness_toy_test SOURCES toy_test.cpp LIBS shadebook::harness LABELS gl)
