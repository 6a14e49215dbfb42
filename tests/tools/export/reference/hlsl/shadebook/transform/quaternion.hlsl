/* shadebook/common/constants.glsl: the constants every other file shares.
 * requires: HLSL, shader model 5.0 and later (shadebook export's translation of the GLSL)
 * ref:      IEEE 754 binary32; ESSL 1.00 §4.5.2 (highp range at least 2^-62 .. 2^62)
 */
#ifndef SB_TINY
// Floor for squared lengths and pow bases: 1e-18 is a normal float, and still representable
// in the smallest highp range ES 1.00 allows (2^-62 = 2.2e-19), so no GPU flushes it to zero.
#define SB_TINY 1.0e-18f
#endif

/* shadebook/common/safe.glsl: normalize and atan that never return NaN.
 * use:      float4 sb_safeNormalize(float4 v, float4 fallback)
 * requires: HLSL, shader model 5.0 and later (shadebook export's translation of the GLSL)
 * ref:      GLSL 4.60 §8.4 (normalize of a zero vector and atan(0, 0) are undefined)
 * domain:   sb_safeNormalize: v [-10, 10]; fallback [-1, 1]
 * edges:    sb_safeNormalize: v = 0
 * offdomain: sb_safeNormalize: |v|^2 <= SB_TINY (|v| <= 1e-9) gives fallback
 */
#ifndef SHADEBOOK_sb_safeNormalize_vec4_vec4
#define SHADEBOOK_sb_safeNormalize_vec4_vec4
float4 sb_safeNormalize(float4 v, float4 fallback) {
    float l2 = dot(v, v);
    return l2 > SB_TINY ? v * rsqrt(l2) : fallback;
}
#endif

