// Tests of harness/reference/shadebook/common and transform: hand-worked values from the notes,
// GLM's own implementations, and properties.
#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtc/matrix_access.hpp>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/euler_angles.hpp>
#include <glm/gtx/matrix_operation.hpp>

#include "shadebook/common/constants.hpp"
#include "shadebook/common/safe.hpp"
#include "shadebook/transform/euler.hpp"
#include "shadebook/transform/handedness.hpp"
#include "shadebook/transform/homogeneous.hpp"
#include "shadebook/transform/quaternion.hpp"
#include "shadebook/transform/rotation.hpp"
#include "support.hpp"

namespace ref = shadebook::ref;
using sbtest::near;
using sbtest::tol;

template <typename T>
class Transform : public ::testing::Test {};
TYPED_TEST_SUITE(Transform, sbtest::Scalars);

namespace {

using sbtest::V3;
using sbtest::V4;
using sbtest::M3;
using sbtest::M4;


// The notes' matrices are written row by row; m[col][row] in GLM and GLSL.
template <typename T>
M3<T> rows(T a, T b, T c, T d, T e, T f, T g, T h, T i) {
  return glm::transpose(M3<T>(a, b, c, d, e, f, g, h, i));
}

template <typename T>
::testing::AssertionResult isRotation(const M3<T>& R, T eps) {
  auto r = near(glm::transpose(R) * R, M3<T>(T(1)), eps);
  if (!r) {
    return r << " (R^T R != I)";
  }
  return sbtest::nearScalar(glm::determinant(R), T(1), eps) << " (det)";
}

template <typename T>
M4<T> randomRigid(sbtest::Rng& rng) {
  M3<T> R = ref::rotateAxis(rng.unit3<T>(), T(rng.uniform(-6, 6)));
  return ref::homogeneous(R[0], R[1], R[2], rng.vec3<T>(-50, 50));
}

// q and -q are the same rotation.
template <typename T>
::testing::AssertionResult sameRotation(const V4<T>& a, const V4<T>& b, T eps) {
  return glm::dot(a, b) < T(0) ? near(a, -b, eps) : near(a, b, eps);
}

template <typename T>
V4<T> fromGlm(const glm::qua<T>& q) {
  return V4<T>(q.x, q.y, q.z, q.w);
}

template <typename T>
glm::qua<T> toGlm(const V4<T>& q) {
  return glm::qua<T>(q.w, q.x, q.y, q.z);  // GLM takes w first
}

}  // namespace

// ---- common --------------------------------------------------------------------------------

TYPED_TEST(Transform, SafeNormalizeKeepsDirectionAndFallsBackOnZero) {
  using T = TypeParam;
  EXPECT_TRUE(near(ref::safeNormalize(V3<T>(3, 0, 4), V3<T>(9)), V3<T>(T(0.6), 0, T(0.8)), tol<T>()));
  EXPECT_TRUE(near(ref::safeNormalize(V3<T>(0), V3<T>(0, 1, 0)), V3<T>(0, 1, 0), T(0)));
  EXPECT_TRUE(near(ref::safeNormalize(glm::vec<2, T>(T(1e-30)), glm::vec<2, T>(1, 0)),
                   glm::vec<2, T>(1, 0), T(0)));
  EXPECT_TRUE(near(ref::safeNormalize(V4<T>(0, 0, T(1e-6), 0), V4<T>(1, 0, 0, 0)), V4<T>(0, 0, 1, 0),
                   tol<T>()));
}

TYPED_TEST(Transform, SafeAtanIsAtanExceptAtTheOrigin) {
  using T = TypeParam;
  EXPECT_TRUE(sbtest::nearScalar(ref::safeAtan(T(1), T(-1)), T(0.75 * ref::SB_PI), tol<T>()));
  EXPECT_TRUE(sbtest::nearScalar(ref::safeAtan(T(1), T(0)), T(ref::SB_HALF_PI), tol<T>()));
  EXPECT_EQ(ref::safeAtan(T(0), T(0)), T(0));
  EXPECT_EQ(ref::safeAtan(T(-0.0), T(-0.0)), T(0));
  // The sign of a zero y does not matter (SwiftShader's atan(-0.0, 1.0) is pi): 0 or pi by x.
  EXPECT_EQ(ref::safeAtan(T(-0.0), T(1)), T(0));
  EXPECT_FALSE(std::signbit(ref::safeAtan(T(-0.0), T(1))));
  EXPECT_EQ(ref::safeAtan(T(-0.0), T(-1)), T(ref::SB_PI));
  EXPECT_EQ(ref::safeAtan(T(0.0), T(-1)), T(ref::SB_PI));
}

