// Tests of tools/preprocess through an in-memory tree: what it flattens, and every bad input.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "shadebook/preprocess/preprocess.hpp"

namespace pp = shadebook::pp;
using ::testing::HasSubstr;
using ::testing::Not;

namespace {

struct Tree {
  pp::MemoryHost host;
  pp::Options options;
  Tree() {
    options.include_dirs = {"/lib"};
    options.source_table = false;
    host.add("/lib/README", "the library root exists");
  }
  std::vector<pp::Diagnostic> error_list() const {
    std::vector<pp::Diagnostic> e;
    for (const auto& d : host.diagnostics)
      if (d.severity == pp::Severity::error) e.push_back(d);
    return e;
  }
  pp::Result run(const std::string& path) {
    pp::Preprocessor p(host, options);
    return p.run(path);
  }
  std::string errors() const {
    std::string s;
    for (const auto& d : host.diagnostics) s += pp::format(d);
    return s;
  }
};

// The first error diagnostic.
const pp::Diagnostic& first_error(const Tree& t) {
  for (const auto& d : t.host.diagnostics)
    if (d.severity == pp::Severity::error) return d;
  static pp::Diagnostic none;
  ADD_FAILURE() << "no error reported";
  return none;
}

TEST(Preprocess, FlattensAndMarksEveryFileWithLineDirectives) {
  Tree t;
  t.host.add("/src/main.frag", "#version 330 core\nout vec4 c;\n#include \"a.glsl\"\nvoid main() { c = vec4(f()); }\n");
  t.host.add("/src/a.glsl", "float f() { return 1.0; }\n");
  auto r = t.run("/src/main.frag");
  ASSERT_TRUE(r.ok) << t.errors();
  EXPECT_EQ(r.text,
            "#version 330 core\n"
            "out vec4 c;\n"
            "#line 1 2\n"
            "float f() { return 1.0; }\n"
            "#line 4 1\n"
            "void main() { c = vec4(f()); }\n");
  EXPECT_EQ(r.map.sources.size(), 3u);
  EXPECT_EQ(r.map.sources[2].name, "a.glsl");
}

TEST(Preprocess, LineDirectivesFollowTheVersionsSemantics) {
  // Before GLSL 3.30, "#line N" names the directive's own line, so the next line is N + 1.
  Tree t;
  t.host.add("/src/main.vert", "#version 120\n#include \"a.glsl\"\nvoid main() {}\n");
  t.host.add("/src/a.glsl", "float f() { return 1.0; }\n");
  auto r = t.run("/src/main.vert");
  ASSERT_TRUE(r.ok) << t.errors();
  EXPECT_THAT(r.text, HasSubstr("#line 0 2\nfloat f()"));
  EXPECT_THAT(r.text, HasSubstr("#line 2 1\nvoid main()"));
}

TEST(Preprocess, QuotedIncludesLookBesideTheIncluderFirstAngledOnlyInRoots) {
  Tree t;
  t.host.add("/src/main.frag", "#include \"x.glsl\"\n#include <y.glsl>\n");
  t.host.add("/src/x.glsl", "// x beside\n");
  t.host.add("/lib/x.glsl", "// x in lib\n");
  t.host.add("/src/y.glsl", "// y beside\n");
  t.host.add("/lib/y.glsl", "// y in lib\n");
  auto r = t.run("/src/main.frag");
  ASSERT_TRUE(r.ok) << t.errors();
  EXPECT_THAT(r.text, HasSubstr("// x beside"));
  EXPECT_THAT(r.text, Not(HasSubstr("// x in lib")));
  EXPECT_THAT(r.text, HasSubstr("// y in lib"));
  EXPECT_THAT(r.text, Not(HasSubstr("// y beside")));
}

// glslang's own include test writes `#include "inc2\bar.h"`: '\' separates folders, beside the
// includer and in the roots, and the file is the same file as with '/' (included once).
TEST(Preprocess, BackslashesInIncludeNamesSeparateFolders) {
  Tree t;
  t.host.add("/src/main.frag",
             "#include \"inc2\\bar.h\"\n#include <deep\\er\\x.glsl>\n#include \"inc2/bar.h\"\nvoid main() {}\n");
  t.host.add("/src/inc2/bar.h", "#pragma once\nfloat bar() { return 1.0; }\n");
  t.host.add("/lib/deep/er/x.glsl", "// x in lib\n");
  auto r = t.run("/src/main.frag");
  ASSERT_TRUE(r.ok) << t.errors();
  EXPECT_THAT(r.text, HasSubstr("float bar() { return 1.0; }"));
  EXPECT_EQ(r.text.find("float bar()"), r.text.rfind("float bar()"));  // once
  EXPECT_THAT(r.text, HasSubstr("// x in lib"));
  EXPECT_THAT(r.dependencies, ::testing::Contains("/src/inc2/bar.h"));
  // A name that is not there is quoted as written.
  Tree u;
  u.host.add("/src/main.frag", "#include \"inc2\\nope.h\"\n");
  EXPECT_FALSE(u.run("/src/main.frag").ok);
  EXPECT_EQ(first_error(u).message, "cannot find 'inc2\\nope.h'");
  EXPECT_THAT(u.errors(), HasSubstr("searched: /src/inc2/nope.h"));
}

TEST(Preprocess, RootsAreSearchedInOrder) {
  Tree t;
  t.options.include_dirs = {"/first", "/second"};
  t.host.add("/src/main.frag", "#include <z.glsl>\n");
  t.host.add("/first/z.glsl", "// first\n");
  t.host.add("/second/z.glsl", "// second\n");
  auto r = t.run("/src/main.frag");
  ASSERT_TRUE(r.ok) << t.errors();
  EXPECT_THAT(r.text, HasSubstr("// first"));
  EXPECT_THAT(r.text, Not(HasSubstr("// second")));
}

TEST(Preprocess, GuardedAndPragmaOnceFilesAreIncludedOnceByCanonicalPath) {
  Tree t;
  t.host.add("/src/main.frag",
             "#include \"g.glsl\"\n#include \"sub/../g.glsl\"\n#include \"o.glsl\"\n#include \"./o.glsl\"\n");
  t.host.add("/src/sub/keep", "");
  t.host.add("/src/g.glsl", "// a comment first\n#ifndef G_GLSL\n#define G_GLSL\nfloat g;\n#endif // G_GLSL\n");
  t.host.add("/src/o.glsl", "#pragma once\nfloat o;\n");
  auto r = t.run("/src/main.frag");
  ASSERT_TRUE(r.ok) << t.errors();
  auto count = [&](const std::string& s) {
    std::size_t n = 0;
    for (std::size_t i = r.text.find(s); i != std::string::npos; i = r.text.find(s, i + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("float g;"), 1u);
  EXPECT_EQ(count("float o;"), 1u);
  EXPECT_THAT(r.text, Not(HasSubstr("#pragma once")));
}

TEST(Preprocess, UnguardedFilesAreIncludedEveryTime) {
  Tree t;
  t.host.add("/src/main.frag", "#include \"u.glsl\"\n#include \"u.glsl\"\n");
  t.host.add("/src/u.glsl", "x += 1.0;\n");
  auto r = t.run("/src/main.frag");
  ASSERT_TRUE(r.ok) << t.errors();
  EXPECT_EQ(r.text.find("x += 1.0;") != r.text.rfind("x += 1.0;"), true);
}

TEST(Preprocess, AGuardWithCodeAfterItsEndifIsNoGuard) {
  Tree t;
  t.host.add("/src/main.frag", "#include \"h.glsl\"\n#include \"h.glsl\"\n");
  t.host.add("/src/h.glsl", "#ifndef H\n#define H\n#endif\nfloat after;\n");
  auto r = t.run("/src/main.frag");
  ASSERT_TRUE(r.ok) << t.errors();
  EXPECT_NE(r.text.find("float after;"), r.text.rfind("float after;"));
}

TEST(Preprocess, PragmaOnceUnderAConditionalIsWrappedSoAnInactiveBranchCannotLoseIt) {
  Tree t;
  t.host.add("/src/main.frag", "#ifdef FANCY\n#include \"o.glsl\"\n#endif\n#include \"o.glsl\"\n");
  t.host.add("/src/o.glsl", "#pragma once\nfloat o;\n");
  auto r = t.run("/src/main.frag");
  ASSERT_TRUE(r.ok) << t.errors();
  EXPECT_THAT(r.text, HasSubstr("#ifndef SB_PP_ONCE_1\n#define SB_PP_ONCE_1\n"));
  // Both copies are emitted, each inside the generated guard.
  EXPECT_NE(r.text.find("float o;"), r.text.rfind("float o;"));
}

TEST(Preprocess, GuardedFileUnderAConditionalIsEmittedAgainLater) {
  Tree t;
  t.host.add("/src/main.frag", "#if 0\n#include \"g.glsl\"\n#endif\n#include \"g.glsl\"\n#include \"g.glsl\"\n");
  t.host.add("/src/g.glsl", "#ifndef G\n#define G\nfloat g;\n#endif\n");
  auto r = t.run("/src/main.frag");
  ASSERT_TRUE(r.ok) << t.errors();
  std::size_t n = 0;
  for (std::size_t i = r.text.find("float g;"); i != std::string::npos; i = r.text.find("float g;", i + 1)) ++n;
  EXPECT_EQ(n, 2u);  // once inside #if 0, once unconditionally; the third is skipped
}

TEST(Preprocess, VersionStaysFirstTargetSetsItAndDefinesFollow) {
  Tree t;
  t.options.target = pp::Target::es300;
  t.options.defines = {{"QUALITY", "2"}, {"FAST", "1"}};
  t.host.add("/src/main.frag", "// a header comment\nout highp vec4 c;\n");
  auto r = t.run("/src/main.frag");
  ASSERT_TRUE(r.ok) << t.errors();
  EXPECT_EQ(r.text.rfind("#version 300 es\n#define QUALITY 2\n#define FAST 1\n", 0), 0u) << r.text;
  EXPECT_THAT(r.text, HasSubstr("precision highp float;"));
  EXPECT_LT(r.text.find("// a header comment"), r.text.find("precision highp float;"));
}

TEST(Preprocess, Es100GetsAPrecisionThatEveryFragmentStageHas) {
  Tree t;
  t.options.target = pp::Target::es100;
  t.host.add("/src/main.frag", "void main() { gl_FragColor = vec4(1.0); }\n");
  auto r = t.run("/src/main.frag");
  ASSERT_TRUE(r.ok) << t.errors();
  EXPECT_THAT(r.text, HasSubstr("#version 100\n"));
  EXPECT_THAT(r.text, HasSubstr("#ifdef GL_FRAGMENT_PRECISION_HIGH\nprecision highp float;\n#else\nprecision mediump float;\n#endif\n"));
}

TEST(Preprocess, PrecisionComesAfterTheRootsExtensions) {
  Tree t;
  t.options.target = pp::Target::es300;
  t.host.add("/src/main.frag", "#version 300 es\n#extension GL_EXT_shader_framebuffer_fetch : enable\nout highp vec4 c;\n");
  auto r = t.run("/src/main.frag");
  ASSERT_TRUE(r.ok) << t.errors();
  EXPECT_LT(r.text.find("#extension GL_EXT_shader_framebuffer_fetch"), r.text.find("precision highp float;"));
}

TEST(Preprocess, PrecisionStaysOutsideTheRootsConditionals) {
  Tree t;
  t.options.target = pp::Target::es300;
  t.host.add("/src/main.frag", "#version 300 es\n#ifdef FANCY\nfloat x;\n#endif\nout highp vec4 c;\n");
  auto r = t.run("/src/main.frag");
  ASSERT_TRUE(r.ok) << t.errors();
  EXPECT_LT(r.text.find("precision highp float;"), r.text.find("#ifdef FANCY"));
  EXPECT_THAT(r.text, HasSubstr("precision highp int;\n#line 2 1\n#ifdef FANCY\n"));
}

TEST(Preprocess, PrecisionNeverLandsInsideAComment) {
  Tree t;
  t.options.target = pp::Target::es100;
  t.host.add("/src/lib.glsl", "/* a header\n   that runs on\n */ float f() { return 1.0; }\n");
  auto r = t.run("/src/lib.glsl");
  ASSERT_TRUE(r.ok) << t.errors();
  EXPECT_LT(r.text.find("precision mediump float;"), r.text.find("/* a header"));
  EXPECT_THAT(r.text, HasSubstr("#endif\n#line 1 1\n/* a header\n   that runs on\n */ float f()"));
}

TEST(Preprocess, TargetMatchingTheFilesVersionKeepsItsProfile) {
  Tree t;
  t.options.target = pp::Target::gl450;
  t.host.add("/src/main.frag", "#version 450 compatibility\nvoid main() {}\n");
  auto r = t.run("/src/main.frag");
  ASSERT_TRUE(r.ok) << t.errors();
  EXPECT_EQ(r.text.rfind("#version 450 compatibility\n", 0), 0u);
}

TEST(Preprocess, TargetContradictingTheFilesVersionIsAnError) {
  Tree t;
  t.options.target = pp::Target::es300;
  t.host.add("/src/main.frag", "#version 330\nvoid main() {}\n");
  auto r = t.run("/src/main.frag");
  EXPECT_FALSE(r.ok);
  const auto& d = first_error(t);
  EXPECT_EQ(d.file, "/src/main.frag");
  EXPECT_EQ(d.line, 1);
  EXPECT_THAT(d.message, HasSubstr("--target es300 needs '#version 300 es'"));
}

TEST(Preprocess, IncludeDirectiveExtensionsAreDropped) {
  Tree t;
  t.host.add("/src/main.frag",
             "#version 450\n#extension GL_GOOGLE_include_directive : require\n#extension GL_ARB_separate_shader_objects : enable\n");
  auto r = t.run("/src/main.frag");
  ASSERT_TRUE(r.ok) << t.errors();
  EXPECT_THAT(r.text, Not(HasSubstr("GL_GOOGLE_include_directive")));
  EXPECT_THAT(r.text, HasSubstr("GL_ARB_separate_shader_objects"));
}

TEST(Preprocess, WhatItDoesNotChangePassesThroughByteForByte) {
  Tree t;
  t.options.lines = pp::LineMode::none;
  const std::string src = "#version 330\n\n/* comment\n   #include \"not-a-directive.glsl\"\n*/\t vec3  x ;\r\n// tail";
  t.host.add("/src/main.frag", src);
  auto r = t.run("/src/main.frag");
  ASSERT_TRUE(r.ok) << t.errors();
  EXPECT_EQ(r.text, src);
}

TEST(Preprocess, GoogleLinesNameTheFile) {
  Tree t;
  t.options.lines = pp::LineMode::google;
  t.host.add("/src/main.frag", "#version 450\n#include <shadebook/x.glsl>\nvoid main() {}\n");
  t.host.add("/lib/shadebook/x.glsl", "float x;\n");
  auto r = t.run("/src/main.frag");
  ASSERT_TRUE(r.ok) << t.errors();
  EXPECT_THAT(r.text, HasSubstr("#extension GL_GOOGLE_cpp_style_line_directive : require\n"));
  EXPECT_THAT(r.text, HasSubstr("#line 1 \"shadebook/x.glsl\"\nfloat x;\n#line 3 \"main.frag\"\n"));
}

TEST(Preprocess, SourceTableNamesEverySourceNumber) {
  Tree t;
  t.options.source_table = true;
  t.host.add("/src/main.frag", "#version 450\n#include <shadebook/x.glsl>\n");
  t.host.add("/lib/shadebook/x.glsl", "float x;\n");
  auto r = t.run("/src/main.frag");
  ASSERT_TRUE(r.ok) << t.errors();
  EXPECT_THAT(r.text, HasSubstr("//   1  main.frag\n//   2  shadebook/x.glsl\n"));
}

// --- mapping compiler messages back --------------------------------------------------------

struct Chain : Tree {
  Chain() {
    host.add("/src/main.frag", "#version 330\n#include \"a.glsl\"\nvoid main() {}\n");
    host.add("/src/a.glsl", "// a\n#include \"b.glsl\"\n");
    host.add("/src/b.glsl", "// b\n\n#include \"c.glsl\"\n");
    host.add("/src/c.glsl", "// c\nfloat ok;\nfloat broken = undefined_thing;\n");
  }
};

TEST(SourceMap, EveryOutputLineMapsBackInEveryLineMode) {
  for (auto mode : {pp::LineMode::numeric, pp::LineMode::google, pp::LineMode::none}) {
    Chain t;
    t.options.lines = mode;
    auto r = t.run("/src/main.frag");
    ASSERT_TRUE(r.ok) << t.errors();
    // Find the output line holding the mistake, and map it.
    int out_line = 1;
    for (std::size_t i = 0; i < r.text.find("float broken"); ++i)
      if (r.text[i] == '\n') ++out_line;
    auto o = r.map.map_output_line(out_line);
    ASSERT_TRUE(o.has_value());
    EXPECT_EQ(r.map.sources[static_cast<std::size_t>(o->source)].display, "/src/c.glsl");
    EXPECT_EQ(o->line, 3);
  }
}

// The formats map_log reads, on hand-written lines: the parsing and the include chain. Mesa's
// real info logs, from llvmpipe and softpipe in every --lines mode, are mapped in
// tests/harness/driver_include_test.cpp (DriverLogs); glslang's real log in validate's tests.
// The NVIDIA line is UNTESTED against a driver: it is written from NVIDIA's documented
// "0(12) : error C0000: ..." form, and no NVIDIA driver runs here.
TEST(SourceMap, MapsGlslangMesaAndUntestedNvidiaFormatsWithTheIncludeChain) {
  Chain t;
  auto r = t.run("/src/main.frag");
  ASSERT_TRUE(r.ok) << t.errors();
  // c.glsl is source 4 (1 main, 2 a, 3 b, 4 c).
  ASSERT_EQ(r.map.sources[4].name, "c.glsl");
  const std::string expected =
      "/src/c.glsl:3:16: error: `undefined_thing' undeclared\n"
      "note: included from /src/b.glsl:3\n"
      "note: included from /src/a.glsl:2\n"
      "note: included from /src/main.frag:2\n";
  // The Mesa form with a source number (a compiler that prints the S of "#line N S"; Mesa itself
  // prints 0, see docs/include.md).
  EXPECT_EQ(r.map.map_log("4:3(16): error: `undefined_thing' undeclared\n"), expected);
  auto g = r.map.map_log_line("ERROR: 4:3: 'undefined_thing' : undeclared identifier");
  ASSERT_TRUE(g.has_value());
  EXPECT_EQ(g->file, "/src/c.glsl");
  EXPECT_EQ(g->line, 3);
  EXPECT_EQ(g->chain.size(), 3u);
  // Untested against a driver (above).
  auto n = r.map.map_log_line("4(3) : error C1008: undefined variable \"undefined_thing\"");
  ASSERT_TRUE(n.has_value());
  EXPECT_EQ(n->file, "/src/c.glsl");
  EXPECT_EQ(n->line, 3);
  EXPECT_THAT(n->message, HasSubstr("undefined variable"));
  EXPECT_EQ(r.map.map_log("ERROR: 1 compilation errors.  No code generated.\n"),
            "ERROR: 1 compilation errors.  No code generated.\n");
}

TEST(SourceMap, GoogleNamesMapToo) {
  Chain t;
  t.options.lines = pp::LineMode::google;
  auto r = t.run("/src/main.frag");
  ASSERT_TRUE(r.ok);
  auto d = r.map.map_log_line("ERROR: c.glsl:3: 'undefined_thing' : undeclared identifier");
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->file, "/src/c.glsl");
  EXPECT_EQ(d->line, 3);
}

TEST(SourceMap, JsonListsSourcesAndLines) {
  Chain t;
  auto r = t.run("/src/main.frag");
  ASSERT_TRUE(r.ok);
  std::string j = r.map.to_json();
  EXPECT_THAT(j, HasSubstr("\"name\": \"c.glsl\""));
  EXPECT_THAT(j, HasSubstr("\"included_from\": {\"source\": 3, \"line\": 3}"));
}

TEST(Preprocess, DependenciesListEveryFileRead) {
  Chain t;
  auto r = t.run("/src/main.frag");
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(r.dependencies, (std::vector<std::string>{"/src/main.frag", "/src/a.glsl", "/src/b.glsl", "/src/c.glsl"}));
}

TEST(Preprocess, ManyInputsReadEachSharedIncludeOnce) {
  pp::MemoryHost host;
  host.add("/src/one.frag", "#include <shared.glsl>\n");
  host.add("/src/two.frag", "#include <shared.glsl>\n");
  host.add("/lib/shared.glsl", "#pragma once\nfloat s;\n");
  pp::Options o;
  o.include_dirs = {"/lib"};
  pp::Preprocessor p(host, o);
  ASSERT_TRUE(p.run("/src/one.frag").ok);
  ASSERT_TRUE(p.run("/src/two.frag").ok);
  EXPECT_EQ(host.reads, 3u);
}

// --- bad input: a clear error naming the file and line, and nothing produced ----------------

TEST(BadInput, AFileIncludingItself) {
  Tree t;
  t.host.add("/src/main.frag", "// me\n#include \"main.frag\"\n");
  auto r = t.run("/src/main.frag");
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(r.text.empty());
  const auto& d = first_error(t);
  EXPECT_EQ(d.file, "/src/main.frag");
  EXPECT_EQ(d.line, 2);
  EXPECT_THAT(d.message, HasSubstr("include cycle: /src/main.frag -> /src/main.frag"));
}

TEST(BadInput, ACycleWithoutGuards) {
  Tree t;
  t.host.add("/src/main.frag", "#include \"a.glsl\"\n");
  t.host.add("/src/a.glsl", "#include \"b.glsl\"\n");
  t.host.add("/src/b.glsl", "\n#include \"a.glsl\"\n");
  auto r = t.run("/src/main.frag");
  EXPECT_FALSE(r.ok);
  const auto& d = first_error(t);
  EXPECT_EQ(d.file, "/src/b.glsl");
  EXPECT_EQ(d.line, 2);
  EXPECT_THAT(d.message, HasSubstr("/src/a.glsl -> /src/b.glsl -> /src/a.glsl"));
  ASSERT_EQ(d.chain.size(), 2u);
  EXPECT_EQ(d.chain[0].file, "/src/a.glsl");
  EXPECT_EQ(d.chain[1].file, "/src/main.frag");
}

TEST(BadInput, CyclesThroughPragmaOnceOrGuardsAreFine) {
  Tree t;
  t.host.add("/src/main.frag", "#include \"a.glsl\"\n");
  t.host.add("/src/a.glsl", "#pragma once\n#include \"b.glsl\"\nfloat a;\n");
  t.host.add("/src/b.glsl", "#ifndef B\n#define B\n#include \"a.glsl\"\nfloat b;\n#endif\n");
  auto r = t.run("/src/main.frag");
  EXPECT_TRUE(r.ok) << t.errors();
}

TEST(BadInput, IncludeDepthBeyond200) {
  Tree t;
  for (int i = 0; i < 205; ++i)
    t.host.add("/src/d" + std::to_string(i) + ".glsl", "#include \"d" + std::to_string(i + 1) + ".glsl\"\n");
  t.host.add("/src/d205.glsl", "float deep;\n");
  auto r = t.run("/src/d0.glsl");
  EXPECT_FALSE(r.ok);
  const auto& d = first_error(t);
  EXPECT_THAT(d.message, HasSubstr("nested deeper than 200"));
  EXPECT_EQ(d.line, 1);
}

TEST(BadInput, AMissingFileListsThePlacesSearched) {
  Tree t;
  t.host.add("/src/main.frag", "\n\n#include \"nope.glsl\"\n");
  auto r = t.run("/src/main.frag");
  EXPECT_FALSE(r.ok);
  const auto& d = first_error(t);
  EXPECT_EQ(d.line, 3);
  EXPECT_EQ(d.column, 1);
  EXPECT_THAT(d.message, HasSubstr("cannot find 'nope.glsl'"));
  ASSERT_EQ(d.notes.size(), 2u);
  EXPECT_EQ(d.notes[0], "searched: /src/nope.glsl");
  EXPECT_EQ(d.notes[1], "searched: /lib/nope.glsl");
}

TEST(BadInput, AnEmptyName) {
  Tree t;
  t.host.add("/src/main.frag", "#include \"\"\n");
  EXPECT_FALSE(t.run("/src/main.frag").ok);
  EXPECT_THAT(first_error(t).message, HasSubstr("empty file name"));
}

TEST(BadInput, AnIncludeNamingAFolder) {
  Tree t;
  t.host.add("/lib/shadebook/x.glsl", "");
  t.host.add("/src/main.frag", "#include <shadebook>\n");
  EXPECT_FALSE(t.run("/src/main.frag").ok);
  EXPECT_THAT(first_error(t).message, HasSubstr("names a folder"));
}

TEST(BadInput, DotDotOutsideEveryRoot) {
  Tree t;
  t.host.add("/secret.glsl", "float s;\n");
  t.host.add("/src/main.frag", "#include \"../secret.glsl\"\n");
  EXPECT_FALSE(t.run("/src/main.frag").ok);
  EXPECT_THAT(first_error(t).message, HasSubstr("outside every include folder"));
}

TEST(BadInput, AnAbsolutePathOutsideEveryRoot) {
  Tree t;
  t.host.add("/etc/passwd.glsl", "float s;\n");
  t.host.add("/src/main.frag", "#include \"/etc/passwd.glsl\"\n");
  EXPECT_FALSE(t.run("/src/main.frag").ok);
  EXPECT_THAT(first_error(t).message, HasSubstr("outside every include folder"));
}

TEST(BadInput, AnAbsolutePathInsideARootIsFine) {
  Tree t;
  t.host.add("/lib/a.glsl", "float a;\n");
  t.host.add("/src/main.frag", "#include \"/lib/a.glsl\"\n");
  EXPECT_TRUE(t.run("/src/main.frag").ok) << t.errors();
}

TEST(BadInput, ASymbolicLinkLeadingOutsideEveryRoot) {
  Tree t;
  t.host.add("/elsewhere/x.glsl", "float x;\n");
  t.host.link("/lib/escape", "/elsewhere");
  t.host.add("/src/main.frag", "#include <escape/x.glsl>\n");
  EXPECT_FALSE(t.run("/src/main.frag").ok);
  EXPECT_THAT(first_error(t).message, HasSubstr("resolves to '/elsewhere/x.glsl'"));
}

TEST(BadInput, AnUnterminatedName) {
  Tree t;
  t.host.add("/src/main.frag", "#include \"a.glsl\n");
  EXPECT_FALSE(t.run("/src/main.frag").ok);
  EXPECT_THAT(first_error(t).message, HasSubstr("unterminated file name"));
  Tree u;
  u.host.add("/src/main.frag", "#include <a.glsl\n");
  EXPECT_FALSE(u.run("/src/main.frag").ok);
  EXPECT_THAT(first_error(u).message, HasSubstr("missing closing >"));
}

TEST(BadInput, ExtraTokensAfterTheName) {
  Tree t;
  t.host.add("/src/a.glsl", "");
  t.host.add("/src/main.frag", "#include \"a.glsl\" junk\n");
  EXPECT_FALSE(t.run("/src/main.frag").ok);
  EXPECT_THAT(first_error(t).message, HasSubstr("extra tokens after the file name"));
  Tree ok;  // a comment is not a token
  ok.host.add("/src/a.glsl", "");
  ok.host.add("/src/main.frag", "#include \"a.glsl\" // why\n#include \"a.glsl\" /* why */\n");
  EXPECT_TRUE(ok.run("/src/main.frag").ok) << ok.errors();
}

TEST(BadInput, AMacroAsTheName) {
  Tree t;
  t.host.add("/src/main.frag", "#include HEADER\n");
  EXPECT_FALSE(t.run("/src/main.frag").ok);
  EXPECT_THAT(first_error(t).message, HasSubstr("expects \"FILE\" or <FILE>"));
}

TEST(BadInput, ABomAtTheStartIsStrippedWithLineNumbersRight) {
  Tree t;
  t.host.add("/src/main.frag", "#version 330\n#include \"a.glsl\"\n");
  t.host.add("/src/a.glsl", "\xEF\xBB\xBF// a\nfloat a;\n");
  auto r = t.run("/src/main.frag");
  ASSERT_TRUE(r.ok) << t.errors();
  EXPECT_THAT(r.text, Not(HasSubstr("\xEF\xBB\xBF")));
  EXPECT_THAT(r.text, HasSubstr("#line 1 2\n// a\nfloat a;\n"));
}

TEST(BadInput, ABomInTheMiddleIsAnErrorWithItsOffset) {
  Tree t;
  t.host.add("/src/main.frag", "#include \"a.glsl\"\n");
  t.host.add("/src/a.glsl", "float a;\nfloat \xEF\xBB\xBF b;\n");
  EXPECT_FALSE(t.run("/src/main.frag").ok);
  const auto& d = first_error(t);
  EXPECT_EQ(d.file, "/src/a.glsl");
  EXPECT_EQ(d.line, 2);
  EXPECT_EQ(d.column, 7);
  EXPECT_THAT(d.message, HasSubstr("byte-order mark"));
  EXPECT_THAT(d.message, HasSubstr("byte offset 15"));
  ASSERT_EQ(d.chain.size(), 1u);
  EXPECT_EQ(d.chain[0].file, "/src/main.frag");
  EXPECT_EQ(d.chain[0].line, 1);
}

TEST(BadInput, CrlfAndBackslashContinuationsKeepLineNumbers) {
  Tree t;
  t.host.add("/src/main.frag", "#version 330\r\n#define LONG a \\\r\n  b\r\n#include \\\n\"a.glsl\"\r\nfloat after;\r\n");
  t.host.add("/src/a.glsl", "float a;\r\n");
  auto r = t.run("/src/main.frag");
  ASSERT_TRUE(r.ok) << t.errors();
  EXPECT_THAT(r.text, HasSubstr("#define LONG a \\\r\n  b\r\n"));
  EXPECT_THAT(r.text, HasSubstr("#line 6 1\nfloat after;\r\n"));
  auto at = r.text.find("float after;");
  int out_line = 1;
  for (std::size_t i = 0; i < at; ++i)
    if (r.text[i] == '\n') ++out_line;
  EXPECT_EQ(r.map.map_output_line(out_line)->line, 6);
}

TEST(BadInput, ANulByteIsAnErrorWithItsOffset) {
  Tree t;
  t.host.add("/src/main.frag", std::string("float a;\nfl\0at b;\n", 18));
  EXPECT_FALSE(t.run("/src/main.frag").ok);
  const auto& d = first_error(t);
  EXPECT_THAT(d.message, HasSubstr("NUL byte at byte offset 11"));
  EXPECT_EQ(d.line, 2);
  EXPECT_EQ(d.column, 3);
}

TEST(BadInput, InvalidUtf8IsAnErrorWithItsOffset) {
  Tree t;
  t.host.add("/src/main.frag", "// caf\xC3\xA9 is fine\n// \xFF is not\n");
  EXPECT_FALSE(t.run("/src/main.frag").ok);
  const auto& d = first_error(t);
  EXPECT_THAT(d.message, HasSubstr("invalid UTF-8 at byte offset 20"));
  EXPECT_EQ(d.line, 2);
}

TEST(BadInput, NoTrailingNewlineIsFine) {
  Tree t;
  t.host.add("/src/main.frag", "#include \"a.glsl\"\nfloat b;");
  t.host.add("/src/a.glsl", "float a;");
  auto r = t.run("/src/main.frag");
  ASSERT_TRUE(r.ok) << t.errors();
  EXPECT_THAT(r.text, HasSubstr("float a;\n#line 1 1\nfloat b;"));  // GLSL 1.10: next line is N + 1
}

TEST(BadInput, VersionInAnIncludedFile) {
  Tree t;
  t.host.add("/src/main.frag", "#version 330\n#include \"a.glsl\"\n");
  t.host.add("/src/a.glsl", "#version 450\n");
  EXPECT_FALSE(t.run("/src/main.frag").ok);
  const auto& d = first_error(t);
  EXPECT_EQ(d.file, "/src/a.glsl");
  EXPECT_EQ(d.line, 1);
  EXPECT_THAT(d.message, HasSubstr("#version in an included file"));
}

TEST(BadInput, VersionAfterCode) {
  Tree t;
  t.host.add("/src/main.frag", "float a;\n#version 330\n");
  EXPECT_FALSE(t.run("/src/main.frag").ok);
  EXPECT_THAT(first_error(t).message, HasSubstr("#version must come before anything else"));
}

TEST(BadInput, AVersionNumberTooLongToBeOne) {
  Tree t;
  t.host.add("/src/main.frag", "#version 33033333333333333333333\n");
  EXPECT_FALSE(t.run("/src/main.frag").ok);
  EXPECT_THAT(first_error(t).message, HasSubstr("is not a GLSL version"));
}

TEST(BadInput, AnIfOpenedInOneFileAndClosedInAnother) {
  Tree t;
  t.host.add("/src/main.frag", "#include \"open.glsl\"\n#include \"close.glsl\"\n");
  t.host.add("/src/open.glsl", "float a;\n#ifdef X\n");
  t.host.add("/src/close.glsl", "#endif\n");
  EXPECT_FALSE(t.run("/src/main.frag").ok);
  auto e = t.error_list();
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0].file, "/src/open.glsl");
  EXPECT_EQ(e[0].line, 2);
  EXPECT_THAT(e[0].message, HasSubstr("not closed in this file"));
  EXPECT_EQ(e[1].file, "/src/close.glsl");
  EXPECT_EQ(e[1].line, 1);
  EXPECT_THAT(e[1].message, HasSubstr("#endif without #if in this file"));
}

