/* shadebook/geometry/vertex_normal.glsl: a vertex normal as the normalised sum of its faces' normals.
 * use:      vec3 sb_vertexNormal(vec3 normalSum)
 * use:      vec3 sb_vertexNormal(vec3 n1, vec3 n2, vec3 n3)
 * use:      vec3 sb_vertexNormal(vec3 n1, vec3 n2, vec3 n3, vec3 n4)
 * use:      vec3 sb_vertexNormal(vec3 n1, vec3 n2, vec3 n3, vec3 n4, vec3 n5, vec3 n6)
 * requires: GLSL 1.10 / ES 1.00 and later
 * targets:  gl110 gl120 gl330 gl450 es100 es300 vk450
 * ref:      the notes §1.2.1 (1.2.2), with (1.2.1) or (1.2.3) face normals
 * mirror:   harness/reference/shadebook/geometry/vertex_normal.hpp
 * summary:  sb_vertexNormal: vertex normal: the normalised sum of the face normals around it (1.2.2)
 * domain:   sb_vertexNormal: normalSum [-10, 10]; n1 unit; n2 unit; n3 unit; n4 unit; n5 unit; n6 unit
 * edges:    sb_vertexNormal: normalSum = 0; n2 = -n1
 * ops:      sb_vertexNormal: add 5, dot 1, inversesqrt 1, mul 3
 * offdomain: sb_vertexNormal: a zero sum (no faces, or faces that cancel) gives vec3(0)
 */
#ifndef SB_GEOMETRY_VERTEX_NORMAL_GLSL
#define SB_GEOMETRY_VERTEX_NORMAL_GLSL

#include "shadebook/common/safe.glsl"

// (1.2.2): N_v = sum N_i / |sum N_i|. The weighting is the face normals': unit normals from
// sb_triangleNormal weight every face equally, sb_triangleNormalArea weights them by area.
// Accumulate any number of faces into normalSum in a loop, or pass up to six directly.
vec3 sb_vertexNormal(vec3 normalSum) {
    return sb_safeNormalize(normalSum, vec3(0.0)); // faces that cancel have no average direction
}

vec3 sb_vertexNormal(vec3 n1, vec3 n2, vec3 n3) {
    return sb_vertexNormal(n1 + n2 + n3);
}

vec3 sb_vertexNormal(vec3 n1, vec3 n2, vec3 n3, vec3 n4) {
    return sb_vertexNormal(n1 + n2 + n3 + n4);
}

vec3 sb_vertexNormal(vec3 n1, vec3 n2, vec3 n3, vec3 n4, vec3 n5, vec3 n6) {
    return sb_vertexNormal(n1 + n2 + n3 + n4 + n5 + n6);
}

#endif