TEST(Constants, AreTheirNamedValues) {
  EXPECT_DOUBLE_EQ(ref::SB_PI, std::acos(-1.0));
  EXPECT_DOUBLE_EQ(ref::SB_TWO_PI, 2 * std::acos(-1.0));
  EXPECT_DOUBLE_EQ(ref::SB_HALF_PI, std::acos(0.0));
  EXPECT_DOUBLE_EQ(ref::SB_INV_PI, 1 / std::acos(-1.0));
  EXPECT_GT(float(ref::SB_TINY), std::ldexp(1.0f, -62));  // ES 1.00 minimum highp range
}

// ---- rotation (notes 1.1.2 to 1.1.4) -------------------------------------------------------

TYPED_TEST(Transform, RotationsEqualTheNotesMatricesRowByRow) {
  using T = TypeParam;
  for (T a : {T(0.3), T(-2.1), T(4)}) {
    T c = std::cos(a), s = std::sin(a);
    EXPECT_TRUE(near(ref::rotateX(a), rows<T>(1, 0, 0, 0, c, -s, 0, s, c), tol<T>()));
    EXPECT_TRUE(near(ref::rotateY(a), rows<T>(c, 0, s, 0, 1, 0, -s, 0, c), tol<T>()));
    EXPECT_TRUE(near(ref::rotateZ(a), rows<T>(c, -s, 0, s, c, 0, 0, 0, 1), tol<T>()));
  }
}

TYPED_TEST(Transform, PositiveAngleIsCounterClockwiseSeenFromThePositiveAxis) {
  using T = TypeParam;
  T q = T(ref::SB_HALF_PI);
  EXPECT_TRUE(near(ref::rotateZ(q) * V3<T>(1, 0, 0), V3<T>(0, 1, 0), tol<T>()));  // x -> y
  EXPECT_TRUE(near(ref::rotateX(q) * V3<T>(0, 1, 0), V3<T>(0, 0, 1), tol<T>()));  // y -> z
  EXPECT_TRUE(near(ref::rotateY(q) * V3<T>(0, 0, 1), V3<T>(1, 0, 0), tol<T>()));  // z -> x
  EXPECT_TRUE(near(ref::rotateAxis(V3<T>(0, 0, 2), q) * V3<T>(1, 0, 0), V3<T>(0, 1, 0), tol<T>()));
}

TYPED_TEST(Transform, RotationsMatchGlmRotate) {
  using T = TypeParam;
  sbtest::Rng rng;
  for (int i = 0; i < 200; ++i) {
    T a = T(rng.uniform(-7, 7));
    V3<T> k = rng.unit3<T>();
    auto g = [&](V3<T> axis) { return M3<T>(glm::rotate(M4<T>(T(1)), a, axis)); };
    EXPECT_TRUE(near(ref::rotateX(a), g(V3<T>(1, 0, 0)), tol<T>()));
    EXPECT_TRUE(near(ref::rotateY(a), g(V3<T>(0, 1, 0)), tol<T>()));
    EXPECT_TRUE(near(ref::rotateZ(a), g(V3<T>(0, 0, 1)), tol<T>()));
    EXPECT_TRUE(near(ref::rotateAxis(k * T(3), a), g(k), tol<T>()));
  }
}

TYPED_TEST(Transform, RotationsAreOrthonormalWithDeterminantOne) {
  using T = TypeParam;
  sbtest::Rng rng;
  for (int i = 0; i < 200; ++i) {
    T a = T(rng.uniform(-7, 7));
    EXPECT_TRUE(isRotation(ref::rotateX(a), tol<T>()));
    EXPECT_TRUE(isRotation(ref::rotateY(a), tol<T>()));
    EXPECT_TRUE(isRotation(ref::rotateZ(a), tol<T>()));
    EXPECT_TRUE(isRotation(ref::rotateAxis(rng.vec3<T>(-5, 5), a), T(4) * tol<T>()));
  }
}

