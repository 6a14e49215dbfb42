// tests/harness/oracle_test.cpp: inputs, budgets and the comparison, on the CPU alone.
#include "shadebook/harness/oracle.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "shadebook/harness/registry.hpp"
#include "shadebook/harness/report.hpp"

namespace shadebook::harness {
namespace {

Function parse_one(const char* text) {
  LibraryFile f = parse_library_file(text, "t.glsl");
  EXPECT_TRUE(f.errors.empty());
  return f.functions.at(0);
}

const char* const kAtt = "/* targets: gl330\n * domain: sb_att: d [0, 1000]; kc [0, 10]\n * edges: sb_att: d = kc\n"
                         " * ops: sb_att: add 2, div 1 */\nfloat sb_att(float d, float kc) { return 1.0 / (1.0 + kc + d); }\n";

TEST(Inputs, AreReproducibleFromTheSeedAndCoverSpecialsEdgesAndTheDomain) {
  Function f = parse_one(kAtt);
  Layout l = layout_of(f.sig, {});
  Inputs a = make_inputs(f, l, 1000, 42), b = make_inputs(f, l, 1000, 42), c = make_inputs(f, l, 1000, 43);
  EXPECT_EQ(a.values, b.values);
  EXPECT_NE(a.values, c.values);
  bool zero = false, min_normal = false, top = false, edge = false, off = false;
  for (std::size_t s = 0; s < a.count; ++s) {
    float d = a.values[2 * s], kc = a.values[2 * s + 1];
    zero |= d == 0.f && kc == 0.f;
    min_normal |= d == FLT_MIN;
    top |= d == 1000.f;
    edge |= a.origin[s] == Origin::edge && d == std::nextafter(kc, 2000.f);
    off |= !a.in_domain[s] && d == -1.f;  // a special value outside d's domain is kept, marked
    if (a.in_domain[s]) {
      ASSERT_GE(d, 0.f);
      ASSERT_LE(d, 1000.f);
    }
  }
  EXPECT_TRUE(zero && min_normal && top && edge && off);
  // Log-spread: some random d below 1e-3 of the range.
  std::size_t small = 0;
  for (std::size_t s = 0; s < a.count; ++s) small += a.origin[s] == Origin::random && a.values[2 * s] < 1.f;
  EXPECT_GT(small, 200u);
}

TEST(Budget, GrowsWithPowsExponentAndIsExactForDiscreteOutputs) {
  Function f = parse_one(
      "/* targets: gl330\n * domain: sb_p: x [0.5, 1]; s [1, 128]\n * ops: sb_p: pow(s) 1 */\n"
      "float sb_p(float x, float s) { return pow(x, s); }\n");
  Layout l = layout_of(f.sig, {});
  Inputs in;
  in.count = 2;
  in.values = {0.9f, 2.f, 0.9f, 128.f};
  in.origin = {Origin::random, Origin::random};
  in.in_domain = {true, true};
  Reference ref = [](const double* x, double* o) { o[0] = std::pow(x[0], x[1]); };
  Expected e = expect(f, l, in, ref);
  const double ulp2 = std::ldexp(1.0, -24 + std::ilogb(e.ref[0]) + 1);
  const double ulp128 = std::ldexp(1.0, -24 + std::ilogb(e.ref[1]) + 1);
  EXPECT_GT(e.budget[1] / ulp128, 10 * e.budget[0] / ulp2);  // in ULPs, a far wider budget at s = 128
}

TEST(Budget, WgslsAcosInheritsAtan2sErrorThroughSqrtAndNothingElseChanges) {
  Function f = parse_one(
      "/* targets: gl330\n * domain: sb_a: x [-1, 1]\n * ops: sb_a: acos 1 */\nfloat sb_a(float x) { return acos(x); }\n");
  Function g = parse_one(
      "/* targets: gl330\n * domain: sb_g: x [-1, 1]\n * ops: sb_g: atan 1, sin 1, div 1 */\nfloat sb_g(float x) { return x; }\n");
  EXPECT_TRUE(rules_differ(f.contract, "wgsl"));
  EXPECT_FALSE(rules_differ(f.contract, "glsl"));
  EXPECT_FALSE(rules_differ(f.contract, "hlsl"));
  EXPECT_FALSE(rules_differ(g.contract, "wgsl"));  // atan, sin/cos, division: WGSL's bounds are GLSL's
  Layout l = layout_of(f.sig, {});
  Inputs in;
  in.count = 1;
  in.values = {0.5f};
  in.origin = {Origin::random};
  in.in_domain = {true};
  Reference ref = [](const double* x, double* o) { o[0] = std::acos(x[0]); };
  const Expected glsl = expect(f, l, in, ref), wgsl = expect(f, l, in, ref, nullptr, "wgsl");
  EXPECT_NEAR(wgsl.budget[0] - glsl.budget[0], 0x1p-12, 1e-12);
  Layout lg = layout_of(g.sig, {});
  Reference id = [](const double* x, double* o) { o[0] = x[0]; };
  in.values = {0.5f};
  EXPECT_EQ(expect(g, lg, in, id).budget, expect(g, lg, in, id, nullptr, "wgsl").budget);
}

TEST(Compare, ReportsTheWorstInputExactlyAndFailsOverBudget) {
  Function f = parse_one(kAtt);
  Layout l = layout_of(f.sig, {});
  Inputs in = make_inputs(f, l, 100, 1);
  Reference ref = [](const double* x, double* o) { o[0] = 1.0 / (1.0 + x[1] + x[0]); };
  Expected e = expect(f, l, in, ref);
  std::vector<float> gpu(in.count);
  for (std::size_t s = 0; s < in.count; ++s) gpu[s] = static_cast<float>(e.ref[s]);
  Result good;
  compare(l, in, e, gpu, good);
  EXPECT_TRUE(good.pass()) << describe(good);
  EXPECT_LE(good.max_ulp, 0.5);

  std::size_t bad_sample = in.count - 1;
  gpu[bad_sample] *= 1.001f;
  Result bad;
  compare(l, in, e, gpu, bad);
  EXPECT_EQ(bad.status, Status::fail);
  EXPECT_EQ(bad.failures, 1u);
  EXPECT_EQ(bad.worst_ratio.sample, bad_sample);
  char d[64];
  std::snprintf(d, sizeof d, "d = %a", static_cast<double>(in.values[2 * bad_sample]));
  EXPECT_NE(bad.worst_ratio.input.find(d), std::string::npos) << bad.worst_ratio.input;
  EXPECT_GT(bad.budget_ratio, 1.0);
}

TEST(Compare, OffDomainSamplesOnlyNeedFiniteResultsAndAreCountedApart) {
  Function f = parse_one(kAtt);
  Layout l = layout_of(f.sig, {});
  Inputs in = make_inputs(f, l, 10, 1);
  Reference ref = [](const double* x, double* o) { o[0] = 1.0 / (1.0 + x[1] + x[0]); };
  Expected e = expect(f, l, in, ref);
  std::vector<float> gpu(in.count);
  for (std::size_t s = 0; s < in.count; ++s) gpu[s] = in.in_domain[s] ? static_cast<float>(e.ref[s]) : 12345.f;
  Result r;
  compare(l, in, e, gpu, r);
  EXPECT_TRUE(r.pass()) << describe(r);
  EXPECT_GT(r.off_domain, 0u);
  for (std::size_t s = 0; s < in.count; ++s)
    if (!in.in_domain[s]) gpu[s] = NAN;
  compare(l, in, e, gpu, r);
  EXPECT_EQ(r.status, Status::fail);
  EXPECT_EQ(r.off_domain_nonfinite, r.off_domain);
  EXPECT_NE(describe(r).find("not finite"), std::string::npos);
}

TEST(Compare, ADenormalInputMayBeFlushed) {
  Function f = parse_one("/* targets: gl330\n * domain: sb_f: x [-1, 1]\n * ops: sb_f: floor 1 */\nfloat sb_f(float x) { return floor(x); }\n");
  Layout l = layout_of(f.sig, {});
  Inputs in;
  in.count = 1;
  in.values = {-0x1p-149f};
  in.origin = {Origin::edge};
  in.in_domain = {true};
  Expected e = expect(f, l, in, [](const double* x, double* o) { o[0] = std::floor(x[0]); });
  Result r;
  compare(l, in, e, {0.f}, r);  // llvmpipe: floor(-0) = -0, not -1
  EXPECT_TRUE(r.pass()) << describe(r);
  compare(l, in, e, {-1.f}, r);  // softpipe keeps the denormal
  EXPECT_TRUE(r.pass()) << describe(r);
  compare(l, in, e, {1.f}, r);
  EXPECT_FALSE(r.pass());
}

TEST(Budget, TheFloatReferenceSeesAValueCancellingItself) {
  // (a + b) - a: exact in double, one rounding of a + b in float. Perturbing the inputs cannot see
  // it (a cancels exactly), the float instantiation of the reference does.
  Function f = parse_one("/* targets: gl330\n * domain: sb_c: a [1, 1e4]; b [1e-3, 1]\n * ops: sb_c: add 2 */\n"
                         "float sb_c(float a, float b) { return (a + b) - a; }\n");
  Layout l = layout_of(f.sig, {});
  Inputs in;
  in.count = 1;
  in.values = {1e4f, 1e-3f};
  in.origin = {Origin::random};
  in.in_domain = {true};
  Reference d = [](const double* x, double* o) { o[0] = (x[0] + x[1]) - x[0]; };
  Reference fl = [](const double* x, double* o) {
    float a = static_cast<float>(x[0]), b = static_cast<float>(x[1]);
    volatile float s = a + b;  // one float rounding, as the GPU does
    o[0] = s - a;
  };
  const float gpu = (1e4f + 1e-3f) - 1e4f;
  Result without, with;
  compare(l, in, expect(f, l, in, d), {gpu}, without);
  compare(l, in, expect(f, l, in, d, &fl), {gpu}, with);
  EXPECT_EQ(without.status, Status::fail) << describe(without);
  EXPECT_TRUE(with.pass()) << describe(with);
}

struct Pair {
  glm::dvec3 a;
  double b;
};

}  // namespace
}  // namespace shadebook::harness

