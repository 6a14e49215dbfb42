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

/* shadebook/geometry/frenet.glsl: the Frenet frame of a curve from its first and second derivatives.
 * use:      float3x3 sb_frenetFrame(float3 d1, float3 d2)
 * requires: HLSL, shader model 5.0 and later (shadebook export's translation of the GLSL)
 * ref:      the notes §1.2.3 (1.2.4) to (1.2.7), corrected; do Carmo, Differential Geometry of Curves and Surfaces, §1-5
 * domain:   sb_frenetFrame: d1 [-10, 10]; d2 [-10, 10]
 * edges:    sb_frenetFrame: d2 = 0; d2 = d1; d2 = -d1; d1 = 0
 * offdomain: sb_frenetFrame: where the curvature vanishes (d2 = 0 or parallel to d1 within sin 1e-5) N is the y axis made orthogonal to T (the x axis when |T.y| >= 0.9); d1 = 0 takes T from d2, both zero take T = x; the result is always orthonormal and right-handed
 * corrects:  the notes' §1.2.3, (1.2.5) and (1.2.6), the Frenet normal (correction 4 in glsl/README.md)
 * corrects:  the notes' §1.2.3, inflection points (correction 5 in glsl/README.md)
 */
#ifndef SHADEBOOK_sb_frenetFrame_vec3_vec3
#define SHADEBOOK_sb_frenetFrame_vec3_vec3
// Columns T, N, B with T = p'/|p'|, B = p' x p'' / |p' x p''|, N = B x T: orthonormal, T x N = B.
// (The notes' (1.2.5) T x p''/|p''| is along B, not N, and has length sin(angle(p', p'')).)
// HLSL: a matrix here is GLSL's with each GLSL column an HLSL row (m[i] is column i in both), so
// GLSL's m * v is mul(v, m) in HLSL, v * m is mul(m, v), and m * n is mul(n, m).
float3x3 sb_frenetFrame(float3 d1, float3 d2) {
    // a stationary point (p' = 0) moves off along p''
    // the notes' names: vt = v_tangent, vn = v_normal, vb = v_binormal
    float3 vt = sb_safeNormalize(d1, sb_safeNormalize(d2, float3(1.0f, 0.0f, 0.0f)));
    float3 b = cross(vt, d2);
    float3 vn;
    float3 vb;
    if (dot(b, b) > 1.0e-10f * max(dot(d2, d2), SB_TINY)) { // sin(angle(T, p'')) > 1e-5
        vb = b * rsqrt(dot(b, b));
        vn = cross(vb, vt);
    } else {
        // no curvature (straight piece, inflection point): N from an axis that is never parallel to T
        float3 up = abs(vt.y) < 0.9f ? float3(0.0f, 1.0f, 0.0f) : float3(1.0f, 0.0f, 0.0f);
        vn = normalize(up - dot(up, vt) * vt); // |.| >= sqrt(1 - 0.9^2) = 0.44
        vb = cross(vt, vn);
    }
    return float3x3(vt, vn, vb);
}
#endif