TYPED_TEST(Transform, RotateAxisWithZeroAxisIsIdentity) {
  using T = TypeParam;
  EXPECT_TRUE(near(ref::rotateAxis(V3<T>(0), T(1.3)), M3<T>(T(1)), T(0)));
  EXPECT_TRUE(near(ref::rotateAxis(V3<T>(T(1e-20)), T(1.3)), M3<T>(T(1)), T(0)));
}

// ---- homogeneous (notes 1.1.2, 1.1.1) ------------------------------------------------------

TYPED_TEST(Transform, HomogeneousHasBasisColumnsAndTranslation) {
  using T = TypeParam;
  V3<T> x(1, 2, 3), y(4, 5, 6), z(7, 8, 9), p(10, 11, 12);
  M4<T> M = ref::homogeneous(x, y, z, p);
  EXPECT_EQ(M[0], V4<T>(x, 0));
  EXPECT_EQ(M[1], V4<T>(y, 0));
  EXPECT_EQ(M[2], V4<T>(z, 0));
  EXPECT_EQ(M[3], V4<T>(p, 1));
  EXPECT_EQ(glm::row(M, 3), V4<T>(0, 0, 0, 1));
  EXPECT_TRUE(near(ref::transformPoint(M, V3<T>(1, 0, 0)), x + p, tol<T>()));
  EXPECT_TRUE(near(ref::transformDirection(M, V3<T>(0, 1, 0)), y, tol<T>()));
  EXPECT_TRUE(near(ref::linearPart(M), M3<T>(x, y, z), T(0)));
}

TYPED_TEST(Transform, RigidInverseTimesTIsIdentityAndMatchesGlm) {
  using T = TypeParam;
  sbtest::Rng rng;
  for (int i = 0; i < 200; ++i) {
    M4<T> M = randomRigid<T>(rng);
    EXPECT_TRUE(near(ref::rigidInverse(M) * M, M4<T>(T(1)), T(100) * tol<T>()));
    EXPECT_TRUE(near(M * ref::rigidInverse(M), M4<T>(T(1)), T(100) * tol<T>()));
    EXPECT_TRUE(near(ref::rigidInverse(M), glm::affineInverse(M), T(100) * tol<T>()));
    EXPECT_TRUE(near(ref::affineInverse(M), glm::affineInverse(M), T(100) * tol<T>()));
  }
}

TYPED_TEST(Transform, RigidInverseTranslationIsMinusDotOfPWithEachBasisVector) {
  using T = TypeParam;
  M3<T> R = ref::rotateZ(T(ref::SB_HALF_PI));  // x -> y, y -> -x
  M4<T> M = ref::homogeneous(R[0], R[1], R[2], V3<T>(1, 2, 3));
  // (1.1.1): -<p, x>, -<p, y>, -<p, z> with x = (0,1,0), y = (-1,0,0), z = (0,0,1)
  EXPECT_TRUE(near(V3<T>(ref::rigidInverse(M)[3]), V3<T>(-2, 1, -3), tol<T>()));
}

TYPED_TEST(Transform, AffineInverseInvertsAnyIndependentBasisAndMatchesGlm) {
  using T = TypeParam;
  sbtest::Rng rng;
  for (int i = 0; i < 200; ++i) {
    M4<T> M = randomRigid<T>(rng) * glm::diagonal4x4(V4<T>(rng.vec3<T>(0.5, 3), T(1)));
    M[1] += T(0.3) * M[0];  // shear: still independent, not orthogonal
    EXPECT_TRUE(near(ref::affineInverse(M) * M, M4<T>(T(1)), T(300) * tol<T>()));
    EXPECT_TRUE(near(ref::affineInverse(M), glm::affineInverse(M), T(300) * tol<T>()));
  }
}

