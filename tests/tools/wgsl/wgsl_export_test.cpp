// tests/tools/wgsl/wgsl_export_test.cpp: shadebook export --lang wgsl. The writer's constructs; the
// whole library's WGSL compiled by Chromium's Tint (WebGPU on SwiftShader's Vulkan: Dawn's
// getCompilationInfo and a compute pipeline calling every function), a compute shader that runs
// the constructs whose meaning WGSL spells differently (GLSL's mod with negative operands, out
// parameters, a written in parameter, select and if) and reads back their values; the CLI's bad
// inputs.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "shadebook/browser/browser.hpp"
#include "shadebook/export/export.hpp"

namespace shadebook::exporter {
namespace {

namespace fs = std::filesystem;
const std::string kGlsl = SHADEBOOK_SOURCE_DIR "/glsl";
const std::string kData = SHADEBOOK_SOURCE_DIR "/tests/tools/wgsl/data";

std::unique_ptr<Library> open_library(const std::string& root) {
  std::string err;
  auto l = Library::open(root, &err);
  EXPECT_TRUE(l) << err;
  return l;
}

std::string diagnostics(const Export& e) {
  std::string s;
  for (const auto& d : e.diagnostics) s += pp::format(d);
  return s;
}

Export wgsl(const Library& lib, std::vector<std::string> roots, std::optional<std::string> prefix = std::nullopt,
            std::vector<std::pair<std::string, std::string>> defines = {}) {
  Options o;
  o.roots = std::move(roots);
  o.language = "wgsl";
  o.prefix = prefix;
  o.banner = false;
  o.proof = "-";
  o.defines = std::move(defines);
  return run(lib, o);
}

// What Tint and WebGPU say of a module, and the f32 values its entry point wrote.
struct Gpu {
  std::string adapter;
  std::vector<std::string> messages;  // getCompilationInfo: "error 12:5 ..."
  std::string validation;             // the validation error scope's message, "" none
  std::vector<double> values;
};

// Compiles `code` in a real chromium-headless-shell's WebGPU (Dawn, Tint, SwiftShader) and, when
// `outputs` > 0, runs its @compute main once with a storage buffer of that many f32 at binding 0.
Gpu run_webgpu(const std::string& code, int outputs) {
  browser::Options bo;
  bo.extra_args = {"--enable-unsafe-webgpu", "--enable-features=Vulkan"};
  browser::Browser b(bo);
  browser::Page page = b.new_page();
  const fs::path dir = fs::temp_directory_path() / ("shadebook_wgsl_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "index.html") << "<!doctype html><title>wgsl</title>\n";
  page.navigate("file://" + (dir / "index.html").string());
  const std::string js = R"((async (code, outputs) => {
    const adapter = await navigator.gpu.requestAdapter({forceFallbackAdapter: true});
    if (!adapter) return {adapter: '', messages: ['no WebGPU adapter'], validation: '', values: []};
    const device = await adapter.requestDevice();
    device.pushErrorScope('validation');
    const module = device.createShaderModule({code});
    const info = await module.getCompilationInfo();
    const messages = info.messages.map(m => m.type + ' ' + m.lineNum + ':' + m.linePos + ' ' + m.message);
    let values = [];
    if (!info.messages.some(m => m.type === 'error')) {
      const pipeline = device.createComputePipeline({layout: 'auto', compute: {module, entryPoint: 'main'}});
      if (outputs > 0) {
        const size = outputs * 4;
        const buf = device.createBuffer({size, usage: GPUBufferUsage.STORAGE | GPUBufferUsage.COPY_SRC});
        const read = device.createBuffer({size, usage: GPUBufferUsage.MAP_READ | GPUBufferUsage.COPY_DST});
        const group = device.createBindGroup({layout: pipeline.getBindGroupLayout(0), entries: [{binding: 0, resource: {buffer: buf}}]});
        const enc = device.createCommandEncoder();
        const pass = enc.beginComputePass();
        pass.setPipeline(pipeline);
        pass.setBindGroup(0, group);
        pass.dispatchWorkgroups(1);
        pass.end();
        enc.copyBufferToBuffer(buf, 0, read, 0, size);
        device.queue.submit([enc.finish()]);
        await read.mapAsync(GPUMapMode.READ);
        values = Array.from(new Float32Array(read.getMappedRange()));
      }
    }
    const err = await device.popErrorScope();
    const ai = adapter.info || {};
    return {adapter: (ai.vendor || '') + '/' + (ai.architecture || ''), messages, validation: err ? err.message : '', values};
  }))";
  const nlohmann::json r = page.evaluate(js + "(" + nlohmann::json(code).dump() + ", " + std::to_string(outputs) + ")");
  fs::remove_all(dir);
  Gpu g;
  g.adapter = r.value("adapter", "");
  for (const auto& m : r["messages"]) g.messages.push_back(m.get<std::string>());
  g.validation = r.value("validation", "");
  for (const auto& v : r["values"]) g.values.push_back(v.get<double>());
  return g;
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& m : v) s += m + "\n";
  return s;
}

