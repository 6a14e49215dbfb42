// harness/src/render.cpp: the pictures of `shadebook render`. Each one is a fragment (or vertex)
// shader that #includes the library file it shows, flattened by the preprocessor and drawn by the
// context's driver; nothing is redrawn on the CPU (the difference image subtracts two GPU renders).
#include "shadebook/harness/render.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_WRITE_STATIC
#include <stb/stb_image_write.h>

#include "render_text.hpp"
#include "shadebook/harness/render_gl.hpp"
#include "shadebook/io/text.hpp"
#include "shadebook/preprocess/preprocess.hpp"

namespace shadebook::harness::render {
namespace {

// ---- GL plumbing ----------------------------------------------------------------------------

struct Gpu {
  const Gl& gl;
  RenderGl x;
};

GLuint compile(const Gl& gl, GLenum type, const std::string& src, const pp::SourceMap* map) {
  return compile_shader(gl, type, src, map, "render: shader");
}

GLuint link(const Gl& gl, GLuint vs, GLuint fs) {
  return link_program(gl, {vs, fs}, {{0, "position"}, {1, "normal"}}, "render: program");
}

// Flattens a shader that includes library files, for GLSL 3.30.
std::string flatten(const std::string& text, const char* name, pp::SourceMap* map) {
  pp::FileSystemHost host;
  pp::Options opt;
  opt.include_dirs = {pp::library_glsl_dir()};
  opt.target = pp::Target::gl330;
  opt.lines = pp::LineMode::numeric;
  pp::Preprocessor pre(host, opt);
  pp::Result r = pre.run_text(text, name, ".");
  if (!r.ok) {
    std::string d;
    for (const auto& dg : host.diagnostics) d += pp::format(dg);
    throw GlError("render: preprocessing " + std::string(name) + " failed:\n" + d);
  }
  *map = r.map;
  return r.text;
}

// A framebuffer of one texture: RGBA8 for pictures, RGBA32F for measurements.
struct Target {
  const Gl& gl;
  GLuint fbo = 0, tex = 0;
  int w, h;
  bool is_float;
  Target(const Gl& g, int width, int height, bool flt) : gl(g), w(width), h(height), is_float(flt) {
    gl.GenFramebuffers(1, &fbo);
    gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
    gl.GenTextures(1, &tex);
    gl.BindTexture(GL_TEXTURE_2D, tex);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl.TexImage2D(GL_TEXTURE_2D, 0, flt ? GL_RGBA32F : GL_RGBA8, w, h, 0, GL_RGBA, flt ? GL_FLOAT : GL_UNSIGNED_BYTE, nullptr);
    gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex, 0);
    const GLenum buf = GL_COLOR_ATTACHMENT0;
    gl.DrawBuffers(1, &buf);
    if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) throw GlError("render: framebuffer incomplete");
    gl.Viewport(0, 0, w, h);
    check_gl(gl, "render target");
  }
  ~Target() {
    gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
    gl.DeleteTextures(1, &tex);
    gl.DeleteFramebuffers(1, &fbo);
  }
  Target(const Target&) = delete;
  Target& operator=(const Target&) = delete;
  // Top row first.
  std::vector<std::uint8_t> rgba8() const {
    std::vector<std::uint8_t> px(static_cast<std::size_t>(w * h * 4));
    gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
    gl.ReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
    check_gl(gl, "render read back");
    return flip(px, 4);
  }
  std::vector<float> rgba32f() const {
    std::vector<float> px(static_cast<std::size_t>(w * h * 4));
    gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
    gl.ReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, px.data());
    check_gl(gl, "render read back");
    return flip(px, 4);
  }
  template <typename T>
  std::vector<T> flip(const std::vector<T>& px, int n) const {
    std::vector<T> out(px.size());
    const std::size_t row = static_cast<std::size_t>(w * n);
    for (int y = 0; y < h; ++y)
      std::memcpy(&out[static_cast<std::size_t>(y) * row], &px[static_cast<std::size_t>(h - 1 - y) * row], row * sizeof(T));
    return out;
  }
};

const char* kFullscreenVs = R"(#version 330 core
void main() {
    vec2 p = vec2(gl_VertexID == 1 ? 3.0 : -1.0, gl_VertexID == 2 ? 3.0 : -1.0);
    gl_Position = vec4(p, 0.0, 1.0);
}
)";

// Drawing helpers shared by the picture shaders (not library functions: axes, lines, dots).
const char* kHelpers = R"(
out vec4 fragColor;
uniform vec2 size;
float rp_segment(vec2 p, vec2 a, vec2 b) {
    vec2 pa = p - a, ba = b - a;
    float h = clamp(dot(pa, ba) / max(dot(ba, ba), 1e-12), 0.0, 1.0);
    return length(pa - ba * h);
}
vec3 rp_ink(vec3 bg, vec3 ink, float d, float w) { return mix(bg, ink, clamp(w + 0.5 - d, 0.0, 1.0)); }
)";

// Draws a picture from a fragment shader body (it sets fragColor from gl_FragCoord and size).
std::vector<std::uint8_t> draw(Gpu& g, const std::string& includes, const std::string& body, int w, int h,
                               const char* name) {
  pp::SourceMap map;
  const std::string fs = flatten(includes + kHelpers + body, name, &map);
  GLuint prog = link(g.gl, compile(g.gl, GL_VERTEX_SHADER, kFullscreenVs, nullptr), compile(g.gl, GL_FRAGMENT_SHADER, fs, &map));
  Target t(g.gl, w, h, false);
  g.gl.UseProgram(prog);
  g.x.need(g.x.Uniform2f, "Uniform2f")(g.gl.GetUniformLocation(prog, "size"), float(w), float(h));
  g.gl.DrawArrays(GL_TRIANGLES, 0, 3);
  check_gl(g.gl, name);
  std::vector<std::uint8_t> px = t.rgba8();
  g.gl.UseProgram(0);
  g.gl.DeleteProgram(prog);
  return px;
}

std::string f9(float v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.9g", double(v));
  std::string s = b;
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}
std::string v4(glm::vec4 v) { return "vec4(" + f9(v.x) + ", " + f9(v.y) + ", " + f9(v.z) + ", " + f9(v.w) + ")"; }

// ---- the scene of the lighting pictures: one light, one material --------------------------

constexpr int kSphere = 192;  // panel size
const glm::vec3 kCenter(0, 0, -4);
const glm::vec4 kLightPos(2.5f, 2.5f, 0.0f, 1.0f);
const glm::vec4 kLightAmbient(0.1f, 0.1f, 0.1f, 1.0f), kLightDiffuse(1, 1, 1, 1), kLightSpecular(1, 1, 1, 1);
const glm::vec4 kMatAmbient(0.6f, 0.15f, 0.1f, 1.0f), kMatDiffuse(0.8f, 0.2f, 0.15f, 1.0f);
const glm::vec4 kMatSpecular(0.8f, 0.8f, 0.8f, 1.0f), kMatEmission(0, 0, 0, 1);
const glm::vec4 kSceneAmbient(0.2f, 0.2f, 0.2f, 1.0f);
constexpr float kShininess = 40;

std::string scene_glsl() {
  return "const vec4 rp_lightPos = " + v4(kLightPos) + ";\nconst vec4 rp_lightAmbient = " + v4(kLightAmbient) +
         ";\nconst vec4 rp_lightDiffuse = " + v4(kLightDiffuse) + ";\nconst vec4 rp_lightSpecular = " + v4(kLightSpecular) +
         ";\nconst vec4 rp_matAmbient = " + v4(kMatAmbient) + ";\nconst vec4 rp_matDiffuse = " + v4(kMatDiffuse) +
         ";\nconst vec4 rp_matSpecular = " + v4(kMatSpecular) + ";\nconst vec4 rp_matEmission = " + v4(kMatEmission) +
         ";\nconst vec4 rp_sceneAmbient = " + v4(kSceneAmbient) + ";\nconst float rp_shininess = " + f9(kShininess) + ";\n";
}

