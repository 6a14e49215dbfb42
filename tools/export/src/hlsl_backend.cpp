// The HLSL back end: the selection's pieces translated (hlsl_writer.cpp), renamed, under a
// banner that says it is HLSL and for which shader model.
#include <algorithm>
#include <set>

#include "internal.hpp"
#include "shadebook/export/hlsl.hpp"

namespace shadebook::exporter {

namespace hlsl {

const std::vector<std::string>& shader_models() {
  static const std::vector<std::string> m = {"5.0", "6.0"};
  return m;
}

bool reserved(std::string_view name) {
  // The HLSL keywords and reserved words (Microsoft's "Keywords" and "Reserved words" pages of the
  // HLSL reference), the types, and the intrinsic functions a library's code could shadow.
  static const std::set<std::string, std::less<>> words = {
      // keywords
      "AppendStructuredBuffer", "asm", "asm_fragment", "BlendState", "bool", "break", "Buffer", "ByteAddressBuffer",
      "case", "cbuffer", "centroid", "class", "column_major", "compile", "compile_fragment", "CompileShader", "const",
      "continue", "ComputeShader", "ConsumeStructuredBuffer", "default", "DepthStencilState", "DepthStencilView",
      "discard", "do", "double", "DomainShader", "dword", "else", "export", "extern", "false", "float", "for",
      "fxgroup", "GeometryShader", "groupshared", "half", "Hullshader", "HullShader", "if", "in", "inline", "inout",
      "InputPatch", "int", "interface", "line", "lineadj", "linear", "LineStream", "matrix", "min16float",
      "min10float", "min16int", "min12int", "min16uint", "namespace", "nointerpolation", "noperspective", "NULL",
      "out", "OutputPatch", "packoffset", "pass", "pixelfragment", "PixelShader", "point", "PointStream", "precise",
      "RasterizerState", "RenderTargetView", "return", "register", "row_major", "RWBuffer", "RWByteAddressBuffer",
      "RWStructuredBuffer", "RWTexture1D", "RWTexture1DArray", "RWTexture2D", "RWTexture2DArray", "RWTexture3D",
      "sample", "sampler", "SamplerState", "SamplerComparisonState", "shared", "snorm", "stateblock",
      "stateblock_state", "static", "string", "struct", "switch", "StructuredBuffer", "tbuffer", "technique",
      "technique10", "technique11", "texture", "Texture1D", "Texture1DArray", "Texture2D", "Texture2DArray",
      "Texture2DMS", "Texture2DMSArray", "Texture3D", "TextureCube", "TextureCubeArray", "true", "typedef",
      "triangle", "triangleadj", "TriangleStream", "uint", "uniform", "unorm", "unsigned", "vector",
      "vertexfragment", "VertexShader", "void", "volatile", "while", "globallycoherent", "sampler1D", "sampler2D",
      "sampler3D", "samplerCUBE", "sampler_state", "Texture", "SV_Target", "vertices", "indices", "primitives",
      "payload",
      // reserved words
      "auto", "catch", "char", "const_cast", "delete", "dynamic_cast", "enum", "explicit", "friend", "goto", "long",
      "mutable", "new", "operator", "private", "protected", "public", "reinterpret_cast", "short", "signed",
      "sizeof", "static_cast", "template", "this", "throw", "try", "typename", "union", "using", "virtual",
      // intrinsics
      "abort", "abs", "acos", "all", "AllMemoryBarrier", "AllMemoryBarrierWithGroupSync", "any", "asdouble",
      "asfloat", "asin", "asint", "asuint", "atan", "atan2", "ceil", "CheckAccessFullyMapped", "clamp", "clip", "cos",
      "cosh", "countbits", "cross", "D3DCOLORtoUBYTE4", "ddx", "ddx_coarse", "ddx_fine", "ddy", "ddy_coarse",
      "ddy_fine", "degrees", "determinant", "DeviceMemoryBarrier", "DeviceMemoryBarrierWithGroupSync", "distance",
      "dot", "dst", "errorf", "EvaluateAttributeAtCentroid", "EvaluateAttributeAtSample",
      "EvaluateAttributeSnapped", "exp", "exp2", "f16tof32", "f32tof16", "faceforward", "firstbithigh",
      "firstbitlow", "floor", "fma", "fmod", "frac", "frexp", "fwidth", "GetRenderTargetSampleCount",
      "GetRenderTargetSamplePosition", "GroupMemoryBarrier", "GroupMemoryBarrierWithGroupSync", "InterlockedAdd",
      "InterlockedAnd", "InterlockedCompareExchange", "InterlockedCompareStore", "InterlockedExchange",
      "InterlockedMax", "InterlockedMin", "InterlockedOr", "InterlockedXor", "isfinite", "isinf", "isnan", "ldexp",
      "length", "lerp", "lit", "log", "log10", "log2", "mad", "max", "min", "modf", "msad4", "mul", "noise",
      "normalize", "pow", "printf", "Process2DQuadTessFactorsAvg", "Process2DQuadTessFactorsMax",
      "Process2DQuadTessFactorsMin", "ProcessIsolineTessFactors", "ProcessQuadTessFactorsAvg",
      "ProcessQuadTessFactorsMax", "ProcessQuadTessFactorsMin", "ProcessTriTessFactorsAvg",
      "ProcessTriTessFactorsMax", "ProcessTriTessFactorsMin", "radians", "rcp", "reflect", "refract", "reversebits",
      "round", "rsqrt", "saturate", "select", "sign", "sin", "sincos", "sinh", "smoothstep", "sqrt", "step", "tan",
      "tanh", "tex1D", "tex1Dbias", "tex1Dgrad", "tex1Dlod", "tex1Dproj", "tex2D", "tex2Dbias", "tex2Dgrad",
      "tex2Dlod", "tex2Dproj", "tex3D", "tex3Dbias", "tex3Dgrad", "tex3Dlod", "tex3Dproj", "texCUBE", "texCUBEbias",
      "texCUBEgrad", "texCUBElod", "texCUBEproj", "transpose", "trunc", "and", "or", "WaveGetLaneCount",
      "WaveGetLaneIndex", "WaveIsFirstLane", "WaveActiveAnyTrue", "WaveActiveAllTrue", "WaveActiveBallot",
      "WaveReadLaneAt", "WaveReadLaneFirst", "WaveActiveSum", "WaveActiveProduct", "WaveActiveMin", "WaveActiveMax"};
  if (words.count(name)) return true;
  // The vector and matrix types: float3, int2x2, half4, min16float2, ...
  for (const char* base : {"float", "int", "uint", "bool", "half", "double", "dword", "min16float", "min10float",
                           "min16int", "min12int", "min16uint", "float16_t", "float32_t", "float64_t", "int16_t",
                           "int32_t", "int64_t", "uint16_t", "uint32_t", "uint64_t"}) {
    const std::string_view b = base;
    if (name.substr(0, b.size()) != b) continue;
    const std::string_view rest = name.substr(b.size());
    auto d = [](char c) { return c >= '1' && c <= '4'; };
    if ((rest.size() == 1 && d(rest[0])) || (rest.size() == 3 && d(rest[0]) && rest[1] == 'x' && d(rest[2]))) return true;
  }
  return false;
}

}  // namespace hlsl

namespace {

class HlslBackend : public Backend {
 public:
  std::string_view language() const override { return "hlsl"; }

