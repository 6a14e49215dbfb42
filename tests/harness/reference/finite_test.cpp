// No NaN or Inf comes out of shadebook for finite input: every public reference, on all-zero
// input, on equal and opposite arguments, and on random moderate values (far off the domains).
#include "shadebook/ref.hpp"
#include "support.hpp"

namespace ref = shadebook::ref;

template <typename T>
class Finite : public ::testing::Test {};
TYPED_TEST_SUITE(Finite, sbtest::Scalars);

namespace {

template <typename T>
struct Inputs {
  T s0, s1, s2, s3;
  glm::vec<2, T> a2, b2, c2, d2;
  glm::vec<3, T> a3, b3, c3, d3, e3, f3;
  glm::vec<4, T> a4, b4, c4, d4;
  glm::mat<3, 3, T> m3;
  glm::mat<4, 4, T> m4;
};

template <typename T>
void expectAllFinite(const Inputs<T>& in) {
  using sbtest::finite;
  const auto& [s0, s1, s2, s3, a2, b2, c2, d2, a3, b3, c3, d3, e3, f3, a4, b4, c4, d4, m3, m4] = in;
  // common
  EXPECT_TRUE(finite(ref::safeNormalize(a2, b2)) && finite(ref::safeNormalize(a3, b3)) && finite(ref::safeNormalize(a4, b4)));
  EXPECT_TRUE(finite(ref::safeAtan(s0, s1)));
  EXPECT_TRUE(finite(ref::safePow(std::abs(s0), std::abs(s1))));
  // transform
  EXPECT_TRUE(finite(ref::rotateX(s0)) && finite(ref::rotateY(s0)) && finite(ref::rotateZ(s0)) && finite(ref::rotateAxis(a3, s0)));
  EXPECT_TRUE(finite(ref::homogeneous(a3, b3, c3, d3)) && finite(ref::rigidInverse(m4)) && finite(ref::affineInverse(m4)));
  EXPECT_TRUE(finite(ref::linearPart(m4)) && finite(ref::transformPoint(m4, a3)) && finite(ref::transformDirection(m4, a3)));
  EXPECT_TRUE(finite(ref::flipHandedness(a3)) && finite(ref::flipHandedness(m3)) && finite(ref::flipHandedness(m4)));
  EXPECT_TRUE(finite(ref::flipTexCoordOrigin(a2)));
  EXPECT_TRUE(finite(ref::eulerXYZToMat3(a3)) && finite(ref::eulerXYZFromMat3(m3)));
  EXPECT_TRUE(finite(ref::eulerZYXToMat3(a3)) && finite(ref::eulerZYXFromMat3(m3)));
  EXPECT_TRUE(finite(ref::quatFromAxisAngle(a3, s0)) && finite(ref::quatMul(a4, b4)) && finite(ref::quatConjugate(a4)));
  EXPECT_TRUE(finite(ref::quatInverse(a4)) && finite(ref::quatNormalize(a4)) && finite(ref::quatRotate(a4, a3)));
  EXPECT_TRUE(finite(ref::quatToMat3(a4)) && finite(ref::quatFromMat3(m3)));
  EXPECT_TRUE(finite(ref::quatNlerp(a4, b4, s0)) && finite(ref::quatSlerp(a4, b4, s0)));
  // interpolation
  EXPECT_TRUE(finite(ref::lerp(s0, s1, s2)) && finite(ref::lerp(a4, b4, s2)) && finite(ref::cosineInterp(a3, b3, s2)));
  EXPECT_TRUE(finite(ref::bilinear(s0, s1, s2, s3, a2)) && finite(ref::bilinear(a2, b2, c2, a4, b4, c4, d4)));
  EXPECT_TRUE(finite(ref::catmullRom(a3, b3, c3, d3, s0)) && finite(ref::catmullRomTangent(a3, b3, c3, d3, s0)));
  EXPECT_TRUE(finite(ref::catmullRomCentripetal(a2, b2, c2, d2, s0)) && finite(ref::catmullRomCentripetal(a3, b3, c3, d3, s0)) &&
              finite(ref::catmullRomCentripetal(a4, b4, c4, d4, s0)));
  EXPECT_TRUE(finite(ref::smoothstep(s0, s1, s2)) && finite(ref::smootherstep(s0, s1, s2)));
  // geometry
  EXPECT_TRUE(finite(ref::triangleNormal(a3, b3, c3)) && finite(ref::triangleNormalArea(a3, b3, c3)));
  EXPECT_TRUE(finite(ref::vertexNormal(a3)) && finite(ref::vertexNormal(a3, b3, c3)) && finite(ref::vertexNormal(a3, b3, c3, d3)) &&
              finite(ref::vertexNormal(a3, b3, c3, d3, e3, f3)));
  EXPECT_TRUE(finite(ref::heightfieldNormal(s0, s1, s2, s3, a2)) && finite(ref::heightfieldNormalForward(s0, s1, s2, a2)));
  EXPECT_TRUE(finite(ref::frenetFrame(a3, b3)));
  EXPECT_TRUE(finite(ref::tangentForward(a3, b3)) && finite(ref::tangentBackward(a3, b3)) && finite(ref::tangentCentral(a3, b3)));
  EXPECT_TRUE(finite(ref::derivativeCentral(a3, b3, s0)) && finite(ref::secondDerivativeCentral(a3, b3, c3, s0)));
  EXPECT_TRUE(finite(ref::rmfStep(a3, b3, c3, d3, e3)) && finite(ref::rmfFrame(a3, b3)));
  // lighting (exponents are >= 0 on their domains)
  T e = std::abs(s3);
  EXPECT_TRUE(finite(ref::lambert(a3, b3)) && finite(ref::reflectedLight(a3, b3)) && finite(ref::phong(a3, b3, c3, e)));
  EXPECT_TRUE(finite(ref::halfway(a3, b3)) && finite(ref::blinnPhong(a3, b3, c3, e)) &&
              finite(ref::blinnPhongNormalization(e)) && finite(ref::blinnPhongNormalized(a3, b3, c3, e)));
  EXPECT_TRUE(finite(ref::attenuation(std::abs(s0), std::abs(s1), std::abs(s2), e)));
  EXPECT_TRUE(finite(ref::spotFactor(a3, b3, e)) && finite(ref::spotFactor(a3, b3, e, s0)));
  EXPECT_TRUE(finite(ref::windowedFalloff(s0, s1)));
  EXPECT_TRUE(finite(ref::lightVector(a4, a3)) && finite(ref::lightDistance(a4, a3)) && finite(ref::viewVector(a3)));
  ref::Light<T> l;
  l.position = a4;
  l.ambient = b4;
  l.diffuse = c4;
  l.specular = d4;
  l.spotDirection = d3;
  l.spotExponent = e;
  l.spotCosCutoff = s0;
  l.constantAttenuation = std::abs(s1);
  l.linearAttenuation = std::abs(s2);
  l.quadraticAttenuation = std::abs(s0);
  ref::Material<T> m;
  m.emission = a4;
  m.ambient = b4;
  m.diffuse = c4;
  m.specular = d4;
  m.shininess = e;
  EXPECT_TRUE(finite(ref::phongLight(l, m, a3, b3)) && finite(ref::blinnPhongLight(l, m, a3, b3)));
  EXPECT_TRUE(finite(ref::phongShade(l, m, b4, a3, b3)) && finite(ref::blinnPhongShade(l, m, b4, a3, b3)));
}

}  // namespace

