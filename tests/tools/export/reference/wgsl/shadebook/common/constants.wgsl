/* shadebook/common/constants.glsl: the constants every other file shares.
 * requires: WGSL (shadebook export's translation of the GLSL)
 * ref:      IEEE 754 binary32; ESSL 1.00 §4.5.2 (highp range at least 2^-62 .. 2^62)
 */
const SB_PI: f32 = 3.14159265358979323846;
const SB_TWO_PI: f32 = 6.28318530717958647692;
const SB_HALF_PI: f32 = 1.57079632679489661923;
const SB_INV_PI: f32 = 0.31830988618379067154;

// Smallest denominator, length or distance treated as non-zero: 1e-6 is about 8 float ULPs of 1,
// so a value below it is rounding noise for unit-scale inputs (attenuation, lengths, det).
const SB_EPSILON: f32 = 1.0e-6;

// Floor for squared lengths and pow bases: 1e-18 is a normal float, and still representable
// in the smallest highp range ES 1.00 allows (2^-62 = 2.2e-19), so no GPU flushes it to zero.
const SB_TINY: f32 = 1.0e-18;
