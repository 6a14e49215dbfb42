// shadebook::validate as a library: targets, stages, mapped diagnostics, lint.
#include "shadebook/validate/validate.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support.hpp"

namespace sv = shadebook::validate;
namespace pp = shadebook::pp;
using ::testing::HasSubstr;

namespace {

sv::Report validate(const std::vector<std::string>& files, sv::Options o = {}) {
  o.jobs = o.jobs ? o.jobs : 2;
  return sv::run(files, o);
}

const sv::Check* check(const sv::FileReport& f, const std::string& target) {
  for (const auto& c : f.checks)
    if (c.target == target) return &c;
  return nullptr;
}

std::string all_text(const sv::Report& r) { return sv::format_text(r); }

TEST(Validate, CleanLibraryFilePassesEveryTargetItClaims) {
  sbtest::Scratch s("clean");
  auto f = s.write("clean.glsl", sbtest::kCleanLib);
  auto r = validate({f});
  ASSERT_EQ(r.files.size(), 1u);
  EXPECT_EQ(r.files[0].stage, sv::Stage::lib);
  ASSERT_EQ(r.files[0].checks.size(), 7u);
  for (const auto& c : r.files[0].checks) EXPECT_TRUE(c.passed) << c.target << "\n" << all_text(r);
  EXPECT_TRUE(r.passed());
  EXPECT_EQ(r.warnings, 0) << all_text(r);
}

TEST(Validate, AutoTakesTheHeaderTargets) {
  sbtest::Scratch s("claims");
  auto f = s.write("x.glsl", "/* x.glsl\n * targets:  gl330 es300 */\nfloat sb_x(float v) { return v; }\n");
  auto r = validate({f});
  ASSERT_EQ(r.files[0].checks.size(), 2u);
  EXPECT_EQ(r.files[0].checks[0].target, "gl330");
  EXPECT_EQ(r.files[0].checks[1].target, "es300");
}

TEST(Validate, FullShaderUsesItsOwnVersion) {
  sbtest::Scratch s("full");
  auto f = s.write("a.frag", "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n");
  auto r = validate({f});
  ASSERT_EQ(r.files[0].checks.size(), 1u);
  EXPECT_EQ(r.files[0].checks[0].target, "gl330");
  EXPECT_TRUE(r.passed()) << all_text(r);
  // A version that is not one of the seven targets is still checked, as itself.
  auto g = s.write("b.comp", "#version 430\nlayout(local_size_x = 1) in;\nvoid main() {}\n");
  r = validate({g});
  ASSERT_EQ(r.files[0].checks.size(), 1u);
  EXPECT_EQ(r.files[0].checks[0].target, "gl430");
  EXPECT_TRUE(r.passed()) << all_text(r);
}

TEST(Validate, ErrorThreeIncludesDeepNamesThatFileAndLineWithTheChain) {
  sbtest::Scratch s("deep");
  s.write("inc/a.glsl", "#ifndef A_G\n#define A_G\n#include \"b.glsl\"\nfloat fa(float x) { return fb(x); }\n#endif\n");
  s.write("inc/b.glsl", "#ifndef B_G\n#define B_G\n\n#include \"c.glsl\"\nfloat fb(float x) { return fc(x); }\n#endif\n");
  s.write("inc/c.glsl", "#ifndef C_G\n#define C_G\nfloat fc(float x) {\n    return x + missing_name;\n}\n#endif\n");
  auto f = s.write("main.frag", "#version 330 core\n\n#include \"inc/a.glsl\"\nout vec4 o;\nvoid main() { o = vec4(fa(1.0)); }\n");
  auto r = validate({f});
  ASSERT_FALSE(r.passed());
  const auto& ds = r.files[0].checks[0].diagnostics;
  ASSERT_FALSE(ds.empty());
  const pp::Diagnostic& d = ds[0];
  EXPECT_THAT(d.file, HasSubstr("inc/c.glsl"));
  EXPECT_EQ(d.line, 4);
  EXPECT_EQ(d.column, 16);
  EXPECT_THAT(d.message, HasSubstr("missing_name"));
  ASSERT_EQ(d.chain.size(), 3u);
  EXPECT_THAT(d.chain[0].file, HasSubstr("inc/b.glsl"));
  EXPECT_EQ(d.chain[0].line, 4);
  EXPECT_THAT(d.chain[1].file, HasSubstr("inc/a.glsl"));
  EXPECT_EQ(d.chain[1].line, 3);
  EXPECT_THAT(d.chain[2].file, HasSubstr("main.frag"));
  EXPECT_EQ(d.chain[2].line, 3);
  EXPECT_EQ(ds.size(), 1u) << "no cascade noise: " << all_text(r);
}

TEST(Validate, LibraryErrorIsMappedForEveryTarget) {
  sbtest::Scratch s("libmap");
  auto f = s.write("l.glsl", "/* l.glsl\n * targets:  gl110 es100 vk450 */\nfloat sb_l(float x) {\n  return x + nope;\n}\n");
  auto r = validate({f});
  for (const auto& c : r.files[0].checks) {
    ASSERT_FALSE(c.passed) << c.target;
    ASSERT_FALSE(c.diagnostics.empty());
    EXPECT_EQ(c.diagnostics[0].line, 4) << c.target;
    EXPECT_EQ(c.diagnostics[0].column, 14) << c.target;
    EXPECT_TRUE(c.diagnostics[0].chain.empty()) << "the generated translation unit is not part of the chain";
  }
}

TEST(Validate, EsTargetsUseTheEsProfile) {
  sbtest::Scratch s("es");
  // texture2D exists in GLSL 1.10 and ESSL 1.00 but not in ESSL 3.00.
  auto f = s.write("t.glsl", "/* t.glsl\n * targets:  gl110 es100 es300 */\nvec4 sb_t(sampler2D s, vec2 uv) { return texture2D(s, uv); }\n");
  auto r = validate({f});
  EXPECT_TRUE(check(r.files[0], "gl110")->passed) << all_text(r);
  EXPECT_TRUE(check(r.files[0], "es100")->passed) << all_text(r);
  EXPECT_FALSE(check(r.files[0], "es300")->passed);
}

TEST(Validate, Vk450GoesThroughVulkanRulesAndSpirv) {
  sbtest::Scratch s("vk");
  // A plain uniform is fine for OpenGL, not for Vulkan.
  auto f = s.write("u.frag", "#version 450\nuniform float k;\nlayout(location = 0) out vec4 o;\nvoid main() { o = vec4(k); }\n");
  sv::Options o;
  o.targets = sv::TargetMode::list;
  o.target_list = {pp::Target::vk450};
  o.stage = sv::Stage::frag;
  auto r = validate({f}, o);
  // the file says 450 (gl450); vk450 is not what it claims
  EXPECT_FALSE(r.passed());
  auto g = s.write("u.glsl", "/* u.glsl\n * targets:  gl450 vk450 */\nuniform float sb_k;\nfloat sb_u() { return sb_k; }\n");
  r = validate({g});
  EXPECT_TRUE(check(r.files[0], "gl450")->passed) << all_text(r);
  EXPECT_FALSE(check(r.files[0], "vk450")->passed);
  EXPECT_THAT(all_text(r), HasSubstr("u.glsl:3"));
}

TEST(Validate, UnclaimedTargetAskedExplicitlyIsAnError) {
  sbtest::Scratch s("unclaimed");
  auto f = s.write("x.glsl", "/* x.glsl\n * targets:  gl330 */\nfloat sb_x(float v) { return v; }\n");
  sv::Options o;
  o.targets = sv::TargetMode::list;
  o.target_list = {pp::Target::gl110};
  auto r = validate({f}, o);
  EXPECT_FALSE(r.passed());
  EXPECT_THAT(all_text(r), HasSubstr("does not claim target gl110 (its header claims: gl330)"));
}

TEST(Validate, MatrixMarksUnclaimedTargets) {
  sbtest::Scratch s("matrix");
  auto f = s.write("glsl/x.glsl", "/* x.glsl\n * targets:  gl330 es300 */\nfloat sb_x(float v) { return v; }\n");
  auto g = s.write("glsl/y.glsl", "/* y.glsl\n * targets:  gl110 */\nfloat sb_y(float v) { return undefined; }\n");
  sv::Options o;
  o.matrix = true;
  auto r = validate({f, g}, o);
  std::string m = sv::format_matrix(r, s.path("glsl/"));
  EXPECT_THAT(m, HasSubstr("| file | gl110 | gl120 | gl330 | gl450 | es100 | es300 | vk450 |"));
  EXPECT_THAT(m, HasSubstr("| `x.glsl` | not claimed | not claimed | pass | not claimed | not claimed | pass | not claimed |"));
  EXPECT_THAT(m, HasSubstr("| `y.glsl` | **fail** | not claimed |"));
  EXPECT_FALSE(r.passed());
}

TEST(Validate, DeterministicWhateverTheThreads) {
  sbtest::Scratch s("det");
  std::vector<std::string> files;
  for (int i = 0; i < 12; ++i)
    files.push_back(s.write("f" + std::to_string(i) + ".glsl",
                            i % 3 == 0 ? "float sb_f(float x) { return x + bad" + std::to_string(i) + "; }\n"
                                       : std::string(sbtest::kCleanLib)));
  auto strip = [](sv::Report r) {
    for (auto& f : r.files)
      for (auto& c : f.checks) c.seconds = 0;
    return sv::format_json(r);
  };
  sv::Options o1, o4;
  o1.jobs = 1;
  o4.jobs = 4;
  EXPECT_EQ(strip(sv::run(files, o1)), strip(sv::run(files, o4)));
}

// --- lint ---------------------------------------------------------------------------------------

std::vector<std::string> lint_messages(std::string_view text, bool library) {
  std::vector<std::string> out;
  for (const auto& d : sv::lint(text, "f.glsl", library))
    out.push_back(std::to_string(d.line) + ":" + std::to_string(d.column) + " " + d.message);
  return out;
}

TEST(Lint, KeywordsOfAnyVersionAsNames) {
  auto m = lint_messages("float f(float sample) { float filter = 1.0; return sample * filter; }\nvec3 input;\n", false);
  ASSERT_EQ(m.size(), 3u);
  EXPECT_THAT(m[0], HasSubstr("1:15 'sample' is a keyword or reserved word in GLSL 4.00 and later"));
  EXPECT_THAT(m[1], HasSubstr("1:31 'filter'"));
  EXPECT_THAT(m[2], HasSubstr("2:6 'input'"));
}

TEST(Lint, KeywordsUsedAsKeywordsAreFine) {
  EXPECT_TRUE(lint_messages("#version 450\nsample in vec4 v;\nlayout(std430) buffer B { float x[]; };\n"
                            "flat out int n;\nshared float s[4];\nprecise float p;\nvoid main() { return; }\n",
                            false)
                  .empty());
}

TEST(Lint, ReservedPrefixesAndDoubleUnderscore) {
  auto m = lint_messages("#define MY__MACRO 1\nfloat gl_thing;\nfloat GL_other(float a__b) { return a__b; }\n", false);
  ASSERT_EQ(m.size(), 4u);
  EXPECT_THAT(m[0], HasSubstr("'MY__MACRO' contains '__'"));
  EXPECT_THAT(m[1], HasSubstr("2:7 'gl_thing' starts with 'gl_'"));
  EXPECT_THAT(m[2], HasSubstr("'GL_other' starts with 'GL_'"));
  EXPECT_THAT(m[3], HasSubstr("'a__b' contains '__'"));
}

TEST(Lint, LibraryPublicNamesNeedThePrefix) {
  const char* src =
      "/* f.glsl: t.\n * ops: sb_ok: */\n"
      "#define SB_OK 1\n#define PI 3.14159\nstruct Light { float k; };\nstruct sb_Light { float k; };\n"
      "float saturate(float x) { float local = x; return clamp(local, 0.0, 1.0); }\nfloat sb_ok(float y) { return y; }\n";
  auto m = lint_messages(src, true);
  ASSERT_EQ(m.size(), 3u) << ::testing::PrintToString(m);
  EXPECT_THAT(m[0], HasSubstr("public macro 'PI' lacks the SB_ prefix"));
  EXPECT_THAT(m[1], HasSubstr("5:8 public name 'Light' lacks the sb_ prefix"));
  EXPECT_THAT(m[2], HasSubstr("7:7 public name 'saturate'"));
  EXPECT_TRUE(lint_messages(src, false).empty());
}

// A library file's header contract, read by the library model that check and docs use.
TEST(Lint, LibraryContractErrorsAreErrors) {
  const char* src = "/* f.glsl: t.\n * domian: sb_ok: y [0, 1]\n * ops: sb_ok: fma 1 */\nfloat sb_ok(float y) { return y; }\n";
  const auto d = sv::lint(src, "f.glsl", true);
  ASSERT_EQ(d.size(), 2u) << ::testing::PrintToString(lint_messages(src, true));
  EXPECT_EQ(d[0].severity, pp::Severity::error);
  EXPECT_EQ(d[0].line, 2);
  EXPECT_THAT(d[0].message, HasSubstr("unknown header key 'domian'; did you mean 'domain'?"));
  EXPECT_EQ(d[1].line, 3);
  EXPECT_THAT(d[1].message, HasSubstr("op 'fma' is not in the budget model"));
  EXPECT_TRUE(sv::lint(src, "f.glsl", false).empty());  // not a library file: no contract
}

TEST(Lint, CommentsAreNotCode) {
  EXPECT_TRUE(lint_messages("// float sample;\n/* vec3 input; */\nfloat sb_x;\n", true).empty());
}

TEST(Lint, WerrorMakesLintFail) {
  sbtest::Scratch s("werror");
  auto f = s.write("w.glsl", "float f(float sample) { return sample; }\n");
  sv::Options o;
  o.targets = sv::TargetMode::list;
  o.target_list = {pp::Target::gl110};
  auto r = validate({f}, o);
  EXPECT_TRUE(r.passed());
  EXPECT_EQ(r.warnings, 1);
  o.werror = true;
  r = validate({f}, o);
  EXPECT_FALSE(r.passed());
  EXPECT_EQ(r.errors, 1);
}

TEST(Lint, NotSelfContainedLibraryFile) {
  sbtest::Scratch s("selfcontained");
  s.write("glsl/shadebook/base.glsl", "/* base\n * targets:  gl330 */\n#ifndef SB_BASE\n#define SB_BASE\nfloat sb_base(float x) { return x; }\n#endif\n");
  // uses.glsl calls sb_base without including base.glsl; bundle.glsl includes base first.
  s.write("glsl/shadebook/uses.glsl", "/* uses\n * targets:  gl330 */\n#ifndef SB_USES\n#define SB_USES\nfloat sb_uses(float x) { return sb_base(x); }\n#endif\n");
  s.write("glsl/shadebook/bundle.glsl", "/* bundle\n * targets:  gl330 */\n#include \"base.glsl\"\n#include \"uses.glsl\"\n");
  std::vector<pp::Diagnostic> errs;
  auto files = sv::collect({s.path("glsl")}, errs);
  ASSERT_EQ(files.size(), 3u);
  auto r = validate(files);
  EXPECT_THAT(all_text(r), HasSubstr("uses.glsl: warning: not self-contained: fails on its own for gl330 but compiles when"));
  EXPECT_THAT(all_text(r), HasSubstr("bundle.glsl includes it first"));
}

TEST(Claims, HeaderLine) {
  auto c = sv::claimed_targets("/* a.glsl: x\n * use: y\n * targets:  gl110 gl120 es100 */\n");
  ASSERT_TRUE(c);
  EXPECT_EQ(*c, (std::vector<pp::Target>{pp::Target::gl110, pp::Target::gl120, pp::Target::es100}));
  EXPECT_FALSE(sv::claimed_targets("float x; // targets: gl110\n"));
}

TEST(Synthetic, ShapedLikeALibraryAndDeterministic) {
  auto t = sv::synthetic_tree(650, 8, 7);
  ASSERT_EQ(t.files.size(), 650u);
  std::size_t bytes = 0;
  for (const auto& [p, d] : t.files) {
    bytes += d.size();
    EXPECT_THAT(d, HasSubstr("#ifndef SB_SYNTH_"));
  }
  EXPECT_GT(bytes / t.files.size(), 1800u);
  EXPECT_LT(bytes / t.files.size(), 2600u);
  EXPECT_EQ(sv::synthetic_tree(650, 8, 7).files, t.files);
  EXPECT_NE(sv::synthetic_tree(650, 8, 8).files, t.files);
}

TEST(Synthetic, SampleCompilesForEveryTarget) {
  sbtest::Scratch s("synth");
  auto t = sv::synthetic_tree(650, 8, 1);
  ASSERT_EQ(sv::write_tree(t, s.dir.string()), "");
  std::vector<std::string> files;
  for (std::size_t i = 0; i < t.files.size(); i += 97) files.push_back(s.path(t.files[i].first));
  sv::Options o;
  o.include_dirs = {s.dir.string()};
  auto r = validate(files, o);
  EXPECT_TRUE(r.passed()) << all_text(r);
}

}  // namespace
