// shadebook/common/constants.hpp: mirror of glsl/shadebook/common/constants.glsl.
#pragma once

namespace shadebook::ref {

inline constexpr double SB_PI = 3.14159265358979323846;
inline constexpr double SB_TWO_PI = 6.28318530717958647692;
inline constexpr double SB_HALF_PI = 1.57079632679489661923;
inline constexpr double SB_INV_PI = 0.31830988618379067154;

// Smallest denominator, length or distance treated as non-zero.
inline constexpr double SB_EPSILON = 1.0e-6;

// Floor for squared lengths and pow bases (a normal float, inside ES 1.00's highp range).
inline constexpr double SB_TINY = 1.0e-18;

}  // namespace shadebook::ref
