/* shadebook/common/constants.glsl: the constants every other file shares.
 * requires: GLSL 1.10 / ES 1.00 and later
 * targets:  gl110 gl120 gl330 gl450 es100 es300 vk450
 * ref:      IEEE 754 binary32; ESSL 1.00 §4.5.2 (highp range at least 2^-62 .. 2^62)
 */
#ifndef SB_PI
#define SB_PI      3.14159265358979323846
#endif

#ifndef SB_TINY
// Floor for squared lengths and pow bases: 1e-18 is a normal float, and still representable
// in the smallest highp range ES 1.00 allows (2^-62 = 2.2e-19), so no GPU flushes it to zero.
#define SB_TINY 1.0e-18
#endif

/* shadebook/common/safe.glsl: normalize and atan that never return NaN.
 * use:      vec3 sb_safeNormalize(vec3 v, vec3 fallback)
 * use:      float sb_safePow(float x, float y)
 * requires: GLSL 1.10 / ES 1.00 and later
 * targets:  gl110 gl120 gl330 gl450 es100 es300 vk450
 * ref:      GLSL 4.60 §8.4 (normalize of a zero vector and atan(0, 0) are undefined)
 * domain:   sb_safeNormalize: v [-10, 10]; fallback [-1, 1]
 * domain:   sb_safePow: x [0, 1]; y [0, 128]
 * edges:    sb_safeNormalize: v = 0
 * edges:    sb_safePow: x = 0; y = 0
 * offdomain: sb_safeNormalize: |v|^2 <= SB_TINY (|v| <= 1e-9) gives fallback
 * offdomain: sb_safePow: x <= SB_TINY (zero or negative) gives 0 for y > 0 and 1 for y <= 0 (0^0 = 1), instead of GLSL's undefined pow
 */
#ifndef SHADEBOOK_sb_safeNormalize_vec3_vec3
#define SHADEBOOK_sb_safeNormalize_vec3_vec3
vec3 sb_safeNormalize(vec3 v, vec3 fallback) {
    float l2 = dot(v, v);
    return l2 > SB_TINY ? v * inversesqrt(l2) : fallback;
}
#endif

#ifndef SHADEBOOK_sb_safePow_float_float
#define SHADEBOOK_sb_safePow_float_float
// max(x, 0)^y with 0^y = 0 for y > 0 and 0^0 = 1: GLSL's pow is undefined for x < 0 and for
// x = 0, y <= 0. (Flooring x at a small constant instead would be wrong for small y: 1e-18^0.01 = 0.66.)
float sb_safePow(float x, float y) {
    return x > SB_TINY ? pow(x, y) : (y > 0.0 ? 0.0 : 1.0);
}
#endif

/* shadebook/lighting/blinn_phong.glsl: Blinn-Phong's specular factor with the halfway vector, and its energy-normalised form.
 * use:      vec3 sb_halfway(vec3 L, vec3 V)
 * use:      float sb_blinnPhong(vec3 N, vec3 L, vec3 V, float shininess)
 * use:      float sb_blinnPhongHalfway(vec3 N, vec3 L, vec3 H, float shininess)
 * use:      float sb_blinnPhongNormalization(float shininess)
 * use:      float sb_blinnPhongNormalized(vec3 N, vec3 L, vec3 V, float shininess)
 * requires: GLSL 1.10 / ES 1.00 and later
 * targets:  gl110 gl120 gl330 gl450 es100 es300 vk450
 * ref:      the notes §3.2 (3.2.8), (3.2.9); Blinn, Models of Light Reflection for Computer Synthesized Pictures, SIGGRAPH 1977; Giesen, The Blinn-Phong Normalization Zoo (2009)
 * domain:   sb_halfway: L unit; V unit
 * domain:   sb_blinnPhong: N unit; L unit; V unit; shininess [0, 128]
 * domain:   sb_blinnPhongHalfway: N unit; L unit; H unit; shininess [0, 128]
 * domain:   sb_blinnPhongNormalization: shininess [0, 128]
 * domain:   sb_blinnPhongNormalized: N unit; L unit; V unit; shininess [0, 128]
 * edges:    sb_halfway: V = -L; V = L
 * edges:    sb_blinnPhong: L = N; V = N; V = -L; shininess = 0
 * edges:    sb_blinnPhongHalfway: L = N; H = N; shininess = 0
 * edges:    sb_blinnPhongNormalization: shininess = 0
 * edges:    sb_blinnPhongNormalized: L = N; V = N; shininess = 0
 * offdomain: sb_halfway: V = -L has no halfway vector: vec3(0)
 * offdomain: sb_blinnPhong: 0 whenever dot(N, L) <= 0 (3.2.8); V = -L gives 0 (for shininess > 0); shininess 0 gives 1 on the lit side; a non-unit N: <N, H> is clamped to 1 before the power (result in [0, 1])
 * offdomain: sb_blinnPhongHalfway: 0 whenever dot(N, L) <= 0; shininess 0 gives 1 on the lit side; a non-unit H: <N, H> is clamped to 1 before the power
 * offdomain: sb_blinnPhongNormalization: shininess < 0 is taken as 0 (1/pi): the formula's denominator vanishes near -2
 * offdomain: sb_blinnPhongNormalized: as sb_blinnPhong, times sb_blinnPhongNormalization
 * corrects:  the notes' §3.2, (3.2.8), "a more computationally efficient manner" (correction 13 in glsl/README.md)
 */
