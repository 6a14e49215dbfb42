// tests/tools/hlsl/hlsl_export_test.cpp: shadebook export --lang hlsl. Each construct the library
// (or a GLSL author) uses has its HLSL form or an error naming the function and the construct; the
// whole library's HLSL compiles with glslang's HLSL front end and passes the SPIR-V validator for
// every shader model; none of a SPIR-V round trip's artefacts; the CLI's bad inputs.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "shadebook/export/export.hpp"
#include "shadebook/export/hlsl.hpp"
#include "shadebook/compile/compile.hpp"

namespace shadebook::exporter {
namespace {

const std::string kGlsl = SHADEBOOK_SOURCE_DIR "/glsl";
const std::string kData = SHADEBOOK_SOURCE_DIR "/tests/tools/hlsl/data";

const Library& library() {
  static std::unique_ptr<Library> lib = [] {
    std::string err;
    auto l = Library::open(kGlsl, &err);
    EXPECT_TRUE(l) << err;
    return l;
  }();
  return *lib;
}

std::string diagnostics(const Export& e) {
  std::string s;
  for (const auto& d : e.diagnostics) s += pp::format(d);
  return s;
}

Export hlsl(const Library& lib, std::vector<std::string> roots, const std::string& model = "5.0",
            std::optional<std::string> prefix = std::nullopt, bool banner = false) {
  Options o;
  o.roots = std::move(roots);
  o.language = "hlsl";
  o.shader_model = model;
  o.prefix = prefix;
  o.banner = banner;
  o.proof = "-";
  return run(lib, o);
}

// The whole library: every public function (and so every struct, macro and helper they use).
std::vector<std::string> every_public_function() {
  std::vector<std::string> roots;
  for (const auto& f : library().functions())
    if (f.is_public) roots.push_back(f.signature);
  return roots;
}

// glslang's HLSL front end and the SPIR-V validator over a library's text: every function kept.
compile::Spirv compile(const std::string& text) {
  return compile::spirv_from_hlsl(text + "\n[numthreads(1, 1, 1)]\nvoid main() {}\n", compile::Stage::comp,
                                   "<hlsl export>", true);
}

std::string messages(const compile::Spirv& s) {
  std::string m;
  for (const auto& d : s.diagnostics) m += pp::format(d);
  return m;
}

TEST(HlslLibrary, CompilesAndValidatesForEveryShaderModel) {
  const auto roots = every_public_function();
  ASSERT_GT(roots.size(), 50u);
  for (const auto& model : hlsl::shader_models()) {
    Export e = hlsl(library(), roots, model, std::nullopt, true);
    ASSERT_TRUE(e.ok) << model << ":\n" << diagnostics(e);
    compile::Spirv s = compile(e.text);
    EXPECT_TRUE(s.ok()) << "shader model " << model << ":\n" << messages(s) << "\n" << e.text;
    EXPECT_NE(e.text.find("shader model " + model), std::string::npos);
  }
}

TEST(HlslLibrary, ShaderModelsGiveTheSameCodeForTheLibrary) {
  // The library uses nothing whose HLSL differs between the models (no side effect in an operand of
  // &&, || or ?:, no bool-selecting mix): the code is the same, the banner and requires: lines not.
  const auto roots = every_public_function();
  auto code = [&](const std::string& m) {
    Export e = hlsl(library(), roots, m);
    EXPECT_TRUE(e.ok) << diagnostics(e);
    return std::regex_replace(e.text, std::regex("shader model [0-9.]+"), "shader model M");
  };
  EXPECT_EQ(code("5.0"), code("6.0"));
}

// What a literal SPIR-V round trip leaves in HLSL: param / param_1 copies, _128 temporaries, N_1 / a_1
// renames, SPIRV_Cross_ stage structs, inout where GLSL says in, literals spelt in 30 digits.
struct Artefacts {
  std::size_t params = 0, temporaries = 0, renames = 0, cross = 0, inouts = 0, long_literals = 0;
};

Artefacts artefacts(const std::string& text) {
  Artefacts a;
  static const std::regex ident(R"([A-Za-z_][A-Za-z0-9_]*)"), literal(R"(\b[0-9]\.[0-9]{12,}e[-+]?[0-9]+f\b)");
  static const std::regex param(R"(param(_[0-9]+)?)"), temporary(R"(_[0-9]+)"), rename(R"([A-Za-z][A-Za-z0-9]*_[0-9]+)");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), ident); it != std::sregex_iterator(); ++it) {
    const std::string w = it->str();
    if (std::regex_match(w, param)) ++a.params;
    else if (std::regex_match(w, temporary)) ++a.temporaries;
    else if (std::regex_match(w, rename)) ++a.renames;
    if (w.rfind("SPIRV_Cross", 0) == 0) ++a.cross;
    if (w == "inout") ++a.inouts;
  }
  a.long_literals = static_cast<std::size_t>(std::distance(std::sregex_iterator(text.begin(), text.end(), literal), std::sregex_iterator()));
  return a;
}

