/* shadebook/common/constants.glsl: the constants every other file shares.
 * requires: WGSL (shadebook export's translation of the GLSL)
 * ref:      IEEE 754 binary32; ESSL 1.00 §4.5.2 (highp range at least 2^-62 .. 2^62)
 */
const SB_PI: f32 = 3.14159265358979323846;

// Floor for squared lengths and pow bases: 1e-18 is a normal float, and still representable
// in the smallest highp range ES 1.00 allows (2^-62 = 2.2e-19), so no GPU flushes it to zero.
const SB_TINY: f32 = 1.0e-18;

/* shadebook/common/safe.glsl: normalize and atan that never return NaN.
 * use:      fn sb_safeNormalize(v: vec3f, fallback: vec3f) -> vec3f
 * use:      fn sb_safePow(x: f32, y: f32) -> f32
 * requires: WGSL (shadebook export's translation of the GLSL)
 * ref:      GLSL 4.60 §8.4 (normalize of a zero vector and atan(0, 0) are undefined)
 * domain:   sb_safeNormalize: v [-10, 10]; fallback [-1, 1]
 * domain:   sb_safePow: x [0, 1]; y [0, 128]
 * edges:    sb_safeNormalize: v = 0
 * edges:    sb_safePow: x = 0; y = 0
 * offdomain: sb_safeNormalize: |v|^2 <= SB_TINY (|v| <= 1e-9) gives fallback
 * offdomain: sb_safePow: x <= SB_TINY (zero or negative) gives 0 for y > 0 and 1 for y <= 0 (0^0 = 1), instead of GLSL's undefined pow
 */
fn sb_safeNormalize3(v: vec3f, fallback: vec3f) -> vec3f {
    let l2: f32 = dot(v, v);
    if (l2 > SB_TINY) {
        return v * inverseSqrt(l2);
    } else {
        return fallback;
    }
}

// max(x, 0)^y with 0^y = 0 for y > 0 and 0^0 = 1: GLSL's pow is undefined for x < 0 and for
// x = 0, y <= 0. (Flooring x at a small constant instead would be wrong for small y: 1e-18^0.01 = 0.66.)
fn sb_safePow(x: f32, y: f32) -> f32 {
    if (x > SB_TINY) {
        return pow(x, y);
    } else {
        return select(1.0, 0.0, y > 0.0);
    }
}

/* shadebook/lighting/blinn_phong.glsl: Blinn-Phong's specular factor with the halfway vector, and its energy-normalised form.
 * use:      fn sb_halfway(L: vec3f, V: vec3f) -> vec3f
 * use:      fn sb_blinnPhong(N: vec3f, L: vec3f, V: vec3f, shininess: f32) -> f32
 * use:      fn sb_blinnPhongHalfway(N: vec3f, L: vec3f, H: vec3f, shininess: f32) -> f32
 * use:      fn sb_blinnPhongNormalization(shininess: f32) -> f32
 * use:      fn sb_blinnPhongNormalized(N: vec3f, L: vec3f, V: vec3f, shininess: f32) -> f32
 * requires: WGSL (shadebook export's translation of the GLSL)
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
// (3.2.9): H = (L + V) / |L + V|.
fn sb_halfway(L: vec3f, V: vec3f) -> vec3f {
    return sb_safeNormalize3(L + V, vec3f(0.0)); // V = -L: no halfway direction
}

// (3.2.8) with the halfway vector given: max(<N, H>, 0)^shininess if <N, L> > 0, else 0. This is
// the form that is cheaper than Phong: for a directional light and a viewer at infinity H is one
// vector per light, computed once (sb_halfway, on the CPU or in the vertex shader), and what is
// left per sample is two dot products and the power. With H computed per sample it is not
// cheaper (`shadebook bench check`): its normalisation costs more than Phong's reflection.
fn sb_blinnPhongHalfway(N: vec3f, L: vec3f, H: vec3f, shininess: f32) -> f32 {
    if (dot(N, L) <= 0.0) {
        return 0.0;
    }
    return sb_safePow(min(dot(N, H), 1.0), shininess); // max(<N, H>, 0)^f; GLSL's pow(0, 0) is undefined
}

// (3.2.8), (3.2.9): the halfway vector of this L and V, then sb_blinnPhongHalfway.
fn sb_blinnPhong(N: vec3f, L: vec3f, V: vec3f, shininess: f32) -> f32 {
    return sb_blinnPhongHalfway(N, L, sb_halfway(L, V), shininess);
}

// The factor that makes the lobe conserve energy: with f = k <N, H>^s, the reflected fraction
// integral of f <N, L> over the hemisphere is exactly 1 for V = N when
// k = (s + 2)(s + 4) / (8 pi (s + 2^(-s/2))). s = 0 gives 1/pi, Lambert's BRDF; the familiar
// (s + 8) / (8 pi) approximates it, up to 8% too bright (around s = 10).
fn sb_blinnPhongNormalization(shininess: f32) -> f32 {
    let s: f32 = max(shininess, 0.0); // a negative exponent is no lobe at all; s + 2^(-s/2) is 0 near s = -2
    return (s + 2.0) * (s + 4.0) / (8.0 * SB_PI * (s + exp2(-0.5 * s)));
}

// The normalised lobe: a BRDF value. Multiply by <N, L> and the light's colour, like a
// Lambertian k_d / pi term; it is not the notes' (3.2.8) factor, which is not normalised.
fn sb_blinnPhongNormalized(N: vec3f, L: vec3f, V: vec3f, shininess: f32) -> f32 {
    return sb_blinnPhongNormalization(shininess) * sb_blinnPhong(N, L, V, shininess);
}