// Orthographic glOrtho(-1.2, 1.2, -1.2, 1.2, 1, 10), column-major.
const float kOrtho[16] = {1 / 1.2f, 0, 0, 0, 0, 1 / 1.2f, 0, 0, 0, 0, -2.0f / 9.0f, 0, 0, 0, -11.0f / 9.0f, 1};

// A UV sphere around kCenter, triangles, eye space: positions and normals.
void sphere_mesh(std::vector<float>& pos, std::vector<float>& nrm) {
  const int stacks = 24, slices = 48;
  auto vert = [&](int i, int j) {
    const double th = M_PI * i / stacks, ph = 2 * M_PI * j / slices;
    glm::dvec3 n(std::sin(th) * std::cos(ph), std::cos(th), std::sin(th) * std::sin(ph));
    return n;
  };
  for (int i = 0; i < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      glm::dvec3 a = vert(i, j), b = vert(i + 1, j), c = vert(i + 1, j + 1), d = vert(i, j + 1);
      for (const glm::dvec3& n : {a, d, c, a, c, b}) {  // counter-clockwise seen from outside
        glm::vec3 nf(n), p = kCenter + nf;
        pos.insert(pos.end(), {p.x, p.y, p.z});
        nrm.insert(nrm.end(), {nf.x, nf.y, nf.z});
      }
    }
}

// The driver's fixed-function pipeline (pipeline = true) or shadebook's sb_fixedFunction_lighting in a vertex
// shader, Gouraud-shaded on the same mesh, into RGBA32F with clamping off.
std::vector<float> ff_sphere(Gpu& g, bool pipeline) {
  std::vector<float> pos, nrm;
  sphere_mesh(pos, nrm);
  Target t(g.gl, kSphere, kSphere, true);
  auto clamp = g.x.need(g.x.ClampColor, "ClampColor");
  clamp(ff::CLAMP_VERTEX_COLOR, GL_FALSE);
  clamp(ff::CLAMP_FRAGMENT_COLOR, GL_FALSE);
  clamp(GL_CLAMP_READ_COLOR, GL_FALSE);
  g.x.need(g.x.ClearColor, "ClearColor")(0, 0, 0, 1);
  g.x.need(g.x.Clear, "Clear")(GL_COLOR_BUFFER_BIT);
  g.gl.Disable(GL_DEPTH_TEST);
  g.x.need(g.x.Enable, "Enable")(GL_CULL_FACE);
  GLuint vbo[2], vao = 0;
  g.gl.GenVertexArrays(1, &vao);
  g.gl.BindVertexArray(vao);
  g.gl.GenBuffers(2, vbo);
  const std::vector<float>* data[2] = {&pos, &nrm};
  for (GLuint a = 0; a < 2; ++a) {
    g.gl.BindBuffer(GL_ARRAY_BUFFER, vbo[a]);
    g.gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data[a]->size() * sizeof(float)), data[a]->data(), GL_STATIC_DRAW);
  }
  const GLsizei n = static_cast<GLsizei>(pos.size() / 3);
  GLuint prog = 0;
  if (pipeline) {
    g.gl.UseProgram(0);
    g.x.need(g.x.MatrixMode, "MatrixMode")(ff::PROJECTION);
    g.x.need(g.x.LoadMatrixf, "LoadMatrixf")(kOrtho);
    g.x.MatrixMode(ff::MODELVIEW);
    g.x.need(g.x.LoadIdentity, "LoadIdentity")();
    g.x.need(g.x.ShadeModel, "ShadeModel")(ff::SMOOTH);
    g.x.Enable(ff::LIGHTING);
    g.x.Enable(ff::LIGHT0);
    auto lightfv = g.x.need(g.x.Lightfv, "Lightfv");
    lightfv(ff::LIGHT0, ff::AMBIENT, &kLightAmbient[0]);
    lightfv(ff::LIGHT0, ff::DIFFUSE, &kLightDiffuse[0]);
    lightfv(ff::LIGHT0, ff::SPECULAR, &kLightSpecular[0]);
    lightfv(ff::LIGHT0, ff::POSITION, &kLightPos[0]);
    auto mat = g.x.need(g.x.Materialfv, "Materialfv");
    mat(GL_FRONT_AND_BACK, ff::AMBIENT, &kMatAmbient[0]);
    mat(GL_FRONT_AND_BACK, ff::DIFFUSE, &kMatDiffuse[0]);
    mat(GL_FRONT_AND_BACK, ff::SPECULAR, &kMatSpecular[0]);
    mat(GL_FRONT_AND_BACK, ff::EMISSION, &kMatEmission[0]);
    g.x.need(g.x.Materialf, "Materialf")(GL_FRONT_AND_BACK, ff::SHININESS, kShininess);
    g.x.need(g.x.LightModelfv, "LightModelfv")(ff::LIGHT_MODEL_AMBIENT, &kSceneAmbient[0]);
    auto begin = g.x.need(g.x.Begin, "Begin");
    auto normal3 = g.x.need(g.x.Normal3fv, "Normal3fv");
    auto vertex3 = g.x.need(g.x.Vertex3fv, "Vertex3fv");
    begin(GL_TRIANGLES);
    for (GLsizei i = 0; i < n; ++i) {
      normal3(&nrm[static_cast<std::size_t>(i) * 3]);
      vertex3(&pos[static_cast<std::size_t>(i) * 3]);
    }
    g.x.need(g.x.End, "End")();
    g.gl.Disable(ff::LIGHTING);
  } else {
    const std::string vs_text = "#define SB_FF_MAX_LIGHTS 1\n#include \"shadebook/lighting/fixed_function.glsl\"\n" +
                                scene_glsl() + R"(
in vec3 position;
in vec3 normal;
uniform mat4 projection;
out vec4 litColor;
void main() {
    sb_FFLight l;
    l.ambient = rp_lightAmbient; l.diffuse = rp_lightDiffuse; l.specular = rp_lightSpecular;
    l.position = rp_lightPos; l.spotDirection = vec3(0.0, 0.0, -1.0); l.spotExponent = 0.0;
    l.spotCutoff = 180.0; l.spotCosCutoff = -1.0;
    l.constantAttenuation = 1.0; l.linearAttenuation = 0.0; l.quadraticAttenuation = 0.0;
    sb_FFLight lights[SB_FF_MAX_LIGHTS];
    lights[0] = l;
    sb_FFMaterial m;
    m.emission = rp_matEmission; m.ambient = rp_matAmbient; m.diffuse = rp_matDiffuse;
    m.specular = rp_matSpecular; m.shininess = rp_shininess;
    sb_FFLightModel model;
    model.ambient = rp_sceneAmbient; model.localViewer = false; model.twoSide = false;
    model.separateSpecular = false; model.colorMaterial = SB_FF_COLOR_MATERIAL_NONE;
    model.colorMaterialFace = SB_FF_FACE_FRONT_AND_BACK;
    sb_FFColor c = sb_fixedFunction_lighting(model, m, m, lights, 1, position, normal, vec4(1.0), true);
    litColor = c.primary + vec4(c.secondary.rgb, 0.0);
    gl_Position = projection * vec4(position, 1.0);
}
)";
    pp::SourceMap map;
    const std::string vs = flatten(vs_text, "ff_sphere.vert", &map);
    prog = link(g.gl, compile(g.gl, GL_VERTEX_SHADER, vs, &map),
                compile(g.gl, GL_FRAGMENT_SHADER,
                        "#version 330 core\nin vec4 litColor;\nout vec4 fragColor;\nvoid main() { fragColor = litColor; }\n",
                        nullptr));
    g.gl.UseProgram(prog);
    g.x.need(g.x.UniformMatrix4fv, "UniformMatrix4fv")(g.gl.GetUniformLocation(prog, "projection"), 1, GL_FALSE, kOrtho);
    for (GLuint a = 0; a < 2; ++a) {
      g.gl.BindBuffer(GL_ARRAY_BUFFER, vbo[a]);
      g.gl.EnableVertexAttribArray(a);
      g.gl.VertexAttribPointer(a, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    }
    g.gl.DrawArrays(GL_TRIANGLES, 0, n);
  }
  check_gl(g.gl, pipeline ? "fixed-function sphere" : "shadebook fixed-function sphere");
  std::vector<float> px = t.rgba32f();
  g.gl.UseProgram(0);
  if (prog) g.gl.DeleteProgram(prog);
  g.gl.Disable(GL_CULL_FACE);
  g.gl.DeleteBuffers(2, vbo);
  g.gl.DeleteVertexArrays(1, &vao);
  return px;
}

