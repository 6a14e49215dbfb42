// tests/harness/toy_reference.hpp: the CPU mirror of tests/harness/data/toy/shadebook/toy/toy.glsl.
#pragma once

#include <glm/glm.hpp>

namespace toy {

template <typename T>
struct ToyLight {
  glm::vec<3, T> direction;
  T intensity;
};

template <typename T>
T toyScale(T x, T k) { return x * k + T(1); }

template <typename T>
glm::vec<3, T> toyScale(const glm::vec<3, T>& x, T k) { return x * k + T(1); }

template <typename T>
T toyLight(const glm::vec<3, T>& N, const glm::vec<3, T>& L, T shininess) {
  return glm::pow(glm::max(glm::dot(N, L), T(0)), glm::max(shininess, T(1)));
}

template <typename T>
glm::vec<3, T> toyRotate(const glm::mat<3, 3, T>& m, const glm::vec<3, T>& v) { return m * v; }

template <typename T>
glm::mat<4, 4, T> toyTranslate(const glm::mat<4, 4, T>& t, const glm::vec<3, T>& d) {
  glm::mat<4, 4, T> r = t;
  r[3] = glm::vec<4, T>(glm::vec<3, T>(t[3]) + d, T(1));
  return r;
}

template <typename T>
T toyShade(const ToyLight<T>& light, const glm::vec<3, T>& N) {
  return light.intensity * glm::max(glm::dot(N, light.direction), T(0));
}

template <typename T>
bool toySplit(T x, int& whole, T& part) {
  T f = glm::floor(x);
  whole = static_cast<int>(f);
  part = x - f;
  return part == T(0);
}

}  // namespace toy
