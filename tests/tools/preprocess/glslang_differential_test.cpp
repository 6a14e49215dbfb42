// Proof against the reference compiler (issue 2): for every library file and every shader of the
// differential corpus, glslang compiles (a) shadebook's flattened output and (b) the original
// through glslang's own GL_GOOGLE_include_directive support, with an includer that searches as
// shadebook does. Stripped of debug information, the SPIR-V must be identical, word for word.
#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>
#include <spirv-tools/libspirv.hpp>
#include <spirv-tools/optimizer.hpp>
#include <sstream>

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

// glslang's side: "x" beside the including file, then the roots; <x> the roots only. As
// glslangValidator's DirStackFileIncluder (glslang/StandAlone) does, '\\' in a name is a '/'.
class Includer : public glslang::TShader::Includer {
 public:
  explicit Includer(std::vector<fs::path> roots) : roots_(std::move(roots)) {}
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
  const auto msgs = static_cast<EShMessages>(EShMsgSpvRules | EShMsgVulkanRules);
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
  spvtools::Optimizer strip(SPV_ENV_VULKAN_1_0);
  strip.RegisterPass(spvtools::CreateStripDebugInfoPass());
  std::vector<uint32_t> out;
  if (!strip.Run(words.data(), words.size(), &out)) {
    log += "spirv-opt --strip-debug failed\n";
    return {};
  }
  return out;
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

struct Differential : ::testing::Test {
  static void SetUpTestSuite() { glslang::InitializeProcess(); }
  static void TearDownTestSuite() { glslang::FinalizeProcess(); }
};

void compare(const Case& c, pp::LineMode lines, int& compared) {
  SCOPED_TRACE(c.file.string());
  const std::vector<fs::path> roots = {kCorpus, kLibrary};
  pp::MemoryHost unused;
  (void)unused;
  pp::FileSystemHost host;
  pp::Options o;
  o.include_dirs = {kCorpus.string(), kLibrary.string()};
  o.lines = lines;
  o.target = pp::Target::vk450;
  pp::Preprocessor pre(host, o);
  std::string original, name;
  pp::Result r;
  if (c.library) {
    // Both sides compile the same generated translation unit.
    fs::path rel = fs::relative(c.file, kLibrary);
    r = pre.run_text("#include <" + rel.string() + ">\nvoid main() {}\n", "unit.frag", kLibrary.string());
    original = "#version 450\n#extension GL_GOOGLE_include_directive : require\n#include <" + rel.string() +
               ">\nvoid main() {}\n";
    name = (kLibrary / "unit.frag").string();
  } else {
    r = pre.run(c.file.string());
    original = slurp(c.file);
    name = fs::canonical(c.file).string();
  }
  ASSERT_TRUE(r.ok) << "shadebook include failed";
  const EShLanguage lang = c.library ? EShLangFragment : stage_of(c.file);
  std::string log_a, log_b;
  auto a = spirv(r.text, "flattened", lang, nullptr, log_a);
  Includer inc(roots);
  auto b = spirv(original, name, lang, &inc, log_b);
  ASSERT_FALSE(a.empty()) << "glslang rejected shadebook's output:\n" << log_a << "\n" << r.text;
  ASSERT_FALSE(b.empty()) << "glslang rejected the original with its own includes:\n" << log_b;
  EXPECT_EQ(a, b) << "--- shadebook\n" << disassemble(a) << "--- glslang includes\n" << disassemble(b);
  ++compared;
}

TEST_F(Differential, FlattenedOutputCompilesToTheSameSpirvAsGlslangsOwnIncludes) {
  int compared = 0;
  for (const auto& c : cases()) compare(c, pp::LineMode::numeric, compared);
  EXPECT_GE(compared, 3);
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