// Correction to 1.1.2: "linearly independent (or pairwise orthogonal)" are not alternatives, and
// neither is enough for (1.1.1), which needs an orthonormal basis.
TYPED_TEST(Transform, NotesBasisConditionCorrection) {
  using T = TypeParam;
  // independent and pairwise orthogonal, but not unit: (1.1.1) is not the inverse
  M4<T> scaled = ref::homogeneous(V3<T>(2, 0, 0), V3<T>(0, 1, 0), V3<T>(0, 0, 1), V3<T>(1, 2, 3));
  EXPECT_FALSE(near(ref::rigidInverse(scaled) * scaled, M4<T>(T(1)), T(0.1)));
  EXPECT_TRUE(near(ref::affineInverse(scaled) * scaled, M4<T>(T(1)), tol<T>()));
  // pairwise orthogonal with a zero column: not independent, no inverse exists; still finite
  M4<T> flat = ref::homogeneous(V3<T>(1, 0, 0), V3<T>(0), V3<T>(0, 0, 1), V3<T>(1, 2, 3));
  M4<T> inv = ref::affineInverse(flat);
  EXPECT_TRUE(sbtest::finite(inv));
  EXPECT_TRUE(near(inv, M4<T>(V4<T>(0), V4<T>(0), V4<T>(0), V4<T>(0, 0, 0, 1)), T(0)));
}

// ---- handedness and texture origin (notes 1.1, 1.1.1) --------------------------------------

TYPED_TEST(Transform, FlipHandednessIsAnInvolutionAndConjugates) {
  using T = TypeParam;
  sbtest::Rng rng;
  V3<T> v(1, 2, 3);
  EXPECT_EQ(ref::flipHandedness(v), V3<T>(1, 2, -3));
  EXPECT_EQ(ref::flipHandedness(ref::flipHandedness(v)), v);
  M3<T> S = glm::diagonal3x3(V3<T>(1, 1, -1));
  M4<T> S4 = glm::diagonal4x4(V4<T>(1, 1, -1, 1));
  for (int i = 0; i < 50; ++i) {
    M3<T> R = ref::rotateAxis(rng.unit3<T>(), T(rng.uniform(-3, 3)));
    M4<T> M = randomRigid<T>(rng);
    V3<T> p = rng.vec3<T>(-5, 5);
    EXPECT_TRUE(near(ref::flipHandedness(R), S * R * S, tol<T>()));
    EXPECT_TRUE(near(ref::flipHandedness(M), S4 * M * S4, tol<T>()));
    EXPECT_TRUE(near(ref::flipHandedness(M), S4 * M * S4, tol<T>()));
    // the flipped transform acts on flipped points as the original acts on points
    EXPECT_TRUE(near(ref::transformPoint(ref::flipHandedness(M), ref::flipHandedness(p)),
                     ref::flipHandedness(ref::transformPoint(M, p)), T(100) * tol<T>()));
    EXPECT_TRUE(isRotation(ref::flipHandedness(R), T(4) * tol<T>()));
  }
}

// Correction to 1.1: "in left-handed systems a positive value rotates clockwise" holds only for
// one viewpoint. The matrices are the same; what changes is the sense a positive angle has when
// expressed in the other convention: about x and y it reverses, about z (the flipped axis) it does
// not, and every rotation is CCW seen from its positive axis, CW seen from the negative one.
TYPED_TEST(Transform, NotesHandednessStatementCorrection) {
  using T = TypeParam;
  T a = T(0.7);
  EXPECT_TRUE(near(ref::flipHandedness(ref::rotateX(a)), ref::rotateX(-a), tol<T>()));
  EXPECT_TRUE(near(ref::flipHandedness(ref::rotateY(a)), ref::rotateY(-a), tol<T>()));
  EXPECT_TRUE(near(ref::flipHandedness(ref::rotateZ(a)), ref::rotateZ(a), tol<T>()));
  V3<T> x(1, 0, 0);
  V3<T> turned = ref::rotateZ(a) * x;
  EXPECT_GT(glm::dot(glm::cross(x, turned), V3<T>(0, 0, 1)), T(0));   // CCW seen from +z
  EXPECT_LT(glm::dot(glm::cross(x, turned), V3<T>(0, 0, -1)), T(0));  // CW seen from -z
}

TYPED_TEST(Transform, FlipTexCoordOriginSwapsBottomLeftAndTopLeft) {
  using T = TypeParam;
  using V2 = glm::vec<2, T>;
  EXPECT_EQ(ref::flipTexCoordOrigin(V2(0, 0)), V2(0, 1));  // OpenGL's origin is an image's last row
  EXPECT_EQ(ref::flipTexCoordOrigin(V2(1, 1)), V2(1, 0));
  EXPECT_EQ(ref::flipTexCoordOrigin(V2(T(0.25), T(0.75))), V2(T(0.25), T(0.25)));
  EXPECT_EQ(ref::flipTexCoordOrigin(ref::flipTexCoordOrigin(V2(T(0.3), T(0.6)))).x, T(0.3));
}

