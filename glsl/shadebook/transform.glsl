/* shadebook/transform.glsl: every file of shadebook/transform/ (rotations, homogeneous matrices, handedness, Euler angles and quaternions).
 * use:      #include "shadebook/transform.glsl"
 * requires: GLSL 1.10 / ES 1.00 and later
 * targets:  gl110 gl120 gl330 gl450 es100 es300 vk450
 * ref:      the files it includes
 * mirror:   harness/reference/shadebook/transform.hpp
 */
#ifndef SB_TRANSFORM_GLSL
#define SB_TRANSFORM_GLSL

#include "shadebook/transform/euler.glsl"
#include "shadebook/transform/handedness.glsl"
#include "shadebook/transform/homogeneous.glsl"
#include "shadebook/transform/quaternion.glsl"
#include "shadebook/transform/rotation.glsl"

#endif
