/* shadebook/common/constants.glsl: the constants every other file shares.
 * requires: WGSL (shadebook export's translation of the GLSL)
 * ref:      IEEE 754 binary32; ESSL 1.00 §4.5.2 (highp range at least 2^-62 .. 2^62)
 */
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

/* shadebook/geometry/triangle_normal.glsl: the normal of a counter-clockwise triangle.
 * use:      fn sb_triangleNormal(v1: vec3f, v2: vec3f, v3: vec3f) -> vec3f
 * use:      fn sb_triangleNormalArea(v1: vec3f, v2: vec3f, v3: vec3f) -> vec3f
 * requires: WGSL (shadebook export's translation of the GLSL)
 * ref:      the notes §1.2.1 (1.2.1) and (1.2.3)
 * domain:   sb_triangleNormal: v1 [-10, 10]; v2 [-10, 10]; v3 [-10, 10]
 * domain:   sb_triangleNormalArea: v1 [-10, 10]; v2 [-10, 10]; v3 [-10, 10]
 * edges:    sb_triangleNormal: v2 = v1; v3 = v1
 * edges:    sb_triangleNormalArea: v2 = v1
 * offdomain: sb_triangleNormal: a degenerate triangle (|cross| <= 1e-9: collinear or coincident vertices) gives vec3(0), which adds nothing to a vertex-normal sum
 */
// (1.2.3): unnormalised; its length is twice the triangle's area, so summing these weights
// each face by its area. Points to the side from which v1, v2, v3 run counter-clockwise.
fn sb_triangleNormalArea(v1: vec3f, v2: vec3f, v3: vec3f) -> vec3f {
    return cross(v2 - v1, v3 - v1);
}

// (1.2.1): the unit normal.
fn sb_triangleNormal(v1: vec3f, v2: vec3f, v3: vec3f) -> vec3f {
    return sb_safeNormalize3(cross(v2 - v1, v3 - v1), vec3f(0.0)); // degenerate: no normal, zero
}
