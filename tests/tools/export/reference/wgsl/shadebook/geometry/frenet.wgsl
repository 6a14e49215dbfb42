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

/* shadebook/geometry/frenet.glsl: the Frenet frame of a curve from its first and second derivatives.
 * use:      fn sb_frenetFrame(d1: vec3f, d2: vec3f) -> mat3x3f
 * requires: WGSL (shadebook export's translation of the GLSL)
 * ref:      the notes §1.2.3 (1.2.4) to (1.2.7), corrected; do Carmo, Differential Geometry of Curves and Surfaces, §1-5
 * domain:   sb_frenetFrame: d1 [-10, 10]; d2 [-10, 10]
 * edges:    sb_frenetFrame: d2 = 0; d2 = d1; d2 = -d1; d1 = 0
 * offdomain: sb_frenetFrame: where the curvature vanishes (d2 = 0 or parallel to d1 within sin 1e-5) N is the y axis made orthogonal to T (the x axis when |T.y| >= 0.9); d1 = 0 takes T from d2, both zero take T = x; the result is always orthonormal and right-handed
 * corrects:  the notes' §1.2.3, (1.2.5) and (1.2.6), the Frenet normal (correction 4 in glsl/README.md)
 * corrects:  the notes' §1.2.3, inflection points (correction 5 in glsl/README.md)
 */
// Columns T, N, B with T = p'/|p'|, B = p' x p'' / |p' x p''|, N = B x T: orthonormal, T x N = B.
// (The notes' (1.2.5) T x p''/|p''| is along B, not N, and has length sin(angle(p', p'')).)
fn sb_frenetFrame(d1: vec3f, d2: vec3f) -> mat3x3f {
    // a stationary point (p' = 0) moves off along p''
    // the notes' names: vt = v_tangent, vn = v_normal, vb = v_binormal
    let vt: vec3f = sb_safeNormalize3(d1, sb_safeNormalize3(d2, vec3f(1.0, 0.0, 0.0)));
    let b: vec3f = cross(vt, d2);
    var vn: vec3f;
    var vb: vec3f;
    if (dot(b, b) > 1.0e-10 * max(dot(d2, d2), SB_TINY)) { // sin(angle(T, p'')) > 1e-5
        vb = b * inverseSqrt(dot(b, b));
        vn = cross(vb, vt);
    } else {
        // no curvature (straight piece, inflection point): N from an axis that is never parallel to T
        let up: vec3f = select(vec3f(1.0, 0.0, 0.0), vec3f(0.0, 1.0, 0.0), abs(vt.y) < 0.9);
        vn = normalize(up - dot(up, vt) * vt); // |.| >= sqrt(1 - 0.9^2) = 0.44
        vb = cross(vt, vn);
    }
    return mat3x3f(vt, vn, vb);
}
