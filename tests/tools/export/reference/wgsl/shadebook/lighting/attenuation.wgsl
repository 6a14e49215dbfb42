/* shadebook/common/constants.glsl: the constants every other file shares.
 * requires: WGSL (shadebook export's translation of the GLSL)
 * ref:      IEEE 754 binary32; ESSL 1.00 §4.5.2 (highp range at least 2^-62 .. 2^62)
 */
// Smallest denominator, length or distance treated as non-zero: 1e-6 is about 8 float ULPs of 1,
// so a value below it is rounding noise for unit-scale inputs (attenuation, lengths, det).
const SB_EPSILON: f32 = 1.0e-6;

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

/* shadebook/lighting/attenuation.glsl: distance and cone falloff of a light.
 * use:      fn sb_attenuation(d: f32, kc: f32, kl: f32, kq: f32) -> f32
 * use:      fn sb_spotFactor(L: vec3f, spotDirection: vec3f, exponent: f32) -> f32
 * use:      fn sb_spotFactor(L: vec3f, spotDirection: vec3f, exponent: f32, cosCutoff: f32) -> f32
 * use:      fn sb_windowedFalloff(d: f32, radius: f32) -> f32
 * requires: WGSL (shadebook export's translation of the GLSL)
 * ref:      the notes §3.1.1 (3.1.1), §3.1.2 (3.1.2); OpenGL 2.1 spec §2.14.1; Karis, Real Shading in Unreal Engine 4, SIGGRAPH 2013 course (windowed falloff)
 * domain:   sb_attenuation: d [0, 1000]; kc [0, 10]; kl [0, 10]; kq [0, 10]
 * domain:   sb_spotFactor: L unit; spotDirection unit; exponent [0, 128]; cosCutoff [-1, 1]
 * domain:   sb_windowedFalloff: d [0, 1000]; radius [0.01, 1000]
 * edges:    sb_attenuation: d = 0; kc = 0; kl = 0; kq = 0
 * edges:    sb_spotFactor: spotDirection = -L; spotDirection = L; exponent = 0; cosCutoff = -1
 * edges:    sb_windowedFalloff: d = 0; d = radius
 * offdomain: sb_attenuation: all-zero coefficients (a denominator below SB_EPSILON) give 1/SB_EPSILON = 1e6, not Inf; negative values are off the domain
 * offdomain: sb_spotFactor: exponent 0 gives 1 everywhere, behind the spot too (0^0 = 1 via sb_safePow; OpenGL's uniform spot); cosCutoff <= -1 means no cone (OpenGL's 180 degree cutoff): 1; non-unit vectors: the cosine is clamped to 1 before the power (result in [0, 1])
 * offdomain: sb_windowedFalloff: radius below SB_EPSILON is SB_EPSILON (everything beyond it is dark); d >= radius gives exactly 0
 */
// (3.1.1): 1 / (kc + kl d + kq d^2), d the distance to the light.
fn sb_attenuation(d: f32, kc: f32, kl: f32, kq: f32) -> f32 {
    return 1.0 / max(kc + (kl + kq * d) * d, SB_EPSILON); // all-zero coefficients: finite, not Inf
}

// (3.1.2)'s numerator: max(<-R, L>, 0)^exponent with R = spotDirection, the unit direction the
// spot points in, and L the unit vector from the surface to the light.
fn sb_spotFactor_3(L: vec3f, spotDirection: vec3f, exponent: f32) -> f32 {
    return sb_safePow(min(dot(-L, spotDirection), 1.0), exponent); // max(., 0)^exponent; pow(0, 0) is undefined
}

// OpenGL's spot light: 0 outside the cone <-L, R> < cos(cutoff), the factor above inside; a
// cosCutoff of -1 (a 180 degree cutoff) is no spot light at all: 1.
fn sb_spotFactor_4(L: vec3f, spotDirection: vec3f, exponent: f32, cosCutoff: f32) -> f32 {
    if (cosCutoff <= -1.0) {
        return 1.0;
    }
    let c: f32 = dot(-L, spotDirection);
    if (c < cosCutoff) {
        return 0.0;
    } else {
        return sb_safePow(min(c, 1.0), exponent);
    }
}

// Inverse-square falloff windowed to reach exactly 0 at radius:
// clamp(1 - (d / radius)^4, 0, 1)^2 / (d^2 + 1). The + 1 (one unit, e.g. a metre) keeps it finite
// at d = 0 and is the light's size; d^4 / radius^4 is clamped before the power so nothing overflows.
fn sb_windowedFalloff(d: f32, radius: f32) -> f32 {
    let x: f32 = min(abs(d) / max(radius, SB_EPSILON), 1.0);
    let x2: f32 = x * x;
    let w: f32 = 1.0 - x2 * x2;
    return w * w / (d * d + 1.0);
}
