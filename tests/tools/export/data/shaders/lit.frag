#version 450
// A shader as an engine has it: whole families included, a few functions used.
#include "shadebook/lighting.glsl"
#include "shadebook/transform.glsl"
#include "shadebook/interpolation.glsl"

layout(location = 0) in vec3 vNormal;
layout(location = 1) in vec3 vPosition;
layout(location = 2) in vec2 vUv;
layout(location = 0) out vec4 color;

layout(std140, binding = 0) uniform Scene {
    sb_Light light;
    sb_Material material;
    vec4 ambient;
    vec4 orientation;
    float fade;
} scene;

void main() {
    vec3 N = sb_quatRotate(scene.orientation, sb_safeNormalize(vNormal, vec3(0.0, 0.0, 1.0)));
    vec4 lit = sb_blinnPhongShade(scene.light, scene.material, scene.ambient, vPosition, N);
    float edge = sb_smoothstep(0.0, 1.0, vUv.x);
    color = vec4(lit.rgb * edge + sb_lerp(vec3(0.0), vec3(SB_EPSILON), scene.fade), lit.a);
}
