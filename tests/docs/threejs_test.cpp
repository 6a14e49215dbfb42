// tests/docs/threejs_test.cpp: the three.js examples of README.md and docs/engines.md run as
// written, by the real three.js (the pinned r187 that tools/shadebook installs from npm into
// build/npm, tools/npm/package-lock.json) in a real browser (headless Chromium, WebGL 2 through
// ANGLE on SwiftShader), and each lit sphere it draws compared, pixel by pixel, with the library's
// CPU references (within one 8-bit unit).
//
// Each `<!-- example:three-NAME -->` section's sh block runs with the built program; its js block
// is the page's module, as written but for two things a bundler does: `import X from './F?raw'`
// (Vite's raw import) becomes the file's text, and `scene` is the page's. The page then renders
// `scene` and reads back the pixels, then renders the same meshes again with the example's own
// vertex shader and a fragment shader that writes its interpolated varyings (vNormal, vView) into
// a float target: the CPU side computes what the example's fragment shader means from exactly the
// inputs the GPU had. A shader that three.js cannot compile fails the test with three.js's own
// message (console.error) and the program's link status.
//
// The data `shadebook export --engine three` ships is checked against the same three.js: the
// prefixes three writes before a material's shaders (captured from the compiled programs), and the
// names its ShaderChunk defines. SHADEBOOK_UPDATE_ENGINE_DATA=1 rewrites them from it.
#include <gmock/gmock.h>
#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include <glm/glm.hpp>

#include "../tools/validate/support.hpp"
#include "examples.hpp"
#include "shadebook/browser/browser.hpp"
#include "shadebook/export/engine.hpp"
#include "shadebook/lighting/blinn_phong.hpp"
#include "shadebook/lighting/lambert.hpp"

namespace b = shadebook::browser;
namespace ex = shadebook::exporter;
namespace fs = std::filesystem;
using ::testing::HasSubstr;

namespace {

void write_file(const std::string& path, const std::string& data) { std::ofstream(path, std::ios::binary) << data; }

const std::string kThree = SHADEBOOK_THREE_DIR;  // build/npm/node_modules/three
const std::string kData = SHADEBOOK_SOURCE_DIR "/tools/export/engines";

std::string three_or_fail() {
  if (!fs::is_regular_file(kThree + "/build/three.module.js"))
    return "three.js is not installed at " + kThree + ": tools/shadebook test installs tools/npm's pinned packages (npm ci)";
  return "";
}

// The fenced blocks of each `<!-- example:three-NAME -->` section of README.md and docs/engines.md.
std::map<std::string, std::map<std::string, std::string>> examples() {
  return sbtest::examples(sbtest::slurp(SHADEBOOK_SOURCE_DIR "/README.md") + "\n## \n" +
                              sbtest::slurp(SHADEBOOK_SOURCE_DIR "/docs/engines.md"),
                          "three");
}

// A JS string literal holding `s`.
std::string js_string(const std::string& s) {
  std::string o = "\"";
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') o += '\\', o += static_cast<char>(c);
    else if (c == '\n') o += "\\n";
    else if (c < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      o += buf;
    } else o += static_cast<char>(c);
  }
  return o + "\"";
}

b::Options browser_options() {
  b::Options o;
  o.extra_args = {"--allow-file-access-from-files"};  // the page imports three.js's modules from file://
  o.width = 256;
  o.height = 256;
  return o;
}

std::string url_of(const fs::path& p) { return "file://" + fs::absolute(p).string(); }

