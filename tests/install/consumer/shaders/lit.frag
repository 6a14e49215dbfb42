#version 330 core
#include "inc/tint.glsl"
out vec4 color;
uniform float time;
void main() { color = vec4(sb_consumerTint(vec3(1.0, 0.8, 0.6), time), 1.0); }
