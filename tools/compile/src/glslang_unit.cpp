// One translation unit through glslang (and SPIRV-Tools for vk450). The call order is
// glslang's own (ShaderLang.h): InitializeProcess() once, then TShader -> setStrings -> parse ->
// info log; GL targets get no setEnv*, as an OpenGL driver would compile them.
#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>
#include <glslang/MachineIndependent/Initialize.h>
#include <glslang/MachineIndependent/localintermediate.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <mutex>
#include <spirv-tools/libspirv.hpp>

#include "shadebook/compile/unit.hpp"
#include "shadebook/syntax/syntax.hpp"

namespace shadebook::compile {

std::string_view stage_name(Stage s) {
  switch (s) {
    case Stage::automatic: return "auto";
    case Stage::vert: return "vert";
    case Stage::frag: return "frag";
    case Stage::comp: return "comp";
    case Stage::geom: return "geom";
    case Stage::tesc: return "tesc";
    case Stage::tese: return "tese";
    case Stage::lib: return "lib";
  }
  return "?";
}

std::optional<Stage> parse_stage(std::string_view s) {
  for (Stage st : {Stage::automatic, Stage::vert, Stage::frag, Stage::comp, Stage::geom, Stage::tesc, Stage::tese,
                   Stage::lib})
    if (stage_name(st) == s) return st;
  return std::nullopt;
}

void initialize() {
  static std::once_flag once;
  std::call_once(once, [] { glslang::InitializeProcess(); });
}

const std::string* SourceCache::line(const std::string& file, int line) {
  auto it = files_.find(file);
  if (it == files_.end()) {
    std::vector<std::string> lines;
    if (std::FILE* f = std::fopen(file.c_str(), "rb")) {
      std::string cur;
      int ch;
      while ((ch = std::fgetc(f)) != EOF) {
        if (ch == '\n') {
          lines.push_back(std::move(cur));
          cur.clear();
        } else if (ch != '\r') {
          cur += static_cast<char>(ch);
        }
      }
      lines.push_back(std::move(cur));
      std::fclose(f);
    }
    it = files_.emplace(file, std::move(lines)).first;
  }
  if (line < 1 || line > static_cast<int>(it->second.size())) return nullptr;
  return &it->second[static_cast<std::size_t>(line - 1)];
}

// The wrapper is not a file the user wrote: drop it from include chains.
void unwrap(pp::Diagnostic& d, const std::string& path) {
  if (d.file == wrapper_name || d.file == "<output>" || d.file.empty()) {
    d.file = path;
    d.line = 0;
  }
  while (!d.chain.empty() && d.chain.back().file == wrapper_name) d.chain.pop_back();
}

namespace {

EShLanguage language(Stage s) {
  switch (s) {
    case Stage::vert: return EShLangVertex;
    case Stage::comp: return EShLangCompute;
    case Stage::geom: return EShLangGeometry;
    case Stage::tesc: return EShLangTessControl;
    case Stage::tese: return EShLangTessEvaluation;
    default: return EShLangFragment;  // frag, and library files (derivatives are allowed there)
  }
}

bool ident_char(char ch) { return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_'; }

// glslang gives no column; its messages start with the offending token in quotes ("'x' : ...").
// Find that token in the user's line.
int column_of(const std::string& message, const std::string* line) {
  if (line == nullptr || message.size() < 3 || message[0] != '\'') return 0;
  std::size_t close = message.find('\'', 1);
  if (close == std::string::npos || close == 1) return 0;
  std::string tok = message.substr(1, close - 1);
  std::size_t pos = 0;
  while ((pos = line->find(tok, pos)) != std::string::npos) {
    bool word = !ident_char(tok.front()) ||
                ((pos == 0 || !ident_char((*line)[pos - 1])) &&
                 (pos + tok.size() >= line->size() || !ident_char((*line)[pos + tok.size()])));
    if (word) return static_cast<int>(pos) + 1;
    ++pos;
  }
  return 0;
}

}  // namespace

void take_log(const char* log, const pp::SourceMap& map, const Unit& in, SourceCache& sources,
              std::vector<pp::Diagnostic>& out) {
  std::string_view s = log != nullptr ? log : "";
  std::size_t i = 0;
  while (i < s.size()) {
    std::size_t nl = s.find('\n', i);
    std::string_view line = s.substr(i, nl == std::string_view::npos ? std::string_view::npos : nl - i);
    i = nl == std::string_view::npos ? s.size() : nl + 1;
    if (line.find_first_not_of(" \t\r") == std::string_view::npos) continue;
    if (auto d = map.map_log_line(line)) {
      unwrap(*d, in.path);  // a line the validator or preprocessor generated: the file as a whole
      // glslang stops at the first error; what it says about the rest is noise
      if (d->message.find("compilation terminated") != std::string::npos) continue;
      if (d->message.find("missing #endif") != std::string::npos && !out.empty()) continue;
      if (d->column == 0) d->column = column_of(d->message, sources.line(d->file, d->line));
      out.push_back(std::move(*d));
      continue;
    }
    // Messages without a location ("ERROR: Linking fragment stage: Missing entry point ...").
    for (auto [prefix, sev] : {std::pair{std::string_view("ERROR: "), pp::Severity::error},
                               std::pair{std::string_view("WARNING: "), pp::Severity::warning}}) {
      if (line.substr(0, prefix.size()) != prefix) continue;
      std::string msg(line.substr(prefix.size()));
      if (msg.find("compilation errors") != std::string::npos || msg.find("compilation terminated") != std::string::npos)
        break;
      while (!msg.empty() && (msg.back() == '\r' || msg.back() == ' ')) msg.pop_back();
      out.push_back({sev, in.path, 0, 0, msg, {}, {}});
      break;
    }
  }
}

namespace {

// The messages and environment of a unit's parse; build_builtin_tables parses with the same, so glslang
// keys its built-in tables identically (version, profile, SPIR-V/Vulkan version, source).
EShMessages set_up(glslang::TShader& shader, const Unit& in) {
  const EShLanguage lang = language(in.stage);
  EShMessages messages = EShMsgDefault;
  if (in.vulkan) messages = static_cast<EShMessages>(messages | EShMsgSpvRules | EShMsgVulkanRules);
  // Every function of a library file into the SPIR-V (and so through the validator), on request:
  // glslang otherwise drops what main does not call; the type checks cover every body either way.
  if (in.stage == Stage::lib && in.vulkan && in.spirv_all_functions)
    messages = static_cast<EShMessages>(messages | EShMsgKeepUncalled);
  if (in.vulkan) {  // Vulkan and SPIR-V for OpenGL have an environment to set; GL stays as a driver sees it
    shader.setEnvInput(glslang::EShSourceGlsl, lang, glslang::EShClientVulkan, 100);
    shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_0);
    shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_0);
  } else if (in.opengl_spirv) {
    messages = static_cast<EShMessages>(messages | EShMsgSpvRules);
    shader.setEnvInput(glslang::EShSourceGlsl, lang, glslang::EShClientOpenGL, 100);
    shader.setEnvClient(glslang::EShClientOpenGL, glslang::EShTargetOpenGL_450);
    shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_0);
  }
  return messages;
}

}  // namespace

