// The proof of shadebook/lighting/fixed_function.glsl: the same vertices lit twice in Mesa, once by
// the fixed-function pipeline of a compatibility context (GL_LIGHTING, glLight*, glMaterial*,
// glLightModel*, glColorMaterial) and once by shadebook's GLSL in a core context, compared per
// vertex and channel; both are also held to the error budget of the equation against the double
// reference.
//
// One vertex per pixel, into RGBA32F targets with colour clamping off. The fixed-function side
// draws each vertex as the provoking vertex of a flat-shaded triangle that covers just its pixel's
// centre, wound front- or back-facing: a GL_POINT is always front-facing, so two-sided lighting's
// back colour could never be seen through points. A fragment shader with no vertex shader keeps
// the vertex stage fixed-function and writes gl_Color and gl_SecondaryColor to two targets, so the
// primary and secondary colours are compared apart. The shader side draws GL_POINTs.
//
// SHADEBOOK_FF_CONFIGS (default 2000) and SHADEBOOK_FF_SEED (default 20261212) set the run.
#include <unistd.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "shadebook/harness/backend.hpp"
#include "shadebook/harness/render_gl.hpp"
#include "shadebook/lighting/fixed_function.hpp"
#include "shadebook/preprocess/preprocess.hpp"
#include "worker.hpp"

