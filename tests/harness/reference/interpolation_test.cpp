// Tests of harness/reference/shadebook/interpolation: hand-worked values from the notes, GLM's
// own implementations, and properties.
#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtx/spline.hpp>

#include "shadebook/common/constants.hpp"
#include "shadebook/interpolation/bilinear.hpp"
#include "shadebook/interpolation/catmull_rom.hpp"
#include "shadebook/interpolation/cosine.hpp"
#include "shadebook/interpolation/lerp.hpp"
#include "shadebook/interpolation/smoothstep.hpp"
#include "support.hpp"

namespace ref = shadebook::ref;
using sbtest::near;
using sbtest::nearScalar;
using sbtest::tol;

template <typename T>
class Interpolation : public ::testing::Test {};
TYPED_TEST_SUITE(Interpolation, sbtest::Scalars);

namespace {

using sbtest::V2;
using sbtest::V3;


// Barry-Goldman pyramid for a Catmull-Rom segment p1 -> p2 with knot exponent alpha: an
// implementation independent of the Hermite form the library uses.
template <typename T>
V2<T> barryGoldman(V2<T> p0, V2<T> p1, V2<T> p2, V2<T> p3, T alpha, T s) {
  T t0 = 0;
  T t1 = t0 + std::pow(glm::length(p1 - p0), alpha);
  T t2 = t1 + std::pow(glm::length(p2 - p1), alpha);
  T t3 = t2 + std::pow(glm::length(p3 - p2), alpha);
  T u = t1 + s * (t2 - t1);
  V2<T> a1 = (t1 - u) / (t1 - t0) * p0 + (u - t0) / (t1 - t0) * p1;
  V2<T> a2 = (t2 - u) / (t2 - t1) * p1 + (u - t1) / (t2 - t1) * p2;
  V2<T> a3 = (t3 - u) / (t3 - t2) * p2 + (u - t2) / (t3 - t2) * p3;
  V2<T> b1 = (t2 - u) / (t2 - t0) * a1 + (u - t0) / (t2 - t0) * a2;
  V2<T> b2 = (t3 - u) / (t3 - t1) * a2 + (u - t1) / (t3 - t1) * a3;
  return (t2 - u) / (t2 - t1) * b1 + (u - t1) / (t2 - t1) * b2;
}

// (2.3.1) exactly as printed.
template <typename Q, typename T>
Q notesCatmullRom(Q p0, Q p1, Q p2, Q p3, T t) {
  return T(0.5) * (T(2) * p1 + (-p0 + p2) * t + (T(2) * p0 - T(5) * p1 + T(4) * p2 - p3) * t * t +
                   (-p0 + T(3) * p1 - T(3) * p2 + p3) * t * t * t);
}

}  // namespace

// ---- lerp (2.1.1) --------------------------------------------------------------------------

TYPED_TEST(Interpolation, LerpIsTheNotesFormulaAndMatchesGlmMix) {
  using T = TypeParam;
  sbtest::Rng rng;
  for (int i = 0; i < 200; ++i) {
    T a = T(rng.uniform(-100, 100)), b = T(rng.uniform(-100, 100)), t = T(rng.uniform(0, 1));
    EXPECT_TRUE(nearScalar(ref::lerp(a, b, t), glm::mix(a, b, t), T(200) * tol<T>()));
    V3<T> va = rng.vec3<T>(-10, 10), vb = rng.vec3<T>(-10, 10);
    EXPECT_TRUE(near(ref::lerp(va, vb, t), (T(1) - t) * va + t * vb, T(0)));
    EXPECT_TRUE(near(ref::lerp(glm::vec<4, T>(va, a), glm::vec<4, T>(vb, b), t),
                     glm::mix(glm::vec<4, T>(va, a), glm::vec<4, T>(vb, b), t), T(200) * tol<T>()));
  }
  EXPECT_EQ(ref::lerp(T(2), T(6), T(0.25)), T(3));
}

// (1 - t) a + t b is exact at both ends; a + t (b - a), a permitted form of GLSL's mix, is not.
TYPED_TEST(Interpolation, LerpIsExactAtTheEndpoints) {
  using T = TypeParam;
  T big = std::is_same_v<T, float> ? T(1e8) : T(1e17);
  EXPECT_EQ(ref::lerp(big, T(1), T(1)), T(1));
  EXPECT_EQ(ref::lerp(big, T(1), T(0)), big);
  EXPECT_NE(big + T(1) * (T(1) - big), T(1));  // the other form loses b entirely
}

