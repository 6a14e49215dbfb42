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

/* shadebook/geometry/frenet.glsl: the Frenet frame of a curve from its first and second derivatives.
 * use:      mat3 sb_frenetFrame(vec3 d1, vec3 d2)
 * requires: GLSL 1.10 / ES 1.00 and later
 * targets:  gl110 gl120 gl330 gl450 es100 es300 vk450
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
mat3 sb_frenetFrame(vec3 d1, vec3 d2) {
    // a stationary point (p' = 0) moves off along p''
    // the notes' names: vt = v_tangent, vn = v_normal, vb = v_binormal
    vec3 vt = sb_safeNormalize(d1, sb_safeNormalize(d2, vec3(1.0, 0.0, 0.0)));
    vec3 b = cross(vt, d2);
    vec3 vn;
    vec3 vb;
    if (dot(b, b) > 1.0e-10 * max(dot(d2, d2), SB_TINY)) { // sin(angle(T, p'')) > 1e-5
        vb = b * inversesqrt(dot(b, b));
        vn = cross(vb, vt);
    } else {
        // no curvature (straight piece, inflection point): N from an axis that is never parallel to T
        vec3 up = abs(vt.y) < 0.9 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0);
        vn = normalize(up - dot(up, vt) * vt); // |.| >= sqrt(1 - 0.9^2) = 0.44
        vb = cross(vt, vn);
    }
    return mat3(vt, vn, vb);
}
#endif