namespace {

namespace h = shadebook::harness;
namespace ref = shadebook::ref;
namespace pp = shadebook::pp;

constexpr int kPerConfig = 16;  // vertices per configuration
constexpr int kWidth = 256;
constexpr int kMaxLights = ref::SB_FF_MAX_LIGHTS;

// ---- configurations ------------------------------------------------------------------------

struct Config {
  ref::FFLightModel<float> model;
  ref::FFMaterial<float> front, back;
  std::array<ref::FFLight<float>, kMaxLights> lights{};
  int count = 0;
};

struct Sample {
  glm::vec3 P{0}, N{0};
  glm::vec4 color{1};
  bool front = true;
  std::array<glm::vec3, 3> tri{};  // eye-space triangle in drawing order; tri[2] (provoking) == P
};

std::uint64_t env_u64(const char* name, std::uint64_t fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::strtoull(v, nullptr, 10) : fallback;
}

// glFrustum(-1, 1, -1, 1, 1, 20), column-major.
constexpr float kNear = 1, kFar = 20;
const float kProjection[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -(kFar + kNear) / (kFar - kNear), -1,
                               0, 0, -2 * kFar * kNear / (kFar - kNear), 0};

// Mesa's spot cosine (src/mesa/main/light.c): cosf of the cutoff in radians, formed in double.
float mesa_cos_cutoff(float cutoff) {
  return cutoff >= 180.0f ? -1.0f : std::cos(static_cast<float>(cutoff * M_PI / 180.0));
}

struct LightingRun {
  std::uint64_t seed = 0;
  std::vector<Config> configs;
  std::vector<Sample> samples;  // configs.size() * kPerConfig
  int height = 0;
};

LightingRun make_run(std::size_t nconfigs, std::uint64_t seed) {
  LightingRun run;
  run.seed = seed;
  std::mt19937_64 g(seed);
  auto u = [&](float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(g); };
  auto coin = [&](double p) { return std::uniform_real_distribution<double>(0, 1)(g) < p; };
  auto dir = [&] {
    glm::vec3 v;
    do v = glm::vec3(u(-1, 1), u(-1, 1), u(-1, 1));
    while (glm::dot(v, v) < 0.01f || glm::dot(v, v) > 1.0f);
    return glm::normalize(v);
  };
  auto col = [&](float hi = 1) { return glm::vec4(u(0, hi), u(0, hi), u(0, hi), u(0, 1)); };
  auto shininess = [&](bool zero) {
    double r = std::uniform_real_distribution<double>(0, 1)(g);
    return zero ? 0.0f : r < 0.15 ? 128.0f : r < 0.45 ? std::floor(u(1, 129)) : u(0, 128);
  };
  auto material = [&](bool zero_shininess) {
    ref::FFMaterial<float> m;
    m.emission = col(0.3f);
    m.ambient = col();
    m.diffuse = col();
    m.specular = col();
    m.shininess = shininess(zero_shininess);
    return m;
  };
  // Mesa compiles one program per "key" (which lights, directional or not, spot or not, attenuated
  // or not, the light model's switches, colour material, zero shininess): draw a structure, then
  // kPerKey configurations of values under it, so llvmpipe compiles ~nconfigs/kPerKey programs.
  constexpr std::size_t kPerKey = 8;
  struct LightKind {
    bool directional, spot, attenuated;
  };
  while (run.configs.size() < nconfigs) {
    Config key;
    key.count = coin(0.05) ? 0 : std::min(static_cast<int>(std::floor(u(1, 9))), kMaxLights);
    key.model.localViewer = coin(0.5);
    key.model.twoSide = coin(0.5);
    key.model.separateSpecular = coin(0.5);
    if (coin(0.3)) {
      static const int modes[] = {ref::SB_FF_COLOR_MATERIAL_AMBIENT, ref::SB_FF_COLOR_MATERIAL_DIFFUSE,
                                  ref::SB_FF_COLOR_MATERIAL_AMBIENT_AND_DIFFUSE, ref::SB_FF_COLOR_MATERIAL_EMISSION,
                                  ref::SB_FF_COLOR_MATERIAL_SPECULAR};
      static const int faces[] = {ref::SB_FF_FACE_FRONT, ref::SB_FF_FACE_BACK, ref::SB_FF_FACE_FRONT_AND_BACK};
      key.model.colorMaterial = modes[g() % 5];
      key.model.colorMaterialFace = faces[g() % 3];
    }
    const bool front_zero = coin(0.12), back_zero = coin(0.12);
    std::array<LightKind, kMaxLights> kinds{};
    for (auto& k : kinds) k = {coin(0.4), coin(0.5), coin(0.6)};
    for (std::size_t v = 0; v < kPerKey && run.configs.size() < nconfigs; ++v) {
      Config cf = key;
      cf.model.ambient = col(0.5f);
      cf.front = material(front_zero);
      cf.back = material(back_zero);
      for (int i = 0; i < kMaxLights; ++i) {
        const LightKind& k = kinds[static_cast<std::size_t>(i)];
        ref::FFLight<float>& l = cf.lights[static_cast<std::size_t>(i)];
        l.ambient = col(0.5f);
        l.diffuse = col();
        l.specular = col();
        l.position = k.directional ? glm::vec4(dir() * u(0.5f, 2.0f), 0.0f)
                                   : glm::vec4(u(-6, 6), u(-6, 6), u(-12, 4), 1.0f);
        if (k.spot) {
          l.spotCutoff = coin(0.1) ? 90.0f : std::floor(u(5, 90)) + (coin(0.5) ? 0.0f : u(0, 1));
          l.spotExponent = coin(0.1) ? 0.0f : u(0, 128);
          // Aim near the vertices' frustum so that cones cover some of them.
          glm::vec3 target(u(-4, 4), u(-4, 4), u(-12, -2));
          glm::vec3 from = l.position.w != 0 ? glm::vec3(l.position) : glm::vec3(0);
          l.spotDirection = l.position.w != 0 && coin(0.8) ? (target - from) * u(0.3f, 3.0f) : dir();
        }
        l.spotCosCutoff = mesa_cos_cutoff(l.spotCutoff);
        if (k.attenuated) {
          l.constantAttenuation = u(0.1f, 2.0f);
          l.linearAttenuation = coin(0.3) ? 0.0f : u(0, 1);
          l.quadraticAttenuation = coin(0.3) ? 0.0f : u(0, 0.5f);
        }
      }
      run.configs.push_back(cf);
    }
  }
  const int total = static_cast<int>(nconfigs) * kPerConfig;
  run.height = (total + kWidth - 1) / kWidth;
  const double W = kWidth, H = run.height;
  for (int s = 0; s < total; ++s) {
    Sample smp;
    const double px = s % kWidth, py = s / kWidth;
    const double ze = -static_cast<double>(u(1.5f, 15.0f));
    auto eye = [&](double wx, double wy) {  // window position at eye depth ze -> eye space
      double nx = 2 * wx / W - 1, ny = 2 * wy / H - 1;
      return glm::vec3(static_cast<float>(nx * -ze), static_cast<float>(ny * -ze), static_cast<float>(ze));
    };
    // The triangle (0.05, 0.05), (1.2, 0.05), (0.05, 1.2) in the pixel covers its centre and no
    // other; counter-clockwise is front-facing, and the last vertex is the provoking one.
    glm::vec3 a = eye(px + 0.05, py + 0.05), b = eye(px + 1.2, py + 0.05), c = eye(px + 0.05, py + 1.2);
    smp.front = coin(0.5);
    smp.tri = smp.front ? std::array<glm::vec3, 3>{a, b, c} : std::array<glm::vec3, 3>{a, c, b};
    smp.P = smp.tri[2];
    smp.N = dir();
    smp.color = col();
    run.samples.push_back(smp);
  }
  return run;
}

// ---- the two renderings ---------------------------------------------------------------------

struct Targets {
  GLuint fbo = 0;
  GLuint tex[2] = {0, 0};
};

Targets make_targets(const h::Gl& gl, int w, int hgt) {
  Targets t;
  gl.GenFramebuffers(1, &t.fbo);
  gl.BindFramebuffer(GL_FRAMEBUFFER, t.fbo);
  gl.GenTextures(2, t.tex);
  for (int i = 0; i < 2; ++i) {
    gl.BindTexture(GL_TEXTURE_2D, t.tex[i]);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, w, hgt, 0, GL_RGBA, GL_FLOAT, nullptr);
    gl.FramebufferTexture2D(GL_FRAMEBUFFER, static_cast<GLenum>(GL_COLOR_ATTACHMENT0 + i), GL_TEXTURE_2D, t.tex[i], 0);
  }
  const GLenum bufs[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
  gl.DrawBuffers(2, bufs);
  if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw h::GlError("RGBA32F framebuffer incomplete");
  gl.Viewport(0, 0, w, hgt);
  h::check_gl(gl, "framebuffer");
  return t;
}

// Reads both targets: 8 floats per pixel (primary rgba, secondary rgba), as raw bytes.
std::string read_targets(const h::Gl& gl, int w, int hgt) {
  std::vector<float> a(static_cast<std::size_t>(w * hgt * 4)), b(a.size());
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
  gl.ReadPixels(0, 0, w, hgt, GL_RGBA, GL_FLOAT, a.data());
  gl.ReadBuffer(GL_COLOR_ATTACHMENT1);
  gl.ReadPixels(0, 0, w, hgt, GL_RGBA, GL_FLOAT, b.data());
  h::check_gl(gl, "read back");
  std::string out(a.size() * 2 * sizeof(float), '\0');
  for (std::size_t p = 0; p < a.size() / 4; ++p) {
    std::memcpy(&out[(p * 8) * sizeof(float)], &a[p * 4], 4 * sizeof(float));
    std::memcpy(&out[(p * 8 + 4) * sizeof(float)], &b[p * 4], 4 * sizeof(float));
  }
  return out;
}

GLuint compile(const h::Gl& gl, GLenum type, const std::string& src, const pp::SourceMap* map) {
  return h::compile_shader(gl, type, src, map);
}

GLuint link(const h::Gl& gl, std::initializer_list<GLuint> shaders,
            std::initializer_list<std::pair<GLuint, const char*>> attribs = {}) {
  return h::link_program(gl, shaders, attribs);
}

GLenum gl_mode(int m) {
  switch (m) {
    case ref::SB_FF_COLOR_MATERIAL_AMBIENT: return h::ff::AMBIENT;
    case ref::SB_FF_COLOR_MATERIAL_DIFFUSE: return h::ff::DIFFUSE;
    case ref::SB_FF_COLOR_MATERIAL_EMISSION: return h::ff::EMISSION;
    case ref::SB_FF_COLOR_MATERIAL_SPECULAR: return h::ff::SPECULAR;
    default: return h::ff::AMBIENT_AND_DIFFUSE;
  }
}

GLenum gl_face(int f) {
  return f == ref::SB_FF_FACE_FRONT ? GL_FRONT : f == ref::SB_FF_FACE_BACK ? GL_BACK : GL_FRONT_AND_BACK;
}

struct Rendered {
  std::string info;  // backend, renderer, version
  std::string pixels;
};

std::string pack(const Rendered& r) { return r.info + '\n' + r.pixels; }
Rendered unpack(const std::string& s) {
  auto nl = s.find('\n');
  return {s.substr(0, nl), nl == std::string::npos ? std::string() : s.substr(nl + 1)};
}

std::string describe_context(const h::Opened& o) {
  return std::string(o.backend->name()) + " (" + o.context->info().platform + "), " + o.context->info().renderer +
         ", " + o.context->info().version;
}

// The driver's pipeline.
std::string render_fixed_function(const LightingRun& run, const std::string& driver) {
  h::Opened o = h::open_first({"egl", "osmesa"}, driver, {h::Api::gl_compat, 3, 0});
  const h::Gl& gl = o.context->gl();
  h::RenderGl x;
  x.load(*o.context);
  const Targets targets = make_targets(gl, kWidth, run.height);
  (void)targets;  // bound until the context goes
  x.need(x.ClampColor, "ClampColor")(h::ff::CLAMP_VERTEX_COLOR, GL_FALSE);
  x.ClampColor(h::ff::CLAMP_FRAGMENT_COLOR, GL_FALSE);
  x.ClampColor(GL_CLAMP_READ_COLOR, GL_FALSE);
  x.need(x.ClearColor, "ClearColor")(-1, -1, -1, -1);
  x.need(x.Clear, "Clear")(GL_COLOR_BUFFER_BIT);
  // Fixed-function vertex processing, a fragment shader only to see both colours apart.
  GLuint fs = compile(gl, GL_FRAGMENT_SHADER,
                      "#version 120\nvoid main() { gl_FragData[0] = gl_Color; gl_FragData[1] = gl_SecondaryColor; }\n",
                      nullptr);
  GLuint prog = link(gl, {fs});
  gl.UseProgram(prog);
  x.need(x.MatrixMode, "MatrixMode")(h::ff::PROJECTION);
  x.need(x.LoadMatrixf, "LoadMatrixf")(kProjection);
  x.MatrixMode(h::ff::MODELVIEW);
  x.need(x.LoadIdentity, "LoadIdentity")();  // eye space = object space: positions pass exactly
  x.need(x.ShadeModel, "ShadeModel")(h::ff::FLAT);
  x.need(x.Enable, "Enable")(h::ff::LIGHTING);
  gl.Disable(h::ff::NORMALIZE);
  gl.Disable(h::ff::RESCALE_NORMAL);
  gl.Disable(GL_CULL_FACE);
  gl.Disable(GL_DEPTH_TEST);
  h::check_gl(gl, "fixed-function setup");
  auto lightfv = x.need(x.Lightfv, "Lightfv");
  auto lightf = x.need(x.Lightf, "Lightf");
  auto materialfv = x.need(x.Materialfv, "Materialfv");
  auto materialf = x.need(x.Materialf, "Materialf");
  auto model_fv = x.need(x.LightModelfv, "LightModelfv");
  auto model_i = x.need(x.LightModeli, "LightModeli");
  auto begin = x.need(x.Begin, "Begin");
  auto end = x.need(x.End, "End");
  auto color4 = x.need(x.Color4fv, "Color4fv");
  auto normal3 = x.need(x.Normal3fv, "Normal3fv");
  auto vertex3 = x.need(x.Vertex3fv, "Vertex3fv");
  auto colormat = x.need(x.ColorMaterial, "ColorMaterial");
  for (std::size_t c = 0; c < run.configs.size(); ++c) {
    const Config& cf = run.configs[c];
    for (int i = 0; i < kMaxLights; ++i) {
      const GLenum L = static_cast<GLenum>(h::ff::LIGHT0 + i);
      if (i >= cf.count) {
        gl.Disable(L);
        continue;
      }
      const auto& l = cf.lights[static_cast<std::size_t>(i)];
      x.Enable(L);
      lightfv(L, h::ff::AMBIENT, &l.ambient[0]);
      lightfv(L, h::ff::DIFFUSE, &l.diffuse[0]);
      lightfv(L, h::ff::SPECULAR, &l.specular[0]);
      lightfv(L, h::ff::POSITION, &l.position[0]);
      lightfv(L, h::ff::SPOT_DIRECTION, &l.spotDirection[0]);
      lightf(L, h::ff::SPOT_EXPONENT, l.spotExponent);
      lightf(L, h::ff::SPOT_CUTOFF, l.spotCutoff);
      lightf(L, h::ff::CONSTANT_ATTENUATION, l.constantAttenuation);
      lightf(L, h::ff::LINEAR_ATTENUATION, l.linearAttenuation);
      lightf(L, h::ff::QUADRATIC_ATTENUATION, l.quadraticAttenuation);
    }
    gl.Disable(h::ff::COLOR_MATERIAL);  // before glMaterial: a tracked colour ignores glMaterial
    for (auto [face, m] : {std::pair<GLenum, const ref::FFMaterial<float>*>{GL_FRONT, &cf.front}, {GL_BACK, &cf.back}}) {
      materialfv(face, h::ff::EMISSION, &m->emission[0]);
      materialfv(face, h::ff::AMBIENT, &m->ambient[0]);
      materialfv(face, h::ff::DIFFUSE, &m->diffuse[0]);
      materialfv(face, h::ff::SPECULAR, &m->specular[0]);
      materialf(face, h::ff::SHININESS, m->shininess);
    }
    model_fv(h::ff::LIGHT_MODEL_AMBIENT, &cf.model.ambient[0]);
    model_i(h::ff::LIGHT_MODEL_LOCAL_VIEWER, cf.model.localViewer);
    model_i(h::ff::LIGHT_MODEL_TWO_SIDE, cf.model.twoSide);
    model_i(h::ff::LIGHT_MODEL_COLOR_CONTROL,
            static_cast<GLint>(cf.model.separateSpecular ? h::ff::SEPARATE_SPECULAR_COLOR : h::ff::SINGLE_COLOR));
    if (cf.model.colorMaterial != ref::SB_FF_COLOR_MATERIAL_NONE) {
      colormat(gl_face(cf.model.colorMaterialFace), gl_mode(cf.model.colorMaterial));
      x.Enable(h::ff::COLOR_MATERIAL);
    }
    h::check_gl(gl, "fixed-function state");
    begin(GL_TRIANGLES);
    for (int k = 0; k < kPerConfig; ++k) {
      const Sample& s = run.samples[c * kPerConfig + static_cast<std::size_t>(k)];
      for (const glm::vec3& v : s.tri) {
        color4(&s.color[0]);
        normal3(&s.N[0]);
        vertex3(&v[0]);
      }
    }
    end();
    h::check_gl(gl, "fixed-function draw");
  }
  gl.Finish();
  return pack({describe_context(o), read_targets(gl, kWidth, run.height)});
}

// std140 words of sb_FFLightingBlock (offsets in the GLSL file's comment).
std::vector<std::uint32_t> block_words(const Config& cf) {
  std::vector<std::uint32_t> w(277, 0);
  auto f = [&](std::size_t at, float v) { w[at] = std::bit_cast<std::uint32_t>(v); };
  auto v4 = [&](std::size_t at, glm::vec4 v) { for (int i = 0; i < 4; ++i) f(at + static_cast<std::size_t>(i), v[i]); };
  for (std::size_t i = 0; i < kMaxLights; ++i) {
    const auto& l = cf.lights[i];
    std::size_t b = i * 28;
    v4(b + 0, l.ambient);
    v4(b + 4, l.diffuse);
    v4(b + 8, l.specular);
    v4(b + 12, l.position);
    for (int k = 0; k < 3; ++k) f(b + 16 + static_cast<std::size_t>(k), l.spotDirection[k]);
    f(b + 19, l.spotExponent);
    f(b + 20, l.spotCutoff);
    f(b + 21, l.spotCosCutoff);
    f(b + 22, l.constantAttenuation);
    f(b + 23, l.linearAttenuation);
    f(b + 24, l.quadraticAttenuation);
  }
  std::size_t b = kMaxLights * 28;
  for (const auto* m : {&cf.front, &cf.back}) {
    v4(b + 0, m->emission);
    v4(b + 4, m->ambient);
    v4(b + 8, m->diffuse);
    v4(b + 12, m->specular);
    f(b + 16, m->shininess);
    b += 20;
  }
  v4(b + 0, cf.model.ambient);
  w[b + 4] = cf.model.localViewer;
  w[b + 5] = cf.model.twoSide;
  w[b + 6] = cf.model.separateSpecular;
  w[b + 7] = static_cast<std::uint32_t>(cf.model.colorMaterial);
  w[b + 8] = static_cast<std::uint32_t>(cf.model.colorMaterialFace);
  w[b + 12] = static_cast<std::uint32_t>(cf.count);
  return w;
}

const char* kVertex = R"(
#include "shadebook/lighting/fixed_function.glsl"
in vec2 pixel;
in vec3 eyePosition;
in vec3 normal;
in vec4 vertexColor;
in float facing;
uniform vec2 size;
flat out vec4 primaryColor;
flat out vec4 secondaryColor;
void main() {
    sb_FFColor c = sb_fixedFunction_lightingBlock(eyePosition, normal, vertexColor, facing > 0.5);
    primaryColor = c.primary;
    secondaryColor = c.secondary;
    gl_Position = vec4((pixel + 0.5) / size * 2.0 - 1.0, 0.0, 1.0);
}
)";

