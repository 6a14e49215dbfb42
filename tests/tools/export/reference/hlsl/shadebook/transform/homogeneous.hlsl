/* shadebook/common/constants.glsl: the constants every other file shares.
 * requires: HLSL, shader model 5.0 and later (shadebook export's translation of the GLSL)
 * ref:      IEEE 754 binary32; ESSL 1.00 §4.5.2 (highp range at least 2^-62 .. 2^62)
 */
#ifndef SB_TINY
// Floor for squared lengths and pow bases: 1e-18 is a normal float, and still representable
// in the smallest highp range ES 1.00 allows (2^-62 = 2.2e-19), so no GPU flushes it to zero.
#define SB_TINY 1.0e-18f
#endif

/* shadebook/transform/homogeneous.glsl: homogeneous 4x4 matrices from a basis and a translation.
 * use:      float4x4 sb_homogeneous(float3 x, float3 y, float3 z, float3 p)
 * use:      float4x4 sb_rigidInverse(float4x4 T)
 * use:      float4x4 sb_affineInverse(float4x4 T)
 * use:      float3x3 sb_linearPart(float4x4 T)
 * use:      float3 sb_transformPoint(float4x4 T, float3 p)
 * use:      float3 sb_transformDirection(float4x4 T, float3 d)
 * requires: HLSL, shader model 5.0 and later (shadebook export's translation of the GLSL)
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
#ifndef SHADEBOOK_sb_homogeneous_vec3_vec3_vec3_vec3
#define SHADEBOOK_sb_homogeneous_vec3_vec3_vec3_vec3
// The notes' matrix: basis vectors x, y, z of system B and origin p as columns, last row 0 0 0 1.
// Any linearly independent x, y, z give an affine transform; sb_rigidInverse needs them orthonormal.
// HLSL: a matrix here is GLSL's with each GLSL column an HLSL row (m[i] is column i in both), so
// GLSL's m * v is mul(v, m) in HLSL, v * m is mul(m, v), and m * n is mul(n, m).
float4x4 sb_homogeneous(float3 x, float3 y, float3 z, float3 p) {
    return float4x4(float4(x, 0.0f), float4(y, 0.0f), float4(z, 0.0f), float4(p, 1.0f));
}
#endif

#ifndef SHADEBOOK_sb_rigidInverse_mat4
#define SHADEBOOK_sb_rigidInverse_mat4
// (1.1.1): the rows of the inverse are the basis columns, the translation is -<p, x>, -<p, y>, -<p, z>.
// HLSL: a matrix here is GLSL's with each GLSL column an HLSL row (m[i] is column i in both), so
// GLSL's m * v is mul(v, m) in HLSL, v * m is mul(m, v), and m * n is mul(n, m).
float4x4 sb_rigidInverse(float4x4 T) {
    float3 x = T[0].xyz;
    float3 y = T[1].xyz;
    float3 z = T[2].xyz;
    float3 p = T[3].xyz;
    return float4x4(x.x, y.x, z.x, 0.0f,
                    x.y, y.y, z.y, 0.0f,
                    x.z, y.z, z.z, 0.0f,
                    -dot(p, x), -dot(p, y), -dot(p, z), 1.0f);
}
#endif

#ifndef SHADEBOOK_sb_affineInverse_mat4
#define SHADEBOOK_sb_affineInverse_mat4
// Any invertible linear part: the rows of A^-1 are (y x z, z x x, x x y) / det(A).
// HLSL: a matrix here is GLSL's with each GLSL column an HLSL row (m[i] is column i in both), so
// GLSL's m * v is mul(v, m) in HLSL, v * m is mul(m, v), and m * n is mul(n, m).
float4x4 sb_affineInverse(float4x4 T) {
    float3 x = T[0].xyz;
    float3 y = T[1].xyz;
    float3 z = T[2].xyz;
    float3 p = T[3].xyz;
    float3 r0 = cross(y, z);
    float3 r1 = cross(z, x);
    float3 r2 = cross(x, y);
    float det = dot(x, r0);
    float invDet = abs(det) > SB_TINY ? 1.0f / det : 0.0f; // singular: zero matrix, not Inf
    r0 *= invDet;
    r1 *= invDet;
    r2 *= invDet;
    return float4x4(r0.x, r1.x, r2.x, 0.0f,
                    r0.y, r1.y, r2.y, 0.0f,
                    r0.z, r1.z, r2.z, 0.0f,
                    -dot(r0, p), -dot(r1, p), -dot(r2, p), 1.0f);
}
#endif

#ifndef SHADEBOOK_sb_linearPart_mat4
#define SHADEBOOK_sb_linearPart_mat4
// mat3(mat4) does not exist in GLSL 1.10 / ES 1.00.
// HLSL: a matrix here is GLSL's with each GLSL column an HLSL row (m[i] is column i in both), so
// GLSL's m * v is mul(v, m) in HLSL, v * m is mul(m, v), and m * n is mul(n, m).
float3x3 sb_linearPart(float4x4 T) {
    return float3x3(T[0].xyz, T[1].xyz, T[2].xyz);
}
#endif

#ifndef SHADEBOOK_sb_transformPoint_mat4_vec3
#define SHADEBOOK_sb_transformPoint_mat4_vec3
// HLSL: a matrix here is GLSL's with each GLSL column an HLSL row (m[i] is column i in both), so
// GLSL's m * v is mul(v, m) in HLSL, v * m is mul(m, v), and m * n is mul(n, m).
float3 sb_transformPoint(float4x4 T, float3 p) {
    return (mul(float4(p, 1.0f), T)).xyz;
}
#endif

#ifndef SHADEBOOK_sb_transformDirection_mat4_vec3
#define SHADEBOOK_sb_transformDirection_mat4_vec3
// HLSL: a matrix here is GLSL's with each GLSL column an HLSL row (m[i] is column i in both), so
// GLSL's m * v is mul(v, m) in HLSL, v * m is mul(m, v), and m * n is mul(n, m).
float3 sb_transformDirection(float4x4 T, float3 d) {
    return (mul(float4(d, 0.0f), T)).xyz;
}
#endif