TEST(HlslLibrary, HasNoneOfASpirvRoundTripsArtefacts) {
  // The counter finds each artefact in what spirv-cross writes for sb_blinnPhongHalfway (STYLE.md).
  const Artefacts rt = artefacts(
      "float sb_blinnPhongHalfway(float3 N_1, float3 L_1, float3 H, float shininess)\n{\n"
      "    if (dot(N_1, L_1) <= 0.0f) { return 0.0f; }\n    float param = min(dot(N_1, H), 1.0f);\n"
      "    float param_1 = shininess;\n    float _52 = 1.0000000458137049657431332655433e-18f;\n"
      "    return sb_safePow(param, param_1);\n}\nstruct SPIRV_Cross_Input { float4 x : TEXCOORD0; };\n"
      "float4 sb_quatSlerp(float4 q0, inout float4 q1, float t);\n");
  EXPECT_GT(rt.params, 0u);
  EXPECT_GT(rt.temporaries, 0u);
  EXPECT_GT(rt.renames, 0u);
  EXPECT_GT(rt.cross, 0u);
  EXPECT_GT(rt.inouts, 0u);
  EXPECT_GT(rt.long_literals, 0u);
  // The whole library's HLSL has none of them.
  for (const auto& model : hlsl::shader_models()) {
    Export e = hlsl(library(), every_public_function(), model);
    ASSERT_TRUE(e.ok) << diagnostics(e);
    const Artefacts a = artefacts(e.text);
    EXPECT_EQ(a.params, 0u) << model;
    EXPECT_EQ(a.temporaries, 0u) << model;
    EXPECT_EQ(a.renames, 0u) << model;
    EXPECT_EQ(a.cross, 0u) << model;
    EXPECT_EQ(a.inouts, 0u) << model;  // the library has no inout parameter
    EXPECT_EQ(a.long_literals, 0u) << model;
    // The macros stay macros, the doc comments stay.
    EXPECT_NE(e.text.find("#define SB_PI      3.14159265358979323846f"), std::string::npos);
    EXPECT_NE(e.text.find("// Shepperd's method: divide by the largest of 4w^2"), std::string::npos);
  }
}

TEST(HlslLibrary, AnInParameterWrittenInTheBodyStaysIn) {
  Export e = hlsl(library(), {"sb_quatSlerp"});
  ASSERT_TRUE(e.ok) << diagnostics(e);
  EXPECT_NE(e.text.find("float4 sb_quatSlerp(float4 q0, float4 q1, float t) {"), std::string::npos) << e.text;
  EXPECT_NE(e.text.find("        q1 = -q1;"), std::string::npos) << e.text;
}

