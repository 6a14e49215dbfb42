// Proof against the reference compiler (issue 2): for every library file and every shader of the
// differential corpus, glslangValidator compiles (a) shadebook's flattened output and (b) the
// original through glslang's own GL_GOOGLE_include_directive support and glslangValidator's own
// includer (its DirStackFileIncluder, with -I the roots shadebook searches). Stripped of debug
// information, the SPIR-V must be identical, word for word. Both sides are the same program with
// the same flags (--keep-uncalled: every function of a library file is in its module, called or
// not): the only difference is who resolved the #includes.
//
// What glslang cannot judge: glslangValidator's includer has no <system> includes ("including
// system headers not implemented") and glslang 12 does not implement #pragma once (a warning,
// then the file again). A case whose include closure uses either is compared against this test's
// own includer instead (ImitationIncluder: shadebook's search order and #pragma once, written
// here), which proves only that the flatten and that imitation agree; those cases are listed by
// name (kNotJudgedByGlslang), so a new one is noticed.
#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>
#include <spirv-tools/libspirv.hpp>
#include <spirv-tools/optimizer.hpp>
#include <sstream>
#include <cstring>

#include "shadebook/preprocess/preprocess.hpp"

namespace fs = std::filesystem;
namespace pp = shadebook::pp;

namespace {

const fs::path kCorpus = fs::path(SHADEBOOK_SOURCE_DIR) / "tests/tools/preprocess/data/differential";
const fs::path kLibrary = fs::path(SHADEBOOK_SOURCE_DIR) / "glsl";

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// Not glslang's: shadebook's search ("x" beside the including file, then the roots; <x> the roots
// only; '\\' in a name is a '/') and #pragma once, for the cases glslang cannot judge.
class ImitationIncluder : public glslang::TShader::Includer {
 public:
  explicit ImitationIncluder(std::vector<fs::path> roots) : roots_(std::move(roots)) {}
  IncludeResult* includeLocal(const char* name, const char* includer, size_t) override {
    fs::path dir = fs::path(includer).parent_path();
    return open(dir / slashes(name));
  }
  IncludeResult* includeSystem(const char* name, const char*, size_t) override {
    for (const auto& r : roots_)
      if (auto* res = open(r / slashes(name))) return res;
    return nullptr;
  }
  void releaseInclude(IncludeResult* r) override {
    if (r == nullptr) return;
    delete static_cast<std::string*>(r->userData);
    delete r;
  }

 private:
  static std::string slashes(std::string name) {
    std::replace(name.begin(), name.end(), '\\', '/');
    return name;
  }
  IncludeResult* open(const fs::path& p) {
    std::error_code ec;
    if (!fs::is_regular_file(p, ec)) return nullptr;
    std::string canonical = fs::canonical(p).string();
    auto* data = new std::string(slurp(p));
    // glslang 12 warns "#pragma once: not implemented"; the includer keeps the promise instead.
    if (data->rfind("#pragma once", 0) == 0 || data->find("\n#pragma once") != std::string::npos) {
      if (!once_.insert(canonical).second) data->clear();
    }
    return new IncludeResult(canonical, data->data(), data->size(), data);
  }
  std::vector<fs::path> roots_;
  std::set<std::string> once_;
};

EShLanguage stage_of(const fs::path& p) {
  auto e = p.extension().string();
  if (e == ".vert") return EShLangVertex;
  if (e == ".comp") return EShLangCompute;
  return EShLangFragment;
}

std::vector<uint32_t> strip_debug(const std::vector<uint32_t>& words, std::string& log) {
  spvtools::Optimizer strip(SPV_ENV_VULKAN_1_0);
  strip.RegisterPass(spvtools::CreateStripDebugInfoPass());
  std::vector<uint32_t> out;
  if (!strip.Run(words.data(), words.size(), &out)) log += "spirv-opt --strip-debug failed\n";
  return out;
}

// Compile to SPIR-V for Vulkan 1.0 without debug information, then strip what debug sections
// remain (OpSource, OpSourceExtension, OpName: they name the include extension and the files).
std::vector<uint32_t> spirv(const std::string& text, const std::string& name, EShLanguage lang,
                            glslang::TShader::Includer* includer, std::string& log) {
  glslang::TShader sh(lang);
  const char* s = text.c_str();
  const int len = static_cast<int>(text.size());
  const char* n = name.c_str();
  sh.setStringsWithLengthsAndNames(&s, &len, &n, 1);
  sh.setEnvInput(glslang::EShSourceGlsl, lang, glslang::EShClientVulkan, 100);
  sh.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_0);
  sh.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_0);
  const auto msgs = static_cast<EShMessages>(EShMsgSpvRules | EShMsgVulkanRules | EShMsgKeepUncalled);
  glslang::TShader::ForbidIncluder forbid;
  bool ok = sh.parse(GetDefaultResources(), 450, false, msgs, includer ? *includer : forbid);
  log += sh.getInfoLog();
  if (!ok) return {};
  glslang::TProgram prog;
  prog.addShader(&sh);
  if (!prog.link(msgs)) {
    log += prog.getInfoLog();
    return {};
  }
  std::vector<uint32_t> words;
  glslang::SpvOptions opt;
  opt.generateDebugInfo = false;
  opt.disableOptimizer = true;
  glslang::GlslangToSpv(*prog.getIntermediate(lang), words, &opt);
  return strip_debug(words, log);
}