  std::string render(const Selection& s, const Options& o, std::vector<pp::Diagnostic>& errors) const override {
    const std::string model = o.shader_model.empty() ? hlsl::shader_models().front() : o.shader_model;
    if (std::find(hlsl::shader_models().begin(), hlsl::shader_models().end(), model) == hlsl::shader_models().end()) {
      errors.push_back({pp::Severity::error, "", 0, 0, "unknown shader model '" + model + "' (5.0, 6.0)", {}, {}});
      return "";
    }
    // The exported names that HLSL has for itself.
    for (const auto& [from, to] : s.renames)
      if (hlsl::reserved(to))
        errors.push_back({pp::Severity::error, "", 0, 0,
                          "renaming " + from + " to " + to + " collides with '" + to +
                              "', a keyword, reserved word or intrinsic of HLSL",
                          {}, {}});
    for (const LibraryFunction* f : s.functions)
      if (!s.renames.count(f->name) && hlsl::reserved(f->name))
        errors.push_back({pp::Severity::error, f->file->name, f->declaration().line, 0,
                          "the function name '" + f->name + "' is a keyword, reserved word or intrinsic of HLSL", {}, {}});
    const std::string code = hlsl_translate(s, model, errors, o.item_guards);
    if (!errors.empty()) return "";
    std::string body;
    if (o.banner) {
      for (const auto& l : hlsl_banner(s, o, model)) body += l + "\n";
      body += "\n";
    }
    for (const auto& [name, value] : o.defines) {
      auto it = s.renames.find(name);
      body += "#define " + (it == s.renames.end() ? name : it->second) + (value.empty() ? "" : " " + value) + "\n";
    }
    if (!o.guard.empty()) body += "#ifndef " + o.guard + "\n#define " + o.guard + "\n\n";
    body += apply_renames(code, s.renames);
    if (!o.guard.empty()) body += "\n#endif\n";
    return body;
  }

