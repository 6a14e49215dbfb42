/* shadebook/common/constants.glsl: the constants every other file shares.
 * requires: HLSL, shader model 5.0 and later (shadebook export's translation of the GLSL)
 * ref:      IEEE 754 binary32; ESSL 1.00 §4.5.2 (highp range at least 2^-62 .. 2^62)
 */
#ifndef SB_EPSILON
// Smallest denominator, length or distance treated as non-zero: 1e-6 is about 8 float ULPs of 1,
// so a value below it is rounding noise for unit-scale inputs (attenuation, lengths, det).
#define SB_EPSILON 1.0e-6f
#endif

#ifndef SB_TINY
// Floor for squared lengths and pow bases: 1e-18 is a normal float, and still representable
// in the smallest highp range ES 1.00 allows (2^-62 = 2.2e-19), so no GPU flushes it to zero.
#define SB_TINY 1.0e-18f
#endif

/* shadebook/common/safe.glsl: normalize and atan that never return NaN.
 * use:      float3 sb_safeNormalize(float3 v, float3 fallback)
 * requires: HLSL, shader model 5.0 and later (shadebook export's translation of the GLSL)
 * ref:      GLSL 4.60 §8.4 (normalize of a zero vector and atan(0, 0) are undefined)
 * domain:   sb_safeNormalize: v [-10, 10]; fallback [-1, 1]
 * edges:    sb_safeNormalize: v = 0
 * offdomain: sb_safeNormalize: |v|^2 <= SB_TINY (|v| <= 1e-9) gives fallback
 */
#ifndef SHADEBOOK_sb_safeNormalize_vec3_vec3
#define SHADEBOOK_sb_safeNormalize_vec3_vec3
float3 sb_safeNormalize(float3 v, float3 fallback) {
    float l2 = dot(v, v);
    return l2 > SB_TINY ? v * rsqrt(l2) : fallback;
}
#endif

/* shadebook/lighting/light_vector.glsl: the light and view vectors of a point in eye space, for point and directional lights.
 * use:      bool sb_isDirectional(float4 lightPosition)
 * use:      float3 sb_lightVector(float4 lightPosition, float3 position)
 * use:      float sb_lightDistance(float4 lightPosition, float3 position)
 * use:      float3 sb_viewVector(float3 position)
 * requires: HLSL, shader model 5.0 and later (shadebook export's translation of the GLSL)
 * ref:      the notes §3.1.3, §3.2 (3.2.4), (3.2.7) corrected; OpenGL 2.1 spec §2.14.1
 * domain:   sb_isDirectional: lightPosition [-10, 10]
 * domain:   sb_lightVector: lightPosition [-10, 10]; position [-10, 10]
 * domain:   sb_lightDistance: lightPosition [-10, 10]; position [-10, 10]
 * domain:   sb_viewVector: position [-10, 10]
 * edges:    sb_lightVector: lightPosition.w = 0
 * edges:    sb_lightDistance: lightPosition.w = 0
 * edges:    sb_viewVector: position = 0
 * offdomain: sb_lightVector: |w| <= SB_EPSILON counts as directional (w = 0); a light at the point itself gives vec3(0)
 * offdomain: sb_lightDistance: directional lights give 0
 * offdomain: sb_viewVector: the eye itself (position = 0) gives vec3(0, 0, 1), the direction back along OpenGL's view axis
 * corrects:  the notes' §3.2, (3.2.7), the view vector (correction 11 in glsl/README.md)
 */
#ifndef SHADEBOOK_sb_isDirectional_vec4
#define SHADEBOOK_sb_isDirectional_vec4
// (3.1.3): a light position with w = 0 is a direction, the light infinitely far away.
bool sb_isDirectional(float4 lightPosition) {
    return abs(lightPosition.w) <= SB_EPSILON;
}
#endif

#ifndef SHADEBOOK_sb_lightVector_vec4_vec3
#define SHADEBOOK_sb_lightVector_vec4_vec3
// (3.2.4): L = (l - v) / |l - v|, from the point v to the light at l = xyz / w; for a
// directional light L = xyz / |xyz|, the same at every point (OpenGL's convention: the
// position of a directional light is the direction towards it).
float3 sb_lightVector(float4 lightPosition, float3 position) {
    float3 toLight = sb_isDirectional(lightPosition) ? lightPosition.xyz
                                                   : lightPosition.xyz / lightPosition.w - position;
    return sb_safeNormalize(toLight, float3(0.0f, 0.0f, 0.0f)); // light at the point: no direction
}
#endif

#ifndef SHADEBOOK_sb_lightDistance_vec4_vec3
#define SHADEBOOK_sb_lightDistance_vec4_vec3
// d in (3.1.1): |l - v|; 0 for a directional light (its attenuation is 1).
float sb_lightDistance(float4 lightPosition, float3 position) {
    return sb_isDirectional(lightPosition) ? 0.0f : length(lightPosition.xyz / lightPosition.w - position);
}
#endif

#ifndef SHADEBOOK_sb_viewVector_vec3
#define SHADEBOOK_sb_viewVector_vec3
// (3.2.7) corrected: in eye space the eye is at the origin, so V = (0 - v) / |0 - v| = -v / |v|.
// The notes' V = -(-v) / |-v| = v / |v| points from the eye to the surface.
float3 sb_viewVector(float3 position) {
    return sb_safeNormalize(-position, float3(0.0f, 0.0f, 1.0f));
}
#endif
