// shadebook validate as a command: exit codes, report formats, -o, -j, and bad input.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support.hpp"

using ::testing::HasSubstr;
using ::testing::Not;

namespace {

struct Cli : ::testing::Test {
  sbtest::Scratch s{::testing::UnitTest::GetInstance()->current_test_info()->name()};
  sbtest::Run run(const std::string& args) { return sbtest::shadebook("validate " + args, s.dir.string()); }
  void SetUp() override {
    s.write("ok/clean.glsl", sbtest::kCleanLib);
    s.write("ok/main.frag", "#version 330 core\n#include \"clean.glsl\"\nout vec4 o;\nvoid main() { o = vec4(sb_clean(1.0)); }\n");
    s.write("bad/inc/a.glsl", "#ifndef A_G\n#define A_G\n#include \"b.glsl\"\n#endif\n");
    s.write("bad/inc/b.glsl", "#ifndef B_G\n#define B_G\n#include \"c.glsl\"\n#endif\n");
    s.write("bad/inc/c.glsl", "#ifndef C_G\n#define C_G\n\nfloat fc(float x) { return x * nothing; }\n#endif\n");
    s.write("bad/deep.frag", "#version 330 core\n#include \"inc/a.glsl\"\nout vec4 o;\nvoid main() { o = vec4(1.0); }\n");
  }
};

TEST_F(Cli, PassingFilesExitZero) {
  auto r = run("ok");
  EXPECT_EQ(r.rc, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("2 files, 8 file x target checks: 8 passed, 0 failed"));
}

TEST_F(Cli, ErrorThreeIncludesDeep) {
  auto r = run("bad/deep.frag");
  EXPECT_EQ(r.rc, 1);
  EXPECT_THAT(r.err, HasSubstr("bad/inc/c.glsl:4:32: error: 'nothing' : undeclared identifier (gl330)\n"
                               "note: included from bad/inc/b.glsl:3\n"
                               "note: included from bad/inc/a.glsl:3\n"
                               "note: included from bad/deep.frag:2\n"));
}

TEST_F(Cli, Json) {
  auto r = run("--format json ok bad/deep.frag");
  EXPECT_EQ(r.rc, 1);
  auto j = nlohmann::json::parse(r.out);
  EXPECT_FALSE(j["passed"].get<bool>());
  ASSERT_EQ(j["files"].size(), 3u);
  EXPECT_EQ(j["files"][0]["path"], "ok/clean.glsl");
  EXPECT_EQ(j["files"][0]["checks"].size(), 7u);
  auto d = j["files"][2]["checks"][0]["diagnostics"][0];
  EXPECT_EQ(d["file"], "bad/inc/c.glsl");
  EXPECT_EQ(d["line"], 4);
  EXPECT_EQ(d["included_from"].size(), 3u);
}

TEST_F(Cli, JunitHasOneTestCasePerFileAndTarget) {
  auto r = run("--format junit ok bad/deep.frag");
  EXPECT_EQ(r.rc, 1);
  EXPECT_THAT(r.out, HasSubstr("<testsuites name=\"shadebook validate\" tests=\"9\" failures=\"1\""));
  EXPECT_THAT(r.out, HasSubstr("<testcase classname=\"ok/clean.glsl\" name=\"ok/clean.glsl [vk450]\""));
  EXPECT_THAT(r.out, HasSubstr("<failure message=\"&apos;nothing&apos; : undeclared identifier\""));
}

TEST_F(Cli, Sarif) {
  auto r = run("--format sarif bad/deep.frag");
  EXPECT_EQ(r.rc, 1);
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["version"], "2.1.0");
  auto res = j["runs"][0]["results"][0];
  EXPECT_EQ(res["level"], "error");
  EXPECT_EQ(res["locations"][0]["physicalLocation"]["artifactLocation"]["uri"], "bad/inc/c.glsl");
  EXPECT_EQ(res["locations"][0]["physicalLocation"]["region"]["startLine"], 4);
  EXPECT_EQ(res["relatedLocations"].size(), 3u);
}

