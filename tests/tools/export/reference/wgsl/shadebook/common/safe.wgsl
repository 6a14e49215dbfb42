/* shadebook/common/constants.glsl: the constants every other file shares.
 * requires: WGSL (shadebook export's translation of the GLSL)
 * ref:      IEEE 754 binary32; ESSL 1.00 §4.5.2 (highp range at least 2^-62 .. 2^62)
 */
const SB_PI: f32 = 3.14159265358979323846;

// Floor for squared lengths and pow bases: 1e-18 is a normal float, and still representable
// in the smallest highp range ES 1.00 allows (2^-62 = 2.2e-19), so no GPU flushes it to zero.
const SB_TINY: f32 = 1.0e-18;

/* shadebook/common/safe.glsl: normalize and atan that never return NaN.
 * use:      fn sb_safeNormalize(v: vec2f, fallback: vec2f) -> vec2f
 * use:      fn sb_safeNormalize(v: vec3f, fallback: vec3f) -> vec3f
 * use:      fn sb_safeNormalize(v: vec4f, fallback: vec4f) -> vec4f
 * use:      fn sb_safeAtan(y: f32, x: f32) -> f32
 * use:      fn sb_safePow(x: f32, y: f32) -> f32
 * requires: WGSL (shadebook export's translation of the GLSL)
 * ref:      GLSL 4.60 §8.4 (normalize of a zero vector and atan(0, 0) are undefined)
 * domain:   sb_safeNormalize: v [-10, 10]; fallback [-1, 1]
 * domain:   sb_safeAtan: y [-10, 10]; x [-10, 10]
 * domain:   sb_safePow: x [0, 1]; y [0, 128]
 * edges:    sb_safeNormalize: v = 0
 * edges:    sb_safeAtan: x = 0; y = 0
 * edges:    sb_safePow: x = 0; y = 0
 * offdomain: sb_safeNormalize: |v|^2 <= SB_TINY (|v| <= 1e-9) gives fallback
 * offdomain: sb_safeAtan: |x| + |y| <= SB_TINY gives 0; y = +-0 gives 0 (x > 0) or pi (x < 0), the sign of the zero ignored
 * offdomain: sb_safePow: x <= SB_TINY (zero or negative) gives 0 for y > 0 and 1 for y <= 0 (0^0 = 1), instead of GLSL's undefined pow
 */
fn sb_safeNormalize2(v: vec2f, fallback: vec2f) -> vec2f {
    let l2: f32 = dot(v, v);
    if (l2 > SB_TINY) {
        return v * inverseSqrt(l2);
    } else {
        return fallback;
    } // zero vector: no direction, caller's choice
}

fn sb_safeNormalize3(v: vec3f, fallback: vec3f) -> vec3f {
    let l2: f32 = dot(v, v);
    if (l2 > SB_TINY) {
        return v * inverseSqrt(l2);
    } else {
        return fallback;
    }
}

fn sb_safeNormalize4(v: vec4f, fallback: vec4f) -> vec4f {
    let l2: f32 = dot(v, v);
    if (l2 > SB_TINY) {
        return v * inverseSqrt(l2);
    } else {
        return fallback;
    }
}

// atan(0, 0) is undefined in GLSL, and GLSL does not require signed zeros: a zero y of either
// sign gives 0 for x > 0 and pi for x < 0, whatever the driver does with -0.0 (SwiftShader, which
// runs Chrome's WebGL where there is no GPU, returns pi for atan(-0.0, 1.0): a rotation taken
// apart by sb_eulerXYZFromMat3 came back turned by pi about x).
fn sb_safeAtan(y: f32, x: f32) -> f32 {
    return select(0.0, select(select(0.0, SB_PI, x < 0.0), atan2(y, x), y != 0.0), abs(x) + abs(y) > SB_TINY);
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
