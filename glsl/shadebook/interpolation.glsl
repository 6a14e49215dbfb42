/* shadebook/interpolation.glsl: every file of shadebook/interpolation/ (lerp, bilinear, cosine, Catmull-Rom, smoothstep).
 * use:      #include "shadebook/interpolation.glsl"
 * requires: GLSL 1.10 / ES 1.00 and later
 * targets:  gl110 gl120 gl330 gl450 es100 es300 vk450
 * ref:      the files it includes
 * mirror:   harness/reference/shadebook/interpolation.hpp
 */
#ifndef SB_INTERPOLATION_GLSL
#define SB_INTERPOLATION_GLSL

#include "shadebook/interpolation/bilinear.glsl"
#include "shadebook/interpolation/catmull_rom.glsl"
#include "shadebook/interpolation/cosine.glsl"
#include "shadebook/interpolation/lerp.glsl"
#include "shadebook/interpolation/smoothstep.glsl"

#endif