void build_builtin_tables(const std::vector<pp::Target>& targets) {
  pp::FileSystemHost host;  // the unit is text: nothing is read
  for (pp::Target t : targets) {
    // The #version and precision lines the preprocessor writes for t, as in every unit for t; no
    // user -D or -I, which could only break this empty unit.
    pp::Options po;
    po.target = t;
    po.lines = pp::LineMode::numeric;
    po.source_table = false;
    pp::Preprocessor pre(host, po);
    const pp::Result r = pre.run_text("void main() {}\n", std::string(wrapper_name), ".");
    if (!r.ok) continue;  // the real units report whatever is wrong
    Unit in;
    in.stage = Stage::lib;
    in.vulkan = t == pp::Target::vk450;
    glslang::TShader shader(language(in.stage));
    const char* strings[] = {r.text.c_str()};
    shader.setStrings(strings, 1);
    const EShMessages messages = set_up(shader, in);
    shader.parse(GetDefaultResources(), 110, false, messages);  // the tables are built whatever it says
  }
}

bool compile_text(const std::string& text, const pp::SourceMap& map, SourceCache& sources, const Unit& in,
                  std::vector<pp::Diagnostic>& diagnostics, std::vector<std::uint32_t>* spirv_out) {
  const EShLanguage lang = language(in.stage);
  const bool to_spirv = in.vulkan || in.opengl_spirv;
  glslang::TShader shader(lang);
  const char* strings[] = {text.c_str()};
  shader.setStrings(strings, 1);
  const EShMessages messages = set_up(shader, in);
  bool ok = shader.parse(GetDefaultResources(), 110, false, messages);
  take_log(shader.getInfoLog(), map, in, sources, diagnostics);
  if (!ok) return false;
  glslang::TProgram program;
  program.addShader(&shader);
  ok = program.link(messages);
  take_log(program.getInfoLog(), map, in, sources, diagnostics);
  if (!ok) return false;
  if (to_spirv) {
    std::vector<unsigned int> spirv;
    spv::SpvBuildLogger logger;
    glslang::SpvOptions opts;
    opts.disableOptimizer = true;
    opts.validate = false;
    glslang::GlslangToSpv(*program.getIntermediate(lang), spirv, &logger, &opts);
    if (std::string m = logger.getAllMessages(); !m.empty())
      diagnostics.push_back({pp::Severity::warning, in.path, 0, 0, "SPIR-V generation: " + m, {}, {}});
    spvtools::SpirvTools tools(in.vulkan ? SPV_ENV_VULKAN_1_0 : SPV_ENV_OPENGL_4_5);
    std::vector<std::string> problems;
    tools.SetMessageConsumer([&](spv_message_level_t level, const char*, const spv_position_t&, const char* msg) {
      if (level <= SPV_MSG_ERROR) problems.emplace_back(msg);
    });
    if (!tools.Validate(spirv.data(), spirv.size())) {
      for (auto& p : problems)
        diagnostics.push_back({pp::Severity::error, in.path, 0, 0, "SPIR-V validator: " + p, {}, {}});
      if (problems.empty())
        diagnostics.push_back({pp::Severity::error, in.path, 0, 0, "SPIR-V validator rejected the module", {}, {}});
      return false;
    }
    if (spirv_out) spirv_out->assign(spirv.begin(), spirv.end());
  }
  return true;
}