// A @compute main that calls every function of `text` once with zero values ("_ = f(f32(), vec3f());").
std::string caller_of(const std::string& text) {
  std::string body;
  const std::regex fn(R"(\nfn (\w+)\(([^)]*)\)( -> )?)");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), fn); it != std::sregex_iterator(); ++it) {
    const std::string name = (*it)[1], params = (*it)[2];
    std::vector<std::string> args;
    int depth = 0;
    std::string cur;
    for (char c : params + ",") {
      if (c == '<') ++depth;
      if (c == '>') --depth;
      if (c == ',' && depth == 0) {
        const auto colon = cur.find(':');
        if (colon != std::string::npos) {
          std::string t = cur.substr(colon + 1);
          t.erase(0, t.find_first_not_of(" \n"));
          args.push_back(t + "()");
        }
        cur.clear();
        continue;
      }
      cur += c;
    }
    std::string call = name + "(";
    for (std::size_t i = 0; i < args.size(); ++i) call += (i ? ", " : "") + args[i];
    call += ")";
    body += std::string("    ") + ((*it)[3].matched ? "_ = " : "") + call + ";\n";
  }
  return text + "\n@compute @workgroup_size(1)\nfn main() {\n" + body + "}\n";
}

std::vector<std::string> every_public_function(const Library& lib) {
  std::vector<std::string> roots;
  for (const auto& f : lib.functions())
    if (f.is_public) roots.push_back(f.signature);
  return roots;
}

TEST(WgslLibrary, EveryPublicFunctionCompilesInTintAndDropsIntoAComputeShader) {
  auto lib = open_library(kGlsl);
  Export e = wgsl(*lib, every_public_function(*lib));
  ASSERT_TRUE(e.ok) << diagnostics(e);
  const std::string module = caller_of(e.text);
  EXPECT_GT(std::count(module.begin(), module.end(), ';'), 100);
  Gpu g = run_webgpu(module, 0);
  EXPECT_NE(g.adapter.find("google"), std::string::npos) << g.adapter;  // SwiftShader's fallback adapter
  EXPECT_TRUE(g.messages.empty()) << joined(g.messages) << module;
  EXPECT_EQ(g.validation, "") << module;
}

TEST(WgslLibrary, WithAPrefixTheNamesAreTheEnginesAndStillCompile) {
  auto lib = open_library(kGlsl);
  Export e = wgsl(*lib, {"sb_safeNormalize(vec3,vec3)", "sb_lerp(vec3,vec3,float)", "sb_blinnPhong"}, "my_");
  ASSERT_TRUE(e.ok) << diagnostics(e);
  EXPECT_NE(e.text.find("fn my_safeNormalize3(v: vec3f, fallback: vec3f) -> vec3f"), std::string::npos) << e.text;
  EXPECT_NE(e.text.find("fn my_lerp3("), std::string::npos) << e.text;
  EXPECT_EQ(e.text.find("sb_"), std::string::npos) << e.text;
  Gpu g = run_webgpu(caller_of(e.text), 0);
  EXPECT_TRUE(g.messages.empty()) << joined(g.messages) << e.text;
}

