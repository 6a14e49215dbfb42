#ifndef SB_CONSUMER_COMMON
#define SB_CONSUMER_COMMON
#include "shadebook/common/constants.glsl"
float sb_consumerWave(float x) { return 0.5 + 0.5 * sin(x * SB_TWO_PI); }
#endif
