/* shadebook/common/constants.glsl: the constants every other file shares.
 * requires: WGSL (shadebook export's translation of the GLSL)
 * ref:      IEEE 754 binary32; ESSL 1.00 §4.5.2 (highp range at least 2^-62 .. 2^62)
 */
// Floor for squared lengths and pow bases: 1e-18 is a normal float, and still representable
// in the smallest highp range ES 1.00 allows (2^-62 = 2.2e-19), so no GPU flushes it to zero.
const SB_TINY: f32 = 1.0e-18;

/* shadebook/common/safe.glsl: normalize and atan that never return NaN.
 * use:      fn sb_safeNormalize(v: vec4f, fallback: vec4f) -> vec4f
 * requires: WGSL (shadebook export's translation of the GLSL)
 * ref:      GLSL 4.60 §8.4 (normalize of a zero vector and atan(0, 0) are undefined)
 * domain:   sb_safeNormalize: v [-10, 10]; fallback [-1, 1]
 * edges:    sb_safeNormalize: v = 0
 * offdomain: sb_safeNormalize: |v|^2 <= SB_TINY (|v| <= 1e-9) gives fallback
 */
fn sb_safeNormalize4(v: vec4f, fallback: vec4f) -> vec4f {
    let l2: f32 = dot(v, v);
    if (l2 > SB_TINY) {
        return v * inverseSqrt(l2);
    } else {
        return fallback;
    }
}

/* shadebook/transform/quaternion.glsl: unit quaternions vec4(x, y, z, w) for rotations.
 * use:      fn sb_quatFromAxisAngle(axis: vec3f, a: f32) -> vec4f
 * use:      fn sb_quatMul(q: vec4f, r: vec4f) -> vec4f
 * use:      fn sb_quatConjugate(q: vec4f) -> vec4f
 * use:      fn sb_quatInverse(q: vec4f) -> vec4f
 * use:      fn sb_quatNormalize(q: vec4f) -> vec4f
 * use:      fn sb_quatRotate(q: vec4f, v: vec3f) -> vec3f
 * use:      fn sb_quatToMat3(q: vec4f) -> mat3x3f
 * use:      fn sb_quatFromMat3(R: mat3x3f) -> vec4f
 * use:      fn sb_quatNlerp(q0: vec4f, q1: vec4f, t: f32) -> vec4f
 * use:      fn sb_quatSlerp(q0: vec4f, q1: vec4f, t: f32) -> vec4f
 * requires: WGSL (shadebook export's translation of the GLSL)
 * ref:      the notes §1.1.3 (TODO there; filled in here); Shoemake, Animating Rotation with Quaternion Curves, SIGGRAPH 1985; Shepperd, J. Guidance and Control 1(3), 1978
 * domain:   sb_quatFromAxisAngle: axis [-1, 1]; a [-6.28, 6.28]
 * domain:   sb_quatMul: q unitquat; r unitquat
 * domain:   sb_quatConjugate: q unitquat
 * domain:   sb_quatInverse: q [-2, 2]
 * domain:   sb_quatNormalize: q [-2, 2]
 * domain:   sb_quatRotate: q unitquat; v [-10, 10]
 * domain:   sb_quatToMat3: q unitquat
 * domain:   sb_quatFromMat3: R rotation
 * domain:   sb_quatNlerp: q0 unitquat; q1 unitquat; t [0, 1]
 * domain:   sb_quatSlerp: q0 unitquat; q1 unitquat; t [0, 1]
 * edges:    sb_quatFromAxisAngle: axis = 0; a = 0
 * edges:    sb_quatInverse: q = 0
 * edges:    sb_quatNormalize: q = 0
 * edges:    sb_quatNlerp: q1 = q0; q1 = -q0; t = 0
 * edges:    sb_quatSlerp: q1 = q0; q1 = -q0; t = 0
 * offdomain: sb_quatFromAxisAngle: zero axis gives the identity vec4(0, 0, 0, 1)
 * offdomain: sb_quatRotate: a non-unit q rotates and scales by |q|^2
 * offdomain: sb_quatToMat3: a non-unit q gives a non-orthonormal matrix (finite)
 * offdomain: sb_quatInverse: |q|^2 <= SB_TINY gives the identity
 * offdomain: sb_quatNormalize: |q|^2 <= SB_TINY gives the identity
 * offdomain: sb_quatFromMat3: any matrix gives a unit quaternion (the branch's square root argument is always >= 1)
 * offdomain: sb_quatNlerp: q0 = -q1 is handled by the shortest-path flip; zero inputs give the identity
 * offdomain: sb_quatSlerp: zero inputs give the identity
 */
// q = (sin(a/2) k, cos(a/2)): a positive angle turns counter-clockwise about k, as sb_rotateAxis.
fn sb_quatFromAxisAngle(axis: vec3f, a: f32) -> vec4f {
    let l2: f32 = dot(axis, axis);
    if (l2 <= SB_TINY) {
        return vec4f(0.0, 0.0, 0.0, 1.0); // no axis: no rotation
    }
    let h: f32 = 0.5 * a;
    return vec4f(axis * (inverseSqrt(l2) * sin(h)), cos(h));
}