std::uint8_t unorm8(float v) { return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); }

// Pastes a w x h RGBA8 picture into a wider one at column x0.
void paste(std::vector<std::uint8_t>& dst, int dw, const std::vector<std::uint8_t>& src, int w, int h, int x0) {
  for (int y = 0; y < h; ++y)
    std::memcpy(&dst[static_cast<std::size_t>((y * dw + x0) * 4)], &src[static_cast<std::size_t>(y * w * 4)],
                static_cast<std::size_t>(w * 4));
}

// ---- the pictures, as data ---------------------------------------------------------------------

const char* kSphereBody = R"(
void main() {
    float panel = floor(gl_FragCoord.x / 192.0);
    vec2 uv = (vec2(mod(gl_FragCoord.x, 192.0), gl_FragCoord.y) / 192.0) * 2.4 - 1.2;
    float r2 = dot(uv, uv);
    if (r2 >= 1.0) { fragColor = vec4(0.0, 0.0, 0.0, 1.0); return; }
    vec3 N = vec3(uv, sqrt(1.0 - r2));
    vec3 P = vec3(0.0, 0.0, -4.0) + N;
    sb_Light light;
    light.position = rp_lightPos; light.ambient = rp_lightAmbient; light.diffuse = rp_lightDiffuse;
    light.specular = rp_lightSpecular; light.spotDirection = vec3(0.0, 0.0, -1.0); light.spotExponent = 0.0;
    light.spotCosCutoff = -1.0; light.constantAttenuation = 1.0; light.linearAttenuation = 0.0;
    light.quadraticAttenuation = 0.0;
    sb_Material m;
    m.emission = rp_matEmission; m.ambient = rp_matAmbient; m.diffuse = rp_matDiffuse;
    m.specular = rp_matSpecular; m.shininess = rp_shininess;
    vec4 c;
    if (panel < 0.5) {
        c = sb_phongShade(light, m, rp_sceneAmbient, P, N);
    } else if (panel < 1.5) {
        c = sb_blinnPhongShade(light, m, rp_sceneAmbient, P, N);
    } else {
        // Energy-normalised: k_d (N.L) + k_s pi K(s) (N.H)^s (N.L), pi so that s = 0 is as bright as Lambert.
        vec3 L = sb_lightVector(light.position, P);
        vec3 V = sb_viewVector(P);
        float nl = sb_lambert(N, L);
        vec3 rgb = rp_sceneAmbient.rgb * m.ambient.rgb + light.ambient.rgb * m.ambient.rgb
                 + light.diffuse.rgb * m.diffuse.rgb * nl
                 + light.specular.rgb * m.specular.rgb * (SB_PI * sb_blinnPhongNormalized(N, L, V, m.shininess) * nl);
        c = vec4(rgb, 1.0);
    }
    fragColor = vec4(c.rgb, 1.0);
}
)";

constexpr int kPlane = 192;
const char* kPlaneBody = R"(
void main() {
    float panel = floor(gl_FragCoord.x / 192.0);
    vec2 xy = (vec2(mod(gl_FragCoord.x, 192.0), gl_FragCoord.y) / 192.0) * 8.0 - 4.0;
    vec3 P = vec3(xy, -5.0);
    vec3 N = vec3(0.0, 0.0, 1.0);
    sb_Light light;
    light.ambient = vec4(0.05, 0.05, 0.05, 1.0); light.diffuse = vec4(1.0); light.specular = vec4(1.0);
    light.spotDirection = vec3(0.0, 0.0, -1.0); light.spotExponent = 0.0; light.spotCosCutoff = -1.0;
    light.constantAttenuation = 1.0; light.linearAttenuation = 0.0; light.quadraticAttenuation = 0.0;
    if (panel < 0.5) {        // point light 2 above the plane
        light.position = vec4(0.0, 0.0, -3.0, 1.0);
        light.linearAttenuation = 0.2; light.quadraticAttenuation = 0.1;
    } else if (panel < 1.5) { // spot light 3 above it, 30-degree cone
        light.position = vec4(0.0, 0.0, -2.0, 1.0);
        light.spotExponent = 8.0; light.spotCosCutoff = cos(radians(30.0));
    } else {                  // directional light
        light.position = vec4(0.3, 0.5, 1.0, 0.0);
    }
    sb_Material m;
    m.emission = vec4(0.0, 0.0, 0.0, 1.0); m.ambient = vec4(0.5, 0.5, 0.5, 1.0);
    m.diffuse = vec4(0.9, 0.9, 0.85, 1.0); m.specular = vec4(0.3, 0.3, 0.3, 1.0); m.shininess = 16.0;
    vec4 c = sb_blinnPhongShade(light, m, vec4(0.1, 0.1, 0.1, 1.0), P, N);
    fragColor = vec4(c.rgb, 1.0);
}
)";

const char* kCatmullRomBody = R"(
vec2 rp_p(int i) {
    int k = clamp(i, 0, 5);
    vec2 p = k == 0 ? vec2(0.05, 0.15) : k == 1 ? vec2(0.25, 0.85) : k == 2 ? vec2(0.3, 0.78)
           : k == 3 ? vec2(0.55, 0.2) : k == 4 ? vec2(0.9, 0.8) : vec2(0.95, 0.25);
    return p * (size - 20.0) + 10.0;
}
void main() {
    vec3 c = vec3(1.0);
    float du = 1e9, dc = 1e9;
    for (int s = 0; s < 5; ++s) {
        vec2 p0 = rp_p(s - 1), p1 = rp_p(s), p2 = rp_p(s + 1), p3 = rp_p(s + 2);
        vec2 au = p1, ac = p1;
        for (int k = 1; k <= 32; ++k) {
            float t = float(k) / 32.0;
            vec2 bu = sb_catmullRom(p0, p1, p2, p3, t);
            vec2 bc = sb_catmullRomCentripetal(p0, p1, p2, p3, t);
            du = min(du, rp_segment(gl_FragCoord.xy, au, bu));
            dc = min(dc, rp_segment(gl_FragCoord.xy, ac, bc));
            au = bu; ac = bc;
        }
    }
    c = rp_ink(c, vec3(0.85, 0.1, 0.1), du, 1.0);
    c = rp_ink(c, vec3(0.2, 0.35, 0.9), dc, 1.0);
    for (int i = 0; i <= 5; ++i) c = rp_ink(c, vec3(0.0), length(gl_FragCoord.xy - rp_p(i)), 3.0);
    fragColor = vec4(c, 1.0);
}
)";

const char* kBilinearBody = R"(
vec3 rp_corner(vec2 ij) {
    vec3 k = fract(sin(vec3(ij.x * 12.9898 + ij.y * 78.233, ij.x * 39.346 + ij.y * 11.135, ij.x * 73.156 + ij.y * 52.235)) * 43758.5453);
    return 0.15 + 0.8 * k;
}
void main() {
    vec2 g = gl_FragCoord.xy / size * 4.0;
    vec2 cell = min(floor(g), vec2(3.0));
    vec2 t = g - cell;
    vec3 c = sb_bilinear(rp_corner(cell), rp_corner(cell + vec2(1.0, 0.0)), rp_corner(cell + vec2(0.0, 1.0)),
                         rp_corner(cell + vec2(1.0, 1.0)), t);
    vec2 e = min(t, 1.0 - t) * size / 4.0;
    c = rp_ink(c, vec3(0.0), min(e.x, e.y), 0.5);
    fragColor = vec4(c, 1.0);
}
)";

