// Tests of harness/reference/shadebook/lighting: hand-worked values from the notes, GLM's
// reflect, OpenGL 2.1's lighting equation written out independently, and properties.
#include "shadebook/common/constants.hpp"
#include "shadebook/lighting/attenuation.hpp"
#include "shadebook/lighting/blinn_phong.hpp"
#include "shadebook/lighting/lambert.hpp"
#include "shadebook/lighting/light_vector.hpp"
#include "shadebook/lighting/phong.hpp"
#include "shadebook/lighting/phong_model.hpp"
#include "support.hpp"

namespace ref = shadebook::ref;
using sbtest::near;
using sbtest::nearScalar;
using sbtest::tol;

template <typename T>
class Lighting : public ::testing::Test {};
TYPED_TEST_SUITE(Lighting, sbtest::Scalars);

namespace {

using sbtest::V3;
using sbtest::V4;


// a unit vector at angle theta from +z in the xz-plane
template <typename T>
V3<T> tilt(T theta) {
  return V3<T>(std::sin(theta), T(0), std::cos(theta));
}

// hemisphere integral of f(L) <N, L> with N = +z, midpoint rule in (theta, phi)
double hemisphere(const std::function<double(glm::dvec3)>& f) {
  const int nt = 2000, np = 64;
  double sum = 0, dt = ref::SB_HALF_PI / nt, dp = ref::SB_TWO_PI / np;
  for (int i = 0; i < nt; ++i) {
    double th = (i + 0.5) * dt;
    for (int j = 0; j < np; ++j) {
      double ph = (j + 0.5) * dp;
      glm::dvec3 L(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
      sum += f(L) * std::cos(th) * std::sin(th) * dt * dp;
    }
  }
  return sum;
}

}  // namespace

// ---- Lambert (3.2.3) -----------------------------------------------------------------------

TYPED_TEST(Lighting, LambertHandValues) {
  using T = TypeParam;
  V3<T> N(0, 0, 1);
  EXPECT_EQ(ref::lambert(N, N), T(1));
  EXPECT_TRUE(nearScalar(ref::lambert(N, tilt(T(ref::SB_PI / 3))), T(0.5), tol<T>()));
  EXPECT_EQ(ref::lambert(N, -N), T(0));
  EXPECT_EQ(ref::lambert(N, tilt(T(2))), T(0));
  EXPECT_EQ(ref::lambert(V3<T>(0), N), T(0));
}

// ---- Phong (3.2.5, 3.2.6) ------------------------------------------------------------------

TYPED_TEST(Lighting, ReflectedLightIsTwoNLNMinusLAndGlmReflectOfMinusL) {
  using T = TypeParam;
  sbtest::Rng rng;
  for (int i = 0; i < 200; ++i) {
    V3<T> N = rng.unit3<T>(), L = rng.unit3<T>();
    V3<T> R = T(2) * glm::dot(N, L) * N - L;  // (3.2.6)
    EXPECT_TRUE(near(ref::reflectedLight(N, L), R, T(4) * tol<T>()));
    EXPECT_TRUE(near(ref::reflectedLight(N, L), glm::reflect(-L, N), T(0)));
  }
}

// Correction to 3.2.6: "R equals reflect(L, N) in GLSL" is wrong; reflect(L, N) = -R.
TYPED_TEST(Lighting, NotesReflectCorrection) {
  using T = TypeParam;
  V3<T> N(0, 0, 1), L = tilt(T(0.5));
  V3<T> R = T(2) * glm::dot(N, L) * N - L;
  EXPECT_TRUE(near(glm::reflect(L, N), -R, tol<T>()));
  EXPECT_FALSE(near(glm::reflect(L, N), R, T(0.1)));
  EXPECT_TRUE(near(ref::reflectedLight(N, L), R, tol<T>()));
  // a viewer on the mirror direction sees the full highlight with R, none with the notes' vector
  EXPECT_TRUE(nearScalar(ref::phong(N, L, R, T(32)), T(1), T(100) * tol<T>()));
  EXPECT_LT(std::pow(std::max(glm::dot(glm::reflect(L, N), R), T(0)), T(32)), T(1e-6));
}

TYPED_TEST(Lighting, PhongHandValues) {
  using T = TypeParam;
  V3<T> N(0, 0, 1), L = tilt(T(0.4));
  V3<T> R = tilt(T(-0.4));
  EXPECT_TRUE(nearScalar(ref::phong(N, L, R, T(10)), T(1), T(100) * tol<T>()));
  // V 0.3 rad away from R: cos(0.3)^s
  V3<T> V = tilt(T(-0.1));
  EXPECT_TRUE(nearScalar(ref::phong(N, L, V, T(8)), std::pow(std::cos(T(0.3)), T(8)), T(10) * tol<T>()));
  EXPECT_TRUE(nearScalar(ref::phong(N, L, V, T(1)), std::cos(T(0.3)), T(10) * tol<T>()));
  EXPECT_EQ(ref::phong(N, L, V, T(0)), T(1));  // shininess 0: no falloff on the lit side
}

TYPED_TEST(Lighting, SpecularIsZeroWhenTheLightIsBehind) {
  using T = TypeParam;
  V3<T> N(0, 0, 1), L = tilt(T(2.0));  // dot(N, L) < 0
  V3<T> R = glm::reflect(-L, N);
  EXPECT_EQ(ref::phong(N, L, R, T(4)), T(0));       // even though V = R
  EXPECT_EQ(ref::blinnPhong(N, L, L, T(4)), T(0));  // even though H = L
  EXPECT_EQ(ref::phong(N, V3<T>(1, 0, 0), N, T(0)), T(0));  // grazing, shininess 0
}

TYPED_TEST(Lighting, SpecularIsFiniteEverywhere) {
  using T = TypeParam;
  sbtest::Rng rng;
  for (int i = 0; i < 500; ++i) {
    V3<T> N = rng.unit3<T>(), L = rng.unit3<T>(), V = rng.unit3<T>();
    for (T s : {T(0), T(1), T(128)}) {
      T p = ref::phong(N, L, V, s), b = ref::blinnPhong(N, L, V, s), bn = ref::blinnPhongNormalized(N, L, V, s);
      EXPECT_TRUE(sbtest::finite(p) && sbtest::finite(b) && sbtest::finite(bn));
      EXPECT_GE(p, T(0));
      EXPECT_LE(p, T(1) + tol<T>());
      EXPECT_GE(b, T(0));
      EXPECT_LE(b, T(1) + tol<T>());
    }
    EXPECT_TRUE(sbtest::finite(ref::blinnPhong(N, L, -L, T(16))));
  }
}

// ---- Blinn-Phong (3.2.8, 3.2.9) ------------------------------------------------------------

TYPED_TEST(Lighting, BlinnPhongHandValues) {
  using T = TypeParam;
  V3<T> N(0, 0, 1);
  EXPECT_TRUE(near(ref::halfway(tilt(T(0.6)), tilt(T(-0.2))), tilt(T(0.2)), tol<T>()));
  EXPECT_EQ(ref::halfway(N, -N), V3<T>(0));
  EXPECT_TRUE(nearScalar(ref::blinnPhong(N, N, N, T(50)), T(1), tol<T>()));
  // L at 0.6, V at -0.2: H at 0.2 from N
  EXPECT_TRUE(nearScalar(ref::blinnPhong(N, tilt(T(0.6)), tilt(T(-0.2)), T(16)), std::pow(std::cos(T(0.2)), T(16)),
                         T(10) * tol<T>()));
  EXPECT_EQ(ref::blinnPhong(N, tilt(T(0.5)), -tilt(T(0.5)), T(16)), T(0));  // V = -L: no H
}

TYPED_TEST(Lighting, BlinnPhongWithTheHalfwayVectorGiven) {
  using T = TypeParam;
  V3<T> N(0, 0, 1);
  // H at 0.2 from N gives cos(0.2)^16, whatever L and V made it, while L is on the lit side
  EXPECT_TRUE(nearScalar(ref::blinnPhongHalfway(N, tilt(T(0.6)), tilt(T(0.2)), T(16)), std::pow(std::cos(T(0.2)), T(16)),
                         T(10) * tol<T>()));
  EXPECT_EQ(ref::blinnPhongHalfway(N, tilt(T(2.0)), N, T(16)), T(0));  // light behind: 0 even though H = N
  EXPECT_EQ(ref::blinnPhongHalfway(N, N, tilt(T(0.4)), T(0)), T(1));  // shininess 0 on the lit side
  // sb_blinnPhong is exactly sb_blinnPhongHalfway of sb_halfway(L, V)
  sbtest::Rng rng;
  for (int i = 0; i < 200; ++i) {
    V3<T> n = rng.unit3<T>(), L = rng.unit3<T>(), V = rng.unit3<T>();
    EXPECT_EQ(ref::blinnPhong(n, L, V, T(12)), ref::blinnPhongHalfway(n, L, ref::halfway(L, V), T(12)));
  }
}

TEST(LightingDouble, NormalizedBlinnPhongConservesEnergyAtNormalIncidence) {
  glm::dvec3 N(0, 0, 1);
  for (double s : {0.0, 1.0, 4.0, 10.0, 60.0}) {
    double e = hemisphere([&](glm::dvec3 L) { return ref::blinnPhongNormalized(N, L, N, s); });
    EXPECT_NEAR(e, 1.0, 2e-4) << "shininess " << s;
    double approx = (s + 8) / (8 * ref::SB_PI);
    EXPECT_GE(approx, ref::blinnPhongNormalization(s) - 1e-15);             // the approximation is brighter
    EXPECT_LE(approx, 1.08 * ref::blinnPhongNormalization(s)) << s;        // by at most 8%
  }
  EXPECT_NEAR(ref::blinnPhongNormalization(0.0), ref::SB_INV_PI, 1e-15);  // Lambert's 1/pi
  // Below the domain the formula's denominator s + 2^(-s/2) vanishes near s = -2 (NaN or Inf, found
  // on the GPU by shadebook check's off-domain value -2): shadebook takes a negative exponent as 0.
  for (double s : {-2.0, -1.9, -1e30})
    EXPECT_EQ(ref::blinnPhongNormalization(s), ref::blinnPhongNormalization(0.0)) << s;
  EXPECT_EQ(ref::blinnPhongNormalization(-2.0f), ref::blinnPhongNormalization(0.0f));
}

TEST(LightingDouble, NormalizedBlinnPhongNeverReflectsMoreThanItReceives) {
  glm::dvec3 N(0, 0, 1);
  for (double theta : {0.3, 0.8, 1.3}) {
    glm::dvec3 V(std::sin(theta), 0, std::cos(theta));
    for (double s : {1.0, 10.0, 60.0}) {
      double e = hemisphere([&](glm::dvec3 L) { return ref::blinnPhongNormalized(N, L, V, s); });
      EXPECT_LT(e, 1.0 + 1e-3) << theta << " " << s;
      EXPECT_GT(e, 0.0) << theta << " " << s;
    }
  }
}

// ---- attenuation and spot (3.1.1, 3.1.2) ---------------------------------------------------

TYPED_TEST(Lighting, AttenuationHandValues) {
  using T = TypeParam;
  EXPECT_EQ(ref::attenuation(T(0), T(4), T(7), T(9)), T(0.25));  // 1/kc at d = 0
  EXPECT_TRUE(nearScalar(ref::attenuation(T(3), T(1), T(2), T(0.5)), T(1) / T(11.5), tol<T>()));
  EXPECT_EQ(ref::attenuation(T(2), T(1), T(0), T(0)), T(1));
  sbtest::Rng rng;
  for (int i = 0; i < 200; ++i) {
    T kc = T(rng.uniform(0.1, 10)), kl = T(rng.uniform(0, 10)), kq = T(rng.uniform(0, 10));
    EXPECT_TRUE(nearScalar(ref::attenuation(T(0), kc, kl, kq), T(1) / kc, tol<T>()));
    T d = T(rng.uniform(0, 1000));
    EXPECT_LE(ref::attenuation(d + T(1), kc, kl, kq), ref::attenuation(d, kc, kl, kq));
  }
}

TYPED_TEST(Lighting, AttenuationWithZeroCoefficientsIsFinite) {
  using T = TypeParam;
  EXPECT_EQ(ref::attenuation(T(0), T(0), T(0), T(0)), T(1) / T(ref::SB_EPSILON));
  EXPECT_EQ(ref::attenuation(T(5), T(0), T(0), T(0)), T(1) / T(ref::SB_EPSILON));
  EXPECT_TRUE(sbtest::finite(ref::attenuation(T(0), T(0), T(3), T(3))));
  EXPECT_TRUE(nearScalar(ref::attenuation(T(2), T(0), T(0), T(1)), T(0.25), tol<T>()));  // pure inverse square
}

TYPED_TEST(Lighting, SpotFactorIsTheNotesNumerator) {
  using T = TypeParam;
  V3<T> R(0, 0, -1);  // the spot points down -z
  V3<T> onAxis(0, 0, 1);  // the point lies straight below the light: L points back up
  EXPECT_TRUE(nearScalar(ref::spotFactor(onAxis, R, T(20)), T(1), tol<T>()));
  // L 0.5 rad off the axis: max(<-R, L>, 0)^p = cos(0.5)^p
  V3<T> off = tilt(T(0.5));
  EXPECT_TRUE(nearScalar(ref::spotFactor(off, R, T(5)), std::pow(std::cos(T(0.5)), T(5)), T(10) * tol<T>()));
  EXPECT_EQ(ref::spotFactor(-onAxis, R, T(5)), T(0));  // behind the spot
  EXPECT_EQ(ref::spotFactor(-onAxis, R, T(0.01)), T(0));  // even for a tiny exponent
  EXPECT_EQ(ref::spotFactor(-onAxis, R, T(0)), T(1));      // exponent 0: uniform
}

TYPED_TEST(Lighting, SpotFactorWithCutoffIsZeroOutsideTheCone) {
  using T = TypeParam;
  V3<T> R(0, 0, -1);
  T cosCutoff = std::cos(T(0.4));
  EXPECT_EQ(ref::spotFactor(tilt(T(0.5)), R, T(5), cosCutoff), T(0));
  EXPECT_EQ(ref::spotFactor(tilt(T(0.3)), R, T(5), cosCutoff), ref::spotFactor(tilt(T(0.3)), R, T(5)));
  EXPECT_EQ(ref::spotFactor(tilt(T(2.5)), R, T(5), T(-1)), T(1));  // 180 degree cutoff: no spot light
  EXPECT_EQ(ref::spotFactor(-tilt(T(0.3)), R, T(5), T(-0.5)), T(0));
}

TYPED_TEST(Lighting, WindowedFalloffReachesZeroAtTheRadius) {
  using T = TypeParam;
  EXPECT_EQ(ref::windowedFalloff(T(0), T(10)), T(1));
  EXPECT_EQ(ref::windowedFalloff(T(10), T(10)), T(0));
  EXPECT_EQ(ref::windowedFalloff(T(25), T(10)), T(0));
  EXPECT_LT(ref::windowedFalloff(T(9.99), T(10)), T(1e-5));  // continuous at the radius
  // well inside the radius it is the inverse-square law 1 / (d^2 + 1)
  EXPECT_TRUE(nearScalar(ref::windowedFalloff(T(2), T(1000)), T(0.2), T(1e-6)));
  // hand value: d = 5, r = 10: (1 - 1/16)^2 / 26
  EXPECT_TRUE(nearScalar(ref::windowedFalloff(T(5), T(10)), T(225) / T(256) / T(26), tol<T>()));
  EXPECT_EQ(ref::windowedFalloff(T(1), T(0)), T(0));
  EXPECT_TRUE(sbtest::finite(ref::windowedFalloff(T(1e30), T(1e-30))));
  T prev = 2;
  for (int i = 0; i <= 100; ++i) {
    T f = ref::windowedFalloff(T(i) / T(10), T(10));
    EXPECT_LE(f, prev);
    prev = f;
  }
}

// ---- light and view vectors (3.1.3, 3.2.4, 3.2.7) ------------------------------------------

TYPED_TEST(Lighting, LightVectorForPointAndDirectionalLights) {
  using T = TypeParam;
  V3<T> v(1, 2, -5);
  V4<T> point(4, 6, 7, 1);
  EXPECT_TRUE(near(ref::lightVector(point, v), glm::normalize(V3<T>(3, 4, 12)), tol<T>()));  // (3.2.4)
  EXPECT_TRUE(nearScalar(ref::lightDistance(point, v), T(13), T(10) * tol<T>()));
  EXPECT_TRUE(near(ref::lightVector(V4<T>(8, 12, 14, 2), v), glm::normalize(V3<T>(3, 4, 12)), tol<T>()));  // w = 2
  V4<T> sun(0, 3, 4, 0);
  EXPECT_TRUE(ref::isDirectional(sun));
  EXPECT_FALSE(ref::isDirectional(point));
  EXPECT_TRUE(near(ref::lightVector(sun, v), V3<T>(0, T(0.6), T(0.8)), tol<T>()));
  EXPECT_TRUE(near(ref::lightVector(sun, V3<T>(100, -40, 3)), V3<T>(0, T(0.6), T(0.8)), tol<T>()));
  EXPECT_EQ(ref::lightDistance(sun, v), T(0));
  EXPECT_EQ(ref::lightVector(V4<T>(v, 1), v), V3<T>(0));  // light at the point
}

// Correction to 3.2.7: V = -(-v)/|-v| = v/|v| points from the eye to the surface; V is -v/|v|.
TYPED_TEST(Lighting, NotesViewVectorCorrection) {
  using T = TypeParam;
  V3<T> v(0, 0, -5);  // a point in front of the eye (OpenGL looks down -z)
  V3<T> notes = -(-v) / glm::length(-v);
  EXPECT_TRUE(near(notes, V3<T>(0, 0, -1), T(0)));  // away from the eye
  EXPECT_TRUE(near(ref::viewVector(v), V3<T>(0, 0, 1), T(0)));  // towards the eye at the origin
  // with the notes' V a mirror-like highlight straight back at the eye vanishes
  V3<T> N(0, 0, 1);
  EXPECT_TRUE(nearScalar(ref::phong(N, N, ref::viewVector(v), T(10)), T(1), tol<T>()));
  EXPECT_EQ(ref::phong(N, N, notes, T(10)), T(0));
  EXPECT_EQ(ref::viewVector(V3<T>(0)), V3<T>(0, 0, 1));
}

// ---- the whole Phong equation (3.2.1 to 3.2.9) ---------------------------------------------

namespace {

template <typename T>
ref::Light<T> randomLight(sbtest::Rng& rng, bool directional) {
  ref::Light<T> l;
  l.position = V4<T>(rng.vec3<T>(-10, 10), directional ? T(0) : T(rng.uniform(0.5, 2)));
  l.ambient = V4<T>(rng.vec3<T>(0, 1), 1);
  l.diffuse = V4<T>(rng.vec3<T>(0, 1), 1);
  l.specular = V4<T>(rng.vec3<T>(0, 1), 1);
  l.spotDirection = rng.unit3<T>();
  l.spotExponent = T(rng.uniform(0, 10));
  l.spotCosCutoff = rng.uniform(0, 1) < 0.5 ? T(-1) : T(rng.uniform(-1, 1));
  l.constantAttenuation = T(rng.uniform(0.1, 2));
  l.linearAttenuation = T(rng.uniform(0, 1));
  l.quadraticAttenuation = T(rng.uniform(0, 0.5));
  return l;
}

template <typename T>
ref::Material<T> randomMaterial(sbtest::Rng& rng) {
  ref::Material<T> m;
  m.emission = V4<T>(rng.vec3<T>(0, 0.2), 1);
  m.ambient = V4<T>(rng.vec3<T>(0, 1), 1);
  m.diffuse = V4<T>(rng.vec3<T>(0, 1), T(rng.uniform(0, 1)));
  m.specular = V4<T>(rng.vec3<T>(0, 1), 1);
  m.shininess = T(rng.uniform(1, 100));
  return m;
}

// OpenGL 2.1 §2.14.1, equation (2.4), with a local viewer, written out on its own:
// c = e + a_m a_s + sum att spot (a_m a_l + (n . VP) d_m d_l + f (n . h)^s s_m s_l)
glm::dvec3 openGL21(const ref::Light<double>& l, const ref::Material<double>& m, glm::dvec4 as, glm::dvec3 v,
                    glm::dvec3 n, bool blinn) {
  glm::dvec3 P = l.position.w == 0 ? glm::dvec3(l.position) : glm::dvec3(l.position) / l.position.w;
  glm::dvec3 VP = l.position.w == 0 ? glm::normalize(P) : glm::normalize(P - v);
  double d = glm::length(P - v);
  double att = l.position.w == 0 ? 1.0 : 1.0 / (l.constantAttenuation + l.linearAttenuation * d + l.quadraticAttenuation * d * d);
  double spot = 1;
  if (l.spotCosCutoff != -1) {
    double c = glm::dot(-VP, l.spotDirection);
    spot = c < l.spotCosCutoff ? 0.0 : std::pow(std::max(c, 0.0), l.spotExponent);
  }
  double nvp = std::max(glm::dot(n, VP), 0.0);
  double f = nvp > 0 ? 1.0 : 0.0;
  glm::dvec3 eye = glm::normalize(-v);
  double specBase = blinn ? glm::dot(n, glm::normalize(VP + eye)) : glm::dot(2 * glm::dot(n, VP) * n - VP, eye);
  double spec = f * std::pow(std::max(specBase, 0.0), m.shininess);
  glm::dvec3 lightPart = glm::dvec3(m.ambient) * glm::dvec3(l.ambient) + nvp * glm::dvec3(m.diffuse) * glm::dvec3(l.diffuse) +
                         spec * glm::dvec3(m.specular) * glm::dvec3(l.specular);
  return glm::dvec3(m.emission) + glm::dvec3(m.ambient) * glm::dvec3(as) + att * spot * lightPart;
}

}  // namespace

TEST(LightingDouble, ShadeMatchesOpenGL21Equation) {
  sbtest::Rng rng;
  for (int i = 0; i < 1000; ++i) {
    bool directional = i % 3 == 0;
    auto l = randomLight<double>(rng, directional);
    auto m = randomMaterial<double>(rng);
    glm::dvec4 as(rng.vec3<double>(0, 1), 1);
    glm::dvec3 v = rng.vec3<double>(-10, 10), n = rng.unit3<double>();
    glm::dvec4 blinn = ref::blinnPhongShade(l, m, as, v, n);
    glm::dvec4 phong = ref::phongShade(l, m, as, v, n);
    EXPECT_TRUE(near(glm::dvec3(blinn), openGL21(l, m, as, v, n, true), 1e-12));
    EXPECT_TRUE(near(glm::dvec3(phong), openGL21(l, m, as, v, n, false), 1e-12));
    EXPECT_EQ(blinn.a, m.diffuse.a);  // OpenGL: the alpha is the material's diffuse alpha
    EXPECT_EQ(phong.a, m.diffuse.a);
    EXPECT_TRUE(near(glm::dvec3(phong) - glm::dvec3(m.emission) - glm::dvec3(as) * glm::dvec3(m.ambient),
                     ref::phongLight(l, m, v, n), 1e-12));
  }
}

TYPED_TEST(Lighting, ShadeHandValue) {
  using T = TypeParam;
  ref::Light<T> l;
  l.position = V4<T>(0, 0, 0, 1);  // a point light at the eye
  l.ambient = V4<T>(T(0.5), T(0.5), T(0.5), 1);
  l.diffuse = V4<T>(1);
  l.specular = V4<T>(1);
  l.constantAttenuation = 1;
  l.linearAttenuation = T(0.5);  // d = 2: 1 / (1 + 1) = 0.5
  ref::Material<T> m;
  m.emission = V4<T>(0);
  m.ambient = V4<T>(T(0.2), T(0.4), T(0.6), 1);
  m.diffuse = V4<T>(T(0.5), T(0.5), T(0.5), T(0.25));
  m.specular = V4<T>(T(0.1), T(0.1), T(0.1), 1);
  m.shininess = 20;
  V4<T> as(T(0.1), T(0.1), T(0.1), 1);
  // the surface faces the eye at distance 2: <N, L> = 1, R = V, H = N
  V4<T> c = ref::phongShade(l, m, as, V3<T>(0, 0, -2), V3<T>(0, 0, 1));
  // rgb = A_s A_m + 0.5 (A_l A_m + D_l D_m + S_l S_m)
  V3<T> expected = V3<T>(as) * V3<T>(m.ambient) +
                   T(0.5) * (V3<T>(T(0.5)) * V3<T>(m.ambient) + V3<T>(T(0.5)) + V3<T>(T(0.1)));
  EXPECT_TRUE(near(V3<T>(c), expected, T(10) * tol<T>()));
  EXPECT_EQ(c.a, T(0.25));
  EXPECT_TRUE(near(ref::blinnPhongShade(l, m, as, V3<T>(0, 0, -2), V3<T>(0, 0, 1)), c, T(10) * tol<T>()));
}

// Correction to 3.2.2: A_s is not gl_FrontLightModelProduct.sceneColor, which already is
// e_cm + A_s A_m; the notes' A_s A_m would apply the material's ambient twice.
TYPED_TEST(Lighting, NotesAmbientCorrection) {
  using T = TypeParam;
  ref::Light<T> l;
  l.ambient = V4<T>(0);
  l.diffuse = V4<T>(0);
  l.specular = V4<T>(0);
  ref::Material<T> m;
  m.ambient = V4<T>(T(0.5), T(0.5), T(0.5), 1);
  V4<T> sceneAmbient(T(0.2), T(0.2), T(0.2), 1);
  V3<T> sceneColor = V3<T>(m.emission) + V3<T>(sceneAmbient) * V3<T>(m.ambient);  // = 0.1
  V3<T> notes = sceneColor * V3<T>(m.ambient);  // 0.05: material applied twice
  V3<T> ours(ref::phongShade(l, m, sceneAmbient, V3<T>(0, 0, -1), V3<T>(0, 0, 1)));
  EXPECT_TRUE(near(ours, sceneColor, tol<T>()));
  EXPECT_FALSE(near(ours, notes, T(0.01)));
}

TYPED_TEST(Lighting, ShadeIsFiniteOnDegenerateInputs) {
  using T = TypeParam;
  sbtest::Rng rng;
  for (int i = 0; i < 100; ++i) {
    auto l = randomLight<T>(rng, i % 2 == 0);
    auto m = randomMaterial<T>(rng);
    V4<T> as(rng.vec3<T>(0, 1), 1);
    l.constantAttenuation = l.linearAttenuation = l.quadraticAttenuation = 0;  // all zero
    m.shininess = i % 4 == 0 ? T(0) : m.shininess;
    V3<T> v = rng.vec3<T>(-10, 10);
    for (V3<T> n : {rng.unit3<T>(), V3<T>(0), V3<T>(3, 0, 0)}) {
      for (V3<T> p : {v, V3<T>(0), V3<T>(l.position) / (l.position.w == T(0) ? T(1) : l.position.w)}) {
        EXPECT_TRUE(sbtest::finite(ref::phongShade(l, m, as, p, n)));
        EXPECT_TRUE(sbtest::finite(ref::blinnPhongShade(l, m, as, p, n)));
      }
    }
  }
}

TYPED_TEST(Lighting, ShadeNormalisesTheNormal) {
  using T = TypeParam;
  sbtest::Rng rng;
  auto l = randomLight<T>(rng, false);
  auto m = randomMaterial<T>(rng);
  V3<T> v(1, 2, -6), n = rng.unit3<T>();
  EXPECT_TRUE(near(ref::phongLight(l, m, v, n * T(5)), ref::phongLight(l, m, v, n), T(10) * tol<T>()));
  // a zero normal lights only the light's ambient term
  V3<T> ambientOnly = ref::attenuation(ref::lightDistance(l.position, v), l.constantAttenuation, l.linearAttenuation,
                                       l.quadraticAttenuation) *
                      ref::spotFactor(ref::lightVector(l.position, v), l.spotDirection, l.spotExponent, l.spotCosCutoff) *
                      V3<T>(l.ambient) * V3<T>(m.ambient);
  EXPECT_TRUE(near(ref::phongLight(l, m, v, V3<T>(0)), ambientOnly, T(10) * tol<T>()));
}