// glslangValidator itself (another process, its own includer): `file` to SPIR-V for Vulkan 1.0,
// with -I for each root, stripped of debug information; empty with its output in `log` when it
// fails.
std::vector<uint32_t> glslang_validator(const fs::path& file, EShLanguage lang, const std::vector<fs::path>& roots,
                                        const fs::path& scratch, std::string& log) {
  static int n = 0;
  const fs::path out = scratch / ("out" + std::to_string(++n) + ".spv");
  // --keep-uncalled: a library file's unit calls none of its functions, and glslang drops uncalled
  // functions by default, which left the comparison of library files with an empty main alone.
  std::string cmd = "'" GLSLANG_VALIDATOR "' -V --target-env vulkan1.0 --keep-uncalled -S ";
  cmd += lang == EShLangVertex ? "vert" : lang == EShLangCompute ? "comp" : "frag";
  for (const auto& r : roots) cmd += " '-I" + r.string() + "'";
  cmd += " -o '" + out.string() + "' '" + file.string() + "' 2>&1";
  std::FILE* p = ::popen(cmd.c_str(), "r");
  char buf[4096];
  for (std::size_t k; (k = std::fread(buf, 1, sizeof buf, p)) > 0;) log.append(buf, k);
  const int status = ::pclose(p);
  if (status != 0) {
    log += "(" + cmd + ": exit status " + std::to_string(status) + ")\n";
    return {};
  }
  const std::string bytes = slurp(out);
  std::vector<uint32_t> words(bytes.size() / 4);
  std::memcpy(words.data(), bytes.data(), words.size() * 4);
  return strip_debug(words, log);
}

std::string disassemble(const std::vector<uint32_t>& w) {
  spvtools::SpirvTools t(SPV_ENV_VULKAN_1_0);
  std::string s;
  t.Disassemble(w, &s);
  return s;
}

struct Case {
  fs::path file;
  bool library;  // an include file: wrapped in a translation unit with an empty main
};

std::vector<Case> cases() {
  std::vector<Case> out;
  for (const auto& e : fs::directory_iterator(kCorpus)) {
    auto ext = e.path().extension().string();
    if (ext == ".frag" || ext == ".vert" || ext == ".comp") out.push_back({e.path(), false});
  }
  std::error_code ec;
  if (fs::is_directory(kLibrary / "shadebook", ec))
    for (const auto& e : fs::recursive_directory_iterator(kLibrary / "shadebook"))
      if (e.path().extension() == ".glsl") out.push_back({e.path(), true});
  std::sort(out.begin(), out.end(), [](const Case& a, const Case& b) { return a.file < b.file; });
  return out;
}

// The cases glslang cannot judge (see the top), by file name.
const std::set<std::string> kNotJudgedByGlslang = {"lit.frag"};

// The file of an include closure that uses `what` ("#include <", "#pragma once"), or "".
std::string closure_uses(const std::vector<std::string>& dependencies, const std::string& what) {
  for (const auto& d : dependencies)
    if (slurp(d).find(what) != std::string::npos) return fs::path(d).filename().string();
  return "";
}

struct Differential : ::testing::Test {
  static void SetUpTestSuite() { glslang::InitializeProcess(); }
  static void TearDownTestSuite() { glslang::FinalizeProcess(); }
  fs::path scratch;
  std::set<std::string> not_judged;  // by glslang: compared with the imitation instead
  void SetUp() override {
    std::string t = (fs::temp_directory_path() / "sb_differential_XXXXXX").string();
    ASSERT_NE(::mkdtemp(t.data()), nullptr);
    scratch = t;
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(scratch, ec);
  }
  void compare(const Case& c, pp::LineMode lines, int& compared);
};

