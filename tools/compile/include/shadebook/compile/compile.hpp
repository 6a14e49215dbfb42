// shadebook/compile/compile.hpp: the project's one glslang driver, as the harness, the export and
// the validator call it: SPIR-V for OpenGL and for Vulkan from flattened GLSL, SPIR-V from HLSL,
// a unit's call graph and a target's built-in functions. Every diagnostic is mapped through the
// text's SourceMap to the file and line the user wrote.
//
//   shadebook::compile::Spirv s = shadebook::compile::spirv_for_vulkan(text, map, Stage::frag, "shade.frag");
//   if (!s.ok()) for (const auto& d : s.diagnostics) ...;
//
// The call order is glslang's own (ShaderLang.h): initialize() once per process (every function
// here calls it), then TShader -> setStrings -> parse -> info log.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "shadebook/preprocess/preprocess.hpp"

namespace shadebook::compile {

// A shader stage; `lib` is a library file (fragment rules, an empty main added, derivatives
// allowed); `automatic` is for callers that resolve it from a file's name.
enum class Stage { automatic, vert, frag, comp, geom, tesc, tese, lib };
std::string_view stage_name(Stage s);                // "frag"; "auto" for automatic
std::optional<Stage> parse_stage(std::string_view s);

// glslang's process-wide initialisation, once (thread-safe).
void initialize();

// A SPIR-V module, or (words empty) the diagnostics that say why there is none.
struct Spirv {
  std::vector<std::uint32_t> words;
  std::vector<pp::Diagnostic> diagnostics;
  bool ok() const { return !words.empty(); }
};

// SPIR-V for OpenGL (GL_ARB_gl_spirv), for the harness's vk450 kernels: `text`, already
// flattened (its SourceMap `map`), compiled by glslang as the OpenGL client (GLSL 4.50 semantics,
// SPIR-V 1.0) and checked by the SPIR-V validator for OpenGL 4.5. On failure `words` is empty and
// `diagnostics` say why, mapped through `map` to the user's files; `name` names the text itself.
Spirv spirv_for_opengl(const std::string& text, const pp::SourceMap& map, Stage stage, const std::string& name);
// SPIR-V for Vulkan, for the harness's vulkan engine: the same text compiled by glslang as the
// Vulkan client (Vulkan 1.0 rules, SPIR-V 1.0), as vk450 is validated, and checked by the SPIR-V
// validator for Vulkan 1.0.
Spirv spirv_for_vulkan(const std::string& text, const pp::SourceMap& map, Stage stage, const std::string& name);

// HLSL (shadebook export --lang hlsl): `text`, a complete HLSL shader whose entry point is main,
// compiled by glslang's HLSL front end to SPIR-V for Vulkan 1.0 (its only client for HLSL) and
// checked by the SPIR-V validator. keep_uncalled: every function into the module (a library's
// text with an empty main), so the validator sees every body. Diagnostics name `name` and line.
Spirv spirv_from_hlsl(const std::string& text, Stage stage, const std::string& name, bool keep_uncalled = false);
// The same module made what OpenGL's GL_ARB_gl_spirv takes (the harness's HLSL kernels): no
// DescriptorSet decorations, OriginLowerLeft; checked by the validator for OpenGL 4.5.
Spirv spirv_for_opengl_from_hlsl(const std::string& text, Stage stage, const std::string& name);

// --- what glslang resolves (shadebook export asks it) ------------------------------------------

// A function definition in a compiled unit and the user-defined functions it calls, as glslang's
// AST has them: each call resolved to its exact overload.
struct FunctionNode {
  std::string mangled;             // glslang's mangled name: "sb_safeNormalize(vf3;vf3;"
  std::string name;                // "sb_safeNormalize"
  int line = 0;                    // of the definition, in the text compiled (1-based)
  std::vector<std::string> calls;  // mangled names of the user-defined functions it calls, each once, in order
};
struct CallGraph {
  bool compiled = false;                    // glslang parsed the unit without errors
  std::vector<FunctionNode> functions;      // every definition, in the order of the text
  std::vector<std::string> global_calls;    // calls outside every function (global initialisers)
  std::vector<pp::Diagnostic> diagnostics;  // glslang's messages, mapped through the map
};
// Parses `text` (flattened for `target`, #version included; `map` its SourceMap, lines mode none or
// numeric) with glslang as a `stage` shader (Stage::lib: fragment rules, no entry point needed) and
// reads the call graph from its AST. `name` names the text where a message has no file.
CallGraph call_graph(const std::string& text, const pp::SourceMap& map, pp::Target target, Stage stage,
                     const std::string& name);

// The built-in functions glslang declares for a target, every stage's, sorted.
std::vector<std::string> builtin_functions(pp::Target target);

}  // namespace shadebook::compile
