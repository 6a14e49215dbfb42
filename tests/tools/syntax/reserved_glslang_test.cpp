// tests/tools/syntax/reserved_glslang_test.cpp: the reserved-word table (tools/syntax's
// reserved_word, reserved_in) against glslang itself: every word of the table, in every GLSL and
// ESSL version, declared as `float WORD;` in a vertex shader (which needs no precision) and
// compiled by glslang in-process (as tools/validate does). glslang rejects the declaration
// exactly where the table says the word is reserved, but for the pairs of kStricter: words the
// specifications reserve in versions where glslang lets them pass as names, which the table keeps
// reserved (a name that one compiler takes and the spec forbids is not portable). The other way
// round, a word the table leaves free and glslang rejects, is never allowed: that name would not
// compile.
#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <set>
#include <string>

#include "shadebook/syntax/reserved_table.hpp"
#include "shadebook/syntax/syntax.hpp"

namespace {

using shadebook::syntax::reserved_in;
using shadebook::syntax::reserved_words;

struct Version {
  int number;
  bool es;
};
const Version kVersions[] = {{110, false}, {120, false}, {130, false}, {140, false}, {150, false}, {330, false},
                             {400, false}, {410, false}, {420, false}, {430, false}, {440, false}, {450, false},
                             {460, false}, {100, true},  {300, true},  {310, true},  {320, true}};

// "#version 100" is ESSL 1.00 (it takes no profile); "300 es" and later say es.
std::string version_name(const Version& v) { return std::to_string(v.number) + (v.es && v.number > 100 ? " es" : ""); }

// Whether glslang accepts `float WORD;` (and an empty main) in that version.
bool glslang_accepts(const std::string& word, const Version& v, std::string& log) {
  const std::string text = "#version " + version_name(v) + "\nfloat " + word + ";\nvoid main() {}\n";
  glslang::TShader sh(EShLangVertex);
  const char* s = text.c_str();
  sh.setStrings(&s, 1);
  const bool ok = sh.parse(GetDefaultResources(), 100, false, EShMsgDefault);
  log = sh.getInfoLog();
  return ok;
}

// Reserved by the table, accepted by glslang 12, each with the spec's reason.
bool stricter(std::string_view w, const Version& v) {
  const int n = v.number;
  // GLSL 1.10-1.30 and ESSL 1.00 reserve it; from 1.40 / 3.00 glslang reads it as a layout name.
  if (w == "packed") return v.es ? n >= 300 : n >= 140;
  // Reserved from GLSL 1.30 and ESSL 3.00; glslang reads it as a layout name everywhere.
  if (w == "row_major") return v.es ? n >= 300 : n >= 130;
  // GLSL 1.30's keyword; glslang makes it one from 1.40.
  if (w == "layout") return !v.es && n == 130;
  // GLSL 1.20 reserves the precision qualifiers; glslang makes them keywords from 1.30.
  if (w == "precision" || w == "lowp" || w == "mediump" || w == "highp") return !v.es && n == 120;
  return false;
}

struct Glslang : ::testing::Test {
  static void SetUpTestSuite() { glslang::InitializeProcess(); }
  static void TearDownTestSuite() { glslang::FinalizeProcess(); }
};

TEST_F(Glslang, EveryReservedWordInEveryVersion) {
  const auto words = reserved_words();
  ASSERT_GT(words.size(), 70u);
  int compared = 0;
  // The same declaration with a name no version reserves compiles in each: a rejection below is
  // about the word, not the shader around it.
  for (const Version& v : kVersions) {
    std::string log;
    ASSERT_TRUE(glslang_accepts("sb_light", v, log)) << version_name(v) << ": " << log;
  }
  for (std::string_view w : words)
    for (const Version& v : kVersions) {
      std::string log;
      const bool accepted = glslang_accepts(std::string(w), v, log);
      const bool reserved = reserved_in(w, v.number, v.es);
      ++compared;
      if (stricter(w, v)) {
        EXPECT_TRUE(reserved && accepted) << "'" << w << "' in GLSL " << version_name(v)
                                          << " is listed as reserved by the table and accepted by glslang; it is not: " << log;
        continue;
      }
      EXPECT_EQ(reserved, !accepted) << "MISMATCH '" << w << "' in GLSL " << version_name(v) << ": the table says "
                                     << (reserved ? "reserved" : "free") << ", glslang " << (accepted ? "accepts it" : "rejects it")
                                     << (accepted ? "" : ": " + log.substr(0, log.find('\n')));
    }
  std::printf("%d word x version pairs compared with glslang\n", compared);
}

// The comparison can fail: glslang rejects a word the table has, and accepts one it does not.
TEST_F(Glslang, TheComparisonIsNotVacuous) {
  std::string log;
  EXPECT_FALSE(glslang_accepts("sample", {450, false}, log));
  EXPECT_TRUE(glslang_accepts("sample", {330, false}, log)) << log;
  EXPECT_TRUE(glslang_accepts("sb_light", {450, false}, log)) << log;
}

}  // namespace