const char* kFragment = R"(#version 330 core
flat in vec4 primaryColor;
flat in vec4 secondaryColor;
layout(location = 0) out vec4 out0;
layout(location = 1) out vec4 out1;
void main() { out0 = primaryColor; out1 = secondaryColor; }
)";

// shadebook's shader, flattened by the preprocessor from the library's own file.
std::string render_shadebook(const LightingRun& run, const std::string& driver) {
  h::Opened o = h::open_first({"egl", "osmesa"}, driver, {h::Api::gl_core, 3, 3});
  const h::Gl& gl = o.context->gl();
  h::RenderGl x;
  x.load(*o.context);
  pp::FileSystemHost host;
  pp::Options opt;
  opt.include_dirs = {std::string(SHADEBOOK_SOURCE_DIR) + "/glsl"};
  opt.defines = {{"SB_FF_UNIFORM_BLOCK", "1"}};
  opt.target = pp::Target::gl330;
  pp::Preprocessor pre(host, opt);
  pp::Result r = pre.run_text(kVertex, "fixed_function_gl_test.vert", SHADEBOOK_SOURCE_DIR);
  if (!r.ok) {
    std::string d;
    for (const auto& dg : host.diagnostics) d += pp::format(dg);
    throw h::GlError("preprocessing failed:\n" + d);
  }
  const Targets targets = make_targets(gl, kWidth, run.height);
  (void)targets;  // bound until the context goes
  x.need(x.ClampColor, "ClampColor")(GL_CLAMP_READ_COLOR, GL_FALSE);
  GLuint vs = compile(gl, GL_VERTEX_SHADER, r.text, &r.map);
  GLuint fs = compile(gl, GL_FRAGMENT_SHADER, kFragment, nullptr);
  GLuint prog = link(gl, {vs, fs}, {{0, "pixel"}, {1, "eyePosition"}, {2, "normal"}, {3, "vertexColor"}, {4, "facing"}});
  gl.UseProgram(prog);
  x.need(x.Uniform2f, "Uniform2f")(gl.GetUniformLocation(prog, "size"), float(kWidth), float(run.height));
  GLuint block = x.need(x.GetUniformBlockIndex, "GetUniformBlockIndex")(prog, "sb_FFLightingBlock");
  if (block == GL_INVALID_INDEX) throw h::GlError("no uniform block sb_FFLightingBlock");
  x.need(x.UniformBlockBinding, "UniformBlockBinding")(prog, block, 0);
  GLuint ubo = 0, vbo = 0, vao = 0;
  gl.GenBuffers(1, &ubo);
  gl.BindBuffer(GL_UNIFORM_BUFFER, ubo);
  gl.BufferData(GL_UNIFORM_BUFFER, 277 * 4, nullptr, GL_DYNAMIC_DRAW);
  x.need(x.BindBufferBase, "BindBufferBase")(GL_UNIFORM_BUFFER, 0, ubo);
  std::vector<float> verts;
  for (std::size_t s = 0; s < run.samples.size(); ++s) {
    const Sample& smp = run.samples[s];
    const float px = float(s % kWidth), py = float(s / kWidth);
    const float v[13] = {px, py, smp.P.x, smp.P.y, smp.P.z, smp.N.x, smp.N.y, smp.N.z,
                         smp.color.x, smp.color.y, smp.color.z, smp.color.w, smp.front ? 1.0f : 0.0f};
    verts.insert(verts.end(), v, v + 13);
  }
  gl.GenVertexArrays(1, &vao);
  gl.BindVertexArray(vao);
  gl.GenBuffers(1, &vbo);
  gl.BindBuffer(GL_ARRAY_BUFFER, vbo);
  gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(verts.size() * sizeof(float)), verts.data(), GL_STATIC_DRAW);
  const int sizes[5] = {2, 3, 3, 4, 1};
  for (int a = 0, off = 0; a < 5; off += sizes[a], ++a) {
    gl.EnableVertexAttribArray(static_cast<GLuint>(a));
    gl.VertexAttribPointer(static_cast<GLuint>(a), sizes[a], GL_FLOAT, GL_FALSE, 13 * sizeof(float),
                           reinterpret_cast<const void*>(static_cast<std::uintptr_t>(off) * sizeof(float)));
  }
  h::check_gl(gl, "shader setup");
  auto sub = x.need(x.BufferSubData, "BufferSubData");
  for (std::size_t c = 0; c < run.configs.size(); ++c) {
    std::vector<std::uint32_t> w = block_words(run.configs[c]);
    sub(GL_UNIFORM_BUFFER, 0, static_cast<GLsizeiptr>(w.size() * 4), w.data());
    gl.DrawArrays(GL_POINTS, static_cast<GLint>(c * kPerConfig), kPerConfig);
  }
  h::check_gl(gl, "shader draw");
  gl.Finish();
  return pack({describe_context(o), read_targets(gl, kWidth, run.height)});
}