namespace {

Spirv spirv_for(const std::string& text, const pp::SourceMap& map, Stage stage, const std::string& name, bool vulkan) {
  initialize();
  Unit in;
  in.path = name;
  in.stage = stage;
  in.vulkan = vulkan;
  in.opengl_spirv = !vulkan;
  SourceCache sources;
  Spirv out;
  if (!compile_text(text, map, sources, in, out.diagnostics, &out.words)) out.words.clear();
  return out;
}

}  // namespace

Spirv spirv_for_opengl(const std::string& text, const pp::SourceMap& map, Stage stage, const std::string& name) {
  return spirv_for(text, map, stage, name, false);
}

Spirv spirv_for_vulkan(const std::string& text, const pp::SourceMap& map, Stage stage, const std::string& name) {
  return spirv_for(text, map, stage, name, true);
}

// --- the call graph of a unit, from glslang's AST ----------------------------------------------

namespace {

// Every function definition (EOpFunction) and every call of a user-defined function in it
// (EOpFunctionCall: the mangled name is the overload glslang resolved).
class CallReader : public glslang::TIntermTraverser {
 public:
  explicit CallReader(CallGraph& g) : glslang::TIntermTraverser(true, false, true), g_(g) {}
  bool visitAggregate(glslang::TVisit visit, glslang::TIntermAggregate* node) override {
    if (node->getOp() == glslang::EOpFunction) {
      if (visit == glslang::EvPreVisit) {
        FunctionNode f;
        f.mangled = node->getName().c_str();
        f.name = f.mangled.substr(0, f.mangled.find('('));
        f.line = node->getLoc().line;
        g_.functions.push_back(std::move(f));
        current_ = static_cast<int>(g_.functions.size()) - 1;
      } else if (visit == glslang::EvPostVisit) {
        current_ = -1;
      }
      return true;
    }
    if (visit == glslang::EvPreVisit && node->getOp() == glslang::EOpFunctionCall && node->isUserDefined()) {
      std::vector<std::string>& into = current_ >= 0 ? g_.functions[static_cast<std::size_t>(current_)].calls : g_.global_calls;
      std::string callee = node->getName().c_str();
      if (std::find(into.begin(), into.end(), callee) == into.end()) into.push_back(std::move(callee));
    }
    return true;
  }

