// Tests of harness/reference/shadebook/geometry: hand-worked values from the notes, properties,
// and the corrections to the notes' normal, heightfield and Frenet formulas.
#include "shadebook/geometry/finite_difference.hpp"
#include "shadebook/geometry/frenet.hpp"
#include "shadebook/geometry/heightfield.hpp"
#include "shadebook/geometry/rotation_minimizing.hpp"
#include "shadebook/geometry/triangle_normal.hpp"
#include "shadebook/geometry/vertex_normal.hpp"
#include "support.hpp"

namespace ref = shadebook::ref;
using sbtest::near;
using sbtest::nearScalar;
using sbtest::tol;

template <typename T>
class Geometry : public ::testing::Test {};
TYPED_TEST_SUITE(Geometry, sbtest::Scalars);

namespace {

using sbtest::V3;
using sbtest::M3;


template <typename T>
::testing::AssertionResult orthonormalRightHanded(const M3<T>& F, T eps) {
  auto r = near(glm::transpose(F) * F, M3<T>(T(1)), eps);
  if (!r) {
    return r << " (not orthonormal)";
  }
  return near(glm::cross(F[0], F[1]), F[2], eps) << " (T x N != B)";
}

// A helix of radius a and pitch 2 pi c and its exact Frenet frame.
struct Helix {
  double a = 2, c = 0.5;
  glm::dvec3 p(double t) const { return {a * std::cos(t), a * std::sin(t), c * t}; }
  glm::dvec3 d1(double t) const { return {-a * std::sin(t), a * std::cos(t), c}; }
  glm::dvec3 d2(double t) const { return {-a * std::cos(t), -a * std::sin(t), 0}; }
  glm::dvec3 tangent(double t) const { return d1(t) / std::sqrt(a * a + c * c); }
  glm::dvec3 normal(double t) const { return {-std::cos(t), -std::sin(t), 0}; }
  glm::dvec3 binormal(double t) const { return glm::dvec3(c * std::sin(t), -c * std::cos(t), a) / std::sqrt(a * a + c * c); }
};

}  // namespace

// ---- triangle normals (1.2.1, 1.2.3) -------------------------------------------------------

TYPED_TEST(Geometry, TriangleNormalOfTheNotesQuadIsPlusZ) {
  using T = TypeParam;
  // the notes' counter-clockwise quad in the xy-plane, glNormal3i(0, 0, 1)
  V3<T> a(-1, -1, 0), b(1, -1, 0), c(1, 1, 0), d(-1, 1, 0);
  EXPECT_EQ(ref::triangleNormal(a, b, c), V3<T>(0, 0, 1));
  EXPECT_EQ(ref::triangleNormal(a, c, d), V3<T>(0, 0, 1));
  EXPECT_EQ(ref::triangleNormal(a, c, b), V3<T>(0, 0, -1));  // clockwise: the back side
}

TYPED_TEST(Geometry, AreaNormalHasTwiceTheAreaAsLength) {
  using T = TypeParam;
  V3<T> n = ref::triangleNormalArea(V3<T>(1, 1, 1), V3<T>(4, 1, 1), V3<T>(1, 5, 1));  // legs 3 and 4
  EXPECT_EQ(n, V3<T>(0, 0, 12));  // area 6
  sbtest::Rng rng;
  for (int i = 0; i < 200; ++i) {
    V3<T> v1 = rng.vec3<T>(-10, 10), v2 = rng.vec3<T>(-10, 10), v3 = rng.vec3<T>(-10, 10);
    V3<T> area = ref::triangleNormalArea(v1, v2, v3);
    V3<T> unit = ref::triangleNormal(v1, v2, v3);
    EXPECT_TRUE(nearScalar(glm::length(unit), T(1), tol<T>()));
    EXPECT_TRUE(near(unit * glm::length(area), area, T(100) * tol<T>()));
    EXPECT_TRUE(nearScalar(glm::dot(unit, v2 - v1), T(0), T(100) * tol<T>()));
    EXPECT_TRUE(nearScalar(glm::dot(unit, v3 - v1), T(0), T(100) * tol<T>()));
  }
}

