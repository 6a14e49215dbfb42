// shadebook/transform/handedness.hpp: mirror of glsl/shadebook/transform/handedness.glsl.
#pragma once

#include <concepts>

#include <glm/glm.hpp>

namespace shadebook::ref {

template <std::floating_point T>
glm::vec<3, T> flipHandedness(glm::vec<3, T> v) {
  return glm::vec<3, T>(v.x, v.y, -v.z);
}

template <std::floating_point T>
glm::mat<3, 3, T> flipHandedness(glm::mat<3, 3, T> m) {
  return glm::mat<3, 3, T>(m[0].x, m[0].y, -m[0].z,
                           m[1].x, m[1].y, -m[1].z,
                           -m[2].x, -m[2].y, m[2].z);
}

template <std::floating_point T>
glm::mat<4, 4, T> flipHandedness(glm::mat<4, 4, T> m) {
  return glm::mat<4, 4, T>(m[0].x, m[0].y, -m[0].z, m[0].w,
                           m[1].x, m[1].y, -m[1].z, m[1].w,
                           -m[2].x, -m[2].y, m[2].z, -m[2].w,
                           m[3].x, m[3].y, -m[3].z, m[3].w);
}

template <std::floating_point T>
glm::vec<2, T> flipTexCoordOrigin(glm::vec<2, T> uv) {
  return glm::vec<2, T>(uv.x, T(1) - uv.y);
}

}  // namespace shadebook::ref
