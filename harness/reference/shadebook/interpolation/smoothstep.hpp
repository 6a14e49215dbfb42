// shadebook/interpolation/smoothstep.hpp: mirror of glsl/shadebook/interpolation/smoothstep.glsl.
#pragma once

#include <concepts>

#include <glm/glm.hpp>

#include "shadebook/common/constants.hpp"

namespace shadebook::ref {

template <std::floating_point T>
T smoothstep(T a, T b, T x) {
  if (x < a) {
    return T(0);
  }
  if (x >= b) {
    return T(1);
  }
  T t = (x - a) / glm::max(b - a, T(SB_TINY));
  return t * t * (T(3) - T(2) * t);
}

template <std::floating_point T>
T smootherstep(T a, T b, T x) {
  if (x < a) {
    return T(0);
  }
  if (x >= b) {
    return T(1);
  }
  T t = (x - a) / glm::max(b - a, T(SB_TINY));
  T u = glm::min(t, T(1) - t);  // from the nearer end: no cancellation near t = 1
  T s = u * u * u * (u * (T(6) * u - T(15)) + T(10));
  return t > T(0.5) ? T(1) - s : s;
}

}  // namespace shadebook::ref