TEST_F(Cli, OutputIsAtomicAndUnwritablePlacesAreRefused) {
  auto r = run("--format json -o report.json ok");
  EXPECT_EQ(r.rc, 0) << r.err;
  EXPECT_TRUE(nlohmann::json::accept(sbtest::slurp(s.path("report.json"))));
  // A folder that is not there is made (and said); one that cannot be is refused before any work.
  r = run("--format json -o no/such/folder/report.json -MF deps/report.d ok");
  EXPECT_EQ(r.rc, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("shadebook validate: created folder 'no/such/folder'\n"));
  EXPECT_THAT(r.err, HasSubstr("shadebook validate: created folder 'deps'\n"));
  EXPECT_TRUE(nlohmann::json::accept(sbtest::slurp(s.path("no/such/folder/report.json"))));
  EXPECT_THAT(sbtest::slurp(s.path("deps/report.d")), HasSubstr("clean.glsl"));
  s.write("afile", "x");
  r = run("-o afile/report.json ok");
  EXPECT_EQ(r.rc, 1);  // as every command refuses an output it cannot write, before any work (cli_support)
  EXPECT_THAT(r.err, HasSubstr("cannot create folder 'afile': a file is in the way"));
  std::filesystem::create_directories(s.path("ro"));
  std::filesystem::permissions(s.path("ro"), std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec);
  if (::geteuid() != 0) {
    r = run("-o ro/report.json ok");
    EXPECT_EQ(r.rc, 2);
    EXPECT_THAT(r.err, HasSubstr("'ro' is not writable"));
  }
  std::filesystem::permissions(s.path("ro"), std::filesystem::perms::owner_all);
  r = run("-o /proc/report.json ok");  // a folder nobody can write, root included
  EXPECT_NE(r.rc, 0);
  EXPECT_THAT(r.err, HasSubstr("/proc"));
}

TEST_F(Cli, ThreadsDoNotChangeTheOutput) {
  auto a = run("--format junit -j 1 ok bad");
  auto b = run("--format junit -j 3 ok bad");
  auto strip = [](std::string x) {  // times differ
    std::string o;
    for (std::size_t i = 0; i < x.size();) {
      auto p = x.find("time=\"", i);
      if (p == std::string::npos) {
        o += x.substr(i);
        break;
      }
      o += x.substr(i, p - i);
      i = x.find('"', p + 6) + 1;
    }
    return o;
  };
  EXPECT_EQ(strip(a.out), strip(b.out));
  EXPECT_EQ(a.err, b.err);
}

TEST_F(Cli, Matrix) {
  s.write("lib/x.glsl", "/* x\n * targets:  gl330 es300 */\nfloat sb_x(float v) { return v; }\n");
  auto r = run("--matrix lib/");
  EXPECT_EQ(r.rc, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("| `x.glsl` | not claimed | not claimed | pass | not claimed | not claimed | pass | not claimed |"));
}

// --- bad input ----------------------------------------------------------------------------------

TEST_F(Cli, NonexistentPath) {
  auto r = run("no/such.glsl");
  EXPECT_EQ(r.rc, 1);
  EXPECT_THAT(r.err, HasSubstr("no/such.glsl: error: no such file or folder"));
}

TEST_F(Cli, EmptyFolder) {
  std::filesystem::create_directories(s.path("empty"));
  s.write("notes/readme.txt", "not a shader\n");
  auto r = run("empty notes");
  EXPECT_EQ(r.rc, 1);
  EXPECT_THAT(r.err, HasSubstr("empty: error: folder has no shader files"));
  EXPECT_THAT(r.err, HasSubstr("notes: error: folder has no shader files"));
}

TEST_F(Cli, BinaryFile) {
  s.write("bin.frag", std::string("\x7f" "ELF\x02\x01\x00\x00", 8));
  auto r = run("bin.frag");
  EXPECT_EQ(r.rc, 1);
  EXPECT_THAT(r.err, HasSubstr("bin.frag: error: binary file (NUL byte at offset 6), not GLSL source"));
}