const char* kHeightfieldBody = R"(
float rp_h(vec2 xz) { return 0.12 * sin(3.0 * xz.x) * cos(2.0 * xz.y) + 0.04 * sin(7.0 * xz.x + 5.0 * xz.y); }
void main() {
    vec2 xz = gl_FragCoord.xy / size * 4.0 - 2.0;
    vec2 s = vec2(1.0 / 64.0);
    vec3 N = sb_heightfieldNormal(rp_h(xz - vec2(s.x, 0.0)), rp_h(xz + vec2(s.x, 0.0)),
                                  rp_h(xz - vec2(0.0, s.y)), rp_h(xz + vec2(0.0, s.y)), s);
    vec3 L = normalize(vec3(-0.6, 0.7, -0.4));
    float k = 0.15 + 0.85 * sb_lambert(N, L);
    vec3 base = mix(vec3(0.25, 0.45, 0.2), vec3(0.85, 0.8, 0.7), clamp(rp_h(xz) * 4.0 + 0.5, 0.0, 1.0));
    fragColor = vec4(base * k, 1.0);
}
)";

const char* kFramesBody = R"(
// curve 0: helix; curve 1: (t, t^3, 0.3 t) with an inflection at t = 0; t in [-1, 1]
vec3 rp_c(int k, float t) {
    return k == 0 ? vec3(cos(3.0 * t), sin(3.0 * t), 0.8 * t) : vec3(t, 0.8 * t * t * t, 0.3 * t);
}
vec3 rp_d1(int k, float t) { return k == 0 ? vec3(-3.0 * sin(3.0 * t), 3.0 * cos(3.0 * t), 0.8) : vec3(1.0, 2.4 * t * t, 0.3); }
vec3 rp_d2(int k, float t) { return k == 0 ? vec3(-9.0 * cos(3.0 * t), -9.0 * sin(3.0 * t), 0.0) : vec3(0.0, 4.8 * t, 0.0); }
vec2 rp_proj(vec3 p, vec2 o) { // a fixed oblique view, into a 240 x 240 panel at o
    vec2 q = vec2(p.x + 0.35 * p.z, p.y + 0.25 * p.z);
    return o + 120.0 + q * 70.0;
}
void main() {
    int k = gl_FragCoord.x < 240.0 ? 0 : 1;
    bool rmf = gl_FragCoord.y < 240.0;
    vec2 o = vec2(k == 0 ? 0.0 : 240.0, rmf ? 0.0 : 240.0);
    vec2 p = gl_FragCoord.xy;
    vec3 c = vec3(1.0);
    float dc = 1e9;
    vec2 a = rp_proj(rp_c(k, -1.0), o);
    for (int i = 1; i <= 96; ++i) {
        vec2 b = rp_proj(rp_c(k, -1.0 + 2.0 * float(i) / 96.0), o);
        dc = min(dc, rp_segment(p, a, b));
        a = b;
    }
    c = rp_ink(c, vec3(0.3), dc, 0.8);
    // frames at 11 stations; the RMF is carried from t = -1 in 8 steps per station
    mat3 F = sb_frenetFrame(rp_d1(k, -1.0), rp_d2(k, -1.0));
    vec3 x0 = rp_c(k, -1.0), t0 = F[0], r0 = F[1];
    for (int s = 0; s <= 10; ++s) {
        float ts = -1.0 + 0.2 * float(s);
        mat3 M;
        if (rmf) {
            if (s > 0) {
                for (int j = 1; j <= 8; ++j) {
                    float tj = ts - 0.2 + 0.2 * float(j) / 8.0;
                    vec3 x1 = rp_c(k, tj), t1 = normalize(rp_d1(k, tj));
                    r0 = sb_rmfStep(x0, t0, r0, x1, t1);
                    x0 = x1; t0 = t1;
                }
            }
            M = sb_rmfFrame(t0, r0);
        } else {
            M = sb_frenetFrame(rp_d1(k, ts), rp_d2(k, ts));
        }
        vec3 x = rp_c(k, ts);
        vec2 q = rp_proj(x, o);
        c = rp_ink(c, vec3(0.85, 0.1, 0.1), rp_segment(p, q, rp_proj(x + 0.3 * M[0], o)), 1.0);
        c = rp_ink(c, vec3(0.1, 0.6, 0.2), rp_segment(p, q, rp_proj(x + 0.3 * M[1], o)), 1.0);
        c = rp_ink(c, vec3(0.2, 0.35, 0.9), rp_segment(p, q, rp_proj(x + 0.3 * M[2], o)), 1.0);
    }
    if (abs(p.x - 240.0) < 0.5 || abs(p.y - 240.0) < 0.5) c = vec3(0.6);
    fragColor = vec4(c, 1.0);
}
)";

// The curves of the interpolation plot: each interpolant through the same six control values,
// one segment per unit of x.
const char* kInterpolationSeries = R"(
float rp_y(int i) {
    int k = clamp(i, 0, 5);
    return k == 0 ? 0.2 : k == 1 ? 0.8 : k == 2 ? 0.35 : k == 3 ? 0.9 : k == 4 ? 0.1 : 0.6;
}
int rp_seg(float x) { return int(clamp(floor(x), 0.0, 4.0)); }
float rp_lerp(float x) { int i = rp_seg(x); return sb_lerp(rp_y(i), rp_y(i + 1), x - float(i)); }
float rp_cos(float x) { int i = rp_seg(x); return sb_cosineInterp(rp_y(i), rp_y(i + 1), x - float(i)); }
float rp_smooth(float x) { int i = rp_seg(x); return sb_lerp(rp_y(i), rp_y(i + 1), sb_smoothstep(0.0, 1.0, x - float(i))); }
float rp_smoother(float x) { int i = rp_seg(x); return sb_lerp(rp_y(i), rp_y(i + 1), sb_smootherstep(0.0, 1.0, x - float(i))); }
float rp_cr(float x) { int i = rp_seg(x); return sb_catmullRom(rp_y(i - 1), rp_y(i), rp_y(i + 1), rp_y(i + 2), x - float(i)); }
)";

const char* kAttenuationSeries = R"(
float rp_point(float d) { return sb_attenuation(d, 1.0, 0.22, 0.2); }
float rp_pointFar(float d) { return sb_attenuation(d, 1.0, 0.045, 0.0075); }
float rp_window(float d) { return sb_windowedFalloff(d, 8.0); }
float rp_directional(float d) { return 1.0 + 0.0 * d; }
)";

const char* kSpotSeries = R"(
float rp_spot(float degrees, float exponent) {
    float a = radians(degrees);
    vec3 L = vec3(-sin(a), 0.0, cos(a)); // surface to light; the spot points down -z
    return sb_spotFactor(L, vec3(0.0, 0.0, -1.0), exponent);
}
float rp_spotCutoff(float degrees) {
    float a = radians(degrees);
    vec3 L = vec3(-sin(a), 0.0, cos(a));
    return sb_spotFactor(L, vec3(0.0, 0.0, -1.0), 10.0, cos(radians(40.0)));
}
float rp_spot10(float degrees) { return rp_spot(degrees, 10.0); }
float rp_spot2(float degrees) { return rp_spot(degrees, 2.0); }
)";

constexpr Rgb kRed{0.85f, 0.1f, 0.1f}, kDarkRed{0.55f, 0.05f, 0.3f}, kGreen{0.1f, 0.65f, 0.25f}, kBlue{0.2f, 0.35f, 0.9f};
constexpr Rgb kOrange{0.95f, 0.55f, 0.1f}, kBlack{0.0f, 0.0f, 0.0f};

