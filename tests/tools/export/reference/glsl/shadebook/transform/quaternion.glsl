/* shadebook/common/constants.glsl: the constants every other file shares.
 * requires: GLSL 1.10 / ES 1.00 and later
 * targets:  gl110 gl120 gl330 gl450 es100 es300 vk450
 * ref:      IEEE 754 binary32; ESSL 1.00 §4.5.2 (highp range at least 2^-62 .. 2^62)
 */
#ifndef SB_TINY
// Floor for squared lengths and pow bases: 1e-18 is a normal float, and still representable
// in the smallest highp range ES 1.00 allows (2^-62 = 2.2e-19), so no GPU flushes it to zero.
#define SB_TINY 1.0e-18
#endif

/* shadebook/common/safe.glsl: normalize and atan that never return NaN.
 * use:      vec4 sb_safeNormalize(vec4 v, vec4 fallback)
 * requires: GLSL 1.10 / ES 1.00 and later
 * targets:  gl110 gl120 gl330 gl450 es100 es300 vk450
 * ref:      GLSL 4.60 §8.4 (normalize of a zero vector and atan(0, 0) are undefined)
 * domain:   sb_safeNormalize: v [-10, 10]; fallback [-1, 1]
 * edges:    sb_safeNormalize: v = 0
 * offdomain: sb_safeNormalize: |v|^2 <= SB_TINY (|v| <= 1e-9) gives fallback
 */
#ifndef SHADEBOOK_sb_safeNormalize_vec4_vec4
#define SHADEBOOK_sb_safeNormalize_vec4_vec4
vec4 sb_safeNormalize(vec4 v, vec4 fallback) {
    float l2 = dot(v, v);
    return l2 > SB_TINY ? v * inversesqrt(l2) : fallback;
}
#endif

