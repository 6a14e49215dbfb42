// tests/tools/docs/docs_test.cpp: the parts of shadebook docs that need no GPU: the TeX reader,
// the highlighter, glsl/README.md, the notes and check reports as inputs, the pages built from
// the real library (every function listed and searchable, every internal link and anchor
// resolving, precision tables with whatever backends a report has), and writing the site.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "code.hpp"  // tools/docs/src: the chunks a page shows
#include "shadebook/docs/docs.hpp"
#include "shadebook/harness/report.hpp"
#include "shadebook/docs/highlight.hpp"
#include "shadebook/docs/sources.hpp"
#include "shadebook/docs/tex.hpp"
#include "shadebook/harness/generator.hpp"
#include "shadebook/harness/kernel.hpp"
#include "shadebook/harness/registry.hpp"

namespace shadebook::docs {
namespace {

namespace fs = std::filesystem;
const fs::path kSource = SHADEBOOK_SOURCE_DIR;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// ---- TeX -------------------------------------------------------------------------------------

TEST(Tex, FractionsScriptsAndFences) {
  MathResult m = tex_to_mathml(R"(I = \frac{1}{k_c + k_l d + k_q d^2} C_P)");
  ASSERT_EQ(m.error, "");
  EXPECT_NE(m.mathml.find("<math display=\"block\">"), std::string::npos);
  EXPECT_NE(m.mathml.find("<mfrac><mn>1</mn><mrow>"), std::string::npos) << m.mathml;
  EXPECT_NE(m.mathml.find("<msub><mi>k</mi><mi>c</mi></msub>"), std::string::npos) << m.mathml;
  EXPECT_NE(m.mathml.find("<msup><mi>d</mi><mn>2</mn></msup>"), std::string::npos) << m.mathml;
  m = tex_to_mathml(R"(\left\| v \right\| \langle N, L \rangle)");
  ASSERT_EQ(m.error, "");
  EXPECT_NE(m.mathml.find("\u2016"), std::string::npos);
  EXPECT_NE(m.mathml.find("\u27e8"), std::string::npos);
}

TEST(Tex, EnvironmentsTextAndPrescripts) {
  MathResult m = tex_to_mathml(R"(\begin{pmatrix} 1 & 0 \\ 0 & \cos(\alpha) \end{pmatrix})");
  ASSERT_EQ(m.error, "");
  EXPECT_NE(m.mathml.find("<mtable><mtr><mtd><mn>1</mn></mtd><mtd><mn>0</mn></mtd></mtr><mtr>"), std::string::npos) << m.mathml;
  EXPECT_NE(m.mathml.find("<mi>cos</mi>"), std::string::npos);
  EXPECT_NE(m.mathml.find("\u03b1"), std::string::npos);
  m = tex_to_mathml(R"(s := \begin{cases} 0 & \text{for } x < a \\ 1 & \text{otherwise} \end{cases})");
  ASSERT_EQ(m.error, "");
  EXPECT_NE(m.mathml.find("<mtext>for\u00a0</mtext>"), std::string::npos) << m.mathml;
  EXPECT_NE(m.mathml.find("&lt;"), std::string::npos);  // '<' escaped
  m = tex_to_mathml(R"({}^A T_B \in \mathbb{R}^3 \quad \vec{p} \partial^2 x p'')");
  ASSERT_EQ(m.error, "");
  EXPECT_NE(m.mathml.find("<msup><mrow></mrow><mi>A</mi></msup>"), std::string::npos) << m.mathml;
  EXPECT_NE(m.mathml.find("\u211d"), std::string::npos);
  EXPECT_NE(m.mathml.find("<mover accent=\"true\"><mi>p</mi><mo>\u2192</mo></mover>"), std::string::npos);
  EXPECT_NE(m.mathml.find("\u2032\u2032"), std::string::npos);  // p''
  m = tex_to_mathml(R"(v_{tangent} = a b)");
  EXPECT_NE(m.mathml.find("<mi>tangent</mi>"), std::string::npos) << m.mathml;  // a name in a subscript
  EXPECT_NE(m.mathml.find("<mi>a</mi><mi>b</mi>"), std::string::npos) << m.mathml;  // a product
}

TEST(Tex, WhatItCannotReadIsAnErrorNotGarbage) {
  EXPECT_NE(tex_to_mathml(R"(\frobnicate{x})").error.find("unknown command \\frobnicate"), std::string::npos);
  EXPECT_NE(tex_to_mathml(R"(\frac{1}{2)").error.find("without its '}'"), std::string::npos);
  EXPECT_NE(tex_to_mathml(R"(\begin{matrix} 1 \end{matrix})").error.find("unknown environment"), std::string::npos);
  EXPECT_NE(tex_to_mathml(R"(\begin{pmatrix} 1 \end{cases})").error.find("closed by another"), std::string::npos);
  EXPECT_NE(tex_to_mathml(R"(\left( x)").error.find("without \\right"), std::string::npos);
  EXPECT_NE(tex_to_mathml("x }").error, "");
  EXPECT_EQ(tex_to_mathml("x }").mathml, "");
}

TEST(Tex, EveryEquationOfTheTestNotesReads) {
  Notes n = parse_notes(slurp(kSource / "tests/tools/docs/data/notes.txt"), "notes.txt");
  EXPECT_EQ(n.equations.size(), 6u);  // the unnumbered one is not an equation the pages cite
  EXPECT_EQ(n.sections.at("2.4"), "Smooth Step");
  EXPECT_EQ(n.sections.at("3.1.1"), "Point Light");
  ASSERT_TRUE(n.equations.count("2.4.1"));
  EXPECT_EQ(n.equations.at("2.1.1"), R"((1 - t) \cdot p_0 + t \cdot p_1)");
  for (const auto& [k, tex] : n.equations) {
    EXPECT_EQ(tex_to_mathml(tex).error, "") << k << ": " << tex;
  }
}

// ---- highlighting ----------------------------------------------------------------------------

TEST(Highlight, MarksTokensAndLinksTheNamesItIsGiven) {
  const std::string html = highlight(
      "#include \"shadebook/common/safe.glsl\"\n// a < b & c\nfloat sb_f(vec3 v) { return max(1.0e-6, SB_TINY) + sb_g(v); }\n",
      Language::glsl, [](std::string_view t) -> std::string {
        if (t == "sb_g") return "g.html#sb_g";
        if (t == "shadebook/common/safe.glsl") return "../common/safe.html";
        return "";
      });
  EXPECT_NE(html.find("<span class=\"c\">// a &lt; b &amp; c</span>"), std::string::npos) << html;
  EXPECT_NE(html.find("<span class=\"t\">float</span>"), std::string::npos);
  EXPECT_NE(html.find("<span class=\"t\">vec3</span>"), std::string::npos);
  EXPECT_NE(html.find("<span class=\"k\">return</span>"), std::string::npos);
  EXPECT_NE(html.find("<span class=\"b\">max</span>"), std::string::npos);
  EXPECT_NE(html.find("<span class=\"n\">1.0e-6</span>"), std::string::npos);
  EXPECT_NE(html.find("<span class=\"m\">SB_TINY</span>"), std::string::npos);
  EXPECT_NE(html.find("<a class=\"f\" href=\"g.html#sb_g\">sb_g</a>"), std::string::npos);
  EXPECT_NE(html.find("<a class=\"f\" href=\"../common/safe.html\">&quot;shadebook/common/safe.glsl&quot;</a>"), std::string::npos) << html;
  EXPECT_EQ(html.find("sb_f</a>"), std::string::npos);  // not linked: the linker gave nothing
  EXPECT_EQ(html.find("\"></span>"), std::string::npos);  // no empty spans
  const std::string cpp = highlight("template <typename T>\nT f(T x) { return T(2) * x; /* two\nlines */ }\n", Language::cpp);
  EXPECT_NE(cpp.find("<span class=\"k\">template</span>"), std::string::npos);
  EXPECT_NE(cpp.find("<span class=\"c\">/* two</span>\n<span class=\"c\">lines */</span>"), std::string::npos) << cpp;
}

// ---- top-level declarations ------------------------------------------------------------------

TEST(Code, EveryPublicFunctionHasItsSourceAndItsMirror) {
  harness::Library lib = harness::scan_library((kSource / "glsl").string());
  ASSERT_GE(lib.functions().size(), 100u);
  for (const harness::LibraryFile& f : lib.files) {
    if (f.functions.empty()) continue;
    const std::string text = slurp(kSource / "glsl" / f.file);
    const std::vector<Chunk> glsl = top_level(text, 0);
    std::string mirror_rel = f.file;
    mirror_rel.replace(mirror_rel.size() - 5, 5, ".hpp");
    const std::vector<Chunk> cpp = top_level(slurp(kSource / "harness/reference" / mirror_rel), 1);
    for (const harness::Function& fn : f.functions) {
      const auto g = declaring(glsl, fn.sig.name);
      bool at_line = false;
      for (const Chunk* c : g) at_line |= c->head_line == fn.sig.line;
      EXPECT_TRUE(at_line) << f.file << ": " << fn.sig.display() << " (line " << fn.sig.line << ")";
      EXPECT_FALSE(declaring(cpp, fn.sig.name.substr(3)).empty()) << mirror_rel << ": " << fn.sig.name.substr(3);
    }
    for (const auto& s : f.structs) {
      EXPECT_NE(struct_chunk(glsl, s.name), nullptr) << s.name;
    }
  }
  // The comment directly above a definition is part of its chunk; one separated by a blank line is not.
  const std::vector<Chunk> c = top_level("// about f\nfloat f(float x) { return x; }\n\n// not g's\n\nfloat g() { return 1.0; }\n", 0);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].text, "// about f\nfloat f(float x) { return x; }");
  EXPECT_EQ(c[1].first_line, 6);
}