std::vector<Picture> make_pictures() {
  std::vector<Picture> v;
  {
    Picture p;
    p.file = "lighting_spheres.png";
    p.title = "Phong, Blinn-Phong, energy-normalised Blinn-Phong, and the driver's fixed-function GL";
    p.alt = "Four red spheres under one white light from the upper right: per-pixel Phong, per-pixel Blinn-Phong "
            "with a wider highlight, energy-normalised Blinn-Phong with a brighter, tighter highlight, and the "
            "driver's per-vertex fixed-function lighting";
    p.caption = "sb_phongShade, sb_blinnPhongShade, sb_blinnPhongNormalized (shadebook/lighting/phong_model.glsl, "
                "blinn_phong.glsl), per pixel; the fourth panel is glLight/glMaterial through the driver, per vertex";
    p.formula = "I = A<sub>s</sub>A<sub>m</sub> + att &middot; spot &middot; (A<sub>l</sub>A<sub>m</sub> + D<sub>l</sub>D<sub>m</sub> "
                "max(&lang;N,L&rang;,0) + S<sub>l</sub>S<sub>m</sub> max(&lang;R,V&rang;,0)<sup>f</sup>) (3.2.1&ndash;3.2.6); "
                "Blinn: max(&lang;N,H&rang;,0)<sup>f</sup>, H = (L+V)/&#8214;L+V&#8214; (3.2.8, 3.2.9); normalised: "
                "&pi; (f+2)(f+4)/(8&pi;(f+2<sup>-f/2</sup>)) &lang;N,H&rang;<sup>f</sup> &lang;N,L&rang;";
    p.shows = {"sb_phongShade", "sb_blinnPhongShade", "sb_blinnPhongNormalized", "sb_lightVector", "sb_viewVector", "sb_lambert"};
    p.includes = "#include \"shadebook/lighting/phong_model.glsl\"\n#include \"shadebook/lighting/blinn_phong.glsl\"\n" + scene_glsl();
    p.kind = Kind::spheres;
    p.glsl = kSphereBody;
    p.width = 4 * kSphere;
    p.height = kSphere;
    v.push_back(p);
  }
  {
    Picture p;
    p.file = "fixed_function_difference.png";
    p.title = "shadebook's fixed-function shader against the driver's pipeline";
    p.alt = "Three spheres: shadebook's fixed-function lighting in a vertex shader, the driver's glLight and glMaterial "
            "lighting, and their difference magnified 65536 times, which is black where they agree";
    p.caption = "sb_fixedFunction_lighting (shadebook/lighting/fixed_function.glsl) in a vertex shader | glLight/glMaterial "
                "through the driver | |difference| &times; 2<sup>16</sup> (black where they agree)";
    p.formula = "c = e<sub>cm</sub> + a<sub>cm</sub>a<sub>cs</sub> + &Sigma;<sub>i</sub> att<sub>i</sub> spot<sub>i</sub> "
                "(a<sub>cm</sub>a<sub>cli</sub> + (n&#8857;VP<sub>i</sub>) d<sub>cm</sub>d<sub>cli</sub> + f<sub>i</sub> "
                "(n&#8857;h<sub>i</sub>)<sup>s<sub>rm</sub></sup> s<sub>cm</sub>s<sub>cli</sub>) (OpenGL 2.1 &sect;2.14.1)";
    p.shows = {"sb_ffBegin", "sb_ffAddLight", "sb_ffFaceMaterial", "sb_ffFaceNormal", "sb_ffSceneColor"};
    p.kind = Kind::ff_difference;
    p.width = 3 * kSphere;
    p.height = kSphere;
    v.push_back(p);
  }
  {
    Picture p;
    p.file = "attenuation_curves.png";
    p.title = "Point-light attenuation and windowed falloff over distance";
    p.alt = "A plot of attenuation against distance from 0 to 10: two point-light curves falling from 1, the windowed "
            "falloff reaching exactly 0 at distance 8, and the directional light's constant 1";
    p.caption = "sb_attenuation with two sets of coefficients, sb_windowedFalloff with radius 8, and a directional "
                "light, which is not attenuated (shadebook/lighting/attenuation.glsl)";
    p.formula = "att = 1 / (k<sub>c</sub> + k<sub>l</sub>d + k<sub>q</sub>d<sup>2</sup>) (3.1.1); windowed: "
                "clamp(1 &minus; (d/r)<sup>4</sup>, 0, 1)<sup>2</sup> / (d<sup>2</sup> + 1); directional: constant (3.1.3)";
    p.shows = {"sb_attenuation", "sb_windowedFalloff"};
    p.includes = "#include \"shadebook/lighting/attenuation.glsl\"\n";
    p.kind = Kind::plot;
    p.glsl = kAttenuationSeries;
    p.plot.x = {"distance d (scene units)", 0, 10, 1};
    p.plot.y = {"attenuation (fraction of the light's colour)", 0, 1.05, 0.2};
    p.plot.series = {{"sb_attenuation(d, 1, 0.22, 0.2)", kRed, "rp_point"},
                     {"sb_attenuation(d, 1, 0.045, 0.0075)", kDarkRed, "rp_pointFar"},
                     {"sb_windowedFalloff(d, 8)", kOrange, "rp_window"},
                     {"directional light: 1", kBlue, "rp_directional"}};
    p.width = 720;
    p.height = 300;
    v.push_back(p);
  }
  {
    Picture p;
    p.file = "spot_falloff.png";
    p.title = "Spot-light falloff over the angle from the spot's axis";
    p.alt = "A plot of the spot factor against the angle from the spot's axis, 0 to 90 degrees: exponents 2 and 10 "
            "fall smoothly from 1, and the cone with a 40 degree cutoff drops to 0 at 40 degrees";
    p.caption = "sb_spotFactor without a cutoff (exponents 2 and 10) and with a 40&deg; cutoff (exponent 10), the spot "
                "pointing down &minus;z and L turned away from it (shadebook/lighting/attenuation.glsl)";
    p.formula = "spot = max(&lang;&minus;R,L&rang;,0)<sup>p</sup> (3.1.2), 0 outside the cone &lang;&minus;R,L&rang; &lt; cos(cutoff)";
    p.shows = {"sb_spotFactor"};
    p.includes = "#include \"shadebook/lighting/attenuation.glsl\"\n";
    p.kind = Kind::plot;
    p.glsl = kSpotSeries;
    p.plot.x = {"angle between \u2212L and the spot direction R (degrees)", 0, 90, 15};
    p.plot.y = {"spot factor", 0, 1.05, 0.2};
    p.plot.series = {{"sb_spotFactor(L, R, 10, cos 40\u00b0)", kBlue, "rp_spotCutoff"},
                     {"sb_spotFactor(L, R, 10)", kRed, "rp_spot10"},
                     {"sb_spotFactor(L, R, 2)", kGreen, "rp_spot2"}};
    p.width = 720;
    p.height = 300;
    v.push_back(p);
  }
  {
    Picture p;
    p.file = "attenuation_planes.png";
    p.title = "A plane lit by a point light, a spot light and a directional light";
    p.alt = "Three square panels of a grey plane: a soft round pool of light under a point light, a sharp-edged disc "
            "under a spot light with dark surroundings, and an evenly lit plane under a directional light";
    p.caption = "sb_blinnPhongShade with sb_attenuation and sb_spotFactor (shadebook/lighting/phong_model.glsl); "
                "outside the spot's cone only the scene's ambient is left";
    p.formula = "att = 1/(k<sub>c</sub> + k<sub>l</sub>d + k<sub>q</sub>d<sup>2</sup>); spot = max(&lang;&minus;R,L&rang;,0)"
                "<sup>p</sup> inside the cone, 0 outside; directional lights: att = 1";
    p.shows = {"sb_blinnPhongShade", "sb_attenuation", "sb_spotFactor", "sb_isDirectional"};
    p.includes = "#include \"shadebook/lighting/phong_model.glsl\"\n";
    p.glsl = kPlaneBody;
    p.width = 3 * kPlane;
    p.height = kPlane;
    v.push_back(p);
  }
  {
    Picture p;
    p.file = "interpolation_curves.png";
    p.title = "lerp, cosine, smoothstep, smootherstep and Catmull-Rom through the same control values";
    p.alt = "A plot of five interpolating curves through six control values: straight lerp segments, the flatter "
            "cosine, smoothstep and smootherstep curves, and the Catmull-Rom spline that overshoots between points";
    p.caption = "sb_lerp, sb_cosineInterp, sb_lerp with sb_smoothstep and with sb_smootherstep as its weight, and "
                "sb_catmullRom, one segment per unit of x (shadebook/interpolation/*.glsl)";
    p.formula = "(1&minus;t)a + tb (2.1.1); a + (b&minus;a)(1&minus;cos &pi;t)/2 (2.2.1); t<sup>2</sup>(3&minus;2t) (2.4.1); "
                "6t<sup>5</sup>&minus;15t<sup>4</sup>+10t<sup>3</sup>; &frac12;(2p<sub>1</sub> + (&minus;p<sub>0</sub>+p<sub>2</sub>)t + "
                "(2p<sub>0</sub>&minus;5p<sub>1</sub>+4p<sub>2</sub>&minus;p<sub>3</sub>)t<sup>2</sup> + (&minus;p<sub>0</sub>+3p<sub>1</sub>"
                "&minus;3p<sub>2</sub>+p<sub>3</sub>)t<sup>3</sup>) (2.3.1)";
    p.shows = {"sb_lerp", "sb_cosineInterp", "sb_smoothstep", "sb_smootherstep", "sb_catmullRom"};
    p.includes = "#include \"shadebook/interpolation/lerp.glsl\"\n#include \"shadebook/interpolation/cosine.glsl\"\n"
                 "#include \"shadebook/interpolation/smoothstep.glsl\"\n#include \"shadebook/interpolation/catmull_rom.glsl\"\n";
    p.kind = Kind::plot;
    p.glsl = kInterpolationSeries;
    p.plot.x = {"x (one segment per unit, control value i at x = i)", 0, 5, 1};
    p.plot.y = {"interpolated value", -0.05, 1.05, 0.2};
    p.plot.series = {{"sb_lerp", kBlack, "rp_lerp"},
                     {"sb_cosineInterp", kBlue, "rp_cos"},
                     {"sb_lerp with sb_smoothstep(0, 1, t)", kGreen, "rp_smooth"},
                     {"sb_lerp with sb_smootherstep(0, 1, t)", kOrange, "rp_smoother"},
                     {"sb_catmullRom", kRed, "rp_cr"}};
    p.plot.points = {{0, 0.2}, {1, 0.8}, {2, 0.35}, {3, 0.9}, {4, 0.1}, {5, 0.6}};
    p.plot.points_label = "control values";
    p.width = 720;
    p.height = 300;
    v.push_back(p);
  }
  {
    Picture p;
    p.file = "catmull_rom.png";
    p.title = "Catmull-Rom through unevenly spaced points: uniform and centripetal";
    p.alt = "Two curves through six black points, two of them close together: the red uniform Catmull-Rom spline "
            "loops and overshoots near the close pair, the blue centripetal one passes them without a loop";
    p.caption = "sb_catmullRom (red, uniform: overshoots and loops where points crowd) and sb_catmullRomCentripetal "
                "(blue: no cusps or self-intersections) (shadebook/interpolation/catmull_rom.glsl)";
    p.formula = "uniform: (2.3.1) with t in [0,1] per segment; centripetal: knots t<sub>i+1</sub> = t<sub>i</sub> + "
                "&#8214;p<sub>i+1</sub>&minus;p<sub>i</sub>&#8214;<sup>&frac12;</sup> (Barry&ndash;Goldman)";
    p.shows = {"sb_catmullRom", "sb_catmullRomCentripetal"};
    p.includes = "#include \"shadebook/interpolation/catmull_rom.glsl\"\n";
    p.glsl = kCatmullRomBody;
    p.width = 360;
    p.height = 240;
    v.push_back(p);
  }
  {
    Picture p;
    p.file = "bilinear.png";
    p.title = "Bilinear interpolation over a 4 x 4 grid of colours";
    p.alt = "A square divided into a 4 by 4 grid of cells whose colours blend smoothly from corner to corner of each cell";
    p.caption = "sb_bilinear(q00, q10, q01, q11, t) per cell (shadebook/interpolation/bilinear.glsl)";
    p.formula = "(1&minus;t<sub>y</sub>)((1&minus;t<sub>x</sub>)q<sub>00</sub> + t<sub>x</sub>q<sub>10</sub>) + "
                "t<sub>y</sub>((1&minus;t<sub>x</sub>)q<sub>01</sub> + t<sub>x</sub>q<sub>11</sub>) (2.1.2&ndash;2.1.5)";
    p.shows = {"sb_bilinear"};
    p.includes = "#include \"shadebook/interpolation/bilinear.glsl\"\n";
    p.glsl = kBilinearBody;
    p.width = 240;
    p.height = 240;
    v.push_back(p);
  }
  {
    Picture p;
    p.file = "heightfield.png";
    p.title = "A heightfield y = h(x, z) shaded with its computed normals";
    p.alt = "A wavy green and beige terrain seen from above, lit from one side so that its slopes show as light and shade";
    p.caption = "sb_heightfieldNormal (central differences on a grid of spacing 1/64) and sb_lambert "
                "(shadebook/geometry/heightfield.glsl, shadebook/lighting/lambert.glsl); seen from above";
    p.formula = "N = normalize(&minus;(h<sub>R</sub>&minus;h<sub>L</sub>)/(2&Delta;x), 1, &minus;(h<sub>U</sub>&minus;h<sub>D</sub>)/(2&Delta;z)) "
                "(1.2.2, corrected); I = max(&lang;N,L&rang;,0) (3.2.3)";
    p.shows = {"sb_heightfieldNormal", "sb_lambert"};
    p.includes = "#include \"shadebook/geometry/heightfield.glsl\"\n#include \"shadebook/lighting/lambert.glsl\"\n";
    p.glsl = kHeightfieldBody;
    p.width = 240;
    p.height = 240;
    v.push_back(p);
  }
  {
    Picture p;
    p.file = "frames.png";
    p.title = "Frenet frames (top) and rotation-minimising frames (bottom) along a helix (left) and a curve with an inflection point (right)";
    p.alt = "Four panels of curves with small red, green and blue axis triples along them: on the curve with an "
            "inflection point the Frenet frame flips its green and blue axes halfway, the rotation-minimising frame does not";
    p.caption = "sb_frenetFrame(d1, d2) and sb_rmfStep / sb_rmfFrame (shadebook/geometry/frenet.glsl, "
                "rotation_minimizing.glsl); T red, N (or r) green, B (or s) blue";
    p.formula = "T = c&prime;/&#8214;c&prime;&#8214;, B = (c&prime;&times;c&Prime;)/&#8214;c&prime;&times;c&Prime;&#8214;, N = B&times;T "
                "(1.2.4&ndash;1.2.7); RMF: double reflection (Wang et al. 2008): the Frenet N flips at the inflection, the RMF does not";
    p.shows = {"sb_frenetFrame", "sb_rmfStep", "sb_rmfFrame"};
    p.includes = "#include \"shadebook/geometry/frenet.glsl\"\n#include \"shadebook/geometry/rotation_minimizing.glsl\"\n";
    p.glsl = kFramesBody;
    p.width = 480;
    p.height = 480;
    v.push_back(p);
  }
  return v;
}

