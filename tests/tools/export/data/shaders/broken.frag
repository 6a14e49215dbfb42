#version 330 core
#include "shadebook/lighting/phong.glsl"
out vec4 color;
void main() {
    color = vec4(sb_phong(vec3(1.0), vec3(1.0)));
}
