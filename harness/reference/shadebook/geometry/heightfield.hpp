// shadebook/geometry/heightfield.hpp: mirror of glsl/shadebook/geometry/heightfield.glsl.
#pragma once

#include <concepts>

#include <glm/glm.hpp>

#include "shadebook/common/constants.hpp"

namespace shadebook::ref {

template <std::floating_point T>
glm::vec<3, T> heightfieldNormal(T hL, T hR, T hD, T hU, glm::vec<2, T> spacing) {
  glm::vec<2, T> s = glm::max(spacing, glm::vec<2, T>(T(SB_EPSILON)));
  return glm::normalize(glm::vec<3, T>((hL - hR) / (T(2) * s.x), T(1), (hD - hU) / (T(2) * s.y)));
}

template <std::floating_point T>
glm::vec<3, T> heightfieldNormalForward(T h, T hR, T hU, glm::vec<2, T> spacing) {
  glm::vec<2, T> s = glm::max(spacing, glm::vec<2, T>(T(SB_EPSILON)));
  return glm::normalize(glm::vec<3, T>((h - hR) / s.x, T(1), (h - hU) / s.y));
}

}  // namespace shadebook::ref