TEST(HlslLibrary, MatrixFunctionsSayHowAnHlslCallerMultiplies) {
  for (const auto& f : library().functions()) {
    if (!f.is_public) continue;
    const bool matrix = f.signature.find("mat") != std::string::npos || f.display.rfind("mat", 0) == 0;
    Export e = hlsl(library(), {f.signature});
    ASSERT_TRUE(e.ok) << f.signature << "\n" << diagnostics(e);
    // The note stands right above the function's own signature (its definition's first line).
    const std::string name = f.display.substr(f.display.find(' ') + 1, f.display.find('(') - f.display.find(' ') - 1);
    std::vector<std::string> lines;
    std::istringstream in(e.text);
    for (std::string l; std::getline(in, l);) lines.push_back(l);
    bool noted = false, found = false;
    for (std::size_t i = 1; i < lines.size(); ++i)
      if (!lines[i].empty() && lines[i][0] != ' ' && lines[i][0] != '/' && lines[i].find(" " + name + "(") != std::string::npos &&
          lines[i].find("return") == std::string::npos) {
        found = true;
        noted = lines[i - 1].find("mul(n, m)") != std::string::npos;
      }
    ASSERT_TRUE(found) << f.signature << ":\n" << e.text;
    EXPECT_EQ(noted, matrix) << f.signature << ":\n" << e.text;
  }
}

std::unique_ptr<Library> data_library(const std::string& name) {
  std::string err;
  auto l = Library::open(kData + "/" + name, &err);
  EXPECT_TRUE(l) << err;
  return l;
}

TEST(HlslConstructs, EachHasItsHlslForm) {
  auto lib = data_library("constructs");
  ASSERT_TRUE(lib);
  Export e = hlsl(*lib, {"shadebook/hlsl/constructs.glsl"});
  ASSERT_TRUE(e.ok) << diagnostics(e);
  const std::string& t = e.text;
  for (const char* want : {
           "#define SB_HALF 0.5f",                                    // float literal suffixes, macros kept
           "static const float SB_SCALE = 2.0f;",                     // const globals
           "    float3 a;\n    float b;\n",                           // struct fields, precision dropped
           "return (x - y * floor(x / y));",                          // GLSL's mod, not fmod
           "return atan2(y, x);",                                     // atan(y, x)
           "lerp(v, float3(1.0f, 1.0f, 1.0f), t) * rsqrt(t) + frac(v)",  // mix, splat, inversesqrt, fract
           "float4(s, s, s, s) + float4(SB_HALF, SB_HALF, SB_HALF, SB_HALF) + (float4)(s * 2.0f)",  // splats
           "return v.xyz + (v * 2.0f).xyz;",                          // vec3(vec4)
           "return (float3x3)m;",                                     // mat3(mat4)
           "float4x4(float4(m[0].x, m[0].y, m[0].z, 0.0f), float4(m[1].x, m[1].y, m[1].z, 0.0f), "
           "float4(m[2].x, m[2].y, m[2].z, 0.0f), float4(0.0f, 0.0f, 0.0f, 1.0f))",  // mat4(mat3)
           "float3x3(s, 0.0f, 0.0f, 0.0f, s, 0.0f, 0.0f, 0.0f, s)",   // mat3(scalar)
           "sb_Pair p = {a, b};",                                     // struct constructor
           "return all(a == b);",                                     // vector ==
           "return (any(a[0] != b[0]) || any(a[1] != b[1]));",        // matrix !=
           "return (a < b);",                                         // lessThan
           "any((a >= b)) && !all((a == b))",                         // greaterThanEqual, equal
           "return v.xy + v.zw;",                                     // .stpq
           "void sb_outs(in float3 a, out float3 b, inout float c)",  // qualifiers kept
           "float sb_writesIn(float x) { x = x * SB_SCALE; return x; }",  // in stays in
           "return mul(m, v);",                                       // v * m
           "return mul(v, m);",                                       // m * v
           "c = mul(b, c); return mul(b, a) + c;",                    // *= and m * n
           "float sb_precision(float x) { float y = x; return y; }",  // precision qualifiers
       })
    EXPECT_NE(t.find(want), std::string::npos) << "missing: " << want << "\n" << t;
  compile::Spirv s = compile(t);
  EXPECT_TRUE(s.ok()) << messages(s) << "\n" << t;
}

