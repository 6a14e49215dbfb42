/* shadebook/common/constants.glsl: the constants every other file shares.
 * requires: WGSL (shadebook export's translation of the GLSL)
 * ref:      IEEE 754 binary32; ESSL 1.00 §4.5.2 (highp range at least 2^-62 .. 2^62)
 */
// Floor for squared lengths and pow bases: 1e-18 is a normal float, and still representable
// in the smallest highp range ES 1.00 allows (2^-62 = 2.2e-19), so no GPU flushes it to zero.
const SB_TINY: f32 = 1.0e-18;

/* shadebook/transform/homogeneous.glsl: homogeneous 4x4 matrices from a basis and a translation.
 * use:      fn sb_homogeneous(x: vec3f, y: vec3f, z: vec3f, p: vec3f) -> mat4x4f
 * use:      fn sb_rigidInverse(T: mat4x4f) -> mat4x4f
 * use:      fn sb_affineInverse(T: mat4x4f) -> mat4x4f
 * use:      fn sb_linearPart(T: mat4x4f) -> mat3x3f
 * use:      fn sb_transformPoint(T: mat4x4f, p: vec3f) -> vec3f
 * use:      fn sb_transformDirection(T: mat4x4f, d: vec3f) -> vec3f
 * requires: WGSL (shadebook export's translation of the GLSL)
 * ref:      the notes §1.1.2 and (1.1.1)
 * domain:   sb_homogeneous: x [-10, 10]; y [-10, 10]; z [-10, 10]; p [-100, 100]
 * domain:   sb_rigidInverse: T rigid
 * domain:   sb_affineInverse: T rigid
 * domain:   sb_linearPart: T any
 * domain:   sb_transformPoint: T rigid; p [-100, 100]
 * domain:   sb_transformDirection: T rigid; d [-10, 10]
 * offdomain: sb_rigidInverse: a linear part that is not orthonormal gives transpose-and-translate, not the inverse; the last row of T is ignored (taken as 0 0 0 1)
 * offdomain: sb_affineInverse: |det| <= SB_TINY (singular linear part) gives a zero linear part and zero translation; the last row of T is ignored
 * corrects:  the notes' §1.1.2, the basis of a homogeneous matrix (correction 2 in glsl/README.md)
 */
// The notes' matrix: basis vectors x, y, z of system B and origin p as columns, last row 0 0 0 1.
// Any linearly independent x, y, z give an affine transform; sb_rigidInverse needs them orthonormal.
fn sb_homogeneous(x: vec3f, y: vec3f, z: vec3f, p: vec3f) -> mat4x4f {
    return mat4x4f(vec4f(x, 0.0), vec4f(y, 0.0), vec4f(z, 0.0), vec4f(p, 1.0));
}

// (1.1.1): the rows of the inverse are the basis columns, the translation is -<p, x>, -<p, y>, -<p, z>.
fn sb_rigidInverse(T: mat4x4f) -> mat4x4f {
    let x: vec3f = T[0].xyz;
    let y: vec3f = T[1].xyz;
    let z: vec3f = T[2].xyz;
    let p: vec3f = T[3].xyz;
    return mat4x4f(x.x, y.x, z.x, 0.0,
                   x.y, y.y, z.y, 0.0,
                   x.z, y.z, z.z, 0.0,
                   -dot(p, x), -dot(p, y), -dot(p, z), 1.0);
}

// Any invertible linear part: the rows of A^-1 are (y x z, z x x, x x y) / det(A).
fn sb_affineInverse(T: mat4x4f) -> mat4x4f {
    let x: vec3f = T[0].xyz;
    let y: vec3f = T[1].xyz;
    let z: vec3f = T[2].xyz;
    let p: vec3f = T[3].xyz;
    var r0: vec3f = cross(y, z);
    var r1: vec3f = cross(z, x);
    var r2: vec3f = cross(x, y);
    let det: f32 = dot(x, r0);
    let invDet: f32 = select(0.0, 1.0 / det, abs(det) > SB_TINY); // singular: zero matrix, not Inf
    r0 *= invDet;
    r1 *= invDet;
    r2 *= invDet;
    return mat4x4f(r0.x, r1.x, r2.x, 0.0,
                   r0.y, r1.y, r2.y, 0.0,
                   r0.z, r1.z, r2.z, 0.0,
                   -dot(r0, p), -dot(r1, p), -dot(r2, p), 1.0);
}

// mat3(mat4) does not exist in GLSL 1.10 / ES 1.00.
fn sb_linearPart(T: mat4x4f) -> mat3x3f {
    return mat3x3f(T[0].xyz, T[1].xyz, T[2].xyz);
}

fn sb_transformPoint(T: mat4x4f, p: vec3f) -> vec3f {
    return (T * vec4f(p, 1.0)).xyz;
}

fn sb_transformDirection(T: mat4x4f, d: vec3f) -> vec3f {
    return (T * vec4f(d, 0.0)).xyz;
}
