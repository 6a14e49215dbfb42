// shadebook/geometry/finite_difference.hpp: mirror of glsl/shadebook/geometry/finite_difference.glsl.
#pragma once

#include <concepts>

#include <glm/glm.hpp>

#include "shadebook/common/safe.hpp"

namespace shadebook::ref {

template <std::floating_point T>
glm::vec<3, T> tangentForward(glm::vec<3, T> p, glm::vec<3, T> pNext) {
  return safeNormalize(pNext - p, glm::vec<3, T>(T(0)));
}

template <std::floating_point T>
glm::vec<3, T> tangentBackward(glm::vec<3, T> pPrev, glm::vec<3, T> p) {
  return safeNormalize(p - pPrev, glm::vec<3, T>(T(0)));
}

template <std::floating_point T>
glm::vec<3, T> tangentCentral(glm::vec<3, T> pPrev, glm::vec<3, T> pNext) {
  return safeNormalize(pNext - pPrev, glm::vec<3, T>(T(0)));
}

template <std::floating_point T>
glm::vec<3, T> derivativeCentral(glm::vec<3, T> pPrev, glm::vec<3, T> pNext, T h) {
  T hh = glm::max(glm::abs(h), T(SB_EPSILON));
  return (pNext - pPrev) / (T(2) * hh);
}

template <std::floating_point T>
glm::vec<3, T> secondDerivativeCentral(glm::vec<3, T> pPrev, glm::vec<3, T> p, glm::vec<3, T> pNext,
                                       T h) {
  T hh = glm::max(glm::abs(h), T(SB_EPSILON));
  return (pPrev - T(2) * p + pNext) / (hh * hh);
}

}  // namespace shadebook::ref