/* shadebook/transform/quaternion.glsl: unit quaternions vec4(x, y, z, w) for rotations.
 * use:      float4 sb_quatFromAxisAngle(float3 axis, float a)
 * use:      float4 sb_quatMul(float4 q, float4 r)
 * use:      float4 sb_quatConjugate(float4 q)
 * use:      float4 sb_quatInverse(float4 q)
 * use:      float4 sb_quatNormalize(float4 q)
 * use:      float3 sb_quatRotate(float4 q, float3 v)
 * use:      float3x3 sb_quatToMat3(float4 q)
 * use:      float4 sb_quatFromMat3(float3x3 R)
 * use:      float4 sb_quatNlerp(float4 q0, float4 q1, float t)
 * use:      float4 sb_quatSlerp(float4 q0, float4 q1, float t)
 * requires: HLSL, shader model 5.0 and later (shadebook export's translation of the GLSL)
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
float4 sb_quatFromAxisAngle(float3 axis, float a) {
    float l2 = dot(axis, axis);
    if (l2 <= SB_TINY) {
        return float4(0.0f, 0.0f, 0.0f, 1.0f); // no axis: no rotation
    }
    float h = 0.5f * a;
    return float4(axis * (rsqrt(l2) * sin(h)), cos(h));
}
#endif

#ifndef SHADEBOOK_sb_quatMul_vec4_vec4
#define SHADEBOOK_sb_quatMul_vec4_vec4
// Hamilton product q r: rotating by r, then by q.
float4 sb_quatMul(float4 q, float4 r) {
    return float4(q.w * r.xyz + r.w * q.xyz + cross(q.xyz, r.xyz),
                  q.w * r.w - dot(q.xyz, r.xyz));
}
#endif

#ifndef SHADEBOOK_sb_quatConjugate_vec4
#define SHADEBOOK_sb_quatConjugate_vec4
float4 sb_quatConjugate(float4 q) {
    return float4(-q.xyz, q.w);
}
#endif

#ifndef SHADEBOOK_sb_quatInverse_vec4
#define SHADEBOOK_sb_quatInverse_vec4
float4 sb_quatInverse(float4 q) {
    float l2 = dot(q, q);
    return l2 > SB_TINY ? float4(-q.xyz, q.w) / l2 : float4(0.0f, 0.0f, 0.0f, 1.0f);
}
#endif

#ifndef SHADEBOOK_sb_quatNormalize_vec4
#define SHADEBOOK_sb_quatNormalize_vec4
float4 sb_quatNormalize(float4 q) {
    return sb_safeNormalize(q, float4(0.0f, 0.0f, 0.0f, 1.0f));
}
#endif

#ifndef SHADEBOOK_sb_quatRotate_vec4_vec3
#define SHADEBOOK_sb_quatRotate_vec4_vec3
// q v q* for unit q, without building the matrix: v + w t + u x t with t = 2 u x v.
float3 sb_quatRotate(float4 q, float3 v) {
    float3 t = 2.0f * cross(q.xyz, v);
    return v + q.w * t + cross(q.xyz, t);
}
#endif

#ifndef SHADEBOOK_sb_quatToMat3_vec4
#define SHADEBOOK_sb_quatToMat3_vec4
// HLSL: a matrix here is GLSL's with each GLSL column an HLSL row (m[i] is column i in both), so
// GLSL's m * v is mul(v, m) in HLSL, v * m is mul(m, v), and m * n is mul(n, m).
float3x3 sb_quatToMat3(float4 q) {
    float x2 = q.x + q.x; float y2 = q.y + q.y; float z2 = q.z + q.z;
    float xx = q.x * x2;  float yy = q.y * y2;  float zz = q.z * z2;
    float xy = q.x * y2;  float xz = q.x * z2;  float yz = q.y * z2;
    float wx = q.w * x2;  float wy = q.w * y2;  float wz = q.w * z2;
    return float3x3(1.0f - (yy + zz), xy + wz,          xz - wy,
                    xy - wz,          1.0f - (xx + zz), yz + wx,
                    xz + wy,          yz - wx,          1.0f - (xx + yy));
}
#endif

#ifndef SHADEBOOK_sb_quatFromMat3_mat3
#define SHADEBOOK_sb_quatFromMat3_mat3
// Shepperd's method: divide by the largest of 4w^2, 4x^2, 4y^2, 4z^2, so no branch loses precision.
// HLSL: a matrix here is GLSL's with each GLSL column an HLSL row (m[i] is column i in both), so
// GLSL's m * v is mul(v, m) in HLSL, v * m is mul(m, v), and m * n is mul(n, m).
float4 sb_quatFromMat3(float3x3 R) {
    float m00 = R[0].x; float m11 = R[1].y; float m22 = R[2].z;
    float tr = m00 + m11 + m22;
    float4 q;
    if (tr > 0.0f) {
        float s = 2.0f * sqrt(tr + 1.0f); // s = 4w
        q = float4(R[1].z - R[2].y, R[2].x - R[0].z, R[0].y - R[1].x, 0.25f * s * s) / s;
    } else if (m00 > m11 && m00 > m22) {
        float s = 2.0f * sqrt(1.0f + m00 - m11 - m22); // s = 4x
        q = float4(0.25f * s * s, R[1].x + R[0].y, R[2].x + R[0].z, R[1].z - R[2].y) / s;
    } else if (m11 > m22) {
        float s = 2.0f * sqrt(1.0f + m11 - m00 - m22); // s = 4y
        q = float4(R[1].x + R[0].y, 0.25f * s * s, R[2].y + R[1].z, R[2].x - R[0].z) / s;
    } else {
        float s = 2.0f * sqrt(1.0f + m22 - m00 - m11); // s = 4z
        q = float4(R[2].x + R[0].z, R[2].y + R[1].z, 0.25f * s * s, R[0].y - R[1].x) / s;
    }
    return sb_safeNormalize(q, float4(0.0f, 0.0f, 0.0f, 1.0f)); // s >= 2 always; normalise off-domain input
}
#endif

#ifndef SHADEBOOK_sb_quatNlerp_vec4_vec4_float
#define SHADEBOOK_sb_quatNlerp_vec4_vec4_float
// Normalised linear interpolation on the shorter arc (q and -q are the same rotation).
float4 sb_quatNlerp(float4 q0, float4 q1, float t) {
    if (dot(q0, q1) < 0.0f) {
        q1 = -q1;
    }
    return sb_safeNormalize((1.0f - t) * q0 + t * q1, float4(0.0f, 0.0f, 0.0f, 1.0f));
}
#endif

#ifndef SHADEBOOK_sb_quatSlerp_vec4_vec4_float
#define SHADEBOOK_sb_quatSlerp_vec4_vec4_float
// Spherical linear interpolation on the shorter arc; nlerp when the inputs are nearly equal, where
// sin(theta) -> 0 makes the slerp weights ill-conditioned. At the switch (dot 0.9995, a rotation of
// 0.063 rad) nlerp is off the slerp arc by at most 1.0e-6 rad of rotation, less below it.
float4 sb_quatSlerp(float4 q0, float4 q1, float t) {
    float d = dot(q0, q1);
    if (d < 0.0f) {
        q1 = -q1;
        d = -d;
    }
    float4 q;
    if (d > 0.9995f) {
        q = (1.0f - t) * q0 + t * q1;
    } else {
        float theta = acos(d);
        float invSin = 1.0f / sin(theta); // theta >= acos(0.9995) = 0.0316
        q = (sin((1.0f - t) * theta) * invSin) * q0 + (sin(t * theta) * invSin) * q1;
    }
    return sb_safeNormalize(q, float4(0.0f, 0.0f, 0.0f, 1.0f));
}
#endif