// ---- plots -----------------------------------------------------------------------------------

// Every plot draws library overloads with the inputs they take and finite references over its
// range; every function of one scalar variable has one, and so do the ones the issue names.
TEST(Plots, TheTableMatchesTheLibrary) {
  harness::Library lib = harness::scan_library((kSource / "glsl").string());
  const harness::Registry& reg = harness::Registry::library();
  std::set<std::string> plotted, ids;
  for (const FunctionPlot& p : function_plots()) {
    EXPECT_TRUE(ids.insert(p.id).second) << p.id;
    EXPECT_FALSE(p.alt.empty() || p.title.empty() || p.x.label.empty() || p.y.label.empty()) << p.id;
    EXPECT_GE(p.x.ticks().size(), 3u) << p.id;
    for (const std::string& n : p.shown_for) plotted.insert(n);
    for (const Curve& c : p.curves) {
      const harness::Function* fn = nullptr;
      for (const harness::Function* f : lib.functions())
        if (f->sig.key() == c.key) fn = f;
      ASSERT_NE(fn, nullptr) << p.id << ": " << c.key;
      const harness::Layout l = harness::layout_of(fn->sig, lib.structs);
      const harness::Reference ref = reg.find(c.key)->make(fn->sig);
      for (int k = 0; k <= 10; ++k) {
        const double x = p.x.lo + (p.x.hi - p.x.lo) * k / 10;
        const std::vector<float> in = c.inputs(x);
        ASSERT_EQ(static_cast<int>(in.size()), l.in_floats) << p.id << ": " << c.key;
        std::vector<double> din(in.begin(), in.end()), out(static_cast<std::size_t>(l.out_floats));
        ref(din.data(), out.data());
        EXPECT_TRUE(std::isfinite(out[0])) << p.id << " at " << x;
        EXPECT_TRUE(out[0] >= p.y.lo - 1e-9 && out[0] <= p.y.hi + 1e-9) << p.id << ": " << out[0] << " at " << x << " is off its axis";
      }
    }
  }
  for (const harness::Function* fn : lib.functions())
    if (fn->sig.params.size() == 1 && fn->sig.params[0].type.name == "float" && fn->sig.ret.name == "float") {
      EXPECT_TRUE(plotted.count(fn->sig.name)) << fn->sig.display() << " is a function of one variable without a plot";
    }
  for (const char* n : {"sb_smoothstep", "sb_smootherstep", "sb_lerp", "sb_cosineInterp", "sb_attenuation", "sb_spotFactor", "sb_catmullRom"})
    EXPECT_TRUE(plotted.count(n)) << n;
}