TEST(HlslConstructs, WithoutAnHlslFormAreErrorsNamingFunctionAndConstruct) {
  auto lib = data_library("bad");
  ASSERT_TRUE(lib);
  struct Case {
    std::string root, model, where, what;
  };
  for (const Case& c : {Case{"sb_invert", "5.0", "shadebook/hlsl/bad.glsl:8:12: error: sb_invert", "inverse() has no HLSL form"},
                        Case{"sb_point", "5.0", "shadebook/hlsl/bad.glsl:11:", "'point' is a keyword, reserved word or intrinsic of HLSL"},
                        Case{"sb_sideEffect", "5.0", "shadebook/hlsl/bad.glsl:17:", "side effect"}}) {
    Export e = hlsl(*lib, {c.root}, c.model);
    EXPECT_FALSE(e.ok) << c.root;
    EXPECT_TRUE(e.text.empty());
    const std::string d = diagnostics(e);
    EXPECT_NE(d.find(c.where), std::string::npos) << d;
    EXPECT_NE(d.find(c.what), std::string::npos) << d;
    EXPECT_NE(d.find(c.root), std::string::npos) << d;
  }
  // Shader model 6.0 (HLSL 2021) short-circuits &&: the side effect is then GLSL's meaning.
  Export e6 = hlsl(*lib, {"sb_sideEffect"}, "6.0");
  EXPECT_TRUE(e6.ok) << diagnostics(e6);
  EXPECT_TRUE(compile(e6.text).ok()) << messages(compile(e6.text));
}

TEST(HlslConstructs, TheRequiresLineNamesTheLowestShaderModelTheTextNeeds) {
  auto lib = data_library("bad");
  ASSERT_TRUE(lib);
  // A file whose text relies on 6.0's short-circuit says 6.0, and is an error under 5.0.
  Export e6 = hlsl(*lib, {"sb_shortCircuit"}, "6.0");
  ASSERT_TRUE(e6.ok) << diagnostics(e6);
  EXPECT_NE(e6.text.find(" * requires: HLSL, shader model 6.0 and later"), std::string::npos) << e6.text;
  EXPECT_NE(e6.text.find("bool c = b && (++j > 2);"), std::string::npos) << e6.text;
  Export e5 = hlsl(*lib, {"sb_shortCircuit"}, "5.0");
  EXPECT_FALSE(e5.ok);
  EXPECT_NE(diagnostics(e5).find("shadebook/hlsl/short_circuit.glsl:11:"), std::string::npos) << diagnostics(e5);
  // The library needs nothing of 6.0: its files say 5.0 whichever model is asked for.
  for (const char* model : {"5.0", "6.0"}) {
    Export e = hlsl(library(), {"sb_lambert"}, model);
    ASSERT_TRUE(e.ok) << diagnostics(e);
    EXPECT_NE(e.text.find(" * requires: HLSL, shader model 5.0 and later"), std::string::npos) << model << "\n" << e.text;
    EXPECT_EQ(e.text.find("6.0"), std::string::npos) << model << "\n" << e.text;
  }
}

TEST(HlslConstructs, TheLibrarysUniformBlockIsAnErrorNamingIt) {
  Options o;
  o.roots = {"sb_fixedFunction_lightingBlock"};
  o.language = "hlsl";
  o.defines = {{"SB_FF_UNIFORM_BLOCK", "1"}};
  o.proof = "-";
  Export e = run(library(), o);
  EXPECT_FALSE(e.ok);
  const std::string d = diagnostics(e);
  EXPECT_NE(d.find("shadebook/lighting/fixed_function.glsl:"), std::string::npos) << d;
  EXPECT_TRUE(d.find("interface block") != std::string::npos || d.find("only GLSL defines") != std::string::npos) << d;
}

TEST(HlslNames, PrefixRenamesAndCollidesWithHlslsIntrinsics) {
  Export e = hlsl(library(), {"sb_blinnPhong"}, "5.0", std::string("eng_"));
  ASSERT_TRUE(e.ok) << diagnostics(e);
  EXPECT_NE(e.text.find("float eng_blinnPhong(float3 N, float3 L, float3 V, float shininess)"), std::string::npos) << e.text;
  EXPECT_EQ(e.text.find("sb_"), std::string::npos) << e.text;
  EXPECT_NE(e.text.find("ENG_TINY"), std::string::npos);
  // sb_lerp without a prefix is HLSL's lerp.
  Export c = hlsl(library(), {"sb_lerp(float,float,float)"}, "5.0", std::string(""));
  EXPECT_FALSE(c.ok);
  EXPECT_NE(diagnostics(c).find("renaming sb_lerp to lerp collides with 'lerp'"), std::string::npos) << diagnostics(c);
}

