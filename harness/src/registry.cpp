// harness/src/registry.cpp: the library's GLSL overloads bound to their CPU references, one line
// per overload (SHADEBOOK_BIND in registry.hpp). A GLSL function with no line here is reported
// by `shadebook check` as having no reference; a line whose types do not match the GLSL is too.
#include "shadebook/harness/registry.hpp"

#include "shadebook/common/constants.hpp"
#include "shadebook/common/safe.hpp"
#include "shadebook/geometry/finite_difference.hpp"
#include "shadebook/geometry/frenet.hpp"
#include "shadebook/geometry/heightfield.hpp"
#include "shadebook/geometry/rotation_minimizing.hpp"
#include "shadebook/geometry/triangle_normal.hpp"
#include "shadebook/geometry/vertex_normal.hpp"
#include "shadebook/interpolation/bilinear.hpp"
#include "shadebook/interpolation/catmull_rom.hpp"
#include "shadebook/interpolation/cosine.hpp"
#include "shadebook/interpolation/lerp.hpp"
#include "shadebook/interpolation/smoothstep.hpp"
#include "shadebook/transform/euler.hpp"
#include "shadebook/transform/handedness.hpp"
#include "shadebook/transform/homogeneous.hpp"
#include "shadebook/transform/quaternion.hpp"
#include "shadebook/transform/rotation.hpp"
#include "shadebook/lighting/attenuation.hpp"
#include "shadebook/lighting/blinn_phong.hpp"
#include "shadebook/lighting/fixed_function.hpp"
#include "shadebook/lighting/lambert.hpp"
#include "shadebook/lighting/light_vector.hpp"
#include "shadebook/lighting/phong.hpp"
#include "shadebook/lighting/phong_model.hpp"

SHADEBOOK_GLSL_STRUCT(shadebook::ref::Light<double>, "sb_Light")
SHADEBOOK_GLSL_STRUCT(shadebook::ref::Material<double>, "sb_Material")
SHADEBOOK_GLSL_STRUCT(shadebook::ref::FFLight<double>, "sb_FFLight")
SHADEBOOK_GLSL_STRUCT(shadebook::ref::FFMaterial<double>, "sb_FFMaterial")
SHADEBOOK_GLSL_STRUCT(shadebook::ref::FFLightModel<double>, "sb_FFLightModel")
SHADEBOOK_GLSL_STRUCT(shadebook::ref::FFColor<double>, "sb_FFColor")

