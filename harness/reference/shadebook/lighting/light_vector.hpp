// shadebook/lighting/light_vector.hpp: mirror of glsl/shadebook/lighting/light_vector.glsl.
#pragma once

#include <concepts>

#include <glm/glm.hpp>

#include "shadebook/common/safe.hpp"

namespace shadebook::ref {

template <std::floating_point T>
bool isDirectional(glm::vec<4, T> lightPosition) {
  return glm::abs(lightPosition.w) <= T(SB_EPSILON);
}

template <std::floating_point T>
glm::vec<3, T> lightVector(glm::vec<4, T> lightPosition, glm::vec<3, T> position) {
  glm::vec<3, T> xyz(lightPosition);
  glm::vec<3, T> toLight = isDirectional(lightPosition) ? xyz : xyz / lightPosition.w - position;
  return safeNormalize(toLight, glm::vec<3, T>(T(0)));
}

template <std::floating_point T>
T lightDistance(glm::vec<4, T> lightPosition, glm::vec<3, T> position) {
  glm::vec<3, T> xyz(lightPosition);
  return isDirectional(lightPosition) ? T(0) : glm::length(xyz / lightPosition.w - position);
}

template <std::floating_point T>
glm::vec<3, T> viewVector(glm::vec<3, T> position) {
  return safeNormalize(-position, glm::vec<3, T>(T(0), T(0), T(1)));
}

}  // namespace shadebook::ref
