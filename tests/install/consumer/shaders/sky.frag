#version 330 core
#include "inc/common.glsl"
out vec4 color;
uniform float time;
void main() { color = vec4(vec3(sb_consumerWave(time)), 1.0); }