// ---- glsl/README.md --------------------------------------------------------------------------

TEST(LibraryReadme, CorrectionsAndTheNotesColumnAreRead) {
  std::vector<std::string> errors;
  LibraryReadme r = parse_library_readme(slurp(kSource / "glsl/README.md"), "glsl/README.md", errors);
  EXPECT_TRUE(errors.empty()) << errors.front();
  ASSERT_GE(r.corrections.size(), 13u);
  for (std::size_t i = 0; i < r.corrections.size(); ++i) {
    EXPECT_EQ(r.corrections[i].number, static_cast<int>(i + 1));
  }
  const Correction& c8 = r.corrections[7];
  EXPECT_NE(c8.heading.find("smoothstep"), std::string::npos) << c8.heading;
  EXPECT_EQ(c8.equations, std::vector<std::string>{"2.4.1"});
  EXPECT_NE(r.checked.find("Checked and right as printed"), std::string::npos);
  const NotesColumn& lerp = r.notes.at("sb_lerp(float,float,float)");
  EXPECT_EQ(lerp.equations, std::vector<std::string>{"2.1.1"});
  EXPECT_EQ(lerp.sections, std::vector<std::string>{"2.1"});
  const NotesColumn& bil = r.notes.at("sb_bilinear(float,float,float,float,vec2)");
  EXPECT_EQ(bil.equations, (std::vector<std::string>{"2.1.2", "2.1.3", "2.1.4", "2.1.5"}));  // the range expanded
  EXPECT_TRUE(r.notes.at("sb_windowedFalloff(float,float)").added);
  EXPECT_TRUE(concerns(c8, "sb_smoothstep", &r.notes.at("sb_smoothstep(float,float,float)")));
  EXPECT_FALSE(concerns(c8, "sb_lerp", &lerp));
  EXPECT_TRUE(concerns(r.corrections[9], "sb_reflectedLight", nullptr));  // named in its text
}

