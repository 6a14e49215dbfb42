#version 330 core
// Flattened at run time by the consumer (main.cpp) through the installed preprocessor, from the
// installed library.
#include "shadebook/common/constants.glsl"
out vec4 color;
void main() { color = vec4(SB_PI); }
