/* shadebook/common/constants.glsl: the constants every other file shares.
 * requires: WGSL (shadebook export's translation of the GLSL)
 * ref:      IEEE 754 binary32; ESSL 1.00 §4.5.2 (highp range at least 2^-62 .. 2^62)
 */
// Floor for squared lengths and pow bases: 1e-18 is a normal float, and still representable
// in the smallest highp range ES 1.00 allows (2^-62 = 2.2e-19), so no GPU flushes it to zero.
const SB_TINY: f32 = 1.0e-18;

/* shadebook/transform/rotation.glsl: rotations about the coordinate axes and about any axis.
 * use:      fn sb_rotateX(a: f32) -> mat3x3f
 * use:      fn sb_rotateY(a: f32) -> mat3x3f
 * use:      fn sb_rotateZ(a: f32) -> mat3x3f
 * use:      fn sb_rotateAxis(axis: vec3f, a: f32) -> mat3x3f
 * requires: WGSL (shadebook export's translation of the GLSL)
 * ref:      the notes §1.1.3 (1.1.2) to (1.1.4); Rodrigues' rotation formula
 * domain:   sb_rotateX: a [-6.28, 6.28]
 * domain:   sb_rotateY: a [-6.28, 6.28]
 * domain:   sb_rotateZ: a [-6.28, 6.28]
 * domain:   sb_rotateAxis: axis [-1, 1]; a [-6.28, 6.28]
 * edges:    sb_rotateX: a = 0
 * edges:    sb_rotateY: a = 0
 * edges:    sb_rotateZ: a = 0
 * edges:    sb_rotateAxis: axis = 0; a = 0
 * offdomain: sb_rotateAxis: axis need not be unit (it is normalised); a zero axis gives the identity
 */
// Right-handed: a positive angle turns counter-clockwise seen from the positive axis looking
// toward the origin (sb_rotateZ(pi/2) maps x to y). Constructors are column-major: each vec3
// below is a column of the notes' matrix.
fn sb_rotateX(a: f32) -> mat3x3f {
    let c: f32 = cos(a);
    let s: f32 = sin(a);
    return mat3x3f(1.0, 0.0, 0.0,
                   0.0,   c,   s,
                   0.0,  -s,   c);
}

fn sb_rotateY(a: f32) -> mat3x3f {
    let c: f32 = cos(a);
    let s: f32 = sin(a);
    return mat3x3f(  c, 0.0,  -s,
                   0.0, 1.0, 0.0,
                     s, 0.0,   c);
}

fn sb_rotateZ(a: f32) -> mat3x3f {
    let c: f32 = cos(a);
    let s: f32 = sin(a);
    return mat3x3f(  c,   s, 0.0,
                    -s,   c, 0.0,
                   0.0, 0.0, 1.0);
}

fn sb_rotateAxis(axis: vec3f, a: f32) -> mat3x3f {
    // Rodrigues: R = cos(a) I + sin(a) [k]x + (1 - cos(a)) k k^T, k = axis / |axis|
    let l2: f32 = dot(axis, axis);
    if (l2 <= SB_TINY) {
        return mat3x3f(1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0); // no axis: no rotation
    }
    let k: vec3f = axis * inverseSqrt(l2);
    let c: f32 = cos(a);
    let s: f32 = sin(a);
    let t: f32 = 1.0 - c;
    return mat3x3f(t * k.x * k.x + c,       t * k.x * k.y + s * k.z, t * k.x * k.z - s * k.y,
                   t * k.x * k.y - s * k.z, t * k.y * k.y + c,       t * k.y * k.z + s * k.x,
                   t * k.x * k.z + s * k.y, t * k.y * k.z - s * k.x, t * k.z * k.z + c);
}