// The pages' facts stay complete: every public function has a row (its notes section) in
// glsl/README.md's tables, and every correction concerns some function.
TEST(LibraryReadme, EveryFunctionHasARowAndEveryCorrectionAFunction) {
  std::vector<std::string> errors;
  LibraryReadme r = parse_library_readme(slurp(kSource / "glsl/README.md"), "glsl/README.md", errors);
  harness::Library lib = harness::scan_library((kSource / "glsl").string());
  for (const harness::Function* fn : lib.functions()) {
    EXPECT_TRUE(r.notes.count(fn->sig.key())) << fn->sig.display() << " has no row in glsl/README.md's tables";
  }
  for (const Correction& c : r.corrections) {
    bool any = false;
    for (const harness::Function* fn : lib.functions()) {
      auto it = r.notes.find(fn->sig.key());
      any |= concerns(c, fn->sig.name, it == r.notes.end() ? nullptr : &it->second);
    }
    EXPECT_TRUE(any) << "correction " << c.number << " (glsl/README.md:" << c.line << ") concerns no library function";
  }
}

TEST(LibraryReadme, WhatItCannotReadIsAnErrorWithItsLine) {
  std::vector<std::string> errors;
  parse_library_readme("# x\n\n## The functions\n\nnone\n", "r.md", errors);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0], "r.md: error: no '## Corrections to the notes' section");
  errors.clear();
  parse_library_readme("## Corrections to the notes\n\n1. **a.** b\n2. no heading\n\n## The functions\n", "r.md", errors);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0], "r.md:4: error: correction 2 does not start with a **bold** heading");
}

TEST(LibraryReadme, MarkdownInline) {
  EXPECT_EQ(markdown_inline("**a** *b* `x < y` [t](harness/README.md) [u](https://e.org/) a \\| b"),
            "<strong>a</strong> <em>b</em> <code>x &lt; y</code> t <a href=\"https://e.org/\">u</a> a | b");
  EXPECT_EQ(markdown_inline("2 * 3 and **open"), "2 * 3 and <strong>open</strong>");
}

// ---- check reports ---------------------------------------------------------------------------

const char* kReport = R"json({"tool": "shadebook check", "seed": 7, "samples": 64, "results": [
 {"function": "float sb_lerp(float a, float b, float t)", "name": "sb_lerp", "key": "sb_lerp(float,float,float)",
  "file": "shadebook/interpolation/lerp.glsl", "backend": "webgl", "driver": "swiftshader", "renderer": "ANGLE (SwiftShader)",
  "target": "es300", "stage": "frag", "seed": 7, "status": "pass", "samples": 72, "max_ulp": 1.5, "budget_ratio": 0.25},
 {"function": "float sb_lerp(float a, float b, float t)", "name": "sb_lerp", "key": "sb_lerp(float,float,float)",
  "file": "shadebook/interpolation/lerp.glsl", "backend": "vulkan", "driver": "lavapipe", "target": "vk450", "stage": "comp",
  "seed": 7, "status": "fail", "message": "3 samples over budget", "samples": 72, "max_ulp": 900, "budget_ratio": 2.5},
 {"function": "float sb_lerp(float a, float b, float t)", "name": "sb_lerp", "key": "sb_lerp(float,float,float)",
  "file": "shadebook/interpolation/lerp.glsl", "backend": "egl", "driver": "softpipe", "target": "gl450", "stage": "frag",
  "seed": 7, "status": "unsupported", "message": "softpipe offers GL 3.3 at most"},
 {"function": "float sb_toy(float x)", "name": "sb_toy", "key": "sb_toy(float)", "file": "shadebook/toy/toy.glsl",
  "backend": "egl", "driver": "llvmpipe", "target": "gl330", "stage": "frag", "seed": 7, "status": "pass"}]}
)json";

