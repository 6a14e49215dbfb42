/* shadebook/common/constants.glsl: the constants every other file shares.
 * requires: HLSL, shader model 5.0 and later (shadebook export's translation of the GLSL)
 * ref:      IEEE 754 binary32; ESSL 1.00 §4.5.2 (highp range at least 2^-62 .. 2^62)
 */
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

/* shadebook/geometry/triangle_normal.glsl: the normal of a counter-clockwise triangle.
 * use:      float3 sb_triangleNormal(float3 v1, float3 v2, float3 v3)
 * use:      float3 sb_triangleNormalArea(float3 v1, float3 v2, float3 v3)
 * requires: HLSL, shader model 5.0 and later (shadebook export's translation of the GLSL)
 * ref:      the notes §1.2.1 (1.2.1) and (1.2.3)
 * domain:   sb_triangleNormal: v1 [-10, 10]; v2 [-10, 10]; v3 [-10, 10]
 * domain:   sb_triangleNormalArea: v1 [-10, 10]; v2 [-10, 10]; v3 [-10, 10]
 * edges:    sb_triangleNormal: v2 = v1; v3 = v1
 * edges:    sb_triangleNormalArea: v2 = v1
 * offdomain: sb_triangleNormal: a degenerate triangle (|cross| <= 1e-9: collinear or coincident vertices) gives vec3(0), which adds nothing to a vertex-normal sum
 */
#ifndef SHADEBOOK_sb_triangleNormalArea_vec3_vec3_vec3
#define SHADEBOOK_sb_triangleNormalArea_vec3_vec3_vec3
// (1.2.3): unnormalised; its length is twice the triangle's area, so summing these weights
// each face by its area. Points to the side from which v1, v2, v3 run counter-clockwise.
float3 sb_triangleNormalArea(float3 v1, float3 v2, float3 v3) {
    return cross(v2 - v1, v3 - v1);
}
#endif

#ifndef SHADEBOOK_sb_triangleNormal_vec3_vec3_vec3
#define SHADEBOOK_sb_triangleNormal_vec3_vec3_vec3
// (1.2.1): the unit normal.
float3 sb_triangleNormal(float3 v1, float3 v2, float3 v3) {
    return sb_safeNormalize(cross(v2 - v1, v3 - v1), float3(0.0f, 0.0f, 0.0f)); // degenerate: no normal, zero
}
#endif
