// tests/docs/readme_export_test.cpp: the export examples of docs/export.md run as written: each
// `<!-- example:NAME -->` section's commands run with the built program, and what a plain GL or
// GLSL ES shader would compile from their output compiles (glslang, through shadebook validate's
// own setup); the banner shown is the program's (its commit masked); the CMake call is the one
// tests/install builds. The three.js examples (README.md, docs/engines.md) are run by the real
// three.js in tests/docs/threejs_test.cpp.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "../tools/validate/support.hpp"
#include "examples.hpp"
#include "shadebook/syntax/syntax.hpp"
#include "shadebook/validate/validate.hpp"

namespace sv = shadebook::validate;
namespace pp = shadebook::pp;
using ::testing::HasSubstr;
using ::testing::Not;

namespace {

// The fenced blocks of each example section of docs/export.md.
std::map<std::string, std::map<std::string, std::string>> examples() {
  return sbtest::examples(sbtest::slurp(SHADEBOOK_SOURCE_DIR "/docs/export.md"));
}

// Runs each line of a sh block in `dir`, "tools/shadebook" being the program built here.

std::string mask_commit(std::string s) {
  // A build from a git checkout names its commit; one from a copy without .git (CI's private copy) says "unknown".
  return std::regex_replace(s, std::regex("commit ([0-9a-f]{12}(, with glsl/ changed)?|unknown)"), "commit C");
}

class ReadmeExport : public ::testing::Test {
 protected:
  // One folder per test: ctest runs the tests of a fixture in parallel.
  sbtest::Scratch s{std::string("readme_export_") + ::testing::UnitTest::GetInstance()->current_test_info()->name()};
  const std::map<std::string, std::map<std::string, std::string>> ex = examples();
};

TEST_F(ReadmeExport, EveryExampleIsThere) {
  for (const char* name : {"include-file", "gl330", "banner", "cmake"}) EXPECT_TRUE(ex.count(name)) << name;
}

TEST_F(ReadmeExport, AnEngineIncludeFileIsEs300FunctionsUnderTheProjectPrefix) {
  sbtest::run_commands(ex.at("include-file").at("sh"), s.dir.string());
  const std::string text = sbtest::slurp(s.path("mygame_curves.glsl"));
  EXPECT_THAT(text, HasSubstr("float mygame_smoothstep("));
  EXPECT_THAT(text, HasSubstr("vec3 mygame_catmullRom("));
  for (const auto& t : shadebook::syntax::tokenize(text)) {
    if (t.kind == shadebook::syntax::TokenKind::identifier) {
      EXPECT_NE(t.text(text).substr(0, 3), "sb_") << t.text(text);
    }
  }
  sv::Check c = sv::check_text(text, pp::Target::es300, "mygame_curves.glsl");
  EXPECT_TRUE(c.passed) << (c.diagnostics.empty() ? "" : pp::format(c.diagnostics[0]));
}

TEST_F(ReadmeExport, PlainGl330ShaderCompiles) {
  const auto& e = ex.at("gl330");
  s.write("lit_main.frag", e.at("glsl"));
  sbtest::run_commands(e.at("sh"), s.dir.string());
  const std::string lit = sbtest::slurp(s.path("lit.frag"));
  EXPECT_EQ(lit.rfind("#version 330 core\n", 0), 0u);
  auto r = sbtest::shadebook("validate --no-lint lit.frag", s.dir.string());
  EXPECT_EQ(r.rc, 0) << r.out << r.err;
}

TEST_F(ReadmeExport, TheBannerShownIsTheProgramsBanner) {
  auto r = sbtest::shadebook("export --target gl330 'sb_lerp(float,float,float)'", s.dir.string());
  ASSERT_EQ(r.rc, 0) << r.err;
  std::string banner;
  std::istringstream lines(r.out);
  for (std::string l; std::getline(lines, l) && !l.empty();) banner += l + "\n";
  EXPECT_EQ(mask_commit(ex.at("banner").at("glsl")), mask_commit(banner))
      << "docs/export.md's banner is out of date: paste the first lines of: tools/shadebook export --target gl330 "
         "'sb_lerp(float,float,float)'";
}

TEST_F(ReadmeExport, TheCmakeCallIsTheOneTheInstallTestBuilds) {
  const std::string consumer = sbtest::slurp(SHADEBOOK_SOURCE_DIR "/tests/install/consumer/CMakeLists.txt");
  EXPECT_THAT(consumer, HasSubstr(ex.at("cmake").at("cmake")));
}

}  // namespace