TEST_F(Cli, NotUtf8) {
  s.write("latin1.glsl", "// caf\xe9\nfloat sb_x;\n");
  auto r = run("latin1.glsl");
  EXPECT_EQ(r.rc, 1);
  EXPECT_THAT(r.err, HasSubstr("latin1.glsl: error: not UTF-8 text (invalid UTF-8, byte 0xE9 at offset 6)"));
}

TEST_F(Cli, FileOver16MiB) {
  std::string big(16u << 20, ' ');
  big += "float sb_x;\n";
  s.write("big.glsl", big);
  auto r = run("big.glsl");
  EXPECT_EQ(r.rc, 1);
  EXPECT_THAT(r.err, HasSubstr("big.glsl: error: file is 16 MiB, over the 16 MiB limit for a shader"));
}

TEST_F(Cli, UnknownTargetOrStage) {
  auto r = run("--targets gl330,gl999 ok");
  EXPECT_EQ(r.rc, 2);
  EXPECT_THAT(r.err, HasSubstr("unknown target 'gl999'"));
  r = run("--stage pixel ok");
  EXPECT_EQ(r.rc, 2);
  EXPECT_THAT(r.err, HasSubstr("unknown stage 'pixel'"));
  r = run("--format xml ok");
  EXPECT_EQ(r.rc, 2);
  r = run("--bogus ok");
  EXPECT_EQ(r.rc, 2);
  r = run("");
  EXPECT_EQ(r.rc, 2);
}

TEST_F(Cli, TargetTheFileDoesNotClaim) {
  s.write("only330.glsl", "/* x\n * targets:  gl330 */\nfloat sb_x(float v) { return v; }\n");
  auto r = run("--targets gl110 only330.glsl");
  EXPECT_EQ(r.rc, 1);
  EXPECT_THAT(r.err, HasSubstr("only330.glsl: error: does not claim target gl110 (its header claims: gl330)"));
  r = run("--targets es300 ok/main.frag");
  EXPECT_EQ(r.rc, 1);
  EXPECT_THAT(r.err, HasSubstr("does not claim target es300 (its #version means gl330)"));
}

TEST_F(Cli, ZeroThreads) {
  auto r = run("-j 0 ok");
  EXPECT_EQ(r.rc, 2);
  EXPECT_THAT(r.err, HasSubstr("-j 0: the number of threads must be 1 to 1024"));
}

TEST_F(Cli, StageLibAndIncludesFromTheCommandLine) {
  s.write("roots/inc/k.glsl", "#ifndef K_G\n#define K_G\nfloat sb_k(float v) { return v * K; }\n#endif\n");
  s.write("user.glsl", "#include \"inc/k.glsl\"\nfloat sb_user(float v) { return sb_k(v); }\n");
  auto r = run("-I roots -D K=2.0 --targets gl110,vk450 --stage lib user.glsl");
  EXPECT_EQ(r.rc, 0) << r.err;
  r = run("-I roots --targets gl110 user.glsl");
  EXPECT_EQ(r.rc, 1);
  EXPECT_THAT(r.err, HasSubstr("roots/inc/k.glsl:3:"));
  EXPECT_THAT(r.err, HasSubstr("'K' : undeclared identifier"));
}

}  // namespace

namespace {

TEST(Bench, IsATableOfSubcommands) {
  auto r = sbtest::shadebook("bench --help", SHADEBOOK_BINARY_DIR);
  EXPECT_EQ(r.rc, 0);
  EXPECT_THAT(r.out, HasSubstr("validate"));
  r = sbtest::shadebook("bench nonsense", SHADEBOOK_BINARY_DIR);
  EXPECT_EQ(r.rc, 2);
  EXPECT_THAT(r.err, HasSubstr("unknown benchmark 'nonsense'"));
  r = sbtest::shadebook("bench validate --bogus", SHADEBOOK_BINARY_DIR);
  EXPECT_EQ(r.rc, 2);
}

}  // namespace

