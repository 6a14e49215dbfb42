// shadebook/interpolation/catmull_rom.hpp: mirror of glsl/shadebook/interpolation/catmull_rom.glsl.
#pragma once

#include <concepts>

#include <glm/glm.hpp>

#include "shadebook/common/constants.hpp"

namespace shadebook::ref {

template <typename Q, std::floating_point T>
Q catmullRom(Q p0, Q p1, Q p2, Q p3, T t) {
  Q c1 = p2 - p0;
  Q c2 = T(2) * p0 - T(5) * p1 + T(4) * p2 - p3;
  Q c3 = T(3) * (p1 - p2) + p3 - p0;
  return T(0.5) * (T(2) * p1 + t * (c1 + t * (c2 + t * c3)));
}

template <typename Q, std::floating_point T>
Q catmullRomTangent(Q p0, Q p1, Q p2, Q p3, T t) {
  Q c1 = p2 - p0;
  Q c2 = T(2) * p0 - T(5) * p1 + T(4) * p2 - p3;
  Q c3 = T(3) * (p1 - p2) + p3 - p0;
  return T(0.5) * c1 + t * (c2 + T(1.5) * t * c3);
}

template <glm::length_t N, std::floating_point T>
glm::vec<N, T> catmullRomCentripetal(glm::vec<N, T> p0, glm::vec<N, T> p1, glm::vec<N, T> p2,
                                     glm::vec<N, T> p3, T t) {
  using V = glm::vec<N, T>;
  T d0 = glm::sqrt(glm::length(p1 - p0));
  T d1 = glm::sqrt(glm::length(p2 - p1));
  T d2 = glm::sqrt(glm::length(p3 - p2));
  if (d1 < T(SB_EPSILON)) { d1 = T(1); }
  if (d0 < T(SB_EPSILON)) { d0 = d1; }
  if (d2 < T(SB_EPSILON)) { d2 = d1; }
  V m1 = ((p1 - p0) / d0 - (p2 - p0) / (d0 + d1) + (p2 - p1) / d1) * d1;
  V m2 = ((p2 - p1) / d1 - (p3 - p1) / (d1 + d2) + (p3 - p2) / d2) * d1;
  V c2 = T(3) * (p2 - p1) - T(2) * m1 - m2;
  V c3 = T(2) * (p1 - p2) + m1 + m2;
  return p1 + t * (m1 + t * (c2 + t * c3));
}

}  // namespace shadebook::ref
