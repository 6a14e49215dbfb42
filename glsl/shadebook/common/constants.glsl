/* shadebook/common/constants.glsl: the constants every other file shares.
 * macros:   SB_PI SB_TWO_PI SB_HALF_PI SB_INV_PI SB_EPSILON SB_TINY
 * requires: GLSL 1.10 / ES 1.00 and later
 * targets:  gl110 gl120 gl330 gl450 es100 es300 vk450
 * ref:      IEEE 754 binary32; ESSL 1.00 §4.5.2 (highp range at least 2^-62 .. 2^62)
 * mirror:   harness/reference/shadebook/common/constants.hpp
 */
#ifndef SB_COMMON_CONSTANTS_GLSL
#define SB_COMMON_CONSTANTS_GLSL

#define SB_PI      3.14159265358979323846
#define SB_TWO_PI  6.28318530717958647692
#define SB_HALF_PI 1.57079632679489661923
#define SB_INV_PI  0.31830988618379067154

// Smallest denominator, length or distance treated as non-zero: 1e-6 is about 8 float ULPs of 1,
// so a value below it is rounding noise for unit-scale inputs (attenuation, lengths, det).
#define SB_EPSILON 1.0e-6

// Floor for squared lengths and pow bases: 1e-18 is a normal float, and still representable
// in the smallest highp range ES 1.00 allows (2^-62 = 2.2e-19), so no GPU flushes it to zero.
#define SB_TINY 1.0e-18

#endif
