/* shadebook/common/constants.glsl: the constants every other file shares.
 * requires: WGSL (shadebook export's translation of the GLSL)
 * ref:      IEEE 754 binary32; ESSL 1.00 §4.5.2 (highp range at least 2^-62 .. 2^62)
 */
// Smallest denominator, length or distance treated as non-zero: 1e-6 is about 8 float ULPs of 1,
// so a value below it is rounding noise for unit-scale inputs (attenuation, lengths, det).
const SB_EPSILON: f32 = 1.0e-6;

/* shadebook/interpolation/lerp.glsl: linear interpolation in the notes' form (1 - t) a + t b.
 * use:      fn sb_lerp(a: f32, b: f32, t: f32) -> f32
 * use:      fn sb_lerp(a: vec2f, b: vec2f, t: f32) -> vec2f
 * use:      fn sb_lerp(a: vec3f, b: vec3f, t: f32) -> vec3f
 * use:      fn sb_lerp(a: vec4f, b: vec4f, t: f32) -> vec4f
 * requires: WGSL (shadebook export's translation of the GLSL)
 * ref:      the notes §2.1 (2.1.1)
 * domain:   sb_lerp: a [-100, 100]; b [-100, 100]; t [0, 1]
 * edges:    sb_lerp: t = 0; b = a
 * offdomain: sb_lerp: t outside [0, 1] extrapolates along the line (finite)
 */
fn sb_lerp(a: f32, b: f32, t: f32) -> f32 {
    return (1.0 - t) * a + t * b; // (2.1.1) as written: exact at t = 0 and t = 1, unlike a + t (b - a)
}

fn sb_lerp2(a: vec2f, b: vec2f, t: f32) -> vec2f {
    return (1.0 - t) * a + t * b; // (2.1.1) as written: exact at t = 0 and t = 1, unlike a + t (b - a)
}

fn sb_lerp3(a: vec3f, b: vec3f, t: f32) -> vec3f {
    return (1.0 - t) * a + t * b; // (2.1.1) as written: exact at t = 0 and t = 1, unlike a + t (b - a)
}

fn sb_lerp4(a: vec4f, b: vec4f, t: f32) -> vec4f {
    return (1.0 - t) * a + t * b; // (2.1.1) as written: exact at t = 0 and t = 1, unlike a + t (b - a)
}

/* shadebook/interpolation/bilinear.glsl: bilinear interpolation on the unit square and on a rectangle.
 * use:      fn sb_bilinear(q00: f32, q10: f32, q01: f32, q11: f32, t: vec2f) -> f32
 * use:      fn sb_bilinear(q00: vec2f, q10: vec2f, q01: vec2f, q11: vec2f, t: vec2f) -> vec2f
 * use:      fn sb_bilinear(q00: vec3f, q10: vec3f, q01: vec3f, q11: vec3f, t: vec2f) -> vec3f
 * use:      fn sb_bilinear(q00: vec4f, q10: vec4f, q01: vec4f, q11: vec4f, t: vec2f) -> vec4f
 * use:      fn sb_bilinear(p: vec2f, p0: vec2f, p1: vec2f, q00: f32, q10: f32, q01: f32, q11: f32) -> f32
 * use:      fn sb_bilinear(p: vec2f, p0: vec2f, p1: vec2f, q00: vec2f, q10: vec2f, q01: vec2f, q11: vec2f) -> vec2f
 * use:      fn sb_bilinear(p: vec2f, p0: vec2f, p1: vec2f, q00: vec3f, q10: vec3f, q01: vec3f, q11: vec3f) -> vec3f
 * use:      fn sb_bilinear(p: vec2f, p0: vec2f, p1: vec2f, q00: vec4f, q10: vec4f, q01: vec4f, q11: vec4f) -> vec4f
 * requires: WGSL (shadebook export's translation of the GLSL)
 * ref:      the notes §2.1.1 (2.1.2) to (2.1.5)
 * domain:   sb_bilinear: q00 [-100, 100]; q10 [-100, 100]; q01 [-100, 100]; q11 [-100, 100]; t [0, 1]; p [-1, 1]; p0 [-10, -1]; p1 [1, 10]
 * edges:    sb_bilinear: t = 0; q10 = q00; p = p0; p = p1
 * offdomain: sb_bilinear: p outside the rectangle (or t outside [0, 1]) extrapolates; a rectangle side shorter than SB_EPSILON uses coordinate 0 along it (finite)
 */
