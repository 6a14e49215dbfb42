// harness/src/generator.cpp: test shaders, one shared call block wrapped per stage.
#include "shadebook/harness/generator.hpp"

#include <stdexcept>

namespace shadebook::harness {
namespace {

const char* const kSwz = "xyzw";

std::string scalar_in(int k) { return "c" + std::to_string(k / 4) + "." + kSwz[k % 4]; }

std::string flt(double v) {
  std::string s = std::to_string(v);
  return s;
}

// A GLSL expression that builds a value of type t from input floats starting at k.
std::string build(const Type& t, int& k, const StructTable& structs) {
  auto conv = [&](Scalar s) {
    std::string e = scalar_in(k++);
    if (s == Scalar::int_) return "int(" + e + ")";
    if (s == Scalar::bool_) return "(" + e + " != 0.0)";
    return e;
  };
  switch (t.kind) {
    case Type::Kind::scalar: return conv(t.scalar);
    case Type::Kind::vec:
    case Type::Kind::mat: {
      int n = t.kind == Type::Kind::vec ? t.n : t.n * t.n;
      std::string e = t.name + "(";
      for (int i = 0; i < n; ++i) e += (i ? ", " : "") + conv(t.scalar);
      return e + ")";
    }
    case Type::Kind::structure: {
      auto it = structs.find(t.name);
      if (it == structs.end()) throw std::runtime_error("unknown struct " + t.name);
      std::string e = t.name + "(";
      bool first = true;
      for (const auto& f : it->second.fields) {
        e += (first ? "" : ", ") + build(f.type, k, structs);
        first = false;
      }
      return e + ")";
    }
  }
  return "";
}

// The float expressions that flatten a value `e` of type t.
void flatten(const Type& t, const std::string& e, const StructTable& structs, std::vector<std::string>& out) {
  auto conv = [&](Scalar s, const std::string& x) {
    if (s == Scalar::int_) return "float(" + x + ")";
    if (s == Scalar::bool_) return "(" + x + " ? 1.0 : 0.0)";
    return x;
  };
  switch (t.kind) {
    case Type::Kind::scalar:
      if (t.name != "void") out.push_back(conv(t.scalar, e));
      return;
    case Type::Kind::vec:
      for (int i = 0; i < t.n; ++i) out.push_back(conv(t.scalar, e + "." + kSwz[i]));
      return;
    case Type::Kind::mat:
      for (int c = 0; c < t.n; ++c)
        for (int r = 0; r < t.n; ++r) out.push_back(e + "[" + std::to_string(c) + "][" + std::to_string(r) + "]");
      return;
    case Type::Kind::structure: {
      auto it = structs.find(t.name);
      if (it == structs.end()) throw std::runtime_error("unknown struct " + t.name);
      for (const auto& f : it->second.fields) flatten(f.type, e + "." + f.name, structs, out);
      return;
    }
  }
}

bool core_glsl(pp::Target t) { return pp::target_version(t) >= 300; }

}  // namespace

std::string_view stage_name(Stage s) {
  switch (s) {
    case Stage::frag: return "frag";
    case Stage::vert: return "vert";
    case Stage::comp: return "comp";
  }
  return "?";
}

std::optional<Stage> parse_stage(std::string_view s) {
  if (s == "frag") return Stage::frag;
  if (s == "vert") return Stage::vert;
  if (s == "comp") return Stage::comp;
  return std::nullopt;
}

Layout layout_of(const Signature& sig, const StructTable& structs) {
  Layout l;
  for (const auto& p : sig.params) {
    int n = flat_size(p.type, structs);
    if (n < 0) throw std::runtime_error(sig.name + ": parameter " + p.name + " has unknown type " + p.type.name);
    if (p.dir != Dir::out) {
      leaves(p.type, p.name, l.in_floats, structs, l.inputs);
      l.in_floats += n;
    }
  }
  int rn = flat_size(sig.ret, structs);
  if (rn < 0) throw std::runtime_error(sig.name + ": unknown return type " + sig.ret.name);
  leaves(sig.ret, "return", 0, structs, l.outputs);
  l.out_floats = rn;
  for (const auto& p : sig.params)
    if (p.dir != Dir::in) {
      leaves(p.type, p.name, l.out_floats, structs, l.outputs);
      l.out_floats += flat_size(p.type, structs);
    }
  return l;
}

std::string stage_unsupported(pp::Target t, Stage s) {
  if (s == Stage::frag) return "";
  if (s == Stage::comp) return "the compute stage comes with issue 6";
  if (pp::target_version(t) < 300 || t == pp::Target::vk450)
    return "the vertex stage of " + std::string(pp::target_name(t)) + " (through a varying) comes with issue 6";
  return "";
}

int max_outputs(pp::Target t, Stage s) {
  if (s != Stage::frag) return 1 << 20;  // buffers: no per-pass limit
  return t == pp::Target::es100 ? 1 : 4;
}

int passes(const Layout& l, pp::Target t, Stage s) {
  int m = max_outputs(t, s);
  return std::max(1, (l.out_chunks() + m - 1) / m);
}

std::string call_block(const Function& fn, const StructTable& structs, const Layout& l) {
  std::string b;
  int k = 0;
  std::vector<std::string> args;
  for (const auto& p : fn.sig.params) {
    std::string var = "sb_harness_a_" + p.name;
    if (p.dir == Dir::out) {
      b += "    " + p.type.name + " " + var + ";\n";
    } else {
      b += "    " + p.type.name + " " + var + " = " + build(p.type, k, structs) + ";\n";
    }
    args.push_back(var);
  }
  std::string call = fn.sig.name + "(";
  for (std::size_t i = 0; i < args.size(); ++i) call += (i ? ", " : "") + args[i];
  call += ")";
  std::vector<std::string> outs;
  if (fn.sig.returns_void()) {
    b += "    " + call + ";\n";
  } else {
    b += "    " + fn.sig.ret.name + " sb_harness_ret = " + call + ";\n";
    flatten(fn.sig.ret, "sb_harness_ret", structs, outs);
  }
  for (std::size_t i = 0; i < fn.sig.params.size(); ++i)
    if (fn.sig.params[i].dir != Dir::in) flatten(fn.sig.params[i].type, args[i], structs, outs);
  while (outs.size() % 4 != 0) outs.push_back("0.0");
  for (int c = 0; c < l.out_chunks(); ++c) {
    auto at = [&](int i) { return outs[static_cast<std::size_t>(4 * c + i)]; };
    b += "    vec4 r" + std::to_string(c) + " = vec4(" + at(0) + ", " + at(1) + ", " + at(2) + ", " + at(3) + ");\n";
  }
  return b;
}

KernelText generate(const Function& fn, const StructTable& structs, pp::Target target, Stage stage, const Grid& grid,
                    int pass) {
  if (std::string why = stage_unsupported(target, stage); !why.empty()) throw std::runtime_error(why);
  const Layout l = layout_of(fn.sig, structs);
  KernelText k;
  const int m = max_outputs(target, stage);
  k.first_chunk = pass * m;
  k.chunks = std::min(m, l.out_chunks() - k.first_chunk);
  const bool core = core_glsl(target);
  const bool es = pp::target_is_es(target);

  // The vertex shader of the fragment stage: one triangle covering the viewport.
  std::string v(pp::target_version_line(target));
  v += "\n";
  if (es) v += "precision highp float;\n";
  v += core ? "in vec2 sb_harness_pos;\n" : "attribute vec2 sb_harness_pos;\n";
  v += "void main() { gl_Position = vec4(sb_harness_pos, 0.0, 1.0); }\n";
  if (stage == Stage::frag) k.other = v;

  std::string w;
  w += "// generated by shadebook's harness: " + fn.sig.display() + " from " + fn.file + "\n";
  if (es) {
    // highp, always: the budgets are the spec's highp bounds. The preprocessor's ES 1.00 default
    // falls back to mediump without GL_FRAGMENT_PRECISION_HIGH, and llvmpipe then computes in
    // fp16 (about 11 bits), which would be measured as the library's error.
    w += "precision highp float;\nprecision highp int;\n";
  }
  w += "#include \"" + fn.file + "\"\n";
  w += es ? "uniform highp sampler2D sb_harness_in;\n" : "uniform sampler2D sb_harness_in;\n";
  const int rows = grid.height * std::max(1, l.in_chunks());
  if (stage == Stage::vert) {
    // Sample gl_VertexID; every output chunk to a captured varying; nothing rasterised.
    std::string f(pp::target_version_line(target));
    f += "\n";
    if (es) f += "precision highp float;\n";
    f += "out vec4 sb_harness_frag;\nvoid main() { sb_harness_frag = vec4(0.0); }\n";
    k.other = f;
    k.first_chunk = 0;
    k.chunks = l.out_chunks();
    const std::string W = std::to_string(grid.width);
    // sb_harness_base: the executor draws at most 4096 points at a time (softpipe's gl_VertexID
    // restarts at 0 every 4096 vertices of one draw).
    w += "uniform int sb_harness_base;\n";
    w += "vec4 sb_harness_fetch(int c) {\n";
    w += "    int i = gl_VertexID + sb_harness_base;\n";
    w += "    return texelFetch(sb_harness_in, ivec2(i % " + W + ", i / " + W + " + c * " +
         std::to_string(grid.height) + "), 0);\n}\n";
    for (int i = 0; i < k.chunks; ++i) {
      w += "out vec4 sb_harness_out" + std::to_string(i) + ";\n";
      k.captured.push_back("sb_harness_out" + std::to_string(i));
    }
    w += "void main() {\n";
    for (int c = 0; c < l.in_chunks(); ++c)
      w += "    vec4 c" + std::to_string(c) + " = sb_harness_fetch(" + std::to_string(c) + ");\n";
    w += call_block(fn, structs, l);
    for (int i = 0; i < k.chunks; ++i) w += "    sb_harness_out" + std::to_string(i) + " = r" + std::to_string(i) + ";\n";
    w += "    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);\n}\n";
    k.wrapper = w;
    return k;
  }
  if (core) {
    w += "vec4 sb_harness_fetch(int c) {\n";
    w += "    return texelFetch(sb_harness_in, ivec2(gl_FragCoord.xy) + ivec2(0, c * " + std::to_string(grid.height) +
         "), 0);\n}\n";
    for (int i = 0; i < k.chunks; ++i)
      w += "layout(location = " + std::to_string(i) + ") out vec4 sb_harness_out" + std::to_string(i) + ";\n";
  } else {
    // No texelFetch before GLSL 1.30 / ES 3.00: a NEAREST fetch at the texel's centre is exact.
    w += "vec4 sb_harness_fetch(float c) {\n";
    w += "    vec2 p = vec2(gl_FragCoord.x, gl_FragCoord.y + c * " + flt(grid.height) + ");\n";
    w += "    return texture2D(sb_harness_in, p / vec2(" + flt(grid.width) + ", " + flt(rows) + "));\n}\n";
  }
  w += "void main() {\n";
  for (int c = 0; c < l.in_chunks(); ++c)
    w += "    vec4 c" + std::to_string(c) + " = sb_harness_fetch(" + (core ? std::to_string(c) : flt(c)) + ");\n";
  w += call_block(fn, structs, l);
  for (int i = 0; i < k.chunks; ++i) {
    std::string r = "r" + std::to_string(k.first_chunk + i);
    if (core) w += "    sb_harness_out" + std::to_string(i) + " = " + r + ";\n";
    else w += "    gl_FragData[" + std::to_string(i) + "] = " + r + ";\n";
  }
  w += "}\n";
  k.wrapper = w;
  return k;
}

}  // namespace shadebook::harness