TYPED_TEST(Geometry, DegenerateTrianglesGiveZeroNotNaN) {
  using T = TypeParam;
  V3<T> a(1, 2, 3), b(2, 4, 6), c(3, 6, 9);
  EXPECT_EQ(ref::triangleNormal(a, b, c), V3<T>(0));  // collinear
  EXPECT_EQ(ref::triangleNormal(a, a, a), V3<T>(0));  // coincident
  EXPECT_EQ(ref::triangleNormal(a, a, c), V3<T>(0));
  EXPECT_EQ(ref::triangleNormalArea(a, b, c), V3<T>(0));
}

// ---- vertex normals (1.2.2) ----------------------------------------------------------------

TYPED_TEST(Geometry, VertexNormalWithBothWeightings) {
  using T = TypeParam;
  V3<T> o(0);
  // a big face (area 8) facing +z and a small one (area 0.5) facing +x share the vertex o
  V3<T> b1(4, 0, 0), b2(0, 4, 0), s1(0, 1, 0), s2(0, 0, 1);
  V3<T> equal = ref::vertexNormal(ref::triangleNormal(o, b1, b2) + ref::triangleNormal(o, s1, s2));
  V3<T> area = ref::vertexNormal(ref::triangleNormalArea(o, b1, b2) + ref::triangleNormalArea(o, s1, s2));
  EXPECT_TRUE(near(equal, glm::normalize(V3<T>(1, 0, 1)), tol<T>()));
  EXPECT_TRUE(near(area, glm::normalize(V3<T>(1, 0, 16)), tol<T>()));  // lengths 2 * 0.5 and 2 * 8
}

TYPED_TEST(Geometry, VertexNormalOverloadsNormaliseTheSum) {
  using T = TypeParam;
  sbtest::Rng rng;
  for (int i = 0; i < 100; ++i) {
    V3<T> n[6];
    for (auto& v : n) {
      v = rng.unit3<T>() + V3<T>(0, 0, 2);
    }
    EXPECT_TRUE(near(ref::vertexNormal(n[0], n[1], n[2]), glm::normalize(n[0] + n[1] + n[2]), tol<T>()));
    EXPECT_TRUE(near(ref::vertexNormal(n[0], n[1], n[2], n[3]), glm::normalize(n[0] + n[1] + n[2] + n[3]), tol<T>()));
    EXPECT_TRUE(near(ref::vertexNormal(n[0], n[1], n[2], n[3], n[4], n[5]),
                     glm::normalize(n[0] + n[1] + n[2] + n[3] + n[4] + n[5]), tol<T>()));
  }
  V3<T> up(0, 1, 0);
  EXPECT_EQ(ref::vertexNormal(up, -up, V3<T>(0)), V3<T>(0));  // faces that cancel: finite zero
  EXPECT_EQ(ref::vertexNormal(V3<T>(0)), V3<T>(0));
}

// ---- heightfield normals (1.2.2's code, corrected) -----------------------------------------

TYPED_TEST(Geometry, HeightfieldNormalOfAPlaneIsExact) {
  using T = TypeParam;
  // h(x, z) = m x + k z, sampled with spacing (dx, dz): normal (-m, 1, -k) / |...|
  T m = T(0.5), k = T(-2);
  for (glm::vec<2, T> s : {glm::vec<2, T>(1, 1), glm::vec<2, T>(T(0.1), T(0.25)), glm::vec<2, T>(3, T(0.5))}) {
    auto h = [&](T x, T z) { return m * x + k * z; };
    T x = T(1.5), z = T(-0.5);
    V3<T> expected = glm::normalize(V3<T>(-m, 1, -k));
    EXPECT_TRUE(near(ref::heightfieldNormal(h(x - s.x, z), h(x + s.x, z), h(x, z - s.y), h(x, z + s.y), s), expected,
                     T(10) * tol<T>()));
    EXPECT_TRUE(near(ref::heightfieldNormalForward(h(x, z), h(x + s.x, z), h(x, z + s.y), s), expected, T(10) * tol<T>()));
  }
}

