/* shadebook/common/constants.glsl: the constants every other file shares.
 * requires: WGSL (shadebook export's translation of the GLSL)
 * ref:      IEEE 754 binary32; ESSL 1.00 §4.5.2 (highp range at least 2^-62 .. 2^62)
 */
const SB_PI: f32 = 3.14159265358979323846;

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

/* shadebook/interpolation/cosine.glsl: cosine interpolation, a lerp eased at both ends.
 * use:      fn sb_cosineInterp(a: f32, b: f32, t: f32) -> f32
 * use:      fn sb_cosineInterp(a: vec2f, b: vec2f, t: f32) -> vec2f
 * use:      fn sb_cosineInterp(a: vec3f, b: vec3f, t: f32) -> vec3f
 * use:      fn sb_cosineInterp(a: vec4f, b: vec4f, t: f32) -> vec4f
 * requires: WGSL (shadebook export's translation of the GLSL)
 * ref:      the notes §2.2 (2.2.1); Bourke, Interpolation methods (1999)
 * domain:   sb_cosineInterp: a [-100, 100]; b [-100, 100]; t [0, 1]
 * edges:    sb_cosineInterp: t = 0; b = a
 * offdomain: sb_cosineInterp: t outside [0, 1] oscillates between a and b (periodic, finite)
 */
// (2.2.1): t' = (1 - cos(pi t)) / 2 replaces t in (2.1.1); flat tangents at both ends.
fn sb_cosineInterp_weight(t: f32) -> f32 {
    return 0.5 * (1.0 - cos(SB_PI * t));
}

fn sb_cosineInterp(a: f32, b: f32, t: f32) -> f32 {
    return sb_lerp(a, b, sb_cosineInterp_weight(t));
}

fn sb_cosineInterp2(a: vec2f, b: vec2f, t: f32) -> vec2f {
    return sb_lerp2(a, b, sb_cosineInterp_weight(t));
}

fn sb_cosineInterp3(a: vec3f, b: vec3f, t: f32) -> vec3f {
    return sb_lerp3(a, b, sb_cosineInterp_weight(t));
}

fn sb_cosineInterp4(a: vec4f, b: vec4f, t: f32) -> vec4f {
    return sb_lerp4(a, b, sb_cosineInterp_weight(t));
}
