// Reuse of included bodies (Options::reuse_included_bodies) against the plain path (full
// closures): per file and target the same verdict and the same diagnostics (file, line, message),
// over the library, a synthetic tree and seeded broken variants. The reduced units must really be
// reduced, so each case also checks that bodies were reused (a count, not a clock: how much faster
// that makes validate is a figure of `shadebook bench validate`, its --full-closures line, never
// an assertion of a test).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "shadebook/validate/validate.hpp"
#include "support.hpp"

namespace sv = shadebook::validate;
namespace pp = shadebook::pp;

namespace {

struct Verdict {
  bool passed = false;
  bool compiled = false;
  std::set<std::string> diagnostics;  // "severity file:line: message"
  bool operator==(const Verdict& o) const {
    return passed == o.passed && compiled == o.compiled && diagnostics == o.diagnostics;
  }
};

std::map<std::string, Verdict> verdicts(const sv::Report& r) {
  std::map<std::string, Verdict> out;
  for (const auto& f : r.files)
    for (const auto& c : f.checks) {
      Verdict v;
      v.passed = c.passed;
      v.compiled = c.compiled;
      for (const auto& d : c.diagnostics)
        v.diagnostics.insert(std::to_string(static_cast<int>(d.severity)) + " " + d.file + ":" + std::to_string(d.line) +
                             ": " + d.message);
      out[f.path + " " + c.target] = v;
    }
  return out;
}

std::string show(const Verdict& v) {
  std::string s = std::string(v.passed ? "pass" : "FAIL") + (v.compiled ? "" : " (not compiled)");
  for (const auto& d : v.diagnostics) s += "\n    " + d;
  return s;
}

struct Compared {
  int checks = 0, failed = 0, reused = 0;
  int reused_plain = 0;  // the plain path reuses nothing: full closures
};

// Runs both paths and expects equal verdicts; returns how many checks and failures it saw.
Compared compare(const std::vector<std::string>& files, sv::Options o) {
  o.jobs = 2;
  o.lint = false;
  Compared c;
  o.reuse_included_bodies = true;
  auto fast_report = sv::run(files, o);
  for (const auto& f : fast_report.files)
    for (const auto& ch : f.checks) c.reused += ch.reused_bodies;
  auto fast = verdicts(fast_report);
  o.reuse_included_bodies = false;
  auto plain_report = sv::run(files, o);
  for (const auto& f : plain_report.files)
    for (const auto& ch : f.checks) c.reused_plain += ch.reused_bodies;
  auto plain = verdicts(plain_report);
  EXPECT_EQ(fast.size(), plain.size());
  for (const auto& [key, v] : plain) {
    ++c.checks;
    c.failed += !v.passed;
    auto it = fast.find(key);
    if (it == fast.end()) {
      ADD_FAILURE() << key << ": missing from the fast path";
      continue;
    }
    EXPECT_TRUE(it->second == v) << key << "\n  full closures: " << show(v) << "\n  reused bodies: " << show(it->second);
  }
  return c;
}

sv::Options all_targets() {
  sv::Options o;
  o.targets = sv::TargetMode::all;
  return o;
}

TEST(Reuse, LibrarySameVerdictsEveryTarget) {
  std::vector<pp::Diagnostic> errs;
  auto files = sv::collect({pp::library_glsl_dir() + "/shadebook"}, errs);
  ASSERT_GT(files.size(), 20u);
  auto c = compare(files, all_targets());
  EXPECT_EQ(c.checks, static_cast<int>(files.size()) * 9);  // the seven targets, webgl1 and webgl2
  EXPECT_GT(c.reused, 100) << "bodies of included files are reused";
  sv::Options o = all_targets();
  o.spirv_all_functions = true;  // vk450 keeps whole bodies then; the GL targets still reuse
  compare(files, o);
}

std::vector<std::string> tree_files(const sbtest::Scratch& s, const sv::SyntheticTree& t) {
  std::vector<std::string> files;
  for (const auto& f : t.files) files.push_back(s.path(f.first));
  return files;
}

sv::Options tree_options(const sbtest::Scratch& s) {
  sv::Options o;
  o.targets = sv::TargetMode::list;
  o.target_list = {pp::Target::gl110, pp::Target::gl330, pp::Target::es300, pp::Target::vk450};
  o.include_dirs = {s.dir.string()};
  return o;
}

TEST(Reuse, SyntheticTreeSameVerdictsAndReducedUnits) {
  sbtest::Scratch s("reuse-synth");
  auto t = sv::synthetic_tree(160, 6, 3);
  ASSERT_EQ(sv::write_tree(t, s.dir.string()), "");
  auto c = compare(tree_files(s, t), tree_options(s));
  EXPECT_EQ(c.failed, 0);
  EXPECT_GT(c.reused, 1000);
  EXPECT_EQ(c.reused_plain, 0) << "--full-closures must compile every included body";
}

// Replace the first occurrence of `from` in the file `rel` of the tree.
void plant(sv::SyntheticTree& t, std::size_t index, const std::string& from, const std::string& to) {
  auto& data = t.files[index].second;
  auto at = data.find(from);
  ASSERT_NE(at, std::string::npos) << t.files[index].first << " has no '" << from << "'";
  data.replace(at, from.size(), to);
}

// Files of the tree by layer (synthetic/lN/...).
std::vector<std::size_t> layer(const sv::SyntheticTree& t, int l) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < t.files.size(); ++i)
    if (t.files[i].first.find("/l" + std::to_string(l) + "/") != std::string::npos) out.push_back(i);
  return out;
}

