// tests/harness/planted_test.cpp: the harness catches real bugs. Each case copies the library to a
// temporary folder, plants one mistake, runs `shadebook check` on the copy (as a user would, the
// real program with --glsl) over the function's area, and asserts that the planted function fails
// in every configuration (EGL's drivers, Vulkan's lavapipe, Chromium's WebGL), far outside its
// budget, with a report that names it and its worst input,
// while every function of the area that does not call it still passes. The export cell runs
// `check --export` on a caller of the planted function: its export must carry the mistake.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "known_failures.hpp"
#include "shadebook/harness/runner.hpp"

namespace shadebook::harness {
namespace {

namespace fs = std::filesystem;

struct Plant {
  std::string name;      // test name
  std::string file;      // under glsl/
  std::string from, to;  // the mistake: one exact replacement
  std::string victim;    // the GLSL key that must fail
  std::string filter;    // what to check (the area)
  // Run the check on each function's export (shadebook check --export), and the file the victim's
  // report names when the mistake is planted in a file it depends on ("" for `file`).
  bool as_export = false;
  std::string victim_file;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Which public functions call `victim`, directly or through others (by name: overloads of a
// caller count together), read from the library's text: a mistake in sb_attenuation must also
// show in sb_phongShade, which calls it, and nowhere else.
std::set<std::string> callers_of(const fs::path& root, const std::string& victim) {
  std::map<std::string, std::set<std::string>> calls;  // function name -> sb_ names its bodies use
  static const std::regex def(R"(\b\w+\s+(sb_\w+)\s*\([^()]*\)\s*\{)"), use(R"(\b(sb_\w+)\s*\()");
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (e.path().extension() != ".glsl") continue;
    const std::string text = slurp(e.path());
    for (auto it = std::sregex_iterator(text.begin(), text.end(), def); it != std::sregex_iterator(); ++it) {
      std::size_t open = static_cast<std::size_t>(it->position(0) + it->length(0)) - 1, depth = 0, end = open;
      for (; end < text.size(); ++end) {
        if (text[end] == '{') ++depth;
        if (text[end] == '}' && --depth == 0) break;
      }
      const std::string body = text.substr(open, end - open);
      for (auto u = std::sregex_iterator(body.begin(), body.end(), use); u != std::sregex_iterator(); ++u)
        calls[(*it)[1]].insert((*u)[1]);
    }
  }
  std::set<std::string> out;
  for (bool grew = true; grew;) {
    grew = false;
    for (const auto& [fn, used] : calls)
      if (!out.count(fn) && (used.count(victim) || std::any_of(used.begin(), used.end(), [&](const auto& u) { return out.count(u) > 0; })))
        grew = out.insert(fn).second || grew;
  }
  return out;
}

class Planted : public ::testing::TestWithParam<Plant> {};

TEST_P(Planted, FailsExactlyThatFunctionWithAUsefulReport) {
  const Plant& p = GetParam();
  const fs::path tmp = fs::temp_directory_path() / ("shadebook_planted_" + p.name + "_" + std::to_string(::getpid()));
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  fs::copy(SHADEBOOK_SOURCE_DIR "/glsl", tmp / "glsl", fs::copy_options::recursive);
  const fs::path target = tmp / "glsl" / p.file;
  std::string text = slurp(target);
  auto at = text.find(p.from);
  ASSERT_NE(at, std::string::npos) << "the text to plant the mistake in is gone from " << p.file << ": " << p.from;
  text.replace(at, p.from.size(), p.to);
  std::ofstream(target, std::ios::binary) << text;

  const std::string json_out = (tmp / "report.json").string(), text_out = (tmp / "report.txt").string();
  // EGL's drivers and every engine beyond Mesa's GL: lavapipe's Vulkan, Chromium's WebGL and WebGPU.
  const std::string common = std::string(SHADEBOOK_EXE) + " check --glsl " + (tmp / "glsl").string() +
                             " --backend egl,vulkan,webgl,webgpu --lang all --samples 4096 --filter '" + p.filter + "'" +
                             (p.as_export ? " --export" : "");
  int status = std::system((common + " --format json -o " + json_out + " 2>/dev/null").c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1) << "check must exit 1 on the planted mistake";
  // The text report's content, from EGL alone (the JSON run above has every engine's cells).
  std::system((std::string(SHADEBOOK_EXE) + " check --glsl " + (tmp / "glsl").string() + " --backend egl --driver llvmpipe" +
               " --no-validate --samples 4096 --filter '" + p.filter + "'" + (p.as_export ? " --export" : "") + " -o " + text_out +
               " 2>/dev/null")
                  .c_str());

  nlohmann::json j = nlohmann::json::parse(slurp(json_out));
  const std::string victim_name = p.victim.substr(0, p.victim.find('('));
  const std::set<std::string> callers = callers_of(tmp / "glsl", victim_name);
  std::size_t victim_cells = 0;
  std::set<std::string> victim_where;  // "backend stage target"
  for (const auto& r : j["results"]) {
    Result res = result_from_json(r);
    if (res.status == Status::unsupported) continue;  // softpipe gl450 / vk450, compute before GLSL 4.30
    if (res.key == p.victim) {
      ++victim_cells;
      victim_where.insert(res.backend + " " + res.stage + " " + res.target);
      EXPECT_EQ(res.status, Status::fail) << describe(res);
      EXPECT_GT(res.budget_ratio, 10.0) << describe(res);  // far outside, not a marginal miss
      ASSERT_TRUE(r["worst_input"].is_string()) << r.dump();
      EXPECT_NE(r["worst_input"].get<std::string>().find("0x"), std::string::npos) << r.dump();
    } else if (callers.count(res.name)) {
      // It calls the planted function: it may fail too (and usually does); nothing to assert.
    } else if (testing::known_reason(res).empty()) {
      EXPECT_TRUE(res.pass()) << "a function that does not use " << victim_name << " failed:\n" << describe(res);
    }
  }
  // EGL, fragment and vertex: llvmpipe every target (vk450 as SPIR-V), softpipe all but gl450 and
  // vk450 (GL 3.3 at most); compute: llvmpipe gl450 es300 vk450, softpipe es300 (GLES 3.1).
  // Vulkan: vk450 in all three stages. WebGL: es100 and es300, fragment and vertex. HLSL (the
  // mistake planted in the GLSL, caught in its HLSL export): egl/llvmpipe and vulkan/lavapipe, two
  // shader models, fragment and compute. WGSL (caught in its WGSL export): webgpu, compute and
  // fragment.
  EXPECT_EQ(victim_cells, 2 * (7u + 5u) + 3u + 1u + 3u + 4u + 4u + 4u + 2u)
      << "the planted function must run on every engine and driver, every target and stage";
  for (const char* where : {"egl frag vk450", "egl vert vk450", "egl comp vk450", "egl vert gl110", "egl vert es100",
                            "egl comp es300", "egl comp gl450", "vulkan comp vk450", "vulkan frag vk450", "vulkan vert vk450",
                            "webgl frag es100", "webgl vert es100", "webgl frag es300", "webgl vert es300",
                            "egl frag hlsl5.0", "egl comp hlsl5.0", "egl frag hlsl6.0", "egl comp hlsl6.0",
                            "vulkan frag hlsl5.0", "vulkan comp hlsl5.0", "vulkan frag hlsl6.0", "vulkan comp hlsl6.0",
                            "webgpu frag wgsl", "webgpu comp wgsl"})
    EXPECT_TRUE(victim_where.count(where)) << "the planted mistake was not run in " << where;
  const std::string report = slurp(text_out);
  EXPECT_NE(report.find(p.victim.substr(0, p.victim.find('('))), std::string::npos);
  EXPECT_NE(report.find("worst ratio"), std::string::npos) << report;
  EXPECT_NE(report.find(p.victim_file.empty() ? p.file : p.victim_file), std::string::npos);
  if (p.as_export) {
    EXPECT_NE(report.find("ran as its shadebook export"), std::string::npos) << report;
  }
  fs::remove_all(tmp);
}

INSTANTIATE_TEST_SUITE_P(
    Mistakes, Planted,
    ::testing::Values(
        Plant{"ReflectSign", "shadebook/lighting/phong.glsl", "return reflect(-L, N);", "return reflect(L, N);",
              "sb_reflectedLight(vec3,vec3)", "shadebook/lighting/*", false, ""},
        Plant{"TransposedRotation", "shadebook/transform/rotation.glsl",
              "return mat3(  c,   s, 0.0,\n                 -s,   c, 0.0,",
              "return mat3(  c,  -s, 0.0,\n                  s,   c, 0.0,", "sb_rotateZ(float)",
              "shadebook/transform/*", false, ""},
        Plant{"DroppedAttenuationTerm", "shadebook/lighting/attenuation.glsl", "kc + (kl + kq * d) * d",
              "kc + (kq * d) * d", "sb_attenuation(float,float,float,float)", "shadebook/lighting/*", false, ""},
        Plant{"SmoothstepPolynomial", "shadebook/interpolation/smoothstep.glsl", "return t * t * (3.0 - 2.0 * t);",
              "return t * t * (3.0 - t);", "sb_smoothstep(float,float,float)", "shadebook/interpolation/*", false, ""},
        // The export cell: a mistake in a dependency (sb_safeNormalize(vec3, vec3)) is caught in the
        // export of a function that calls it, which carries its own copy of the dependency.
        Plant{"InTheExportOfACaller", "shadebook/common/safe.glsl",
              "vec3 sb_safeNormalize(vec3 v, vec3 fallback) {\n    float l2 = dot(v, v);\n    return l2 > SB_TINY ? v * inversesqrt(l2) : fallback;",
              "vec3 sb_safeNormalize(vec3 v, vec3 fallback) {\n    float l2 = dot(v, v);\n    return l2 > SB_TINY ? v * inversesqrt(l2 * 0.25) : fallback;",
              "sb_halfway(vec3,vec3)", "sb_halfway", true, "shadebook/lighting/blinn_phong.glsl"}),
    [](const auto& i) { return i.param.name; });

}  // namespace
}  // namespace shadebook::harness
