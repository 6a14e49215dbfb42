#version 450
#extension GL_GOOGLE_include_directive : require
// Include names written with backslashes, as glslang's own Test/include.vert has them ("inc2\bar.h"):
// both sides take '\' as a folder separator (glslangValidator's DirStackFileIncluder does).
#include "lighting\brdf\fresnel.glsl"
#include "common\math.glsl"

layout(location = 0) in vec3 vNormal;
layout(location = 0) out vec4 outColor;

void main() {
    vec3 n = sb_diffSafeNormalize(vNormal);
    outColor = vec4(sb_diffFresnel(vec3(0.04), n.z), 1.0);
}
