// Shared helpers of the reference tests: tolerances per scalar type, near/finite checks, a seeded RNG.
#pragma once

#include <cmath>
#include <functional>
#include <random>
#include <sstream>
#include <type_traits>

#include <gtest/gtest.h>

#include <glm/glm.hpp>

namespace sbtest {

// GLM's vectors and matrices of either scalar type, as the tests are typed over float and double.
template <typename T>
using V2 = glm::vec<2, T>;
template <typename T>
using V3 = glm::vec<3, T>;
template <typename T>
using V4 = glm::vec<4, T>;
template <typename T>
using M3 = glm::mat<3, 3, T>;
template <typename T>
using M4 = glm::mat<4, 4, T>;

// float: what a GPU computes (a few ULPs of unit-scale values); double: the oracle.
template <typename T>
constexpr T tol() {
  if constexpr (std::is_same_v<T, float>) {
    return T(3e-5);
  } else {
    return T(1e-12);
  }
}

template <typename T>
::testing::AssertionResult nearScalar(T a, T b, T eps) {
  if (std::isfinite(a) && std::isfinite(b) && std::abs(a - b) <= eps) {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure() << a << " vs " << b << " (eps " << eps << ")";
}

template <glm::length_t N, typename T>
std::string str(const glm::vec<N, T>& v) {
  std::ostringstream o;
  o.precision(17);
  o << "(";
  for (glm::length_t i = 0; i < N; ++i) {
    o << (i ? ", " : "") << v[i];
  }
  o << ")";
  return o.str();
}

template <glm::length_t N, typename T>
::testing::AssertionResult near(const glm::vec<N, T>& a, const glm::vec<N, T>& b, T eps) {
  for (glm::length_t i = 0; i < N; ++i) {
    if (!(std::isfinite(a[i]) && std::isfinite(b[i]) && std::abs(a[i] - b[i]) <= eps)) {
      return ::testing::AssertionFailure() << str(a) << " vs " << str(b) << " (eps " << eps << ")";
    }
  }
  return ::testing::AssertionSuccess();
}

template <glm::length_t C, glm::length_t R, typename T>
::testing::AssertionResult near(const glm::mat<C, R, T>& a, const glm::mat<C, R, T>& b, T eps) {
  for (glm::length_t c = 0; c < C; ++c) {
    auto r = near(a[c], b[c], eps);
    if (!r) {
      return r << " in column " << c;
    }
  }
  return ::testing::AssertionSuccess();
}

template <typename T>
bool finite(T x) requires std::is_floating_point_v<T> {
  return std::isfinite(x);
}

template <glm::length_t N, typename T>
bool finite(const glm::vec<N, T>& v) {
  for (glm::length_t i = 0; i < N; ++i) {
    if (!std::isfinite(v[i])) {
      return false;
    }
  }
  return true;
}

template <glm::length_t C, glm::length_t R, typename T>
bool finite(const glm::mat<C, R, T>& m) {
  for (glm::length_t c = 0; c < C; ++c) {
    if (!finite(m[c])) {
      return false;
    }
  }
  return true;
}

// Seeded, so every run tests the same inputs.
struct Rng {
  std::mt19937_64 gen{0x5eedb00cULL};
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(gen); }
  template <typename T>
  glm::vec<3, T> vec3(double lo, double hi) {
    return glm::vec<3, T>(T(uniform(lo, hi)), T(uniform(lo, hi)), T(uniform(lo, hi)));
  }
  template <typename T>
  glm::vec<3, T> unit3() {
    for (;;) {
      glm::dvec3 v(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
      double l = glm::length(v);
      if (l > 0.1 && l <= 1.0) {
        return glm::vec<3, T>(v / l);
      }
    }
  }
  template <typename T>
  glm::vec<4, T> unitQuat() {
    for (;;) {
      glm::dvec4 v(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
      double l = glm::length(v);
      if (l > 0.1 && l <= 1.0) {
        return glm::vec<4, T>(v / l);
      }
    }
  }
};

using Scalars = ::testing::Types<float, double>;

}  // namespace sbtest
