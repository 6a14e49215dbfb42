#version 450
#extension GL_GOOGLE_include_directive : require
#include "noise/value.glsl"
#include "noise/hash.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, std430) buffer Out { float values[]; } result;
void main() {
    uvec2 id = gl_GlobalInvocationID.xy;
    result.values[id.y * 64u + id.x] = sb_diffValueNoise(vec2(id) * 0.125);
}