TYPED_TEST(Finite, AllZeroInputs) {
  using T = TypeParam;
  Inputs<T> in{};
  in.m3 = glm::mat<3, 3, T>(T(0));
  in.m4 = glm::mat<4, 4, T>(T(0));
  expectAllFinite(in);
}

TYPED_TEST(Finite, EqualAndOppositeArguments) {
  using T = TypeParam;
  sbtest::Rng rng;
  for (int i = 0; i < 50; ++i) {
    Inputs<T> in{};
    in.s0 = in.s1 = in.s2 = in.s3 = T(rng.uniform(-3, 3));
    in.a2 = in.b2 = in.c2 = in.d2 = glm::vec<2, T>(rng.vec3<T>(-3, 3));
    in.a3 = in.c3 = in.e3 = rng.unit3<T>();
    in.b3 = in.d3 = in.f3 = i % 2 ? in.a3 : -in.a3;
    in.a4 = in.c4 = rng.unitQuat<T>();
    in.b4 = in.d4 = i % 2 ? in.a4 : -in.a4;
    in.m3 = glm::mat<3, 3, T>(in.a3, in.a3, in.b3);  // singular
    in.m4 = glm::mat<4, 4, T>(in.a4, in.a4, in.b4, in.c4);
    expectAllFinite(in);
  }
}

TYPED_TEST(Finite, RandomModerateInputs) {
  using T = TypeParam;
  sbtest::Rng rng;
  auto s = [&] { return T(rng.uniform(-20, 20)); };
  for (int i = 0; i < 300; ++i) {
    Inputs<T> in{};
    in.s0 = s(); in.s1 = s(); in.s2 = s(); in.s3 = s();
    in.a2 = {s(), s()}; in.b2 = {s(), s()}; in.c2 = {s(), s()}; in.d2 = {s(), s()};
    in.a3 = rng.vec3<T>(-20, 20); in.b3 = rng.vec3<T>(-20, 20); in.c3 = rng.vec3<T>(-20, 20);
    in.d3 = rng.vec3<T>(-20, 20); in.e3 = rng.vec3<T>(-20, 20); in.f3 = rng.vec3<T>(-20, 20);
    in.a4 = {s(), s(), s(), s()}; in.b4 = {s(), s(), s(), s()}; in.c4 = {s(), s(), s(), s()}; in.d4 = {s(), s(), s(), s()};
    in.m3 = glm::mat<3, 3, T>(in.a3, in.b3, in.c3);
    in.m4 = glm::mat<4, 4, T>(in.a4, in.b4, in.c4, in.d4);
    expectAllFinite(in);
  }
}