TEST(Reports, AReportIsRead) {
  Report r;
  std::string e;
  ASSERT_TRUE(parse_report(kReport, "r.json", r, e)) << e;
  EXPECT_EQ(r.seed, 7u);
  ASSERT_EQ(r.results.size(), 4u);
  EXPECT_EQ(r.results[0].backend, "webgl");
  EXPECT_EQ(r.results[1].status, harness::Status::fail);
  EXPECT_EQ(r.results[1].max_ulp, 900);
}

TEST(Reports, BadReportsAreErrorsThatSayWhere) {
  Report r;
  std::string e;
  EXPECT_FALSE(parse_report("{\"tool\": \"shadebook check\",\n \"results\": [1,]\n}", "bad.json", r, e));
  EXPECT_EQ(e.rfind("bad.json:2:", 0), 0u) << e;
  EXPECT_NE(e.find("error: not JSON"), std::string::npos) << e;
  EXPECT_FALSE(parse_report("{\"tool\": \"shadebook check\"}", "a.json", r, e));
  EXPECT_EQ(e, "a.json: error: not a check report: no \"results\" array (expected the JSON of 'shadebook check --format json')");
  EXPECT_FALSE(parse_report("{\"tool\": \"shadebook validate\", \"results\": []}", "v.json", r, e));
  EXPECT_NE(e.find("\"tool\" is not \"shadebook check\""), std::string::npos) << e;
  EXPECT_FALSE(parse_report("{\"tool\": \"shadebook check\", \"results\": [{\"name\": \"x\"}]}", "k.json", r, e));
  EXPECT_EQ(e, "k.json: error: result 0 has no \"key\", \"backend\", \"target\" or \"status\"");
  EXPECT_FALSE(parse_report("{\"tool\": \"shadebook check\", \"results\": [{\"key\": \"k\", \"backend\": \"egl\", \"target\": \"gl330\", "
                            "\"status\": \"pass\", \"samples\": \"many\"}]}", "t.json", r, e));
  EXPECT_EQ(e, "t.json: error: results[0].samples: expected a whole number from 0 to 18446744073709551615, got the string \"many\"");
  // Issue 23: a number JSON cannot hold, and fields of the wrong type, are errors naming them.
  EXPECT_FALSE(parse_report("{\"tool\": \"shadebook check\", \"seed\": 1e999, \"results\": []}", "o.json", r, e));
  EXPECT_EQ(e, "o.json:1:1: error: not JSON: number overflow parsing '1e999'");
  EXPECT_FALSE(parse_report("{\"tool\": \"shadebook check\", \"seed\": \"7\", \"results\": []}", "s.json", r, e));
  EXPECT_EQ(e, "s.json: error: seed: expected a whole number from 0 to 18446744073709551615, got the string \"7\"");
  EXPECT_FALSE(parse_report("{\"tool\": \"shadebook check\", \"results\": [{\"key\": \"k\", \"backend\": 3, \"target\": \"gl330\", "
                            "\"status\": \"pass\"}]}", "b.json", r, e));
  EXPECT_EQ(e, "b.json: error: results[0].backend: expected a string, got the number 3");
  EXPECT_FALSE(parse_report("{\"tool\": \"shadebook check\", \"results\": [{\"key\": \"k\", \"backend\": \"egl\", \"target\": \"gl330\", "
                            "\"status\": \"pass\", \"worst\": 3}]}", "w.json", r, e));
  EXPECT_EQ(e, "w.json: error: results[0].worst: expected an object, got the number 3");
  EXPECT_FALSE(read_report("/dev/zero", r, e));
  EXPECT_EQ(e, "/dev/zero: error: cannot read it: it is not a regular file (a character device)");
  EXPECT_FALSE(read_report("/nonexistent/check.json", r, e));
  EXPECT_EQ(e, "/nonexistent/check.json: error: cannot read it: No such file or directory");
  EXPECT_FALSE(read_report(kSource.string(), r, e));
  EXPECT_EQ(e, kSource.string() + ": error: cannot read it: it is a folder");
}

// ---- the site, without the GPU's part ---------------------------------------------------------

struct Built {
  harness::Library lib;
  SiteInputs in;
  Site site;
};

