/* shadebook/common/constants.glsl: the constants every other file shares.
 * requires: HLSL, shader model 5.0 and later (shadebook export's translation of the GLSL)
 * ref:      IEEE 754 binary32; ESSL 1.00 §4.5.2 (highp range at least 2^-62 .. 2^62)
 */
#ifndef SB_PI
#define SB_PI      3.14159265358979323846f
#endif

#ifndef SB_EPSILON
// Smallest denominator, length or distance treated as non-zero: 1e-6 is about 8 float ULPs of 1,
// so a value below it is rounding noise for unit-scale inputs (attenuation, lengths, det).
#define SB_EPSILON 1.0e-6f
#endif

#ifndef SB_TINY
// Floor for squared lengths and pow bases: 1e-18 is a normal float, and still representable
// in the smallest highp range ES 1.00 allows (2^-62 = 2.2e-19), so no GPU flushes it to zero.
#define SB_TINY 1.0e-18f
#endif

/* shadebook/common/safe.glsl: normalize and atan that never return NaN.
 * use:      float sb_safeAtan(float y, float x)
 * requires: HLSL, shader model 5.0 and later (shadebook export's translation of the GLSL)
 * ref:      GLSL 4.60 §8.4 (normalize of a zero vector and atan(0, 0) are undefined)
 * domain:   sb_safeAtan: y [-10, 10]; x [-10, 10]
 * edges:    sb_safeAtan: x = 0; y = 0
 * offdomain: sb_safeAtan: |x| + |y| <= SB_TINY gives 0; y = +-0 gives 0 (x > 0) or pi (x < 0), the sign of the zero ignored
 */
#ifndef SHADEBOOK_sb_safeAtan_float_float
#define SHADEBOOK_sb_safeAtan_float_float
// atan(0, 0) is undefined in GLSL, and GLSL does not require signed zeros: a zero y of either
// sign gives 0 for x > 0 and pi for x < 0, whatever the driver does with -0.0 (SwiftShader, which
// runs Chrome's WebGL where there is no GPU, returns pi for atan(-0.0, 1.0): a rotation taken
// apart by sb_eulerXYZFromMat3 came back turned by pi about x).
float sb_safeAtan(float y, float x) {
    return abs(x) + abs(y) > SB_TINY ? (y != 0.0f ? atan2(y, x) : (x < 0.0f ? SB_PI : 0.0f)) : 0.0f;
}
#endif

/* shadebook/transform/euler.glsl: Euler angles to rotation matrices and back (XYZ and ZYX).
 * use:      float3x3 sb_eulerXYZToMat3(float3 angles)
 * use:      float3 sb_eulerXYZFromMat3(float3x3 R)
 * use:      float3x3 sb_eulerZYXToMat3(float3 angles)
 * use:      float3 sb_eulerZYXFromMat3(float3x3 R)
 * requires: HLSL, shader model 5.0 and later (shadebook export's translation of the GLSL)
 * ref:      the notes §1.1.3 (TODO there; filled in here); Shoemake, Euler Angle Conversion, Graphics Gems IV (1994); GLM gtx/euler_angles
 * domain:   sb_eulerXYZToMat3: angles [-3.14, 3.14]
 * domain:   sb_eulerXYZFromMat3: R rotation
 * domain:   sb_eulerZYXToMat3: angles [-3.14, 3.14]
 * domain:   sb_eulerZYXFromMat3: R rotation
 * edges:    sb_eulerXYZToMat3: angles = 0
 * edges:    sb_eulerZYXToMat3: angles = 0
 * offdomain: sb_eulerXYZFromMat3: gimbal lock (|cos(angles.y)| <= SB_EPSILON): angles.x = 0 and angles.z carries the rotation; a matrix that is not a rotation gives finite angles (atan of its entries)
 * offdomain: sb_eulerZYXFromMat3: gimbal lock (|cos(angles.y)| <= SB_EPSILON): angles.z = 0 and angles.x carries the rotation; a matrix that is not a rotation gives finite angles
 */
