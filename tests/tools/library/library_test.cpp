// tests/tools/library/library_test.cpp: the library model's reading of a header contract, and the
// errors a contract that does not parse gets (each names its file and line and what to write).
#include "shadebook/library/library.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace shadebook::library {
namespace {

using ::testing::HasSubstr;

// A good file; each test below breaks one line of it.
const char* const kGood = R"(/* shadebook/x/y.glsl: test.
 * use:      float sb_scale(float x, float k)
 * targets:  gl110 gl330 es300
 * domain:   sb_scale: x [-10, 10]; k [0.5, 4]
 * edges:    sb_scale: x = 0; x = -k
 * ops:      sb_scale: mul 1, add 1
 * summary:  sb_scale: x times k, plus one
 */
float sb_scale(float x, float k) { return x * k + 1.0; }
)";

std::string with(std::string_view from, std::string_view to) {
  std::string t = kGood;
  t.replace(t.find(from), from.size(), to);
  return t;
}

std::string errors_of(const std::string& text, const Options& o = {}) {
  std::string all;
  for (const auto& e : parse_library_file(text, "shadebook/x/y.glsl", o).errors) all += e + "\n";
  return all;
}

TEST(Library, ReadsAGoodContract) {
  LibraryFile f = parse_library_file(kGood, "shadebook/x/y.glsl");
  EXPECT_TRUE(f.errors.empty()) << errors_of(kGood);
  ASSERT_EQ(f.functions.size(), 1u);
  const Contract& c = f.functions[0].contract;
  EXPECT_EQ(c.domain.at("k").lo, 0.5);
  ASSERT_EQ(c.ops.size(), 2u);
  EXPECT_EQ(c.ops[1].name, "add");
  EXPECT_EQ(c.edges.size(), 2u);
  EXPECT_EQ(c.summary, "x times k, plus one");
  EXPECT_EQ(c.targets.size(), 3u);
}

TEST(Library, AnUnknownKeyIsAnErrorThatSuggestsTheKey) {
  const std::string e = errors_of(with(" * domain:   sb_scale:", " * domian:   sb_scale:"));
  EXPECT_THAT(e, HasSubstr("shadebook/x/y.glsl:4: error: unknown header key 'domian'; did you mean 'domain'?"));
  EXPECT_THAT(e, HasSubstr("docs/contract.md"));
  EXPECT_THAT(errors_of(with(" * summary:", " * frobnicate:")), HasSubstr(":7: error: unknown header key 'frobnicate'; the keys are use, "));
}

TEST(Library, AnOpTheBudgetModelDoesNotKnowIsAnError) {
  const std::string e = errors_of(with("mul 1, add 1", "mul 1, fma 1"));
  EXPECT_THAT(e, HasSubstr("shadebook/x/y.glsl:6: error: op 'fma' is not in the budget model; write one of add, sub, mul"));
  EXPECT_THAT(e, HasSubstr(", exp2 or pow (docs/contract.md)"));
}

TEST(Library, AFunctionWithoutAnOpsLineIsAnError) {
  const std::string e = errors_of(with(" * ops:      sb_scale: mul 1, add 1\n", ""));
  EXPECT_THAT(e, HasSubstr("shadebook/x/y.glsl:8: error: sb_scale has no ops line; write ' * ops: sb_scale: NAME COUNT, ...'"));
  // An empty list is a line: the function is exact (copies and sign flips).
  EXPECT_EQ(errors_of(with("mul 1, add 1", "")), "");
}

TEST(Library, ADomainThatDoesNotParseIsAnError) {
  EXPECT_THAT(errors_of(with("k [0.5, 4]", "k [4, 0.5]")),
              HasSubstr(":4: error: domain entry 'k [4, 0.5]': expected [lo, hi], unit, unitquat, rotation, rigid or any"));
  EXPECT_THAT(errors_of(with("k [0.5, 4]", "k")), HasSubstr(":4: error: domain entry 'k' has no spec; write 'PARAM [lo, hi]'"));
  EXPECT_THAT(errors_of(with("sb_scale: x [-10, 10]", "x [-10, 10]")), HasSubstr(":4: error: domain: expected 'sb_name: ...'"));
}

TEST(Library, AnUnknownTargetAndAContractForNoFunctionAreErrors) {
  EXPECT_THAT(errors_of(with("gl110 gl330", "gl110 gl333")), HasSubstr(":3: error: unknown target 'gl333'"));
  EXPECT_THAT(errors_of(with(" * summary:  sb_scale:", " * summary:  sb_scael:")),
              HasSubstr(":7: error: contract for 'sb_scael', which the file does not define"));
}

TEST(Library, AUserPrefixNamesTheLibrarysOwnFunctions) {
  std::string t = kGood;
  for (std::size_t p; (p = t.find("sb_scale")) != std::string::npos;) t.replace(p, 8, "tm_scale");
  Options o;
  o.prefix = "tm_";
  LibraryFile f = parse_library_file(t, "tm/y.glsl", o);
  EXPECT_TRUE(f.errors.empty()) << errors_of(t, o);
  ASSERT_EQ(f.functions.size(), 1u);
  EXPECT_EQ(f.functions[0].contract.ops.size(), 2u);
  EXPECT_TRUE(public_name("tm_scale", "tm_"));
  EXPECT_FALSE(public_name("tm_scale_helper", "tm_"));
  EXPECT_FALSE(public_name("sb_scale", "tm_"));
  // Under shadebook's own prefix the same file declares nothing public, and its contract names
  // no function of it.
  EXPECT_TRUE(parse_library_file(t, "tm/y.glsl").functions.empty());
}

TEST(Library, TwoFilesDefiningTheSameOverloadAreAnError) {
  namespace fs = std::filesystem;
  const fs::path root = fs::path(SHADEBOOK_BINARY_DIR) / "test-scratch" / "library-twice";
  fs::remove_all(root);
  fs::create_directories(root / "shadebook" / "x");
  for (const char* name : {"y.glsl", "z.glsl"}) std::ofstream(root / "shadebook" / "x" / name) << kGood;
  Library lib = scan_library(root.string());
  ASSERT_EQ(lib.errors().size(), 1u);
  EXPECT_EQ(lib.errors()[0],
            "shadebook/x/z.glsl:9: error: sb_scale(float,float) is defined in shadebook/x/y.glsl:9 too; keep one "
            "definition (rename this overload, or #include \"shadebook/x/y.glsl\" instead)");
  // Another overload of the same name is not a second definition.
  std::ofstream(root / "shadebook" / "x" / "z.glsl") << with("float sb_scale(float x, float k) {", "vec2 sb_scale(vec2 x, float k) {");
  EXPECT_TRUE(scan_library(root.string()).errors().empty());
  fs::remove_all(root);
}

TEST(Library, TheBudgetModelKnowsEveryOpItNames) {
  for (std::string_view n : op_names()) EXPECT_TRUE(op_cost(n).has_value()) << n;
  EXPECT_EQ(op_cost("div")->roundings, 5);
  EXPECT_EQ(op_cost("max")->kind, OpCost::Kind::exact);
  EXPECT_FALSE(op_cost("fma").has_value());
}

}  // namespace
}  // namespace shadebook::library
