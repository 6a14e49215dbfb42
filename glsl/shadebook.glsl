/* shadebook.glsl: all of shadebook, every area bundle.
 * use:      #include "shadebook.glsl"
 * requires: GLSL 1.10 / ES 1.00 and later
 * targets:  gl110 gl120 gl330 gl450 es100 es300 vk450
 * ref:      the notes (Strathmann, Notes on Computer Graphics and OpenGL, 2011); the files it includes
 * mirror:   harness/reference/shadebook.hpp
 */
#ifndef SB_SHADEBOOK_GLSL
#define SB_SHADEBOOK_GLSL

#include "shadebook/common.glsl"
#include "shadebook/transform.glsl"
#include "shadebook/geometry.glsl"
#include "shadebook/interpolation.glsl"
#include "shadebook/lighting.glsl"

#endif