// ---- Euler angles --------------------------------------------------------------------------

TYPED_TEST(Transform, EulerXYZIsRxRyRzAndMatchesGlm) {
  using T = TypeParam;
  sbtest::Rng rng;
  for (int i = 0; i < 200; ++i) {
    V3<T> a = rng.vec3<T>(-3.1, 3.1);
    M3<T> R = ref::eulerXYZToMat3(a);
    EXPECT_TRUE(near(R, ref::rotateX(a.x) * ref::rotateY(a.y) * ref::rotateZ(a.z), tol<T>()));
    EXPECT_TRUE(near(R, M3<T>(glm::eulerAngleXYZ(a.x, a.y, a.z)), tol<T>()));
    EXPECT_TRUE(isRotation(R, tol<T>()));
  }
}

TYPED_TEST(Transform, EulerZYXIsRzRyRxAndMatchesGlm) {
  using T = TypeParam;
  sbtest::Rng rng;
  for (int i = 0; i < 200; ++i) {
    V3<T> a = rng.vec3<T>(-3.1, 3.1);
    M3<T> R = ref::eulerZYXToMat3(a);
    EXPECT_TRUE(near(R, ref::rotateZ(a.z) * ref::rotateY(a.y) * ref::rotateX(a.x), tol<T>()));
    EXPECT_TRUE(near(R, M3<T>(glm::eulerAngleZYX(a.z, a.y, a.x)), tol<T>()));
    EXPECT_TRUE(isRotation(R, tol<T>()));
  }
}

TYPED_TEST(Transform, EulerRoundTripRecoversTheAnglesAwayFromLock) {
  using T = TypeParam;
  sbtest::Rng rng;
  T eps = std::is_same_v<T, float> ? T(2e-4) : T(1e-10);
  for (int i = 0; i < 500; ++i) {
    V3<T> a(T(rng.uniform(-3.1, 3.1)), T(rng.uniform(-1.5, 1.5)), T(rng.uniform(-3.1, 3.1)));
    EXPECT_TRUE(near(ref::eulerXYZFromMat3(ref::eulerXYZToMat3(a)), a, eps));
    EXPECT_TRUE(near(ref::eulerZYXFromMat3(ref::eulerZYXToMat3(a)), a, eps));
    V3<T> g;
    glm::extractEulerAngleXYZ(M4<T>(ref::eulerXYZToMat3(a)), g.x, g.y, g.z);
    EXPECT_TRUE(near(ref::eulerXYZFromMat3(ref::eulerXYZToMat3(a)), g, eps));
    glm::extractEulerAngleZYX(M4<T>(ref::eulerZYXToMat3(a)), g.z, g.y, g.x);
    EXPECT_TRUE(near(ref::eulerZYXFromMat3(ref::eulerZYXToMat3(a)), g, eps));
  }
}

TYPED_TEST(Transform, EulerRoundTripOfAnyRotationReproducesTheMatrix) {
  using T = TypeParam;
  sbtest::Rng rng;
  for (int i = 0; i < 500; ++i) {
    M3<T> R = ref::quatToMat3(rng.unitQuat<T>());
    EXPECT_TRUE(near(ref::eulerXYZToMat3(ref::eulerXYZFromMat3(R)), R, T(4) * tol<T>()));
    EXPECT_TRUE(near(ref::eulerZYXToMat3(ref::eulerZYXFromMat3(R)), R, T(4) * tol<T>()));
  }
}

