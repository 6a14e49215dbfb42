#ifndef SB_CONSUMER_TINT
#define SB_CONSUMER_TINT
#include "common.glsl"
vec3 sb_consumerTint(vec3 c, float t) {
    return c * sb_consumerWave(t);
}
#endif
