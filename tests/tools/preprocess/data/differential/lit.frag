#version 450
#extension GL_GOOGLE_include_directive : require
// A lit fragment shader: four levels of includes, shared files re-included through guards.
#include "lighting/phong.glsl"
#include "lighting/brdf/fresnel.glsl"
#include "common/math.glsl"

layout(location = 0) in vec3 vNormal;
layout(location = 1) in vec3 vView;
layout(location = 0) out vec4 outColor;
layout(set = 0, binding = 0) uniform Light { vec3 dir; vec3 f0; float shininess; } light;

void main() {
    vec3 n = sb_diffSafeNormalize(vNormal);
    float s = sb_diffPhong(n, light.dir, vView, light.shininess);
    outColor = vec4(sb_diffFresnel(light.f0, dot(n, vView)) * s, 1.0);
}
