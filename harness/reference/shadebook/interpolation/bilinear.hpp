// shadebook/interpolation/bilinear.hpp: mirror of glsl/shadebook/interpolation/bilinear.glsl.
#pragma once

#include <concepts>

#include <glm/glm.hpp>

#include "shadebook/common/constants.hpp"
#include "shadebook/interpolation/lerp.hpp"

namespace shadebook::ref {

template <std::floating_point T>
glm::vec<2, T> bilinear_unitCoords(glm::vec<2, T> p, glm::vec<2, T> p0, glm::vec<2, T> p1) {
  glm::vec<2, T> d = p1 - p0;
  return glm::vec<2, T>(glm::abs(d.x) > T(SB_EPSILON) ? (p.x - p0.x) / d.x : T(0),
                        glm::abs(d.y) > T(SB_EPSILON) ? (p.y - p0.y) / d.y : T(0));
}

template <typename Q, std::floating_point T>
Q bilinear(Q q00, Q q10, Q q01, Q q11, glm::vec<2, T> t) {
  return lerp(lerp(q00, q10, t.x), lerp(q01, q11, t.x), t.y);
}

template <typename Q, std::floating_point T>
Q bilinear(glm::vec<2, T> p, glm::vec<2, T> p0, glm::vec<2, T> p1, Q q00, Q q10, Q q01, Q q11) {
  return bilinear(q00, q10, q01, q11, bilinear_unitCoords(p, p0, p1));
}

}  // namespace shadebook::ref
