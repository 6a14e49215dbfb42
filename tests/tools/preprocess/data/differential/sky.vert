#version 450
#extension GL_GOOGLE_include_directive : require

#include "common/consts.glsl"
#include "noise/hash.glsl"
layout(location = 0) in vec3 position;
layout(location = 0) out float vShade;
void main() {
    vShade = sb_diffHash(position.xy) * sb_diffPi;
    gl_Position = vec4(position, 1.0);
}
