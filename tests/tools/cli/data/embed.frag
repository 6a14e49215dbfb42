#version 450
// raw )" delimiters and )sb_" must not end the literal
#include "embed_part.glsl"
void main() {}
