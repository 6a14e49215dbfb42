#ifndef SB_DIFF_PHONG
#define SB_DIFF_PHONG
#include <common/math.glsl>
#include "brdf/fresnel.glsl"
#include "brdf/pow.glsl"
float sb_diffPhong(vec3 n, vec3 l, vec3 v, float shininess) {
    vec3 r = reflect(-l, sb_diffSafeNormalize(n));
    return pow(max(dot(r, v), 0.0), shininess) * SB_DIFF_SQUARE(sb_diffSaturate(dot(n, l)));
}
#endif