TEST(GeometryDouble, HeightfieldCentralIsSecondOrderForwardFirstOrder) {
  auto h = [](double x, double z) { return std::sin(x) * std::cos(0.7 * z); };
  double x = 0.4, z = 0.9;
  glm::dvec3 exact = glm::normalize(glm::dvec3(-std::cos(x) * std::cos(0.7 * z), 1, 0.7 * std::sin(x) * std::sin(0.7 * z)));
  auto errC = [&](double d) {
    return glm::length(ref::heightfieldNormal(h(x - d, z), h(x + d, z), h(x, z - d), h(x, z + d), glm::dvec2(d)) - exact);
  };
  auto errF = [&](double d) {
    return glm::length(ref::heightfieldNormalForward(h(x, z), h(x + d, z), h(x, z + d), glm::dvec2(d)) - exact);
  };
  EXPECT_NEAR(errC(0.02) / errC(0.01), 4.0, 0.2);
  EXPECT_NEAR(errF(0.02) / errF(0.01), 2.0, 0.2);
}

// Correction to 1.2.2's code: glNormal3f(h[z][x+1] - h[z][x], 1.0, h[z+1][x] - h[z][x]) points
// the wrong way in x and z, ignores the grid spacing and is not unit length.
TYPED_TEST(Geometry, NotesHeightfieldCodeCorrection) {
  using T = TypeParam;
  // a ramp rising along +x with slope 1 sampled at the notes' spacing dx = 1/sizeX = 1/4
  T dx = T(0.25);
  T h0 = 0, hR = dx, hU = 0;  // h = x
  V3<T> notes(hR - h0, T(1), hU - h0);
  V3<T> truth = glm::normalize(V3<T>(-1, 1, 0));  // normal of y = x
  V3<T> ours = ref::heightfieldNormalForward(h0, hR, hU, glm::vec<2, T>(dx, dx));
  EXPECT_TRUE(near(ours, truth, tol<T>()));
  EXPECT_GT(notes.x, T(0));                                  // leans downhill: wrong sign
  EXPECT_FALSE(near(glm::normalize(notes), truth, T(0.1)));   // wrong direction even normalised
  EXPECT_FALSE(nearScalar(glm::length(notes), T(1), T(0.01)));  // not unit
  EXPECT_TRUE(nearScalar(glm::length(ours), T(1), tol<T>()));
}

TYPED_TEST(Geometry, HeightfieldWithZeroSpacingIsFiniteAndUp) {
  using T = TypeParam;
  V3<T> n = ref::heightfieldNormal(T(1), T(2), T(3), T(4), glm::vec<2, T>(0));
  EXPECT_TRUE(sbtest::finite(n));
  EXPECT_GT(n.y, T(0));
  EXPECT_TRUE(nearScalar(glm::length(n), T(1), tol<T>()));
  EXPECT_EQ(ref::heightfieldNormal(T(5), T(5), T(5), T(5), glm::vec<2, T>(0)), V3<T>(0, 1, 0));
  EXPECT_TRUE(sbtest::finite(ref::heightfieldNormalForward(T(1), T(-2), T(3), glm::vec<2, T>(-1, 0))));
}

// ---- Frenet frame (1.2.4 to 1.2.7, corrected) ----------------------------------------------

TEST(GeometryDouble, FrenetFrameOfAHelixIsExact) {
  Helix hx;
  for (double t : {0.0, 0.7, 2.0, -4.0}) {
    glm::dmat3 F = ref::frenetFrame(hx.d1(t), hx.d2(t));
    EXPECT_TRUE(near(F[0], hx.tangent(t), 1e-12));
    EXPECT_TRUE(near(F[1], hx.normal(t), 1e-12));
    EXPECT_TRUE(near(F[2], hx.binormal(t), 1e-12));
  }
}

TYPED_TEST(Geometry, FrenetFrameIsOrthonormalAndRightHanded) {
  using T = TypeParam;
  sbtest::Rng rng;
  for (int i = 0; i < 500; ++i) {
    V3<T> d1 = rng.vec3<T>(-10, 10), d2 = rng.vec3<T>(-10, 10);
    M3<T> F = ref::frenetFrame(d1, d2);
    EXPECT_TRUE(orthonormalRightHanded(F, T(10) * tol<T>()));
    EXPECT_TRUE(near(F[0], glm::normalize(d1), tol<T>()));
    EXPECT_GT(glm::dot(F[1], d2), T(0));  // N points to the side the curve bends to
  }
}

