/* shadebook/common/safe.glsl: normalize and atan that never return NaN.
 * use:      vec2 sb_safeNormalize(vec2 v, vec2 fallback)
 * use:      vec3 sb_safeNormalize(vec3 v, vec3 fallback)
 * use:      vec4 sb_safeNormalize(vec4 v, vec4 fallback)
 * use:      float sb_safeAtan(float y, float x)
 * requires: GLSL 1.10 / ES 1.00 and later
 * targets:  gl110 gl120 gl330 gl450 es100 es300 vk450
 * ref:      GLSL 4.60 §8.4 (normalize of a zero vector and atan(0, 0) are undefined)
 * mirror:   harness/reference/shadebook/common/safe.hpp
 * domain:   sb_safeNormalize: v [-10, 10]; fallback [-1, 1]
 * domain:   sb_safeAtan: y [-10, 10]; x [-10, 10]
 * edges:    sb_safeNormalize: v = 0
 * edges:    sb_safeAtan: x = 0; y = 0
 * ops:      sb_safeNormalize: dot 1, inversesqrt 1, mul 1
 * ops:      sb_safeAtan: atan 1
 * offdomain: sb_safeNormalize: |v|^2 <= SB_TINY (|v| <= 1e-9) gives fallback
 * offdomain: sb_safeAtan: |x| + |y| <= SB_TINY gives 0
 */
#ifndef SB_COMMON_SAFE_GLSL
#define SB_COMMON_SAFE_GLSL

#include "shadebook/common/constants.glsl"

vec2 sb_safeNormalize(vec2 v, vec2 fallback) {
    float l2 = dot(v, v);
    return l2 > SB_TINY ? v * inversesqrt(l2) : fallback; // zero vector: no direction, caller's choice
}

vec3 sb_safeNormalize(vec3 v, vec3 fallback) {
    float l2 = dot(v, v);
    return l2 > SB_TINY ? v * inversesqrt(l2) : fallback;
}

vec4 sb_safeNormalize(vec4 v, vec4 fallback) {
    float l2 = dot(v, v);
    return l2 > SB_TINY ? v * inversesqrt(l2) : fallback;
}

float sb_safeAtan(float y, float x) {
    return abs(x) + abs(y) > SB_TINY ? atan(y, x) : 0.0; // atan(0, 0) is undefined in GLSL
}

#endif
