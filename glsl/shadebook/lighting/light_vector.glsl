/* shadebook/lighting/light_vector.glsl: the light and view vectors of a point in eye space, for point and directional lights.
 * use:      bool sb_isDirectional(vec4 lightPosition)
 * use:      vec3 sb_lightVector(vec4 lightPosition, vec3 position)
 * use:      float sb_lightDistance(vec4 lightPosition, vec3 position)
 * use:      vec3 sb_viewVector(vec3 position)
 * requires: GLSL 1.10 / ES 1.00 and later
 * targets:  gl110 gl120 gl330 gl450 es100 es300 vk450
 * ref:      the notes §3.1.3, §3.2 (3.2.4), (3.2.7) corrected; OpenGL 2.1 spec §2.14.1
 * mirror:   harness/reference/shadebook/lighting/light_vector.hpp
 * summary:  sb_isDirectional: whether a light position is a direction (w = 0) (3.1.3)
 * summary:  sb_lightVector: unit vector from a point to a positional or directional light (3.2.4)
 * summary:  sb_lightDistance: distance from a point to a light, 0 for a directional light
 * summary:  sb_viewVector: unit vector from a point to the eye: the notes' (3.2.7) corrected
 * domain:   sb_isDirectional: lightPosition [-10, 10]
 * domain:   sb_lightVector: lightPosition [-10, 10]; position [-10, 10]
 * domain:   sb_lightDistance: lightPosition [-10, 10]; position [-10, 10]
 * domain:   sb_viewVector: position [-10, 10]
 * edges:    sb_lightVector: lightPosition.w = 0
 * edges:    sb_lightDistance: lightPosition.w = 0
 * edges:    sb_viewVector: position = 0
 * ops:      sb_isDirectional: abs 1
 * ops:      sb_lightVector: div 3, add 3, dot 1, inversesqrt 1, mul 3
 * ops:      sb_lightDistance: div 3, add 3, length 1
 * ops:      sb_viewVector: dot 1, inversesqrt 1, mul 3
 * offdomain: sb_lightVector: |w| <= SB_EPSILON counts as directional (w = 0); a light at the point itself gives vec3(0)
 * offdomain: sb_lightDistance: directional lights give 0
 * offdomain: sb_viewVector: the eye itself (position = 0) gives vec3(0, 0, 1), the direction back along OpenGL's view axis
 */
#ifndef SB_LIGHTING_LIGHT_VECTOR_GLSL
#define SB_LIGHTING_LIGHT_VECTOR_GLSL

#include "shadebook/common/safe.glsl"

// (3.1.3): a light position with w = 0 is a direction, the light infinitely far away.
bool sb_isDirectional(vec4 lightPosition) {
    return abs(lightPosition.w) <= SB_EPSILON;
}

// (3.2.4): L = (l - v) / |l - v|, from the point v to the light at l = xyz / w; for a
// directional light L = xyz / |xyz|, the same at every point (OpenGL's convention: the
// position of a directional light is the direction towards it).
vec3 sb_lightVector(vec4 lightPosition, vec3 position) {
    vec3 toLight = sb_isDirectional(lightPosition) ? lightPosition.xyz
                                                   : lightPosition.xyz / lightPosition.w - position;
    return sb_safeNormalize(toLight, vec3(0.0)); // light at the point: no direction
}

// d in (3.1.1): |l - v|; 0 for a directional light (its attenuation is 1).
float sb_lightDistance(vec4 lightPosition, vec3 position) {
    return sb_isDirectional(lightPosition) ? 0.0 : length(lightPosition.xyz / lightPosition.w - position);
}

// (3.2.7) corrected: in eye space the eye is at the origin, so V = (0 - v) / |0 - v| = -v / |v|.
// The notes' V = -(-v) / |-v| = v / |v| points from the eye to the surface.
vec3 sb_viewVector(vec3 position) {
    return sb_safeNormalize(-position, vec3(0.0, 0.0, 1.0));
}

#endif
