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

/* shadebook/geometry/finite_difference.glsl: tangents and derivatives of a curve from sampled points.
 * use:      float3 sb_tangentForward(float3 p, float3 pNext)
 * use:      float3 sb_tangentBackward(float3 pPrev, float3 p)
 * use:      float3 sb_tangentCentral(float3 pPrev, float3 pNext)
 * use:      float3 sb_derivativeCentral(float3 pPrev, float3 pNext, float h)
 * use:      float3 sb_secondDerivativeCentral(float3 pPrev, float3 p, float3 pNext, float h)
 * requires: HLSL, shader model 5.0 and later (shadebook export's translation of the GLSL)
 * ref:      the notes §1.2.3 (1.2.8) to (1.2.11), (1.2.11) corrected
 * domain:   sb_tangentForward: p [-10, 10]; pNext [-10, 10]
 * domain:   sb_tangentBackward: pPrev [-10, 10]; p [-10, 10]
 * domain:   sb_tangentCentral: pPrev [-10, 10]; pNext [-10, 10]
 * domain:   sb_derivativeCentral: pPrev [-10, 10]; pNext [-10, 10]; h [0.001, 1]
 * domain:   sb_secondDerivativeCentral: pPrev [-10, 10]; p [-10, 10]; pNext [-10, 10]; h [0.001, 1]
 * edges:    sb_tangentForward: pNext = p
 * edges:    sb_tangentBackward: p = pPrev
 * edges:    sb_tangentCentral: pNext = pPrev
 * offdomain: sb_tangentForward: coincident points give vec3(0)
 * offdomain: sb_tangentBackward: coincident points give vec3(0)
 * offdomain: sb_tangentCentral: coincident points give vec3(0)
 * offdomain: sb_derivativeCentral: |h| < SB_EPSILON (h = 0) divides by SB_EPSILON instead (finite)
 * offdomain: sb_secondDerivativeCentral: |h| < SB_EPSILON divides by SB_EPSILON^2 instead (finite)
 * corrects:  the notes' §1.2.3, (1.2.11), central differences (correction 7 in glsl/README.md)
 */
#ifndef SHADEBOOK_sb_tangentForward_vec3_vec3
#define SHADEBOOK_sb_tangentForward_vec3_vec3
// (1.2.8) with (1.2.9): pNext = p(t + h); error O(h).
float3 sb_tangentForward(float3 p, float3 pNext) {
    return sb_safeNormalize(pNext - p, float3(0.0f, 0.0f, 0.0f)); // coincident samples: no direction
}
#endif

#ifndef SHADEBOOK_sb_tangentBackward_vec3_vec3
#define SHADEBOOK_sb_tangentBackward_vec3_vec3
// (1.2.8) with (1.2.10): pPrev = p(t - h); error O(h).
float3 sb_tangentBackward(float3 pPrev, float3 p) {
    return sb_safeNormalize(p - pPrev, float3(0.0f, 0.0f, 0.0f));
}
#endif

#ifndef SHADEBOOK_sb_tangentCentral_vec3_vec3
#define SHADEBOOK_sb_tangentCentral_vec3_vec3
// (1.2.8) with the corrected (1.2.11): pPrev = p(t - h), pNext = p(t + h) (the notes' delta/2 is
// h); error O(h^2). The notes sample t + delta/2 twice, so their p2 - p1 is 0 and the tangent 0/0.
float3 sb_tangentCentral(float3 pPrev, float3 pNext) {
    return sb_safeNormalize(pNext - pPrev, float3(0.0f, 0.0f, 0.0f));
}
#endif

#ifndef SHADEBOOK_sb_derivativeCentral_vec3_vec3_float
#define SHADEBOOK_sb_derivativeCentral_vec3_vec3_float
// p'(t) ~ (p(t + h) - p(t - h)) / 2h: not normalised, for sb_frenetFrame; exact for quadratics.
float3 sb_derivativeCentral(float3 pPrev, float3 pNext, float h) {
    float hh = max(abs(h), SB_EPSILON);
    return (pNext - pPrev) / (2.0f * hh);
}
#endif

#ifndef SHADEBOOK_sb_secondDerivativeCentral_vec3_vec3_vec3_float
#define SHADEBOOK_sb_secondDerivativeCentral_vec3_vec3_vec3_float
// p''(t) ~ (p(t - h) - 2 p(t) + p(t + h)) / h^2; exact for cubics.
float3 sb_secondDerivativeCentral(float3 pPrev, float3 p, float3 pNext, float h) {
    float hh = max(abs(h), SB_EPSILON);
    return (pPrev - 2.0f * p + pNext) / (hh * hh);
}
#endif
