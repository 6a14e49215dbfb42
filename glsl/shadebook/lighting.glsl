/* shadebook/lighting.glsl: every file of shadebook/lighting/ (Lambert, Phong, Blinn-Phong, attenuation, spot lights and the whole Phong equation).
 * use:      #include "shadebook/lighting.glsl"
 * requires: GLSL 1.10 / ES 1.00 and later
 * targets:  gl110 gl120 gl330 gl450 es100 es300 vk450
 * ref:      the files it includes
 * mirror:   harness/reference/shadebook/lighting.hpp
 */
#ifndef SB_LIGHTING_GLSL
#define SB_LIGHTING_GLSL

#include "shadebook/lighting/attenuation.glsl"
#include "shadebook/lighting/blinn_phong.glsl"
#include "shadebook/lighting/fixed_function.glsl"
#include "shadebook/lighting/lambert.glsl"
#include "shadebook/lighting/light_vector.glsl"
#include "shadebook/lighting/phong.glsl"
#include "shadebook/lighting/phong_model.glsl"

#endif
