/* shadebook/common/constants.glsl: the constants every other file shares.
 * requires: HLSL, shader model 5.0 and later (shadebook export's translation of the GLSL)
 * ref:      IEEE 754 binary32; ESSL 1.00 §4.5.2 (highp range at least 2^-62 .. 2^62)
 */
#ifndef SB_TINY
// Floor for squared lengths and pow bases: 1e-18 is a normal float, and still representable
// in the smallest highp range ES 1.00 allows (2^-62 = 2.2e-19), so no GPU flushes it to zero.
#define SB_TINY 1.0e-18f
#endif

/* shadebook/geometry/rotation_minimizing.glsl: rotation-minimising frames along a sampled curve.
 * use:      float3 sb_rmfStep(float3 x0, float3 t0, float3 r0, float3 x1, float3 t1)
 * use:      float3x3 sb_rmfFrame(float3 t, float3 r)
 * requires: HLSL, shader model 5.0 and later (shadebook export's translation of the GLSL)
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
float3 sb_rmfStep(float3 x0, float3 t0, float3 r0, float3 x1, float3 t1) {
    float3 v1 = x1 - x0;
    float c1 = dot(v1, v1);
    float3 rL = r0;
    float3 tL = t0;
    if (c1 > SB_TINY) { // reflect (r0, t0) in the plane bisecting x0 x1
        rL = r0 - (2.0f / c1) * dot(v1, r0) * v1;
        tL = t0 - (2.0f / c1) * dot(v1, t0) * v1;
    }
    float3 v2 = t1 - tL;
    float c2 = dot(v2, v2);
    if (c2 > SB_TINY) { // reflect again so the reflected tangent lands on t1
        rL = rL - (2.0f / c2) * dot(v2, rL) * v2;
    }
    return rL;
}
#endif

#ifndef SHADEBOOK_sb_rmfFrame_vec3_vec3
#define SHADEBOOK_sb_rmfFrame_vec3_vec3
// The frame as columns t, r, s = t x r (right-handed like sb_frenetFrame's T, N, B).
// HLSL: a matrix here is GLSL's with each GLSL column an HLSL row (m[i] is column i in both), so
// GLSL's m * v is mul(v, m) in HLSL, v * m is mul(m, v), and m * n is mul(n, m).
float3x3 sb_rmfFrame(float3 t, float3 r) {
    return float3x3(t, r, cross(t, r));
}
#endif
