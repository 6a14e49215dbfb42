// shadebook/transform/quaternion.hpp: mirror of glsl/shadebook/transform/quaternion.glsl.
// Quaternions are glm::vec<4, T>(x, y, z, w), exactly like the GLSL vec4 (not glm::qua).
#pragma once

#include <concepts>

#include <glm/glm.hpp>

#include "shadebook/common/safe.hpp"

namespace shadebook::ref {

template <std::floating_point T>
glm::vec<4, T> quatFromAxisAngle(glm::vec<3, T> axis, T a) {
  T l2 = glm::dot(axis, axis);
  if (l2 <= T(SB_TINY)) {
    return glm::vec<4, T>(T(0), T(0), T(0), T(1));  // no axis: no rotation
  }
  T h = T(0.5) * a;
  return glm::vec<4, T>(axis * (glm::inversesqrt(l2) * glm::sin(h)), glm::cos(h));
}

template <std::floating_point T>
glm::vec<4, T> quatMul(glm::vec<4, T> q, glm::vec<4, T> r) {
  glm::vec<3, T> qv(q);
  glm::vec<3, T> rv(r);
  return glm::vec<4, T>(q.w * rv + r.w * qv + glm::cross(qv, rv), q.w * r.w - glm::dot(qv, rv));
}

template <std::floating_point T>
glm::vec<4, T> quatConjugate(glm::vec<4, T> q) {
  return glm::vec<4, T>(-q.x, -q.y, -q.z, q.w);
}

template <std::floating_point T>
glm::vec<4, T> quatInverse(glm::vec<4, T> q) {
  T l2 = glm::dot(q, q);
  return l2 > T(SB_TINY) ? glm::vec<4, T>(-q.x, -q.y, -q.z, q.w) / l2
                         : glm::vec<4, T>(T(0), T(0), T(0), T(1));
}

template <std::floating_point T>
glm::vec<4, T> quatNormalize(glm::vec<4, T> q) {
  return safeNormalize(q, glm::vec<4, T>(T(0), T(0), T(0), T(1)));
}

template <std::floating_point T>
glm::vec<3, T> quatRotate(glm::vec<4, T> q, glm::vec<3, T> v) {
  glm::vec<3, T> u(q);
  glm::vec<3, T> t = T(2) * glm::cross(u, v);
  return v + q.w * t + glm::cross(u, t);
}

template <std::floating_point T>
glm::mat<3, 3, T> quatToMat3(glm::vec<4, T> q) {
  T x2 = q.x + q.x; T y2 = q.y + q.y; T z2 = q.z + q.z;
  T xx = q.x * x2; T yy = q.y * y2; T zz = q.z * z2;
  T xy = q.x * y2; T xz = q.x * z2; T yz = q.y * z2;
  T wx = q.w * x2; T wy = q.w * y2; T wz = q.w * z2;
  return glm::mat<3, 3, T>(T(1) - (yy + zz), xy + wz, xz - wy,
                           xy - wz, T(1) - (xx + zz), yz + wx,
                           xz + wy, yz - wx, T(1) - (xx + yy));
}

template <std::floating_point T>
glm::vec<4, T> quatFromMat3(glm::mat<3, 3, T> R) {
  T m00 = R[0].x; T m11 = R[1].y; T m22 = R[2].z;
  T tr = m00 + m11 + m22;
  glm::vec<4, T> q;
  if (tr > T(0)) {
    T s = T(2) * glm::sqrt(tr + T(1));  // s = 4w
    q = glm::vec<4, T>(R[1].z - R[2].y, R[2].x - R[0].z, R[0].y - R[1].x, T(0.25) * s * s) / s;
  } else if (m00 > m11 && m00 > m22) {
    T s = T(2) * glm::sqrt(T(1) + m00 - m11 - m22);  // s = 4x
    q = glm::vec<4, T>(T(0.25) * s * s, R[1].x + R[0].y, R[2].x + R[0].z, R[1].z - R[2].y) / s;
  } else if (m11 > m22) {
    T s = T(2) * glm::sqrt(T(1) + m11 - m00 - m22);  // s = 4y
    q = glm::vec<4, T>(R[1].x + R[0].y, T(0.25) * s * s, R[2].y + R[1].z, R[2].x - R[0].z) / s;
  } else {
    T s = T(2) * glm::sqrt(T(1) + m22 - m00 - m11);  // s = 4z
    q = glm::vec<4, T>(R[2].x + R[0].z, R[2].y + R[1].z, T(0.25) * s * s, R[0].y - R[1].x) / s;
  }
  return safeNormalize(q, glm::vec<4, T>(T(0), T(0), T(0), T(1)));
}

template <std::floating_point T>
glm::vec<4, T> quatNlerp(glm::vec<4, T> q0, glm::vec<4, T> q1, T t) {
  if (glm::dot(q0, q1) < T(0)) {
    q1 = -q1;
  }
  return safeNormalize((T(1) - t) * q0 + t * q1, glm::vec<4, T>(T(0), T(0), T(0), T(1)));
}

template <std::floating_point T>
glm::vec<4, T> quatSlerp(glm::vec<4, T> q0, glm::vec<4, T> q1, T t) {
  T d = glm::dot(q0, q1);
  if (d < T(0)) {
    q1 = -q1;
    d = -d;
  }
  glm::vec<4, T> q;
  if (d > T(0.9995)) {
    q = (T(1) - t) * q0 + t * q1;
  } else {
    T theta = glm::acos(d);
    T invSin = T(1) / glm::sin(theta);
    q = (glm::sin((T(1) - t) * theta) * invSin) * q0 + (glm::sin(t * theta) * invSin) * q1;
  }
  return safeNormalize(q, glm::vec<4, T>(T(0), T(0), T(0), T(1)));
}

}  // namespace shadebook::ref