Built build(const std::string& report = kReport, Exporter exporter = {}) {
  Built b;
  b.lib = harness::scan_library((kSource / "glsl").string());
  b.in.library = &b.lib;
  b.in.glsl_root = (kSource / "glsl").string();
  b.in.project_root = kSource.string();
  std::vector<std::string> errors;
  b.in.readme = parse_library_readme(slurp(kSource / "glsl/README.md"), "glsl/README.md", errors);
  b.in.notes = parse_notes(slurp(kSource / "tests/tools/docs/data/notes.txt"), "notes.txt");
  if (!report.empty()) {
    Report r;
    std::string e;
    parse_report(report, "check.json", r, e);
    b.in.reports.push_back(r);
  }
  b.in.exporter = std::move(exporter);
  b.site = build_site(b.in);
  return b;
}

TEST(Site, TheIndexListsAndSearchesEveryPublicFunction) {
  Built b = build();
  const std::string& index = b.site.files.at("index.html");
  std::set<std::string> names;
  for (const harness::Function* fn : b.lib.functions()) names.insert(fn->sig.name);
  for (const std::string& n : names) {
    const std::regex item("<li data-search=\"([^\"]*)\"><a href=\"([^\"#]+)#" + n + "\">");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(index, m, item)) << n << " is not in the index";
    std::string lower = n;
    for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    EXPECT_NE(m[1].str().find(lower), std::string::npos) << n;  // found by its name
    EXPECT_TRUE(b.site.files.count(m[2])) << m[2];
  }
  EXPECT_NE(index.find("data-search=\"sb_smoothstep smoothstep cubic smooth step"), std::string::npos);  // and its summary
  EXPECT_NE(index.find("sb_fixedFunction_lighting"), std::string::npos);  // the entry points only use: lines declare
}