// ---- the oracle -----------------------------------------------------------------------------

template <typename T>
ref::FFLight<T> cast_light(const ref::FFLight<float>& l) {
  return {glm::vec<4, T>(l.ambient), glm::vec<4, T>(l.diffuse), glm::vec<4, T>(l.specular), glm::vec<4, T>(l.position),
          glm::vec<3, T>(l.spotDirection), T(l.spotExponent), T(l.spotCutoff), T(l.spotCosCutoff),
          T(l.constantAttenuation), T(l.linearAttenuation), T(l.quadraticAttenuation)};
}
template <typename T>
ref::FFMaterial<T> cast_material(const ref::FFMaterial<float>& m) {
  return {glm::vec<4, T>(m.emission), glm::vec<4, T>(m.ambient), glm::vec<4, T>(m.diffuse), glm::vec<4, T>(m.specular),
          T(m.shininess)};
}
template <typename T>
ref::FFLightModel<T> cast_model(const ref::FFLightModel<float>& m) {
  return {glm::vec<4, T>(m.ambient), m.localViewer, m.twoSide, m.separateSpecular, m.colorMaterial, m.colorMaterialFace};
}

// The reference in T for one sample.
template <typename T>
ref::FFColor<T> reference(const Config& cf, const Sample& s) {
  std::array<ref::FFLight<T>, kMaxLights> ls{};
  for (std::size_t i = 0; i < kMaxLights; ++i) ls[i] = cast_light<T>(cf.lights[i]);
  return ref::fixedFunction_lighting(cast_model<T>(cf.model), cast_material<T>(cf.front), cast_material<T>(cf.back), ls, cf.count,
                         glm::vec<3, T>(s.P), glm::vec<3, T>(s.N), glm::vec<4, T>(s.color), s.front);
}