// Correction to (1.2.5)/(1.2.6): T x p''/|p''| is along the binormal, with length sin(angle(p', p'')),
// so the notes' "normal" is neither the normal nor unit, and their "binormal" T x N is -N.
TEST(GeometryDouble, NotesFrenetFormulaCorrection) {
  // the parabola (t, t^2, 0) at t = 1: p' = (1, 2, 0), p'' = (0, 2, 0), bending towards +y
  glm::dvec3 d1(1, 2, 0), d2(0, 2, 0);
  glm::dvec3 T = glm::normalize(d1);
  glm::dvec3 trueNormal = glm::normalize(glm::dvec3(-2, 1, 0));  // in the plane, towards the bend
  glm::dvec3 notesNormal = glm::cross(T, glm::normalize(d2));
  glm::dvec3 notesBinormal = glm::cross(T, notesNormal);
  EXPECT_NEAR(glm::dot(notesNormal, trueNormal), 0.0, 1e-15);    // perpendicular to the normal
  EXPECT_NEAR(glm::length(notesNormal), 1 / std::sqrt(5.0), 1e-15);  // sin(angle), not 1
  EXPECT_TRUE(near(glm::normalize(notesBinormal), -trueNormal, 1e-15));
  glm::dmat3 F = ref::frenetFrame(d1, d2);
  EXPECT_TRUE(near(F[1], trueNormal, 1e-15));
  EXPECT_TRUE(near(F[2], glm::dvec3(0, 0, 1), 1e-15));
  EXPECT_TRUE(orthonormalRightHanded(F, 1e-15));
}

// Where the curvature vanishes (a straight piece, an inflection point: p' x p'' = 0; the notes
// define it as p' = 0 and p'' = 0) the fallback must not be parallel to T. The notes' (1.2.7)
// T x (0, 1, 0) is zero for a vertical tangent.
TYPED_TEST(Geometry, FrenetFallbackWithoutCurvatureIsAlwaysAFrame) {
  using T = TypeParam;
  V3<T> up(0, 1, 0);
  EXPECT_EQ(glm::cross(up, up), V3<T>(0));  // the notes' fallback for T = up
  std::vector<std::pair<V3<T>, V3<T>>> cases = {
      {up, V3<T>(0)},                       // vertical straight line
      {up * T(3), up * T(-2)},              // decelerating along it
      {V3<T>(1, 2, 3), V3<T>(2, 4, 6)},     // p'' parallel to p'
      {V3<T>(1, 0, 0), V3<T>(0)},           // inflection of y = x^3 at 0
      {V3<T>(0), V3<T>(0, 0, 5)},           // stationary point: T from p''
      {V3<T>(0), V3<T>(0)},                 // nothing at all
      {V3<T>(T(0.1), 1, 0), V3<T>(T(1e-7), 0, 0)},
  };
  for (auto [d1, d2] : cases) {
    M3<T> F = ref::frenetFrame(d1, d2);
    EXPECT_TRUE(sbtest::finite(F));
    EXPECT_TRUE(orthonormalRightHanded(F, T(10) * tol<T>())) << sbtest::str(d1) << sbtest::str(d2);
  }
  M3<T> vertical = ref::frenetFrame(up, V3<T>(0));
  EXPECT_EQ(vertical[0], up);
  EXPECT_TRUE(near(ref::frenetFrame(V3<T>(0), V3<T>(0, 0, 5))[0], V3<T>(0, 0, 1), T(0)));
  // horizontal line: N is the y axis
  EXPECT_TRUE(near(ref::frenetFrame(V3<T>(2, 0, 0), V3<T>(0))[1], up, T(0)));
}

// ---- finite-difference tangents (1.2.8 to 1.2.11, corrected) -------------------------------