/* shadebook/transform/quaternion.glsl: unit quaternions vec4(x, y, z, w) for rotations.
 * use:      vec4 sb_quatFromAxisAngle(vec3 axis, float a)
 * use:      vec4 sb_quatMul(vec4 q, vec4 r)
 * use:      vec4 sb_quatConjugate(vec4 q)
 * use:      vec4 sb_quatInverse(vec4 q)
 * use:      vec4 sb_quatNormalize(vec4 q)
 * use:      vec3 sb_quatRotate(vec4 q, vec3 v)
 * use:      mat3 sb_quatToMat3(vec4 q)
 * use:      vec4 sb_quatFromMat3(mat3 R)
 * use:      vec4 sb_quatNlerp(vec4 q0, vec4 q1, float t)
 * use:      vec4 sb_quatSlerp(vec4 q0, vec4 q1, float t)
 * requires: GLSL 1.10 / ES 1.00 and later
 * targets:  gl110 gl120 gl330 gl450 es100 es300 vk450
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
#ifndef SHADEBOOK_sb_quatFromAxisAngle_vec3_float
#define SHADEBOOK_sb_quatFromAxisAngle_vec3_float
// q = (sin(a/2) k, cos(a/2)): a positive angle turns counter-clockwise about k, as sb_rotateAxis.
vec4 sb_quatFromAxisAngle(vec3 axis, float a) {
    float l2 = dot(axis, axis);
    if (l2 <= SB_TINY) {
        return vec4(0.0, 0.0, 0.0, 1.0); // no axis: no rotation
    }
    float h = 0.5 * a;
    return vec4(axis * (inversesqrt(l2) * sin(h)), cos(h));
}
#endif

#ifndef SHADEBOOK_sb_quatMul_vec4_vec4
#define SHADEBOOK_sb_quatMul_vec4_vec4
// Hamilton product q r: rotating by r, then by q.
vec4 sb_quatMul(vec4 q, vec4 r) {
    return vec4(q.w * r.xyz + r.w * q.xyz + cross(q.xyz, r.xyz),
                q.w * r.w - dot(q.xyz, r.xyz));
}
#endif

#ifndef SHADEBOOK_sb_quatConjugate_vec4
#define SHADEBOOK_sb_quatConjugate_vec4
vec4 sb_quatConjugate(vec4 q) {
    return vec4(-q.xyz, q.w);
}
#endif

#ifndef SHADEBOOK_sb_quatInverse_vec4
#define SHADEBOOK_sb_quatInverse_vec4
vec4 sb_quatInverse(vec4 q) {
    float l2 = dot(q, q);
    return l2 > SB_TINY ? vec4(-q.xyz, q.w) / l2 : vec4(0.0, 0.0, 0.0, 1.0);
}
#endif

#ifndef SHADEBOOK_sb_quatNormalize_vec4
#define SHADEBOOK_sb_quatNormalize_vec4
vec4 sb_quatNormalize(vec4 q) {
    return sb_safeNormalize(q, vec4(0.0, 0.0, 0.0, 1.0));
}
#endif

#ifndef SHADEBOOK_sb_quatRotate_vec4_vec3
#define SHADEBOOK_sb_quatRotate_vec4_vec3
// q v q* for unit q, without building the matrix: v + w t + u x t with t = 2 u x v.
vec3 sb_quatRotate(vec4 q, vec3 v) {
    vec3 t = 2.0 * cross(q.xyz, v);
    return v + q.w * t + cross(q.xyz, t);
}
#endif

#ifndef SHADEBOOK_sb_quatToMat3_vec4
#define SHADEBOOK_sb_quatToMat3_vec4
mat3 sb_quatToMat3(vec4 q) {
    float x2 = q.x + q.x; float y2 = q.y + q.y; float z2 = q.z + q.z;
    float xx = q.x * x2;  float yy = q.y * y2;  float zz = q.z * z2;
    float xy = q.x * y2;  float xz = q.x * z2;  float yz = q.y * z2;
    float wx = q.w * x2;  float wy = q.w * y2;  float wz = q.w * z2;
    return mat3(1.0 - (yy + zz), xy + wz,         xz - wy,
                xy - wz,         1.0 - (xx + zz), yz + wx,
                xz + wy,         yz - wx,         1.0 - (xx + yy));
}
#endif

#ifndef SHADEBOOK_sb_quatFromMat3_mat3
#define SHADEBOOK_sb_quatFromMat3_mat3
// Shepperd's method: divide by the largest of 4w^2, 4x^2, 4y^2, 4z^2, so no branch loses precision.
vec4 sb_quatFromMat3(mat3 R) {
    float m00 = R[0].x; float m11 = R[1].y; float m22 = R[2].z;
    float tr = m00 + m11 + m22;
    vec4 q;
    if (tr > 0.0) {
        float s = 2.0 * sqrt(tr + 1.0); // s = 4w
        q = vec4(R[1].z - R[2].y, R[2].x - R[0].z, R[0].y - R[1].x, 0.25 * s * s) / s;
    } else if (m00 > m11 && m00 > m22) {
        float s = 2.0 * sqrt(1.0 + m00 - m11 - m22); // s = 4x
        q = vec4(0.25 * s * s, R[1].x + R[0].y, R[2].x + R[0].z, R[1].z - R[2].y) / s;
    } else if (m11 > m22) {
        float s = 2.0 * sqrt(1.0 + m11 - m00 - m22); // s = 4y
        q = vec4(R[1].x + R[0].y, 0.25 * s * s, R[2].y + R[1].z, R[2].x - R[0].z) / s;
    } else {
        float s = 2.0 * sqrt(1.0 + m22 - m00 - m11); // s = 4z
        q = vec4(R[2].x + R[0].z, R[2].y + R[1].z, 0.25 * s * s, R[0].y - R[1].x) / s;
    }
    return sb_safeNormalize(q, vec4(0.0, 0.0, 0.0, 1.0)); // s >= 2 always; normalise off-domain input
}
#endif

#ifndef SHADEBOOK_sb_quatNlerp_vec4_vec4_float
#define SHADEBOOK_sb_quatNlerp_vec4_vec4_float
// Normalised linear interpolation on the shorter arc (q and -q are the same rotation).
vec4 sb_quatNlerp(vec4 q0, vec4 q1, float t) {
    if (dot(q0, q1) < 0.0) {
        q1 = -q1;
    }
    return sb_safeNormalize((1.0 - t) * q0 + t * q1, vec4(0.0, 0.0, 0.0, 1.0));
}
#endif

#ifndef SHADEBOOK_sb_quatSlerp_vec4_vec4_float
#define SHADEBOOK_sb_quatSlerp_vec4_vec4_float
// Spherical linear interpolation on the shorter arc; nlerp when the inputs are nearly equal, where
// sin(theta) -> 0 makes the slerp weights ill-conditioned. At the switch (dot 0.9995, a rotation of
// 0.063 rad) nlerp is off the slerp arc by at most 1.0e-6 rad of rotation, less below it.
vec4 sb_quatSlerp(vec4 q0, vec4 q1, float t) {
    float d = dot(q0, q1);
    if (d < 0.0) {
        q1 = -q1;
        d = -d;
    }
    vec4 q;
    if (d > 0.9995) {
        q = (1.0 - t) * q0 + t * q1;
    } else {
        float theta = acos(d);
        float invSin = 1.0 / sin(theta); // theta >= acos(0.9995) = 0.0316
        q = (sin((1.0 - t) * theta) * invSin) * q0 + (sin(t * theta) * invSin) * q1;
    }
    return sb_safeNormalize(q, vec4(0.0, 0.0, 0.0, 1.0));
}
#endif
