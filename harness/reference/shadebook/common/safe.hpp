// shadebook/common/safe.hpp: mirror of glsl/shadebook/common/safe.glsl.
#pragma once

#include <cmath>
#include <concepts>

#include <glm/glm.hpp>

#include "shadebook/common/constants.hpp"

namespace shadebook::ref {

template <glm::length_t N, std::floating_point T>
glm::vec<N, T> safeNormalize(glm::vec<N, T> v, glm::vec<N, T> fallback) {
  T l2 = glm::dot(v, v);
  return l2 > T(SB_TINY) ? v * glm::inversesqrt(l2) : fallback;  // zero vector: caller's choice
}

template <std::floating_point T>
T safeAtan(T y, T x) {
  // atan(0, 0) undefined; a zero y of either sign: 0 or pi by x's sign alone
  return glm::abs(x) + glm::abs(y) > T(SB_TINY) ? (y != T(0) ? glm::atan(y, x) : (x < T(0) ? T(SB_PI) : T(0))) : T(0);
}

template <std::floating_point T>
T safePow(T x, T y) {
  return x > T(SB_TINY) ? std::pow(x, y) : (y > T(0) ? T(0) : T(1));
}

}  // namespace shadebook::ref
