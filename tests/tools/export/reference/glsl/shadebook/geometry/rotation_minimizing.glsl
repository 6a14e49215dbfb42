/* shadebook/common/constants.glsl: the constants every other file shares.
 * requires: GLSL 1.10 / ES 1.00 and later
 * targets:  gl110 gl120 gl330 gl450 es100 es300 vk450
 * ref:      IEEE 754 binary32; ESSL 1.00 §4.5.2 (highp range at least 2^-62 .. 2^62)
 */
#ifndef SB_TINY
// Floor for squared lengths and pow bases: 1e-18 is a normal float, and still representable
// in the smallest highp range ES 1.00 allows (2^-62 = 2.2e-19), so no GPU flushes it to zero.
#define SB_TINY 1.0e-18
#endif

/* shadebook/geometry/rotation_minimizing.glsl: rotation-minimising frames along a sampled curve.
 * use:      vec3 sb_rmfStep(vec3 x0, vec3 t0, vec3 r0, vec3 x1, vec3 t1)
 * use:      mat3 sb_rmfFrame(vec3 t, vec3 r)
 * requires: GLSL 1.10 / ES 1.00 and later
 * targets:  gl110 gl120 gl330 gl450 es100 es300 vk450
 * ref:      Wang, Juettler, Zheng and Liu, Computation of Rotation Minimizing Frames, ACM TOG 27(1), 2008 (double reflection)
 * domain:   sb_rmfStep: x0 [-10, 10]; t0 unit; r0 unit; x1 [-10, 10]; t1 unit
 * domain:   sb_rmfFrame: t unit; r unit
 * edges:    sb_rmfStep: x1 = x0; t1 = t0
 * offdomain: sb_rmfStep: coincident points (|x1 - x0|^2 <= SB_TINY) skip the first reflection, equal tangents the second; r0 not orthogonal to t0 gives an r1 not orthogonal to t1 (finite)
 */
#ifndef SHADEBOOK_sb_rmfStep_vec3_vec3_vec3_vec3_vec3
#define SHADEBOOK_sb_rmfStep_vec3_vec3_vec3_vec3_vec3
// One step of the double reflection method: the frame (t0, r0) at x0 carried to x1 with tangent
// t1 without twisting about the curve; returns r1 (unit, orthogonal to t1 for unit orthogonal
// input). Unlike the Frenet normal it does not flip at inflection points or spin on straight parts.
// Start with any r0 orthogonal to t0, e.g. the N column of sb_frenetFrame, then step along.
vec3 sb_rmfStep(vec3 x0, vec3 t0, vec3 r0, vec3 x1, vec3 t1) {
    vec3 v1 = x1 - x0;
    float c1 = dot(v1, v1);
    vec3 rL = r0;
    vec3 tL = t0;
    if (c1 > SB_TINY) { // reflect (r0, t0) in the plane bisecting x0 x1
        rL = r0 - (2.0 / c1) * dot(v1, r0) * v1;
        tL = t0 - (2.0 / c1) * dot(v1, t0) * v1;
    }
    vec3 v2 = t1 - tL;
    float c2 = dot(v2, v2);
    if (c2 > SB_TINY) { // reflect again so the reflected tangent lands on t1
        rL = rL - (2.0 / c2) * dot(v2, rL) * v2;
    }
    return rL;
}
#endif

#ifndef SHADEBOOK_sb_rmfFrame_vec3_vec3
#define SHADEBOOK_sb_rmfFrame_vec3_vec3
// The frame as columns t, r, s = t x r (right-handed like sb_frenetFrame's T, N, B).
mat3 sb_rmfFrame(vec3 t, vec3 r) {
    return mat3(t, r, cross(t, r));
}
#endif