// Correction to (1.2.11): p1 = p2 = p(t + delta/2) makes p2 - p1 = 0 and the tangent 0/0.
// Central differences sample t - delta/2 and t + delta/2; exact for a parabola.
TEST(GeometryDouble, NotesCentralDifferenceCorrection) {
  auto p = [](double t) { return glm::dvec3(t, t * t, 0); };
  double t = 0.8, delta = 0.1;
  glm::dvec3 p1 = p(t + delta / 2), p2 = p(t + delta / 2);  // as printed
  glm::dvec3 notes = (p2 - p1) / glm::length(p2 - p1);
  EXPECT_TRUE(std::isnan(notes.x));
  glm::dvec3 exact = glm::normalize(glm::dvec3(1, 2 * t, 0));
  EXPECT_TRUE(near(ref::tangentCentral(p(t - delta / 2), p(t + delta / 2)), exact, 1e-14));
  EXPECT_EQ(ref::tangentCentral(p1, p2), glm::dvec3(0));  // and the notes' inputs give 0, not NaN
}

TEST(GeometryDouble, FiniteDifferenceOrders) {
  auto p = [](double t) { return glm::dvec3(std::cos(t), std::sin(2 * t), t * t * t); };
  double t = 0.6;
  glm::dvec3 exact = glm::normalize(glm::dvec3(-std::sin(t), 2 * std::cos(2 * t), 3 * t * t));
  auto ef = [&](double h) { return glm::length(ref::tangentForward(p(t), p(t + h)) - exact); };
  auto eb = [&](double h) { return glm::length(ref::tangentBackward(p(t - h), p(t)) - exact); };
  auto ec = [&](double h) { return glm::length(ref::tangentCentral(p(t - h), p(t + h)) - exact); };
  EXPECT_NEAR(ef(0.002) / ef(0.001), 2.0, 0.05);
  EXPECT_NEAR(eb(0.002) / eb(0.001), 2.0, 0.05);
  EXPECT_NEAR(ec(0.002) / ec(0.001), 4.0, 0.05);
  EXPECT_LT(ec(0.001), ef(0.001) / 100);
}

TYPED_TEST(Geometry, CentralDerivativesAreExactForLowDegree) {
  using T = TypeParam;
  auto p = [](T t) { return V3<T>(t * t, T(3) * t - T(1), t * t * t); };
  T t = T(0.5), h = T(0.125);
  EXPECT_TRUE(near(ref::derivativeCentral(p(t - h), p(t + h), h), V3<T>(2 * t, 3, 3 * t * t + h * h), T(10) * tol<T>()));
  EXPECT_TRUE(near(ref::secondDerivativeCentral(p(t - h), p(t), p(t + h), h), V3<T>(2, 0, 6 * t), T(100) * tol<T>()));
  // and they feed the Frenet frame of the curve
  M3<T> F = ref::frenetFrame(ref::derivativeCentral(p(t - h), p(t + h), h),
                             ref::secondDerivativeCentral(p(t - h), p(t), p(t + h), h));
  EXPECT_TRUE(orthonormalRightHanded(F, T(10) * tol<T>()));
}

TYPED_TEST(Geometry, FiniteDifferencesOfCoincidentPointsAreFinite) {
  using T = TypeParam;
  V3<T> a(1, 2, 3);
  EXPECT_EQ(ref::tangentForward(a, a), V3<T>(0));
  EXPECT_EQ(ref::tangentBackward(a, a), V3<T>(0));
  EXPECT_EQ(ref::tangentCentral(a, a), V3<T>(0));
  EXPECT_TRUE(sbtest::finite(ref::derivativeCentral(a, a + T(1), T(0))));
  EXPECT_TRUE(sbtest::finite(ref::secondDerivativeCentral(a, a, a + T(1), T(0))));
}

// ---- rotation-minimising frames ------------------------------------------------------------

TYPED_TEST(Geometry, RmfStepKeepsTheFrameOrthonormal) {
  using T = TypeParam;
  Helix hx;
  int n = 400;
  double dt = 0.02;
  V3<T> r = V3<T>(hx.normal(0));
  for (int i = 0; i < n; ++i) {
    double t0 = i * dt, t1 = (i + 1) * dt;
    r = ref::rmfStep(V3<T>(hx.p(t0)), V3<T>(hx.tangent(t0)), r, V3<T>(hx.p(t1)), V3<T>(hx.tangent(t1)));
    EXPECT_TRUE(nearScalar(glm::length(r), T(1), T(20) * tol<T>()));
    EXPECT_TRUE(nearScalar(glm::dot(r, V3<T>(hx.tangent(t1))), T(0), T(50) * tol<T>()));
    EXPECT_TRUE(orthonormalRightHanded(ref::rmfFrame(V3<T>(hx.tangent(t1)), r), T(100) * tol<T>()));
  }
}