// Position in a rectangle to unit-square coordinates; a side shorter than SB_EPSILON counts as
// degenerate and takes coordinate 0 there (the q00/q01 side), instead of dividing by zero.
fn sb_bilinear_unitCoords(p: vec2f, p0: vec2f, p1: vec2f) -> vec2f {
    let d: vec2f = p1 - p0;
    return vec2f(select(0.0, (p.x - p0.x) / d.x, abs(d.x) > SB_EPSILON),
                 select(0.0, (p.y - p0.y) / d.y, abs(d.y) > SB_EPSILON));
}

// Unit square: q00 at t = (0, 0), q10 at (1, 0), q01 at (0, 1), q11 at (1, 1); x first (2.1.2, 2.1.3), then y (2.1.4).
fn sb_bilinear_5(q00: f32, q10: f32, q01: f32, q11: f32, t: vec2f) -> f32 {
    return sb_lerp(sb_lerp(q00, q10, t.x), sb_lerp(q01, q11, t.x), t.y);
}

// Rectangle with corners p0 = (x0, y0) and p1 = (x1, y1): (2.1.5), evaluated as the unit-square form.
fn sb_bilinear_7(p: vec2f, p0: vec2f, p1: vec2f, q00: f32, q10: f32, q01: f32, q11: f32) -> f32 {
    return sb_bilinear_5(q00, q10, q01, q11, sb_bilinear_unitCoords(p, p0, p1));
}

// Unit square: q00 at t = (0, 0), q10 at (1, 0), q01 at (0, 1), q11 at (1, 1); x first (2.1.2, 2.1.3), then y (2.1.4).
fn sb_bilinear2_5(q00: vec2f, q10: vec2f, q01: vec2f, q11: vec2f, t: vec2f) -> vec2f {
    return sb_lerp2(sb_lerp2(q00, q10, t.x), sb_lerp2(q01, q11, t.x), t.y);
}

// Rectangle with corners p0 = (x0, y0) and p1 = (x1, y1): (2.1.5), evaluated as the unit-square form.
fn sb_bilinear2_7(p: vec2f, p0: vec2f, p1: vec2f, q00: vec2f, q10: vec2f, q01: vec2f, q11: vec2f) -> vec2f {
    return sb_bilinear2_5(q00, q10, q01, q11, sb_bilinear_unitCoords(p, p0, p1));
}

// Unit square: q00 at t = (0, 0), q10 at (1, 0), q01 at (0, 1), q11 at (1, 1); x first (2.1.2, 2.1.3), then y (2.1.4).
fn sb_bilinear3_5(q00: vec3f, q10: vec3f, q01: vec3f, q11: vec3f, t: vec2f) -> vec3f {
    return sb_lerp3(sb_lerp3(q00, q10, t.x), sb_lerp3(q01, q11, t.x), t.y);
}

// Rectangle with corners p0 = (x0, y0) and p1 = (x1, y1): (2.1.5), evaluated as the unit-square form.
fn sb_bilinear3_7(p: vec2f, p0: vec2f, p1: vec2f, q00: vec3f, q10: vec3f, q01: vec3f, q11: vec3f) -> vec3f {
    return sb_bilinear3_5(q00, q10, q01, q11, sb_bilinear_unitCoords(p, p0, p1));
}

// Unit square: q00 at t = (0, 0), q10 at (1, 0), q01 at (0, 1), q11 at (1, 1); x first (2.1.2, 2.1.3), then y (2.1.4).
fn sb_bilinear4_5(q00: vec4f, q10: vec4f, q01: vec4f, q11: vec4f, t: vec2f) -> vec4f {
    return sb_lerp4(sb_lerp4(q00, q10, t.x), sb_lerp4(q01, q11, t.x), t.y);
}

// Rectangle with corners p0 = (x0, y0) and p1 = (x1, y1): (2.1.5), evaluated as the unit-square form.
fn sb_bilinear4_7(p: vec2f, p0: vec2f, p1: vec2f, q00: vec4f, q10: vec4f, q01: vec4f, q11: vec4f) -> vec4f {
    return sb_bilinear4_5(q00, q10, q01, q11, sb_bilinear_unitCoords(p, p0, p1));
}
