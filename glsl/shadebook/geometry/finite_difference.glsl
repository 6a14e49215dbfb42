/* shadebook/geometry/finite_difference.glsl: tangents and derivatives of a curve from sampled points.
 * use:      vec3 sb_tangentForward(vec3 p, vec3 pNext)
 * use:      vec3 sb_tangentBackward(vec3 pPrev, vec3 p)
 * use:      vec3 sb_tangentCentral(vec3 pPrev, vec3 pNext)
 * use:      vec3 sb_derivativeCentral(vec3 pPrev, vec3 pNext, float h)
 * use:      vec3 sb_secondDerivativeCentral(vec3 pPrev, vec3 p, vec3 pNext, float h)
 * requires: GLSL 1.10 / ES 1.00 and later
 * targets:  gl110 gl120 gl330 gl450 es100 es300 vk450
 * ref:      the notes §1.2.3 (1.2.8) to (1.2.11), (1.2.11) corrected
 * mirror:   harness/reference/shadebook/geometry/finite_difference.hpp
 * summary:  sb_tangentForward: unit tangent from the forward difference p(t + h) - p(t) (1.2.8), (1.2.9)
 * summary:  sb_tangentBackward: unit tangent from the backward difference p(t) - p(t - h) (1.2.8), (1.2.10)
 * summary:  sb_tangentCentral: unit tangent from the central difference p(t + h) - p(t - h): the notes' (1.2.11) corrected
 * summary:  sb_derivativeCentral: first derivative p'(t) by central differences, not normalised
 * summary:  sb_secondDerivativeCentral: second derivative p''(t) by central differences
 * domain:   sb_tangentForward: p [-10, 10]; pNext [-10, 10]
 * domain:   sb_tangentBackward: pPrev [-10, 10]; p [-10, 10]
 * domain:   sb_tangentCentral: pPrev [-10, 10]; pNext [-10, 10]
 * domain:   sb_derivativeCentral: pPrev [-10, 10]; pNext [-10, 10]; h [0.001, 1]
 * domain:   sb_secondDerivativeCentral: pPrev [-10, 10]; p [-10, 10]; pNext [-10, 10]; h [0.001, 1]
 * edges:    sb_tangentForward: pNext = p
 * edges:    sb_tangentBackward: p = pPrev
 * edges:    sb_tangentCentral: pNext = pPrev
 * ops:      sb_tangentForward: add 3, dot 1, inversesqrt 1, mul 3
 * ops:      sb_tangentBackward: add 3, dot 1, inversesqrt 1, mul 3
 * ops:      sb_tangentCentral: add 3, dot 1, inversesqrt 1, mul 3
 * ops:      sb_derivativeCentral: add 3, abs 1, max 1, mul 4, div 1
 * ops:      sb_secondDerivativeCentral: add 6, abs 1, max 1, mul 6, div 1
 * offdomain: sb_tangentForward: coincident points give vec3(0)
 * offdomain: sb_tangentBackward: coincident points give vec3(0)
 * offdomain: sb_tangentCentral: coincident points give vec3(0)
 * offdomain: sb_derivativeCentral: |h| < SB_EPSILON (h = 0) divides by SB_EPSILON instead (finite)
 * offdomain: sb_secondDerivativeCentral: |h| < SB_EPSILON divides by SB_EPSILON^2 instead (finite)
 */
#ifndef SB_GEOMETRY_FINITE_DIFFERENCE_GLSL
#define SB_GEOMETRY_FINITE_DIFFERENCE_GLSL

#include "shadebook/common/safe.glsl"

// (1.2.8) with (1.2.9): pNext = p(t + h); error O(h).
vec3 sb_tangentForward(vec3 p, vec3 pNext) {
    return sb_safeNormalize(pNext - p, vec3(0.0)); // coincident samples: no direction
}

// (1.2.8) with (1.2.10): pPrev = p(t - h); error O(h).
vec3 sb_tangentBackward(vec3 pPrev, vec3 p) {
    return sb_safeNormalize(p - pPrev, vec3(0.0));
}

// (1.2.8) with the corrected (1.2.11): pPrev = p(t - h), pNext = p(t + h) (the notes' delta/2 is
// h); error O(h^2). The notes sample t + delta/2 twice, so their p2 - p1 is 0 and the tangent 0/0.
vec3 sb_tangentCentral(vec3 pPrev, vec3 pNext) {
    return sb_safeNormalize(pNext - pPrev, vec3(0.0));
}

// p'(t) ~ (p(t + h) - p(t - h)) / 2h: not normalised, for sb_frenetFrame; exact for quadratics.
vec3 sb_derivativeCentral(vec3 pPrev, vec3 pNext, float h) {
    float hh = max(abs(h), SB_EPSILON);
    return (pNext - pPrev) / (2.0 * hh);
}

// p''(t) ~ (p(t - h) - 2 p(t) + p(t + h)) / h^2; exact for cubics.
vec3 sb_secondDerivativeCentral(vec3 pPrev, vec3 p, vec3 pNext, float h) {
    float hh = max(abs(h), SB_EPSILON);
    return (pPrev - 2.0 * p + pNext) / (hh * hh);
}

#endif
