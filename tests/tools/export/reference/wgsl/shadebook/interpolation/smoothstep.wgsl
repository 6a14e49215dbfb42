/* shadebook/common/constants.glsl: the constants every other file shares.
 * requires: WGSL (shadebook export's translation of the GLSL)
 * ref:      IEEE 754 binary32; ESSL 1.00 §4.5.2 (highp range at least 2^-62 .. 2^62)
 */
// Floor for squared lengths and pow bases: 1e-18 is a normal float, and still representable
// in the smallest highp range ES 1.00 allows (2^-62 = 2.2e-19), so no GPU flushes it to zero.
const SB_TINY: f32 = 1.0e-18;

/* shadebook/interpolation/smoothstep.glsl: smooth step exactly as the notes define it, and smoother step.
 * use:      fn sb_smoothstep(a: f32, b: f32, x: f32) -> f32
 * use:      fn sb_smootherstep(a: f32, b: f32, x: f32) -> f32
 * requires: WGSL (shadebook export's translation of the GLSL)
 * ref:      the notes §2.4 (2.4.1); Perlin, Improving Noise, SIGGRAPH 2002 (smootherstep)
 * domain:   sb_smoothstep: a [-10, 0]; b [0.01, 10]; x [-12, 12]
 * domain:   sb_smootherstep: a [-10, 0]; b [0.01, 10]; x [-12, 12]
 * edges:    sb_smoothstep: b = a; x = a; x = b
 * edges:    sb_smootherstep: b = a; x = a; x = b
 * offdomain: sb_smoothstep: a >= b (undefined for GLSL's smoothstep) gives 0 for x < a and 1 for x >= a, the cases of (2.4.1) taken in order
 * offdomain: sb_smootherstep: a >= b gives 0 for x < a and 1 for x >= a, like sb_smoothstep
 */
// (2.4.1): 0 for x < a, 1 for x >= b, t^2 (3 - 2t) with t = (x - a) / (b - a) otherwise. For a > b
// the first two cases overlap on [b, a); they are taken in the order written, so the result is a
// step at a. The cubic is reached only when a <= x < b, so b - a > 0 there; max() only guards a
// denormal difference that a GPU may flush to zero.
fn sb_smoothstep(a: f32, b: f32, x: f32) -> f32 {
    if (x < a) {
        return 0.0;
    }
    if (x >= b) {
        return 1.0;
    }
    let t: f32 = (x - a) / max(b - a, SB_TINY);
    return t * t * (3.0 - 2.0 * t);
}

// Same cases, s(t) = 6t^5 - 15t^4 + 10t^3: zero first and second derivatives at both ends.
// Evaluated from the nearer end (s(t) = 1 - s(1 - t)): the quintic summed near t = 1 cancels to
// ~15 ULPs in float and steps backwards; from the end it is within an ULP and monotonic.
fn sb_smootherstep(a: f32, b: f32, x: f32) -> f32 {
    if (x < a) {
        return 0.0;
    }
    if (x >= b) {
        return 1.0;
    }
    let t: f32 = (x - a) / max(b - a, SB_TINY);
    let u: f32 = min(t, 1.0 - t);
    let s: f32 = u * u * u * (u * (6.0 * u - 15.0) + 10.0);
    return select(s, 1.0 - s, t > 0.5);
}