TEST(HlslExportFunction, OneCallGivesOneFunctionsHlsl) {
  const LibraryFunction* fn = nullptr;
  for (const auto& f : library().functions())
    if (f.signature == "sb_attenuation(float,float,float,float)") fn = &f;
  ASSERT_NE(fn, nullptr);
  Export e = export_function(library(), *fn, "hlsl", "6.0");
  ASSERT_TRUE(e.ok) << diagnostics(e);
  EXPECT_NE(e.text.find("float sb_attenuation(float d, float kc, float kl, float kq) {"), std::string::npos);
  EXPECT_EQ(e.text.find("// Exported by"), std::string::npos);  // no banner
  Export g = export_function(library(), *fn, "glsl");
  ASSERT_TRUE(g.ok) << diagnostics(g);
  EXPECT_NE(g.text.find("float sb_attenuation(float d, float kc, float kl, float kq) {"), std::string::npos);
}

// --- the command line -------------------------------------------------------------------------

struct Cli {
  int status = -1;
  std::string out, err;
};

Cli shadebook(const std::string& args) {
  namespace fs = std::filesystem;
  const fs::path tmp = fs::temp_directory_path() / ("shadebook_hlsl_cli_" + std::to_string(::getpid()));
  fs::create_directories(tmp);
  const std::string o = (tmp / "out").string(), e = (tmp / "err").string();
  int st = std::system((std::string(SHADEBOOK_EXE) + " " + args + " >" + o + " 2>" + e).c_str());
  Cli r;
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  auto slurp = [](const std::string& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  };
  r.out = slurp(o);
  r.err = slurp(e);
  fs::remove_all(tmp);
  return r;
}

TEST(HlslCli, UnknownLanguageListsTheSupportedOnes) {
  Cli r = shadebook("export --lang msl sb_lambert");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("unknown language 'msl' (glsl, hlsl, wgsl)"), std::string::npos) << r.err;
  Cli c = shadebook("check --lang msl");
  EXPECT_EQ(c.status, 2);
  EXPECT_NE(c.err.find("unknown language 'msl' (glsl, hlsl, wgsl, all)"), std::string::npos) << c.err;
}

