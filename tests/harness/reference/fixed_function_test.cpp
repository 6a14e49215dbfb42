// Tests of harness/reference/shadebook/lighting/fixed_function.hpp: values worked out by hand from
// the OpenGL 2.1 lighting equation (spec §2.14.1), and the properties the spec states.
#include "shadebook/lighting/fixed_function.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "support.hpp"

namespace {

using namespace shadebook::ref;
using V3 = glm::dvec3;
using V4 = glm::dvec4;
using Lights = std::array<FFLight<double>, SB_FF_MAX_LIGHTS>;

FFLight<double> white_light() {
  FFLight<double> l;
  l.diffuse = V4(1);
  l.specular = V4(1);
  return l;
}

FFColor<double> light1(const FFLightModel<double>& model, const FFMaterial<double>& m, const FFLight<double>& l,
                       V3 P, V3 N, bool front = true, V4 color = V4(1)) {
  Lights ls{};
  ls[0] = l;
  return fixedFunction_lighting(model, m, m, ls, 1, P, N, color, front);
}

TEST(FixedFunction, DirectionalLightByHand) {
  // e + a_cs a_cm + a_cl a_cm + (N.VP) d_cl d_cm + (N.h)^s s_cl s_cm = 0 + 0.04 + 0.02 + 0.8 + 1.
  FFLightModel<double> model;
  FFMaterial<double> m;
  m.specular = V4(1);
  m.shininess = 10;
  FFLight<double> l = white_light();
  l.ambient = V4(0.1, 0.1, 0.1, 1);
  FFColor<double> c = light1(model, m, l, V3(0, 0, -5), V3(0, 0, 1));
  EXPECT_TRUE(sbtest::near(c.primary, V4(1.86, 1.86, 1.86, 1.0), 1e-12));
  EXPECT_TRUE(sbtest::near(c.secondary, V4(0, 0, 0, 1), 0.0));
}

TEST(FixedFunction, PointLightAttenuationByHand) {
  // d = 2: 1 / (1 + 0.5 * 2 + 0.25 * 4) = 1/3 of (0.2 + 0.8 + 0.5), plus the scene's 0.04.
  FFLightModel<double> model;
  model.localViewer = true;
  FFMaterial<double> m;
  m.specular = V4(0.5, 0.5, 0.5, 1);
  FFLight<double> l = white_light();
  l.ambient = V4(1);
  l.position = V4(0, 0, 0, 1);
  l.constantAttenuation = 1;
  l.linearAttenuation = 0.5;
  l.quadraticAttenuation = 0.25;
  EXPECT_NEAR(ffAttenuation(l, 2.0), 1.0 / 3.0, 1e-15);
  EXPECT_NEAR(ffAttenuation(l, 0.0), 1.0, 0.0);  // 1/kc at d = 0
  FFColor<double> c = light1(model, m, l, V3(0, 0, -2), V3(0, 0, 1));
  EXPECT_TRUE(sbtest::near(c.primary, V4(0.54, 0.54, 0.54, 1.0), 1e-12));
}

TEST(FixedFunction, SpotLightByHand) {
  // The vertex is 45 degrees off the spot axis: cos 45 = 0.7071 is outside a 30-degree cone and
  // inside a 60-degree one, where the factor is cos^2 45 = 0.5 and N.VP = cos 45.
  FFLightModel<double> model;
  FFMaterial<double> m;
  FFLight<double> l = white_light();
  l.position = V4(0, 0, 0, 1);
  l.spotDirection = V3(0, 0, -1);
  l.spotExponent = 2;
  l.spotCutoff = 30;
  l.spotCosCutoff = ffSpotCosCutoff(30.0);
  EXPECT_NEAR(l.spotCosCutoff, std::sqrt(3.0) / 2, 1e-15);
  V3 P(1, 0, -1), N(0, 0, 1);
  EXPECT_EQ(ffSpotFactor(l, glm::normalize(-P)), 0.0);
  EXPECT_TRUE(sbtest::near(light1(model, m, l, P, N).primary, V4(0.04, 0.04, 0.04, 1), 1e-15));
  l.spotCutoff = 60;
  l.spotCosCutoff = ffSpotCosCutoff(60.0);
  EXPECT_NEAR(ffSpotFactor(l, glm::normalize(-P)), 0.5, 1e-15);
  double v = 0.04 + 0.5 * 0.8 / std::sqrt(2.0);
  EXPECT_TRUE(sbtest::near(light1(model, m, l, P, N).primary, V4(v, v, v, 1), 1e-12));
}

TEST(FixedFunction, ZeroShininessHasNoPowZeroZero) {
  // N.L > 0 but N.h < 0: (N.h)+^0 = 0^0 = 1, so the whole specular colour; 0 for shininess 1.
  FFLightModel<double> model;
  model.ambient = V4(0, 0, 0, 1);
  FFMaterial<double> m;
  m.ambient = V4(0, 0, 0, 1);
  m.diffuse = V4(0, 0, 0, 1);
  m.specular = V4(1);
  FFLight<double> l = white_light();
  l.position = V4(0.6, 0, -0.8, 0);
  V3 N(0, 0, -1), P(0, 0, -1);
  EXPECT_NEAR(light1(model, m, l, P, N).primary.x, 1.0, 0.0);
  m.shininess = 1;
  EXPECT_NEAR(light1(model, m, l, P, N).primary.x, 0.0, 0.0);
}

// Random but valid GL state, in double.
struct Rng {
  std::mt19937_64 g{12345};
  double u(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(g); }
  V3 dir() {
    V3 v;
    do v = V3(u(-1, 1), u(-1, 1), u(-1, 1));
    while (glm::dot(v, v) < 0.01 || glm::dot(v, v) > 1);
    return glm::normalize(v);
  }
  V4 col() { return V4(u(0, 1), u(0, 1), u(0, 1), u(0, 1)); }
  FFLight<double> light() {
    FFLight<double> l;
    l.ambient = col();
    l.diffuse = col();
    l.specular = col();
    l.position = u(0, 1) < 0.5 ? V4(dir(), 0) : V4(u(-4, 4), u(-4, 4), u(-4, 4), 1);
    l.spotDirection = dir();
    l.spotExponent = u(0, 64);
    l.spotCutoff = u(0, 1) < 0.5 ? 180.0 : u(5, 90);
    l.spotCosCutoff = ffSpotCosCutoff(l.spotCutoff);
    l.constantAttenuation = u(0.2, 2);
    l.linearAttenuation = u(0, 1);
    l.quadraticAttenuation = u(0, 1);
    return l;
  }
  FFMaterial<double> material() {
    FFMaterial<double> m;
    m.emission = col();
    m.ambient = col();
    m.diffuse = col();
    m.specular = col();
    m.shininess = u(0, 128);
    return m;
  }
};

TEST(FixedFunction, DirectionalLightHasNoAttenuation) {
  Rng r;
  for (int i = 0; i < 200; ++i) {
    FFLightModel<double> model;
    FFMaterial<double> m = r.material();
    FFLight<double> l = r.light();
    l.position.w = 0;
    V3 P(r.u(-3, 3), r.u(-3, 3), r.u(-6, -1)), N = r.dir();
    FFColor<double> a = light1(model, m, l, P, N);
    l.constantAttenuation = 0.01;
    l.linearAttenuation = 7;
    l.quadraticAttenuation = 3;
    FFColor<double> b = light1(model, m, l, P, N);
    EXPECT_EQ(a.primary, b.primary);
  }
}

TEST(FixedFunction, Cutoff180IsNoCone) {
  Rng r;
  for (int i = 0; i < 200; ++i) {
    FFLight<double> l = r.light();
    l.spotCutoff = 180;
    l.spotCosCutoff = ffSpotCosCutoff(180.0);
    EXPECT_EQ(l.spotCosCutoff, -1.0);
    EXPECT_EQ(ffSpotFactor(l, r.dir()), 1.0);  // whatever the exponent and direction
  }
}

TEST(FixedFunction, OutsideTheConeTheLightContributesNothing) {
  Rng r;
  int outside = 0;
  for (int i = 0; i < 400; ++i) {
    FFLightModel<double> model;
    FFMaterial<double> m = r.material();
    FFLight<double> l = r.light();
    l.spotCutoff = r.u(5, 60);
    l.spotCosCutoff = ffSpotCosCutoff(l.spotCutoff);
    V3 P(r.u(-3, 3), r.u(-3, 3), r.u(-6, -1)), N = r.dir();
    V3 VP = l.position.w != 0 ? glm::normalize(V3(l.position) - P) : glm::normalize(V3(l.position));
    if (glm::dot(-VP, glm::normalize(l.spotDirection)) >= l.spotCosCutoff) continue;
    ++outside;
    FFColor<double> c = light1(model, m, l, P, N);
    EXPECT_EQ(c.primary, ffSceneColor(model, m));  // not even its ambient term
  }
  EXPECT_GT(outside, 100);
}

TEST(FixedFunction, TwoSidedFlipsTheNormalAndTakesTheBackMaterial) {
  Rng r;
  for (int i = 0; i < 200; ++i) {
    FFLightModel<double> model;
    model.localViewer = i % 2 == 0;
    FFMaterial<double> front = r.material(), back = r.material();
    Lights ls{};
    for (auto& l : ls) l = r.light();
    V3 P(r.u(-3, 3), r.u(-3, 3), r.u(-6, -1)), N = r.dir();
    model.twoSide = true;
    FFColor<double> b = fixedFunction_lighting(model, front, back, ls, 3, P, N, V4(1), false);
    FFColor<double> f = fixedFunction_lighting(model, front, back, ls, 3, P, N, V4(1), true);
    model.twoSide = false;
    FFColor<double> flipped = fixedFunction_lighting(model, back, front, ls, 3, P, -N, V4(1), true);
    EXPECT_EQ(b.primary, flipped.primary);
    // One-sided: a back face gets the front colour.
    EXPECT_EQ(fixedFunction_lighting(model, front, back, ls, 3, P, N, V4(1), false).primary, f.primary);
  }
}

TEST(FixedFunction, SeparateSpecularMovesSpecularIntoTheSecondaryColour) {
  Rng r;
  for (int i = 0; i < 200; ++i) {
    FFLightModel<double> model;
    FFMaterial<double> m = r.material();
    Lights ls{};
    for (auto& l : ls) l = r.light();
    V3 P(r.u(-3, 3), r.u(-3, 3), r.u(-6, -1)), N = r.dir();
    FFColor<double> single = fixedFunction_lighting(model, m, m, ls, 4, P, N, V4(1), true);
    EXPECT_EQ(single.secondary, V4(0, 0, 0, 1));
    model.separateSpecular = true;
    FFColor<double> sep = fixedFunction_lighting(model, m, m, ls, 4, P, N, V4(1), true);
    EXPECT_TRUE(sbtest::near(V3(sep.primary) + V3(sep.secondary), V3(single.primary), 1e-12));
    EXPECT_EQ(sep.secondary.w, 1.0);
    EXPECT_EQ(sep.primary.w, m.diffuse.w);
    m.specular = V4(0, 0, 0, 1);  // no specular colour: nothing to move
    EXPECT_EQ(V3(fixedFunction_lighting(model, m, m, ls, 4, P, N, V4(1), true).secondary), V3(0));
  }
}

TEST(FixedFunction, ColourMaterialReplacesAmbientAndDiffuse) {
  Rng r;
  for (int i = 0; i < 200; ++i) {
    FFLightModel<double> model;
    model.twoSide = true;
    FFMaterial<double> m = r.material();
    Lights ls{};
    for (auto& l : ls) l = r.light();
    V3 P(r.u(-3, 3), r.u(-3, 3), r.u(-6, -1)), N = r.dir();
    V4 color = r.col();
    FFMaterial<double> tracked = m;
    tracked.ambient = color;
    tracked.diffuse = color;
    model.colorMaterial = SB_FF_COLOR_MATERIAL_AMBIENT_AND_DIFFUSE;
    FFColor<double> a = fixedFunction_lighting(model, m, m, ls, 2, P, N, color, true);
    model.colorMaterial = SB_FF_COLOR_MATERIAL_NONE;
    FFColor<double> b = fixedFunction_lighting(model, tracked, tracked, ls, 2, P, N, color, true);
    EXPECT_EQ(a.primary, b.primary);
    EXPECT_EQ(a.primary.w, color.w);  // alpha follows the (tracked) diffuse colour
    // Front only: the back face keeps its material.
    model.colorMaterial = SB_FF_COLOR_MATERIAL_DIFFUSE;
    model.colorMaterialFace = SB_FF_FACE_FRONT;
    FFColor<double> back = fixedFunction_lighting(model, m, m, ls, 2, P, N, color, false);
    model.colorMaterial = SB_FF_COLOR_MATERIAL_NONE;
    EXPECT_EQ(back.primary, fixedFunction_lighting(model, m, m, ls, 2, P, N, color, false).primary);
    EXPECT_EQ(ffTrackColor(model, m, color, false).ambient, m.ambient);  // mode NONE: unchanged
  }
}

TEST(FixedFunction, EveryOutputFiniteAndFloatTracksDouble) {
  Rng r;
  for (int i = 0; i < 500; ++i) {
    FFLightModel<double> model;
    model.localViewer = i % 2 == 0;
    model.separateSpecular = i % 3 == 0;
    FFMaterial<double> m = r.material();
    Lights ls{};
    for (auto& l : ls) l = r.light();
    V3 P(r.u(-3, 3), r.u(-3, 3), r.u(-6, -1)), N = r.dir();
    FFColor<double> d = fixedFunction_lighting(model, m, m, ls, 8, P, N, V4(1), true);
    // The same state in float.
    FFLightModel<float> mf{glm::vec4(model.ambient), model.localViewer, model.twoSide, model.separateSpecular,
                           model.colorMaterial, model.colorMaterialFace};
    FFMaterial<float> matf{glm::vec4(m.emission), glm::vec4(m.ambient), glm::vec4(m.diffuse), glm::vec4(m.specular),
                           float(m.shininess)};
    std::array<FFLight<float>, SB_FF_MAX_LIGHTS> lf{};
    for (std::size_t k = 0; k < ls.size(); ++k) {
      const auto& l = ls[k];
      lf[k] = {glm::vec4(l.ambient), glm::vec4(l.diffuse), glm::vec4(l.specular), glm::vec4(l.position),
               glm::vec3(l.spotDirection), float(l.spotExponent), float(l.spotCutoff), float(l.spotCosCutoff),
               float(l.constantAttenuation), float(l.linearAttenuation), float(l.quadraticAttenuation)};
    }
    FFColor<float> f = fixedFunction_lighting(mf, matf, matf, lf, 8, glm::vec3(P), glm::vec3(N), glm::vec4(1), true);
    for (int c = 0; c < 4; ++c) {
      ASSERT_TRUE(std::isfinite(f.primary[c]) && std::isfinite(f.secondary[c]));
      // Near a cone's edge or a shininess-128 highlight float moves the result a little more.
      EXPECT_NEAR(f.primary[c], d.primary[c], 2e-3 * (1 + std::abs(d.primary[c]))) << i;
    }
  }
}

TEST(FixedFunction, PiecesComposeAndTheBlockFormAgrees) {
  Rng r;
  for (int i = 0; i < 100; ++i) {
    FFLightModel<double> model;
    model.twoSide = i % 2 == 0;
    model.localViewer = i % 3 == 0;
    model.colorMaterial = i % 5 == 0 ? SB_FF_COLOR_MATERIAL_DIFFUSE : SB_FF_COLOR_MATERIAL_NONE;
    FFLightingBlock<double> block;
    block.lightModel = model;
    block.frontMaterial = r.material();
    block.backMaterial = r.material();
    for (auto& l : block.lights) l = r.light();
    block.lightCount = i % 9;
    V3 P(r.u(-3, 3), r.u(-3, 3), r.u(-6, -1)), N = r.dir();
    V4 color = r.col();
    bool front = i % 4 < 2;
    FFMaterial<double> m = ffFaceMaterial(model, block.frontMaterial, block.backMaterial, color, front);
    FFColor<double> c = ffBegin(model, m);
    EXPECT_EQ(c.primary, ffSceneColor(model, m));
    for (int k = 0; k < block.lightCount; ++k)
      c = ffAddLight(c, model, m, block.lights[static_cast<std::size_t>(k)], P, ffFaceNormal(model, N, front));
    FFColor<double> whole = fixedFunction_lightingBlock(block, P, N, color, front);
    EXPECT_EQ(c.primary, whole.primary);
    EXPECT_EQ(c.secondary, whole.secondary);
    EXPECT_EQ(ffFaceNormal(model, N, front), model.twoSide && !front ? -N : N);
  }
}

TEST(FixedFunction, DegenerateInputsStayFinite) {
  FFLightModel<double> model;
  model.localViewer = true;
  FFMaterial<double> m;
  m.specular = V4(1);
  m.shininess = 128;
  FFLight<double> l = white_light();
  l.position = V4(1, 2, 3, 1);
  l.constantAttenuation = 0;  // all-zero attenuation: GL gives Inf
  l.linearAttenuation = 0;
  l.quadraticAttenuation = 0;
  l.spotDirection = V3(0);
  l.spotCutoff = 45;
  l.spotCosCutoff = ffSpotCosCutoff(45.0);
  for (V3 P : {V3(1, 2, 3), V3(0), V3(1, 2, 2)})
    for (V3 N : {V3(0), V3(0, 0, 1)}) {
      FFColor<double> c = light1(model, m, l, P, N);
      for (int k = 0; k < 4; ++k) EXPECT_TRUE(std::isfinite(c.primary[k]) && std::isfinite(c.secondary[k]));
    }
  FFLight<double> d = white_light();
  d.position = V4(0);  // a zero direction
  FFColor<double> c = light1(model, m, d, V3(0), V3(0, 0, 1));
  for (int k = 0; k < 4; ++k) EXPECT_TRUE(std::isfinite(c.primary[k]));
}

}  // namespace
