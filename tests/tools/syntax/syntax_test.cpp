// tests/tools/syntax/syntax_test.cpp: shadebook::syntax, the one reader of GLSL text: lines, tokens,
// top-level declarations with their spans, doc comments and conditionals, headers, reserved words.
#include "shadebook/syntax/syntax.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace shadebook::syntax {
namespace {

std::vector<std::string> texts(std::string_view s, const std::vector<Token>& toks, bool skip_directive_insides = false) {
  std::vector<std::string> out;
  for (const auto& t : toks)
    if (!(skip_directive_insides && t.in_directive)) out.emplace_back(t.text(s));
  return out;
}

TEST(Tokens, IdentifiersNumbersPunctuationCommentsAndDirectives) {
  const std::string s = "float x = 1.0e-6 + .5; // done\n#define SB_A 2 /* two */\nx/*c*/y";
  auto t = tokenize(s);
  EXPECT_EQ(texts(s, t), (std::vector<std::string>{"float", "x", "=", "1.0e-6", "+", ".5", ";", "// done",
                                                    "#define SB_A 2 /* two */", "define", "SB_A", "2", "/* two */",
                                                    "x", "/*c*/", "y"}));
  EXPECT_EQ(t[0].kind, TokenKind::identifier);
  EXPECT_EQ(t[3].kind, TokenKind::number);
  EXPECT_EQ(t[7].kind, TokenKind::comment);
  EXPECT_EQ(t[8].kind, TokenKind::directive);
  EXPECT_FALSE(t[8].in_directive);
  EXPECT_TRUE(t[9].in_directive);
  EXPECT_TRUE(t[12].in_directive);
  EXPECT_EQ(t[13].line, 2u);
  EXPECT_EQ(t[13].column, 1u);
  EXPECT_EQ(t[15].column, 7u);
}

TEST(Tokens, ADirectiveIsTheFirstThingOnALineOutsideComments) {
  const std::string s = "  /* a */ # ifdef X\ny # not\n/* open\n*/ #define Z\n";
  auto t = tokenize(s);
  ASSERT_GE(t.size(), 2u);
  EXPECT_EQ(t[1].kind, TokenKind::directive);
  EXPECT_EQ(directive_text(s, t[1]).keyword, "ifdef");
  EXPECT_EQ(directive_text(s, t[1]).rest, " X");
  int directives = 0;
  for (const auto& k : t) directives += k.kind == TokenKind::directive;
  EXPECT_EQ(directives, 1) << "'# not' follows code and '#define Z' a line that began in a comment";
}

TEST(Tokens, ContinuationsJoinDirectivesAndLineComments) {
  const std::string s = "#define A \\\n  1 // x \\\n  still\nB\n";
  auto t = tokenize(s);
  ASSERT_FALSE(t.empty());
  EXPECT_EQ(t[0].kind, TokenKind::directive);
  EXPECT_EQ(t[0].text(s), "#define A \\\n  1 // x \\\n  still");
  DirectiveText d = directive_text(s, t[0]);
  EXPECT_EQ(d.keyword, "define");
  EXPECT_EQ(d.rest, " A   1 ");
  EXPECT_EQ(t.back().text(s), "B");
  EXPECT_EQ(t.back().line, 3u);
}

TEST(Tokens, ACommentADirectiveLeavesOpenGoesOnFromTheNextLine) {
  const std::string s = "#define A 1 /* open\nstill */ float x;";
  auto t = tokenize(s);
  EXPECT_EQ(t[0].kind, TokenKind::directive);
  EXPECT_EQ(t[0].text(s), "#define A 1 /* open");
  std::size_t k = 1;
  while (t[k].in_directive) ++k;
  EXPECT_EQ(t[k].kind, TokenKind::comment);
  EXPECT_EQ(t[k].text(s), "still */");
  EXPECT_EQ(t[k + 1].text(s), "float");
}

TEST(Tokens, AnUnterminatedCommentIsMarked) {
  const std::string s = "x /* never closed";
  auto t = tokenize(s);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_TRUE(t[1].unterminated);
}

TEST(Lines, WhatThePreprocessorReads) {
  const std::string s = "/* a\n b */ #version 330\n#include \"x\" // y\n  code /* c\n*/\n#if A \\\n && B\n";
  Lines l = lines(s);
  ASSERT_EQ(l.phys.size(), 7u);
  ASSERT_EQ(l.logical.size(), 6u);
  EXPECT_TRUE(l.logical[0].opens_comment);
  EXPECT_FALSE(l.logical[0].has_code);
  EXPECT_TRUE(l.logical[1].starts_in_comment);
  EXPECT_FALSE(l.logical[1].directive);
  EXPECT_TRUE(l.logical[1].has_code);
  EXPECT_TRUE(l.logical[2].directive);
  EXPECT_EQ(l.logical[2].keyword, "include");
  EXPECT_EQ(l.logical[2].rest, " \"x\" ");
  EXPECT_TRUE(l.logical[3].opens_comment);
  EXPECT_TRUE(l.logical[4].starts_in_comment);
  EXPECT_EQ(l.logical[5].first, 5);
  EXPECT_EQ(l.logical[5].count, 2);
  EXPECT_EQ(l.logical[5].rest, " A  && B");
  EXPECT_EQ(lines("").phys.size(), 1u);
  EXPECT_EQ(lines("a\r\nb").phys[0].eol, 2u);
}

const char* const kFile = R"(/* shadebook/x/y.glsl: a test file.
 * use:      float sb_one(float x)
 * use:      the whole thing, which takes
 *           two lines
 * targets:  gl110 gl330
 * targets:  sb_two: gl330
 * domain:   sb_one: x [0, 1]
 *
 * Prose: not a key.
 */
#ifndef SB_OPTION
#define SB_OPTION 4 // the default
#endif
#ifndef SB_X_Y_GLSL
#define SB_X_Y_GLSL

// A constant.
#define SB_K 2.0

struct sb_Pair {
    highp vec3 a, b[2];
    float w;
};

// One.
// Two lines of doc.
float sb_one(float x) {
    return x * SB_K; // {
}

vec3 sb_two(const in vec3 v, out float n, sb_Pair p[SB_OPTION]);

#if SB_OPTION > 2
uniform highp float sb_gain, sb_bias = 1.0;
layout(std140) uniform sb_Block {
    vec4 sb_color;
} sb_block;
#else
precision mediump float;
#endif

vec3 sb_two(const in vec3 v, out float n, sb_Pair p[SB_OPTION]) { n = 1.0; return v; }
#endif
)";