// Gimbal lock: the middle angle at +-pi/2 makes the outer and inner axes coincide. The round trip
// still reproduces the matrix, with the outer angle 0 and the inner one carrying the rotation.
TYPED_TEST(Transform, EulerRoundTripAtGimbalLock) {
  using T = TypeParam;
  for (T sgn : {T(1), T(-1)}) {
    for (T x : {T(0.4), T(-2.5), T(0)}) {
      for (T z : {T(1.1), T(0), T(-3)}) {
        for (T off : {T(0), T(1e-7), T(-3e-6), T(1e-4)}) {
          V3<T> a(x, sgn * T(ref::SB_HALF_PI) + off, z);
          // inside the lock band (|cos y| <= SB_EPSILON) the folded angle costs up to |cos y|
          T eps = std::max(T(8) * tol<T>(), T(2) * std::abs(std::cos(a.y)));
          M3<T> R = ref::eulerXYZToMat3(a);
          V3<T> e = ref::eulerXYZFromMat3(R);
          EXPECT_TRUE(sbtest::finite(e));
          EXPECT_TRUE(near(ref::eulerXYZToMat3(e), R, eps)) << sbtest::str(a);
          M3<T> Q = ref::eulerZYXToMat3(a);
          V3<T> f = ref::eulerZYXFromMat3(Q);
          EXPECT_TRUE(sbtest::finite(f));
          EXPECT_TRUE(near(ref::eulerZYXToMat3(f), Q, eps)) << sbtest::str(a);
          if (off == T(0)) {
            EXPECT_EQ(e.x, T(0));  // XYZ at lock: x folded into z
            EXPECT_EQ(f.z, T(0));  // ZYX at lock: z (yaw) folded into x (roll)
            EXPECT_TRUE(sbtest::nearScalar(std::abs(e.y), T(ref::SB_HALF_PI), T(10) * tol<T>()));
          }
        }
      }
    }
  }
}

TYPED_TEST(Transform, EulerFromNonRotationIsFinite) {
  using T = TypeParam;
  EXPECT_TRUE(sbtest::finite(ref::eulerXYZFromMat3(M3<T>(T(0)))));
  EXPECT_TRUE(sbtest::finite(ref::eulerZYXFromMat3(M3<T>(T(0)))));
  EXPECT_TRUE(sbtest::finite(ref::eulerXYZFromMat3(M3<T>(T(5)))));
}

// ---- quaternions ---------------------------------------------------------------------------

TYPED_TEST(Transform, QuatFromAxisAngleMatchesGlmAngleAxis) {
  using T = TypeParam;
  sbtest::Rng rng;
  for (int i = 0; i < 200; ++i) {
    V3<T> k = rng.unit3<T>();
    T a = T(rng.uniform(-6, 6));
    EXPECT_TRUE(near(ref::quatFromAxisAngle(k * T(2.5), a), fromGlm(glm::angleAxis(a, k)), tol<T>()));
  }
  EXPECT_EQ(ref::quatFromAxisAngle(V3<T>(0), T(1)), V4<T>(0, 0, 0, 1));
}

TYPED_TEST(Transform, QuatOperationsMatchGlm) {
  using T = TypeParam;
  sbtest::Rng rng;
  for (int i = 0; i < 200; ++i) {
    V4<T> q = rng.unitQuat<T>(), r = rng.unitQuat<T>();
    V3<T> v = rng.vec3<T>(-5, 5);
    EXPECT_TRUE(near(ref::quatMul(q, r), fromGlm(toGlm(q) * toGlm(r)), tol<T>()));
    EXPECT_TRUE(near(ref::quatConjugate(q), fromGlm(glm::conjugate(toGlm(q))), T(0)));
    EXPECT_TRUE(near(ref::quatInverse(q * T(2)), fromGlm(glm::inverse(toGlm(q * T(2)))), tol<T>()));
    EXPECT_TRUE(near(ref::quatRotate(q, v), toGlm(q) * v, T(10) * tol<T>()));
    EXPECT_TRUE(near(ref::quatToMat3(q), glm::mat3_cast(toGlm(q)), tol<T>()));
    EXPECT_TRUE(sameRotation(ref::quatFromMat3(ref::quatToMat3(q)),
                             fromGlm(glm::quat_cast(ref::quatToMat3(q))), T(4) * tol<T>()));
    EXPECT_TRUE(near(ref::quatNormalize(q * T(3)), q, tol<T>()));
  }
}