// Hamilton product q r: rotating by r, then by q.
fn sb_quatMul(q: vec4f, r: vec4f) -> vec4f {
    return vec4f(q.w * r.xyz + r.w * q.xyz + cross(q.xyz, r.xyz),
                 q.w * r.w - dot(q.xyz, r.xyz));
}

fn sb_quatConjugate(q: vec4f) -> vec4f {
    return vec4f(-q.xyz, q.w);
}

fn sb_quatInverse(q: vec4f) -> vec4f {
    let l2: f32 = dot(q, q);
    return select(vec4f(0.0, 0.0, 0.0, 1.0), vec4f(-q.xyz, q.w) / l2, l2 > SB_TINY);
}

fn sb_quatNormalize(q: vec4f) -> vec4f {
    return sb_safeNormalize4(q, vec4f(0.0, 0.0, 0.0, 1.0));
}

// q v q* for unit q, without building the matrix: v + w t + u x t with t = 2 u x v.
fn sb_quatRotate(q: vec4f, v: vec3f) -> vec3f {
    let t: vec3f = 2.0 * cross(q.xyz, v);
    return v + q.w * t + cross(q.xyz, t);
}

fn sb_quatToMat3(q: vec4f) -> mat3x3f {
    let x2: f32 = q.x + q.x; let y2: f32 = q.y + q.y; let z2: f32 = q.z + q.z;
    let xx: f32 = q.x * x2;  let yy: f32 = q.y * y2;  let zz: f32 = q.z * z2;
    let xy: f32 = q.x * y2;  let xz: f32 = q.x * z2;  let yz: f32 = q.y * z2;
    let wx: f32 = q.w * x2;  let wy: f32 = q.w * y2;  let wz: f32 = q.w * z2;
    return mat3x3f(1.0 - (yy + zz), xy + wz,         xz - wy,
                   xy - wz,         1.0 - (xx + zz), yz + wx,
                   xz + wy,         yz - wx,         1.0 - (xx + yy));
}

// Shepperd's method: divide by the largest of 4w^2, 4x^2, 4y^2, 4z^2, so no branch loses precision.
fn sb_quatFromMat3(R: mat3x3f) -> vec4f {
    let m00: f32 = R[0].x; let m11: f32 = R[1].y; let m22: f32 = R[2].z;
    let tr: f32 = m00 + m11 + m22;
    var q: vec4f;
    if (tr > 0.0) {
        let s: f32 = 2.0 * sqrt(tr + 1.0); // s = 4w
        q = vec4f(R[1].z - R[2].y, R[2].x - R[0].z, R[0].y - R[1].x, 0.25 * s * s) / s;
    } else if (m00 > m11 && m00 > m22) {
        let s: f32 = 2.0 * sqrt(1.0 + m00 - m11 - m22); // s = 4x
        q = vec4f(0.25 * s * s, R[1].x + R[0].y, R[2].x + R[0].z, R[1].z - R[2].y) / s;
    } else if (m11 > m22) {
        let s: f32 = 2.0 * sqrt(1.0 + m11 - m00 - m22); // s = 4y
        q = vec4f(R[1].x + R[0].y, 0.25 * s * s, R[2].y + R[1].z, R[2].x - R[0].z) / s;
    } else {
        let s: f32 = 2.0 * sqrt(1.0 + m22 - m00 - m11); // s = 4z
        q = vec4f(R[2].x + R[0].z, R[2].y + R[1].z, 0.25 * s * s, R[0].y - R[1].x) / s;
    }
    return sb_safeNormalize4(q, vec4f(0.0, 0.0, 0.0, 1.0)); // s >= 2 always; normalise off-domain input
}

// Normalised linear interpolation on the shorter arc (q and -q are the same rotation).
fn sb_quatNlerp(q0: vec4f, q1_in: vec4f, t: f32) -> vec4f {
    var q1 = q1_in;
    if (dot(q0, q1) < 0.0) {
        q1 = -q1;
    }
    return sb_safeNormalize4((1.0 - t) * q0 + t * q1, vec4f(0.0, 0.0, 0.0, 1.0));
}

// Spherical linear interpolation on the shorter arc; nlerp when the inputs are nearly equal, where
// sin(theta) -> 0 makes the slerp weights ill-conditioned. At the switch (dot 0.9995, a rotation of
// 0.063 rad) nlerp is off the slerp arc by at most 1.0e-6 rad of rotation, less below it.
fn sb_quatSlerp(q0: vec4f, q1_in: vec4f, t: f32) -> vec4f {
    var q1 = q1_in;
    var d: f32 = dot(q0, q1);
    if (d < 0.0) {
        q1 = -q1;
        d = -d;
    }
    var q: vec4f;
    if (d > 0.9995) {
        q = (1.0 - t) * q0 + t * q1;
    } else {
        let theta: f32 = acos(d);
        let invSin: f32 = 1.0 / sin(theta); // theta >= acos(0.9995) = 0.0316
        q = (sin((1.0 - t) * theta) * invSin) * q0 + (sin(t * theta) * invSin) * q1;
    }
    return sb_safeNormalize4(q, vec4f(0.0, 0.0, 0.0, 1.0));
}