 private:
  // The shared banner, told that the text is HLSL: its language, shader model and proof.
  static std::vector<std::string> hlsl_banner(const Selection& s, const Options& o, const std::string& model) {
    std::vector<std::string> in = banner_lines(s, o, [](std::string_view t) { return hlsl_type_name(t); }), out;
    const std::string pad = "//              ";
    bool skipping = false;
    for (auto l : in) {
      if (skipping && l.compare(0, pad.size(), pad) == 0) continue;
      skipping = false;
      if (l.rfind("// Exported by shadebook", 0) == 0) {
        const std::string from = "from its GLSL library";
        if (auto at = l.find(from); at != std::string::npos) l.replace(at, from.size(), "as HLSL, translated from its GLSL library");
      }
      if (l.rfind("//   target:", 0) == 0) {
        out.push_back("//   language:  HLSL for shader model " + model + ", a block of functions without an entry point");
        out.push_back(pad + (model == "5.0" ? std::string("(FXC's HLSL, whose &&, || and ?: evaluate every operand)")
                                            : std::string("(DXC's HLSL 2021, whose &&, || and ?: short-circuit as GLSL's)")));
        skipping = true;
        continue;
      }
      if (l.rfind("//   proof:", 0) == 0) {
        out.push_back("//   proof:     shadebook check --lang hlsl runs every public function's HLSL export (its kernel in");
        out.push_back(pad + "HLSL, glslang's HLSL front end, llvmpipe through GL_ARB_gl_spirv) against the GLSL's CPU");
        out.push_back(pad + "references and budgets; docs/hlsl.md has the figures");
        if (model != "5.0")  // glslang, the only HLSL compiler here, compiles one text for every model
          out.push_back(pad + "shader model " + model + " unverified: glslang compiles it as the 5.0 text (no DXC here)");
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

Export export_function(const Library& lib, const LibraryFunction& fn, std::string_view language,
                       const std::string& shader_model, const std::optional<std::string>& prefix, bool banner) {
  Options o;
  o.roots = {fn.signature};
  o.language = std::string(language);
  o.shader_model = shader_model;
  o.prefix = prefix;
  o.banner = banner;
  o.proof = banner ? "" : "-";
  if (banner) return run(lib, o);
  Oracle oracle(lib);
  Export e = select_only(lib, o, oracle);
  if (e.ok) {
    e.text = backend(o.language)->render(e.selection, o, e.diagnostics);
    e.ok = e.diagnostics.empty();
    if (!e.ok) e.text.clear();
  }
  return e;
}

std::unique_ptr<Backend> make_hlsl_backend() { return std::make_unique<HlslBackend>(); }

}  // namespace shadebook::exporter
