// shadebook/geometry/vertex_normal.hpp: mirror of glsl/shadebook/geometry/vertex_normal.glsl.
#pragma once

#include <concepts>

#include <glm/glm.hpp>

#include "shadebook/common/safe.hpp"

namespace shadebook::ref {

template <std::floating_point T>
glm::vec<3, T> vertexNormal(glm::vec<3, T> normalSum) {
  return safeNormalize(normalSum, glm::vec<3, T>(T(0)));
}

template <std::floating_point T>
glm::vec<3, T> vertexNormal(glm::vec<3, T> n1, glm::vec<3, T> n2, glm::vec<3, T> n3) {
  return vertexNormal(n1 + n2 + n3);
}

template <std::floating_point T>
glm::vec<3, T> vertexNormal(glm::vec<3, T> n1, glm::vec<3, T> n2, glm::vec<3, T> n3,
                            glm::vec<3, T> n4) {
  return vertexNormal(n1 + n2 + n3 + n4);
}

template <std::floating_point T>
glm::vec<3, T> vertexNormal(glm::vec<3, T> n1, glm::vec<3, T> n2, glm::vec<3, T> n3,
                            glm::vec<3, T> n4, glm::vec<3, T> n5, glm::vec<3, T> n6) {
  return vertexNormal(n1 + n2 + n3 + n4 + n5 + n6);
}

}  // namespace shadebook::ref