// ---- bilinear (2.1.2 to 2.1.5) -------------------------------------------------------------

TYPED_TEST(Interpolation, BilinearOnTheUnitSquareHitsCornersAndAverages) {
  using T = TypeParam;
  T q00 = 1, q10 = 3, q01 = 5, q11 = 11;
  EXPECT_EQ(ref::bilinear(q00, q10, q01, q11, V2<T>(0, 0)), q00);
  EXPECT_EQ(ref::bilinear(q00, q10, q01, q11, V2<T>(1, 0)), q10);
  EXPECT_EQ(ref::bilinear(q00, q10, q01, q11, V2<T>(0, 1)), q01);
  EXPECT_EQ(ref::bilinear(q00, q10, q01, q11, V2<T>(1, 1)), q11);
  EXPECT_EQ(ref::bilinear(q00, q10, q01, q11, V2<T>(T(0.5), T(0.5))), T(5));  // mean of the corners
  // (0.25, 0.5): x first: 1.5 and 6.5, then y: 4
  EXPECT_EQ(ref::bilinear(q00, q10, q01, q11, V2<T>(T(0.25), T(0.5))), T(4));
  EXPECT_TRUE(near(ref::bilinear(V3<T>(1), V3<T>(3), V3<T>(5), V3<T>(11), V2<T>(T(0.25), T(0.5))),
                   V3<T>(4), T(0)));
}

TYPED_TEST(Interpolation, BilinearOnARectangleEqualsTheNotesCombinedFormula) {
  using T = TypeParam;
  sbtest::Rng rng;
  for (int i = 0; i < 200; ++i) {
    V2<T> p0(T(rng.uniform(-10, -1)), T(rng.uniform(-10, -1)));
    V2<T> p1(T(rng.uniform(1, 10)), T(rng.uniform(1, 10)));
    V2<T> p(T(rng.uniform(p0.x, p1.x)), T(rng.uniform(p0.y, p1.y)));
    T f00 = T(rng.uniform(-100, 100)), f10 = T(rng.uniform(-100, 100));
    T f01 = T(rng.uniform(-100, 100)), f11 = T(rng.uniform(-100, 100));
    T x0 = p0.x, y0 = p0.y, x1 = p1.x, y1 = p1.y, x = p.x, y = p.y;
    T area = (x1 - x0) * (y1 - y0);
    T notes = f00 / area * (x1 - x) * (y1 - y) + f10 / area * (x - x0) * (y1 - y) +
              f01 / area * (x1 - x) * (y - y0) + f11 / area * (x - x0) * (y - y0);  // (2.1.5)
    EXPECT_TRUE(nearScalar(ref::bilinear(p, p0, p1, f00, f10, f01, f11), notes, T(1000) * tol<T>()));
  }
}

TYPED_TEST(Interpolation, BilinearOnADegenerateRectangleIsFinite) {
  using T = TypeParam;
  V2<T> p0(1, 1);
  T r = ref::bilinear(V2<T>(1, 2), p0, V2<T>(1, 3), T(1), T(2), T(3), T(4));  // zero width
  EXPECT_TRUE(sbtest::finite(r));
  EXPECT_EQ(r, T(2));  // x coordinate 0: the q00 / q01 side, half way in y
  EXPECT_EQ(ref::bilinear(V2<T>(1, 1), p0, p0, T(1), T(2), T(3), T(4)), T(1));
}

// ---- cosine (2.2.1) ------------------------------------------------------------------------