TEST(BadInput, IfNestingBeyond64) {
  Tree t;
  std::string s;
  for (int i = 0; i < 65; ++i) s += "#ifdef X" + std::to_string(i) + "\n";
  for (int i = 0; i < 65; ++i) s += "#endif\n";
  t.host.add("/src/main.frag", s);
  EXPECT_FALSE(t.run("/src/main.frag").ok);
  const auto& d = first_error(t);
  EXPECT_EQ(d.line, 65);
  EXPECT_THAT(d.message, HasSubstr("deeper than 64"));
  Tree ok;
  std::string s64;
  for (int i = 0; i < 64; ++i) s64 += "#ifdef X\n";
  for (int i = 0; i < 64; ++i) s64 += "#endif\n";
  ok.host.add("/src/main.frag", s64);
  EXPECT_TRUE(ok.run("/src/main.frag").ok) << ok.errors();
}

TEST(BadInput, AFanOutBombStopsAtTheOutputCap) {
  Tree t;
  t.options.max_output = 1 << 20;
  // b_k includes b_{k+1} twice, unguarded: 2^30 copies of b_30 without the cap.
  for (int k = 0; k < 30; ++k) {
    std::string next = "b" + std::to_string(k + 1) + ".glsl";
    t.host.add("/src/b" + std::to_string(k) + ".glsl", "#include \"" + next + "\"\n#include \"" + next + "\"\n");
  }
  t.host.add("/src/b30.glsl", "float x = 1.0;\n");
  auto r = t.run("/src/b0.glsl");
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(r.text.empty());
  EXPECT_THAT(first_error(t).message, HasSubstr("output exceeds the 1 MiB limit"));
}