SHADEBOOK_GLSL_STRUCT(shadebook::harness::Pair, "sb_Pair")

namespace shadebook::harness {
namespace {

glm::dvec3 scaled(const Pair& p, const glm::dmat3& m, double& sum) {
  sum = p.b + m[2][0];
  return m * p.a * p.b;
}

TEST(Registry, AdaptsGlmTypesStructsAndOutParameters) {
  Registry reg;
  reg.bind("sb_scaled", &scaled);
  const Registry::Entry* e = reg.find("sb_scaled(sb_Pair,mat3,float)");
  ASSERT_NE(e, nullptr);
  Signature sig;
  sig.params = {{{}, "p", Dir::in}, {{}, "m", Dir::in}, {{}, "sum", Dir::out}};
  Reference ref = e->make(sig);
  // p = ((1, 2, 3), 2), m = identity with m[2][0] = 5: column-major, so in[4 + 6] is m[2][0].
  double in[4 + 9] = {1, 2, 3, 2, 1, 0, 0, 0, 1, 0, 5, 0, 1};
  double out[4] = {};
  ref(in, out);
  EXPECT_EQ(out[0], (1 + 5 * 3) * 2);
  EXPECT_EQ(out[1], 4);
  EXPECT_EQ(out[2], 6);
  EXPECT_EQ(out[3], 7);  // the out parameter follows the return value
  EXPECT_EQ(reg.find("sb_scaled(vec3,mat3,float)"), nullptr);
}

}  // namespace
}  // namespace shadebook::harness

namespace shadebook::harness {
namespace {

TEST(KnownDeviations, ATargetNamesEveryStageAndTargetSlashStageOne) {
  std::vector<std::string> errors;
  auto list = parse_known_failures(
      "# comment\negl/llvmpipe es100/frag sb_f(float)  # fp16\n*/softpipe gl330 sb_g(*)  # any stage\nbroken line\n",
      &errors);
  ASSERT_EQ(list.size(), 2u);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("line 4"), std::string::npos) << errors[0];
  Result r;
  r.backend = "egl";
  r.driver = "llvmpipe";
  r.target = "es100";
  r.key = "sb_f(float)";
  r.stage = "frag";
  EXPECT_EQ(known_reason(list, r), "fp16");
  r.stage = "vert";
  EXPECT_EQ(known_reason(list, r), "");  // listed for the fragment stage only
  r.driver = "softpipe";
  r.target = "gl330";
  r.key = "sb_g(vec3)";
  for (const char* stage : {"frag", "vert", "comp"}) {
    r.stage = stage;
    EXPECT_EQ(known_reason(list, r), "any stage") << stage;
  }
}

}  // namespace
}  // namespace shadebook::harness
