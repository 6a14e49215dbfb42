/* shadebook/lighting/phong_model.glsl: the whole Phong lighting equation for one light, in eye space.
 * use:      struct sb_Light { vec4 position; vec4 ambient; vec4 diffuse; vec4 specular; vec3 spotDirection; float spotExponent; float spotCosCutoff; float constantAttenuation; float linearAttenuation; float quadraticAttenuation; }
 * use:      struct sb_Material { vec4 emission; vec4 ambient; vec4 diffuse; vec4 specular; float shininess; }
 * use:      vec3 sb_phongLight(sb_Light light, sb_Material material, vec3 position, vec3 N)
 * use:      vec3 sb_blinnPhongLight(sb_Light light, sb_Material material, vec3 position, vec3 N)
 * use:      vec4 sb_phongShade(sb_Light light, sb_Material material, vec4 sceneAmbient, vec3 position, vec3 N)
 * use:      vec4 sb_blinnPhongShade(sb_Light light, sb_Material material, vec4 sceneAmbient, vec3 position, vec3 N)
 * requires: GLSL 1.10 / ES 1.00 and later
 * targets:  gl110 gl120 gl330 gl450 es100 es300 vk450
 * ref:      the notes §3.1, §3.2 (3.2.1) to (3.2.9), (3.2.2) corrected; OpenGL 2.1 spec §2.14.1 (equation 2.4)
 * mirror:   harness/reference/shadebook/lighting/phong_model.hpp
 * summary:  sb_phongLight: one light's ambient, diffuse and Phong specular terms, attenuated and spot-limited
 * summary:  sb_blinnPhongLight: one light's ambient, diffuse and Blinn-Phong specular terms, attenuated and spot-limited
 * summary:  sb_phongShade: the whole Phong equation (3.2.1) for one light: emission, scene ambient, the light's terms
 * summary:  sb_blinnPhongShade: the whole lighting equation (3.2.1) for one light with the Blinn-Phong specular term
 * domain:   sb_phongLight: light.position [-10, 10]; light.ambient [0, 1]; light.diffuse [0, 1]; light.specular [0, 1]; light.spotDirection unit; light.spotExponent [0, 128]; light.spotCosCutoff [-1, 1]; light.constantAttenuation [0, 10]; light.linearAttenuation [0, 10]; light.quadraticAttenuation [0, 10]; material.emission [0, 1]; material.ambient [0, 1]; material.diffuse [0, 1]; material.specular [0, 1]; material.shininess [0, 128]; position [-10, 10]; N unit
 * domain:   sb_blinnPhongLight: light.position [-10, 10]; light.ambient [0, 1]; light.diffuse [0, 1]; light.specular [0, 1]; light.spotDirection unit; light.spotExponent [0, 128]; light.spotCosCutoff [-1, 1]; light.constantAttenuation [0, 10]; light.linearAttenuation [0, 10]; light.quadraticAttenuation [0, 10]; material.emission [0, 1]; material.ambient [0, 1]; material.diffuse [0, 1]; material.specular [0, 1]; material.shininess [0, 128]; position [-10, 10]; N unit
 * domain:   sb_phongShade: light.position [-10, 10]; light.ambient [0, 1]; light.diffuse [0, 1]; light.specular [0, 1]; light.spotDirection unit; light.spotExponent [0, 128]; light.spotCosCutoff [-1, 1]; light.constantAttenuation [0, 10]; light.linearAttenuation [0, 10]; light.quadraticAttenuation [0, 10]; material.emission [0, 1]; material.ambient [0, 1]; material.diffuse [0, 1]; material.specular [0, 1]; material.shininess [0, 128]; sceneAmbient [0, 1]; position [-10, 10]; N unit
 * domain:   sb_blinnPhongShade: light.position [-10, 10]; light.ambient [0, 1]; light.diffuse [0, 1]; light.specular [0, 1]; light.spotDirection unit; light.spotExponent [0, 128]; light.spotCosCutoff [-1, 1]; light.constantAttenuation [0, 10]; light.linearAttenuation [0, 10]; light.quadraticAttenuation [0, 10]; material.emission [0, 1]; material.ambient [0, 1]; material.diffuse [0, 1]; material.specular [0, 1]; material.shininess [0, 128]; sceneAmbient [0, 1]; position [-10, 10]; N unit
 * edges:    sb_phongLight: light.position.w = 0; light.spotCosCutoff = -1; light.constantAttenuation = 0; light.linearAttenuation = 0; light.quadraticAttenuation = 0; N = 0
 * edges:    sb_blinnPhongLight: light.position.w = 0; light.spotCosCutoff = -1; light.constantAttenuation = 0; N = 0
 * edges:    sb_phongShade: light.position.w = 0; light.spotCosCutoff = -1; position = 0; N = 0
 * edges:    sb_blinnPhongShade: light.position.w = 0; light.spotCosCutoff = -1; position = 0; N = 0
 * ops:      sb_phongLight: div 7, add 20, mul 24, dot 6, inversesqrt 3, length 1, max 4, reflect 1, pow(material.shininess) 1, pow(light.spotExponent) 1, min 2
 * ops:      sb_blinnPhongLight: div 7, add 23, mul 27, dot 7, inversesqrt 4, length 1, max 4, pow(material.shininess) 1, pow(light.spotExponent) 1, min 2
 * ops:      sb_phongShade: div 7, add 26, mul 27, dot 6, inversesqrt 3, length 1, max 4, reflect 1, pow(material.shininess) 1, pow(light.spotExponent) 1, min 2
 * ops:      sb_blinnPhongShade: div 7, add 29, mul 30, dot 7, inversesqrt 4, length 1, max 4, pow(material.shininess) 1, pow(light.spotExponent) 1, min 2
 * offdomain: sb_phongLight: N need not be unit (it is normalised; a zero N lights only the ambient term); directional lights (|position.w| <= SB_EPSILON) are not attenuated; a light at the point itself gives L = 0 (ambient only); all-zero attenuation coefficients give the finite 1/SB_EPSILON
 * offdomain: sb_blinnPhongLight: as sb_phongLight
 * offdomain: sb_phongShade: as sb_phongLight; the eye at the point (position = 0) takes V = +z
 * offdomain: sb_blinnPhongShade: as sb_phongShade
 */
