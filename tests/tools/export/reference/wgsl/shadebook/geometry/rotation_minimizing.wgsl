/* shadebook/common/constants.glsl: the constants every other file shares.
 * requires: WGSL (shadebook export's translation of the GLSL)
 * ref:      IEEE 754 binary32; ESSL 1.00 §4.5.2 (highp range at least 2^-62 .. 2^62)
 */
// Floor for squared lengths and pow bases: 1e-18 is a normal float, and still representable
// in the smallest highp range ES 1.00 allows (2^-62 = 2.2e-19), so no GPU flushes it to zero.
const SB_TINY: f32 = 1.0e-18;

/* shadebook/geometry/rotation_minimizing.glsl: rotation-minimising frames along a sampled curve.
 * use:      fn sb_rmfStep(x0: vec3f, t0: vec3f, r0: vec3f, x1: vec3f, t1: vec3f) -> vec3f
 * use:      fn sb_rmfFrame(t: vec3f, r: vec3f) -> mat3x3f
 * requires: WGSL (shadebook export's translation of the GLSL)
 * ref:      Wang, Juettler, Zheng and Liu, Computation of Rotation Minimizing Frames, ACM TOG 27(1), 2008 (double reflection)
 * domain:   sb_rmfStep: x0 [-10, 10]; t0 unit; r0 unit; x1 [-10, 10]; t1 unit
 * domain:   sb_rmfFrame: t unit; r unit
 * edges:    sb_rmfStep: x1 = x0; t1 = t0
 * offdomain: sb_rmfStep: coincident points (|x1 - x0|^2 <= SB_TINY) skip the first reflection, equal tangents the second; r0 not orthogonal to t0 gives an r1 not orthogonal to t1 (finite)
 */
// One step of the double reflection method: the frame (t0, r0) at x0 carried to x1 with tangent
// t1 without twisting about the curve; returns r1 (unit, orthogonal to t1 for unit orthogonal
// input). Unlike the Frenet normal it does not flip at inflection points or spin on straight parts.
// Start with any r0 orthogonal to t0, e.g. the N column of sb_frenetFrame, then step along.
fn sb_rmfStep(x0: vec3f, t0: vec3f, r0: vec3f, x1: vec3f, t1: vec3f) -> vec3f {
    let v1: vec3f = x1 - x0;
    let c1: f32 = dot(v1, v1);
    var rL: vec3f = r0;
    var tL: vec3f = t0;
    if (c1 > SB_TINY) { // reflect (r0, t0) in the plane bisecting x0 x1
        rL = r0 - (2.0 / c1) * dot(v1, r0) * v1;
        tL = t0 - (2.0 / c1) * dot(v1, t0) * v1;
    }
    let v2: vec3f = t1 - tL;
    let c2: f32 = dot(v2, v2);
    if (c2 > SB_TINY) { // reflect again so the reflected tangent lands on t1
        rL = rL - (2.0 / c2) * dot(v2, rL) * v2;
    }
    return rL;
}

// The frame as columns t, r, s = t x r (right-handed like sb_frenetFrame's T, N, B).
fn sb_rmfFrame(t: vec3f, r: vec3f) -> mat3x3f {
    return mat3x3f(t, r, cross(t, r));
}
