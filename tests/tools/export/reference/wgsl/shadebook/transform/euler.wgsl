/* shadebook/common/constants.glsl: the constants every other file shares.
 * requires: WGSL (shadebook export's translation of the GLSL)
 * ref:      IEEE 754 binary32; ESSL 1.00 §4.5.2 (highp range at least 2^-62 .. 2^62)
 */
const SB_PI: f32 = 3.14159265358979323846;

// Smallest denominator, length or distance treated as non-zero: 1e-6 is about 8 float ULPs of 1,
// so a value below it is rounding noise for unit-scale inputs (attenuation, lengths, det).
const SB_EPSILON: f32 = 1.0e-6;

// Floor for squared lengths and pow bases: 1e-18 is a normal float, and still representable
// in the smallest highp range ES 1.00 allows (2^-62 = 2.2e-19), so no GPU flushes it to zero.
const SB_TINY: f32 = 1.0e-18;

/* shadebook/common/safe.glsl: normalize and atan that never return NaN.
 * use:      fn sb_safeAtan(y: f32, x: f32) -> f32
 * requires: WGSL (shadebook export's translation of the GLSL)
 * ref:      GLSL 4.60 §8.4 (normalize of a zero vector and atan(0, 0) are undefined)
 * domain:   sb_safeAtan: y [-10, 10]; x [-10, 10]
 * edges:    sb_safeAtan: x = 0; y = 0
 * offdomain: sb_safeAtan: |x| + |y| <= SB_TINY gives 0; y = +-0 gives 0 (x > 0) or pi (x < 0), the sign of the zero ignored
 */
// atan(0, 0) is undefined in GLSL, and GLSL does not require signed zeros: a zero y of either
// sign gives 0 for x > 0 and pi for x < 0, whatever the driver does with -0.0 (SwiftShader, which
// runs Chrome's WebGL where there is no GPU, returns pi for atan(-0.0, 1.0): a rotation taken
// apart by sb_eulerXYZFromMat3 came back turned by pi about x).
fn sb_safeAtan(y: f32, x: f32) -> f32 {
    return select(0.0, select(select(0.0, SB_PI, x < 0.0), atan2(y, x), y != 0.0), abs(x) + abs(y) > SB_TINY);
}

/* shadebook/transform/euler.glsl: Euler angles to rotation matrices and back (XYZ and ZYX).
 * use:      fn sb_eulerXYZToMat3(angles: vec3f) -> mat3x3f
 * use:      fn sb_eulerXYZFromMat3(R: mat3x3f) -> vec3f
 * use:      fn sb_eulerZYXToMat3(angles: vec3f) -> mat3x3f
 * use:      fn sb_eulerZYXFromMat3(R: mat3x3f) -> vec3f
 * requires: WGSL (shadebook export's translation of the GLSL)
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
fn sb_eulerXYZToMat3(angles: vec3f) -> mat3x3f {
    let ca: f32 = cos(angles.x); let sa: f32 = sin(angles.x);
    let cb: f32 = cos(angles.y); let sb: f32 = sin(angles.y);
    let cc: f32 = cos(angles.z); let sc: f32 = sin(angles.z);
    return mat3x3f(cb * cc,                    sa * sb * cc + ca * sc,  sa * sc - ca * sb * cc,
                   -cb * sc,                   ca * cc - sa * sb * sc,  ca * sb * sc + sa * cc,
                   sb,                      -sa * cb,                   ca * cb);
}

fn sb_eulerXYZFromMat3(R: mat3x3f) -> vec3f {
    // R[col][row]; R = [cb cc, -cb sc, sb; ..., -sa cb; ..., ca cb] row by row
    let cb: f32 = sqrt(R[0].x * R[0].x + R[1].x * R[1].x);
    let b: f32 = sb_safeAtan(R[2].x, cb);
    // at gimbal lock (cb ~ 0) x and z turn about the same axis: put it all into z
    var a: f32;
    if (cb > SB_EPSILON) {
        a = sb_safeAtan(-R[2].y, R[2].z);
    } else {
        a = 0.0;
    }
    let ca: f32 = cos(a);
    let sa: f32 = sin(a);
    // Rx(a)^T R = Ry(b) Rz(c), whose middle row is (sin c, cos c, 0): c stays consistent with a
    let c: f32 = sb_safeAtan(ca * R[0].y + sa * R[0].z, ca * R[1].y + sa * R[1].z);
    return vec3f(a, b, c);
}

fn sb_eulerZYXToMat3(angles: vec3f) -> mat3x3f {
    let ca: f32 = cos(angles.x); let sa: f32 = sin(angles.x);
    let cb: f32 = cos(angles.y); let sb: f32 = sin(angles.y);
    let cc: f32 = cos(angles.z); let sc: f32 = sin(angles.z);
    return mat3x3f(cc * cb,                    sc * cb,                 -sb,
                   cc * sb * sa - sc * ca,     sc * sb * sa + cc * ca,  cb * sa,
                   cc * sb * ca + sc * sa,     sc * sb * ca - cc * sa,  cb * ca);
}

fn sb_eulerZYXFromMat3(R: mat3x3f) -> vec3f {
    // R = [cc cb, ..., ...; sc cb, ..., ...; -sb, cb sa, cb ca] row by row
    let cb: f32 = sqrt(R[0].x * R[0].x + R[0].y * R[0].y);
    let b: f32 = sb_safeAtan(-R[0].z, cb);
    // at gimbal lock z and x turn about the same axis: put it all into x
    var c: f32;
    if (cb > SB_EPSILON) {
        c = sb_safeAtan(R[0].y, R[0].x);
    } else {
        c = 0.0;
    }
    let cc: f32 = cos(c);
    let sc: f32 = sin(c);
    // Rz(c)^T R = Ry(b) Rx(a), whose middle row is (0, cos a, -sin a)
    let a: f32 = sb_safeAtan(sc * R[2].x - cc * R[2].y, cc * R[1].y - sc * R[1].x);
    return vec3f(a, b, c);
}