TYPED_TEST(Interpolation, CosineInterpolationHandValues) {
  using T = TypeParam;
  EXPECT_EQ(ref::cosineInterp(T(2), T(6), T(0)), T(2));
  EXPECT_TRUE(nearScalar(ref::cosineInterp(T(2), T(6), T(1)), T(6), tol<T>()));
  EXPECT_TRUE(nearScalar(ref::cosineInterp(T(2), T(6), T(0.5)), T(4), tol<T>()));
  // t = 1/3: t' = (1 - cos(pi/3)) / 2 = 1/4
  EXPECT_TRUE(nearScalar(ref::cosineInterp(T(2), T(6), T(1) / T(3)), T(3), T(4) * tol<T>()));
  EXPECT_TRUE(near(ref::cosineInterp(V3<T>(0), V3<T>(4), T(1) / T(3)), V3<T>(1), T(4) * tol<T>()));
  // symmetric: t' (1 - t) = 1 - t' (t)
  for (T t : {T(0.1), T(0.37), T(0.8)}) {
    EXPECT_TRUE(nearScalar(ref::cosineInterp_weight(T(1) - t), T(1) - ref::cosineInterp_weight(t), tol<T>()));
  }
}

// ---- Catmull-Rom (2.3.1) -------------------------------------------------------------------

TYPED_TEST(Interpolation, CatmullRomMatchesGlmAndTheNotesFormula) {
  using T = TypeParam;
  sbtest::Rng rng;
  for (int i = 0; i < 200; ++i) {
    V3<T> p0 = rng.vec3<T>(-10, 10), p1 = rng.vec3<T>(-10, 10), p2 = rng.vec3<T>(-10, 10),
          p3 = rng.vec3<T>(-10, 10);
    T t = T(rng.uniform(0, 1));
    EXPECT_TRUE(near(ref::catmullRom(p0, p1, p2, p3, t), glm::catmullRom(p0, p1, p2, p3, t), T(100) * tol<T>()));
    EXPECT_TRUE(near(ref::catmullRom(p0, p1, p2, p3, t), notesCatmullRom(p0, p1, p2, p3, t), T(100) * tol<T>()));
    EXPECT_TRUE(nearScalar(ref::catmullRom(p0.x, p1.x, p2.x, p3.x, t), notesCatmullRom(p0.x, p1.x, p2.x, p3.x, t),
                           T(100) * tol<T>()));
  }
}

TYPED_TEST(Interpolation, CatmullRomPassesThroughP1AndP2WithCentralTangents) {
  using T = TypeParam;
  sbtest::Rng rng;
  for (int i = 0; i < 100; ++i) {
    V2<T> p0(rng.vec3<T>(-10, 10)), p1(rng.vec3<T>(-10, 10)), p2(rng.vec3<T>(-10, 10)), p3(rng.vec3<T>(-10, 10));
    EXPECT_TRUE(near(ref::catmullRom(p0, p1, p2, p3, T(0)), p1, T(0)));
    EXPECT_TRUE(near(ref::catmullRom(p0, p1, p2, p3, T(1)), p2, T(100) * tol<T>()));
    EXPECT_TRUE(near(ref::catmullRomTangent(p0, p1, p2, p3, T(0)), (p2 - p0) / T(2), T(10) * tol<T>()));
    EXPECT_TRUE(near(ref::catmullRomTangent(p0, p1, p2, p3, T(1)), (p3 - p1) / T(2), T(100) * tol<T>()));
  }
}

TEST(InterpolationDouble, CatmullRomTangentIsTheDerivative) {
  sbtest::Rng rng;
  for (int i = 0; i < 100; ++i) {
    glm::dvec3 p0 = rng.vec3<double>(-10, 10), p1 = rng.vec3<double>(-10, 10), p2 = rng.vec3<double>(-10, 10),
               p3 = rng.vec3<double>(-10, 10);
    double t = rng.uniform(0, 1), h = 1e-6;
    glm::dvec3 numeric = (ref::catmullRom(p0, p1, p2, p3, t + h) - ref::catmullRom(p0, p1, p2, p3, t - h)) / (2 * h);
    EXPECT_TRUE(near(ref::catmullRomTangent(p0, p1, p2, p3, t), numeric, 1e-6));
  }
}

