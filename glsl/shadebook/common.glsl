/* shadebook/common.glsl: every file of shadebook/common/ (shared constants and NaN-free helpers).
 * use:      #include "shadebook/common.glsl"
 * requires: GLSL 1.10 / ES 1.00 and later
 * targets:  gl110 gl120 gl330 gl450 es100 es300 vk450
 * ref:      the files it includes
 * mirror:   harness/reference/shadebook/common.hpp
 */
#ifndef SB_COMMON_GLSL
#define SB_COMMON_GLSL

#include "shadebook/common/constants.glsl"
#include "shadebook/common/safe.glsl"

#endif
