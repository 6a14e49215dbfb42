/* shadebook/transform/euler.glsl: Euler angles to rotation matrices and back (XYZ and ZYX).
 * use:      mat3 sb_eulerXYZToMat3(vec3 angles)
 * use:      vec3 sb_eulerXYZFromMat3(mat3 R)
 * use:      mat3 sb_eulerZYXToMat3(vec3 angles)
 * use:      vec3 sb_eulerZYXFromMat3(mat3 R)
 * requires: GLSL 1.10 / ES 1.00 and later
 * targets:  gl110 gl120 gl330 gl450 es100 es300 vk450
 * ref:      the notes §1.1.3 (TODO there; filled in here); Shoemake, Euler Angle Conversion, Graphics Gems IV (1994); GLM gtx/euler_angles
 * mirror:   harness/reference/shadebook/transform/euler.hpp
 * summary:  sb_eulerXYZToMat3: rotation matrix Rx Ry Rz from XYZ Euler angles in radians
 * summary:  sb_eulerXYZFromMat3: XYZ Euler angles of a rotation matrix, gimbal lock defined
 * summary:  sb_eulerZYXToMat3: rotation matrix Rz Ry Rx from ZYX (yaw-pitch-roll) Euler angles in radians
 * summary:  sb_eulerZYXFromMat3: ZYX (yaw-pitch-roll) Euler angles of a rotation matrix, gimbal lock defined
 * domain:   sb_eulerXYZToMat3: angles [-3.14, 3.14]
 * domain:   sb_eulerXYZFromMat3: R rotation
 * domain:   sb_eulerZYXToMat3: angles [-3.14, 3.14]
 * domain:   sb_eulerZYXFromMat3: R rotation
 * edges:    sb_eulerXYZToMat3: angles = 0
 * edges:    sb_eulerZYXToMat3: angles = 0
 * ops:      sb_eulerXYZToMat3: sin 3, cos 3, mul 16, add 4
 * ops:      sb_eulerXYZFromMat3: mul 6, add 3, sqrt 1, atan 3, sin 1, cos 1
 * ops:      sb_eulerZYXToMat3: sin 3, cos 3, mul 16, add 4
 * ops:      sb_eulerZYXFromMat3: mul 6, add 3, sqrt 1, atan 3, sin 1, cos 1
 * offdomain: sb_eulerXYZFromMat3: gimbal lock (|cos(angles.y)| <= SB_EPSILON): angles.x = 0 and angles.z carries the rotation; a matrix that is not a rotation gives finite angles (atan of its entries)
 * offdomain: sb_eulerZYXFromMat3: gimbal lock (|cos(angles.y)| <= SB_EPSILON): angles.z = 0 and angles.x carries the rotation; a matrix that is not a rotation gives finite angles
 */
#ifndef SB_TRANSFORM_EULER_GLSL
#define SB_TRANSFORM_EULER_GLSL

#include "shadebook/common/safe.glsl"

// angles.x, angles.y, angles.z are always the angles (radians) about the x, y and z axes; the
// name gives the order of the matrix product, left to right:
//   XYZ: R = Rx(angles.x) * Ry(angles.y) * Rz(angles.z)  (= glm::eulerAngleXYZ(x, y, z))
//   ZYX: R = Rz(angles.z) * Ry(angles.y) * Rx(angles.x)  (yaw-pitch-roll, = glm::eulerAngleZYX(z, y, x))
// R v applies the rightmost rotation first (extrinsic order), i.e. the leftmost first in body axes.
// From a matrix: angles.y in [-pi/2, pi/2], the others in [-pi, pi].

mat3 sb_eulerXYZToMat3(vec3 angles) {
    float ca = cos(angles.x); float sa = sin(angles.x);
    float cb = cos(angles.y); float sb = sin(angles.y);
    float cc = cos(angles.z); float sc = sin(angles.z);
    return mat3(cb * cc,                 sa * sb * cc + ca * sc,  sa * sc - ca * sb * cc,
                -cb * sc,                ca * cc - sa * sb * sc,  ca * sb * sc + sa * cc,
                sb,                      -sa * cb,                ca * cb);
}

vec3 sb_eulerXYZFromMat3(mat3 R) {
    // R[col][row]; R = [cb cc, -cb sc, sb; ..., -sa cb; ..., ca cb] row by row
    float cb = sqrt(R[0].x * R[0].x + R[1].x * R[1].x);
    float b = sb_safeAtan(R[2].x, cb);
    // at gimbal lock (cb ~ 0) x and z turn about the same axis: put it all into z
    float a = cb > SB_EPSILON ? sb_safeAtan(-R[2].y, R[2].z) : 0.0;
    float ca = cos(a);
    float sa = sin(a);
    // Rx(a)^T R = Ry(b) Rz(c), whose middle row is (sin c, cos c, 0): c stays consistent with a
    float c = sb_safeAtan(ca * R[0].y + sa * R[0].z, ca * R[1].y + sa * R[1].z);
    return vec3(a, b, c);
}

mat3 sb_eulerZYXToMat3(vec3 angles) {
    float ca = cos(angles.x); float sa = sin(angles.x);
    float cb = cos(angles.y); float sb = sin(angles.y);
    float cc = cos(angles.z); float sc = sin(angles.z);
    return mat3(cc * cb,                 sc * cb,                 -sb,
                cc * sb * sa - sc * ca,  sc * sb * sa + cc * ca,  cb * sa,
                cc * sb * ca + sc * sa,  sc * sb * ca - cc * sa,  cb * ca);
}

vec3 sb_eulerZYXFromMat3(mat3 R) {
    // R = [cc cb, ..., ...; sc cb, ..., ...; -sb, cb sa, cb ca] row by row
    float cb = sqrt(R[0].x * R[0].x + R[0].y * R[0].y);
    float b = sb_safeAtan(-R[0].z, cb);
    // at gimbal lock z and x turn about the same axis: put it all into x
    float c = cb > SB_EPSILON ? sb_safeAtan(R[0].y, R[0].x) : 0.0;
    float cc = cos(c);
    float sc = sin(c);
    // Rz(c)^T R = Ry(b) Rx(a), whose middle row is (0, cos a, -sin a)
    float a = sb_safeAtan(sc * R[2].x - cc * R[2].y, cc * R[1].y - sc * R[1].x);
    return vec3(a, b, c);
}

#endif