std::string id_of(const sv::SyntheticTree& t, std::size_t i) {
  const auto& p = t.files[i].first;
  auto f = p.rfind("/f");
  return p.substr(f + 2, p.size() - f - 2 - 5);
}

TEST(Reuse, SeededBreaksInASyntheticTree) {
  sbtest::Scratch s("reuse-broken");
  auto t = sv::synthetic_tree(160, 6, 3);
  // A type error in a function body of a deep include (every file above it fails too).
  auto deep = layer(t, 4);
  ASSERT_GE(deep.size(), 3u);
  plant(t, deep[0], "float acc = x * 0.5;", "float acc = vec2(x, x);");
  // A type error at top level of another deep include.
  plant(t, deep[2], "\n// A weighted blend", "\nconst float sb_bad" + id_of(t, deep[2]) + " = vec3(1.0);\n// A weighted blend");
  // A missing include: a mid-level file loses its first #include, so it is not self-contained
  // (it calls what it no longer includes) while files that include the other first still pass.
  auto mid = layer(t, 2);
  ASSERT_GE(mid.size(), 6u);
  {
    auto& d = t.files[mid[3]].second;
    auto a = d.find("#include \"");
    ASSERT_NE(a, std::string::npos);
    d.erase(a, d.find('\n', a) + 1 - a);
  }
  ASSERT_EQ(sv::write_tree(t, s.dir.string()), "");
  auto c = compare(tree_files(s, t), tree_options(s));
  EXPECT_GT(c.failed, 4);
  EXPECT_GT(c.reused, 100);
}

