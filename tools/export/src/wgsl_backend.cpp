// The WGSL back end: the selection's pieces translated (wgsl_writer.cpp), renamed, each overload
// under its own name, under a banner that says it is WGSL and how its names were made.
#include <set>

#include "internal.hpp"
#include "shadebook/export/wgsl.hpp"

namespace shadebook::exporter {

namespace wgsl {

bool reserved(std::string_view name) {
  // The WGSL specification's keywords (§15.3), reserved words (§15.4), predeclared types and
  // type generators, and built-in functions (§17).
  static const std::set<std::string, std::less<>> words = {
      // keywords
      "alias", "break", "case", "const", "const_assert", "continue", "continuing", "default", "diagnostic", "discard",
      "else", "enable", "false", "fn", "for", "if", "let", "loop", "override", "requires", "return", "struct", "switch",
      "true", "var", "while",
      // reserved words
      "NULL", "Self", "abstract", "active", "alignas", "alignof", "as", "asm", "asm_fragment", "async", "attribute",
      "auto", "await", "become", "binding_array", "cast", "catch", "class", "co_await", "co_return", "co_yield",
      "coherent", "column_major", "common", "compile", "compile_fragment", "concept", "const_cast", "consteval",
      "constexpr", "constinit", "crate", "debugger", "decltype", "delete", "demote", "demote_to_helper", "do",
      "dynamic_cast", "enum", "explicit", "export", "extends", "extern", "external", "fallthrough", "filter", "final",
      "finally", "friend", "from", "fxgroup", "get", "goto", "groupshared", "highp", "impl", "implements", "import",
      "inline", "instanceof", "interface", "layout", "lowp", "macro", "macro_rules", "match", "mediump", "meta", "mod",
      "module", "move", "mut", "mutable", "namespace", "new", "nil", "noexcept", "noinline", "nointerpolation",
      "noperspective", "null", "nullptr", "of", "operator", "package", "packoffset", "partition", "pass", "patch",
      "pixelfragment", "precise", "precision", "premerge", "priv", "protected", "pub", "public", "readonly", "ref",
      "regardless", "register", "reinterpret_cast", "require", "resource", "restrict", "self", "set", "shared", "sizeof",
      "smooth", "snorm", "static", "static_assert", "static_cast", "std", "subroutine", "super", "target", "template",
      "this", "thread_local", "throw", "trait", "try", "type", "typedef", "typeid", "typename", "typeof", "union",
      "unless", "unorm", "unsafe", "unsized", "use", "using", "varying", "virtual", "volatile", "wgsl", "where", "with",
      "writeonly", "yield",
      // predeclared types and type generators
      "bool", "f16", "f32", "i32", "u32", "vec2", "vec3", "vec4", "mat2x2", "mat2x3", "mat2x4", "mat3x2", "mat3x3",
      "mat3x4", "mat4x2", "mat4x3", "mat4x4", "array", "atomic", "ptr", "sampler", "sampler_comparison",
      "texture_1d", "texture_2d", "texture_2d_array", "texture_3d", "texture_cube", "texture_cube_array",
      "texture_multisampled_2d", "texture_depth_2d", "texture_depth_2d_array", "texture_depth_cube",
      "texture_depth_cube_array", "texture_depth_multisampled_2d", "texture_storage_1d", "texture_storage_2d",
      "texture_storage_2d_array", "texture_storage_3d", "texture_external", "function", "private", "workgroup",
      "uniform", "storage", "read", "write", "read_write",
      // built-in functions
      "bitcast", "all", "any", "select", "arrayLength", "abs", "acos", "acosh", "asin", "asinh", "atan", "atanh",
      "atan2", "ceil", "clamp", "cos", "cosh", "countLeadingZeros", "countOneBits", "countTrailingZeros", "cross",
      "degrees", "determinant", "distance", "dot", "dot4U8Packed", "dot4I8Packed", "exp", "exp2", "extractBits",
      "faceForward", "firstLeadingBit", "firstTrailingBit", "floor", "fma", "fract", "frexp", "insertBits",
      "inverseSqrt", "ldexp", "length", "log", "log2", "max", "min", "mix", "modf", "normalize", "pow", "quantizeToF16",
      "radians", "reflect", "refract", "reverseBits", "round", "saturate", "sign", "sin", "sinh", "smoothstep", "sqrt",
      "step", "tan", "tanh", "transpose", "trunc", "dpdx", "dpdxCoarse", "dpdxFine", "dpdy", "dpdyCoarse", "dpdyFine",
      "fwidth", "fwidthCoarse", "fwidthFine", "textureDimensions", "textureGather", "textureGatherCompare",
      "textureLoad", "textureNumLayers", "textureNumLevels", "textureNumSamples", "textureSample", "textureSampleBias",
      "textureSampleCompare", "textureSampleCompareLevel", "textureSampleGrad", "textureSampleLevel",
      "textureSampleBaseClampToEdge", "textureStore", "atomicLoad", "atomicStore", "atomicAdd", "atomicSub",
      "atomicMax", "atomicMin", "atomicAnd", "atomicOr", "atomicXor", "atomicExchange", "atomicCompareExchangeWeak",
      "pack4x8snorm", "pack4x8unorm", "pack4xI8", "pack4xU8", "pack4xI8Clamp", "pack4xU8Clamp", "pack2x16snorm",
      "pack2x16unorm", "pack2x16float", "unpack4x8snorm", "unpack4x8unorm", "unpack4xI8", "unpack4xU8",
      "unpack2x16snorm", "unpack2x16unorm", "unpack2x16float", "storageBarrier", "textureBarrier", "workgroupBarrier",
      "workgroupUniformLoad", "subgroupAdd"};
  if (words.count(name)) return true;
  if (name == "_" || name.substr(0, 2) == "__") return true;  // not identifiers in WGSL
  // The predeclared aliases: vec3f, vec2i, vec4u, vec3h, mat3x3f, mat4x4h.
  auto d = [](char c) { return c >= '2' && c <= '4'; };
  auto s = [](char c) { return c == 'f' || c == 'i' || c == 'u' || c == 'h'; };
  if (name.size() == 5 && name.substr(0, 3) == "vec" && d(name[3]) && s(name[4])) return true;
  if (name.size() == 7 && name.substr(0, 3) == "mat" && d(name[3]) && name[4] == 'x' && d(name[5]) && (name[6] == 'f' || name[6] == 'h'))
    return true;
  return false;
}

namespace {

// A GLSL type's size as lygia's WGSL names write it: "" float, "2" vec2, "3x3" mat3, "i" int, "3i" ivec3.
std::string size_code(const std::string& glsl) {
  if (glsl == "float") return "";
  if (glsl == "int" || glsl == "uint" || glsl == "bool") return std::string(1, glsl[0]);
  std::string_view v = glsl;
  std::string base;
  if (v.size() == 5 && (v[0] == 'i' || v[0] == 'u' || v[0] == 'b') && v.substr(1, 3) == "vec") {
    base = std::string(1, v[0]);
    v.remove_prefix(1);
  }
  if (v.size() == 4 && v.substr(0, 3) == "vec") return std::string(1, v[3]) + base;
  if (v.size() == 4 && v.substr(0, 3) == "mat") return std::string(1, v[3]) + "x" + std::string(1, v[3]);
  if (v.size() == 6 && v.substr(0, 3) == "mat") return std::string(v.substr(3));
  return "_" + glsl;  // a struct
}

}  // namespace

std::string overload_name(const std::string& name, const Overload& self, const std::vector<Overload>& overloads) {
  if (overloads.size() < 2) return name;
  auto unique = [&](auto key) {
    std::set<std::string> seen;
    for (const auto& o : overloads)
      if (!seen.insert(key(o)).second) return false;
    return true;
  };
  auto by_return = [](const Overload& o) { return size_code(o.return_type); };
  auto by_count = [](const Overload& o) { return "_" + std::to_string(o.params); };
  if (unique(by_return)) return name + by_return(self);
  if (unique(by_count)) return name + by_count(self);
  return name + by_return(self) + by_count(self);
}

}  // namespace wgsl

// The library's overloads of a function (one per signature).
static std::vector<wgsl::Overload> overloads_of(const Selection& s, const std::string& name) {
  std::vector<wgsl::Overload> out;
  std::set<std::string> seen;
  if (s.library)
    for (const LibraryFunction* f : s.library->functions_named(name))
      if (seen.insert(f->signature).second) out.push_back({f->declaration().return_type, f->declaration().params.size()});
  return out;
}

std::string wgsl_function_name(const Selection& s, const std::string& name, const std::string& return_type, std::size_t params) {
  auto r = s.renames.find(name);
  const std::string base = r == s.renames.end() ? name : r->second;
  std::vector<wgsl::Overload> o = overloads_of(s, name);
  const wgsl::Overload self{return_type, params};
  if (o.empty()) o.push_back(self);
  return wgsl::overload_name(base, self, o);
}

namespace {

class WgslBackend : public Backend {
 public:
  std::string_view language() const override { return "wgsl"; }