TYPED_TEST(Interpolation, CentripetalEqualsTheBarryGoldmanPyramid) {
  using T = TypeParam;
  sbtest::Rng rng;
  for (int i = 0; i < 200; ++i) {
    V2<T> p0(rng.vec3<T>(-10, 10)), p1(rng.vec3<T>(-10, 10)), p2(rng.vec3<T>(-10, 10)), p3(rng.vec3<T>(-10, 10));
    for (T s : {T(0), T(0.3), T(0.5), T(0.85), T(1)}) {
      EXPECT_TRUE(near(ref::catmullRomCentripetal(p0, p1, p2, p3, s), barryGoldman(p0, p1, p2, p3, T(0.5), s),
                       T(2000) * tol<T>()));
      // the pyramid with alpha = 0 is the uniform spline: checks the independent implementation
      EXPECT_TRUE(near(ref::catmullRom(p0, p1, p2, p3, s), barryGoldman(p0, p1, p2, p3, T(0), s), T(200) * tol<T>()));
    }
    V3<T> q0 = rng.vec3<T>(-10, 10), q1 = rng.vec3<T>(-10, 10), q2 = rng.vec3<T>(-10, 10), q3 = rng.vec3<T>(-10, 10);
    EXPECT_TRUE(near(ref::catmullRomCentripetal(q0, q1, q2, q3, T(0)), q1, T(0)));
    EXPECT_TRUE(near(ref::catmullRomCentripetal(q0, q1, q2, q3, T(1)), q2, T(100) * tol<T>()));
  }
}

// Uneven control points: the uniform spline turns back against its chord (a loop), the
// centripetal one keeps moving forward along it.
TYPED_TEST(Interpolation, CentripetalHasNoLoopWhereUniformDoes) {
  using T = TypeParam;
  V2<T> p0(10, 1), p1(0, 0), p2(1, 0), p3(-9, 1);
  V2<T> chord = p2 - p1;
  T uniformMin = 1, centripetalMin = 1;
  for (int i = 0; i <= 1000; ++i) {
    T s = T(i) / T(1000);
    T h = T(1e-3);
    V2<T> cu = (ref::catmullRom(p0, p1, p2, p3, s + h) - ref::catmullRom(p0, p1, p2, p3, s - h));
    V2<T> cc = (ref::catmullRomCentripetal(p0, p1, p2, p3, s + h) - ref::catmullRomCentripetal(p0, p1, p2, p3, s - h));
    uniformMin = std::min(uniformMin, glm::dot(cu, chord));
    centripetalMin = std::min(centripetalMin, glm::dot(cc, chord));
  }
  EXPECT_LT(uniformMin, T(-0.001));
  EXPECT_GT(centripetalMin, T(-tol<T>()));
}

TYPED_TEST(Interpolation, CentripetalWithCoincidentPointsIsFinite) {
  using T = TypeParam;
  V3<T> a(1, 2, 3), b(4, 5, 6);
  for (T s : {T(0), T(0.5), T(1)}) {
    EXPECT_TRUE(sbtest::finite(ref::catmullRomCentripetal(a, a, b, b, s)));
    EXPECT_TRUE(sbtest::finite(ref::catmullRomCentripetal(a, a, a, a, s)));
    EXPECT_TRUE(sbtest::finite(ref::catmullRomCentripetal(a, b, b, a, s)));
  }
  EXPECT_TRUE(near(ref::catmullRomCentripetal(a, a, b, b, T(1)), b, T(10) * tol<T>()));
  EXPECT_TRUE(near(ref::catmullRomCentripetal(a, a, a, a, T(0.5)), a, T(0)));
}

// ---- smoothstep (2.4.1) --------------------------------------------------------------------

TYPED_TEST(Interpolation, SmoothstepHandValuesAndGlm) {
  using T = TypeParam;
  EXPECT_EQ(ref::smoothstep(T(0), T(1), T(-0.5)), T(0));
  EXPECT_EQ(ref::smoothstep(T(0), T(1), T(0)), T(0));
  EXPECT_EQ(ref::smoothstep(T(0), T(1), T(0.5)), T(0.5));
  EXPECT_EQ(ref::smoothstep(T(0), T(1), T(0.25)), T(0.15625));  // 1/16 * (3 - 1/2)
  EXPECT_EQ(ref::smoothstep(T(0), T(1), T(1)), T(1));
  EXPECT_EQ(ref::smoothstep(T(2), T(4), T(3)), T(0.5));
  sbtest::Rng rng;
  for (int i = 0; i < 500; ++i) {
    T a = T(rng.uniform(-10, 0)), b = T(rng.uniform(0.01, 10)), x = T(rng.uniform(-12, 12));
    EXPECT_TRUE(nearScalar(ref::smoothstep(a, b, x), glm::smoothstep(a, b, x), T(10) * tol<T>()));
  }
}