TYPED_TEST(Transform, QuatAgreesWithRotationMatrices) {
  using T = TypeParam;
  sbtest::Rng rng;
  for (int i = 0; i < 200; ++i) {
    V3<T> k = rng.unit3<T>();
    T a = T(rng.uniform(-6, 6));
    V4<T> q = ref::quatFromAxisAngle(k, a);
    V3<T> v = rng.vec3<T>(-5, 5);
    EXPECT_TRUE(near(ref::quatToMat3(q), ref::rotateAxis(k, a), tol<T>()));
    EXPECT_TRUE(near(ref::quatRotate(q, v), ref::rotateAxis(k, a) * v, T(10) * tol<T>()));
    EXPECT_TRUE(isRotation(ref::quatToMat3(q), T(2) * tol<T>()));
    // composition: rotating by quatMul(q, r) is rotating by r, then by q
    V4<T> r = rng.unitQuat<T>();
    EXPECT_TRUE(near(ref::quatRotate(ref::quatMul(q, r), v), ref::quatRotate(q, ref::quatRotate(r, v)),
                     T(20) * tol<T>()));
    EXPECT_TRUE(near(ref::quatMul(q, ref::quatConjugate(q)), V4<T>(0, 0, 0, 1), tol<T>()));
  }
}

TYPED_TEST(Transform, QuatFromMat3RoundTripsInEveryBranch) {
  using T = TypeParam;
  sbtest::Rng rng;
  std::vector<V4<T>> qs = {V4<T>(0, 0, 0, 1), V4<T>(1, 0, 0, 0), V4<T>(0, 1, 0, 0), V4<T>(0, 0, 1, 0),
                           glm::normalize(V4<T>(1, 1, 0, 0)), glm::normalize(V4<T>(0, 1, 1, T(0.01)))};
  for (int i = 0; i < 300; ++i) {
    qs.push_back(rng.unitQuat<T>());
  }
  for (const V4<T>& q : qs) {
    V4<T> back = ref::quatFromMat3(ref::quatToMat3(q));
    EXPECT_TRUE(sameRotation(back, q, T(4) * tol<T>())) << sbtest::str(q);
    EXPECT_TRUE(sbtest::nearScalar(glm::length(back), T(1), tol<T>()));
  }
  EXPECT_TRUE(sbtest::finite(ref::quatFromMat3(M3<T>(T(0)))));
  EXPECT_TRUE(sbtest::finite(ref::quatFromMat3(M3<T>(T(-7)))));
}

TYPED_TEST(Transform, QuatDegenerateInputsGiveIdentity) {
  using T = TypeParam;
  V4<T> id(0, 0, 0, 1);
  EXPECT_EQ(ref::quatInverse(V4<T>(0)), id);
  EXPECT_EQ(ref::quatNormalize(V4<T>(0)), id);
  EXPECT_EQ(ref::quatNlerp(V4<T>(0), V4<T>(0), T(0.5)), id);
  EXPECT_EQ(ref::quatSlerp(V4<T>(0), V4<T>(0), T(0.5)), id);
}

TYPED_TEST(Transform, SlerpMatchesGlmAndHasConstantAngularSpeed) {
  using T = TypeParam;
  sbtest::Rng rng;
  for (int i = 0; i < 200; ++i) {
    V4<T> q0 = rng.unitQuat<T>(), q1 = rng.unitQuat<T>();
    T total = T(2) * std::acos(std::min(std::abs(glm::dot(q0, q1)), T(1)));
    for (T t : {T(0), T(0.2), T(0.5), T(0.9), T(1)}) {
      V4<T> s = ref::quatSlerp(q0, q1, t);
      EXPECT_TRUE(sameRotation(s, fromGlm(glm::slerp(toGlm(q0), toGlm(q1), t)), T(10) * tol<T>()));
      EXPECT_TRUE(sbtest::nearScalar(glm::length(s), T(1), tol<T>()));
      T travelled = T(2) * std::acos(std::min(std::abs(glm::dot(q0, s)), T(1)));
      EXPECT_TRUE(sbtest::nearScalar(travelled, t * total, T(std::is_same_v<T, float> ? 2e-3 : 1e-7)));
    }
    EXPECT_TRUE(near(ref::quatSlerp(q0, q1, T(0)), q0, T(4) * tol<T>()));
    EXPECT_TRUE(sameRotation(ref::quatSlerp(q0, q1, T(1)), q1, T(4) * tol<T>()));
  }
}

