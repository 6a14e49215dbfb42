// shadebook/lighting/lambert.hpp: mirror of glsl/shadebook/lighting/lambert.glsl.
#pragma once

#include <concepts>

#include <glm/glm.hpp>

namespace shadebook::ref {

template <std::floating_point T>
T lambert(glm::vec<3, T> N, glm::vec<3, T> L) {
  return glm::max(glm::dot(N, L), T(0));
}

}  // namespace shadebook::ref
