// shadebook/transform/euler.hpp: mirror of glsl/shadebook/transform/euler.glsl.
#pragma once

#include <concepts>

#include <glm/glm.hpp>

#include "shadebook/common/safe.hpp"

namespace shadebook::ref {

// XYZ: R = Rx(angles.x) Ry(angles.y) Rz(angles.z); ZYX: R = Rz(angles.z) Ry(angles.y) Rx(angles.x).
template <std::floating_point T>
glm::mat<3, 3, T> eulerXYZToMat3(glm::vec<3, T> angles) {
  T ca = glm::cos(angles.x); T sa = glm::sin(angles.x);
  T cb = glm::cos(angles.y); T sb = glm::sin(angles.y);
  T cc = glm::cos(angles.z); T sc = glm::sin(angles.z);
  return glm::mat<3, 3, T>(cb * cc, sa * sb * cc + ca * sc, sa * sc - ca * sb * cc,
                           -cb * sc, ca * cc - sa * sb * sc, ca * sb * sc + sa * cc,
                           sb, -sa * cb, ca * cb);
}

template <std::floating_point T>
glm::vec<3, T> eulerXYZFromMat3(glm::mat<3, 3, T> R) {
  T cb = glm::sqrt(R[0].x * R[0].x + R[1].x * R[1].x);
  T b = safeAtan(R[2].x, cb);
  T a = cb > T(SB_EPSILON) ? safeAtan(-R[2].y, R[2].z) : T(0);  // gimbal lock: all into z
  T ca = glm::cos(a);
  T sa = glm::sin(a);
  T c = safeAtan(ca * R[0].y + sa * R[0].z, ca * R[1].y + sa * R[1].z);
  return glm::vec<3, T>(a, b, c);
}

template <std::floating_point T>
glm::mat<3, 3, T> eulerZYXToMat3(glm::vec<3, T> angles) {
  T ca = glm::cos(angles.x); T sa = glm::sin(angles.x);
  T cb = glm::cos(angles.y); T sb = glm::sin(angles.y);
  T cc = glm::cos(angles.z); T sc = glm::sin(angles.z);
  return glm::mat<3, 3, T>(cc * cb, sc * cb, -sb,
                           cc * sb * sa - sc * ca, sc * sb * sa + cc * ca, cb * sa,
                           cc * sb * ca + sc * sa, sc * sb * ca - cc * sa, cb * ca);
}

template <std::floating_point T>
glm::vec<3, T> eulerZYXFromMat3(glm::mat<3, 3, T> R) {
  T cb = glm::sqrt(R[0].x * R[0].x + R[0].y * R[0].y);
  T b = safeAtan(-R[0].z, cb);
  T c = cb > T(SB_EPSILON) ? safeAtan(R[0].y, R[0].x) : T(0);  // gimbal lock: all into x
  T cc = glm::cos(c);
  T sc = glm::sin(c);
  T a = safeAtan(sc * R[2].x - cc * R[2].y, cc * R[1].y - sc * R[1].x);
  return glm::vec<3, T>(a, b, c);
}

}  // namespace shadebook::ref
