#ifndef SB_DIFF_VALUE
#define SB_DIFF_VALUE
#include "hash.glsl"
#include "../common/math.glsl"
float sb_diffValueNoise(vec2 p) {
    vec2 i = floor(p), f = fract(p);
    vec2 u = f * f * (3.0 - 2.0 * f);
    return mix(mix(sb_diffHash(i), sb_diffHash(i + vec2(1, 0)), u.x),
               mix(sb_diffHash(i + vec2(0, 1)), sb_diffHash(i + vec2(1, 1)), u.x), u.y);
}
#endif
