// tests/tools/cli/conventions_test.cpp: the command-line conventions every shadebook command
// shares (tools/cli/cli_support.hpp): --opt=value and --opt value, -j4 and -j 4, -- ending the
// options, the nearest option suggested for a mistyped one, enumerated values listed in the error,
// exit status 2 for usage errors, and one help layout.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "../validate/support.hpp"

using ::testing::ContainsRegex;
using ::testing::HasSubstr;
using ::testing::Not;

namespace {

struct Conventions : ::testing::Test {
  sbtest::Scratch s{std::string("conventions_") + ::testing::UnitTest::GetInstance()->current_test_info()->name()};
  sbtest::Run run(const std::string& args) { return sbtest::shadebook(args, s.dir.string()); }
  void SetUp() override {
    s.write("lib.glsl", sbtest::kCleanLib);
    s.write("main.frag", "#version 300 es\nprecision highp float;\nout vec4 o;\nvoid main() { o = vec4(1.0); }\n");
    s.write("-dash.frag", "#version 330 core\nout vec4 o;\nvoid main() { o = vec4(1.0); }\n");
  }
};

TEST_F(Conventions, OptionValuesWithEqualsOrSpace) {
  // The issue's own examples: both were rejected by the hand-written parsers.
  auto a = run("validate --targets=es100 lib.glsl");
  EXPECT_EQ(a.rc, 0) << a.err;
  EXPECT_THAT(a.out, HasSubstr("1 files, 1 file x target checks: 1 passed"));
  auto b = run("include --target=es300 main.frag");
  EXPECT_EQ(b.rc, 0) << b.err;
  EXPECT_EQ(b.out.rfind("#version 300 es\n", 0), 0u) << b.out;
  auto c = run("include --target es300 main.frag");
  EXPECT_EQ(c.rc, 0) << c.err;
  EXPECT_EQ(b.out, c.out);
  // Two occurrences of a list add up; --target is validate's other name for --targets.
  auto d = run("validate --target=es100 --targets gl330 --format json lib.glsl");
  EXPECT_EQ(d.rc, 0) << d.err;
  EXPECT_THAT(d.out, HasSubstr("\"es100\""));
  EXPECT_THAT(d.out, HasSubstr("\"gl330\""));
  // "--opt=" is the empty value, as "--opt ''" is: the next word stays an operand.
  auto e = run("include --map= main.frag");
  EXPECT_EQ(e.rc, 0) << e.err;
  EXPECT_EQ(e.out, run("include main.frag").out);
  EXPECT_EQ(run("include --map '' main.frag").out, e.out);
}

TEST_F(Conventions, ShortOptionsTakeTheirValueJoinedOrApart) {
  const std::string reference = run("validate --format junit -j 1 lib.glsl").out;
  for (const char* form : {"-j4", "-j 4", "--jobs=4", "--jobs 4"}) {
    auto r = run(std::string("validate --format junit ") + form + " lib.glsl");
    EXPECT_EQ(r.rc, 0) << form << ": " << r.err;
    EXPECT_EQ(r.out.substr(0, r.out.find("time=")), reference.substr(0, reference.find("time="))) << form;
  }
  EXPECT_EQ(run("include -Dfoo=2 -D bar main.frag").rc, 0);
  EXPECT_THAT(run("include -DFOO=2 -D BAR main.frag").out, HasSubstr("#define FOO 2\n#define BAR 1\n"));
}

TEST_F(Conventions, DoubleDashEndsTheOptions) {
  auto r = run("include -- -dash.frag");
  EXPECT_EQ(r.rc, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("#version 330 core"));
  auto opt = run("include -dash.frag");  // without it, a word starting with '-' is an option
  EXPECT_EQ(opt.rc, 2);
  EXPECT_THAT(opt.err, HasSubstr("unknown option '-dash.frag'"));
  EXPECT_EQ(run("validate -- -dash.frag").rc, 0);
}

TEST_F(Conventions, AMistypedOptionGetsTheNearestOneSuggested) {
  struct Case {
    const char* args;
    const char* says;
  };
  for (const Case& c : std::vector<Case>{
           {"check --taregts gl330", "unknown option '--taregts'; did you mean '--targets'?"},
           {"check --sample=10", "unknown option '--sample'; did you mean '--samples'?"},
           {"validate --werorr lib.glsl", "unknown option '--werorr'; did you mean '--werror'?"},
           {"validate --fromat json lib.glsl", "did you mean '--format'?"},
           {"include --taget es300 main.frag", "did you mean '--target'?"},
           {"include -MX main.frag", "did you mean '-MD'?"},
           {"render --matrx m.md", "did you mean '--matrix'?"},
           {"bench check --quik", "did you mean '--quick'?"},
           {"export --prefx my_ sb_lambert", "did you mean '--prefix'?"},
           {"export -MG -o x.glsl sb_lambert", "did you mean '-MD'?"},
           {"bench export --repaet 2", "did you mean '--repeat'?"},
           {"chek", "unknown command 'chek'; did you mean 'check'?"},
           {"bench chek", "unknown benchmark 'chek'; did you mean 'check'?"},
       }) {
    auto r = run(c.args);
    EXPECT_EQ(r.rc, 2) << c.args;
    EXPECT_THAT(r.err, HasSubstr(c.says)) << c.args;
  }
  auto far = run("check --frobnicate");
  EXPECT_EQ(far.rc, 2);
  EXPECT_THAT(far.err, HasSubstr("shadebook check: error: unknown option '--frobnicate'\n"));
  EXPECT_THAT(far.err, HasSubstr("run 'shadebook check --help' for its options"));
}

TEST_F(Conventions, EnumeratedValuesAreListedInTheError) {
  auto f = run("check --format=pdf");
  EXPECT_EQ(f.rc, 2);
  EXPECT_THAT(f.err, HasSubstr("unknown format 'pdf' (text, json, md, html)"));
  auto t = run("check --targets gl330,gl999");
  EXPECT_EQ(t.rc, 2);
  EXPECT_THAT(t.err, HasSubstr("unknown target 'gl999' (gl110 gl120 gl330 gl450 es100 es300 vk450)"));
  auto st = run("check --stages frag,geom");
  EXPECT_EQ(st.rc, 2);
  EXPECT_THAT(st.err, HasSubstr("unknown stage 'geom' (frag vert comp)"));
  auto n = run("check --samples=-3");
  EXPECT_EQ(n.rc, 2);
  EXPECT_THAT(n.err, HasSubstr("--samples takes a number (0 to 100000000), not '-3'"));
  auto j = run("check -j 0");
  EXPECT_EQ(j.rc, 2);
  EXPECT_THAT(j.err, HasSubstr("-j 0: the number of worker processes must be 1 to 64"));
  auto v = run("check --format");
  EXPECT_EQ(v.rc, 2);
  EXPECT_THAT(v.err, HasSubstr("shadebook check: error: --format needs a value"));
  auto flag = run("check --strict=banana");
  EXPECT_EQ(flag.rc, 2);
  EXPECT_THAT(flag.err, HasSubstr("shadebook check: error: --strict takes no value"));
  EXPECT_EQ(run("include -MD=1 -o x.frag main.frag").rc, 2);
  auto mf = run("include main.frag -MF");
  EXPECT_EQ(mf.rc, 2);
  EXPECT_THAT(mf.err, HasSubstr("-MF needs a value"));
}

TEST_F(Conventions, EveryCommandAnswersHelpAndUsageErrorsTheSameWay) {
  for (const char* cmd : {"include", "validate", "check", "render", "export", "bench check", "bench export",
                          "bench include", "bench validate", "completion bash"}) {
    auto h = run(std::string(cmd) + " --help");
    EXPECT_EQ(h.rc, 0) << cmd;
    EXPECT_EQ(h.out.rfind(std::string("usage: shadebook ") + cmd, 0), 0u) << cmd << ":\n" << h.out;
    EXPECT_THAT(h.out, HasSubstr("\noptions:\n")) << cmd;
    EXPECT_THAT(h.out, HasSubstr("  -h, --help")) << cmd;
    EXPECT_EQ(run(std::string(cmd) + " -h").out, h.out) << cmd;
    EXPECT_EQ(run(std::string("help ") + cmd).out, h.out) << cmd;
    auto bad = run(std::string(cmd) + " --no-such-option");
    EXPECT_EQ(bad.rc, 2) << cmd;
    EXPECT_THAT(bad.err, HasSubstr(std::string("shadebook ") + cmd + ": error: unknown option '--no-such-option'")) << cmd;
  }
  for (const char* cmd : {"check", "render", "bench check", "bench export", "completion bash"}) {
    auto extra = run(std::string(cmd) + " stray");
    EXPECT_EQ(extra.rc, 2) << cmd;
    EXPECT_THAT(extra.err, HasSubstr("unexpected argument 'stray'")) << cmd;
  }
  auto top = run("--help");
  EXPECT_EQ(top.rc, 0);
  for (const char* cmd : {"bench", "check", "completion", "export", "include", "render", "validate"})
    EXPECT_THAT(top.out, HasSubstr(std::string("\n  ") + cmd + " ")) << top.out;
  EXPECT_EQ(run("").rc, 2);
  EXPECT_EQ(run("bench").rc, 2);
}

TEST_F(Conventions, HelpKeepsEachOptionsText) {
  auto inc = run("include --help").out;
  EXPECT_THAT(inc, HasSubstr("usage: shadebook include [options] FILE|-\n       shadebook include [options] --out-dir DIR FILE...\n"));
  EXPECT_THAT(inc, ContainsRegex("\n  -MD +write a Make/Ninja depfile listing every file read\n"));
  // A text of several lines keeps its lines, each under the first.
  EXPECT_THAT(inc, ContainsRegex("\n  --lines MODE +numeric [(]default[)]: '#line N S' plus a table of source numbers;\n"
                                 " +google: '#line N \"file\"' [(]GL_GOOGLE_cpp_style_line_directive, for glslang[)];\n"
                                 " +none: no #line directives\n"));
  const std::size_t column = inc.find("numeric (default)") - inc.rfind("\n", inc.find("numeric (default)")) - 1;
  EXPECT_EQ(inc.find("google: '#line") - inc.rfind("\n", inc.find("google: '#line")) - 1, column);
  EXPECT_THAT(inc, HasSubstr("\nexit status: 0 written, 1 errors in the input (nothing written), 2 usage errors\n"));
  auto val = run("validate --help").out;
  EXPECT_THAT(val, HasSubstr("  --targets, --target LIST|all|auto\n"));
  EXPECT_THAT(val, HasSubstr("  -j, --jobs N"));
  auto chk = run("check --help").out;
  EXPECT_THAT(chk, HasSubstr("  --strict"));
  EXPECT_THAT(chk, HasSubstr("known deviations fail the check too\n"));
}

TEST_F(Conventions, AnOperandNamedLikeACommandIsAnOperand) {
  s.write("render/x.glsl", sbtest::kCleanLib);
  auto r = run("validate render");
  EXPECT_EQ(r.rc, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("1 files"));
}

}  // namespace