#ifndef SHADEBOOK_sb_halfway_vec3_vec3
#define SHADEBOOK_sb_halfway_vec3_vec3
// (3.2.9): H = (L + V) / |L + V|.
vec3 sb_halfway(vec3 L, vec3 V) {
    return sb_safeNormalize(L + V, vec3(0.0)); // V = -L: no halfway direction
}
#endif

#ifndef SHADEBOOK_sb_blinnPhongHalfway_vec3_vec3_vec3_float
#define SHADEBOOK_sb_blinnPhongHalfway_vec3_vec3_vec3_float
// (3.2.8) with the halfway vector given: max(<N, H>, 0)^shininess if <N, L> > 0, else 0. This is
// the form that is cheaper than Phong: for a directional light and a viewer at infinity H is one
// vector per light, computed once (sb_halfway, on the CPU or in the vertex shader), and what is
// left per sample is two dot products and the power. With H computed per sample it is not
// cheaper (`shadebook bench check`): its normalisation costs more than Phong's reflection.
float sb_blinnPhongHalfway(vec3 N, vec3 L, vec3 H, float shininess) {
    if (dot(N, L) <= 0.0) {
        return 0.0;
    }
    return sb_safePow(min(dot(N, H), 1.0), shininess); // max(<N, H>, 0)^f; GLSL's pow(0, 0) is undefined
}
#endif

#ifndef SHADEBOOK_sb_blinnPhong_vec3_vec3_vec3_float
#define SHADEBOOK_sb_blinnPhong_vec3_vec3_vec3_float
// (3.2.8), (3.2.9): the halfway vector of this L and V, then sb_blinnPhongHalfway.
float sb_blinnPhong(vec3 N, vec3 L, vec3 V, float shininess) {
    return sb_blinnPhongHalfway(N, L, sb_halfway(L, V), shininess);
}
#endif

#ifndef SHADEBOOK_sb_blinnPhongNormalization_float
#define SHADEBOOK_sb_blinnPhongNormalization_float
// The factor that makes the lobe conserve energy: with f = k <N, H>^s, the reflected fraction
// integral of f <N, L> over the hemisphere is exactly 1 for V = N when
// k = (s + 2)(s + 4) / (8 pi (s + 2^(-s/2))). s = 0 gives 1/pi, Lambert's BRDF; the familiar
// (s + 8) / (8 pi) approximates it, up to 8% too bright (around s = 10).
float sb_blinnPhongNormalization(float shininess) {
    float s = max(shininess, 0.0); // a negative exponent is no lobe at all; s + 2^(-s/2) is 0 near s = -2
    return (s + 2.0) * (s + 4.0) / (8.0 * SB_PI * (s + exp2(-0.5 * s)));
}
#endif

#ifndef SHADEBOOK_sb_blinnPhongNormalized_vec3_vec3_vec3_float
#define SHADEBOOK_sb_blinnPhongNormalized_vec3_vec3_vec3_float
// The normalised lobe: a BRDF value. Multiply by <N, L> and the light's colour, like a
// Lambertian k_d / pi term; it is not the notes' (3.2.8) factor, which is not normalised.
float sb_blinnPhongNormalized(vec3 N, vec3 L, vec3 V, float shininess) {
    return sb_blinnPhongNormalization(shininess) * sb_blinnPhong(N, L, V, shininess);
}
#endif