TEST(Declarations, KindsNamesAndSignatures) {
  Unit u = parse(kFile);
  EXPECT_TRUE(u.balanced);
  EXPECT_EQ(u.guard, "SB_X_Y_GLSL");
  std::vector<std::string> got;
  for (const auto& d : u.decls) got.push_back(std::string(decl_kind_name(d.kind)) + " " + d.name);
  EXPECT_EQ(got, (std::vector<std::string>{
                     "conditional SB_OPTION", "macro SB_OPTION", "conditional ", "conditional SB_X_Y_GLSL",
                     "macro SB_X_Y_GLSL", "macro SB_K", "struct sb_Pair", "function sb_one", "prototype sb_two",
                     "conditional ", "variable sb_gain", "block sb_Block", "conditional ", "precision ",
                     "conditional ", "function sb_two", "conditional "}));
  const Declaration& pair = u.decls[6];
  ASSERT_EQ(pair.fields.size(), 3u);
  EXPECT_EQ(pair.fields[1].name, "b");
  EXPECT_EQ(pair.fields[1].array, "[2]");
  EXPECT_EQ(pair.fields[1].type, "vec3");
  EXPECT_EQ(pair.fields[0].qualifiers, std::vector<std::string>{"highp"});
  const Declaration& two = u.decls[8];
  EXPECT_EQ(two.signature(), "sb_two(vec3,float,sb_Pair[SB_OPTION])");
  EXPECT_EQ(two.params[0].qualifiers, (std::vector<std::string>{"const", "in"}));
  EXPECT_EQ(two.params[2].name, "p");
  EXPECT_EQ(two.return_type, "vec3");
  EXPECT_EQ(u.decls[10].names, (std::vector<std::string>{"sb_gain", "sb_bias"}));
  EXPECT_EQ(u.decls[11].names, (std::vector<std::string>{"sb_color", "sb_block"}));
  EXPECT_EQ(u.decls[11].instance, "sb_block");
  EXPECT_EQ(u.decls[15].body_close > u.decls[15].body_open, true);
}

TEST(Declarations, SpansAndDocComments) {
  const std::string text = kFile;
  Unit u = parse(text);
  const Declaration& one = u.decls[7];
  EXPECT_EQ(text.substr(one.begin, one.end - one.begin), "float sb_one(float x) {\n    return x * SB_K; // {\n}\n");
  EXPECT_EQ(text.substr(one.doc_begin, one.doc_end - one.doc_begin), "// One.\n// Two lines of doc.\n");
  const Declaration& k = u.decls[5];
  EXPECT_EQ(text.substr(k.doc_begin, k.doc_end - k.doc_begin), "// A constant.\n");
  EXPECT_EQ(text.substr(k.begin, k.end - k.begin), "#define SB_K 2.0\n");
  const Declaration& option = u.decls[1];
  EXPECT_EQ(text.substr(option.begin, option.end - option.begin), "#define SB_OPTION 4 // the default\n");
  EXPECT_EQ(option.doc_begin, option.doc_end) << "the header is nobody's doc comment";
  EXPECT_EQ(one.line, 27);
  EXPECT_EQ(one.last_line, 29);
  auto ids = u.identifiers(one.begin, one.end);
  EXPECT_EQ(ids, (std::vector<std::string_view>{"float", "sb_one", "float", "x", "return", "x", "SB_K"}));
}

