/* shadebook/geometry/frenet.glsl: the Frenet frame of a curve from its first and second derivatives.
 * use:      mat3 sb_frenetFrame(vec3 d1, vec3 d2)
 * requires: GLSL 1.10 / ES 1.00 and later
 * targets:  gl110 gl120 gl330 gl450 es100 es300 vk450
 * ref:      the notes §1.2.3 (1.2.4) to (1.2.7), corrected; do Carmo, Differential Geometry of Curves and Surfaces, §1-5
 * mirror:   harness/reference/shadebook/geometry/frenet.hpp
 * summary:  sb_frenetFrame: the Frenet frame (T, N, B) of a curve from p' and p'': orthonormal, with a defined fallback
 * domain:   sb_frenetFrame: d1 [-10, 10]; d2 [-10, 10]
 * edges:    sb_frenetFrame: d2 = 0; d2 = d1; d2 = -d1; d1 = 0
 * ops:      sb_frenetFrame: dot 3, inversesqrt 2, mul 6, cross 2, normalize 1, max 1
 * offdomain: sb_frenetFrame: where the curvature vanishes (d2 = 0 or parallel to d1 within sin 1e-5) N is the y axis made orthogonal to T (the x axis when |T.y| >= 0.9); d1 = 0 takes T from d2, both zero take T = x; the result is always orthonormal and right-handed
 */
#ifndef SB_GEOMETRY_FRENET_GLSL
#define SB_GEOMETRY_FRENET_GLSL

#include "shadebook/common/safe.glsl"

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