#ifndef SB_LIGHTING_PHONG_MODEL_GLSL
#define SB_LIGHTING_PHONG_MODEL_GLSL

#include "shadebook/common/safe.glsl"
#include "shadebook/lighting/attenuation.glsl"
#include "shadebook/lighting/blinn_phong.glsl"
#include "shadebook/lighting/lambert.glsl"
#include "shadebook/lighting/light_vector.glsl"
#include "shadebook/lighting/phong.glsl"

// The fields of gl_LightSourceParameters, in eye space. position.w = 0: directional light
// (xyz points towards it); spotCosCutoff = -1: no spot cone (OpenGL's 180 degree cutoff).
struct sb_Light {
    vec4 position;
    vec4 ambient;
    vec4 diffuse;
    vec4 specular;
    vec3 spotDirection;
    float spotExponent;
    float spotCosCutoff;
    float constantAttenuation;
    float linearAttenuation;
    float quadraticAttenuation;
};

// The fields of gl_MaterialParameters. The notes' equation has no emission: leave it 0 for it.
struct sb_Material {
    vec4 emission;
    vec4 ambient;
    vec4 diffuse;
    vec4 specular;
    float shininess;
};

// One light's share: attenuation (3.1.1) times spot (3.1.2) times
// A_l A_m + D_l D_m max(<N, L>, 0) + S_l S_m spec (3.2.2 light part, 3.2.3, 3.2.5 or 3.2.8).
// The notes do not say which terms attenuation and spot scale; as in OpenGL, all three of the
// light's terms, its ambient included (the scene's ambient is not scaled).
vec3 sb_phongModel_light(sb_Light light, sb_Material material, vec3 position, vec3 N, bool blinn) {
    vec3 n = sb_safeNormalize(N, vec3(0.0)); // interpolated normals are not unit
    vec3 L = sb_lightVector(light.position, position);
    vec3 V = sb_viewVector(position);
    float att = sb_isDirectional(light.position)
        ? 1.0
        : sb_attenuation(sb_lightDistance(light.position, position), light.constantAttenuation,
                         light.linearAttenuation, light.quadraticAttenuation);
    float spot = sb_spotFactor(L, light.spotDirection, light.spotExponent, light.spotCosCutoff);
    float spec = blinn ? sb_blinnPhong(n, L, V, material.shininess) : sb_phong(n, L, V, material.shininess);
    return (att * spot) * (light.ambient.rgb * material.ambient.rgb
                           + light.diffuse.rgb * material.diffuse.rgb * sb_lambert(n, L)
                           + light.specular.rgb * material.specular.rgb * spec);
}

vec3 sb_phongLight(sb_Light light, sb_Material material, vec3 position, vec3 N) {
    return sb_phongModel_light(light, material, position, N, false);
}

vec3 sb_blinnPhongLight(sb_Light light, sb_Material material, vec3 position, vec3 N) {
    return sb_phongModel_light(light, material, position, N, true);
}

// (3.2.1) for one light: emission + A_s A_m + the light's share, with A_s the scene's ambient
// colour (gl_LightModel.ambient). The notes' A_s = gl_FrontLightModelProduct.sceneColor is
// already e_cm + A_s A_m: multiplying it by A_m again applies the material twice. The alpha is
// the material's diffuse alpha, as in OpenGL (summing RGBA terms would add up the alphas).
// For several lights add sb_phongLight of the others to the rgb.
vec4 sb_phongShade(sb_Light light, sb_Material material, vec4 sceneAmbient, vec3 position, vec3 N) {
    vec3 rgb = material.emission.rgb + sceneAmbient.rgb * material.ambient.rgb
             + sb_phongLight(light, material, position, N);
    return vec4(rgb, material.diffuse.a);
}

vec4 sb_blinnPhongShade(sb_Light light, sb_Material material, vec4 sceneAmbient, vec3 position, vec3 N) {
    vec3 rgb = material.emission.rgb + sceneAmbient.rgb * material.ambient.rgb
             + sb_blinnPhongLight(light, material, position, N);
    return vec4(rgb, material.diffuse.a);
}

#endif
