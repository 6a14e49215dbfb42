// tests/tools/validate/webgl_test.cpp: the webgl1 and webgl2 targets, compiled by ANGLE in a
// headless browser: what glslang accepts and WebGL rejects (a loop bound by a uniform in WebGL 1,
// a reserved webgl_ name), mapped to the user's file and line with the include chain, in every
// report format; the library passes them.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>

#include "shadebook/validate/validate.hpp"
#include "support.hpp"

namespace {

using sbtest::Scratch;

// A shader that is fine for glslang (its default limits allow non-constant loops) and for every
// desktop driver, but not for WebGL 1: GLSL ES 1.00 Appendix A wants a for loop's bound to be a
// constant expression. The loop sits in an included file, on its line 6.
const char* kLoopLib =
    "/* loop.glsl: sums n terms.\n"
    " * targets:  es100 es300 */\n"
    "#ifndef SB_TEST_LOOP_GLSL\n"
    "#define SB_TEST_LOOP_GLSL\n"
    "float sb_sumTo(int n) {\n"
    "    float s = 0.0; for (int i = 0; i < n; ++i) s += float(i);\n"
    "    return s;\n"
    "}\n"
    "#endif\n";
const char* kLoopFrag =
    "#version 100\n"
    "precision highp float;\n"
    "#include \"inc/loop.glsl\"\n"
    "uniform int n;\n"
    "void main() { gl_FragColor = vec4(sb_sumTo(n)); }\n";

struct WebGL : ::testing::Test {
  // A folder per test: ctest runs the tests of this fixture in parallel processes.
  Scratch s{std::string("validate-webgl-") + ::testing::UnitTest::GetInstance()->current_test_info()->name()};
  void SetUp() override {
    s.write("inc/loop.glsl", kLoopLib);
    s.write("loop.frag", kLoopFrag);
  }
};

TEST_F(WebGL, GlslangAcceptsWhatWebGL1RejectsAndTheMessageNamesTheIncludedLine) {
  // glslang alone: es100 passes.
  auto plain = sbtest::shadebook("validate --targets es100 loop.frag", s.dir.string());
  EXPECT_EQ(plain.rc, 0) << plain.err;
  // ANGLE: WebGL 1 rejects the loop, at inc/loop.glsl:6, included from loop.frag:3.
  auto web = sbtest::shadebook("validate --targets webgl1 loop.frag", s.dir.string());
  EXPECT_EQ(web.rc, 1) << web.out << web.err;
  EXPECT_NE(web.err.find("inc/loop.glsl:6:"), std::string::npos) << web.err;
  EXPECT_NE(web.err.find("error:"), std::string::npos) << web.err;
  EXPECT_NE(web.err.find("note: included from loop.frag:3"), std::string::npos) << web.err;
  EXPECT_NE(web.err.find("(webgl1)"), std::string::npos) << web.err;
  EXPECT_NE(web.out.find("1 failed"), std::string::npos) << web.out;
  // WebGL 2 (GLSL ES 3.00) has no such limit; a loop like that is fine there.
  s.write("loop3.frag", "#version 300 es\nprecision highp float;\n#include \"inc/loop.glsl\"\nuniform int n;\n"
                        "out vec4 color;\nvoid main() { color = vec4(sb_sumTo(n)); }\n");
  auto web2 = sbtest::shadebook("validate --targets webgl2 loop3.frag", s.dir.string());
  EXPECT_EQ(web2.rc, 0) << web2.err;
  // And the library file checked on its own, a unit of its own: the same line.
  auto lib = sbtest::shadebook("validate --targets webgl1,webgl2 inc/loop.glsl", s.dir.string());
  EXPECT_EQ(lib.rc, 1) << lib.err;
  EXPECT_NE(lib.err.find("inc/loop.glsl:6:"), std::string::npos) << lib.err;
  EXPECT_EQ(lib.err.find("(webgl2)"), std::string::npos) << lib.err;
}

TEST_F(WebGL, EveryReportFormatCarriesTheFinding) {
  auto json = sbtest::shadebook("validate --targets webgl1 --format json loop.frag", s.dir.string());
  EXPECT_EQ(json.rc, 1);
  auto j = nlohmann::json::parse(json.out);
  bool found = false;
  for (const auto& f : j["files"])
    for (const auto& c : f["checks"])
      for (const auto& d : c["diagnostics"])
        if (c["target"] == "webgl1" && d["line"] == 6 && d["file"].get<std::string>().find("inc/loop.glsl") != std::string::npos &&
            !d["included_from"].empty() && d["included_from"][0]["line"] == 3)
          found = true;
  EXPECT_TRUE(found) << json.out;
  auto junit = sbtest::shadebook("validate --targets webgl1 --format junit loop.frag", s.dir.string());
  EXPECT_EQ(junit.rc, 1);
  EXPECT_NE(junit.out.find("name=\"loop.frag [webgl1]\""), std::string::npos) << junit.out;
  EXPECT_NE(junit.out.find("<failure"), std::string::npos) << junit.out;
  EXPECT_NE(junit.out.find("inc/loop.glsl:6:"), std::string::npos) << junit.out;
  auto sarif = sbtest::shadebook("validate --targets webgl1 --format sarif loop.frag", s.dir.string());
  EXPECT_EQ(sarif.rc, 1);
  auto sj = nlohmann::json::parse(sarif.out);
  const auto& results = sj["runs"][0]["results"];
  ASSERT_FALSE(results.empty()) << sarif.out;
  const auto& r = results[0];
  EXPECT_EQ(r["properties"]["target"], "webgl1");
  EXPECT_NE(r["locations"][0]["physicalLocation"]["artifactLocation"]["uri"].get<std::string>().find("inc/loop.glsl"),
            std::string::npos);
  EXPECT_EQ(r["locations"][0]["physicalLocation"]["region"]["startLine"], 6);
  EXPECT_EQ(r["relatedLocations"][0]["physicalLocation"]["region"]["startLine"], 3);
}

TEST_F(WebGL, ReservedWebGLNamesAreWebGLsOwnErrors) {
  // glslang takes webgl_ as an ordinary name; WebGL reserves it (and _webgl_) for itself.
  s.write("named.frag", "#version 300 es\nprecision highp float;\nout vec4 color;\n\nfloat webgl_scale(float x) { return x; }\n"
                        "void main() { color = vec4(webgl_scale(1.0)); }\n");
  EXPECT_EQ(sbtest::shadebook("validate --no-lint --targets es300 named.frag", s.dir.string()).rc, 0);
  auto web = sbtest::shadebook("validate --no-lint --targets webgl2 named.frag", s.dir.string());
  EXPECT_EQ(web.rc, 1) << web.err;
  EXPECT_NE(web.err.find("named.frag:5:"), std::string::npos) << web.err;
}

TEST_F(WebGL, TargetsTheFileDoesNotClaimAndStagesWebGLLacksAreSaid) {
  s.write("gl.frag", "#version 330\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n");
  auto r = sbtest::shadebook("validate --targets webgl2 gl.frag", s.dir.string());
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.err.find("does not claim target webgl2"), std::string::npos) << r.err;
  s.write("k.comp", "#version 300 es\nvoid main() {}\n");
  auto c = sbtest::shadebook("validate --targets webgl2 k.comp", s.dir.string());
  EXPECT_EQ(c.rc, 1);
  EXPECT_NE(c.err.find("WebGL has no comp shaders"), std::string::npos) << c.err;
  EXPECT_EQ(sbtest::shadebook("validate --targets webgl3 gl.frag", s.dir.string()).rc, 2);
}

