// Tests of `shadebook include` as users run it: real files, exit codes, outputs and depfiles.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "generated_shader.hpp"  // made by this test's build: `shadebook include --emit cpp`
#include "shadebook/preprocess/preprocess.hpp"

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

namespace {

const std::string kShadebook = SHADEBOOK_BINARY_DIR "/tools/cli/shadebook";

struct Ran {
  int status = -1;
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

void write(const fs::path& p, const std::string& data) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << data;
}

class IncludeCli : public ::testing::Test {
 protected:
  fs::path dir;
  void SetUp() override {
    std::string tmpl = (fs::temp_directory_path() / "shadebook-cli-XXXXXX").string();  // $TMPDIR, else /tmp
    dir = ::mkdtemp(tmpl.data());
    write(dir / "shaders/main.frag", "#version 330 core\nout vec4 c;\n#include \"common/a.glsl\"\nvoid main() { c = vec4(a()); }\n");
    write(dir / "shaders/common/a.glsl", "#ifndef A_GLSL\n#define A_GLSL\n#include <b.glsl>\nfloat a() { return b(); }\n#endif\n");
    write(dir / "inc/b.glsl", "#pragma once\nfloat b() { return 2.0; }\n");
  }
  void TearDown() override { fs::remove_all(dir); }

  Ran run(const std::string& args, const std::string& stdin_file = "") {
    Ran r;
    const fs::path out = dir / ".stdout", err = dir / ".stderr";
    std::string cmd = "cd '" + dir.string() + "' && '" + kShadebook + "' include " + args + " >'" + out.string() +
                      "' 2>'" + err.string() + "'" + (stdin_file.empty() ? " </dev/null" : " <'" + stdin_file + "'");
    int s = std::system(cmd.c_str());
    r.status = WIFEXITED(s) ? WEXITSTATUS(s) : -1;
    r.out = slurp(out);
    r.err = slurp(err);
    return r;
  }
};

TEST_F(IncludeCli, FlattensToStandardOutput) {
  auto r = run("-I inc shaders/main.frag");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("float b() { return 2.0; }"));
  EXPECT_THAT(r.out, HasSubstr("//   3  b.glsl\n"));
  EXPECT_EQ(r.out.rfind("#version 330 core\n", 0), 0u);
}

TEST_F(IncludeCli, TheLibraryIsAlwaysARoot) {
  write(dir / "lib.frag", "#include \"shadebook/preprocess_fixture_absent.glsl\"\n");
  auto r = run("lib.frag");
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.err, HasSubstr("searched: "));
  EXPECT_THAT(r.err, HasSubstr("/glsl/shadebook/preprocess_fixture_absent.glsl"));
}

TEST_F(IncludeCli, ReadsStandardInput) {
  write(dir / "in.frag", "#include <b.glsl>\n");
  auto r = run("-I inc -", (dir / "in.frag").string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("float b()"));
}

TEST_F(IncludeCli, WritesTheOutputAtomicallyAndLeavesItAloneOnFailure) {
  ASSERT_EQ(run("-I inc -o out.frag shaders/main.frag").status, 0);
  const std::string good = slurp(dir / "out.frag");
  EXPECT_THAT(good, HasSubstr("float a()"));
  write(dir / "inc/b.glsl", "#pragma once\n#include \"missing.glsl\"\n");
  auto r = run("-I inc -o out.frag shaders/main.frag");
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.err, HasSubstr("inc/b.glsl:2:1: error: cannot find 'missing.glsl'"));
  EXPECT_THAT(r.err, HasSubstr("note: included from shaders/common/a.glsl:3"));
  EXPECT_THAT(r.err, HasSubstr("note: included from shaders/main.frag:3"));
  EXPECT_EQ(slurp(dir / "out.frag"), good);
  for (const auto& e : fs::directory_iterator(dir)) EXPECT_THAT(e.path().filename().string(), Not(HasSubstr(".tmp.")));
}

