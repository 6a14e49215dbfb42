// shadebook/lighting/phong.hpp: mirror of glsl/shadebook/lighting/phong.glsl.
#pragma once

#include <cmath>
#include <concepts>

#include <glm/glm.hpp>

#include "shadebook/common/safe.hpp"

namespace shadebook::ref {

template <std::floating_point T>
glm::vec<3, T> reflectedLight(glm::vec<3, T> N, glm::vec<3, T> L) {
  return glm::reflect(-L, N);
}

template <std::floating_point T>
T phong(glm::vec<3, T> N, glm::vec<3, T> L, glm::vec<3, T> V, T shininess) {
  if (glm::dot(N, L) <= T(0)) {
    return T(0);
  }
  glm::vec<3, T> R = glm::reflect(-L, N);
  return safePow(glm::min(glm::dot(R, V), T(1)), shininess);
}

}  // namespace shadebook::ref