namespace shadebook::harness {

namespace {

void bind_library(Registry& reg) {
  using namespace ref_types;
  // common/safe.glsl
  SHADEBOOK_BIND(reg, safeNormalize, v2, v2);
  SHADEBOOK_BIND(reg, safeNormalize, v3, v3);
  SHADEBOOK_BIND(reg, safeNormalize, v4, v4);
  SHADEBOOK_BIND(reg, safeAtan, f1, f1);
  SHADEBOOK_BIND(reg, safePow, f1, f1);
  // geometry/finite_difference.glsl
  SHADEBOOK_BIND(reg, tangentForward, v3, v3);
  SHADEBOOK_BIND(reg, tangentBackward, v3, v3);
  SHADEBOOK_BIND(reg, tangentCentral, v3, v3);
  SHADEBOOK_BIND(reg, derivativeCentral, v3, v3, f1);
  SHADEBOOK_BIND(reg, secondDerivativeCentral, v3, v3, v3, f1);
  // geometry/frenet.glsl
  SHADEBOOK_BIND(reg, frenetFrame, v3, v3);
  // geometry/heightfield.glsl
  SHADEBOOK_BIND(reg, heightfieldNormal, f1, f1, f1, f1, v2);
  SHADEBOOK_BIND(reg, heightfieldNormalForward, f1, f1, f1, v2);
  // geometry/rotation_minimizing.glsl
  SHADEBOOK_BIND(reg, rmfStep, v3, v3, v3, v3, v3);
  SHADEBOOK_BIND(reg, rmfFrame, v3, v3);
  // geometry/triangle_normal.glsl
  SHADEBOOK_BIND(reg, triangleNormalArea, v3, v3, v3);
  SHADEBOOK_BIND(reg, triangleNormal, v3, v3, v3);
  // geometry/vertex_normal.glsl
  SHADEBOOK_BIND(reg, vertexNormal, v3);
  SHADEBOOK_BIND(reg, vertexNormal, v3, v3, v3);
  SHADEBOOK_BIND(reg, vertexNormal, v3, v3, v3, v3);
  SHADEBOOK_BIND(reg, vertexNormal, v3, v3, v3, v3, v3, v3);
  // interpolation/bilinear.glsl
  SHADEBOOK_BIND(reg, bilinear, f1, f1, f1, f1, v2);
  SHADEBOOK_BIND(reg, bilinear, v2, v2, v2, f1, f1, f1, f1);
  SHADEBOOK_BIND(reg, bilinear, v2, v2, v2, v2, v2);
  SHADEBOOK_BIND(reg, bilinear, v2, v2, v2, v2, v2, v2, v2);
  SHADEBOOK_BIND(reg, bilinear, v3, v3, v3, v3, v2);
  SHADEBOOK_BIND(reg, bilinear, v2, v2, v2, v3, v3, v3, v3);
  SHADEBOOK_BIND(reg, bilinear, v4, v4, v4, v4, v2);
  SHADEBOOK_BIND(reg, bilinear, v2, v2, v2, v4, v4, v4, v4);
  // interpolation/catmull_rom.glsl
  SHADEBOOK_BIND(reg, catmullRom, f1, f1, f1, f1, f1);
  SHADEBOOK_BIND(reg, catmullRomTangent, f1, f1, f1, f1, f1);
  SHADEBOOK_BIND(reg, catmullRom, v2, v2, v2, v2, f1);
  SHADEBOOK_BIND(reg, catmullRomTangent, v2, v2, v2, v2, f1);
  SHADEBOOK_BIND(reg, catmullRom, v3, v3, v3, v3, f1);
  SHADEBOOK_BIND(reg, catmullRomTangent, v3, v3, v3, v3, f1);
  SHADEBOOK_BIND(reg, catmullRom, v4, v4, v4, v4, f1);
  SHADEBOOK_BIND(reg, catmullRomTangent, v4, v4, v4, v4, f1);
  SHADEBOOK_BIND(reg, catmullRomCentripetal, v2, v2, v2, v2, f1);
  SHADEBOOK_BIND(reg, catmullRomCentripetal, v3, v3, v3, v3, f1);
  SHADEBOOK_BIND(reg, catmullRomCentripetal, v4, v4, v4, v4, f1);
  // interpolation/cosine.glsl
  SHADEBOOK_BIND(reg, cosineInterp, f1, f1, f1);
  SHADEBOOK_BIND(reg, cosineInterp, v2, v2, f1);
  SHADEBOOK_BIND(reg, cosineInterp, v3, v3, f1);
  SHADEBOOK_BIND(reg, cosineInterp, v4, v4, f1);
  // interpolation/lerp.glsl
  SHADEBOOK_BIND(reg, lerp, f1, f1, f1);
  SHADEBOOK_BIND(reg, lerp, v2, v2, f1);
  SHADEBOOK_BIND(reg, lerp, v3, v3, f1);
  SHADEBOOK_BIND(reg, lerp, v4, v4, f1);
  // interpolation/smoothstep.glsl
  SHADEBOOK_BIND(reg, smoothstep, f1, f1, f1);
  SHADEBOOK_BIND(reg, smootherstep, f1, f1, f1);
  // transform/euler.glsl
  SHADEBOOK_BIND(reg, eulerXYZToMat3, v3);
  SHADEBOOK_BIND(reg, eulerXYZFromMat3, m3);
  SHADEBOOK_BIND(reg, eulerZYXToMat3, v3);
  SHADEBOOK_BIND(reg, eulerZYXFromMat3, m3);
  // transform/handedness.glsl
  SHADEBOOK_BIND(reg, flipHandedness, v3);
  SHADEBOOK_BIND(reg, flipHandedness, m3);
  SHADEBOOK_BIND(reg, flipHandedness, m4);
  SHADEBOOK_BIND(reg, flipTexCoordOrigin, v2);
  // transform/homogeneous.glsl
  SHADEBOOK_BIND(reg, homogeneous, v3, v3, v3, v3);
  SHADEBOOK_BIND(reg, rigidInverse, m4);
  SHADEBOOK_BIND(reg, affineInverse, m4);
  SHADEBOOK_BIND(reg, linearPart, m4);
  SHADEBOOK_BIND(reg, transformPoint, m4, v3);
  SHADEBOOK_BIND(reg, transformDirection, m4, v3);
  // transform/quaternion.glsl
  SHADEBOOK_BIND(reg, quatFromAxisAngle, v3, f1);
  SHADEBOOK_BIND(reg, quatMul, v4, v4);
  SHADEBOOK_BIND(reg, quatConjugate, v4);
  SHADEBOOK_BIND(reg, quatInverse, v4);
  SHADEBOOK_BIND(reg, quatNormalize, v4);
  SHADEBOOK_BIND(reg, quatRotate, v4, v3);
  SHADEBOOK_BIND(reg, quatToMat3, v4);
  SHADEBOOK_BIND(reg, quatFromMat3, m3);
  SHADEBOOK_BIND(reg, quatNlerp, v4, v4, f1);
  SHADEBOOK_BIND(reg, quatSlerp, v4, v4, f1);
  // transform/rotation.glsl
  SHADEBOOK_BIND(reg, rotateX, f1);
  SHADEBOOK_BIND(reg, rotateY, f1);
  SHADEBOOK_BIND(reg, rotateZ, f1);
  SHADEBOOK_BIND(reg, rotateAxis, v3, f1);
  // lighting/attenuation.glsl
  SHADEBOOK_BIND(reg, attenuation, f1, f1, f1, f1);
  SHADEBOOK_BIND(reg, spotFactor, v3, v3, f1);
  SHADEBOOK_BIND(reg, spotFactor, v3, v3, f1, f1);
  SHADEBOOK_BIND(reg, windowedFalloff, f1, f1);
  // lighting/blinn_phong.glsl
  SHADEBOOK_BIND(reg, halfway, v3, v3);
  SHADEBOOK_BIND(reg, blinnPhong, v3, v3, v3, f1);
  SHADEBOOK_BIND(reg, blinnPhongHalfway, v3, v3, v3, f1);
  SHADEBOOK_BIND(reg, blinnPhongNormalization, f1);
  SHADEBOOK_BIND(reg, blinnPhongNormalized, v3, v3, v3, f1);
  // lighting/lambert.glsl
  SHADEBOOK_BIND(reg, lambert, v3, v3);
  // lighting/light_vector.glsl
  SHADEBOOK_BIND(reg, isDirectional, v4);
  SHADEBOOK_BIND(reg, lightVector, v4, v3);
  SHADEBOOK_BIND(reg, lightDistance, v4, v3);
  SHADEBOOK_BIND(reg, viewVector, v3);
  // lighting/phong.glsl
  SHADEBOOK_BIND(reg, reflectedLight, v3, v3);
  SHADEBOOK_BIND(reg, phong, v3, v3, v3, f1);
  // lighting/phong_model.glsl
  using Light = ref::Light<double>;
  using Material = ref::Material<double>;
  SHADEBOOK_BIND(reg, phongLight, Light, Material, v3, v3);
  SHADEBOOK_BIND(reg, blinnPhongLight, Light, Material, v3, v3);
  SHADEBOOK_BIND(reg, phongShade, Light, Material, v4, v3, v3);
  SHADEBOOK_BIND(reg, blinnPhongShade, Light, Material, v4, v3, v3);
  // lighting/fixed_function.glsl (sb_fixedFunction_lighting takes an array: tests/harness/fixed_function_gl_test.cpp)
  using FFLight = ref::FFLight<double>;
  using FFMaterial = ref::FFMaterial<double>;
  using FFLightModel = ref::FFLightModel<double>;
  using FFColor = ref::FFColor<double>;
  SHADEBOOK_BIND(reg, ffFaceMaterial, const FFLightModel&, const FFMaterial&, const FFMaterial&, v4, bool);
  SHADEBOOK_BIND(reg, ffFaceNormal, const FFLightModel&, v3, bool);
  SHADEBOOK_BIND(reg, ffBegin, const FFLightModel&, const FFMaterial&);
  SHADEBOOK_BIND(reg, ffAddLight, FFColor, const FFLightModel&, const FFMaterial&, const FFLight&, v3, v3);
  SHADEBOOK_BIND(reg, ffSceneColor, const FFLightModel&, const FFMaterial&);
  SHADEBOOK_BIND(reg, ffAttenuation, const FFLight&, f1);
  SHADEBOOK_BIND(reg, ffSpotFactor, const FFLight&, v3);
  SHADEBOOK_BIND(reg, ffSpotCosCutoff, f1);
  SHADEBOOK_BIND(reg, ffTrackColor, const FFLightModel&, const FFMaterial&, v4, bool);
}

}  // namespace

const Registry& Registry::library() {
  static const Registry r = [] {
    Registry reg;
    bind_library(reg);
    return reg;
  }();
  return r;
}

}  // namespace shadebook::harness