TEST_F(WebGL, AllIncludesTheWebGLTargets) {
  s.write("ok.frag", "#version 100\nprecision mediump float;\nvoid main() { gl_FragColor = vec4(1.0); }\n");
  auto r = sbtest::shadebook("validate --targets all --format json ok.frag", s.dir.string());
  auto j = nlohmann::json::parse(r.out);
  std::set<std::string> targets;
  for (const auto& c : j["files"][0]["checks"]) targets.insert(c["target"].get<std::string>());
  EXPECT_TRUE(targets.count("webgl1") && targets.count("webgl2")) << r.out;
}

TEST(WebGLLibrary, EveryLibraryFilePassesANGLEForTheWebGLTargetsItsESTargetsImply) {
  shadebook::validate::Options o;
  o.targets = shadebook::validate::TargetMode::list;
  o.web_targets = {shadebook::validate::WebTarget::webgl1, shadebook::validate::WebTarget::webgl2};
  o.werror = true;
  std::vector<shadebook::pp::Diagnostic> problems;
  auto files = shadebook::validate::collect({SHADEBOOK_SOURCE_DIR "/glsl"}, problems);
  ASSERT_TRUE(problems.empty());
  auto rep = shadebook::validate::run(files, o);
  int checks = 0;
  for (const auto& f : rep.files)
    for (const auto& c : f.checks) {
      checks += c.claimed;
      for (const auto& d : c.diagnostics) ADD_FAILURE() << c.target << ": " << shadebook::pp::format(d);
    }
  EXPECT_EQ(checks, 2 * static_cast<int>(files.size()));  // every file claims es100 and es300
  EXPECT_TRUE(rep.passed()) << shadebook::validate::format_text(rep);
}

}  // namespace