TEST(WgslConstructs, EachHasItsWgslForm) {
  auto lib = open_library(kData + "/constructs");
  ASSERT_TRUE(lib);
  Export e = wgsl(*lib, {"shadebook/wgsl/constructs.glsl"});
  ASSERT_TRUE(e.ok) << diagnostics(e);
  const std::string& t = e.text;
  for (const char* want : {
           "const SB_HALF: f32 = 0.5;",                                // #define -> typed const
           "const SB_COUNT: i32 = 3;",
           "const SB_SCALE_DEFAULT: f32 = 2.0;",                       // #ifndef decided: taken
           "const SB_WHICH: i32 = 2;",                                 // #ifdef VULKAN: WGSL is not Vulkan GLSL
           "const SB_SCALE: f32 = 2.0;",                               // const global
           "struct sb_Pair {\n    a: vec3f,\n    b: f32,\n}",           // fields, precision dropped
           "fn sb_mod(x: f32, y: f32) -> f32 { return (x - y * floor(x / y)); }",  // GLSL's mod, never %
           "fn sb_mod3(x: vec3f, y: f32) -> vec3f {",                  // an overload's name
           "return atan2(y, x);",
           "return f32(i) * x + f32(i) + 1.0;",                        // int / float mixes written out
           "fn sb_outs(a: vec3f, b: ptr<function, vec3f>, c: ptr<function, f32>) { *b = a; *c += 1.0; }",
           "var b: vec3f; sb_outs(vec3f(1.0), &b, &c);",               // & at the call site
           "fn sb_writesIn(x_in: f32) -> f32 { var x = x_in; x = x * SB_SCALE; return x; }",  // a local copy
           "{ if (x > 0.0) { return sqrt(x); } else { return 0.0; } }",  // unsafe: an if
           "return select(-x, x * SB_HALF, x > 0.0);",                 // safe: select
           "for (var i: i32 = 0; i < SB_COUNT; i++) { if (i < n) { s += i; } }",  // ++i, braces
           "let p: sb_Pair = sb_Pair(a, b);",                          // let, struct constructor
           "return all(a == b);",
           "v = vec4f(x, v.w);",                                       // v.xyz = x
           "return v.xy + v.zw;",                                      // .stpq
           "return mat3x3f(m[0].xyz, m[1].xyz, m[2].xyz);",            // mat3(mat4)
       })
    EXPECT_NE(t.find(want), std::string::npos) << "missing: " << want << "\n" << t;
  for (const char* never : {"#", "%", "?", "inout", "highp", "++i"}) EXPECT_EQ(t.find(never), std::string::npos) << never << "\n" << t;
}

TEST(WgslConstructs, RunInWebGpuWithGlslsMeaning) {
  auto lib = open_library(kData + "/constructs");
  ASSERT_TRUE(lib);
  Export e = wgsl(*lib, {"shadebook/wgsl/constructs.glsl"});
  ASSERT_TRUE(e.ok) << diagnostics(e);
  const std::string module = e.text + R"(
@group(0) @binding(0) var<storage, read_write> outputs: array<f32>;
@compute @workgroup_size(1)
fn main() {
    outputs[0] = sb_mod(-1.0, 3.0);
    outputs[1] = sb_mod(1.0, -3.0);
    outputs[2] = sb_mod3(vec3f(-7.5, 5.5, -0.25), 2.0).x;
    outputs[3] = -1.0 % 3.0 + 0.0 * outputs[0];
    outputs[4] = sb_callsOuts(1.0);
    outputs[5] = sb_keepsCaller(3.0);
    outputs[6] = sb_safeSide(-4.0);
    outputs[7] = sb_safeSide(4.0);
    outputs[8] = f32(sb_loop(2));
    outputs[9] = sb_mixed(2, 1.5);
    outputs[10] = sb_setXyz(vec4f(0.0, 0.0, 0.0, 7.0), vec3f(1.0, 2.0, 3.0)).w;
    outputs[11] = sb_which();
    outputs[12] = sb_bothSafe(-3.0);
}
)";
  Gpu g = run_webgpu(module, 13);
  ASSERT_TRUE(g.messages.empty()) << joined(g.messages) << module;
  ASSERT_EQ(g.validation, "");
  ASSERT_EQ(g.values.size(), 13u);
  EXPECT_EQ(g.values[0], 2.0);    // GLSL's mod(-1, 3) = 2: floor-based
  EXPECT_EQ(g.values[1], -2.0);   // mod(1, -3) = -2
  EXPECT_EQ(g.values[2], 0.5);    // mod(-7.5, 2) = 0.5
  EXPECT_EQ(g.values[3], -1.0);   // WGSL's own % truncates: what the export must never write for mod
  EXPECT_EQ(g.values[4], 3.0);    // b.x = 1 through the pointer, c = 1 + 1
  EXPECT_EQ(g.values[5], 9.0);    // the caller's y stays 3; sb_writesIn gives 6
  EXPECT_EQ(g.values[6], 0.0);
  EXPECT_EQ(g.values[7], 2.0);
  EXPECT_EQ(g.values[8], 1.0);    // 0 + 1 for i < 2
  EXPECT_EQ(g.values[9], 6.0);    // 2 * 1.5 + 2 + 1
  EXPECT_EQ(g.values[10], 7.0);   // v.xyz = x keeps w
  EXPECT_EQ(g.values[11], 4.0);   // SB_WHICH 2 (not VULKAN) * SB_SCALE_DEFAULT 2.0
  EXPECT_EQ(g.values[12], 3.0);
}

