// shadebook/interpolation/cosine.hpp: mirror of glsl/shadebook/interpolation/cosine.glsl.
#pragma once

#include <concepts>

#include <glm/glm.hpp>

#include "shadebook/common/constants.hpp"
#include "shadebook/interpolation/lerp.hpp"

namespace shadebook::ref {

template <std::floating_point T>
T cosineInterp_weight(T t) {
  return T(0.5) * (T(1) - glm::cos(T(SB_PI) * t));
}

template <typename Q, std::floating_point T>
Q cosineInterp(Q a, Q b, T t) {
  return lerp(a, b, cosineInterp_weight(t));
}

}  // namespace shadebook::ref
