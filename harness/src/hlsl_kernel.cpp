// harness/src/hlsl_kernel.cpp: the HLSL wrapper around a function's HLSL export.
#include "shadebook/harness/hlsl_kernel.hpp"

#include <stdexcept>

namespace shadebook::harness {
namespace {

const char* const kSwz = "xyzw";

std::string scalar_in(int k) { return "c" + std::to_string(k / 4) + "." + kSwz[k % 4]; }

std::string conv_in(Scalar s, int k) {
  std::string e = scalar_in(k);
  if (s == Scalar::int_) return "int(" + e + ")";
  if (s == Scalar::bool_) return "(" + e + " != 0.0f)";
  return e;
}

// Statements that give `var` (declared already) the value of type t from input floats at k.
void build(const Type& t, const std::string& var, int& k, const StructTable& structs, std::string& out) {
  switch (t.kind) {
    case Type::Kind::scalar: out += "    " + var + " = " + conv_in(t.scalar, k++) + ";\n"; return;
    case Type::Kind::vec:
    case Type::Kind::mat: {
      // A matrix's floats are GLSL's columns in order: HLSL's rows in order.
      const int n = t.kind == Type::Kind::vec ? t.n : t.n * t.n;
      std::string e = hlsl_type(t) + "(";
      for (int i = 0; i < n; ++i) e += (i ? ", " : "") + conv_in(t.scalar, k++);
      out += "    " + var + " = " + e + ");\n";
      return;
    }
    case Type::Kind::structure: {
      auto it = structs.find(t.name);
      if (it == structs.end()) throw std::runtime_error("unknown struct " + t.name);
      for (const auto& f : it->second.fields) build(f.type, var + "." + f.name, k, structs, out);
      return;
    }
  }
}

// `a` and `b` (of type t) differ anywhere: a bool expression.
void differs(const Type& t, const std::string& a, const std::string& b, const StructTable& structs,
             std::vector<std::string>& out) {
  switch (t.kind) {
    case Type::Kind::scalar: out.push_back(a + " != " + b); return;
    case Type::Kind::vec: out.push_back("any(" + a + " != " + b + ")"); return;
    case Type::Kind::mat:  // row by row: glslang's any() takes no matrix
      for (int r = 0; r < t.n; ++r) {
        const std::string i = "[" + std::to_string(r) + "]";
        out.push_back("any(" + a + i + " != " + b + i + ")");
      }
      return;
    case Type::Kind::structure: {
      auto it = structs.find(t.name);
      if (it == structs.end()) throw std::runtime_error("unknown struct " + t.name);
      for (const auto& f : it->second.fields) differs(f.type, a + "." + f.name, b + "." + f.name, structs, out);
      return;
    }
  }
}

// The HLSL call block: chunks c0.. -> arguments -> the call -> r0.. (float4), NaN if an `in`
// argument's variable changed.
std::string call_block(const Function& fn, const std::string& function, const StructTable& structs, const Layout& l) {
  std::string b;
  int k = 0;
  std::vector<std::string> args, unchanged;
  for (const auto& p : fn.sig.params) {
    const std::string var = "sb_harness_a_" + p.name;
    b += "    " + hlsl_type(p.type) + " " + var + ";\n";
    if (p.dir != Dir::out) {
      int k0 = k;
      build(p.type, var, k, structs, b);
      if (p.dir == Dir::in) {
        const std::string copy = "sb_harness_was_" + p.name;
        b += "    " + hlsl_type(p.type) + " " + copy + ";\n";
        build(p.type, copy, k0, structs, b);
        differs(p.type, var, copy, structs, unchanged);
      }
    }
    args.push_back(var);
  }
  std::string call = function + "(";
  for (std::size_t i = 0; i < args.size(); ++i) call += (i ? ", " : "") + args[i];
  call += ")";
  std::vector<std::string> outs;
  if (fn.sig.returns_void()) {
    b += "    " + call + ";\n";
  } else {
    b += "    " + hlsl_type(fn.sig.ret) + " sb_harness_ret = " + call + ";\n";
    flatten_value(fn.sig.ret, "sb_harness_ret", structs, outs, "f");
  }
  for (std::size_t i = 0; i < fn.sig.params.size(); ++i)
    if (fn.sig.params[i].dir != Dir::in) flatten_value(fn.sig.params[i].type, args[i], structs, outs, "f");
  while (outs.size() % 4 != 0) outs.push_back("0.0f");
  // A NaN the compiler cannot fold: asfloat of a quiet NaN's bits.
  std::string changed;
  for (const auto& u : unchanged) changed += (changed.empty() ? "" : " || ") + std::string("(") + u + ")";
  if (!changed.empty()) b += "    bool sb_harness_changed = " + changed + ";\n";
  for (int c = 0; c < l.out_chunks(); ++c) {
    auto at = [&](int i) { return outs[static_cast<std::size_t>(4 * c + i)]; };
    b += "    float4 r" + std::to_string(c) + " = float4(" + at(0) + ", " + at(1) + ", " + at(2) + ", " + at(3) + ");\n";
    if (!changed.empty()) b += "    if (sb_harness_changed) r" + std::to_string(c) + " = asfloat(0x7fc00000u).xxxx;\n";
  }
  return b;
}

}  // namespace

std::string hlsl_type(const Type& t) {
  const std::string base = t.scalar == Scalar::int_ ? "int" : t.scalar == Scalar::bool_ ? "bool" : "float";
  switch (t.kind) {
    case Type::Kind::scalar: return t.name == "void" ? "void" : base;
    case Type::Kind::vec: return base + std::to_string(t.n);
    case Type::Kind::mat: return base + std::to_string(t.n) + "x" + std::to_string(t.n);
    case Type::Kind::structure: return t.name;
  }
  return t.name;
}

std::string hlsl_stage_unsupported(Stage s) {
  if (s == Stage::vert) return "the HLSL cells run the fragment and compute stages";
  return "";
}

KernelText generate_hlsl(const Function& fn, const StructTable& structs, const std::string& source,
                         const std::string& function, Stage stage, const Grid& grid, int pass) {
  if (std::string why = hlsl_stage_unsupported(stage); !why.empty()) throw std::runtime_error(why);
  const Layout l = layout_of(fn.sig, structs);
  KernelText k;
  k.spirv = true;
  k.hlsl = true;
  const std::string IN = std::to_string(std::max(1, l.in_chunks())) + "u", OUT = std::to_string(l.out_chunks()) + "u";
  std::string w = "// generated by shadebook's harness: " + fn.sig.display() + " from " + fn.file + " as HLSL (" +
                  std::string(stage_name(stage)) + ")\n";
  w += source;
  w += "\n// The kernel: sample s's input chunks are elements s * " + IN + " .. of sb_harness_in.\n";
  w += "StructuredBuffer<float4> sb_harness_in : register(t0);\n";
  auto inputs = [&] {
    std::string b;
    for (int c = 0; c < l.in_chunks(); ++c)
      b += "    float4 c" + std::to_string(c) + " = sb_harness_in[sb_harness_s * " + IN + " + " + std::to_string(c) + "u];\n";
    return b;
  };
  if (stage == Stage::comp) {
    k.capture = Capture::storage_buffer;
    k.first_chunk = 0;
    k.chunks = l.out_chunks();
    w += "RWStructuredBuffer<float4> sb_harness_out : register(u1);\n";
    w += "[numthreads(" + std::to_string(kComputeGroup) + ", 1, 1)]\n";
    w += "void main(uint3 sb_harness_id : SV_DispatchThreadID) {\n    uint sb_harness_s = sb_harness_id.x;\n";
    w += inputs();
    w += call_block(fn, function, structs, l);
    for (int i = 0; i < k.chunks; ++i)
      w += "    sb_harness_out[sb_harness_s * " + OUT + " + " + std::to_string(i) + "u] = r" + std::to_string(i) + ";\n";
    w += "}\n";
    k.wrapper = w;
    return k;
  }
  // The fragment stage: one triangle over the viewport, sample s at pixel (s % width, s / width).
  const int m = 4;  // render targets per pass
  k.capture = Capture::render_targets;
  k.first_chunk = pass * m;
  k.chunks = std::min(m, l.out_chunks() - k.first_chunk);
  k.attributes.push_back("sb_harness_pos");
  k.other = "#version 450\nlayout(location = 0) in vec2 sb_harness_pos;\n"
            "void main() { gl_Position = vec4(sb_harness_pos, 0.0, 1.0); }\n";
  w += "struct sb_harness_Targets {\n";
  for (int i = 0; i < k.chunks; ++i) w += "    float4 o" + std::to_string(i) + " : SV_Target" + std::to_string(i) + ";\n";
  w += "};\n";
  w += "sb_harness_Targets main(float4 sb_harness_coord : SV_Position) {\n";
  w += "    uint sb_harness_s = uint(sb_harness_coord.y) * " + std::to_string(grid.width) + "u + uint(sb_harness_coord.x);\n";
  w += inputs();
  w += call_block(fn, function, structs, l);
  w += "    sb_harness_Targets sb_harness_o;\n";
  for (int i = 0; i < k.chunks; ++i)
    w += "    sb_harness_o.o" + std::to_string(i) + " = r" + std::to_string(k.first_chunk + i) + ";\n";
  w += "    return sb_harness_o;\n}\n";
  k.wrapper = w;
  return k;
}

}  // namespace shadebook::harness