// Mesa 22.3's fixed-function lighting as it behaves (src/mesa/main/ffvertex_prog.c, measured
// here), where it departs from the spec:
//  D1  two-sided lighting of a back face with separate specular: the secondary colour the fragment
//      stage receives is sometimes the back face's and sometimes the front face's, by the state of
//      the draw before (after a one-sided draw the back one, after a two-sided draw mostly the front
//      one): stale state; the back primary colour is always selected right. Checked as "either";
//  D2  shininess 0 on every lit face (the program's "material_shininess_is_zero" key) with a light
//      that has a spot cone or distance attenuation: LIT reads its exponent from a register the
//      N.L dot product overwrote, so the specular factor is (N.L)^(N.L) instead of (N.h)^0 = 1;
//  D3  llvmpipe's pow(0, 0) = 0: with shininess 0 on one face only and N.h <= 0 < N.L the specular
//      factor is 0 instead of 0^0 = 1 (softpipe's pow gives 1);
//  D4  glColorMaterial(GL_BACK, ...) (the back face only) under two-sided lighting: back faces do
//      not follow each vertex's colour (some channels stay constant over a whole draw; errors up
//      to full scale), while GL_FRONT_AND_BACK and GL_FRONT track right; not modelled, those
//      vertices are counted and left out.
// Everything else follows the spec, so Mesa is held to the same budget against this model.
ref::FFColor<double> mesa_model(const Config& cf, const Sample& smp, bool pow00_zero, bool* unmodelled,
                                unsigned* deviations, glm::dvec4* alt_secondary) {
  using V3 = glm::dvec3;
  const ref::FFLightModel<double> model = cast_model<double>(cf.model);
  const bool useBack = model.twoSide && !smp.front;
  *unmodelled = useBack && model.colorMaterial != ref::SB_FF_COLOR_MATERIAL_NONE &&
                model.colorMaterialFace == ref::SB_FF_FACE_BACK;
  const bool shin_zero = cf.front.shininess == 0 && (!model.twoSide || cf.back.shininess == 0);
  auto face = [&](bool back) {
    ref::FFMaterial<double> m = cast_material<double>(back ? cf.back : cf.front);
    if (model.colorMaterial != ref::SB_FF_COLOR_MATERIAL_NONE) m = ref::ffTrackColor(model, m, glm::dvec4(smp.color), back);
    const V3 n = back ? -V3(smp.N) : V3(smp.N), P(smp.P);
    ref::FFColor<double> c;
    c.primary = ref::ffSceneColor(model, m);
    for (int i = 0; i < cf.count; ++i) {
      const ref::FFLight<double> l = cast_light<double>(cf.lights[static_cast<std::size_t>(i)]);
      V3 VP;
      double att = 1;
      const bool positional = l.position.w != 0;
      if (positional) {
        V3 v = V3(l.position) / l.position.w - P;
        VP = glm::normalize(v);
        att = ref::ffAttenuation(l, glm::length(v));
      } else {
        VP = glm::normalize(V3(l.position));
      }
      att *= ref::ffSpotFactor(l, VP);
      const bool att_defined = l.spotCutoff < 180 || (positional && (l.constantAttenuation != 1 ||
                                                                     l.linearAttenuation != 0 || l.quadraticAttenuation != 0));
      V3 h = model.localViewer ? VP - glm::normalize(P) : VP + V3(0, 0, 1);
      h = glm::length(h) > 0 ? glm::normalize(h) : V3(0);
      const double nl = glm::dot(n, VP), nh = glm::dot(n, h);
      double f = 0;
      if (nl > 0) {
        if (shin_zero && att_defined) {
          f = std::pow(nl, nl);  // D2
          if (f != 1) *deviations |= 2;
        } else if (shin_zero) {
          f = 1;
        } else {
          const double srm = std::clamp(m.shininess, 0.0, 128.0);
          f = nh > 0 ? std::pow(nh, srm) : (srm > 0 ? 0.0 : (pow00_zero ? 0.0 : 1.0));
          if (nh <= 0 && srm == 0 && pow00_zero) *deviations |= 4;  // D3
        }
      }
      const double kd = std::max(nl, 0.0) * att, ks = f * att;
      V3 p = V3(c.primary);
      p += att * (V3(l.ambient) * V3(m.ambient)) + kd * (V3(l.diffuse) * V3(m.diffuse));
      V3 sp = ks * (V3(l.specular) * V3(m.specular));
      if (model.separateSpecular) c.secondary = glm::dvec4(V3(c.secondary) + sp, 1);
      else p += sp;
      c.primary = glm::dvec4(p, c.primary.w);
    }
    return c;
  };
  ref::FFColor<double> c = face(useBack);
  if (useBack && model.separateSpecular) {
    *alt_secondary = face(false).secondary;  // D1
    *deviations |= 1;
  }
  return c;
}

