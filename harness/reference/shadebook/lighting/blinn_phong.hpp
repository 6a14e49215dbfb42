// shadebook/lighting/blinn_phong.hpp: mirror of glsl/shadebook/lighting/blinn_phong.glsl.
#pragma once

#include <cmath>
#include <concepts>

#include <glm/glm.hpp>

#include "shadebook/common/safe.hpp"

namespace shadebook::ref {

template <std::floating_point T>
glm::vec<3, T> halfway(glm::vec<3, T> L, glm::vec<3, T> V) {
  return safeNormalize(L + V, glm::vec<3, T>(T(0)));
}

template <std::floating_point T>
T blinnPhongHalfway(glm::vec<3, T> N, glm::vec<3, T> L, glm::vec<3, T> H, T shininess) {
  if (glm::dot(N, L) <= T(0)) {
    return T(0);
  }
  return safePow(glm::min(glm::dot(N, H), T(1)), shininess);
}

template <std::floating_point T>
T blinnPhong(glm::vec<3, T> N, glm::vec<3, T> L, glm::vec<3, T> V, T shininess) {
  return blinnPhongHalfway(N, L, halfway(L, V), shininess);
}

template <std::floating_point T>
T blinnPhongNormalization(T shininess) {
  T s = glm::max(shininess, T(0));  // a negative exponent is no lobe at all; s + 2^(-s/2) is 0 near s = -2
  return (s + T(2)) * (s + T(4)) / (T(8) * T(SB_PI) * (s + std::exp2(T(-0.5) * s)));
}

template <std::floating_point T>
T blinnPhongNormalized(glm::vec<3, T> N, glm::vec<3, T> L, glm::vec<3, T> V, T shininess) {
  return blinnPhongNormalization(shininess) * blinnPhong(N, L, V, shininess);
}

}  // namespace shadebook::ref