// Hand-made cases where an included body means something else in the including file's context.
TEST(Reuse, ContextThatChangesAnIncludedBody) {
  sbtest::Scratch s("reuse-context");
  const std::string head = "/* x\n * targets:  gl110 gl330 es100 es300 vk450 */\n";
  s.write("lib/base.glsl", head + "#ifndef SB_BASE\n#define SB_BASE\n#define SB_K 2.0\nfloat sb_base(float x) {\n  float t = x * SB_K;\n  return t;\n}\n#endif\n");
  // relies on SB_K from base.glsl without including it: fails alone, passes inside bundle.glsl
  s.write("lib/uses_macro.glsl", head + "#ifndef SB_USES\n#define SB_USES\nfloat sb_uses(float x) {\n  return x * SB_K;\n}\n#endif\n");
  s.write("lib/bundle.glsl", head + "#include \"base.glsl\"\n#include \"uses_macro.glsl\"\nfloat sb_bundle(float x) { return sb_uses(sb_base(x)); }\n");
  // a macro defined before the include turns base.glsl's local 't' into a number: only the full
  // body shows the error
  s.write("lib/macro_before.glsl", head + "#define t 1.0\n#include \"base.glsl\"\nfloat sb_mb(float x) { return sb_base(x); }\n");
  // a struct named like a local of the included body (glslang lets the local shadow it)
  s.write("lib/struct_before.glsl", head + "struct t { float v; };\n#include \"base.glsl\"\nfloat sb_sb(float x) { return sb_base(x); }\n");
  // an overload declared before the include that makes a call in the included body ambiguous or
  // different: a second definition of the same function is an error only the full body shows
  s.write("lib/redefines.glsl", head + "float sb_base(float x) { return x; }\n#include \"base.glsl\"\n");
  // a body inside a conditional the includer switches on
  s.write("lib/optional.glsl", head + "#ifndef SB_OPT\n#define SB_OPT\n#ifdef SB_WITH_EXTRA\nfloat sb_extra(float x) { return x + undefined_thing; }\n#endif\nfloat sb_opt(float x) { return x; }\n#endif\n");
  s.write("lib/switch_on.glsl", head + "#define SB_WITH_EXTRA 1\n#include \"optional.glsl\"\n");
  // SB_K redefined before base.glsl's own definition would be a redefinition warning or error
  s.write("lib/redefine_macro.glsl", head + "#define SB_K vec2(1.0)\n#include \"uses_macro.glsl\"\n#include \"base.glsl\"\n");
  // an error in an included function body, reported through every includer
  s.write("lib/broken.glsl", head + "#ifndef SB_BROKEN\n#define SB_BROKEN\n#include \"base.glsl\"\nfloat sb_broken(float x) {\n  return sb_base(x) + vec2(1.0);\n}\n#endif\n");
  s.write("lib/uses_broken.glsl", head + "#include \"broken.glsl\"\nfloat sb_ub(float x) { return sb_broken(x); }\n");
  s.write("lib/uses_uses_broken.glsl", head + "#include \"uses_broken.glsl\"\n#include \"base.glsl\"\nfloat sb_uub(float x) { return sb_ub(x); }\n");
  // a file included after the body that uses a name it defines: in late_user.glsl's own unit the
  // macro comes too late to matter; in late_first.glsl it comes first and breaks the body
  s.write("lib/late_macro.glsl", head + "#ifndef SB_LATE\n#define SB_LATE\n#define acc 2.0\nfloat sb_late(float x) { return x; }\n#endif\n");
  s.write("lib/late_user.glsl", head + "#ifndef SB_LU\n#define SB_LU\nfloat sb_lu(float x) {\n  float acc = x;\n  return acc;\n}\n#include \"late_macro.glsl\"\n#endif\n");
  s.write("lib/late_first.glsl", head + "#include \"late_macro.glsl\"\n#include \"late_user.glsl\"\nfloat sb_lf(float x) { return sb_lu(x); }\n");
  // a macro two files define: its value at a body depends on the order of inclusion, which the
  // includer changes (order_user.glsl passes alone; order_first.glsl breaks its body)
  s.write("lib/order_a.glsl", head + "#ifndef SB_OA\n#define SB_OA\n#undef SB_V\n#define SB_V 1.0\n#endif\n");
  s.write("lib/order_b.glsl", head + "#ifndef SB_OB\n#define SB_OB\n#undef SB_V\n#define SB_V vec2(1.0)\n#endif\n");
  s.write("lib/order_user.glsl", head + "#ifndef SB_OU\n#define SB_OU\n#include \"order_b.glsl\"\n#include \"order_a.glsl\"\nfloat sb_ou() {\n  return SB_V;\n}\n#endif\n");
  s.write("lib/order_first.glsl", head + "#include \"order_a.glsl\"\n#include \"order_b.glsl\"\n#include \"order_user.glsl\"\n");
  // an included function named only through a macro of the includer: its prototype must stay
  s.write("lib/macro_call.glsl", head + "#include \"base.glsl\"\n#define SB_CALL(x) sb_base(x)\nfloat sb_mc(float x) { return SB_CALL(x); }\n");
  // a macro of the includer that only breaks the signature of an included function nobody calls
  s.write("lib/sig_only.glsl", head + "#ifndef SB_SO\n#define SB_SO\nfloat sb_so(float sb_unusedP) {\n  return 1.0;\n}\n#endif\n");
  s.write("lib/sig_macro.glsl", head + "#define sb_unusedP 2.0\n#include \"sig_only.glsl\"\nfloat sb_sm() { return 1.0; }\n");
  // a clean chain, where reuse happens
  s.write("lib/clean_a.glsl", head + "#ifndef SB_CA\n#define SB_CA\n#include \"base.glsl\"\nstruct sb_Pair { float a; float b; };\nfloat sb_ca(sb_Pair p) {\n  return sb_base(p.a) + p.b;\n}\n#endif\n");
  s.write("lib/clean_b.glsl", head + "#include \"clean_a.glsl\"\nfloat sb_cb(float x) { return sb_ca(sb_Pair(x, x)); }\n");
  std::vector<pp::Diagnostic> errs;
  auto files = sv::collect({s.path("lib")}, errs);
  ASSERT_EQ(files.size(), 24u);
  sv::Options o;
  auto c = compare(files, o);
  EXPECT_GT(c.failed, 10);
  EXPECT_GT(c.reused, 5);
  // what the plain path says, so that the cases above test what they claim
  o.lint = false;
  o.jobs = 2;
  o.reuse_included_bodies = true;
  auto v = verdicts(sv::run(files, o));
  auto passed = [&](const std::string& f, const std::string& tg) { return v.at(s.path("lib/" + f) + " " + tg).passed; };
  EXPECT_FALSE(passed("uses_macro.glsl", "gl330"));
  EXPECT_TRUE(passed("bundle.glsl", "gl330"));
  EXPECT_FALSE(passed("macro_before.glsl", "gl330"));
  EXPECT_FALSE(passed("redefines.glsl", "gl330"));
  EXPECT_TRUE(passed("optional.glsl", "gl330"));
  EXPECT_FALSE(passed("switch_on.glsl", "gl330"));
  EXPECT_FALSE(passed("uses_uses_broken.glsl", "es100"));
  EXPECT_TRUE(passed("clean_b.glsl", "vk450"));
  EXPECT_TRUE(passed("late_user.glsl", "gl330"));
  EXPECT_FALSE(passed("late_first.glsl", "gl330"));
  EXPECT_TRUE(passed("order_user.glsl", "gl330"));
  EXPECT_TRUE(passed("macro_call.glsl", "gl330"));
  EXPECT_FALSE(passed("sig_macro.glsl", "gl330"));
  EXPECT_FALSE(passed("order_first.glsl", "gl330"));
  bool names_broken = false;
  for (const auto& d : v.at(s.path("lib/uses_uses_broken.glsl") + " gl110").diagnostics)
    names_broken = names_broken || d.find("broken.glsl:7") != std::string::npos;
  EXPECT_TRUE(names_broken) << "the includer's failure names the included file and line";
}

}  // namespace
