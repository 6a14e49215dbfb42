/* shadebook/interpolation/cosine.glsl: cosine interpolation, a lerp eased at both ends.
 * use:      float sb_cosineInterp(float a, float b, float t)
 * use:      vec2 sb_cosineInterp(vec2 a, vec2 b, float t)
 * use:      vec3 sb_cosineInterp(vec3 a, vec3 b, float t)
 * use:      vec4 sb_cosineInterp(vec4 a, vec4 b, float t)
 * requires: GLSL 1.10 / ES 1.00 and later
 * targets:  gl110 gl120 gl330 gl450 es100 es300 vk450
 * ref:      the notes §2.2 (2.2.1); Bourke, Interpolation methods (1999)
 * mirror:   harness/reference/shadebook/interpolation/cosine.hpp
 * summary:  sb_cosineInterp: cosine interpolation: lerp with t replaced by (1 - cos(pi t)) / 2 (2.2.1)
 * domain:   sb_cosineInterp: a [-100, 100]; b [-100, 100]; t [0, 1]
 * edges:    sb_cosineInterp: t = 0; b = a
 * ops:      sb_cosineInterp: cos 1, mul 4, add 3
 * offdomain: sb_cosineInterp: t outside [0, 1] oscillates between a and b (periodic, finite)
 */
#ifndef SB_INTERPOLATION_COSINE_GLSL
#define SB_INTERPOLATION_COSINE_GLSL

#include "shadebook/common/constants.glsl"
#include "shadebook/interpolation/lerp.glsl"

// (2.2.1): t' = (1 - cos(pi t)) / 2 replaces t in (2.1.1); flat tangents at both ends.
float sb_cosineInterp_weight(float t) {
    return 0.5 * (1.0 - cos(SB_PI * t));
}

float sb_cosineInterp(float a, float b, float t) {
    return sb_lerp(a, b, sb_cosineInterp_weight(t));
}

vec2 sb_cosineInterp(vec2 a, vec2 b, float t) {
    return sb_lerp(a, b, sb_cosineInterp_weight(t));
}

vec3 sb_cosineInterp(vec3 a, vec3 b, float t) {
    return sb_lerp(a, b, sb_cosineInterp_weight(t));
}

vec4 sb_cosineInterp(vec4 a, vec4 b, float t) {
    return sb_lerp(a, b, sb_cosineInterp_weight(t));
}

#endif
