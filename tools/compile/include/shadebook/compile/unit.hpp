// shadebook/compile/unit.hpp: one flattened translation unit through glslang, the layer the
// validator plans its checks over (and compile.hpp's functions are made of): how a unit is
// compiled (its stage and client), a compiler's info log mapped to the user's files with columns,
// and glslang's built-in symbol tables built ahead.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "shadebook/compile/compile.hpp"
#include "shadebook/preprocess/preprocess.hpp"

namespace shadebook::compile {

// The lines of the user's files, read on demand, to find a column for a compiler message.
class SourceCache {
 public:
  const std::string* line(const std::string& file, int line);

 private:
  std::map<std::string, std::vector<std::string>> files_;
};

// How one unit is compiled.
struct Unit {
  std::string path;            // the file it is, for messages about the unit as a whole
  Stage stage = Stage::frag;
  bool vulkan = false;
  bool opengl_spirv = false;   // SPIR-V for OpenGL (GL_ARB_gl_spirv) instead of a driver's GLSL check
  bool append_main = false;    // a library file: the generated translation unit gets an empty main
  bool spirv_all_functions = false;
};

// The name of the translation unit the validator generates around a library file; a message
// about it is about the file as a whole.
inline constexpr std::string_view wrapper_name = "<shadebook validate>";
// A diagnostic about the generated wrapper (or no file) made one about `path` as a whole, the
// wrapper dropped from its include chain.
void unwrap(pp::Diagnostic& d, const std::string& path);

// A compiler's info log (glslang's, ANGLE's: "ERROR: S:L: message") appended to `out`, mapped
// through `map` to the user's files, with a column where the message's quoted token is found.
void take_log(const char* log, const pp::SourceMap& map, const Unit& in, SourceCache& sources,
              std::vector<pp::Diagnostic>& out);

// Compiles a flattened unit (glslang; SPIR-V and its validator for Vulkan and SPIR-V for OpenGL),
// appending its messages to `diagnostics`, mapped through `map`; whether it compiled. With
// `spirv_out`, the module is kept there.
bool compile_text(const std::string& text, const pp::SourceMap& map, SourceCache& sources, const Unit& in,
                  std::vector<pp::Diagnostic>& diagnostics, std::vector<std::uint32_t>* spirv_out = nullptr);

// Parse an empty unit for each target, in this order, so that glslang builds its built-in
// symbol tables for them now (it builds a target's tables, for every stage, the first time any
// thread parses a unit for it, under one process-wide lock that every parse takes first).
void build_builtin_tables(const std::vector<pp::Target>& targets);

}  // namespace shadebook::compile
