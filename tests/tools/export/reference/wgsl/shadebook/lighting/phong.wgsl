/* shadebook/common/constants.glsl: the constants every other file shares.
 * requires: WGSL (shadebook export's translation of the GLSL)
 * ref:      IEEE 754 binary32; ESSL 1.00 §4.5.2 (highp range at least 2^-62 .. 2^62)
 */
// Floor for squared lengths and pow bases: 1e-18 is a normal float, and still representable
// in the smallest highp range ES 1.00 allows (2^-62 = 2.2e-19), so no GPU flushes it to zero.
const SB_TINY: f32 = 1.0e-18;

/* shadebook/common/safe.glsl: normalize and atan that never return NaN.
 * use:      fn sb_safePow(x: f32, y: f32) -> f32
 * requires: WGSL (shadebook export's translation of the GLSL)
 * ref:      GLSL 4.60 §8.4 (normalize of a zero vector and atan(0, 0) are undefined)
 * domain:   sb_safePow: x [0, 1]; y [0, 128]
 * edges:    sb_safePow: x = 0; y = 0
 * offdomain: sb_safePow: x <= SB_TINY (zero or negative) gives 0 for y > 0 and 1 for y <= 0 (0^0 = 1), instead of GLSL's undefined pow
 */
// max(x, 0)^y with 0^y = 0 for y > 0 and 0^0 = 1: GLSL's pow is undefined for x < 0 and for
// x = 0, y <= 0. (Flooring x at a small constant instead would be wrong for small y: 1e-18^0.01 = 0.66.)
fn sb_safePow(x: f32, y: f32) -> f32 {
    if (x > SB_TINY) {
        return pow(x, y);
    } else {
        return select(1.0, 0.0, y > 0.0);
    }
}

/* shadebook/lighting/phong.glsl: Phong's specular factor with the reflected light vector.
 * use:      fn sb_reflectedLight(N: vec3f, L: vec3f) -> vec3f
 * use:      fn sb_phong(N: vec3f, L: vec3f, V: vec3f, shininess: f32) -> f32
 * requires: WGSL (shadebook export's translation of the GLSL)
 * ref:      the notes §3.2 (3.2.5), (3.2.6) corrected; Phong, Illumination for Computer Generated Pictures, CACM 18(6), 1975
 * domain:   sb_reflectedLight: N unit; L unit
 * domain:   sb_phong: N unit; L unit; V unit; shininess [0, 128]
 * edges:    sb_reflectedLight: L = N
 * edges:    sb_phong: L = N; V = L; V = N; shininess = 0
 * offdomain: sb_phong: 0 whenever dot(N, L) <= 0 (3.2.5); shininess 0 gives 1 on the lit side (0^0 = 1, via sb_safePow); negative shininess is off the domain (finite: 1 where <R, V> <= 0); non-unit vectors: <R, V> is clamped to 1 before the power, so the result stays in [0, 1]
 * corrects:  the notes' §3.2, (3.2.6), the reflection vector (correction 10 in glsl/README.md)
 */
// (3.2.6): R = 2 <N, L> N - L, the mirror image of L about N. GLSL's reflect(I, N) = I - 2 <N, I> N
// takes the incident direction I (towards the surface), so R = reflect(-L, N); the notes'
// reflect(L, N) is -R.
fn sb_reflectedLight(N: vec3f, L: vec3f) -> vec3f {
    return reflect(-L, N);
}

// (3.2.5): max(<R, V>, 0)^shininess if <N, L> > 0, else 0.
fn sb_phong(N: vec3f, L: vec3f, V: vec3f, shininess: f32) -> f32 {
    if (dot(N, L) <= 0.0) {
        return 0.0; // light behind the surface: no highlight
    }
    let R: vec3f = reflect(-L, N);
    return sb_safePow(min(dot(R, V), 1.0), shininess); // max(<R, V>, 0)^f; GLSL's pow(0, 0) is undefined
}
