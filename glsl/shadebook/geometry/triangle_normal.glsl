/* shadebook/geometry/triangle_normal.glsl: the normal of a counter-clockwise triangle.
 * use:      vec3 sb_triangleNormal(vec3 v1, vec3 v2, vec3 v3)
 * use:      vec3 sb_triangleNormalArea(vec3 v1, vec3 v2, vec3 v3)
 * requires: GLSL 1.10 / ES 1.00 and later
 * targets:  gl110 gl120 gl330 gl450 es100 es300 vk450
 * ref:      the notes §1.2.1 (1.2.1) and (1.2.3)
 * mirror:   harness/reference/shadebook/geometry/triangle_normal.hpp
 * summary:  sb_triangleNormal: unit normal of a counter-clockwise triangle (1.2.1)
 * summary:  sb_triangleNormalArea: area-weighted normal of a triangle, twice its area long (1.2.3)
 * domain:   sb_triangleNormal: v1 [-10, 10]; v2 [-10, 10]; v3 [-10, 10]
 * domain:   sb_triangleNormalArea: v1 [-10, 10]; v2 [-10, 10]; v3 [-10, 10]
 * edges:    sb_triangleNormal: v2 = v1; v3 = v1
 * edges:    sb_triangleNormalArea: v2 = v1
 * ops:      sb_triangleNormal: add 6, cross 1, dot 1, inversesqrt 1, mul 3
 * ops:      sb_triangleNormalArea: add 6, cross 1
 * offdomain: sb_triangleNormal: a degenerate triangle (|cross| <= 1e-9: collinear or coincident vertices) gives vec3(0), which adds nothing to a vertex-normal sum
 */
#ifndef SB_GEOMETRY_TRIANGLE_NORMAL_GLSL
#define SB_GEOMETRY_TRIANGLE_NORMAL_GLSL

#include "shadebook/common/safe.glsl"

// (1.2.3): unnormalised; its length is twice the triangle's area, so summing these weights
// each face by its area. Points to the side from which v1, v2, v3 run counter-clockwise.
vec3 sb_triangleNormalArea(vec3 v1, vec3 v2, vec3 v3) {
    return cross(v2 - v1, v3 - v1);
}

// (1.2.1): the unit normal.
vec3 sb_triangleNormal(vec3 v1, vec3 v2, vec3 v3) {
    return sb_safeNormalize(cross(v2 - v1, v3 - v1), vec3(0.0)); // degenerate: no normal, zero
}

#endif
