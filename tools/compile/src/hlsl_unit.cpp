// HLSL through glslang's HLSL front end (shadebook export --lang hlsl and the check's HLSL cells):
// SPIR-V as glslang writes it for Vulkan, checked by the SPIR-V validator, and the same module
// made acceptable to OpenGL's GL_ARB_gl_spirv. The call order is glslang_unit.cpp's (ShaderLang.h).
#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>

#include <spirv-tools/libspirv.hpp>

#include "shadebook/compile/compile.hpp"

namespace shadebook::compile {
namespace {

EShLanguage hlsl_language(Stage s) {
  switch (s) {
    case Stage::vert: return EShLangVertex;
    case Stage::comp: return EShLangCompute;
    default: return EShLangFragment;
  }
}

// glslang's messages: "ERROR: <name>:12: 'x' : undeclared identifier" -> name:12: error: ...
void take_hlsl_log(const char* log, const std::string& name, std::vector<pp::Diagnostic>& out) {
  std::string_view s = log ? log : "";
  while (!s.empty()) {
    std::size_t nl = s.find('\n');
    std::string_view line = s.substr(0, nl);
    s = nl == std::string_view::npos ? std::string_view() : s.substr(nl + 1);
    pp::Severity sev = pp::Severity::error;
    if (line.rfind("ERROR: ", 0) == 0) line.remove_prefix(7);
    else if (line.rfind("WARNING: ", 0) == 0) {
      line.remove_prefix(9);
      sev = pp::Severity::warning;
    } else {
      continue;
    }
    if (line.find("compilation errors") != std::string_view::npos || line.find("compilation terminated") != std::string_view::npos)
      continue;
    int lineno = 0;
    // "0:12: msg" or "name:12: msg"
    std::size_t c1 = line.find(':');
    if (c1 != std::string_view::npos) {
      std::size_t c2 = line.find(':', c1 + 1);
      if (c2 != std::string_view::npos) {
        const std::string num(line.substr(c1 + 1, c2 - c1 - 1));
        if (!num.empty() && num.find_first_not_of("0123456789") == std::string::npos) {
          lineno = std::stoi(num);
          line.remove_prefix(c2 + 1);
          while (!line.empty() && line.front() == ' ') line.remove_prefix(1);
        }
      }
    }
    out.push_back({sev, name, lineno, 0, std::string(line), {}, {}});
  }
}

}  // namespace

Spirv spirv_from_hlsl(const std::string& text, Stage stage, const std::string& name, bool keep_uncalled) {
  initialize();
  Spirv out;
  const EShLanguage lang = hlsl_language(stage);
  glslang::TShader shader(lang);
  const char* strings[] = {text.c_str()};
  const char* names[] = {name.c_str()};
  shader.setStringsWithLengthsAndNames(strings, nullptr, names, 1);
  shader.setEntryPoint("main");
  shader.setEnvInput(glslang::EShSourceHlsl, lang, glslang::EShClientVulkan, 100);
  shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_0);
  shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_0);
  EShMessages messages = static_cast<EShMessages>(EShMsgReadHlsl | EShMsgSpvRules | EShMsgVulkanRules);
  if (keep_uncalled) messages = static_cast<EShMessages>(messages | EShMsgKeepUncalled);
  bool ok = shader.parse(GetDefaultResources(), 100, false, messages);
  take_hlsl_log(shader.getInfoLog(), name, out.diagnostics);
  if (!ok) return out;
  glslang::TProgram program;
  program.addShader(&shader);
  ok = program.link(messages);
  take_hlsl_log(program.getInfoLog(), name, out.diagnostics);
  if (!ok) return out;
  std::vector<unsigned int> spirv;
  spv::SpvBuildLogger logger;
  glslang::SpvOptions opts;
  opts.disableOptimizer = true;  // as the GLSL kernels: the module glslang writes, not an optimised one
  opts.validate = false;
  glslang::GlslangToSpv(*program.getIntermediate(lang), spirv, &logger, &opts);
  if (std::string m = logger.getAllMessages(); !m.empty())
    out.diagnostics.push_back({pp::Severity::warning, name, 0, 0, "SPIR-V generation: " + m, {}, {}});
  spvtools::SpirvTools tools(SPV_ENV_VULKAN_1_0);
  std::vector<std::string> problems;
  tools.SetMessageConsumer([&](spv_message_level_t level, const char*, const spv_position_t&, const char* msg) {
    if (level <= SPV_MSG_ERROR) problems.emplace_back(msg);
  });
  if (!tools.Validate(spirv.data(), spirv.size())) {
    for (auto& p : problems) out.diagnostics.push_back({pp::Severity::error, name, 0, 0, "SPIR-V validator: " + p, {}, {}});
    if (problems.empty()) out.diagnostics.push_back({pp::Severity::error, name, 0, 0, "SPIR-V validator rejected the module", {}, {}});
    return out;
  }
  out.words.assign(spirv.begin(), spirv.end());
  return out;
}

Spirv spirv_for_opengl_from_hlsl(const std::string& text, Stage stage, const std::string& name) {
  Spirv s = spirv_from_hlsl(text, stage, name, false);
  if (!s.ok()) return s;
  // What OpenGL's SPIR-V environment differs in from Vulkan's, for what the harness's HLSL uses:
  //   OpDecorate ... DescriptorSet: GL has no descriptor sets (its bindings are the Binding
  //     decorations alone, which glslang takes from register(tN) / register(uN)); dropped.
  //   OpExecutionMode ... OriginUpperLeft: Vulkan's and Direct3D's window origin; GL's is the lower
  //     left, so SV_Position becomes gl_FragCoord unchanged (OriginLowerLeft).
  std::vector<std::uint32_t> out;
  out.reserve(s.words.size());
  out.insert(out.end(), s.words.begin(), s.words.begin() + 5);  // the header
  constexpr std::uint32_t kOpDecorate = 71, kOpExecutionMode = 16;
  constexpr std::uint32_t kDescriptorSet = 34, kOriginUpperLeft = 7, kOriginLowerLeft = 8;
  for (std::size_t i = 5; i < s.words.size();) {
    const std::uint32_t count = s.words[i] >> 16, op = s.words[i] & 0xffff;
    if (count == 0 || i + count > s.words.size()) break;
    if (op == kOpDecorate && count >= 3 && s.words[i + 2] == kDescriptorSet) {
      i += count;
      continue;
    }
    const std::size_t at = out.size();
    out.insert(out.end(), s.words.begin() + static_cast<std::ptrdiff_t>(i), s.words.begin() + static_cast<std::ptrdiff_t>(i + count));
    if (op == kOpExecutionMode && count >= 3 && out[at + 2] == kOriginUpperLeft) out[at + 2] = kOriginLowerLeft;
    i += count;
  }
  spvtools::SpirvTools tools(SPV_ENV_OPENGL_4_5);
  std::vector<std::string> problems;
  tools.SetMessageConsumer([&](spv_message_level_t level, const char*, const spv_position_t&, const char* msg) {
    if (level <= SPV_MSG_ERROR) problems.emplace_back(msg);
  });
  if (!tools.Validate(out.data(), out.size())) {
    for (auto& p : problems)
      s.diagnostics.push_back({pp::Severity::error, name, 0, 0, "SPIR-V validator (OpenGL 4.5): " + p, {}, {}});
    s.words.clear();
    return s;
  }
  s.words = std::move(out);
  return s;
}

}  // namespace shadebook::compile