// The page around an example's module: three.js by an import map, the scene and camera it adds
// its meshes to, and sbRun(), which renders them and reads back what three.js drew and the
// inputs of every pixel.
constexpr int kSize = 96;
std::string page(const std::string& module_text) {
  return R"(<!doctype html><html><head><meta charset="utf-8"><title>shadebook three.js example</title>
<script type="importmap">{"imports": {"three": ")" +
         url_of(kThree + "/build/three.module.js") + R"("}}</script></head><body>
<script>
window.sbErrors = [];
const sbConsoleError = console.error;
console.error = (...a) => { window.sbErrors.push(a.map(String).join(' ')); sbConsoleError.apply(console, a); };
window.addEventListener('error', (e) => window.sbErrors.push(String(e.message)));
</script>
<script type="module">
import * as SB_THREE from 'three';
const scene = new SB_THREE.Scene();
window.sbScene = scene;
)" + module_text + R"(
window.sbMaterial = typeof material === 'undefined' ? null : material;
window.sbReady = true;
</script>
<script type="module">
import * as THREE from 'three';
window.sbRun = () => {
  const size = )" + std::to_string(kSize) + R"(;
  const renderer = new THREE.WebGLRenderer({ antialias: false, preserveDrawingBuffer: true });
  renderer.setPixelRatio(1);
  renderer.setSize(size, size);
  renderer.setClearColor(0x000000, 0);
  document.body.appendChild(renderer.domElement);
  const camera = new THREE.PerspectiveCamera(40, 1, 0.1, 10);
  camera.position.set(0, 0, 3.2);
  camera.lookAt(0, 0, 0);
  const scene = window.sbScene, material = window.sbMaterial;
  if (!material) return { error: 'the example defines no const material' };
  renderer.render(scene, camera);
  const gl = renderer.getContext();
  const prog = renderer.properties.get(material).currentProgram;
  const linked = !!prog && gl.getProgramParameter(prog.program, gl.LINK_STATUS);
  const color = new Uint8Array(size * size * 4);
  gl.readPixels(0, 0, size, size, gl.RGBA, gl.UNSIGNED_BYTE, color);
  // The example's vertex shader again, its varyings written out in full precision.
  const raw = material.isRawShaderMaterial === true, glsl3 = material.glslVersion === THREE.GLSL3;
  const read = (v) => {
    const head = glsl3 ? 'in vec3 vNormal;\nin vec3 vView;\nlayout(location = 0) out highp vec4 sbOut;\n'
                       : (raw ? 'precision highp float;\n' : '') + 'varying vec3 vNormal;\nvarying vec3 vView;\n';
    const out = glsl3 ? 'sbOut' : 'gl_FragColor';
    const Kind = raw ? THREE.RawShaderMaterial : THREE.ShaderMaterial;
    const m = new Kind({ glslVersion: material.glslVersion, uniforms: material.uniforms, vertexShader: material.vertexShader,
                         fragmentShader: head + 'void main() { ' + out + ' = vec4(' + v + ', 1.0); }\n' });
    const rt = new THREE.WebGLRenderTarget(size, size, { type: THREE.FloatType });
    const saved = new Map();
    scene.traverse((o) => { if (o.isMesh) { saved.set(o, o.material); o.material = m; } });
    renderer.setRenderTarget(rt);
    renderer.setClearColor(0x000000, 0);
    renderer.clear();
    renderer.render(scene, camera);
    const px = new Float32Array(size * size * 4);
    renderer.readRenderTargetPixels(rt, 0, 0, size, size, px);
    renderer.setRenderTarget(null);
    scene.traverse((o) => { if (saved.has(o)) o.material = saved.get(o); });
    return Array.from(px);
  };
  const N = read('vNormal'), V = read('vView');
  const light = material.uniforms && material.uniforms.uLightDir ? material.uniforms.uLightDir.value.toArray() : null;
  return { linked, errors: window.sbErrors, color: Array.from(color), normal: N, view: V, light,
           revision: THREE.REVISION, renderer: gl.getParameter(gl.getExtension('WEBGL_debug_renderer_info').UNMASKED_RENDERER_WEBGL) };
};
window.sbRunnerReady = true;
</script></body></html>
)";
}

// The example's js block as the page's module: `import X from './F?raw';` becomes F's text.
std::string module_of(const std::string& js, const fs::path& dir) {
  std::string out;
  std::istringstream in(js);
  const std::regex raw_import(R"(^\s*import\s+(\w+)\s+from\s+'\./([^'?]+)\?raw';\s*$)");
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    if (std::regex_match(line, m, raw_import)) {
      const fs::path f = dir / m[2].str();
      EXPECT_TRUE(fs::is_regular_file(f)) << "the example imports " << f << ", which its commands did not write";
      out += "const " + m[1].str() + " = " + js_string(sbtest::slurp(f.string())) + ";\n";
    } else {
      out += line + "\n";
    }
  }
  return out;
}


struct Rendered {
  nlohmann::json r;
  std::string png;
};

