/* shadebook/common/constants.glsl: the constants every other file shares.
 * requires: WGSL (shadebook export's translation of the GLSL)
 * ref:      IEEE 754 binary32; ESSL 1.00 §4.5.2 (highp range at least 2^-62 .. 2^62)
 */
// Smallest denominator, length or distance treated as non-zero: 1e-6 is about 8 float ULPs of 1,
// so a value below it is rounding noise for unit-scale inputs (attenuation, lengths, det).
const SB_EPSILON: f32 = 1.0e-6;

// Floor for squared lengths and pow bases: 1e-18 is a normal float, and still representable
// in the smallest highp range ES 1.00 allows (2^-62 = 2.2e-19), so no GPU flushes it to zero.
const SB_TINY: f32 = 1.0e-18;

/* shadebook/common/safe.glsl: normalize and atan that never return NaN.
 * use:      fn sb_safeNormalize(v: vec3f, fallback: vec3f) -> vec3f
 * requires: WGSL (shadebook export's translation of the GLSL)
 * ref:      GLSL 4.60 §8.4 (normalize of a zero vector and atan(0, 0) are undefined)
 * domain:   sb_safeNormalize: v [-10, 10]; fallback [-1, 1]
 * edges:    sb_safeNormalize: v = 0
 * offdomain: sb_safeNormalize: |v|^2 <= SB_TINY (|v| <= 1e-9) gives fallback
 */
fn sb_safeNormalize3(v: vec3f, fallback: vec3f) -> vec3f {
    let l2: f32 = dot(v, v);
    if (l2 > SB_TINY) {
        return v * inverseSqrt(l2);
    } else {
        return fallback;
    }
}

/* shadebook/geometry/finite_difference.glsl: tangents and derivatives of a curve from sampled points.
 * use:      fn sb_tangentForward(p: vec3f, pNext: vec3f) -> vec3f
 * use:      fn sb_tangentBackward(pPrev: vec3f, p: vec3f) -> vec3f
 * use:      fn sb_tangentCentral(pPrev: vec3f, pNext: vec3f) -> vec3f
 * use:      fn sb_derivativeCentral(pPrev: vec3f, pNext: vec3f, h: f32) -> vec3f
 * use:      fn sb_secondDerivativeCentral(pPrev: vec3f, p: vec3f, pNext: vec3f, h: f32) -> vec3f
 * requires: WGSL (shadebook export's translation of the GLSL)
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
// (1.2.8) with (1.2.9): pNext = p(t + h); error O(h).
fn sb_tangentForward(p: vec3f, pNext: vec3f) -> vec3f {
    return sb_safeNormalize3(pNext - p, vec3f(0.0)); // coincident samples: no direction
}

// (1.2.8) with (1.2.10): pPrev = p(t - h); error O(h).
fn sb_tangentBackward(pPrev: vec3f, p: vec3f) -> vec3f {
    return sb_safeNormalize3(p - pPrev, vec3f(0.0));
}

// (1.2.8) with the corrected (1.2.11): pPrev = p(t - h), pNext = p(t + h) (the notes' delta/2 is
// h); error O(h^2). The notes sample t + delta/2 twice, so their p2 - p1 is 0 and the tangent 0/0.
fn sb_tangentCentral(pPrev: vec3f, pNext: vec3f) -> vec3f {
    return sb_safeNormalize3(pNext - pPrev, vec3f(0.0));
}

// p'(t) ~ (p(t + h) - p(t - h)) / 2h: not normalised, for sb_frenetFrame; exact for quadratics.
fn sb_derivativeCentral(pPrev: vec3f, pNext: vec3f, h: f32) -> vec3f {
    let hh: f32 = max(abs(h), SB_EPSILON);
    return (pNext - pPrev) / (2.0 * hh);
}

// p''(t) ~ (p(t - h) - 2 p(t) + p(t + h)) / h^2; exact for cubics.
fn sb_secondDerivativeCentral(pPrev: vec3f, p: vec3f, pNext: vec3f, h: f32) -> vec3f {
    let hh: f32 = max(abs(h), SB_EPSILON);
    return (pPrev - 2.0 * p + pNext) / (hh * hh);
}
