// tests/tools/cli/hostile_input_test.cpp: every file shadebook reads is untrusted and every file it
// writes is the user's (issue 23). Each bad input the issue names, through the commands a user
// runs: outputs that are inputs, links and read-only files, outputs that cannot all be written
// (nothing written at all), reads without a limit (/dev/zero, pipes, a file over its kind's
// limit), malformed JSON, a cut-short export index, globs, and the messages that misled.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "../validate/support.hpp"

using ::testing::HasSubstr;
using ::testing::Not;
namespace fs = std::filesystem;

namespace {

struct Hostile : ::testing::Test {
  sbtest::Scratch s{std::string("hostile_") + ::testing::UnitTest::GetInstance()->current_test_info()->name()};
  sbtest::Run run(const std::string& args) { return sbtest::shadebook(args, s.dir.string()); }
  void SetUp() override {
    s.write("inc/part.glsl", "float part(float x) { return x; }\n");
    s.write("main.frag",
            "#version 330 core\n#include \"part.glsl\"\n#include \"shadebook/interpolation/cosine.glsl\"\nout vec4 o;\n"
            "void main() { o = vec4(sb_cosineInterp(0.0, 1.0, part(0.5))); }\n");
  }
  std::string file(const std::string& rel) const { return sbtest::slurp(s.path(rel)); }
};

// --- outputs --------------------------------------------------------------------------------------

TEST_F(Hostile, AnOutputThatIsAnInputIsRefusedAndNothingIsWritten) {
  const std::string main = file("main.frag");
  struct Case {
    std::string args, says;
  };
  fs::create_symlink("main.frag", s.path("alias.frag"));
  for (const Case& c : std::vector<Case>{
           {"export -I inc --from main.frag -o main.frag", "cannot write 'main.frag': it is an input of this run"},
           {"export -I inc --from main.frag -o alias.frag", "it is the input 'main.frag' (the same file)"},
           {"include -I inc -o main.frag main.frag", "cannot write 'main.frag': it is an input of this run"},
           {"include -I inc -o alias.frag main.frag", "(the same file)"},
           {"include -I inc -o inc/part.glsl main.frag", "cannot write 'inc/part.glsl': it is the input"},
           {"include -I inc -o out.frag --map main.frag main.frag", "cannot write 'main.frag'"},
           {"validate -o main.frag main.frag", "cannot write 'main.frag': it is an input of this run"},
       }) {
    auto r = run(c.args);
    EXPECT_EQ(r.rc, 2) << c.args << ": " << r.err;
    EXPECT_THAT(r.err, HasSubstr(c.says)) << c.args;
    EXPECT_EQ(file("main.frag"), main) << c.args;
    EXPECT_EQ(file("inc/part.glsl"), "float part(float x) { return x; }\n") << c.args;
    EXPECT_FALSE(fs::exists(s.path("out.frag"))) << c.args;
  }
  // -o a library file, -MF the same file as -o.
  fs::copy(fs::path(SHADEBOOK_SOURCE_DIR) / "glsl", s.dir / "glsl", fs::copy_options::recursive);
  const std::string safe = file("glsl/shadebook/common/safe.glsl");
  auto lib = run("export --glsl glsl sb_lerp -o glsl/shadebook/common/safe.glsl");
  EXPECT_EQ(lib.rc, 2) << lib.err;
  EXPECT_THAT(lib.err, HasSubstr("cannot write 'glsl/shadebook/common/safe.glsl': it is the input"));
  EXPECT_EQ(file("glsl/shadebook/common/safe.glsl"), safe);
  auto same = run("export sb_lerp -o x.glsl -MD -MF x.glsl");
  EXPECT_EQ(same.rc, 2);
  EXPECT_THAT(same.err, HasSubstr("cannot write 'x.glsl': it is given to both -o and -MF"));
  EXPECT_FALSE(fs::exists(s.path("x.glsl")));
  // report merge -o one of its shards.
  s.write("a/a.glsl", sbtest::kCleanLib);
  s.write("a/b.glsl", sbtest::kCleanLib);
  ASSERT_EQ(run("validate --format json --shard 1/2 -o v1.json a").rc, 0);
  ASSERT_EQ(run("validate --format json --shard 2/2 -o v2.json a").rc, 0);
  const std::string v1 = file("v1.json");
  auto merge = run("report merge -o v1.json v1.json v2.json");
  EXPECT_EQ(merge.rc, 2);
  EXPECT_THAT(merge.err, HasSubstr("cannot write 'v1.json': it is an input of this run"));
  EXPECT_EQ(file("v1.json"), v1);
}

// -o onto a symbolic link writes through it; onto a read-only file is refused, as cp without -f
// refuses it; a file replaced keeps its mode.
TEST_F(Hostile, LinksAreWrittenThroughAndReadOnlyFilesAreKept) {
  s.write("real.glsl", "old\n");
  fs::create_symlink("real.glsl", s.path("link.glsl"));
  auto r = run("export sb_lerp -o link.glsl");
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_TRUE(fs::is_symlink(s.path("link.glsl")));
  EXPECT_THAT(file("real.glsl"), HasSubstr("sb_lerp"));
  fs::permissions(s.path("real.glsl"), fs::perms(0640));
  ASSERT_EQ(run("export sb_lerp -o real.glsl").rc, 0);
  EXPECT_EQ(fs::status(s.path("real.glsl")).permissions() & fs::perms::all, fs::perms(0640));
  s.write("ro.glsl", "mine\n");
  fs::permissions(s.path("ro.glsl"), fs::perms(0444));
  for (const std::string args : {"export sb_lerp -o ro.glsl", "include -o ro.glsl main.frag -I inc", "validate -o ro.glsl main.frag"}) {
    auto ro = run(args);
    EXPECT_EQ(ro.rc, 1) << args;
    EXPECT_THAT(ro.err, HasSubstr("cannot write 'ro.glsl': it is read-only (make it writable or remove it first)")) << args;
    EXPECT_EQ(file("ro.glsl"), "mine\n") << args;
    EXPECT_EQ(fs::status(s.path("ro.glsl")).permissions() & fs::perms::all, fs::perms(0444)) << args;
  }
}

// Every output is checked before any work: a run that cannot write them all writes none.
TEST_F(Hostile, NoHalfOutputs) {
  fs::create_directories(s.path("folder"));
  auto mf = run("export sb_lerp -o x.glsl -MD -MF folder");
  EXPECT_EQ(mf.rc, 1);
  EXPECT_THAT(mf.err, HasSubstr("cannot write 'folder': it is a folder"));
  EXPECT_FALSE(fs::exists(s.path("x.glsl")));
  auto dir = run("export sb_lerp -o newdir/");
  EXPECT_EQ(dir.rc, 1);
  EXPECT_THAT(dir.err, HasSubstr("cannot write 'newdir/': it names a folder; give the file's name"));
  EXPECT_FALSE(fs::exists(s.path("newdir")));
  s.write("afile", "x");
  auto inway = run("export sb_lerp -o afile/deeper/x.glsl");
  EXPECT_EQ(inway.rc, 1);
  EXPECT_THAT(inway.err, HasSubstr("cannot create folder 'afile': a file is in the way"));
  auto inc = run("include -I inc -o y.frag -MD -MF folder main.frag");
  EXPECT_EQ(inc.rc, 1);
  EXPECT_FALSE(fs::exists(s.path("y.frag")));
  auto index = run("export --write-index folder");
  EXPECT_EQ(index.rc, 1);
  // -MF without -o: the depfile would have an empty target.
  auto notarget = run("export sb_lerp -MD -MF d.d");
  EXPECT_EQ(notarget.rc, 2);
  EXPECT_THAT(notarget.err, HasSubstr("-MF without -o needs -MT TARGET"));
  EXPECT_FALSE(fs::exists(s.path("d.d")));
  EXPECT_EQ(run("include -I inc -MD -MF d.d main.frag").rc, 2);
  EXPECT_FALSE(fs::exists(s.path("d.d")));
  ASSERT_EQ(run("export sb_lerp -MD -MF d.d -MT lerp.glsl").rc, 0);
  EXPECT_THAT(file("d.d"), HasSubstr("lerp.glsl:"));
}

// --- reads ----------------------------------------------------------------------------------------

TEST_F(Hostile, ReadsHaveLimitsAndDevicesArentFiles) {
  auto zero = run("export --from /dev/zero");
  EXPECT_EQ(zero.rc, 2);
  EXPECT_THAT(zero.err, HasSubstr("--from '/dev/zero' is a character device, not a file"));
  auto pipe = run("export --from /dev/stdin < /dev/null; echo 'void main(){}' | '" SHADEBOOK_EXE "' export --from /dev/stdin");
  EXPECT_EQ(pipe.rc, 2);
  EXPECT_THAT(pipe.err, HasSubstr("is a pipe, not a file: export reads the shader by name"));
  EXPECT_THAT(pipe.err, Not(HasSubstr("No such file")));
  auto inc = run("include /dev/zero");
  EXPECT_EQ(inc.rc, 1);
  EXPECT_THAT(inc.err, HasSubstr("not a regular file (a character device)"));
  s.write("z.frag", "#version 330 core\n#include \"zero\"\nvoid main() {}\n");
  auto bomb = run("include -I /dev z.frag");  // an #include that resolves to /dev/zero
  EXPECT_EQ(bomb.rc, 1);
  EXPECT_THAT(bomb.err, HasSubstr("not a regular file (a character device)"));
  auto stdin_zero = run("include - < /dev/zero");
  EXPECT_EQ(stdin_zero.rc, 1);
  EXPECT_THAT(stdin_zero.err, HasSubstr("cannot read standard input: it is more than 64 MiB, over the 64 MiB limit"));
  // A shader over export's limit (sparse: no disk), refused before glslang reads it.
  { std::ofstream(s.path("big.frag")) << "void main() {}\n"; }
  fs::resize_file(s.path("big.frag"), 17u << 20);
  auto big = run("export --from big.frag");
  EXPECT_EQ(big.rc, 1);
  EXPECT_THAT(big.err, HasSubstr("cannot read 'big.frag': it is 17 MiB, over the 16 MiB limit for a shader export compiles"));
  for (const std::string args : {"report merge /dev/zero", "export --proof /dev/zero sb_lerp", "validate --shard 1/2 --costs /dev/zero main.frag inc/part.glsl"}) {
    auto r = run(args);
    EXPECT_EQ(r.rc, 2) << args << ": " << r.err;
    EXPECT_THAT(r.err, HasSubstr("not a regular file (a character device)")) << args;
  }
  // Out of memory (here under a 150 MB address-space limit, a 40 MB shader) is a clean error
  // naming the command and its input, never an abort.
  {
    std::ofstream huge(s.path("huge.frag"));
    huge << "#version 330 core\n";
    for (int i = 0; i < 4000000; ++i) huge << "float x1;\n";
  }
  auto oom = run("help > /dev/null 2>&1; ulimit -v 150000; '" SHADEBOOK_EXE "' include huge.frag > /dev/null");
  EXPECT_EQ(oom.rc, 2) << oom.err;
  EXPECT_EQ(oom.err, "shadebook include: error: out of memory (given: huge.frag); nothing written\n");
  // Two links back up a shader folder: the walk is not exponential, each file is validated once.
  s.write("tree/a.frag", "#version 330 core\nout vec4 o;\nvoid main() { o = vec4(1.0); }\n");
  fs::create_symlink(".", s.path("tree/loop1"));
  fs::create_directories(s.path("tree/sub"));
  fs::create_symlink("..", s.path("tree/sub/up"));
  auto loops = run("validate --format json tree");
  EXPECT_EQ(loops.rc, 0) << loops.err;
  EXPECT_EQ(loops.out.find("\"path\": \"tree/a.frag\""), loops.out.rfind("\"path\": \"tree/a.frag\"")) << loops.out;
  // A folder given as a shard says so, not "sh:1:1: unexpected end of input".
  fs::create_directories(s.path("shards"));
  auto folder = run("report merge shards");
  EXPECT_EQ(folder.rc, 2);
  EXPECT_THAT(folder.err, HasSubstr("shards: error: cannot read: Is a directory"));
}

// --- JSON inputs ----------------------------------------------------------------------------------

TEST_F(Hostile, MalformedJsonIsAnErrorNamingTheField) {
  struct Case {
    std::string name, json, args, says;
  };
  s.write("a/a.glsl", sbtest::kCleanLib);
  s.write("a/b.glsl", sbtest::kCleanLib);
  ASSERT_EQ(run("validate --format json --shard 1/2 -o v1.json a").rc, 0);
  ASSERT_EQ(run("validate --format json --shard 2/2 -o v2.json a").rc, 0);
  std::string v1 = file("v1.json");
  auto replaced = [&](std::string text, const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return text;
  };
  // The first file's checks, "[...]" up to the "}]}" that ends its last check and the file.
  auto emptied_checks = [](std::string text) {
    const auto at = text.find("\"checks\": [");
    const auto end = text.find("}]}", at);
    if (at != std::string::npos && end != std::string::npos) text.replace(at, end + 2 - at, "\"checks\": []");
    return text;
  };
  for (const Case& c : std::vector<Case>{
           {"seconds 1e999", replaced(v1, "\"seconds\": 0.", "\"seconds\": 1e999, \"x\": 0."), "report merge bad.json v2.json",
            "bad.json:"},
           {"seconds a string", replaced(v1, "\"seconds\": ", "\"seconds\": \"fast\", \"was\": "), "report merge bad.json v2.json",
            "bad.json: error: files[0].checks[0].seconds: expected a number from 0 to 1e+09, got the string \"fast\""},
           {"count 4294967295", replaced(v1, "\"count\":2", "\"count\":4294967295"), "report merge bad.json v2.json",
            "bad.json: error: shard.count: expected a whole number from 1 to 100000, got the number 4294967295"},
           {"count 1e9", replaced(v1, "\"count\":2", "\"count\":1e9"), "report merge bad.json v2.json",
            "bad.json: error: shard.count: expected a whole number from 1 to 100000, got the number 1e+09"},
           {"a file's checks emptied", emptied_checks(v1),
            "report merge bad.json v2.json", "has neither checks nor diagnostics: the report is cut short or edited"},
           {"a path that is a number", replaced(v1, "\"path\": \"a/a.glsl\"", "\"path\": 3"), "report merge bad.json v2.json",
            "files[0].path: expected a string, got the number 3"},
           {"validate --costs with a string", replaced(v1, "\"seconds\": ", "\"seconds\": \"x\", \"was\": "),
            "validate --shard 1/2 --costs bad.json a", "seconds: expected a number"},
           {"a cost that is a number", R"j({"format": "shadebook check costs", "drivers": {"llvmpipe": {"a|f()": 3}}})j",
            "check --shard 1/2 --costs bad.json", "bad.json: error: drivers.llvmpipe.a|f(): expected an object, got the number 3"},
           {"a cost that is a string", R"j({"format": "shadebook check costs", "drivers": {"llvmpipe": {"a|f()": {"compile_s": "x"}}}})j",
            "check --shard 1/2 --costs bad.json", "drivers.llvmpipe.a|f().compile_s: expected a number from 0 to 86400"},
           {"a proof with a string seed", R"j({"seed": "seven", "functions": []})j", "export --proof bad.json sb_lerp",
            "bad.json: error: not a proof record: seed: expected a whole number"},
           {"a proof with 1e999", R"j({"samples": 1e999, "functions": []})j", "export --proof bad.json sb_lerp",
            "bad.json: error: not a proof record"},
           {"verify-proof with a string seed", R"j({"seed": "seven", "functions": []})j", "export --verify-proof bad.json",
            "not a proof record: seed: expected a whole number"},
       }) {
    s.write("bad.json", c.json);
    std::filesystem::remove(s.path("out.txt"));
    auto r = run(c.args + " -o out.txt");
    EXPECT_EQ(r.rc, 2) << c.name << ": " << r.err;
    EXPECT_THAT(r.err, HasSubstr(c.says)) << c.name;
    EXPECT_THAT(r.err, Not(HasSubstr("terminate"))) << c.name;
    EXPECT_FALSE(fs::exists(s.path("out.txt"))) << c.name;
  }
}

// --- silent wrong answers -------------------------------------------------------------------------

// A glob selects what names select: sb_fixedFunction_lighting exports by name, so the globs that
// match its name have it.
TEST_F(Hostile, AGlobSelectsWhatNamesSelect) {
  auto byname = run("export sb_fixedFunction_lighting");
  ASSERT_EQ(byname.rc, 0) << byname.err;
  for (const std::string glob : {"'sb_fixedFunction_l*'", "'sb_*'", "'sb_fixedFunction_lighting'"}) {
    auto r = run("export " + glob);
    ASSERT_EQ(r.rc, 0) << glob << ": " << r.err;
    EXPECT_THAT(r.out, HasSubstr("sb_fixedFunction_lighting(")) << glob;
  }
  auto none = run("export 'sb_quux*'");
  EXPECT_EQ(none.rc, 1);
  EXPECT_THAT(none.err, HasSubstr("'sb_quux*' matches no function, struct or macro of the library"));
}

// A cut-short or edited export index is not trusted: the export is glslang's answer, the same
// text as with the build's index, with a note that says why.
TEST_F(Hostile, ACutShortOrEditedIndexIsNotTrusted) {
  const std::string good = sbtest::slurp(SHADEBOOK_EXPORT_INDEX_FILE);
  ASSERT_GT(good.size(), 1000u);
  ASSERT_EQ(good.rfind("\nE\t"), good.rfind('\n', good.size() - 2)) << "the index ends with its E line";
  s.write("cut.txt", good.substr(0, good.size() / 2));
  std::string edited = good;
  const auto at = edited.find("sb_blinnPhong");
  ASSERT_NE(at, std::string::npos);
  edited[at + 3] = 'B';  // a name changed, the length kept
  s.write("edited.txt", edited);
  auto with = [&](const std::string& index, const std::string& args) {
    ::setenv("SHADEBOOK_EXPORT_INDEX", index.c_str(), 1);
    auto r = run(args);
    ::unsetenv("SHADEBOOK_EXPORT_INDEX");
    return r;
  };
  const auto reference = with(SHADEBOOK_EXPORT_INDEX_FILE, "export sb_blinnPhong");
  ASSERT_EQ(reference.rc, 0) << reference.err;
  EXPECT_EQ(reference.err, "");
  for (const std::string bad : {"cut.txt", "edited.txt"}) {
    auto r = with(s.path(bad), "export sb_blinnPhong");
    EXPECT_EQ(r.rc, 0) << bad << ": " << r.err;
    EXPECT_EQ(r.out, reference.out) << bad;
    EXPECT_THAT(r.err, HasSubstr("is cut short or edited; glslang answers instead")) << bad;
  }
}

// --- messages -------------------------------------------------------------------------------------

TEST_F(Hostile, MessagesSayWhatIsWrong) {
  // -o=F: the same mistake as -j=2, said once; no file named "=F".
  for (const std::string args : {"export sb_lerp -o=F", "validate -j=2 main.frag"}) {
    auto r = run(args);
    EXPECT_EQ(r.rc, 2) << args;
    EXPECT_THAT(r.err, HasSubstr("a one-letter option takes its value as")) << args;
  }
  EXPECT_FALSE(fs::exists(s.path("=F")));
  // --shard '' is an error, not an unsharded run.
  auto shard = run("validate --shard '' main.frag");
  EXPECT_EQ(shard.rc, 2);
  EXPECT_THAT(shard.err, HasSubstr("--shard '' is not K/N"));
  // An empty root.
  auto empty = run("export ''");
  EXPECT_EQ(empty.rc, 1);
  EXPECT_THAT(empty.err, HasSubstr("an empty root"));
  EXPECT_THAT(empty.err, Not(HasSubstr("closest")));
  // A byte-order mark before #version 330: validated as GLSL 3.30, no --target gl110 blamed.
  s.write("bom.frag", "\xEF\xBB\xBF#version 330 core\nout vec4 o;\nvoid main() { o = vec4(1.0); }\n");
  auto bom = run("validate bom.frag");
  EXPECT_EQ(bom.rc, 0) << bom.out << bom.err;
  EXPECT_THAT(bom.out + bom.err, Not(HasSubstr("gl110")));
}

}  // namespace