// Loads the page of `module_text` (written into `dir`) and runs sbRun.
Rendered render(const std::string& module_text, const fs::path& dir) {
  const fs::path html = dir / "page.html";
  write_file(html.string(), page(module_text));
  b::Browser br(browser_options());
  b::Page p = br.new_page();
  p.navigate(url_of(html));
  for (int i = 0; i < 200 && p.evaluate("window.sbReady === true && window.sbRunnerReady === true") != true; ++i) {
    if (p.evaluate("window.sbErrors.length") != 0) break;
    ::usleep(50000);
  }
  Rendered out;
  nlohmann::json ready = p.evaluate("window.sbReady === true");
  if (ready != true) {
    out.r = {{"error", "the example's module did not run"}, {"errors", p.evaluate("window.sbErrors")}};
    for (const auto& m : p.console()) out.r["errors"].push_back(m.text);
    return out;
  }
  out.r = p.evaluate("window.sbRun()");
  out.png = p.screenshot();
  return out;
}

// What the examples' fragment shaders compute, from the inputs the GPU had: the lit sphere of
// sb_lambert and sb_blinnPhong (shininess 32) under uLightDir, ambient 0.1.
double shade(glm::dvec3 n, glm::dvec3 v, glm::dvec3 l) {
  const glm::dvec3 N = glm::normalize(n), V = glm::normalize(v);
  const double d = shadebook::ref::lambert(N, l);
  const double s = shadebook::ref::blinnPhong(N, l, V, 32.0);
  return 0.1 + 0.7 * d + 0.4 * s;
}

// Every covered pixel within one 8-bit unit of the CPU's value; returns how many were compared.
int compare(const Rendered& got, const std::string& name) {
  const nlohmann::json& r = got.r;
  if (r.contains("error")) {
    ADD_FAILURE() << name << ": " << r.dump(1);
    return 0;
  }
  EXPECT_TRUE(r.at("linked").get<bool>()) << name << ": three.js's program did not link: " << r.at("errors").dump(1);
  EXPECT_TRUE(r.at("errors").empty()) << name << ": three.js reported: " << r.at("errors").dump(1);
  if (!r.at("linked").get<bool>()) return 0;
  EXPECT_EQ(r.at("revision").get<std::string>(), "187");
  const auto& c = r.at("color");
  const auto& n = r.at("normal");
  const auto& v = r.at("view");
  EXPECT_FALSE(r.at("light").is_null()) << name << ": the example has no uLightDir uniform";
  if (r.at("light").is_null()) return 0;
  // The light as three.js uploads it: the JS (double) vector, rounded to float.
  const glm::dvec3 l(static_cast<float>(r["light"][0].get<double>()), static_cast<float>(r["light"][1].get<double>()),
                     static_cast<float>(r["light"][2].get<double>()));
  int compared = 0, worst = 0, lit = 0;
  std::string where;
  for (int i = 0; i < kSize * kSize; ++i) {
    if (n[4 * i + 3].get<double>() != 1.0) {
      EXPECT_EQ(c[4 * i + 3].get<int>(), 0) << name << ": pixel " << i << " is drawn but not covered by the sphere";
      continue;
    }
    auto vec = [&](const nlohmann::json& a) {
      // The varyings as the GPU interpolated them (float), widened exactly.
      return glm::dvec3(a[4 * i].get<double>(), a[4 * i + 1].get<double>(), a[4 * i + 2].get<double>());
    };
    const double want = std::round(std::clamp(shade(vec(n), vec(v), l), 0.0, 1.0) * 255.0);
    for (int k = 0; k < 3; ++k) {
      const int diff = std::abs(c[4 * i + k].get<int>() - static_cast<int>(want));
      if (diff > worst) worst = diff, where = "pixel (" + std::to_string(i % kSize) + ", " + std::to_string(i / kSize) + ")";
    }
    EXPECT_EQ(c[4 * i + 3].get<int>(), 255) << name << ": pixel " << i;
    if (want > 0.1 * 255 + 10) ++lit;
    ++compared;
  }
  EXPECT_LE(worst, 1) << name << ": " << where << " differs from the CPU reference by " << worst << " 8-bit units";
  EXPECT_GT(compared, kSize * kSize / 4) << name << ": the sphere covers too few pixels";
  EXPECT_GT(lit, compared / 4) << name << ": too few pixels are lit: the light is not where the example says";
  return compared;
}