TEST(HlslCli, UnsupportedShaderModelIsAUsageError) {
  Cli r = shadebook("export --lang hlsl --shader-model 4.0 sb_lambert");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("unknown shader model '4.0' (5.0, 6.0)"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
  Cli g = shadebook("export --shader-model 6.0 sb_lambert");
  EXPECT_EQ(g.status, 2);
  EXPECT_NE(g.err.find("--shader-model is for --lang hlsl"), std::string::npos) << g.err;
  Cli c = shadebook("check --lang hlsl --shader-model 6.6");
  EXPECT_EQ(c.status, 2);
  EXPECT_NE(c.err.find("unknown shader model '6.6'"), std::string::npos) << c.err;
}

TEST(HlslCli, BadRootsAreTheGlslExportsErrors) {
  for (const char* roots : {"sb_lambertt", "'sb_safeNormalize(vec5,vec3)'", "shadebook/nothing.glsl", "'sb_zz*'", ""}) {
    Cli g = shadebook(std::string("export ") + roots);
    Cli h = shadebook(std::string("export --lang hlsl ") + roots);
    EXPECT_NE(g.status, 0) << roots;
    EXPECT_EQ(h.status, g.status) << roots << "\n" << h.err;
    EXPECT_EQ(h.err, g.err) << roots;
    EXPECT_TRUE(h.out.empty()) << roots;
  }
}

TEST(HlslCli, ConstructWithoutHlslFormWritesNothing) {
  namespace fs = std::filesystem;
  const fs::path out = fs::temp_directory_path() / ("shadebook_hlsl_out_" + std::to_string(::getpid()) + ".hlsl");
  fs::remove(out);
  Cli r = shadebook("export --lang hlsl --glsl " + kData + "/bad sb_invert -o " + out.string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("shadebook/hlsl/bad.glsl:8:12: error: sb_invert"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

// The whole library through the program, which reads its build's index of glslang's answers: every
// file's graph is its own (an index read for several files once gave one file another's, and the
// export stopped with "compiled out for every target").
TEST(HlslCli, TheWholeLibraryExportsInBothLanguages) {
  for (const char* lang : {"glsl", "hlsl"}) {
    Cli r = shadebook(std::string("export --lang ") + lang + " 'sb_*'");
    ASSERT_EQ(r.status, 0) << lang << ":\n" << r.err;
    for (const auto& f : library().functions())
      if (f.is_public) {
        EXPECT_NE(r.out.find(" " + f.name + "("), std::string::npos) << lang << ": " << f.signature;
      }
  }
  // The bundle file in GLSL (in HLSL it brings fixed_function.glsl's uniform block: an error).
  Cli bundle = shadebook("export shadebook.glsl");
  EXPECT_EQ(bundle.status, 0) << bundle.err;
}

// The GLSL export's outputs in HLSL: -o written whole, its depfile, a C++ header, --prefix.
TEST(HlslCli, WritesAFileADepfileAndACppHeader) {
  namespace fs = std::filesystem;
  const fs::path tmp = fs::temp_directory_path() / ("shadebook_hlsl_files_" + std::to_string(::getpid()));
  fs::create_directories(tmp);
  const std::string hlsl_out = (tmp / "lighting.hlsl").string(), hpp = (tmp / "lighting.hpp").string();
  Cli r = shadebook("export --lang hlsl --prefix eng_ -o " + hlsl_out + " -MD sb_blinnPhong");
  ASSERT_EQ(r.status, 0) << r.err;
  auto slurp = [](const std::string& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  };
  const std::string text = slurp(hlsl_out);
  EXPECT_NE(text.find("float eng_blinnPhong(float3 N, float3 L, float3 V, float shininess)"), std::string::npos) << text;
  const std::string dep = slurp(hlsl_out + ".d");
  EXPECT_EQ(dep.rfind(hlsl_out + ":", 0), 0u) << dep;
  EXPECT_NE(dep.find("glsl/shadebook/lighting/blinn_phong.glsl"), std::string::npos) << dep;
  Cli c = shadebook("export --lang hlsl --emit cpp --symbol engine::hlsl::lighting -o " + hpp + " sb_blinnPhong");
  ASSERT_EQ(c.status, 0) << c.err;
  const std::string header = slurp(hpp);
  EXPECT_NE(header.find("namespace engine::hlsl {"), std::string::npos) << header;
  EXPECT_NE(header.find("inline constexpr std::string_view lighting ="), std::string::npos) << header;
  EXPECT_NE(header.find("float3 N, float3 L"), std::string::npos) << header;
  fs::remove_all(tmp);
}

TEST(HlslCli, WritesHlslWithItsBanner) {
  Cli r = shadebook("export --lang hlsl --shader-model 6.0 --guard MY_LIGHTING_HLSL sb_phong");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("as HLSL, translated from its GLSL library"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("//   language:  HLSL for shader model 6.0"), std::string::npos) << r.out;
  // What glslang cannot prove of 6.0 (it compiles the one text for both models) the banner says.
  EXPECT_NE(r.out.find("shader model 6.0 unverified: glslang compiles it as the 5.0 text (no DXC here)"), std::string::npos) << r.out;
  Cli five = shadebook("export --lang hlsl --shader-model 5.0 sb_phong");
  ASSERT_EQ(five.status, 0) << five.err;
  EXPECT_EQ(five.out.find("unverified"), std::string::npos) << five.out;
  EXPECT_NE(r.out.find("#ifndef MY_LIGHTING_HLSL"), std::string::npos);
  EXPECT_NE(r.out.find("float3 R = reflect(-L, N);"), std::string::npos);
  EXPECT_EQ(r.out.find("#version"), std::string::npos);
}

}  // namespace
}  // namespace shadebook::exporter