TEST(WgslConstructs, DefinesDecideTheConditionals) {
  auto lib = open_library(kData + "/constructs");
  ASSERT_TRUE(lib);
  Export e = wgsl(*lib, {"sb_which"}, std::nullopt, {{"SB_SCALE_DEFAULT", "3.0"}});
  ASSERT_TRUE(e.ok) << diagnostics(e);
  EXPECT_EQ(e.text.find("const SB_SCALE_DEFAULT: f32 = 2.0;"), std::string::npos) << e.text;
}

TEST(WgslConstructs, WithoutAWgslFormAreErrorsNamingFunctionAndConstruct) {
  auto lib = open_library(kData + "/bad");
  ASSERT_TRUE(lib);
  struct Case {
    std::string root, where, what;
  };
  for (const Case& c : {Case{"sb_nan", "shadebook/wgsl/bad.glsl:10:12: error: sb_nan", "isnan() has no WGSL form"},
                        Case{"sb_twice", "shadebook/wgsl/bad.glsl:14:12: error: sb_twice", "the function-like macro SB_TWICE has no WGSL"},
                        Case{"sb_deep", "shadebook/wgsl/bad.glsl:18:", "this '?:' has an operand"},
                        Case{"sb_doWhile", "shadebook/wgsl/bad.glsl:23:5: error: sb_doWhile", "do ... while has no WGSL form"}}) {
    Export e = wgsl(*lib, {c.root});
    EXPECT_FALSE(e.ok) << c.root;
    EXPECT_TRUE(e.text.empty());
    const std::string d = diagnostics(e);
    EXPECT_NE(d.find(c.where), std::string::npos) << d;
    EXPECT_NE(d.find(c.what), std::string::npos) << d;
  }
}

TEST(WgslNames, OverloadsThatWouldShareANameAreAnError) {
  auto lib = open_library(kData + "/bad");
  ASSERT_TRUE(lib);
  Export e = wgsl(*lib, {"sb_pick"});
  EXPECT_FALSE(e.ok);
  const std::string d = diagnostics(e);
  EXPECT_NE(d.find("sb_pick(vec2,float) and sb_pick(float,float)"), std::string::npos) << d;
  EXPECT_NE(d.find("would both be sb_pick_2 in WGSL, which has no overloading"), std::string::npos) << d;
  // One of them alone collides just the same: a name never depends on what else is exported.
  Export one = wgsl(*lib, {"sb_pick(float,float)"});
  EXPECT_TRUE(one.ok) << diagnostics(one);
  EXPECT_NE(one.text.find("fn sb_pick_2(a: f32, b: f32) -> f32"), std::string::npos) << one.text;
}

TEST(WgslNames, OverloadNamesFollowTheScheme) {
  auto lib = open_library(kGlsl);
  Export e = wgsl(*lib, {"sb_lerp", "sb_vertexNormal", "sb_bilinear", "sb_flipHandedness", "sb_spotFactor"});
  ASSERT_TRUE(e.ok) << diagnostics(e);
  for (const char* want : {"fn sb_lerp(", "fn sb_lerp2(", "fn sb_lerp3(", "fn sb_lerp4(",  // by return size
                           "fn sb_vertexNormal_1(", "fn sb_vertexNormal_6(",             // same return: by count
                           "fn sb_bilinear_5(", "fn sb_bilinear3_7(",                   // both
                           "fn sb_flipHandedness3(", "fn sb_flipHandedness3x3(", "fn sb_flipHandedness4x4(",
                           "fn sb_spotFactor_3(", "fn sb_spotFactor_4("})
    EXPECT_NE(e.text.find(want), std::string::npos) << want;
}

