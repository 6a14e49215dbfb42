// shadebook/geometry/frenet.hpp: mirror of glsl/shadebook/geometry/frenet.glsl.
#pragma once

#include <concepts>

#include <glm/glm.hpp>

#include "shadebook/common/safe.hpp"

namespace shadebook::ref {

template <std::floating_point T>
glm::mat<3, 3, T> frenetFrame(glm::vec<3, T> d1, glm::vec<3, T> d2) {
  using V = glm::vec<3, T>;
  V vt = safeNormalize(d1, safeNormalize(d2, V(T(1), T(0), T(0))));
  V b = glm::cross(vt, d2);
  V vn;
  V vb;
  if (glm::dot(b, b) > T(1.0e-10) * glm::max(glm::dot(d2, d2), T(SB_TINY))) {
    vb = b * glm::inversesqrt(glm::dot(b, b));
    vn = glm::cross(vb, vt);
  } else {
    V up = glm::abs(vt.y) < T(0.9) ? V(T(0), T(1), T(0)) : V(T(1), T(0), T(0));
    vn = glm::normalize(up - glm::dot(up, vt) * vt);
    vb = glm::cross(vt, vn);
  }
  return glm::mat<3, 3, T>(vt, vn, vb);
}

}  // namespace shadebook::ref