// Every href and src inside the site resolves to a file of the site, and every #fragment to an id.
TEST(Site, EveryInternalLinkAndAnchorResolves) {
  Built b = build();
  std::map<std::string, std::set<std::string>> ids;
  const std::regex id_re(R"re(\sid="([^"]+)")re");
  for (const auto& [path, bytes] : b.site.files)
    for (auto it = std::sregex_iterator(bytes.begin(), bytes.end(), id_re); it != std::sregex_iterator(); ++it) {
      EXPECT_TRUE(ids[path].insert((*it)[1]).second) << path << ": id " << (*it)[1] << " twice";
    }
  const std::regex ref_re(R"re(\s(href|src)="([^"]*)")re");
  std::size_t links = 0;
  for (const auto& [path, bytes] : b.site.files) {
    if (path.size() < 5 || path.substr(path.size() - 5) != ".html") continue;
    for (auto it = std::sregex_iterator(bytes.begin(), bytes.end(), ref_re); it != std::sregex_iterator(); ++it) {
      std::string url = (*it)[2];
      if (url.rfind("http://", 0) == 0 || url.rfind("https://", 0) == 0) continue;
      ++links;
      const std::size_t hash = url.find('#');
      std::string file = url.substr(0, hash), frag = hash == std::string::npos ? "" : url.substr(hash + 1);
      std::string target = path;
      if (!file.empty()) target = (fs::path(path).parent_path() / file).lexically_normal().generic_string();
      ASSERT_TRUE(b.site.files.count(target)) << path << " links to " << url << ": no " << target;
      if (!frag.empty()) {
        EXPECT_TRUE(ids[target].count(frag)) << path << " links to " << url << ": no id " << frag;
      }
    }
  }
  EXPECT_GT(links, 1000u);
}

TEST(Site, PagesShowTheContractFormulaCorrectionsSourceAndMirror) {
  Built b = build();
  const std::string& p = b.site.files.at("interpolation/smoothstep.html");
  EXPECT_NE(p.find("<section class=\"fn\" id=\"sb_smoothstep\""), std::string::npos);
  EXPECT_NE(p.find("id=\"sb_smoothstep-float-float-float\""), std::string::npos);          // its overload's anchor
  EXPECT_NE(p.find("<code>x</code>: [-12, 12]"), std::string::npos);                        // the domain
  EXPECT_NE(p.find("a &gt;= b (undefined for GLSL"), std::string::npos);                    // off its domain
  EXPECT_NE(p.find("<span class=\"eqno\">(2.4.1)</span><math"), std::string::npos);        // the notes' formula, typeset
  EXPECT_NE(p.find("&sect;2.4 Smooth Step"), std::string::npos);                            // and its section
  EXPECT_NE(p.find("href=\"../corrections.html#correction-8\">Correction 8</a>"), std::string::npos);
  EXPECT_NE(p.find("<span class=\"k\">if</span> (x &lt; a)"), std::string::npos);           // its GLSL, highlighted
  EXPECT_NE(p.find("shadebook::ref::smootherstep"), std::string::npos);                     // its mirror
  EXPECT_NE(p.find("<span class=\"b\">glm</span>::max(b - a"), std::string::npos);
  EXPECT_NE(p.find("Not measured: no report given covers it."), std::string::npos);
  // Without the notes, their equations are cited by number and the page says why.
  Built plain = build();
  plain.in.notes.reset();
  Site s = build_site(plain.in);
  EXPECT_NE(s.files.at("interpolation/smoothstep.html").find("--notes FILE"), std::string::npos);
  EXPECT_EQ(s.files.count("notes.html"), 0u);
}

TEST(Site, PrecisionTablesShowWhateverBackendsAReportHas) {
  Built b = build();
  const std::string& p = b.site.files.at("interpolation/lerp.html");
  const std::size_t t = p.find("id=\"precision-sb_lerp-float-float-float\"");
  ASSERT_NE(t, std::string::npos);
  const std::string table = p.substr(t, p.find("</table>", t) - t);
  EXPECT_NE(table.find("<th scope=\"col\">webgl/swiftshader</th>"), std::string::npos) << table;
  EXPECT_NE(table.find("<th scope=\"col\">vulkan/lavapipe</th>"), std::string::npos);
  EXPECT_NE(table.find("<th scope=\"col\">egl/softpipe</th>"), std::string::npos);
  EXPECT_NE(table.find("Seed 7, 72 samples per cell"), std::string::npos) << table;
  EXPECT_NE(table.find("<td class=\"pass\">0.25 <span class=\"u\">1.5 ULP</span></td>"), std::string::npos) << table;
  EXPECT_NE(table.find("<td class=\"fail\">FAIL 2.50 <span class=\"u\">900 ULP</span><sup>"), std::string::npos) << table;
  EXPECT_NE(table.find("n/a<sup>"), std::string::npos);
  EXPECT_NE(table.find("<th scope=\"row\">gl110</th><td>all</td><td class=\"none\" colspan=\"3\">not measured"), std::string::npos);
  EXPECT_NE(p.find("<li>softpipe offers GL 3.3 at most</li>"), std::string::npos);
  // The other overloads: no report covers them.
  EXPECT_NE(p.find("Not measured: no report given covers it."), std::string::npos);
  // A result for a function the library does not have is a warning, not silently dropped.
  bool warned = false;
  for (const auto& w : b.site.warnings) warned |= w.find("sb_toy(float)") != std::string::npos;
  EXPECT_TRUE(warned);
  // No report at all: every table says so.
  Built none = build("");
  EXPECT_NE(none.site.files.at("interpolation/lerp.html").find("Not measured: no check report was given"), std::string::npos);
}

// The HLSL rows of a precision table: hlsl6.0 is marked unverified, with the reason in a footnote
// (the same sentence as check's reports: harness::unverified_reason); hlsl5.0 is not.
TEST(Site, TheHlsl60RowIsMarkedUnverified) {
  std::string text = kReport;
  const std::string lerp = R"j({"function": "float sb_lerp(float a, float b, float t)", "name": "sb_lerp", "key": "sb_lerp(float,float,float)",
  "file": "shadebook/interpolation/lerp.glsl", "backend": "egl", "driver": "llvmpipe", "lang": "hlsl", "stage": "frag", "seed": 7,
  "status": "pass", "samples": 72, "max_ulp": 1.5, "budget_ratio": 0.25, "target": )j";
  text.insert(text.find("[\n") + 2, " " + lerp + "\"hlsl5.0\"},\n " + lerp + "\"hlsl6.0\"},\n");
  Built b = build(text);
  const std::string& p = b.site.files.at("interpolation/lerp.html");
  const std::string table = p.substr(p.find("precision-sb_lerp-float-float-float"), 4000);
  EXPECT_NE(p.find("<th scope=\"row\">hlsl6.0 (unverified)<sup>"), std::string::npos) << table;
  EXPECT_NE(p.find("<th scope=\"row\">hlsl5.0</th>"), std::string::npos) << table;
  // The footnote: the reason, as check's reports give it.
  EXPECT_NE(p.find("its cells run the same HLSL text through the same glslang compile as hlsl5.0"), std::string::npos) << table;
  EXPECT_NE(harness::unverified_reason("hlsl6.0").find("its cells run the same HLSL text"), std::string::npos);
  EXPECT_EQ(harness::unverified_reason("hlsl5.0"), "");
}

TEST(Site, TwoReportsOfTheSameCellsAreBothShownAndSaidApart) {
  Built b = build();
  Report second;
  std::string e;
  std::string text = kReport;
  const std::string seven = "\"seed\": 7,", nine = "\"seed\": 9,";
  for (std::size_t at; (at = text.find(seven)) != std::string::npos;) text.replace(at, seven.size(), nine);
  ASSERT_TRUE(parse_report(text, "again.json", second, e)) << e;
  b.in.reports.push_back(second);
  Site s = build_site(b.in);
  const std::string& p = s.files.at("interpolation/lerp.html");
  // The two seeds differ: each cell says its report, seed and samples.
  EXPECT_NE(p.find("0.25 <span class=\"u\">1.5 ULP</span> <span class=\"rep\">report 1</span> <span class=\"rep\">seed 7, 72 samples</span><br>"
                   "0.25 <span class=\"u\">1.5 ULP</span> <span class=\"rep\">report 2</span> <span class=\"rep\">seed 9, 72 samples</span>"),
            std::string::npos) << p.substr(p.find("precision-sb_lerp-float-float-float"), 3000);
  const std::string& index = s.files.at("index.html");
  EXPECT_NE(index.find("report 1: <code>check.json</code>"), std::string::npos);
  EXPECT_NE(index.find("report 2: <code>again.json</code></th><td>9</td>"), std::string::npos);
}

TEST(Site, TheCopyReadyBlockIsOneCallIntoTheExporterPerTarget) {
  std::vector<std::string> calls;
  Built b = build(kReport, [&](const std::string& name, pp::Target t, std::string& text, std::string& error) {
    calls.push_back(name + " " + std::string(pp::target_name(t)));
    if (t == pp::Target::es100) {
      error = "no es100 today";
      return false;
    }
    text = "// exported " + name + " for " + std::string(pp::target_name(t)) + "\n";
    return true;
  });
  EXPECT_NE(std::find(calls.begin(), calls.end(), "sb_lerp gl330"), calls.end());
  const std::string& p = b.site.files.at("interpolation/lerp.html");
  EXPECT_NE(p.find("<button type=\"button\" class=\"copy\" data-copy=\"export-sb_lerp-gl330\">"), std::string::npos);
  EXPECT_NE(p.find("<pre id=\"export-sb_lerp-gl330\"><code><span class=\"c\">// exported sb_lerp for gl330</span>"), std::string::npos);
  EXPECT_NE(p.find("es100: the export failed: no es100 today"), std::string::npos);
  // Without an exporter there is no copy-ready block at all (nothing stands in for the export).
  Built plain = build();
  EXPECT_EQ(plain.site.files.at("interpolation/lerp.html").find("Copy-ready"), std::string::npos);
}

TEST(Site, TheSameInputsGiveTheSameBytes) {
  Built a = build(), b = build();
  EXPECT_EQ(a.site.files, b.site.files);
  EXPECT_GE(a.site.files.size(), 28u);  // 24 family pages, index, corrections, notes, css, js
}

TEST(Site, WrittenIntoAFolderMadeIfMissing) {
  const fs::path dir = fs::temp_directory_path() / ("sb_docs_" + std::to_string(::getpid())) / "a" / "site";
  Site s;
  s.files["index.html"] = "x";
  s.files["lighting/phong.html"] = "y";
  ASSERT_EQ(write_site(dir.string(), s), "");
  EXPECT_EQ(slurp(dir / "lighting/phong.html"), "y");
  std::ofstream(dir / "blocker") << "a file";
  s.files["blocker/inside.html"] = "z";
  s.files["index.html"] = "x2";
  s.files["new.html"] = "n";
  const std::string e = write_site(dir.string(), s);
  EXPECT_NE(e.find("blocker"), std::string::npos) << e;
  // All or nothing (issue 23): the pages the set names beside the blocker are not written either.
  EXPECT_EQ(slurp(dir / "index.html"), "x");
  EXPECT_FALSE(fs::exists(dir / "new.html"));
  for (const auto& f : fs::directory_iterator(dir.parent_path())) EXPECT_EQ(f.path().filename().string().find(".site.staging"), std::string::npos);
  fs::remove_all(dir.parent_path().parent_path());
}

}  // namespace
}  // namespace shadebook::docs