void Differential::compare(const Case& c, pp::LineMode lines, int& compared) {
  SCOPED_TRACE(c.file.string());
  const std::vector<fs::path> roots = {kCorpus, kLibrary};
  pp::FileSystemHost host;
  pp::Options o;
  o.include_dirs = {kCorpus.string(), kLibrary.string()};
  o.lines = lines;
  o.target = pp::Target::vk450;
  pp::Preprocessor pre(host, o);
  fs::path original;
  pp::Result r;
  if (c.library) {
    // Both sides compile the same translation unit: the file included, an empty main.
    fs::path rel = fs::relative(c.file, kLibrary);
    r = pre.run_text("#include <" + rel.string() + ">\nvoid main() {}\n", "unit.frag", kLibrary.string());
    original = scratch / "unit.frag";
    // Quoted: glslangValidator's includer has no <> includes; "x" not beside the unit is searched
    // in the -I roots, as <x> is by shadebook.
    std::ofstream(original, std::ios::binary) << "#version 450\n#extension GL_GOOGLE_include_directive : require\n#include \""
                                              << rel.string() << "\"\nvoid main() {}\n";
  } else {
    r = pre.run(c.file.string());
    original = c.file;
  }
  ASSERT_TRUE(r.ok) << "shadebook include failed";
  const EShLanguage lang = c.library ? EShLangFragment : stage_of(c.file);
  const fs::path flattened = scratch / "flattened.glsl";
  std::ofstream(flattened, std::ios::binary) << r.text;
  std::string log_a, log_b;
  auto a = glslang_validator(flattened, lang, {}, scratch, log_a);
  ASSERT_FALSE(a.empty()) << "glslangValidator rejected shadebook's output:\n" << log_a << "\n" << r.text;
  std::vector<uint32_t> b;
  // What glslang cannot judge: a <system> include anywhere in the closure (glslangValidator's
  // includer has none); #pragma once where glslang then fails (it does not implement it, so a
  // file reached twice is read twice).
  std::string beyond;
  if (std::string f = closure_uses(r.dependencies, "#include <"); !f.empty()) {
    beyond = f + ": a <system> include";
  } else {
    b = glslang_validator(original, lang, roots, scratch, log_b);
    const std::string once = closure_uses(r.dependencies, "#pragma once");
    if (b.empty() && !once.empty()) beyond = once + ": #pragma once";
    else ASSERT_FALSE(b.empty()) << "glslangValidator rejected the original with its own includes:\n" << log_b;
  }
  if (!beyond.empty()) {
    not_judged.insert(c.file.filename().string() + " (" + beyond + ")");
    EXPECT_TRUE(kNotJudgedByGlslang.count(c.file.filename().string()))
        << "glslang cannot judge this case (" << beyond << "): add it to kNotJudgedByGlslang, or keep the case within glslang";
    ImitationIncluder inc(roots);
    b = spirv(slurp(original), fs::canonical(original).string(), lang, &inc, log_b);
    ASSERT_FALSE(b.empty()) << "glslang rejected the original with the imitation includer:\n" << log_b;
    a = spirv(r.text, "flattened", lang, nullptr, log_a);  // the same in-process compile on both sides
  }
  EXPECT_EQ(a, b) << "--- shadebook\n" << disassemble(a) << "--- glslang includes\n" << disassemble(b);
  ++compared;
}

TEST_F(Differential, FlattenedOutputCompilesToTheSameSpirvAsGlslangsOwnIncludes) {
  int compared = 0;
  for (const auto& c : cases()) compare(c, pp::LineMode::numeric, compared);
  EXPECT_GE(compared, 3);
  std::set<std::string> names;
  for (const auto& n : not_judged) names.insert(n.substr(0, n.find(' ')));
  EXPECT_EQ(names, kNotJudgedByGlslang) << "the cases glslang could not judge changed";
  for (const auto& n : not_judged) std::printf("not judged by glslang's own includes, compared with the imitation: %s\n", n.c_str());
}

TEST_F(Differential, GoogleLineDirectivesToo) {
  int compared = 0;
  for (const auto& c : cases()) compare(c, pp::LineMode::google, compared);
  EXPECT_GE(compared, 3);
}

}  // namespace

namespace {

// The comparison is not vacuous: one changed constant changes the module.
TEST_F(Differential, AChangedConstantIsCaught) {
  pp::FileSystemHost host;
  pp::Options o;
  o.include_dirs = {kCorpus.string()};
  o.target = pp::Target::vk450;
  pp::Preprocessor pre(host, o);
  pp::Result r = pre.run((kCorpus / "sky.vert").string());
  ASSERT_TRUE(r.ok);
  std::string changed = r.text;
  auto at = changed.find("3.14159265358979");
  ASSERT_NE(at, std::string::npos);
  changed.replace(at, 16, "3.14159");
  std::string log;
  auto a = spirv(r.text, "a", EShLangVertex, nullptr, log);
  auto b = spirv(changed, "b", EShLangVertex, nullptr, log);
  ASSERT_FALSE(a.empty()) << log;
  ASSERT_FALSE(b.empty()) << log;
  EXPECT_NE(a, b);
}

}  // namespace