 private:
  CallGraph& g_;
  int current_ = -1;
};

}  // namespace

CallGraph call_graph(const std::string& text, const pp::SourceMap& map, pp::Target target, Stage stage,
                     const std::string& name) {
  initialize();
  CallGraph g;
  Unit in;
  in.path = name;
  in.stage = stage;
  in.vulkan = target == pp::Target::vk450;
  glslang::TShader shader(language(stage));
  const char* strings[] = {text.c_str()};
  shader.setStrings(strings, 1);
  const EShMessages messages = set_up(shader, in);
  const bool ok = shader.parse(GetDefaultResources(), 110, false, messages);
  SourceCache sources;
  take_log(shader.getInfoLog(), map, in, sources, g.diagnostics);
  g.compiled = ok;
  if (!ok || shader.getIntermediate() == nullptr || shader.getIntermediate()->getTreeRoot() == nullptr) return g;
  CallReader reader(g);
  shader.getIntermediate()->getTreeRoot()->traverse(&reader);
  return g;
}

std::vector<std::string> builtin_functions(pp::Target target) {
  initialize();
  const int version = pp::target_version(target);
  EProfile profile = pp::target_is_es(target) ? EEsProfile : version >= 150 ? ECoreProfile : ENoProfile;
  glslang::SpvVersion spv;
  if (target == pp::Target::vk450) {
    spv.spv = 0x10000;
    spv.vulkanGlsl = 100;
    spv.vulkan = 100;
  }
  std::string text;
  {
    // glslang's strings live in the thread's current pool, which a TShader leaves pointing at its
    // own (freed with it): give the thread a pool that lives as long as it, and leave it current
    // (a TShader's constructor allocates from the current pool before its parse sets its own).
    thread_local glslang::TPoolAllocator pool;
    glslang::SetThreadPoolAllocator(&pool);
    pool.push();
    {
      glslang::TBuiltIns builtins;
      builtins.initialize(version, profile, spv);
      text = builtins.getCommonString().c_str();
      for (EShLanguage lang : {EShLangVertex, EShLangFragment, EShLangCompute, EShLangGeometry, EShLangTessControl,
                               EShLangTessEvaluation})
        text += builtins.getStageString(lang).c_str();
    }
    pool.pop();
  }
  // Its prototypes: an identifier right before '(' at the top level, after a type.
  std::vector<std::string> out;
  const std::vector<syntax::Token> toks = syntax::tokenize(text);
  int depth = 0;
  for (std::size_t i = 0; i < toks.size(); ++i) {
    const syntax::Token& t = toks[i];
    if (t.kind == syntax::TokenKind::punct) {
      if (t.is(text, '(') || t.is(text, '{')) ++depth;
      else if ((t.is(text, ')') || t.is(text, '}')) && depth > 0) --depth;
      continue;
    }
    if (depth == 0 && t.kind == syntax::TokenKind::identifier && i > 0 && i + 1 < toks.size() &&
        toks[i + 1].is(text, '(') && toks[i - 1].kind == syntax::TokenKind::identifier && !toks[i].in_directive)
      out.emplace_back(t.text(text));
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace shadebook::compile