TYPED_TEST(Transform, SlerpAndNlerpTakeTheShortestPath) {
  using T = TypeParam;
  sbtest::Rng rng;
  for (int i = 0; i < 200; ++i) {
    V4<T> q0 = rng.unitQuat<T>(), q1 = rng.unitQuat<T>();
    for (T t : {T(0.25), T(0.5), T(0.75)}) {
      EXPECT_TRUE(near(ref::quatSlerp(q0, -q1, t), ref::quatSlerp(q0, q1, t), T(4) * tol<T>()));
      EXPECT_TRUE(near(ref::quatNlerp(q0, -q1, t), ref::quatNlerp(q0, q1, t), T(4) * tol<T>()));
      // the rotation angle from q0 never exceeds pi
      V4<T> s = ref::quatSlerp(q0, q1, t);
      EXPECT_GE(glm::dot(s, q0), T(-tol<T>()));
    }
  }
  // opposite quaternions are the same rotation: every t gives it back, finite
  V4<T> q = glm::normalize(V4<T>(1, 2, 3, 4));
  for (T t : {T(0), T(0.5), T(1)}) {
    EXPECT_TRUE(near(ref::quatSlerp(q, -q, t), q, tol<T>()));
    EXPECT_TRUE(near(ref::quatNlerp(q, -q, t), q, tol<T>()));
  }
}

TYPED_TEST(Transform, SlerpIsStableForNearlyIdenticalInputs) {
  using T = TypeParam;
  V4<T> q0 = glm::normalize(V4<T>(T(0.1), T(0.2), T(0.3), T(0.9)));
  // rotation angles around the nlerp switch at dot(q0, q1) = 0.9995, i.e. 2 acos(0.9995) = 0.06325
  for (T angle : {T(0), T(1e-7), T(1e-5), T(1e-3), T(0.03), T(0.0632), T(0.0633), T(0.1), T(1)}) {
    V4<T> q1 = ref::quatMul(ref::quatFromAxisAngle(V3<T>(0, 1, 0), angle), q0);
    for (T t : {T(0), T(0.3), T(0.5), T(1)}) {
      V4<T> s = ref::quatSlerp(q0, q1, t);
      EXPECT_TRUE(sbtest::finite(s));
      EXPECT_TRUE(sbtest::nearScalar(glm::length(s), T(1), tol<T>()));
      // the exact slerp of a rotation about y by `angle` is the rotation by t * angle
      V4<T> exact = ref::quatMul(ref::quatFromAxisAngle(V3<T>(0, 1, 0), t * angle), q0);
      // nlerp's deviation from the arc: at most 5.1e-7 in the quaternion (1.0e-6 rad of rotation)
      EXPECT_TRUE(near(s, exact, T(std::is_same_v<T, float> ? 3e-6 : 5.2e-7))) << angle << " " << t;
    }
  }
}

TYPED_TEST(Transform, NlerpIsNormalisedLerp) {
  using T = TypeParam;
  sbtest::Rng rng;
  for (int i = 0; i < 100; ++i) {
    V4<T> q0 = rng.unitQuat<T>(), q1 = rng.unitQuat<T>();
    if (glm::dot(q0, q1) < T(0)) {
      q1 = -q1;
    }
    T t = T(rng.uniform(0, 1));
    EXPECT_TRUE(near(ref::quatNlerp(q0, q1, t), glm::normalize(glm::mix(q0, q1, t)), tol<T>()));
  }
}

TYPED_TEST(Transform, SafePowIsPowWithZeroToTheZeroOne) {
  using T = TypeParam;
  EXPECT_TRUE(sbtest::nearScalar(ref::safePow(T(0.5), T(3)), T(0.125), tol<T>()));
  EXPECT_EQ(ref::safePow(T(0.7), T(0)), T(1));
  EXPECT_EQ(ref::safePow(T(0), T(0)), T(1));
  EXPECT_EQ(ref::safePow(T(0), T(2)), T(0));
  EXPECT_EQ(ref::safePow(T(-0.5), T(2)), T(0));     // negative base: max(x, 0)^y
  EXPECT_EQ(ref::safePow(T(-0.5), T(0.01)), T(0));  // a floored base would give 1e-18^0.01 = 0.66
  EXPECT_TRUE(sbtest::finite(ref::safePow(T(0), T(-3))));
}