TYPED_TEST(Interpolation, SmoothstepAndSmootherstepAreMonotonic) {
  using T = TypeParam;
  for (auto [a, b] : {std::pair<T, T>(0, 1), {-3, 7}, {2, 2}, {5, 1}}) {
    T prev = 0, prev2 = 0;
    for (int i = 0; i <= 4000; ++i) {
      T x = T(-10) + T(i) * T(20) / T(4000);
      T s = ref::smoothstep(a, b, x), s2 = ref::smootherstep(a, b, x);
      EXPECT_GE(s, prev) << a << " " << b << " " << x;
      EXPECT_GE(s2, prev2) << a << " " << b << " " << x;
      EXPECT_GE(s, T(0));
      EXPECT_LE(s, T(1));
      prev = s;
      prev2 = s2;
    }
  }
}

TYPED_TEST(Interpolation, SmoothstepIsContinuousAtBothEdges) {
  using T = TypeParam;
  T a = T(0.5), b = T(2);
  T inf = std::numeric_limits<T>::infinity();
  EXPECT_EQ(ref::smoothstep(a, b, std::nextafter(a, -inf)), T(0));
  EXPECT_LT(ref::smoothstep(a, b, std::nextafter(a, inf)), T(1e-6));
  EXPECT_GT(ref::smoothstep(a, b, std::nextafter(b, -inf)), T(1) - T(1e-6));
  EXPECT_EQ(ref::smoothstep(a, b, b), T(1));
}

// a == b: no division by zero, a step at a. a > b: (2.4.1)'s first two cases overlap on [b, a);
// taken in order they give a step at a. GLM (like most GPUs' smoothstep) gives a reversed ramp.
TYPED_TEST(Interpolation, SmoothstepWithEqualOrReversedEdgesIsTheNotesStep) {
  using T = TypeParam;
  EXPECT_EQ(ref::smoothstep(T(1), T(1), T(0.999)), T(0));
  EXPECT_EQ(ref::smoothstep(T(1), T(1), T(1)), T(1));
  EXPECT_EQ(ref::smootherstep(T(1), T(1), T(1)), T(1));
  T a = 1, b = 0, x = T(0.5);
  EXPECT_TRUE(x < a && x >= b);  // both of the notes' first two cases apply
  EXPECT_EQ(ref::smoothstep(a, b, x), T(0));
  EXPECT_EQ(ref::smoothstep(a, b, T(1)), T(1));
  EXPECT_EQ(ref::smoothstep(a, b, T(-1)), T(0));
  EXPECT_EQ(ref::smootherstep(a, b, x), T(0));
  EXPECT_EQ(glm::smoothstep(a, b, x), T(0.5));  // not what (2.4.1) says
  EXPECT_EQ(glm::smoothstep(a, b, T(-1)), T(1));
  T tiny = std::numeric_limits<T>::denorm_min();
  EXPECT_TRUE(sbtest::finite(ref::smoothstep(T(0), tiny, T(0))));
}

TYPED_TEST(Interpolation, SmootherstepHandValuesAndFlatEnds) {
  using T = TypeParam;
  EXPECT_EQ(ref::smootherstep(T(0), T(1), T(0.5)), T(0.5));
  EXPECT_EQ(ref::smootherstep(T(0), T(1), T(0.25)), T(0.103515625));  // 6/1024 - 15/256 + 10/64
  EXPECT_EQ(ref::smootherstep(T(0), T(1), T(0)), T(0));
  EXPECT_EQ(ref::smootherstep(T(0), T(1), T(1)), T(1));
  T h = T(1e-3);
  EXPECT_LT(ref::smootherstep(T(0), T(1), h) / h, T(1.1e-5));  // s(h) = 10 h^3 (1 - 1.5 h + ...)
  // from the nearer end, as accurate near 1 as near 0 (the plain quintic is ~100x off in float)
  EXPECT_TRUE(nearScalar(T(1) - ref::smootherstep(T(0), T(1), T(1) - h), ref::smootherstep(T(0), T(1), h),
                         T(2) * std::numeric_limits<T>::epsilon()));
}
