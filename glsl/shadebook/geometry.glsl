/* shadebook/geometry.glsl: every file of shadebook/geometry/ (triangle, vertex and heightfield normals, Frenet and rotation-minimising frames, finite differences).
 * use:      #include "shadebook/geometry.glsl"
 * requires: GLSL 1.10 / ES 1.00 and later
 * targets:  gl110 gl120 gl330 gl450 es100 es300 vk450
 * ref:      the files it includes
 * mirror:   harness/reference/shadebook/geometry.hpp
 */
#ifndef SB_GEOMETRY_GLSL
#define SB_GEOMETRY_GLSL

#include "shadebook/geometry/finite_difference.glsl"
#include "shadebook/geometry/frenet.glsl"
#include "shadebook/geometry/heightfield.glsl"
#include "shadebook/geometry/rotation_minimizing.glsl"
#include "shadebook/geometry/triangle_normal.glsl"
#include "shadebook/geometry/vertex_normal.glsl"

#endif