// The error budget of the equation for one sample, per output (primary rgba, secondary rgba), in
// the harness's model (ORACLE.md): every rounding of the spec's operations propagated as a
// relative error in half-ULPs (e = 2^-24), plus the jumps where a rounding can flip a branch (the
// cone's edge, N.L = 0), plus one rounding per accumulation.
std::array<double, 8> budget(const Config& cf, const Sample& s) {
  using V3 = glm::dvec3;
  const double e = std::ldexp(1.0, -24);
  const ref::FFLightModel<double> model = cast_model<double>(cf.model);
  const bool useBack = model.twoSide && !s.front;
  ref::FFMaterial<double> m = cast_material<double>(useBack ? cf.back : cf.front);
  if (model.colorMaterial != ref::SB_FF_COLOR_MATERIAL_NONE) m = ref::ffTrackColor(model, m, glm::dvec4(s.color), useBack);
  const V3 N = useBack ? -V3(s.N) : V3(s.N), P(s.P);
  std::array<double, 8> b{};
  std::array<double, 8> mag{};  // sum of |terms| per output: the accumulation's roundings
  int adds = 1;
  const glm::dvec4 scene = ref::ffSceneColor(model, m);
  for (int c = 0; c < 3; ++c) {
    b[static_cast<std::size_t>(c)] += 2 * e * std::abs(scene[c]);
    mag[static_cast<std::size_t>(c)] += std::abs(scene[c]);
  }
  const double srm = std::clamp(m.shininess, 0.0, 128.0);
  for (int i = 0; i < cf.count; ++i) {
    const ref::FFLight<double> l = cast_light<double>(cf.lights[static_cast<std::size_t>(i)]);
    V3 VP;
    double att = 1, e_att = 0;
    if (l.position.w != 0) {
      V3 v = V3(l.position) / l.position.w - P;
      double d = glm::length(v);
      VP = v / std::max(d, 1e-9);
      att = ref::ffAttenuation(l, d);
      e_att = 40;  // rsq, rcp, d*d, dot, rcp; d's error twice through k2 d^2
    } else {
      VP = glm::normalize(V3(l.position));
    }
    double spot = 1, e_spot = 0, jump = 0;
    if (l.spotCutoff < 180) {
      const double sd = glm::dot(-VP, glm::normalize(l.spotDirection));
      const double dsd = 40 * e;  // VP's and s's normalisation and the dot, absolute
      spot = ref::ffSpotFactor(l, VP);
      if (spot > 0) e_spot = 16 + 4 * std::abs(std::log2(spot)) + 2 * l.spotExponent * dsd / std::max(sd, 1e-30) / e;
      // A rounding of sd can cross cos(cutoff) (and Mesa's cosine is a float): the whole light.
      if (std::abs(sd - l.spotCosCutoff) <= dsd + std::abs(l.spotCosCutoff) * 4 * e) jump = 1;
    }
    const double a = att * spot;
    V3 hv = model.localViewer ? VP - glm::normalize(P) : VP + V3(0, 0, 1);
    hv = glm::length(hv) > 1e-9 ? glm::normalize(hv) : V3(0);
    const double nl = glm::dot(N, VP), nh = glm::dot(N, hv);
    const double dnl = 24 * e * glm::length(N), dnh = 48 * e * glm::length(N);
    const double pw = nh > 0 ? std::pow(nh, srm) : (srm > 0 ? 0.0 : 1.0);
    const double e_pow = pw > 0 ? 12 + 4 * std::abs(std::log2(pw)) + 2 * srm * dnh / std::max(nh, 1e-30) / e : 0;
    const double base = e_att + e_spot + 8;
    // Jumps: N.L near 0 switches the specular term on and off; N.h near 0 with shininess 0 too.
    const bool spec_jump = std::abs(nl) <= dnl || (srm == 0 && std::abs(nh) <= dnh) || (srm > 0 && srm < 1 && nh > 0 && nh <= dnh);
    const double amax = jump ? att * std::max(1.0, a > 0 ? 1.0 : std::pow(std::max(0.0, std::abs(glm::dot(-VP, glm::normalize(l.spotDirection)))), l.spotExponent)) : 0.0;
    for (int c = 0; c < 3; ++c) {
      const double A = a * std::abs(l.ambient[c] * m.ambient[c]);
      const double Dprod = std::abs(l.diffuse[c] * m.diffuse[c]);
      const double D = a * std::max(nl, 0.0) * Dprod;
      const double Sprod = std::abs(l.specular[c] * m.specular[c]);
      const double S = nl > 0 ? a * pw * Sprod : 0.0;
      double ep = A * base * e + D * base * e + a * Dprod * dnl + S * (base + e_pow) * e;
      if (spec_jump) ep += a * Sprod;
      double es = 0;
      if (model.separateSpecular) {
        es = S * (base + e_pow) * e + (spec_jump ? a * Sprod : 0.0);
        ep -= S * (base + e_pow) * e + (spec_jump ? a * Sprod : 0.0);
      }
      if (jump) {  // everything this light could add, at the largest spot factor near the edge
        ep += amax * (std::abs(l.ambient[c] * m.ambient[c]) + Dprod + (model.separateSpecular ? 0.0 : Sprod));
        if (model.separateSpecular) es += amax * Sprod;
      }
      const auto cu = static_cast<std::size_t>(c);
      b[cu] += ep;
      b[4 + cu] += es;
      mag[cu] += A + D + (model.separateSpecular ? 0 : S);
      mag[4 + cu] += model.separateSpecular ? S : 0;
    }
    adds += 3;
  }
  for (std::size_t k = 0; k < 8; ++k) b[k] += adds * e * mag[k] + (adds + 8) * std::ldexp(1.0, -126);  // flushed denormals
  return b;
}

