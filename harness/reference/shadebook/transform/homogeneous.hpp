// shadebook/transform/homogeneous.hpp: mirror of glsl/shadebook/transform/homogeneous.glsl.
// The GLSL parameter named T is M here (T is the scalar type).
#pragma once

#include <concepts>

#include <glm/glm.hpp>

#include "shadebook/common/constants.hpp"

namespace shadebook::ref {

template <std::floating_point T>
glm::mat<4, 4, T> homogeneous(glm::vec<3, T> x, glm::vec<3, T> y, glm::vec<3, T> z,
                              glm::vec<3, T> p) {
  return glm::mat<4, 4, T>(glm::vec<4, T>(x, T(0)), glm::vec<4, T>(y, T(0)),
                           glm::vec<4, T>(z, T(0)), glm::vec<4, T>(p, T(1)));
}

template <std::floating_point T>
glm::mat<4, 4, T> rigidInverse(glm::mat<4, 4, T> M) {
  glm::vec<3, T> x(M[0]);
  glm::vec<3, T> y(M[1]);
  glm::vec<3, T> z(M[2]);
  glm::vec<3, T> p(M[3]);
  return glm::mat<4, 4, T>(x.x, y.x, z.x, T(0),
                           x.y, y.y, z.y, T(0),
                           x.z, y.z, z.z, T(0),
                           -glm::dot(p, x), -glm::dot(p, y), -glm::dot(p, z), T(1));
}

template <std::floating_point T>
glm::mat<4, 4, T> affineInverse(glm::mat<4, 4, T> M) {
  glm::vec<3, T> x(M[0]);
  glm::vec<3, T> y(M[1]);
  glm::vec<3, T> z(M[2]);
  glm::vec<3, T> p(M[3]);
  glm::vec<3, T> r0 = glm::cross(y, z);
  glm::vec<3, T> r1 = glm::cross(z, x);
  glm::vec<3, T> r2 = glm::cross(x, y);
  T det = glm::dot(x, r0);
  T invDet = glm::abs(det) > T(SB_TINY) ? T(1) / det : T(0);  // singular: zero, not Inf
  r0 *= invDet;
  r1 *= invDet;
  r2 *= invDet;
  return glm::mat<4, 4, T>(r0.x, r1.x, r2.x, T(0),
                           r0.y, r1.y, r2.y, T(0),
                           r0.z, r1.z, r2.z, T(0),
                           -glm::dot(r0, p), -glm::dot(r1, p), -glm::dot(r2, p), T(1));
}

template <std::floating_point T>
glm::mat<3, 3, T> linearPart(glm::mat<4, 4, T> M) {
  return glm::mat<3, 3, T>(glm::vec<3, T>(M[0]), glm::vec<3, T>(M[1]), glm::vec<3, T>(M[2]));
}

template <std::floating_point T>
glm::vec<3, T> transformPoint(glm::mat<4, 4, T> M, glm::vec<3, T> p) {
  return glm::vec<3, T>(M * glm::vec<4, T>(p, T(1)));
}

template <std::floating_point T>
glm::vec<3, T> transformDirection(glm::mat<4, 4, T> M, glm::vec<3, T> d) {
  return glm::vec<3, T>(M * glm::vec<4, T>(d, T(0)));
}

}  // namespace shadebook::ref