// Outputs in folders that do not exist yet: the folders are made, and said on stderr; an input
// with errors makes none; a file in the way is an error that names it.
TEST_F(IncludeCli, AnOutputInAFolderThatDoesNotExistIsMadeAndSaid) {
  auto r = run("-I inc -o new/dir/out.frag --map maps/out.json -MD -MF deps/out.d shaders/main.frag");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(slurp(dir / "new/dir/out.frag"), HasSubstr("float a()"));
  EXPECT_TRUE(fs::is_regular_file(dir / "maps/out.json"));
  EXPECT_TRUE(fs::is_regular_file(dir / "deps/out.d"));
  EXPECT_THAT(r.err, HasSubstr("shadebook include: created folder 'new/dir'\n"));
  EXPECT_THAT(r.err, HasSubstr("shadebook include: created folder 'maps'\n"));
  EXPECT_THAT(r.err, HasSubstr("shadebook include: created folder 'deps'\n"));
  auto again = run("-I inc -o new/dir/out.frag shaders/main.frag");  // there now: nothing said
  EXPECT_EQ(again.status, 0);
  EXPECT_THAT(again.err, Not(HasSubstr("created folder")));
  write(dir / "bad.frag", "#include \"missing.glsl\"\n");
  auto bad = run("-o nowhere/out.frag bad.frag");
  EXPECT_EQ(bad.status, 1);
  EXPECT_FALSE(fs::exists(dir / "nowhere"));
  write(dir / "afile", "x");
  auto blocked = run("-I inc -o afile/out.frag shaders/main.frag");
  EXPECT_EQ(blocked.status, 1);
  EXPECT_THAT(blocked.err, HasSubstr("cannot write 'afile/out.frag': cannot create folder 'afile': a file is in the way"));
  auto many = run("-I inc --out-dir flat/tree shaders/main.frag");
  ASSERT_EQ(many.status, 0) << many.err;
  EXPECT_THAT(many.err, HasSubstr("shadebook include: created folder 'flat/tree/shaders'\n"));
  EXPECT_TRUE(fs::is_regular_file(dir / "flat/tree/shaders/main.frag"));
}

TEST_F(IncludeCli, UnknownOptionsAreUsageErrors) {
  auto r = run("--frobnicate shaders/main.frag");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("unknown option '--frobnicate'"));
  EXPECT_EQ(run("--target gl999 shaders/main.frag").status, 2);
  EXPECT_EQ(run("--lines sometimes shaders/main.frag").status, 2);
  EXPECT_EQ(run("").status, 2);
  EXPECT_EQ(run("-MD shaders/main.frag").status, 2);
  EXPECT_EQ(run("--emit cpp shaders/main.frag").status, 2);
  EXPECT_EQ(run("--emit cpp --symbol 9lives shaders/main.frag").status, 2);
  EXPECT_EQ(run("a.frag b.frag").status, 2);
  EXPECT_EQ(run("-D GL_FOO shaders/main.frag").status, 2);
}

TEST_F(IncludeCli, HelpExitsZero) {
  auto r = run("--help");
  EXPECT_EQ(r.status, 0);
  EXPECT_THAT(r.out, HasSubstr("usage: shadebook include"));
}

TEST_F(IncludeCli, DepfilesListEveryFileRead) {
  ASSERT_EQ(run("-I inc -o out.frag -MD shaders/main.frag").status, 0);
  const std::string d = slurp(dir / "out.frag.d");
  const std::string root = fs::canonical(dir).string();
  EXPECT_EQ(d, "out.frag: \\\n  " + root + "/shaders/main.frag \\\n  " + root + "/shaders/common/a.glsl \\\n  " + root +
                   "/inc/b.glsl\n");
  ASSERT_EQ(run("-I inc -o out.frag -MD -MF deps/x.d -MT 'my target' shaders/main.frag").status, 0);  // makes deps/
  EXPECT_EQ(slurp(dir / "deps/x.d").rfind("my\\ target: \\\n", 0), 0u);
}

