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

/* shadebook/transform/rotation.glsl: rotations about the coordinate axes and about any axis.
 * use:      mat3 sb_rotateX(float a)
 * use:      mat3 sb_rotateY(float a)
 * use:      mat3 sb_rotateZ(float a)
 * use:      mat3 sb_rotateAxis(vec3 axis, float a)
 * requires: GLSL 1.10 / ES 1.00 and later
 * targets:  gl110 gl120 gl330 gl450 es100 es300 vk450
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
#ifndef SHADEBOOK_sb_rotateX_float
#define SHADEBOOK_sb_rotateX_float
// Right-handed: a positive angle turns counter-clockwise seen from the positive axis looking
// toward the origin (sb_rotateZ(pi/2) maps x to y). Constructors are column-major: each vec3
// below is a column of the notes' matrix.
mat3 sb_rotateX(float a) {
    float c = cos(a);
    float s = sin(a);
    return mat3(1.0, 0.0, 0.0,
                0.0,   c,   s,
                0.0,  -s,   c);
}
#endif

#ifndef SHADEBOOK_sb_rotateY_float
#define SHADEBOOK_sb_rotateY_float
mat3 sb_rotateY(float a) {
    float c = cos(a);
    float s = sin(a);
    return mat3(  c, 0.0,  -s,
                0.0, 1.0, 0.0,
                  s, 0.0,   c);
}
#endif

#ifndef SHADEBOOK_sb_rotateZ_float
#define SHADEBOOK_sb_rotateZ_float
mat3 sb_rotateZ(float a) {
    float c = cos(a);
    float s = sin(a);
    return mat3(  c,   s, 0.0,
                 -s,   c, 0.0,
                0.0, 0.0, 1.0);
}
#endif

#ifndef SHADEBOOK_sb_rotateAxis_vec3_float
#define SHADEBOOK_sb_rotateAxis_vec3_float
mat3 sb_rotateAxis(vec3 axis, float a) {
    // Rodrigues: R = cos(a) I + sin(a) [k]x + (1 - cos(a)) k k^T, k = axis / |axis|
    float l2 = dot(axis, axis);
    if (l2 <= SB_TINY) {
        return mat3(1.0); // no axis: no rotation
    }
    vec3 k = axis * inversesqrt(l2);
    float c = cos(a);
    float s = sin(a);
    float t = 1.0 - c;
    return mat3(t * k.x * k.x + c,       t * k.x * k.y + s * k.z, t * k.x * k.z - s * k.y,
                t * k.x * k.y - s * k.z, t * k.y * k.y + c,       t * k.y * k.z + s * k.x,
                t * k.x * k.z + s * k.y, t * k.y * k.z - s * k.x, t * k.z * k.z + c);
}
#endif
