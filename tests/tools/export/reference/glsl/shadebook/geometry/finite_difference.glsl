/* shadebook/common/constants.glsl: the constants every other file shares.
 * requires: GLSL 1.10 / ES 1.00 and later
 * targets:  gl110 gl120 gl330 gl450 es100 es300 vk450
 * ref:      IEEE 754 binary32; ESSL 1.00 §4.5.2 (highp range at least 2^-62 .. 2^62)
 */
#ifndef SB_EPSILON
// Smallest denominator, length or distance treated as non-zero: 1e-6 is about 8 float ULPs of 1,
// so a value below it is rounding noise for unit-scale inputs (attenuation, lengths, det).
#define SB_EPSILON 1.0e-6
#endif

#ifndef SB_TINY
// Floor for squared lengths and pow bases: 1e-18 is a normal float, and still representable
// in the smallest highp range ES 1.00 allows (2^-62 = 2.2e-19), so no GPU flushes it to zero.
#define SB_TINY 1.0e-18
#endif

/* shadebook/common/safe.glsl: normalize and atan that never return NaN.
 * use:      vec3 sb_safeNormalize(vec3 v, vec3 fallback)
 * requires: GLSL 1.10 / ES 1.00 and later
 * targets:  gl110 gl120 gl330 gl450 es100 es300 vk450
 * ref:      GLSL 4.60 §8.4 (normalize of a zero vector and atan(0, 0) are undefined)
 * domain:   sb_safeNormalize: v [-10, 10]; fallback [-1, 1]
 * edges:    sb_safeNormalize: v = 0
 * offdomain: sb_safeNormalize: |v|^2 <= SB_TINY (|v| <= 1e-9) gives fallback
 */
#ifndef SHADEBOOK_sb_safeNormalize_vec3_vec3
#define SHADEBOOK_sb_safeNormalize_vec3_vec3
vec3 sb_safeNormalize(vec3 v, vec3 fallback) {
    float l2 = dot(v, v);
    return l2 > SB_TINY ? v * inversesqrt(l2) : fallback;
}
#endif

/* shadebook/geometry/finite_difference.glsl: tangents and derivatives of a curve from sampled points.
 * use:      vec3 sb_tangentForward(vec3 p, vec3 pNext)
 * use:      vec3 sb_tangentBackward(vec3 pPrev, vec3 p)
 * use:      vec3 sb_tangentCentral(vec3 pPrev, vec3 pNext)
 * use:      vec3 sb_derivativeCentral(vec3 pPrev, vec3 pNext, float h)
 * use:      vec3 sb_secondDerivativeCentral(vec3 pPrev, vec3 p, vec3 pNext, float h)
 * requires: GLSL 1.10 / ES 1.00 and later
 * targets:  gl110 gl120 gl330 gl450 es100 es300 vk450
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
vec3 sb_tangentForward(vec3 p, vec3 pNext) {
    return sb_safeNormalize(pNext - p, vec3(0.0)); // coincident samples: no direction
}
#endif

#ifndef SHADEBOOK_sb_tangentBackward_vec3_vec3
#define SHADEBOOK_sb_tangentBackward_vec3_vec3
// (1.2.8) with (1.2.10): pPrev = p(t - h); error O(h).
vec3 sb_tangentBackward(vec3 pPrev, vec3 p) {
    return sb_safeNormalize(p - pPrev, vec3(0.0));
}
#endif

#ifndef SHADEBOOK_sb_tangentCentral_vec3_vec3
#define SHADEBOOK_sb_tangentCentral_vec3_vec3
// (1.2.8) with the corrected (1.2.11): pPrev = p(t - h), pNext = p(t + h) (the notes' delta/2 is
// h); error O(h^2). The notes sample t + delta/2 twice, so their p2 - p1 is 0 and the tangent 0/0.
vec3 sb_tangentCentral(vec3 pPrev, vec3 pNext) {
    return sb_safeNormalize(pNext - pPrev, vec3(0.0));
}
#endif

#ifndef SHADEBOOK_sb_derivativeCentral_vec3_vec3_float
#define SHADEBOOK_sb_derivativeCentral_vec3_vec3_float
// p'(t) ~ (p(t + h) - p(t - h)) / 2h: not normalised, for sb_frenetFrame; exact for quadratics.
vec3 sb_derivativeCentral(vec3 pPrev, vec3 pNext, float h) {
    float hh = max(abs(h), SB_EPSILON);
    return (pNext - pPrev) / (2.0 * hh);
}
#endif

#ifndef SHADEBOOK_sb_secondDerivativeCentral_vec3_vec3_vec3_float
#define SHADEBOOK_sb_secondDerivativeCentral_vec3_vec3_vec3_float
// p''(t) ~ (p(t - h) - 2 p(t) + p(t + h)) / h^2; exact for cubics.
vec3 sb_secondDerivativeCentral(vec3 pPrev, vec3 p, vec3 pNext, float h) {
    float hh = max(abs(h), SB_EPSILON);
    return (pPrev - 2.0 * p + pNext) / (hh * hh);
}
#endif
