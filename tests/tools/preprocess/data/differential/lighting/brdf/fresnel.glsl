#ifndef SB_DIFF_FRESNEL
#define SB_DIFF_FRESNEL
#include "pow.glsl"
#include "../../common/math.glsl"
// Schlick 1994, "An Inexpensive BRDF Model for Physically-based Rendering"
vec3 sb_diffFresnel(vec3 f0, float cosTheta) {
    return f0 + (1.0 - f0) * sb_diffPow5(1.0 - sb_diffSaturate(cosTheta));
}
#endif
