# Tests of harness/reference/: the CPU mirrors of glsl/shadebook/.