TEST(BadInput, AFanOutOfEmptyFilesStopsToo) {
  Tree t;
  t.options.lines = pp::LineMode::none;
  t.options.max_output = 1 << 20;
  for (int k = 0; k < 40; ++k) {
    std::string next = "e" + std::to_string(k + 1) + ".glsl";
    t.host.add("/src/e" + std::to_string(k) + ".glsl", "#include \"" + next + "\"\n#include \"" + next + "\"\n");
  }
  t.host.add("/src/e40.glsl", "");
  EXPECT_FALSE(t.run("/src/e0.glsl").ok);
  EXPECT_THAT(first_error(t).message, HasSubstr("output exceeds"));
}

TEST(BadInput, AnUnreadableFile) {
  Tree t;
  t.host.add_unreadable("/src/locked.glsl");
  t.host.add("/src/main.frag", "#include \"locked.glsl\"\n");
  EXPECT_FALSE(t.run("/src/main.frag").ok);
  const auto& d = first_error(t);
  EXPECT_EQ(d.file, "/src/locked.glsl");
  EXPECT_THAT(d.message, HasSubstr("Permission denied"));
  ASSERT_EQ(d.chain.size(), 1u);
  EXPECT_EQ(d.chain[0].line, 1);
}

TEST(BadInput, AMissingRootFile) {
  Tree t;
  EXPECT_FALSE(t.run("/src/none.frag").ok);
  EXPECT_THAT(first_error(t).message, HasSubstr("no such file"));
}

TEST(BadInput, ATrailingCommentThatRunsOnStaysAComment) {
  Tree t;
  t.host.add("/src/a.glsl", "float a;\n");
  t.host.add("/src/main.frag", "#include \"a.glsl\" /* starts here\n#include \"missing.glsl\"\n*/ float b;\n");
  auto r = t.run("/src/main.frag");
  ASSERT_TRUE(r.ok) << t.errors();
  EXPECT_THAT(r.text, HasSubstr("float a;\n#line 0 1\n/*\n#include \"missing.glsl\"\n*/ float b;\n"));
}

}  // namespace