class ThreeJs : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string why = three_or_fail();
    ASSERT_TRUE(why.empty()) << why;
  }
  sbtest::Scratch s{std::string("threejs_") + ::testing::UnitTest::GetInstance()->current_test_info()->name()};
  const std::map<std::string, std::map<std::string, std::string>> ex = examples();

  void run_example(const std::string& name) {
    ASSERT_TRUE(ex.count(name)) << "no <!-- example:" << name << " --> in README.md or docs/engines.md";
    const auto& e = ex.at(name);
    for (const auto& [lang, text] : e)
      if (lang.rfind("glsl", 0) == 0) {
        // A glsl block's first line names its file: "// lit.frag".
        const std::string first = text.substr(0, text.find('\n'));
        ASSERT_EQ(first.rfind("// ", 0), 0u) << name << ": a glsl block starts with a comment naming its file";
        s.write(first.substr(3), text);
      }
    // A three.js project: its package under node_modules/, where --from finds three's chunks.
    fs::create_directories(s.dir / "node_modules");
    fs::create_symlink(kThree, s.dir / "node_modules/three");
    ASSERT_TRUE(e.count("sh")) << name;
    sbtest::run_commands(e.at("sh"), s.dir.string());
    if (HasFatalFailure()) return;
    ASSERT_TRUE(e.count("js")) << name;
    Rendered got = render(module_of(e.at("js"), s.dir), s.dir);
    write_file(s.path(name + ".png"), got.png);
    if (const char* keep = std::getenv("SHADEBOOK_KEEP_PICTURES")) write_file(std::string(keep) + "/" + name + ".png", got.png);
    const int n = compare(got, name);
    std::printf("%s: %d pixels of the lit sphere compared with the CPU references (%s)\n", name.c_str(), n,
                got.r.value("renderer", std::string("?")).c_str());
  }
};

TEST_F(ThreeJs, ReadmeShaderMaterialGlsl3) { run_example("three-readme"); }
TEST_F(ThreeJs, ShaderMaterialGlsl1) { run_example("three-shader-glsl1"); }
TEST_F(ThreeJs, RawShaderMaterial) { run_example("three-raw"); }
TEST_F(ThreeJs, FromAThreeStyleShaderWithCommonChunk) { run_example("three-from"); }

// The test is not blind: a fragment shader three.js cannot compile (the README's old example,
// gl_FragColor under GLSL3) fails with three.js's own message, and a wrong shading fails the
// pixel comparison.
TEST_F(ThreeJs, ABrokenOrWrongShaderFailsTheComparison) {
  sbtest::run_commands("tools/shadebook export --engine three sb_blinnPhong sb_lambert -o lighting.glsl\n", s.dir.string());
  ASSERT_FALSE(HasFatalFailure());
  const std::string vs =
      "const vertexShader = `out vec3 vNormal; out vec3 vView; void main() { vec4 p = modelViewMatrix * vec4(position, 1.0); "
      "vNormal = normalMatrix * normal; vView = -p.xyz; gl_Position = projectionMatrix * p; }`;\n";
  auto module = [&](const std::string& body) {
    return "import * as THREE from 'three';\nimport lighting from './lighting.glsl?raw';\n" + vs +
           "const material = new THREE.ShaderMaterial({ glslVersion: THREE.GLSL3, uniforms: { uLightDir: { value: new "
           "THREE.Vector3(0, 1, 1).normalize() } }, vertexShader, fragmentShader: lighting + `uniform vec3 uLightDir; in vec3 "
           "vNormal; in vec3 vView; " +
           body + "` });\nscene.add(new THREE.Mesh(new THREE.SphereGeometry(1, 64, 32), material));\n";
  };
  Rendered broken = render(module_of(module("void main() { gl_FragColor = vec4(1.0); }"), s.dir), s.dir);
  ASSERT_FALSE(broken.r.contains("error")) << broken.r.dump(1);
  EXPECT_FALSE(broken.r.at("linked").get<bool>());
  EXPECT_THAT(broken.r.at("errors").dump(), HasSubstr("gl_FragColor"));
  Rendered wrong = render(module_of(module("out highp vec4 c; void main() { vec3 N = normalize(vNormal); c = vec4(vec3(0.1 + 0.7 * "
                                           "sb_lambert(N, uLightDir) + 0.4 * sb_blinnPhong(N, uLightDir, normalize(vView), 16.0)), 1.0); }"),
                                    s.dir),
                          s.dir);
  ASSERT_TRUE(wrong.r.at("linked").get<bool>()) << wrong.r.dump(1);
  {
    ::testing::TestPartResultArray failures;
    ::testing::ScopedFakeTestPartResultReporter reporter(::testing::ScopedFakeTestPartResultReporter::INTERCEPT_ONLY_CURRENT_THREAD,
                                                          &failures);
    compare(wrong, "shininess 16 where the CPU says 32");
    EXPECT_GT(failures.size(), 0) << "a shininess of 16 where the CPU computes 32 went unnoticed";
    bool differs = false;
    for (int i = 0; i < failures.size(); ++i)
      differs = differs || std::string(failures.GetTestPartResult(i).message()).find("differs from the CPU reference") != std::string::npos;
    EXPECT_TRUE(differs);
  }
}