// ---- plots: the GPU draws the curves, this side the axes, ticks, labels and legend ------------

constexpr double kTickPx = 11, kLabelPx = 12, kLegendPx = 12;

// Where the plot area lies in a picture: margins left, bottom, right, top in pixels.
struct PlotBox {
  double left = 0, bottom = 0, right = 0, top = 0;
};

PlotBox plot_box(const Picture& p) {
  const Font& f = Font::get();
  double tick_w = 0;
  for (double v : p.plot.y.ticks()) tick_w = std::max(tick_w, f.width(p.plot.y.format(v), kTickPx));
  double legend_w = 0;
  for (const auto& s : p.plot.series) legend_w = std::max(legend_w, f.width(s.label, kLegendPx));
  if (!p.plot.points.empty()) legend_w = std::max(legend_w, f.width(p.plot.points_label, kLegendPx));
  PlotBox b;
  b.left = std::ceil(8 + kLabelPx + 8 + tick_w + 6);
  b.bottom = std::ceil(6 + kTickPx + 8 + kLabelPx + 8);
  b.right = std::ceil(16 + 28 + 8 + legend_w + 8);
  b.top = 12;
  return b;
}

// The plot picture's fragment shader after its includes: the series' functions, the mapping from
// data to pixels, and a main() that draws every series (the first listed on top) and the points.
std::string plot_shader(const Picture& p, const PlotBox& b) {
  auto f = [](double v) { return f9(static_cast<float>(v)); };
  auto rgb = [&](const Rgb& c) { return "vec3(" + f(c[0]) + ", " + f(c[1]) + ", " + f(c[2]) + ")"; };
  std::ostringstream s;
  s << p.glsl << "\nconst vec4 rp_box = vec4(" << f(b.left) << ", " << f(b.bottom) << ", " << f(b.right) << ", " << f(b.top)
    << "); // left, bottom, right, top margins\n"
    << R"(vec2 rp_toPixel(vec2 d, vec2 lo, vec2 hi) {
    vec2 a = rp_box.xy, b = size - rp_box.zw;
    return a + (d - lo) / (hi - lo) * (b - a);
}
// The curve y = F(x) near this pixel: F at the pixel column's x and its neighbours.
float rp_xa, rp_xm, rp_xb;
bool rp_columns(vec2 lo, vec2 hi) {
    float dx = (hi.x - lo.x) / (size.x - rp_box.x - rp_box.z);
    rp_xm = lo.x + (gl_FragCoord.x - rp_box.x) * dx;
    rp_xa = rp_xm - dx;
    rp_xb = rp_xm + dx;
    return rp_xm >= lo.x && rp_xm <= hi.x;
}
vec3 rp_curve(vec3 c, float ya, float ym, float yb, vec3 ink, vec2 lo, vec2 hi) {
    vec2 a = rp_toPixel(vec2(rp_xa, ya), lo, hi), m = rp_toPixel(vec2(rp_xm, ym), lo, hi), b = rp_toPixel(vec2(rp_xb, yb), lo, hi);
    return rp_ink(c, ink, min(rp_segment(gl_FragCoord.xy, a, m), rp_segment(gl_FragCoord.xy, m, b)), 1.0);
}
void main() {
)";
  s << "    vec2 lo = vec2(" << f(p.plot.x.lo) << ", " << f(p.plot.y.lo) << "), hi = vec2(" << f(p.plot.x.hi) << ", "
    << f(p.plot.y.hi) << ");\n"
    << "    vec3 c = vec3(1.0);\n"
    << "    vec2 q = gl_FragCoord.xy;\n"
    << "    if (q.x >= rp_box.x && q.y >= rp_box.y && q.x <= size.x - rp_box.z && q.y <= size.y - rp_box.w && rp_columns(lo, hi)) {\n";
  for (auto it = p.plot.series.rbegin(); it != p.plot.series.rend(); ++it)
    s << "        c = rp_curve(c, " << it->glsl << "(rp_xa), " << it->glsl << "(rp_xm), " << it->glsl << "(rp_xb), "
      << rgb(it->colour) << ", lo, hi);\n";
  for (const auto& pt : p.plot.points)
    s << "        c = rp_ink(c, vec3(0.0), length(q - rp_toPixel(vec2(" << f(pt[0]) << ", " << f(pt[1])
      << "), lo, hi)), 3.0);\n";
  s << "    }\n    fragColor = vec4(c, 1.0);\n}\n";
  return s.str();
}