// The RMF has no twist about the tangent: the helix's Frenet frame turns about T at the rate of
// its torsion c / (a^2 + c^2) per arc length; the RMF's r must turn by the negative of that
// relative to N, and its own angular velocity has no component along T.
TEST(GeometryDouble, RmfStepHasNoTwistWhereFrenetDoes) {
  Helix hx;
  double dt = 0.001, length = 0;
  glm::dvec3 r = hx.normal(0);
  int n = 3000;
  for (int i = 0; i < n; ++i) {
    double t0 = i * dt, t1 = (i + 1) * dt;
    glm::dvec3 r1 = ref::rmfStep(hx.p(t0), hx.tangent(t0), r, hx.p(t1), hx.tangent(t1));
    glm::dvec3 s0 = glm::cross(hx.tangent(t0), r);
    // a twist would show at first order (torsion * ds = 2.4e-4 per step for the Frenet frame)
    EXPECT_NEAR(glm::dot(r1 - r, s0), 0.0, dt * dt);  // no rotation about T, to O(dt^2)
    length += glm::length(hx.p(t1) - hx.p(t0));
    r = r1;
  }
  double t = n * dt;
  double torsion = hx.c / (hx.a * hx.a + hx.c * hx.c);
  double angle = std::atan2(glm::dot(glm::cross(hx.normal(t), r), hx.tangent(t)), glm::dot(hx.normal(t), r));
  EXPECT_NEAR(angle, -torsion * length, 1e-5);  // the Frenet frame twisted, the RMF did not
}

// Across the inflection of y = x^3 the Frenet normal flips; the RMF moves on smoothly.
TEST(GeometryDouble, RmfDoesNotFlipAtAnInflection) {
  auto p = [](double x) { return glm::dvec3(x, x * x * x, 0); };
  auto d1 = [](double x) { return glm::dvec3(1, 3 * x * x, 0); };
  auto d2 = [](double x) { return glm::dvec3(0, 6 * x, 0); };
  double x0 = -0.5, dx = 0.01;
  glm::dvec3 r = ref::frenetFrame(d1(x0), d2(x0))[1];
  for (int i = 0; i < 100; ++i) {
    double a = x0 + i * dx, b = a + dx;
    glm::dvec3 r1 = ref::rmfStep(p(a), glm::normalize(d1(a)), r, p(b), glm::normalize(d1(b)));
    EXPECT_GT(glm::dot(r1, r), 0.99);  // moves on smoothly
    r = r1;
  }
  glm::dvec3 frenetBefore = ref::frenetFrame(d1(-0.5), d2(-0.5))[1];
  glm::dvec3 frenetAfter = ref::frenetFrame(d1(0.5), d2(0.5))[1];
  EXPECT_LT(glm::dot(frenetBefore, frenetAfter), -0.5);  // flipped to the other side of the curve
  // T is the same at x = -0.5 and 0.5, so the RMF comes back to where it started, while the
  // Frenet normal has swapped sides
  EXPECT_TRUE(near(r, frenetBefore, 1e-9));
  EXPECT_NEAR(glm::dot(r, frenetAfter), -1.0, 1e-9);
}

TYPED_TEST(Geometry, RmfStepDegenerateInputsAreFinite) {
  using T = TypeParam;
  V3<T> x(1, 2, 3), t(0, 0, 1), r(1, 0, 0);
  EXPECT_EQ(ref::rmfStep(x, t, r, x, t), r);  // no move, same tangent: same frame
  EXPECT_TRUE(sbtest::finite(ref::rmfStep(x, t, r, x, -t)));
  EXPECT_TRUE(sbtest::finite(ref::rmfStep(x, V3<T>(0), V3<T>(0), x + T(1), V3<T>(0))));
}
