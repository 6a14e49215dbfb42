#version 330 core
#include "shadebook/lighting.glsl"
out vec4 color;
void main() {
    color = vec4(1.0);
}
