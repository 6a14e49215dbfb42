# harness/: CPU references (reference/) and the GPU conformance harness.
add_subdirectory(reference)
