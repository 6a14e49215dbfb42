// shadebook/lighting/fixed_function.hpp: mirror of glsl/shadebook/lighting/fixed_function.glsl.
// float: the operations a GPU performs, in the shader's order; double: the oracle.
#pragma once

#include <array>
#include <concepts>

#include <glm/glm.hpp>

#include "shadebook/common/constants.hpp"
#include "shadebook/common/safe.hpp"

namespace shadebook::ref {

inline constexpr int SB_FF_MAX_LIGHTS = 8;

inline constexpr int SB_FF_COLOR_MATERIAL_NONE = 0;
inline constexpr int SB_FF_COLOR_MATERIAL_AMBIENT = 1;
inline constexpr int SB_FF_COLOR_MATERIAL_DIFFUSE = 2;
inline constexpr int SB_FF_COLOR_MATERIAL_AMBIENT_AND_DIFFUSE = 3;
inline constexpr int SB_FF_COLOR_MATERIAL_EMISSION = 4;
inline constexpr int SB_FF_COLOR_MATERIAL_SPECULAR = 5;
inline constexpr int SB_FF_FACE_FRONT = 1;
inline constexpr int SB_FF_FACE_BACK = 2;
inline constexpr int SB_FF_FACE_FRONT_AND_BACK = 3;

// The defaults are GL's for lights 1..7 (light 0 has white diffuse and specular), the default
// material and the default light model (spec §2.14.1, Table 2.10).
template <std::floating_point T>
struct FFLight {
  glm::vec<4, T> ambient{0, 0, 0, 1};
  glm::vec<4, T> diffuse{0, 0, 0, 1};
  glm::vec<4, T> specular{0, 0, 0, 1};
  glm::vec<4, T> position{0, 0, 1, 0};
  glm::vec<3, T> spotDirection{0, 0, -1};
  T spotExponent = 0;
  T spotCutoff = 180;
  T spotCosCutoff = -1;
  T constantAttenuation = 1;
  T linearAttenuation = 0;
  T quadraticAttenuation = 0;
};

template <std::floating_point T>
struct FFMaterial {
  glm::vec<4, T> emission{0, 0, 0, 1};
  glm::vec<4, T> ambient{T(0.2), T(0.2), T(0.2), 1};
  glm::vec<4, T> diffuse{T(0.8), T(0.8), T(0.8), 1};
  glm::vec<4, T> specular{0, 0, 0, 1};
  T shininess = 0;
};

template <std::floating_point T>
struct FFLightModel {
  glm::vec<4, T> ambient{T(0.2), T(0.2), T(0.2), 1};
  bool localViewer = false;
  bool twoSide = false;
  bool separateSpecular = false;
  int colorMaterial = SB_FF_COLOR_MATERIAL_NONE;
  int colorMaterialFace = SB_FF_FACE_FRONT_AND_BACK;
};

template <std::floating_point T>
struct FFColor {
  glm::vec<4, T> primary{0, 0, 0, 0};
  glm::vec<4, T> secondary{0, 0, 0, 1};
};

template <std::floating_point T>
T fixedFunction_pow(T x, T y) {
  return x > T(0) ? glm::pow(x, y) : (y > T(0) ? T(0) : T(1));  // 0^0 = 1
}

template <std::floating_point T>
glm::vec<4, T> ffSceneColor(const FFLightModel<T>& model, const FFMaterial<T>& material) {
  using V3 = glm::vec<3, T>;
  return glm::vec<4, T>(V3(material.emission) + V3(model.ambient) * V3(material.ambient), material.diffuse.w);
}

template <std::floating_point T>
T ffAttenuation(const FFLight<T>& light, T d) {
  glm::vec<3, T> k(light.constantAttenuation, light.linearAttenuation, light.quadraticAttenuation);
  return T(1) / glm::max(glm::dot(k, glm::vec<3, T>(T(1), d, d * d)), T(SB_TINY));
}

template <std::floating_point T>
T ffSpotFactor(const FFLight<T>& light, glm::vec<3, T> VP) {
  T spot = T(1);
  if (light.spotCutoff < T(180)) {
    glm::vec<3, T> s = safeNormalize(light.spotDirection, glm::vec<3, T>(0, 0, -1));
    T sd = glm::dot(-VP, s);
    spot = sd >= light.spotCosCutoff ? fixedFunction_pow(sd, light.spotExponent) : T(0);
  }
  return spot;
}

template <std::floating_point T>
T ffSpotCosCutoff(T spotCutoff) {
  return spotCutoff >= T(180) ? T(-1) : glm::cos(spotCutoff * T(SB_PI / 180.0));
}

template <std::floating_point T>
FFMaterial<T> ffTrackColor(const FFLightModel<T>& model, const FFMaterial<T>& material, glm::vec<4, T> color,
                           bool back) {
  bool face = model.colorMaterialFace == SB_FF_FACE_FRONT_AND_BACK ||
              model.colorMaterialFace == (back ? SB_FF_FACE_BACK : SB_FF_FACE_FRONT);
  int mode = face ? model.colorMaterial : SB_FF_COLOR_MATERIAL_NONE;
  FFMaterial<T> m = material;
  if (mode == SB_FF_COLOR_MATERIAL_AMBIENT || mode == SB_FF_COLOR_MATERIAL_AMBIENT_AND_DIFFUSE) {
    m.ambient = color;
  }
  if (mode == SB_FF_COLOR_MATERIAL_DIFFUSE || mode == SB_FF_COLOR_MATERIAL_AMBIENT_AND_DIFFUSE) {
    m.diffuse = color;
  }
  if (mode == SB_FF_COLOR_MATERIAL_EMISSION) {
    m.emission = color;
  }
  if (mode == SB_FF_COLOR_MATERIAL_SPECULAR) {
    m.specular = color;
  }
  return m;
}

template <std::floating_point T>
FFColor<T> ffAddLight(FFColor<T> acc, const FFLightModel<T>& model, const FFMaterial<T>& material,
                      const FFLight<T>& light, glm::vec<3, T> P, glm::vec<3, T> N) {
  using V3 = glm::vec<3, T>;
  V3 VP;
  T att = T(1);
  if (light.position.w != T(0)) {
    V3 v = V3(light.position) / light.position.w - P;
    T invD = glm::inversesqrt(glm::max(glm::dot(v, v), T(SB_TINY)));  // P at the light: VP = 0
    VP = v * invD;
    att = ffAttenuation(light, T(1) / invD);
  } else {
    VP = safeNormalize(V3(light.position), V3(0, 0, 1));
  }
  att *= ffSpotFactor(light, VP);

  V3 h = model.localViewer ? VP - safeNormalize(P, V3(0, 0, -1)) : VP + V3(0, 0, 1);
  h = safeNormalize(h, V3(0));

  T nl = glm::dot(N, VP);
  T nh = glm::dot(N, h);
  T kd = glm::max(nl, T(0)) * att;
  T ks = (nl > T(0) ? fixedFunction_pow(glm::max(nh, T(0)), glm::clamp(material.shininess, T(0), T(128))) : T(0)) * att;

  V3 p = V3(acc.primary);
  p = att * (V3(light.ambient) * V3(material.ambient)) + p;
  p = kd * (V3(light.diffuse) * V3(material.diffuse)) + p;
  if (model.separateSpecular) {
    V3 s = V3(acc.secondary);
    s = ks * (V3(light.specular) * V3(material.specular)) + s;
    acc.secondary = glm::vec<4, T>(s, acc.secondary.w);
  } else {
    p = ks * (V3(light.specular) * V3(material.specular)) + p;
  }
  acc.primary = glm::vec<4, T>(p, acc.primary.w);
  return acc;
}

template <std::floating_point T>
FFMaterial<T> ffFaceMaterial(const FFLightModel<T>& model, const FFMaterial<T>& front, const FFMaterial<T>& back,
                             glm::vec<4, T> color, bool frontFacing) {
  bool useBack = model.twoSide && !frontFacing;
  FFMaterial<T> m = useBack ? back : front;
  if (model.colorMaterial != SB_FF_COLOR_MATERIAL_NONE) {
    m = ffTrackColor(model, m, color, useBack);
  }
  return m;
}

template <std::floating_point T>
glm::vec<3, T> ffFaceNormal(const FFLightModel<T>& model, glm::vec<3, T> N, bool frontFacing) {
  return model.twoSide && !frontFacing ? -N : N;
}

template <std::floating_point T>
FFColor<T> ffBegin(const FFLightModel<T>& model, const FFMaterial<T>& material) {
  FFColor<T> c;
  c.primary = ffSceneColor(model, material);
  c.secondary = glm::vec<4, T>(0, 0, 0, 1);
  return c;
}

template <std::floating_point T>
FFColor<T> fixedFunction_lighting(const FFLightModel<T>& model, const FFMaterial<T>& front, const FFMaterial<T>& back,
                                  const std::array<FFLight<T>, SB_FF_MAX_LIGHTS>& lights, int lightCount,
                                  glm::vec<3, T> P, glm::vec<3, T> N, glm::vec<4, T> color, bool frontFacing) {
  FFMaterial<T> m = ffFaceMaterial(model, front, back, color, frontFacing);
  glm::vec<3, T> n = ffFaceNormal(model, N, frontFacing);
  FFColor<T> c = ffBegin(model, m);
  for (int i = 0; i < SB_FF_MAX_LIGHTS; ++i) {
    if (i < lightCount) {
      c = ffAddLight(c, model, m, lights[static_cast<std::size_t>(i)], P, n);
    }
  }
  return c;
}

// The uniform block sb_FFLightingBlock as a struct: what the GLSL reads from the block, passed here.
template <std::floating_point T>
struct FFLightingBlock {
  std::array<FFLight<T>, SB_FF_MAX_LIGHTS> lights{};
  FFMaterial<T> frontMaterial;
  FFMaterial<T> backMaterial;
  FFLightModel<T> lightModel;
  int lightCount = 0;
};

template <std::floating_point T>
FFColor<T> fixedFunction_lightingBlock(const FFLightingBlock<T>& block, glm::vec<3, T> P, glm::vec<3, T> N,
                                       glm::vec<4, T> color, bool frontFacing) {
  return fixedFunction_lighting(block.lightModel, block.frontMaterial, block.backMaterial, block.lights,
                                block.lightCount, P, N, color, frontFacing);
}

}  // namespace shadebook::ref
