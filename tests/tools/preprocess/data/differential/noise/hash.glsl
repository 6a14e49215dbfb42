#ifndef SB_DIFF_HASH
#define SB_DIFF_HASH
#include "../common/consts.glsl"
float sb_diffHash(vec2 p) { return fract(sin(dot(p, vec2(12.9898, 78.233))) * 43758.5453); }
#endif