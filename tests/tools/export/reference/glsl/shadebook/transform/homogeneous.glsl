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

/* shadebook/transform/homogeneous.glsl: homogeneous 4x4 matrices from a basis and a translation.
 * use:      mat4 sb_homogeneous(vec3 x, vec3 y, vec3 z, vec3 p)
 * use:      mat4 sb_rigidInverse(mat4 T)
 * use:      mat4 sb_affineInverse(mat4 T)
 * use:      mat3 sb_linearPart(mat4 T)
 * use:      vec3 sb_transformPoint(mat4 T, vec3 p)
 * use:      vec3 sb_transformDirection(mat4 T, vec3 d)
 * requires: GLSL 1.10 / ES 1.00 and later (no inverse, transpose or mat3(mat4) needed)
 * targets:  gl110 gl120 gl330 gl450 es100 es300 vk450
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
mat4 sb_homogeneous(vec3 x, vec3 y, vec3 z, vec3 p) {
    return mat4(vec4(x, 0.0), vec4(y, 0.0), vec4(z, 0.0), vec4(p, 1.0));
}
#endif

#ifndef SHADEBOOK_sb_rigidInverse_mat4
#define SHADEBOOK_sb_rigidInverse_mat4
// (1.1.1): the rows of the inverse are the basis columns, the translation is -<p, x>, -<p, y>, -<p, z>.
mat4 sb_rigidInverse(mat4 T) {
    vec3 x = T[0].xyz;
    vec3 y = T[1].xyz;
    vec3 z = T[2].xyz;
    vec3 p = T[3].xyz;
    return mat4(x.x, y.x, z.x, 0.0,
                x.y, y.y, z.y, 0.0,
                x.z, y.z, z.z, 0.0,
                -dot(p, x), -dot(p, y), -dot(p, z), 1.0);
}
#endif

#ifndef SHADEBOOK_sb_affineInverse_mat4
#define SHADEBOOK_sb_affineInverse_mat4
// Any invertible linear part: the rows of A^-1 are (y x z, z x x, x x y) / det(A).
mat4 sb_affineInverse(mat4 T) {
    vec3 x = T[0].xyz;
    vec3 y = T[1].xyz;
    vec3 z = T[2].xyz;
    vec3 p = T[3].xyz;
    vec3 r0 = cross(y, z);
    vec3 r1 = cross(z, x);
    vec3 r2 = cross(x, y);
    float det = dot(x, r0);
    float invDet = abs(det) > SB_TINY ? 1.0 / det : 0.0; // singular: zero matrix, not Inf
    r0 *= invDet;
    r1 *= invDet;
    r2 *= invDet;
    return mat4(r0.x, r1.x, r2.x, 0.0,
                r0.y, r1.y, r2.y, 0.0,
                r0.z, r1.z, r2.z, 0.0,
                -dot(r0, p), -dot(r1, p), -dot(r2, p), 1.0);
}
#endif

#ifndef SHADEBOOK_sb_linearPart_mat4
#define SHADEBOOK_sb_linearPart_mat4
// mat3(mat4) does not exist in GLSL 1.10 / ES 1.00.
mat3 sb_linearPart(mat4 T) {
    return mat3(T[0].xyz, T[1].xyz, T[2].xyz);
}
#endif

#ifndef SHADEBOOK_sb_transformPoint_mat4_vec3
#define SHADEBOOK_sb_transformPoint_mat4_vec3
vec3 sb_transformPoint(mat4 T, vec3 p) {
    return (T * vec4(p, 1.0)).xyz;
}
#endif

#ifndef SHADEBOOK_sb_transformDirection_mat4_vec3
#define SHADEBOOK_sb_transformDirection_mat4_vec3
vec3 sb_transformDirection(mat4 T, vec3 d) {
    return (T * vec4(d, 0.0)).xyz;
}
#endif
