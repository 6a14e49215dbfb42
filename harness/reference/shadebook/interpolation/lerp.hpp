// shadebook/interpolation/lerp.hpp: mirror of glsl/shadebook/interpolation/lerp.glsl.
// Q is T or glm::vec<N, T>, the GLSL float and vecN overloads.
#pragma once

#include <concepts>

#include <glm/glm.hpp>

namespace shadebook::ref {

template <typename Q, std::floating_point T>
Q lerp(Q a, Q b, T t) {
  return (T(1) - t) * a + t * b;  // (2.1.1) as written: exact at t = 0 and t = 1
}

}  // namespace shadebook::ref