  std::string render(const Selection& s, const Options& o, std::vector<pp::Diagnostic>& errors) const override {
    // Every exported function's WGSL name: two that would be the same are an error, never a pick.
    std::map<std::string, std::string> names;    // signature -> WGSL name
    std::map<std::string, const LibraryFunction*> by_name;
    for (const LibraryFunction* f : s.functions) {
      const std::string n = wgsl_function_name(s, f->name, f->declaration().return_type, f->declaration().params.size());
      names[f->signature] = n;
      auto [it, fresh] = by_name.emplace(n, f);
      if (!fresh && it->second->signature != f->signature)
        errors.push_back({pp::Severity::error, f->file->name, f->declaration().line, 0,
                          f->signature + " and " + it->second->signature + " (" + it->second->file->name + ":" +
                              std::to_string(it->second->declaration().line) + ") would both be " + n +
                              " in WGSL, which has no overloading; rename one of them",
                          {}, {}});
    }
    // An overload's name that is another function's, or another exported name.
    for (const auto& [n, f] : by_name) {
      if (n == f->name || !s.library) continue;
      for (const LibraryFunction* g : s.library->functions_named(n))
        if (g->name == n)
          errors.push_back({pp::Severity::error, f->file->name, f->declaration().line, 0,
                            f->signature + " would be " + n + " in WGSL, which has no overloading, and the library has a "
                                           "function of that name (" + g->file->name + ":" + std::to_string(g->declaration().line) + ")",
                            {}, {}});
    }
    for (const auto& [from, to] : s.renames)
      if (wgsl::reserved(to))
        errors.push_back({pp::Severity::error, "", 0, 0,
                          "renaming " + from + " to " + to + " collides with '" + to +
                              "', a keyword, reserved word or built-in function of WGSL",
                          {}, {}});
    for (const auto& [sig, n] : names)
      if (wgsl::reserved(n))
        errors.push_back({pp::Severity::error, "", 0, 0, "the function " + sig + " would be named '" + n +
                                                           "', a keyword, reserved word or built-in function of WGSL", {}, {}});
    if (!errors.empty()) return "";
    const std::string code = wgsl_translate(s, o.defines, errors);
    if (!errors.empty()) return "";
    std::string body;
    if (o.banner) {
      for (const auto& l : wgsl_banner(s, o, names)) body += l + "\n";
      body += "\n";
    }
    // -D: a constant each (the conditionals were decided with them).
    for (const auto& [name, value] : o.defines) {
      auto it = s.renames.find(name);
      body += "const " + (it == s.renames.end() ? name : it->second) + " = " + (value.empty() ? "1" : value) + ";\n";
    }
    body += apply_renames(code, s.renames);
    return body;
  }

