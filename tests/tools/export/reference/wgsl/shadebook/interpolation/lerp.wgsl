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
