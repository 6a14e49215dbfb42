// shadebook/geometry/triangle_normal.hpp: mirror of glsl/shadebook/geometry/triangle_normal.glsl.
#pragma once

#include <concepts>

#include <glm/glm.hpp>

#include "shadebook/common/safe.hpp"

namespace shadebook::ref {

template <std::floating_point T>
glm::vec<3, T> triangleNormalArea(glm::vec<3, T> v1, glm::vec<3, T> v2, glm::vec<3, T> v3) {
  return glm::cross(v2 - v1, v3 - v1);
}

template <std::floating_point T>
glm::vec<3, T> triangleNormal(glm::vec<3, T> v1, glm::vec<3, T> v2, glm::vec<3, T> v3) {
  return safeNormalize(glm::cross(v2 - v1, v3 - v1), glm::vec<3, T>(T(0)));
}

}  // namespace shadebook::ref
