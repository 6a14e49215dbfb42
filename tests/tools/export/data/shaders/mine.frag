#version 330 core
#include "shadebook/lighting/lambert.glsl"
out vec4 color;
float lambert(float x) {
    return x;
}
void main() {
    color = vec4(lambert(sb_lambert(vec3(0.0, 0.0, 1.0), vec3(0.0, 0.0, 1.0))));
}
