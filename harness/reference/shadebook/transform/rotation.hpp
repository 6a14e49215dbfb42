// shadebook/transform/rotation.hpp: mirror of glsl/shadebook/transform/rotation.glsl.
#pragma once

#include <concepts>

#include <glm/glm.hpp>

#include "shadebook/common/constants.hpp"

namespace shadebook::ref {

// Column-major like GLSL: each row of three scalars below is a column of the notes' matrix.
template <std::floating_point T>
glm::mat<3, 3, T> rotateX(T a) {
  T c = glm::cos(a);
  T s = glm::sin(a);
  return glm::mat<3, 3, T>(T(1), T(0), T(0),
                           T(0), c, s,
                           T(0), -s, c);
}

template <std::floating_point T>
glm::mat<3, 3, T> rotateY(T a) {
  T c = glm::cos(a);
  T s = glm::sin(a);
  return glm::mat<3, 3, T>(c, T(0), -s,
                           T(0), T(1), T(0),
                           s, T(0), c);
}

template <std::floating_point T>
glm::mat<3, 3, T> rotateZ(T a) {
  T c = glm::cos(a);
  T s = glm::sin(a);
  return glm::mat<3, 3, T>(c, s, T(0),
                           -s, c, T(0),
                           T(0), T(0), T(1));
}

template <std::floating_point T>
glm::mat<3, 3, T> rotateAxis(glm::vec<3, T> axis, T a) {
  T l2 = glm::dot(axis, axis);
  if (l2 <= T(SB_TINY)) {
    return glm::mat<3, 3, T>(T(1));  // no axis: no rotation
  }
  glm::vec<3, T> k = axis * glm::inversesqrt(l2);
  T c = glm::cos(a);
  T s = glm::sin(a);
  T t = T(1) - c;
  return glm::mat<3, 3, T>(t * k.x * k.x + c, t * k.x * k.y + s * k.z, t * k.x * k.z - s * k.y,
                           t * k.x * k.y - s * k.z, t * k.y * k.y + c, t * k.y * k.z + s * k.x,
                           t * k.x * k.z + s * k.y, t * k.y * k.z - s * k.x, t * k.z * k.z + c);
}

}  // namespace shadebook::ref
