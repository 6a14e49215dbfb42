/* shadebook/common/constants.glsl: the constants every other file shares.
 * requires: GLSL 1.10 / ES 1.00 and later
 * targets:  gl110 gl120 gl330 gl450 es100 es300 vk450
 * ref:      IEEE 754 binary32; ESSL 1.00 §4.5.2 (highp range at least 2^-62 .. 2^62)
 */
#ifndef SB_PI
#define SB_PI      3.14159265358979323846
#endif

#ifndef SB_TINY
// Floor for squared lengths and pow bases: 1e-18 is a normal float, and still representable
// in the smallest highp range ES 1.00 allows (2^-62 = 2.2e-19), so no GPU flushes it to zero.
#define SB_TINY 1.0e-18
#endif

/* shadebook/common/safe.glsl: normalize and atan that never return NaN.
 * use:      vec2 sb_safeNormalize(vec2 v, vec2 fallback)
 * use:      vec3 sb_safeNormalize(vec3 v, vec3 fallback)
 * use:      vec4 sb_safeNormalize(vec4 v, vec4 fallback)
 * use:      float sb_safeAtan(float y, float x)
 * use:      float sb_safePow(float x, float y)
 * requires: GLSL 1.10 / ES 1.00 and later
 * targets:  gl110 gl120 gl330 gl450 es100 es300 vk450
 * ref:      GLSL 4.60 §8.4 (normalize of a zero vector and atan(0, 0) are undefined)
 * domain:   sb_safeNormalize: v [-10, 10]; fallback [-1, 1]
 * domain:   sb_safeAtan: y [-10, 10]; x [-10, 10]
 * domain:   sb_safePow: x [0, 1]; y [0, 128]
 * edges:    sb_safeNormalize: v = 0
 * edges:    sb_safeAtan: x = 0; y = 0
 * edges:    sb_safePow: x = 0; y = 0
 * offdomain: sb_safeNormalize: |v|^2 <= SB_TINY (|v| <= 1e-9) gives fallback
 * offdomain: sb_safeAtan: |x| + |y| <= SB_TINY gives 0; y = +-0 gives 0 (x > 0) or pi (x < 0), the sign of the zero ignored
 * offdomain: sb_safePow: x <= SB_TINY (zero or negative) gives 0 for y > 0 and 1 for y <= 0 (0^0 = 1), instead of GLSL's undefined pow
 */
#ifndef SHADEBOOK_sb_safeNormalize_vec2_vec2
#define SHADEBOOK_sb_safeNormalize_vec2_vec2
vec2 sb_safeNormalize(vec2 v, vec2 fallback) {
    float l2 = dot(v, v);
    return l2 > SB_TINY ? v * inversesqrt(l2) : fallback; // zero vector: no direction, caller's choice
}
#endif

#ifndef SHADEBOOK_sb_safeNormalize_vec3_vec3
#define SHADEBOOK_sb_safeNormalize_vec3_vec3
vec3 sb_safeNormalize(vec3 v, vec3 fallback) {
    float l2 = dot(v, v);
    return l2 > SB_TINY ? v * inversesqrt(l2) : fallback;
}
#endif

#ifndef SHADEBOOK_sb_safeNormalize_vec4_vec4
#define SHADEBOOK_sb_safeNormalize_vec4_vec4
vec4 sb_safeNormalize(vec4 v, vec4 fallback) {
    float l2 = dot(v, v);
    return l2 > SB_TINY ? v * inversesqrt(l2) : fallback;
}
#endif

#ifndef SHADEBOOK_sb_safeAtan_float_float
#define SHADEBOOK_sb_safeAtan_float_float
// atan(0, 0) is undefined in GLSL, and GLSL does not require signed zeros: a zero y of either
// sign gives 0 for x > 0 and pi for x < 0, whatever the driver does with -0.0 (SwiftShader, which
// runs Chrome's WebGL where there is no GPU, returns pi for atan(-0.0, 1.0): a rotation taken
// apart by sb_eulerXYZFromMat3 came back turned by pi about x).
float sb_safeAtan(float y, float x) {
    return abs(x) + abs(y) > SB_TINY ? (y != 0.0 ? atan(y, x) : (x < 0.0 ? SB_PI : 0.0)) : 0.0;
}
#endif

#ifndef SHADEBOOK_sb_safePow_float_float
#define SHADEBOOK_sb_safePow_float_float
// max(x, 0)^y with 0^y = 0 for y > 0 and 0^0 = 1: GLSL's pow is undefined for x < 0 and for
// x = 0, y <= 0. (Flooring x at a small constant instead would be wrong for small y: 1e-18^0.01 = 0.66.)
float sb_safePow(float x, float y) {
    return x > SB_TINY ? pow(x, y) : (y > 0.0 ? 0.0 : 1.0);
}
#endif