// Axes, ticks and their labels, the axis labels and the legend, onto the GPU's curves.
void annotate_plot(const Picture& p, const PlotBox& b, std::vector<std::uint8_t>& rgba) {
  const Font& f = Font::get();
  const Canvas c{p.width, p.height, &rgba};
  const Rgb ink{0.2f, 0.2f, 0.2f};
  const double x0 = b.left, x1 = p.width - b.right, y0 = p.height - b.bottom, y1 = b.top;  // rows top first
  auto px_x = [&](double v) { return x0 + (v - p.plot.x.lo) / (p.plot.x.hi - p.plot.x.lo) * (x1 - x0); };
  auto px_y = [&](double v) { return y0 - (v - p.plot.y.lo) / (p.plot.y.hi - p.plot.y.lo) * (y0 - y1); };
  const int ax = static_cast<int>(std::floor(x0)) - 1, ay = static_cast<int>(std::floor(y0));
  c.fill(ax, static_cast<int>(y1), ax + 1, ay + 1, ink);                      // the y axis
  c.fill(ax, ay, static_cast<int>(std::ceil(x1)) + 1, ay + 1, ink);             // the x axis
  for (double v : p.plot.x.ticks()) {
    const int x = static_cast<int>(std::floor(px_x(v)));
    c.fill(x, ay + 1, x + 1, ay + 6, ink);
    f.draw(c, p.plot.x.format(v), x + 0.5, ay + 6 + kTickPx, kTickPx, ink, 0.5);
  }
  for (double v : p.plot.y.ticks()) {
    const int y = static_cast<int>(std::floor(px_y(v)));
    c.fill(ax - 5, y, ax, y + 1, ink);
    f.draw(c, p.plot.y.format(v), ax - 8, y + 0.5 + kTickPx * 0.36, kTickPx, ink, 1);
  }
  f.draw(c, p.plot.x.label, (x0 + x1) / 2, p.height - 8.0, kLabelPx, ink, 0.5);
  f.draw(c, p.plot.y.label, 8 + kLabelPx, (y0 + y1) / 2, kLabelPx, ink, 0.5, true);
  // The legend, to the right of the plot area.
  double ly = y1 + 10;
  const double lx = x1 + 16;
  for (const auto& s : p.plot.series) {
    c.fill(static_cast<int>(lx), static_cast<int>(ly) - 1, static_cast<int>(lx) + 28, static_cast<int>(ly) + 1, s.colour);
    f.draw(c, s.label, lx + 36, ly + kLegendPx * 0.36, kLegendPx, ink);
    ly += kLegendPx + 10;
  }
  if (!p.plot.points.empty()) {
    for (int dy = -3; dy <= 3; ++dy)
      for (int dx = -3; dx <= 3; ++dx)
        if (dx * dx + dy * dy <= 10) c.blend(static_cast<int>(lx) + 14 + dx, static_cast<int>(ly) + dy, kBlack, 1);
    f.draw(c, p.plot.points_label, lx + 36, ly + kLegendPx * 0.36, kLegendPx, ink);
  }
}

Image image_of(const Picture& p) {
  Image im;
  im.file = p.file;
  im.title = p.title;
  im.alt = p.alt;
  im.functions = p.caption;
  im.formula = p.formula;
  im.shows = p.shows;
  im.width = p.width;
  im.height = p.height;
  return im;
}

