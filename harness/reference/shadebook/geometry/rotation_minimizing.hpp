// shadebook/geometry/rotation_minimizing.hpp: mirror of glsl/shadebook/geometry/rotation_minimizing.glsl.
#pragma once

#include <concepts>

#include <glm/glm.hpp>

#include "shadebook/common/constants.hpp"

namespace shadebook::ref {

template <std::floating_point T>
glm::vec<3, T> rmfStep(glm::vec<3, T> x0, glm::vec<3, T> t0, glm::vec<3, T> r0, glm::vec<3, T> x1,
                       glm::vec<3, T> t1) {
  glm::vec<3, T> v1 = x1 - x0;
  T c1 = glm::dot(v1, v1);
  glm::vec<3, T> rL = r0;
  glm::vec<3, T> tL = t0;
  if (c1 > T(SB_TINY)) {
    rL = r0 - (T(2) / c1) * glm::dot(v1, r0) * v1;
    tL = t0 - (T(2) / c1) * glm::dot(v1, t0) * v1;
  }
  glm::vec<3, T> v2 = t1 - tL;
  T c2 = glm::dot(v2, v2);
  if (c2 > T(SB_TINY)) {
    rL = rL - (T(2) / c2) * glm::dot(v2, rL) * v2;
  }
  return rL;
}

template <std::floating_point T>
glm::mat<3, 3, T> rmfFrame(glm::vec<3, T> t, glm::vec<3, T> r) {
  return glm::mat<3, 3, T>(t, r, glm::cross(t, r));
}

}  // namespace shadebook::ref