#ifndef SHADEBOOK_sb_eulerXYZToMat3_vec3
#define SHADEBOOK_sb_eulerXYZToMat3_vec3
// HLSL: a matrix here is GLSL's with each GLSL column an HLSL row (m[i] is column i in both), so
// GLSL's m * v is mul(v, m) in HLSL, v * m is mul(m, v), and m * n is mul(n, m).
float3x3 sb_eulerXYZToMat3(float3 angles) {
    float ca = cos(angles.x); float sa = sin(angles.x);
    float cb = cos(angles.y); float sb = sin(angles.y);
    float cc = cos(angles.z); float sc = sin(angles.z);
    return float3x3(cb * cc,                 sa * sb * cc + ca * sc,  sa * sc - ca * sb * cc,
                    -cb * sc,                ca * cc - sa * sb * sc,  ca * sb * sc + sa * cc,
                    sb,                      -sa * cb,                ca * cb);
}
#endif

#ifndef SHADEBOOK_sb_eulerXYZFromMat3_mat3
#define SHADEBOOK_sb_eulerXYZFromMat3_mat3
// HLSL: a matrix here is GLSL's with each GLSL column an HLSL row (m[i] is column i in both), so
// GLSL's m * v is mul(v, m) in HLSL, v * m is mul(m, v), and m * n is mul(n, m).
float3 sb_eulerXYZFromMat3(float3x3 R) {
    // R[col][row]; R = [cb cc, -cb sc, sb; ..., -sa cb; ..., ca cb] row by row
    float cb = sqrt(R[0].x * R[0].x + R[1].x * R[1].x);
    float b = sb_safeAtan(R[2].x, cb);
    // at gimbal lock (cb ~ 0) x and z turn about the same axis: put it all into z
    float a = cb > SB_EPSILON ? sb_safeAtan(-R[2].y, R[2].z) : 0.0f;
    float ca = cos(a);
    float sa = sin(a);
    // Rx(a)^T R = Ry(b) Rz(c), whose middle row is (sin c, cos c, 0): c stays consistent with a
    float c = sb_safeAtan(ca * R[0].y + sa * R[0].z, ca * R[1].y + sa * R[1].z);
    return float3(a, b, c);
}
#endif

#ifndef SHADEBOOK_sb_eulerZYXToMat3_vec3
#define SHADEBOOK_sb_eulerZYXToMat3_vec3
// HLSL: a matrix here is GLSL's with each GLSL column an HLSL row (m[i] is column i in both), so
// GLSL's m * v is mul(v, m) in HLSL, v * m is mul(m, v), and m * n is mul(n, m).
float3x3 sb_eulerZYXToMat3(float3 angles) {
    float ca = cos(angles.x); float sa = sin(angles.x);
    float cb = cos(angles.y); float sb = sin(angles.y);
    float cc = cos(angles.z); float sc = sin(angles.z);
    return float3x3(cc * cb,                 sc * cb,                 -sb,
                    cc * sb * sa - sc * ca,  sc * sb * sa + cc * ca,  cb * sa,
                    cc * sb * ca + sc * sa,  sc * sb * ca - cc * sa,  cb * ca);
}
#endif

#ifndef SHADEBOOK_sb_eulerZYXFromMat3_mat3
#define SHADEBOOK_sb_eulerZYXFromMat3_mat3
// HLSL: a matrix here is GLSL's with each GLSL column an HLSL row (m[i] is column i in both), so
// GLSL's m * v is mul(v, m) in HLSL, v * m is mul(m, v), and m * n is mul(n, m).
float3 sb_eulerZYXFromMat3(float3x3 R) {
    // R = [cc cb, ..., ...; sc cb, ..., ...; -sb, cb sa, cb ca] row by row
    float cb = sqrt(R[0].x * R[0].x + R[0].y * R[0].y);
    float b = sb_safeAtan(-R[0].z, cb);
    // at gimbal lock z and x turn about the same axis: put it all into x
    float c = cb > SB_EPSILON ? sb_safeAtan(R[0].y, R[0].x) : 0.0f;
    float cc = cos(c);
    float sc = sin(c);
    // Rz(c)^T R = Ry(b) Rx(a), whose middle row is (0, cos a, -sin a)
    float a = sb_safeAtan(sc * R[2].x - cc * R[2].y, cc * R[1].y - sc * R[1].x);
    return float3(a, b, c);
}
#endif