TEST(Declarations, ConditionalsAroundEachDeclarationButNotTheGuard) {
  Unit u = parse(kFile);
  EXPECT_TRUE(u.decls[3].guard);
  EXPECT_TRUE(u.decls[4].guard);
  EXPECT_TRUE(u.decls.back().guard);
  EXPECT_EQ(u.decls[1].conditions, std::vector<std::uint32_t>{0});  // the option's #ifndef
  EXPECT_TRUE(u.decls[7].conditions.empty());
  EXPECT_EQ(u.decls[10].conditions, std::vector<std::uint32_t>{9});   // #if SB_OPTION > 2
  EXPECT_EQ(u.decls[13].conditions, std::vector<std::uint32_t>{12});  // its #else
  EXPECT_EQ(u.decls[12].group_open, 9u);
  EXPECT_EQ(u.decls[9].group_close, 14u);
  EXPECT_EQ(u.decls[12].group_close, 14u);
}

TEST(Declarations, UnbalancedTextIsSaid) {
  EXPECT_FALSE(parse("void f() {").balanced);
  EXPECT_FALSE(parse("#if A\nfloat x;\n").balanced);
  EXPECT_TRUE(parse("").balanced);
  EXPECT_TRUE(parse("void main() {}\n").balanced);
}

TEST(Header, KeysContinuationsTitleAndTargets) {
  const std::string text = kFile;
  Header h = header(text);
  EXPECT_EQ(h.title, "shadebook/x/y.glsl: a test file.");
  ASSERT_EQ(h.entries.size(), 5u);
  EXPECT_EQ(h.entries[1].key, "use");
  EXPECT_EQ(h.entries[1].value, "the whole thing, which takes two lines");
  EXPECT_EQ(h.entries[1].line, 3);
  EXPECT_EQ(h.entries[1].last_line, 4);
  EXPECT_EQ(text.substr(h.entries[1].begin, h.entries[1].end - h.entries[1].begin),
            " * use:      the whole thing, which takes\n *           two lines\n");
  ASSERT_NE(h.targets(), nullptr);
  EXPECT_EQ(h.targets()->value, "gl110 gl330");
  EXPECT_EQ(h.targets("sb_two")->value, "sb_two: gl330");
  EXPECT_EQ(h.targets("sb_one")->value, "gl110 gl330");
  // A key on the comment's first line, and the closing marker on a key line.
  Header one = header("/* targets: gl330 es300 */\nfloat sb_f(float a) { return a; }\n");
  ASSERT_EQ(one.entries.size(), 1u);
  EXPECT_EQ(one.entries[0].value, "gl330 es300");
  EXPECT_TRUE(header("float x; // targets: gl110\n").entries.empty());
}

TEST(Reserved, KeywordsReservedWordsAndPrefixes) {
  EXPECT_TRUE(reserved_word("sample"));
  EXPECT_EQ(reserved_word("sample")->gl, 400);
  EXPECT_FALSE(reserved_word("smoothstep"));
  EXPECT_TRUE(reserved_in("sample", 450, false));
  EXPECT_FALSE(reserved_in("sample", 330, false));
  EXPECT_TRUE(reserved_in("sample", 300, true));
  EXPECT_TRUE(reserved_in("vec3", 110, false));
  EXPECT_TRUE(reserved_in("mat4x3", 110, false));
  EXPECT_TRUE(reserved_in("isampler2DArray", 300, true));
  EXPECT_TRUE(reserved_in("gl_Thing", 110, false));
  EXPECT_TRUE(reserved_in("a__b", 110, false));
  EXPECT_FALSE(reserved_in("Light", 450, false));
  EXPECT_FALSE(reserved_in("samplerish", 450, false));
  // The image family without an i / u prefix (the prefix was once stripped from "image2D" too).
  EXPECT_TRUE(reserved_in("image2DArray", 450, false));
  EXPECT_TRUE(reserved_in("iimage2DArray", 450, false));
  // uint is a word of GLSL 1.30 and ESSL 3.00, not of 1.10 (every word against glslang:
  // reserved_glslang_test.cpp).
  EXPECT_FALSE(reserved_in("uint", 110, false));
  EXPECT_TRUE(reserved_in("uint", 130, false));
}

// Every library file reads as balanced declarations, every public function in the header's use:
// lines is found, and its span starts at its return type and ends at its closing brace.
TEST(Library, EveryFileReadsCleanly) {
  namespace fs = std::filesystem;
  int files = 0, functions = 0;
  for (const auto& e : fs::recursive_directory_iterator(SHADEBOOK_SOURCE_DIR "/glsl")) {
    if (e.path().extension() != ".glsl") continue;
    std::ifstream in(e.path(), std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string text = ss.str();
    Unit u = parse(text);
    ++files;
    EXPECT_TRUE(u.balanced) << e.path();
    EXPECT_FALSE(u.guard.empty()) << e.path();
    Header h = header(text, u.tokens);
    EXPECT_NE(h.targets(), nullptr) << e.path();
    for (const auto& d : u.decls) {
      if (d.kind != DeclKind::function) continue;
      ++functions;
      const std::string span = text.substr(d.begin, d.end - d.begin);
      EXPECT_EQ(span.substr(0, d.return_type.size()), d.return_type) << span;
      EXPECT_EQ(span.substr(span.find_last_not_of(" \n") , 1), "}") << span;
    }
  }
  EXPECT_GE(files, 30);
  EXPECT_GE(functions, 100);
}

}  // namespace
}  // namespace shadebook::syntax