// Distance in representable floats (0 for equal values, +0 and -0 equal).
std::int64_t ulp_distance(float a, float b) {
  if (a == b) return 0;
  auto key = [](float f) {
    std::int32_t i = std::bit_cast<std::int32_t>(f);
    return i < 0 ? -static_cast<std::int64_t>(i & 0x7fffffff) : static_cast<std::int64_t>(i);
  };
  return std::abs(key(a) - key(b));
}

std::string hexf(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%a", v);
  return buf;
}

std::string describe_config(const Config& cf, const Sample& s) {
  std::ostringstream o;
  o << cf.count << " lights (";
  for (int i = 0; i < cf.count; ++i) {
    const auto& l = cf.lights[static_cast<std::size_t>(i)];
    o << (i ? "; " : "") << (l.position.w != 0 ? "point" : "directional");
    if (l.spotCutoff < 180) o << " spot " << l.spotCutoff << "deg exp " << l.spotExponent;
    if (l.constantAttenuation != 1 || l.linearAttenuation != 0 || l.quadraticAttenuation != 0)
      o << " att " << l.constantAttenuation << "," << l.linearAttenuation << "," << l.quadraticAttenuation;
  }
  o << "), local viewer " << cf.model.localViewer << ", two-sided " << cf.model.twoSide << ", separate specular "
    << cf.model.separateSpecular << ", colour material " << cf.model.colorMaterial << "/" << cf.model.colorMaterialFace
    << ", shininess " << (cf.model.twoSide && !s.front ? cf.back.shininess : cf.front.shininess) << ", "
    << (s.front ? "front" : "back") << " face";
  return o.str();
}

const char* kChannel[8] = {"primary.r", "primary.g", "primary.b", "primary.a",
                           "secondary.r", "secondary.g", "secondary.b", "secondary.a"};

struct Worst {
  std::int64_t ulp = 0;
  double abs = 0;
  std::size_t sample = 0;
  float a = 0, b = 0;
};

class FixedFunctionGl : public ::testing::TestWithParam<std::string> {};