namespace {

// --full-closures: the plain path, every unit the whole closure; the same report as the default.
TEST_F(Cli, FullClosuresReportsTheSame) {
  auto fast = run("--format json bad ok");
  auto full = run("--full-closures --format json bad ok");
  EXPECT_EQ(fast.rc, 1);
  EXPECT_EQ(full.rc, 1);
  auto strip = [](std::string j) {
    auto v = nlohmann::json::parse(j);
    for (auto& f : v["files"])
      for (auto& c : f["checks"]) c.erase("seconds");
    return v.dump();
  };
  EXPECT_EQ(strip(fast.out), strip(full.out));
  EXPECT_THAT(sbtest::shadebook("validate --help", s.dir.string()).out, HasSubstr("--full-closures"));
}

// With -j above 1 the jobs go to worker processes, whole targets each, which build glslang's
// built-in tables side by side (--workers processes, the default), or to threads, one of which
// builds the tables ahead (--workers threads); with -j 1 the compiles build them as they come.
// Each run is a fresh process, so each builds them its own way: the verdicts and diagnostics must
// not differ, whatever the number of workers and whichever kind.
TEST_F(Cli, BuildingTheBuiltInTablesAheadChangesNoReport) {
  const char* all = " * targets: gl110 gl120 gl330 gl450 es100 es300 vk450 */\n";
  s.write("versions/texture.glsl", std::string("/* texture.glsl: texture() is GLSL 1.30 and ES 3.00\n") + all +
                                       "vec4 sb_fetch(sampler2D s, vec2 uv) { return texture(s, uv); }\n");
  s.write("versions/twice.glsl", std::string("/* twice.glsl: double is GLSL 4.00 (not 3.30), not ES\n") + all +
                                     "double sb_twice(double x) { return 2.0 * x; }\n");
  s.write("versions/own.frag", "#version 300 es\nprecision highp float;\nout vec4 o;\nvoid main() { o = vec4(1.0); }\n");
  auto strip = [](const std::string& j) {
    auto v = nlohmann::json::parse(j);
    for (auto& f : v["files"])
      for (auto& c : f["checks"]) c.erase("seconds");
    return v.dump(1);
  };
  auto lazy = run("--targets all --format json -j 1 --workers threads ok bad versions");
  ASSERT_EQ(lazy.rc, 1);
  auto v = nlohmann::json::parse(lazy.out);
  std::string verdicts;  // texture() and double: which targets take them
  for (const auto& f : v["files"])
    if (f["path"] == "versions/texture.glsl" || f["path"] == "versions/twice.glsl")
      for (const auto& c : f["checks"]) verdicts += c["passed"].get<bool>() ? '+' : '-';
  EXPECT_EQ(verdicts, "--++-++-+"   // the seven, then webgl1 (ES 1.00 has no texture()) and webgl2
                      "---+--+--");
  for (const char* workers : {"threads", "processes"})
    for (const char* j : {"2", "4"}) {
      const std::string how = std::string("-j ") + j + " --workers " + workers;
      auto ahead = run("--targets all --format json " + how + " ok bad versions");
      EXPECT_EQ(ahead.rc, lazy.rc) << how;
      EXPECT_EQ(strip(ahead.out), strip(lazy.out)) << how;
      EXPECT_EQ(ahead.err, lazy.err) << how;
    }
  // The text report, the default format, too: every diagnostic in its place.
  auto text = run("--targets all -j 4 --workers processes ok bad versions");
  auto lazy_text = run("--targets all -j 1 --workers threads ok bad versions");
  EXPECT_EQ(text.out, lazy_text.out);
  EXPECT_EQ(text.err, lazy_text.err);
  // The default is processes; an unknown kind is a usage error.
  EXPECT_THAT(sbtest::shadebook("validate --help", s.dir.string()).out, HasSubstr("--workers W"));
  EXPECT_EQ(run("--workers fibers ok").rc, 2);
}

}  // namespace
