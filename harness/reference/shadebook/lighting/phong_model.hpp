// shadebook/lighting/phong_model.hpp: mirror of glsl/shadebook/lighting/phong_model.glsl.
#pragma once

#include <concepts>

#include <glm/glm.hpp>

#include "shadebook/common/safe.hpp"
#include "shadebook/lighting/attenuation.hpp"
#include "shadebook/lighting/blinn_phong.hpp"
#include "shadebook/lighting/lambert.hpp"
#include "shadebook/lighting/light_vector.hpp"
#include "shadebook/lighting/phong.hpp"

namespace shadebook::ref {

// sb_Light
template <std::floating_point T>
struct Light {
  glm::vec<4, T> position{T(0), T(0), T(1), T(0)};
  glm::vec<4, T> ambient{T(0), T(0), T(0), T(1)};
  glm::vec<4, T> diffuse{T(1)};
  glm::vec<4, T> specular{T(1)};
  glm::vec<3, T> spotDirection{T(0), T(0), T(-1)};
  T spotExponent = T(0);
  T spotCosCutoff = T(-1);
  T constantAttenuation = T(1);
  T linearAttenuation = T(0);
  T quadraticAttenuation = T(0);
};

// sb_Material
template <std::floating_point T>
struct Material {
  glm::vec<4, T> emission{T(0), T(0), T(0), T(1)};
  glm::vec<4, T> ambient{T(0.2), T(0.2), T(0.2), T(1)};
  glm::vec<4, T> diffuse{T(0.8), T(0.8), T(0.8), T(1)};
  glm::vec<4, T> specular{T(0), T(0), T(0), T(1)};
  T shininess = T(0);
};

template <std::floating_point T>
glm::vec<3, T> phongModel_light(const Light<T>& light, const Material<T>& material,
                                glm::vec<3, T> position, glm::vec<3, T> N, bool blinn) {
  using V3 = glm::vec<3, T>;
  V3 n = safeNormalize(N, V3(T(0)));
  V3 L = lightVector(light.position, position);
  V3 V = viewVector(position);
  T att = isDirectional(light.position)
              ? T(1)
              : attenuation(lightDistance(light.position, position), light.constantAttenuation,
                            light.linearAttenuation, light.quadraticAttenuation);
  T spot = spotFactor(L, light.spotDirection, light.spotExponent, light.spotCosCutoff);
  T spec = blinn ? blinnPhong(n, L, V, material.shininess) : phong(n, L, V, material.shininess);
  return (att * spot) * (V3(light.ambient) * V3(material.ambient) +
                         V3(light.diffuse) * V3(material.diffuse) * lambert(n, L) +
                         V3(light.specular) * V3(material.specular) * spec);
}

template <std::floating_point T>
glm::vec<3, T> phongLight(const Light<T>& light, const Material<T>& material, glm::vec<3, T> position,
                          glm::vec<3, T> N) {
  return phongModel_light(light, material, position, N, false);
}

template <std::floating_point T>
glm::vec<3, T> blinnPhongLight(const Light<T>& light, const Material<T>& material,
                               glm::vec<3, T> position, glm::vec<3, T> N) {
  return phongModel_light(light, material, position, N, true);
}

template <std::floating_point T>
glm::vec<4, T> phongShade(const Light<T>& light, const Material<T>& material, glm::vec<4, T> sceneAmbient,
                          glm::vec<3, T> position, glm::vec<3, T> N) {
  using V3 = glm::vec<3, T>;
  V3 rgb = V3(material.emission) + V3(sceneAmbient) * V3(material.ambient) +
           phongLight(light, material, position, N);
  return glm::vec<4, T>(rgb, material.diffuse.a);
}

template <std::floating_point T>
glm::vec<4, T> blinnPhongShade(const Light<T>& light, const Material<T>& material,
                               glm::vec<4, T> sceneAmbient, glm::vec<3, T> position, glm::vec<3, T> N) {
  using V3 = glm::vec<3, T>;
  V3 rgb = V3(material.emission) + V3(sceneAmbient) * V3(material.ambient) +
           blinnPhongLight(light, material, position, N);
  return glm::vec<4, T>(rgb, material.diffuse.a);
}

}  // namespace shadebook::ref