Image draw_picture(Gpu& g, const Picture& p, const std::vector<float>& driver_ff, const std::vector<float>& shader_ff) {
  Image im = image_of(p);
  const std::string name = p.file.substr(0, p.file.rfind('.')) + ".frag";
  switch (p.kind) {
    case Kind::shader:
      im.rgba = draw(g, p.includes, p.glsl, p.width, p.height, name.c_str());
      break;
    case Kind::plot: {
      const PlotBox b = plot_box(p);
      im.rgba = draw(g, p.includes, plot_shader(p, b), p.width, p.height, name.c_str());
      annotate_plot(p, b, im.rgba);
      break;
    }
    case Kind::spheres: {
      // Three shader panels, then the driver's fixed-function sphere.
      const std::vector<std::uint8_t> shaded = draw(g, p.includes, p.glsl, 3 * kSphere, kSphere, name.c_str());
      im.rgba.assign(static_cast<std::size_t>(im.width * im.height * 4), 0);
      paste(im.rgba, im.width, shaded, 3 * kSphere, kSphere, 0);
      std::vector<std::uint8_t> ffp(static_cast<std::size_t>(kSphere * kSphere * 4));
      for (std::size_t i = 0; i < ffp.size(); ++i) ffp[i] = (i % 4 == 3) ? 255 : unorm8(driver_ff[i]);
      paste(im.rgba, im.width, ffp, kSphere, kSphere, 3 * kSphere);
      break;
    }
    case Kind::ff_difference: {
      im.rgba.assign(static_cast<std::size_t>(im.width * im.height * 4), 255);
      double max_abs = 0;
      std::size_t differ = 0;
      for (int y = 0; y < kSphere; ++y)
        for (int x = 0; x < kSphere; ++x) {
          const std::size_t s = static_cast<std::size_t>((y * kSphere + x) * 4);
          bool any = false;
          for (int c = 0; c < 3; ++c) {
            const float a = shader_ff[s + static_cast<std::size_t>(c)], b = driver_ff[s + static_cast<std::size_t>(c)];
            const double d = std::abs(double(a) - b);
            max_abs = std::max(max_abs, d);
            any |= d != 0;
            auto at = [&](int panel) { return static_cast<std::size_t>((y * im.width + panel * kSphere + x) * 4 + c); };
            im.rgba[at(0)] = unorm8(a);
            im.rgba[at(1)] = unorm8(b);
            im.rgba[at(2)] = unorm8(static_cast<float>(d * 65536.0));
          }
          differ += any;
        }
      std::ostringstream note;
      note << "max |shadebook &minus; driver| = " << max_abs << " over " << kSphere << "&times;" << kSphere << " pixels ("
           << differ << " differ at all)";
      im.note = note.str();
      break;
    }
  }
  return im;
}

std::string html_escape(const std::string& s) { return io::markup_escape(s); }

}  // namespace

std::vector<double> Axis::ticks() const {
  std::vector<double> t;
  if (!(step > 0) || !(hi > lo)) return t;
  const long first = static_cast<long>(std::ceil(lo / step - 1e-9)), last = static_cast<long>(std::floor(hi / step + 1e-9));
  for (long k = first; k <= last; ++k) t.push_back(static_cast<double>(k) * step);
  return t;
}

std::string Axis::format(double v) const {
  int decimals = 0;
  while (decimals < 6 && std::abs(step * std::pow(10.0, decimals) - std::round(step * std::pow(10.0, decimals))) > 1e-9) ++decimals;
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", decimals, v);
  std::string s = b;
  if (s.find_first_not_of("-0.") == std::string::npos && s[0] == '-') s.erase(0, 1);  // no "-0"
  return s;
}

const std::vector<Picture>& pictures() {
  static const std::vector<Picture> table = make_pictures();
  return table;
}

std::vector<Image> render_all(const Context& context) {
  Gpu g{context.gl(), {}};
  g.x.load(context);
  GLuint vao = 0;
  g.gl.GenVertexArrays(1, &vao);
  g.gl.BindVertexArray(vao);
  const std::vector<float> driver_ff = ff_sphere(g, true);
  const std::vector<float> shader_ff = ff_sphere(g, false);
  g.gl.BindVertexArray(vao);
  std::vector<Image> out;
  for (const Picture& p : pictures()) out.push_back(draw_picture(g, p, driver_ff, shader_ff));
  g.gl.DeleteVertexArrays(1, &vao);
  return out;
}

std::string encode_png(const Image& image) {
  std::string out;
  auto sink = [](void* ctx, void* data, int size) {
    static_cast<std::string*>(ctx)->append(static_cast<const char*>(data), static_cast<std::size_t>(size));
  };
  stbi_write_png_compression_level = 9;
  if (!stbi_write_png_to_func(sink, &out, image.width, image.height, 4, image.rgba.data(), image.width * 4))
    throw std::runtime_error("render: PNG encoding of " + image.file + " failed");
  return out;
}

std::string index_html(const std::vector<Image>& images, const std::string& matrix_md, const std::string& matrix_missing) {
  std::ostringstream h;
  h << "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>shadebook: pictures of every function</title>\n"
       "<style>body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;color:#222}"
       "figure{margin:2em 0}img{max-width:100%;image-rendering:pixelated;border:1px solid #ccc}"
       "figcaption{margin-top:.5em}.f{font-family:serif;font-size:1.05em}.n{color:#555}"
       "pre{background:#f6f6f6;padding:1em;overflow:auto}</style></head><body>\n"
       "<h1>shadebook: pictures of every function</h1>\n"
       "<p>Rendered by <code>shadebook render</code> through OpenGL on Mesa llvmpipe, each from the library's own GLSL "
       "(flattened by shadebook's preprocessor); the fixed-function panels also through the driver's own pipeline.</p>\n";
  for (const Image& im : images) {
    h << "<figure><img src=\"" << im.file << "\" width=\"" << im.width << "\" height=\"" << im.height << "\" alt=\""
      << html_escape(im.alt) << "\"><figcaption><b>" << html_escape(im.title) << "</b><br>" << im.functions
      << "<br><span class=\"f\">" << im.formula << "</span>";
    if (!im.note.empty()) h << "<br><span class=\"n\">" << im.note << "</span>";
    h << "</figcaption></figure>\n";
  }
  h << "<h2>Conformance matrix</h2>\n";
  if (matrix_md.empty()) h << "<p>" << html_escape(matrix_missing) << "</p>\n";
  else h << "<pre>" << html_escape(matrix_md) << "</pre>\n";
  h << "</body></html>\n";
  return h.str();
}

KnownPixels known_pixels() {
  KnownPixels k;
  // The Blinn-Phong highlight: the sphere point whose normal is nearest to H = (L + V) / |L + V|,
  // searched over the panel's pixel centres in double.
  double best = -2;
  for (int y = 0; y < kSphere; ++y)
    for (int x = 0; x < kSphere; ++x) {
      glm::dvec2 uv = (glm::dvec2(x + 0.5, kSphere - 1 - y + 0.5) / double(kSphere)) * 2.4 - 1.2;
      double r2 = glm::dot(uv, uv);
      if (r2 >= 1) continue;
      glm::dvec3 N(uv, std::sqrt(1 - r2)), P = glm::dvec3(kCenter) + N;
      glm::dvec3 L = glm::normalize(glm::dvec3(kLightPos) - P), V = glm::normalize(-P);
      double nh = glm::dot(N, glm::normalize(L + V));
      if (nh > best) best = nh, k.highlight_x = kSphere + x, k.highlight_y = y;
    }
  // Far outside the spot's 30-degree cone (the spot panel's corner): the scene's ambient 0.1 times
  // the material's 0.5, the light's own ambient scaled by spot = 0.
  k.dark_x = kPlane + 4;
  k.dark_y = 4;
  for (auto& v : k.dark_value) v = static_cast<std::uint8_t>(std::lround(0.05 * 255));
  return k;
}

}  // namespace shadebook::harness::render
