/* shadebook/common/constants.glsl: the constants every other file shares.
 * requires: HLSL, shader model 5.0 and later (shadebook export's translation of the GLSL)
 * ref:      IEEE 754 binary32; ESSL 1.00 §4.5.2 (highp range at least 2^-62 .. 2^62)
 */
#ifndef SB_TINY
// Floor for squared lengths and pow bases: 1e-18 is a normal float, and still representable
// in the smallest highp range ES 1.00 allows (2^-62 = 2.2e-19), so no GPU flushes it to zero.
#define SB_TINY 1.0e-18f
#endif

/* shadebook/transform/rotation.glsl: rotations about the coordinate axes and about any axis.
 * use:      float3x3 sb_rotateX(float a)
 * use:      float3x3 sb_rotateY(float a)
 * use:      float3x3 sb_rotateZ(float a)
 * use:      float3x3 sb_rotateAxis(float3 axis, float a)
 * requires: HLSL, shader model 5.0 and later (shadebook export's translation of the GLSL)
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
// HLSL: a matrix here is GLSL's with each GLSL column an HLSL row (m[i] is column i in both), so
// GLSL's m * v is mul(v, m) in HLSL, v * m is mul(m, v), and m * n is mul(n, m).
float3x3 sb_rotateX(float a) {
    float c = cos(a);
    float s = sin(a);
    return float3x3(1.0f, 0.0f, 0.0f,
                    0.0f,   c,   s,
                    0.0f,  -s,   c);
}
#endif

#ifndef SHADEBOOK_sb_rotateY_float
#define SHADEBOOK_sb_rotateY_float
// HLSL: a matrix here is GLSL's with each GLSL column an HLSL row (m[i] is column i in both), so
// GLSL's m * v is mul(v, m) in HLSL, v * m is mul(m, v), and m * n is mul(n, m).
float3x3 sb_rotateY(float a) {
    float c = cos(a);
    float s = sin(a);
    return float3x3(  c, 0.0f,  -s,
                    0.0f, 1.0f, 0.0f,
                      s, 0.0f,   c);
}
#endif

#ifndef SHADEBOOK_sb_rotateZ_float
#define SHADEBOOK_sb_rotateZ_float
// HLSL: a matrix here is GLSL's with each GLSL column an HLSL row (m[i] is column i in both), so
// GLSL's m * v is mul(v, m) in HLSL, v * m is mul(m, v), and m * n is mul(n, m).
float3x3 sb_rotateZ(float a) {
    float c = cos(a);
    float s = sin(a);
    return float3x3(  c,   s, 0.0f,
                     -s,   c, 0.0f,
                    0.0f, 0.0f, 1.0f);
}
#endif

#ifndef SHADEBOOK_sb_rotateAxis_vec3_float
#define SHADEBOOK_sb_rotateAxis_vec3_float
// HLSL: a matrix here is GLSL's with each GLSL column an HLSL row (m[i] is column i in both), so
// GLSL's m * v is mul(v, m) in HLSL, v * m is mul(m, v), and m * n is mul(n, m).
float3x3 sb_rotateAxis(float3 axis, float a) {
    // Rodrigues: R = cos(a) I + sin(a) [k]x + (1 - cos(a)) k k^T, k = axis / |axis|
    float l2 = dot(axis, axis);
    if (l2 <= SB_TINY) {
        return float3x3(1.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.0f, 1.0f); // no axis: no rotation
    }
    float3 k = axis * rsqrt(l2);
    float c = cos(a);
    float s = sin(a);
    float t = 1.0f - c;
    return float3x3(t * k.x * k.x + c,       t * k.x * k.y + s * k.z, t * k.x * k.z - s * k.y,
                    t * k.x * k.y - s * k.z, t * k.y * k.y + c,       t * k.y * k.z + s * k.x,
                    t * k.x * k.z + s * k.y, t * k.y * k.z - s * k.x, t * k.z * k.z + c);
}
#endif