// What three.js writes before each material's shaders is what tools/export/engines/three/ ships
// (export --engine three --from reads a shader as three.js will compile it with it).
TEST_F(ThreeJs, TheShippedPrefixesAreTheOnesThreeWrites) {
  const std::string module = R"(
import * as THREE from 'three';
window.sbCapture = () => {
  const renderer = new THREE.WebGLRenderer();
  const gl = renderer.getContext();
  const out = {};
  const kinds = [['ShaderMaterial', THREE.ShaderMaterial, null], ['ShaderMaterial.GLSL3', THREE.ShaderMaterial, THREE.GLSL3],
                 ['RawShaderMaterial', THREE.RawShaderMaterial, null], ['RawShaderMaterial.GLSL3', THREE.RawShaderMaterial, THREE.GLSL3]];
  for (const [name, Kind, version] of kinds) {
    // Each its own text: three.js caches programs by their source (and not by glslVersion).
    const m = new Kind({ glslVersion: version, vertexShader: '//SB_MARK ' + name + '\nvoid main() { gl_Position = vec4(0.0); }',
                         fragmentShader: '//SB_MARK ' + name + '\nvoid main() {}' });
    const scene = new THREE.Scene();
    scene.add(new THREE.Mesh(new THREE.PlaneGeometry(2, 2), m));
    renderer.render(scene, new THREE.Camera());
    const p = renderer.properties.get(m).currentProgram.program;
    for (const sh of gl.getAttachedShaders(p)) {
      const src = gl.getShaderSource(sh);
      out[name + (gl.getShaderParameter(sh, gl.SHADER_TYPE) === gl.VERTEX_SHADER ? '.vert' : '.frag')] = src.slice(0, src.indexOf('//SB_MARK'));
    }
  }
  return out;
};
)";
  const fs::path html = s.dir / "capture.html";
  write_file(html.string(), page(module));
  b::Browser br(browser_options());
  b::Page p = br.new_page();
  p.navigate(url_of(html));
  for (int i = 0; i < 200 && p.evaluate("typeof window.sbCapture === 'function'") != true; ++i) ::usleep(50000);
  const nlohmann::json got = p.evaluate("window.sbCapture()");
  ASSERT_EQ(got.size(), 8u) << got.dump(1);
  const bool update = std::getenv("SHADEBOOK_UPDATE_ENGINE_DATA") != nullptr;
  for (const auto& [file, text] : got.items()) {
    const std::string path = kData + "/three/" + file;
    if (update) write_file(path, text.get<std::string>());
    EXPECT_EQ(sbtest::slurp(path), text.get<std::string>())
        << "tools/export/engines/three/" << file << " is not what three.js " << kThree
        << " writes; rerun with SHADEBOOK_UPDATE_ENGINE_DATA=1 to rewrite it";
  }
}

// The names shipped for --engine three (without --three) are the pinned package's.
TEST_F(ThreeJs, TheShippedNamesAreThePackagesNames) {
  std::string err;
  const auto names = ex::three::names_of(kThree, kData, &err);
  ASSERT_TRUE(err.empty()) << err;
  // What a three.js developer would name first: common's macros and functions, the prefix's uniforms.
  for (const char* n : {"PI", "saturate", "transformDirection", "luminance", "cameraPosition", "modelViewMatrix", "linearToOutputTexel"})
    EXPECT_TRUE(names.count(n)) << n;
  const std::string text = ex::three::names_file_text(names);
  const std::string path = kData + "/three/names.txt";
  if (std::getenv("SHADEBOOK_UPDATE_ENGINE_DATA")) write_file(path, text);
  EXPECT_EQ(sbtest::slurp(path), text) << "tools/export/engines/three/names.txt is not " << kThree
                                       << "'s; rerun with SHADEBOOK_UPDATE_ENGINE_DATA=1 to rewrite it";
}

}  // namespace
