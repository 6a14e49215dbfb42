// shadebook/lighting/attenuation.hpp: mirror of glsl/shadebook/lighting/attenuation.glsl.
#pragma once

#include <cmath>
#include <concepts>

#include <glm/glm.hpp>

#include "shadebook/common/safe.hpp"

namespace shadebook::ref {

template <std::floating_point T>
T attenuation(T d, T kc, T kl, T kq) {
  return T(1) / glm::max(kc + (kl + kq * d) * d, T(SB_EPSILON));
}

template <std::floating_point T>
T spotFactor(glm::vec<3, T> L, glm::vec<3, T> spotDirection, T exponent) {
  return safePow(glm::min(glm::dot(-L, spotDirection), T(1)), exponent);
}

template <std::floating_point T>
T spotFactor(glm::vec<3, T> L, glm::vec<3, T> spotDirection, T exponent, T cosCutoff) {
  if (cosCutoff <= T(-1)) {
    return T(1);
  }
  T c = glm::dot(-L, spotDirection);
  return c < cosCutoff ? T(0) : safePow(glm::min(c, T(1)), exponent);
}

template <std::floating_point T>
T windowedFalloff(T d, T radius) {
  T x = glm::min(glm::abs(d) / glm::max(radius, T(SB_EPSILON)), T(1));
  T x2 = x * x;
  T w = T(1) - x2 * x2;
  return w * w / (d * d + T(1));
}

}  // namespace shadebook::ref