TEST_P(FixedFunctionGl, ShadebookMatchesTheDriversPipeline) {
  const std::string driver = GetParam();
  const std::size_t nconfigs = env_u64("SHADEBOOK_FF_CONFIGS", 2000);
  const std::uint64_t seed = env_u64("SHADEBOOK_FF_SEED", 20261212);
  const LightingRun run = make_run(nconfigs, seed);

  auto ffr = shadebook::harness::testing::in_child(driver, [&] { return render_fixed_function(run, driver); });
  ASSERT_TRUE(ffr.ok) << "fixed-function side on " << driver << ": " << ffr.output;
  auto sbr = shadebook::harness::testing::in_child(driver, [&] { return render_shadebook(run, driver); });
  ASSERT_TRUE(sbr.ok) << "shadebook side on " << driver << ": " << sbr.output;
  const Rendered ff = unpack(ffr.output), sb = unpack(sbr.output);
  const std::size_t floats = static_cast<std::size_t>(kWidth * run.height) * 8;
  ASSERT_EQ(ff.pixels.size(), floats * sizeof(float));
  ASSERT_EQ(sb.pixels.size(), floats * sizeof(float));
  std::vector<float> F(floats), S(floats);
  std::memcpy(F.data(), ff.pixels.data(), ff.pixels.size());
  std::memcpy(S.data(), sb.pixels.data(), sb.pixels.size());
  const bool pow00_zero = driver == "llvmpipe";

  // Shadebook against Mesa where Mesa follows the spec (no deviation applies), and overall.
  std::array<Worst, 8> vs_mesa{}, vs_mesa_all{};
  std::array<std::size_t, 8> compared{}, exact{};
  std::size_t clean = 0, clean_exact = 0, sb_over = 0, ff_over = 0, unmodelled = 0;
  std::array<std::size_t, 3> dev{};  // D1 D2 D3
  double sb_ratio = 0, ff_ratio = 0;
  std::size_t sb_ratio_at = 0, ff_ratio_at = 0;
  std::int64_t sb_ref_ulp = 0, ff_ref_ulp = 0;
  std::string first_sb_failure, first_ff_failure;
  for (std::size_t i = 0; i < run.samples.size(); ++i) {
    const Config& cf = run.configs[i / kPerConfig];
    const Sample& s = run.samples[i];
    const ref::FFColor<double> r = reference<double>(cf, s);
    const std::array<double, 8> rv = {r.primary.x, r.primary.y, r.primary.z, r.primary.w,
                                      r.secondary.x, r.secondary.y, r.secondary.z, r.secondary.w};
    const std::array<double, 8> bud = budget(cf, s);
    bool skip_mesa = false;
    unsigned devs = 0;
    glm::dvec4 alt(0);
    const ref::FFColor<double> mm = mesa_model(cf, s, pow00_zero, &skip_mesa, &devs, &alt);
    const std::array<double, 8> mv = {mm.primary.x, mm.primary.y, mm.primary.z, mm.primary.w,
                                      mm.secondary.x, mm.secondary.y, mm.secondary.z, mm.secondary.w};
    std::array<double, 8> abud{};
    if (devs & 1) {
      Sample flipped = s;
      flipped.front = true;
      abud = budget(cf, flipped);
    }
    unmodelled += skip_mesa;
    for (int d = 0; d < 3; ++d) dev[static_cast<std::size_t>(d)] += (devs >> d) & 1;
    const bool is_clean = !skip_mesa && devs == 0;
    clean += is_clean;
    bool all_exact = true;
    for (std::size_t k = 0; k < 8; ++k) {
      // Mesa writes no secondary colour in single-colour mode, and the secondary alpha is not
      // lighting's: the secondary colour is compared in separate-specular mode, rgb.
      if (k >= 4 && (!cf.model.separateSpecular || k == 7)) continue;
      const float a = S[i * 8 + k], b = F[i * 8 + k];
      const std::int64_t du = ulp_distance(a, b);
      if (du > vs_mesa_all[k].ulp) vs_mesa_all[k] = {du, std::abs(double(a) - b), i, a, b};
      if (is_clean) {
        ++compared[k];
        if (du == 0) ++exact[k];
        else all_exact = false;
        if (du > vs_mesa[k].ulp) vs_mesa[k] = {du, std::abs(double(a) - b), i, a, b};
      }
      // shadebook against the spec.
      const double es = std::abs(double(a) - rv[k]);
      if (!std::isfinite(a) || es > bud[k]) {
        if (first_sb_failure.empty())
          first_sb_failure = std::string("shadebook ") + kChannel[k] + " = " + hexf(a) + ", reference " + hexf(rv[k]) +
                             ", budget " + hexf(bud[k]) + " at vertex " + std::to_string(i) + ": " + describe_config(cf, s);
        ++sb_over;
      }
      if (es / bud[k] > sb_ratio) sb_ratio = es / bud[k], sb_ratio_at = i;
      if (std::abs(rv[k]) >= 0x1p-10) sb_ref_ulp = std::max(sb_ref_ulp, ulp_distance(a, static_cast<float>(rv[k])));
      // Mesa against the spec with its known deviations.
      if (skip_mesa) continue;
      double ef = std::abs(double(b) - mv[k]);
      const double* mbud = bud.data();
      if ((devs & 1) && k >= 4 && std::abs(double(b) - alt[static_cast<glm::length_t>(k - 4)]) / abud[k] < ef / bud[k]) {
        ef = std::abs(double(b) - alt[static_cast<glm::length_t>(k - 4)]);  // D1: the front face's
        mbud = abud.data();
      }
      if (!std::isfinite(b) || ef > mbud[k]) {
        if (first_ff_failure.empty())
          first_ff_failure = std::string("Mesa ") + kChannel[k] + " = " + hexf(b) + ", model " + hexf(mv[k]) +
                             " (spec " + hexf(rv[k]) + "), budget " + hexf(mbud[k]) + " at vertex " + std::to_string(i) +
                             ": " + describe_config(cf, s);
        ++ff_over;
      }
      if (ef / mbud[k] > ff_ratio) ff_ratio = ef / mbud[k], ff_ratio_at = i;
      if (devs == 0 && std::abs(rv[k]) >= 0x1p-10) ff_ref_ulp = std::max(ff_ref_ulp, ulp_distance(b, static_cast<float>(rv[k])));
    }
    clean_exact += is_clean && all_exact;
  }

  std::ostringstream rep;
  rep << "driver " << driver << ": " << run.configs.size() << " configurations, " << run.samples.size()
      << " vertices, seed " << seed << "\n  fixed function: " << ff.info << "\n  shadebook:      " << sb.info << "\n"
      << "  Mesa deviations from the spec: D1 back secondary (front or back) " << dev[0] << ", D2 zero-shininess LIT " << dev[1]
      << ", D3 pow(0,0) " << dev[2] << ", D4 GL_BACK colour material (not compared) " << unmodelled << " vertices\n"
      << "  vertices where Mesa follows the spec: " << clean << ", bit-exact in every channel: " << clean_exact << "\n";
  for (std::size_t k = 0; k < 8; ++k) {
    if (!compared[k]) continue;
    const Worst& w = vs_mesa[k];
    rep << "  " << kChannel[k] << ": " << exact[k] << "/" << compared[k] << " bit-exact; worst " << w.ulp
        << " ULP (shadebook " << hexf(w.a) << ", Mesa " << hexf(w.b) << ") at vertex " << w.sample << ": "
        << describe_config(run.configs[w.sample / kPerConfig], run.samples[w.sample]) << "\n";
  }
  rep << "  worst against the double reference (values >= 2^-10): shadebook " << sb_ref_ulp << " ULP, Mesa (where it follows the spec) "
      << ff_ref_ulp << " ULP\n  budget ratio: shadebook " << sb_ratio << " (vertex " << sb_ratio_at
      << "), Mesa against its model " << ff_ratio << " (vertex " << ff_ratio_at << ")\n";
  std::printf("%s", rep.str().c_str());
  RecordProperty("report", rep.str());
  EXPECT_EQ(sb_over, 0u) << first_sb_failure << "\n" << rep.str();
  EXPECT_EQ(ff_over, 0u) << first_ff_failure << "\n" << rep.str();
  EXPECT_GT(clean, run.samples.size() / 2);  // the deviations stay the exception
  // Bit-exact where both sides compute the same operations: the GLSL forms its products, sums and
  // normalisations in the order Mesa's program does. What is left (about a tenth) is where Mesa
  // computes on the CPU instead (normalised directional light vectors, spot directions and the
  // infinite viewer's half vector, kc times rsq(d^2) rcp(rsq(d^2)), cos of the cutoff), measured
  // above in ULP. Measured: 90-93% over several seeds; reassociating one product of the GLSL (the
  // diffuse term's (kd Dl) Dm instead of kd (Dl Dm)) drops it to 84%.
  EXPECT_GE(clean_exact * 100, clean * 87) << rep.str();
}

INSTANTIATE_TEST_SUITE_P(Mesa, FixedFunctionGl, ::testing::Values("llvmpipe", "softpipe"),
                         [](const auto& i) { return i.param; });

}  // namespace