 private:
  // The shared banner, told that the text is WGSL: its language, names and proof.
  static std::vector<std::string> wgsl_banner(const Selection& s, const Options& o, const std::map<std::string, std::string>& names) {
    std::vector<std::string> in = banner_lines(s, o, [](std::string_view t) { return wgsl_type_name(t); }, &names), out;
    const std::string pad = "//              ";
    bool skipping = false, named = false, in_names = false;
    // The names: line says how overloads are named (after the prefix's words, when it has them).
    auto names_line = [&](bool first) {
      out.push_back((first ? "//   names:     " : pad) + "WGSL has no overloading: an overloaded function's name takes its");
      out.push_back(pad + "return type's size (nothing for f32, 2 3 4 for vec2f vec3f vec4f, 3x3 for mat3x3f, as");
      out.push_back(pad + "lygia's saturate, saturate3), or '_' and its parameter count where the sizes are the");
      out.push_back(pad + "same, or both (docs/wgsl.md)");
    };
    for (auto l : in) {
      if (in_names && l.compare(0, pad.size(), pad) == 0) {
        out.push_back(l);
        continue;
      }
      if (in_names) names_line(false);
      in_names = false;
      if (skipping && l.compare(0, pad.size(), pad) == 0) continue;
      skipping = false;
      if (l.rfind("// Exported by shadebook", 0) == 0) {
        const std::string from = "from its GLSL library";
        if (auto at = l.find(from); at != std::string::npos) l.replace(at, from.size(), "as WGSL, translated from its GLSL library");
      }
      if (l.rfind("//   names:", 0) == 0) {
        out.push_back(l);
        in_names = named = true;
        continue;
      }
      if (l.rfind("//   target:", 0) == 0) {
        if (!named) names_line(true);
        out.push_back("//   language:  WGSL, module-scope declarations without an entry point (no enable is needed)");
        skipping = true;
        continue;
      }
      if (l.rfind("//   guards:", 0) == 0) {
        skipping = true;
        continue;
      }
      if (l.rfind("//   proof:", 0) == 0) {
        out.push_back("//   proof:     the GLSL's proof below is of the GLSL; this WGSL compiles in Chromium's Tint");
        out.push_back(pad + "(shadebook's test of the whole library), its numbers are measured by shadebook check");
        out.push_back(pad + "--lang wgsl where that runs; docs/wgsl.md has the figures");
        skipping = true;
        continue;
      }
      if (l.rfind("//   record:", 0) == 0) {
        skipping = true;
        continue;
      }
      out.push_back(l);
    }
    return out;
  }
};

}  // namespace

std::unique_ptr<Backend> make_wgsl_backend() { return std::make_unique<WgslBackend>(); }

}  // namespace shadebook::exporter