TEST_F(IncludeCli, TargetsDefinesAndLineModes) {
  auto r = run("-I inc --target gl330 -D QUALITY=3 -DFAST --lines google shaders/main.frag");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.rfind("#version 330 core\n#extension GL_GOOGLE_cpp_style_line_directive : require\n#define QUALITY 3\n#define FAST 1\n", 0), 0u) << r.out;
  EXPECT_THAT(r.out, HasSubstr("#line 1 \"b.glsl\""));
  auto n = run("-I inc --lines none shaders/main.frag");
  ASSERT_EQ(n.status, 0);
  EXPECT_THAT(n.out, Not(HasSubstr("#line")));
  auto bad = run("-I inc --target es300 shaders/main.frag");
  EXPECT_EQ(bad.status, 1);
  EXPECT_THAT(bad.err, HasSubstr("shaders/main.frag:1:1: error: the file says '#version 330 core' but --target es300"));
}

TEST_F(IncludeCli, MapJsonNamesTheSources) {
  ASSERT_EQ(run("-I inc --map out.json -o out.frag shaders/main.frag").status, 0);
  const std::string j = slurp(dir / "out.json");
  EXPECT_THAT(j, HasSubstr("\"name\": \"common/a.glsl\""));
  EXPECT_THAT(j, HasSubstr("\"path\": \"inc/b.glsl\""));
}

TEST_F(IncludeCli, ManyInputsToAnOutputFolder) {
  write(dir / "shaders/other.vert", "#include \"common/a.glsl\"\n");
  auto r = run("-I inc --out-dir out -MD shaders/main.frag shaders/other.vert");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(slurp(dir / "out/shaders/main.frag"), HasSubstr("float a()"));
  EXPECT_THAT(slurp(dir / "out/shaders/other.vert"), HasSubstr("float b()"));
  EXPECT_THAT(slurp(dir / "out/shaders/other.vert.d"), HasSubstr("inc/b.glsl"));
}

TEST_F(IncludeCli, EmitsACppHeader) {
  auto r = run("-I inc --emit cpp --symbol my::shaders::lit shaders/main.frag");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("namespace my::shaders {"));
  EXPECT_THAT(r.out, HasSubstr("inline constexpr std::string_view lit ="));
}

// The header generated at build time (tests/tools/cli/CMakeLists.txt) compiles and holds exactly
// what the preprocessor produces for the same input.
TEST(IncludeCppEmit, TheGeneratedHeaderHoldsTheFlattenedShader) {
  shadebook::pp::FileSystemHost host;
  shadebook::pp::Options o;
  o.include_dirs = {SHADEBOOK_SOURCE_DIR "/tests/tools/cli/data", shadebook::pp::library_glsl_dir()};
  shadebook::pp::Preprocessor p(host, o);
  auto r = p.run(SHADEBOOK_SOURCE_DIR "/tests/tools/cli/data/embed.frag");
  ASSERT_TRUE(r.ok);
  // Display names differ (the build ran elsewhere); compare the shader without the source table.
  auto strip = [](std::string_view s) {
    std::string out;
    std::size_t i = 0;
    while (i < s.size()) {
      std::size_t nl = s.find('\n', i);
      std::string_view line = s.substr(i, nl == std::string_view::npos ? std::string_view::npos : nl - i + 1);
      if (line.rfind("//   ", 0) != 0) out.append(line);
      i = nl == std::string_view::npos ? s.size() : nl + 1;
    }
    return out;
  };
  EXPECT_EQ(strip(test_data::embed_frag), strip(r.text));
  EXPECT_THAT(std::string(test_data::embed_frag), HasSubstr("raw )\" delimiters"));
}

}  // namespace

namespace {
// Writing "atomically" to a device must write into it, not rename a file over it: -o /dev/null
// once replaced the machine's /dev/null with a regular file.
TEST_F(IncludeCli, OutputToADeviceWritesIntoIt) {
  auto r = run("-I inc -o /dev/null -MD -MF /dev/null shaders/main.frag");
  ASSERT_EQ(r.status, 0) << r.err;
  struct stat st {};
  ASSERT_EQ(::stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode)) << "/dev/null is no longer a character device";
}
}  // namespace
