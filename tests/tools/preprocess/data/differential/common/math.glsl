#ifndef SB_DIFF_MATH
#define SB_DIFF_MATH
#include "consts.glsl"
float sb_diffSaturate(float x) { return clamp(x, 0.0, 1.0); }
vec3 sb_diffSafeNormalize(vec3 v) {
    return v / max(length(v), sb_diffEpsilon);
}
#endif