TEST(WgslNames, ANameThatBecomesAWgslBuiltinIsAnError) {
  auto lib = open_library(kGlsl);
  // --prefix '' makes sb_smoothstep WGSL's own smoothstep, whose calls it would take over.
  Export e = wgsl(*lib, {"sb_smoothstep"}, "");
  EXPECT_FALSE(e.ok);
  EXPECT_NE(diagnostics(e).find("renaming sb_smoothstep to smoothstep collides with 'smoothstep', a keyword, reserved word "
                                "or built-in function of WGSL"), std::string::npos) << diagnostics(e);
  Export r = wgsl(*lib, {"SB_PI", "sb_lambert"}, "");
  EXPECT_TRUE(r.ok) << diagnostics(r);
  EXPECT_NE(r.text.find("const PI: f32 = 3.14159265358979323846;"), std::string::npos) << r.text;
  EXPECT_NE(r.text.find("fn lambert(N: vec3f, L: vec3f) -> f32"), std::string::npos) << r.text;
}

struct Cli {
  int status = -1;
  std::string out, err;
};

Cli shadebook(const std::string& args) {
  const fs::path tmp = fs::temp_directory_path() / ("shadebook_wgsl_cli_" + std::to_string(::getpid()));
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

TEST(WgslCli, GlslOnlyOptionsAreUsageErrors) {
  struct Case {
    std::string args, says;
  };
  for (const Case& c : {Case{"--target es300", "--target names a GLSL version; WGSL has no versions"},
                        Case{"--shader-model 5.0", "--shader-model is for --lang hlsl"},
                        Case{"--guard MY_GUARD", "--guard is GLSL's and HLSL's #ifndef; WGSL has no preprocessor"},
                        Case{"--engine three", "takes GLSL (the engine compiles GLSL itself), not --lang wgsl"}}) {
    Cli r = shadebook("export --lang wgsl " + c.args + " sb_lambert");
    EXPECT_EQ(r.status, 2) << c.args << ": " << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << c.args << ": " << r.err;
    EXPECT_TRUE(r.out.empty());
  }
}

TEST(WgslCli, APrefixThatIsAWgslKeywordOrReservedWordIsAUsageError) {
  for (const char* p : {"fn", "let", "ptr", "override", "var", "enable"}) {
    Cli r = shadebook(std::string("export --lang wgsl --prefix ") + p + " sb_lambert");
    EXPECT_EQ(r.status, 2) << p << ": " << r.err;
    EXPECT_NE(r.err.find(std::string("--prefix '") + p + "' is a WGSL keyword or reserved word"), std::string::npos) << r.err;
  }
  Cli ok = shadebook("export --lang wgsl --prefix fn_ sb_lambert");
  EXPECT_EQ(ok.status, 0) << ok.err;
  EXPECT_NE(ok.out.find("fn fn_lambert(N: vec3f, L: vec3f) -> f32"), std::string::npos) << ok.out;
}

TEST(WgslCli, CollidingOverloadsWriteNothing) {
  Cli r = shadebook("export --lang wgsl --glsl " + kData + "/bad sb_pick");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_TRUE(r.out.empty());
  EXPECT_NE(r.err.find("in WGSL, which has no overloading"), std::string::npos) << r.err;
}

TEST(WgslCli, WritesAFileADepfileACppHeaderAndItsBanner) {
  const fs::path tmp = fs::temp_directory_path() / ("shadebook_wgsl_out_" + std::to_string(::getpid()));
  fs::create_directories(tmp);
  const std::string out = (tmp / "lit.wgsl").string();
  Cli r = shadebook("export --lang wgsl -MD -o " + out + " sb_safeNormalize");
  EXPECT_EQ(r.status, 0) << r.err;
  std::ifstream in(out);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string t = ss.str();
  EXPECT_NE(t.find("as WGSL, translated from its GLSL library"), std::string::npos) << t;
  EXPECT_NE(t.find("//   functions: sb_safeNormalize2(vec2f,vec2f), sb_safeNormalize3(vec3f,vec3f),\n"
                    "//              sb_safeNormalize4(vec4f,vec4f)"), std::string::npos) << t;
  EXPECT_NE(t.find("//   names:     WGSL has no overloading: an overloaded function's name takes its"), std::string::npos) << t;
  EXPECT_NE(t.find("//   language:  WGSL"), std::string::npos) << t;
  EXPECT_TRUE(fs::exists(tmp / "lit.wgsl.d"));
  Cli cpp = shadebook("export --lang wgsl --emit cpp --symbol kLit sb_lambert");
  EXPECT_EQ(cpp.status, 0) << cpp.err;
  EXPECT_NE(cpp.out.find("kLit"), std::string::npos);
  EXPECT_NE(cpp.out.find("fn sb_lambert(N: vec3f, L: vec3f) -> f32"), std::string::npos) << cpp.out;
  fs::remove_all(tmp);
}

}  // namespace
}  // namespace shadebook::exporter
