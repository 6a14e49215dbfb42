// harness/src/generator.cpp: test shaders, one shared call block wrapped per stage.
#include "shadebook/harness/generator.hpp"

#include <algorithm>
#include <stdexcept>

#include "shadebook/harness/gl.hpp"  // CompileError

namespace shadebook::harness {
namespace {

const char* const kSwz = "xyzw";

// Float k of a member whose inputs start at chunk `chunk0`.
std::string scalar_in(int k, int chunk0) { return "c" + std::to_string(chunk0 + k / 4) + "." + kSwz[k % 4]; }

std::string flt(double v) {
  std::string s = std::to_string(v);
  return s;
}

// A struct's name where the kernel's code has it (an export may have renamed it).
std::string type_name(const Type& t, const KernelSource* src) {
  if (src == nullptr || t.kind != Type::Kind::structure) return t.name;
  auto it = src->types.find(t.name);
  return it == src->types.end() ? t.name : it->second;
}

// A GLSL expression that builds a value of type t from input floats starting at k.
std::string build(const Type& t, int& k, const StructTable& structs, int chunk0, const KernelSource* src) {
  auto conv = [&](Scalar s) {
    std::string e = scalar_in(k++, chunk0);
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
      std::string e = type_name(t, src) + "(";
      bool first = true;
      for (const auto& f : it->second.fields) {
        e += (first ? "" : ", ") + build(f.type, k, structs, chunk0, src);
        first = false;
      }
      return e + ")";
    }
  }
  return "";
}

bool core_glsl(pp::Target t) { return pp::target_version(t) >= 300; }

}  // namespace

void flatten_value(const Type& t, const std::string& e, const StructTable& structs, std::vector<std::string>& out,
                   std::string_view language) {
  auto conv = [&](Scalar s, const std::string& x) {
    if (language == "wgsl") {
      if (s == Scalar::int_) return "f32(" + x + ")";
      if (s == Scalar::bool_) return "select(0.0, 1.0, " + x + ")";
      return x;
    }
    const std::string f = language == "hlsl" ? "f" : "";
    if (s == Scalar::int_) return "float(" + x + ")";
    if (s == Scalar::bool_) return "(" + x + " ? 1.0" + f + " : 0.0" + f + ")";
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
      for (const auto& f : it->second.fields) flatten_value(f.type, e + "." + f.name, structs, out, language);
      return;
    }
  }
}

void build_value(const Type& t, const std::string& var, int& k, const StructTable& structs, std::string_view language,
                 std::string (*type_name)(const Type&), std::string& out) {
  auto in = [&](Scalar sc) {
    const std::string e = "c" + std::to_string(k / 4) + "." + kSwz[k % 4];
    ++k;
    if (sc == Scalar::int_) return (language == "wgsl" ? "i32(" : "int(") + e + ")";
    if (sc == Scalar::bool_) return "(" + e + (language == "wgsl" ? " != 0.0)" : " != 0.0f)");
    return e;
  };
  switch (t.kind) {
    case Type::Kind::scalar: out += "    " + var + " = " + in(t.scalar) + ";\n"; return;
    case Type::Kind::vec:
    case Type::Kind::mat: {
      // A matrix's floats are GLSL's columns in order: HLSL's rows in order, and what WGSL's
      // matCxR constructor takes.
      const int n = t.kind == Type::Kind::vec ? t.n : t.n * t.n;
      std::string e = type_name(t) + "(";
      for (int i = 0; i < n; ++i) e += (i ? ", " : "") + in(t.scalar);
      out += "    " + var + " = " + e + ");\n";
      return;
    }
    case Type::Kind::structure: {
      auto it = structs.find(t.name);
      if (it == structs.end()) throw std::runtime_error("unknown struct " + t.name);
      for (const auto& f : it->second.fields) build_value(f.type, var + "." + f.name, k, structs, language, type_name, out);
      return;
    }
  }
}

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
  if (s == Stage::comp && !has_compute(t))
    return "GLSL " + std::string(pp::target_name(t)) + " has no compute shaders (GLSL 4.30 / ES 3.10)";
  return "";
}

bool has_compute(pp::Target t) {
  return t == pp::Target::gl450 || t == pp::Target::es300 || t == pp::Target::vk450;
}

VertexCapture vertex_capture(pp::Target t) {
  // Transform feedback where GLSL has it and GL names the varyings; through a varying and a
  // render target before GLSL 1.30 / ES 3.00, and for SPIR-V (whose outputs have no names).
  return pp::target_version(t) >= 300 && t != pp::Target::vk450 ? VertexCapture::transform_feedback
                                                                  : VertexCapture::varying;
}

std::string_view dialect_name(Dialect d) { return d == Dialect::webgl ? "webgl" : "gl"; }

int max_outputs(pp::Target t, Stage s, Dialect d) {
  if (s == Stage::comp || (s == Stage::vert && vertex_capture(t) == VertexCapture::transform_feedback))
    return 1 << 20;  // buffers: no per-pass limit
  // Draw buffers: es100 has gl_FragData[0] only, unless WebGL's draw buffers give it four.
  return t == pp::Target::es100 && d != Dialect::webgl ? 1 : 4;
}

int passes(const Layout& l, pp::Target t, Stage s, Dialect d) {
  int m = max_outputs(t, s, d);
  return std::max(1, (l.out_chunks() + m - 1) / m);
}

std::string kernel_source_key(const Function& fn, pp::Target target) {
  return fn.file + "|" + fn.sig.key() + "|" + std::string(pp::target_name(target));
}

const KernelSource* find_kernel_source(const KernelSources* sources, const Function& fn, pp::Target target) {
  if (sources == nullptr) return nullptr;
  const std::string where = fn.sig.display() + " for " + std::string(pp::target_name(target));
  auto s = sources->find(kernel_source_key(fn, target));
  if (s == sources->end()) throw CompileError("no exported form of " + where);
  if (!s->second.error.empty()) throw CompileError("the export of " + where + " failed: " + s->second.error);
  return &s->second;
}

std::string call_block(const Function& fn, const StructTable& structs, const Layout& l, const KernelSource* src) {
  return call_block(Member{&fn, l, 0, 0}, 0, structs, src);
}

std::string call_block(const Member& member, int m, const StructTable& structs, const KernelSource* src) {
  const Function& fn = *member.fn;
  const Layout& l = member.layout;
  const std::string tag = m == 0 ? "" : std::to_string(m);  // member 0 as a kernel of its own
  std::string b;
  int k = 0;
  std::vector<std::string> args;
  for (const auto& p : fn.sig.params) {
    std::string var = "sb_harness_a" + tag + "_" + p.name;
    if (p.dir == Dir::out) {
      b += "    " + type_name(p.type, src) + " " + var + ";\n";
    } else {
      b += "    " + type_name(p.type, src) + " " + var + " = " + build(p.type, k, structs, member.in_chunk, src) + ";\n";
    }
    args.push_back(var);
  }
  std::string call = (src ? src->function : fn.sig.name) + "(";
  for (std::size_t i = 0; i < args.size(); ++i) call += (i ? ", " : "") + args[i];
  call += ")";
  std::vector<std::string> outs;
  if (fn.sig.returns_void()) {
    b += "    " + call + ";\n";
  } else {
    const std::string ret = "sb_harness_ret" + tag;
    b += "    " + type_name(fn.sig.ret, src) + " " + ret + " = " + call + ";\n";
    flatten_value(fn.sig.ret, ret, structs, outs);
  }
  for (std::size_t i = 0; i < fn.sig.params.size(); ++i)
    if (fn.sig.params[i].dir != Dir::in) flatten_value(fn.sig.params[i].type, args[i], structs, outs);
  while (outs.size() % 4 != 0) outs.push_back("0.0");
  for (int c = 0; c < l.out_chunks(); ++c) {
    auto at = [&](int i) { return outs[static_cast<std::size_t>(4 * c + i)]; };
    b += "    vec4 r" + std::to_string(member.out_chunk + c) + " = vec4(" + at(0) + ", " + at(1) + ", " + at(2) + ", " +
         at(3) + ");\n";
  }
  return b;
}

Batch single(const Function& fn, const StructTable& structs, pp::Target target, Stage stage, Dialect dialect) {
  Batch b;
  b.members.push_back(Member{&fn, layout_of(fn.sig, structs), 0, 0});
  b.in_chunks = b.members[0].layout.in_chunks();
  b.out_chunks = b.members[0].layout.out_chunks();
  b.outputs_per_pass = max_outputs(target, stage, target == pp::Target::es100 ? dialect : Dialect::gl);
  return b;
}

int passes(const Batch& b, pp::Target, Stage) {
  return std::max(1, (b.out_chunks + b.outputs_per_pass - 1) / b.outputs_per_pass);
}

std::vector<Batch> plan_batches(const std::vector<const Function*>& fns, const StructTable& structs, pp::Target target,
                                Stage stage, const Grid& grid, const KernelLimits& limits) {
  const bool feedback = stage == Stage::vert && vertex_capture(target) == VertexCapture::transform_feedback;
  // Output chunks one pass of a kernel may write: storage buffers hold any number; transform
  // feedback what the context captures; render targets what it draws to at once (GLSL ES 1.00:
  // gl_FragData[0] only), and through varyings what a vertex shader may output.
  int outputs = max_outputs(target, stage);
  if (feedback) outputs = std::min(limits.feedback_chunks, limits.vertex_outputs);
  else if (target == pp::Target::es100) outputs = stage == Stage::vert ? std::max(1, limits.es100_draw_buffers) : 1;
  else if (stage != Stage::comp) outputs = std::max(1, limits.draw_buffers);
  if (stage == Stage::vert && !feedback) outputs = std::min(outputs, limits.vertex_outputs);
  const int rows = std::max(1, limits.texture_rows / std::max(1, grid.height));  // input chunks the texture holds
  std::vector<std::vector<std::pair<const Function*, Layout>>> groups;
  int in = 0, out = 0;
  for (const Function* f : fns) {
    Layout l;
    bool laid_out = true;
    try {
      l = layout_of(f->sig, structs);
    } catch (const std::exception&) {
      laid_out = false;
    }
    // Alone: a function whose layout cannot be made (generate() says why), or that needs more
    // than one pass or more input chunks than the texture holds.
    const bool alone = !laid_out || l.out_chunks() > outputs || l.in_chunks() > rows;
    const bool full = groups.empty() || alone || static_cast<int>(groups.back().size()) >= limits.members ||
                      out + l.out_chunks() > outputs || in + l.in_chunks() > rows;
    if (full) groups.emplace_back(), in = out = 0;
    groups.back().emplace_back(f, l);
    in += l.in_chunks();
    out += l.out_chunks();
    if (alone) groups.emplace_back(), in = out = 0;
  }
  std::vector<Batch> batches;
  for (auto& g : groups) {
    if (g.empty()) continue;
    if (g.size() == 1) {  // a batch of one is the function's own kernel, byte for byte
      Batch b;
      b.members.push_back(Member{g[0].first, g[0].second, 0, 0});
      b.in_chunks = g[0].second.in_chunks();
      b.out_chunks = g[0].second.out_chunks();
      b.outputs_per_pass = max_outputs(target, stage);
      batches.push_back(std::move(b));
      continue;
    }
    Batch b;
    for (auto& [f, l] : g) {
      b.members.push_back(Member{f, l, b.in_chunks, b.out_chunks});
      b.in_chunks += l.in_chunks();
      b.out_chunks += l.out_chunks();
    }
    b.outputs_per_pass = outputs;
    batches.push_back(std::move(b));
  }
  return batches;
}

KernelText generate(const Function& fn, const StructTable& structs, pp::Target target, Stage stage, const Grid& grid,
                    int pass, Dialect dialect, const KernelSource* src) {
  if (std::string why = stage_unsupported(target, stage); !why.empty()) throw std::runtime_error(why);
  return generate(single(fn, structs, target, stage, dialect), structs, target, stage, grid, pass, dialect, src);
}

KernelText generate(const Batch& batch, const StructTable& structs, pp::Target target, Stage stage, const Grid& grid,
                    int pass, Dialect dialect, const KernelSource* src) {
  if (std::string why = stage_unsupported(target, stage); !why.empty()) throw std::runtime_error(why);
  if (batch.members.empty()) throw std::runtime_error("an empty batch of functions");
  // An export is one function's code: two exports in one kernel would define their helpers twice.
  if (src && batch.members.size() > 1) throw std::runtime_error("a batch of exported functions");
  const Function& fn = *batch.members[0].fn;
  const bool one = batch.members.size() == 1;
  KernelText k;
  // Only WebGL 1's es100 differs from the gl dialect (draw buffers); every other kernel is gl's.
  if (target != pp::Target::es100) dialect = Dialect::gl;
  k.dialect = dialect;
  const bool draw_buffers = dialect == Dialect::webgl;  // GL_EXT_draw_buffers: gl_FragData[0..3]
  const int m = batch.outputs_per_pass;
  k.first_chunk = pass * m;
  k.chunks = std::min(m, batch.out_chunks - k.first_chunk);
  k.spirv = target == pp::Target::vk450;
  const bool core = core_glsl(target);
  const bool es = pp::target_is_es(target);
  const bool spv = k.spirv;
  const std::string version(pp::target_version_line(target));
  const std::string prec = es ? "precision highp float;\nprecision highp int;\n" : "";
  // In every fragment shader that writes more than gl_FragData[0] (an #extension comes before code).
  const std::string ext = draw_buffers ? "#extension GL_EXT_draw_buffers : require\n" : "";
  // Declarations in the spelling of each GLSL: SPIR-V needs every location and binding explicit.
  auto loc = [&](int i) { return spv ? "layout(location = " + std::to_string(i) + ") " : std::string(); };
  auto vin = [&](int i, const std::string& type, const std::string& name) {
    return loc(i) + (core ? "in " : "attribute ") + type + " " + name + ";\n";
  };
  // A point's varyings are its vertex's own; `flat` where GLSL has it (vk450, the one core target
  // whose vertex stage goes through a varying) makes sure nothing interpolates them: lavapipe's
  // interpolation turned -0.0 into +0.0.
  const std::string flat = spv ? "flat " : "";
  auto vout = [&](int i, const std::string& name) {
    return loc(i) + flat + (core ? "out" : "varying") + " vec4 " + name + ";\n";
  };
  auto fin = [&](int i, const std::string& name) {
    return loc(i) + flat + (core ? "in" : "varying") + " vec4 " + name + ";\n";
  };
  auto fout = [&](int i) {
    return core ? "layout(location = " + std::to_string(i) + ") out vec4 sb_harness_out" + std::to_string(i) + ";\n"
                : std::string();
  };
  auto fwrite = [&](int i, const std::string& value) {
    return core ? "    sb_harness_out" + std::to_string(i) + " = " + value + ";\n"
                : "    gl_FragData[" + std::to_string(i) + "] = " + value + ";\n";
  };
  const std::string sampler = spv ? "layout(binding = 0) uniform sampler2D sb_harness_in;\n"
                              : es ? "uniform highp sampler2D sb_harness_in;\n"
                                   : "uniform sampler2D sb_harness_in;\n";
  const int chunks = std::max(1, batch.in_chunks);  // input chunks a sample: the texture's rows per grid row
  const std::string W = std::to_string(grid.width), N = std::to_string(chunks);
  // GLSL ES 1.00 writes more than gl_FragData[0] through GL_EXT_draw_buffers: in the harness's
  // own fragment shader of a vertex-stage batch only. (In the fragment stage, gl_FragData is the
  // kernel's output, mediump in ES 1.00: llvmpipe's fp16 results of ES 1.00 functions, a known
  // deviation, come out otherwise with the extension, so there a function writes one chunk per
  // pass, alone, as it always has; plan_batches gives it no more.)
  const bool es100_mrt = target == pp::Target::es100 && m > 1 && stage == Stage::vert;
  const std::string mrt = es100_mrt ? "#extension GL_EXT_draw_buffers : require\n" : "";

  std::string w;
  if (one) {
    w += "// generated by shadebook's harness: " + fn.sig.display() + " from " + fn.file + (src ? ", as exported" : "") +
         " (" + std::string(stage_name(stage)) + ")\n";
  } else {
    w += "// generated by shadebook's harness (" + std::string(stage_name(stage)) + "): " +
         std::to_string(batch.members.size()) + " functions, each with its own inputs and outputs\n";
    for (std::size_t i = 0; i < batch.members.size(); ++i)
      w += "//   " + batch.members[i].fn->sig.display() + " from " + batch.members[i].fn->file + "\n";
  }
  // highp, always: the budgets are the spec's highp bounds. The preprocessor's ES 1.00 default
  // falls back to mediump without GL_FRAGMENT_PRECISION_HIGH, and llvmpipe then computes in
  // fp16 (about 11 bits), which would be measured as the library's error.
  if (stage == Stage::frag) w += ext;
  w += prec;
  if (src) {
    w += src->text;  // the function's shadebook export, in place of its file
    if (!src->text.empty() && src->text.back() != '\n') w += "\n";
  } else {
    std::vector<std::string> files;
    for (const auto& mb : batch.members)
      if (std::find(files.begin(), files.end(), mb.fn->file) == files.end()) files.push_back(mb.fn->file);
    for (const auto& f : files) w += "#include \"" + f + "\"\n";
  }
  auto inputs = [&](const std::string& from) {
    std::string b;
    for (int c = 0; c < batch.in_chunks; ++c) {
      std::string e = from;
      for (std::size_t at; (at = e.find('#')) != std::string::npos;) e.replace(at, 1, std::to_string(c));
      b += "    vec4 c" + std::to_string(c) + " = " + e + ";\n";
    }
    return b;
  };
  // The members whose outputs this pass writes (the others would be dead code), their calls.
  auto calls = [&](int first, int count) {
    std::string b;
    for (std::size_t i = 0; i < batch.members.size(); ++i) {
      const Member& mb = batch.members[i];
      if (mb.out_chunk + mb.layout.out_chunks() <= first || mb.out_chunk >= first + count) continue;
      b += call_block(mb, static_cast<int>(i), structs, src);
    }
    return b;
  };

  if (stage == Stage::comp) {
    // One invocation per sample; chunk c of sample s is element s * in_chunks + c.
    k.capture = Capture::storage_buffer;
    if (target == pp::Target::es300) k.version = "#version 310 es";  // ES 3.00 has no compute stage
    k.first_chunk = 0;
    k.chunks = batch.out_chunks;
    const std::string IN = std::to_string(chunks) + "u", OUT = std::to_string(batch.out_chunks) + "u";
    w += "layout(local_size_x = " + std::to_string(kComputeGroup) + ") in;\n";
    w += "layout(std430, binding = 0) readonly buffer sb_harness_in_block { vec4 sb_harness_in[]; };\n";
    w += "layout(std430, binding = 1) writeonly buffer sb_harness_out_block { vec4 sb_harness_out[]; };\n";
    w += "void main() {\n    uint sb_harness_s = gl_GlobalInvocationID.x;\n";
    w += inputs("sb_harness_in[sb_harness_s * " + IN + " + #u]");
    w += calls(0, k.chunks);
    for (int i = 0; i < k.chunks; ++i)
      w += "    sb_harness_out[sb_harness_s * " + OUT + " + " + std::to_string(i) + "u] = r" + std::to_string(i) + ";\n";
    w += "}\n";
    k.wrapper = w;
    return k;
  }

  if (stage == Stage::vert && vertex_capture(target) == VertexCapture::transform_feedback) {
    // Sample gl_VertexID; every output chunk to a captured varying; nothing rasterised.
    k.capture = Capture::transform_feedback;
    k.other = version + "\n" + prec + "out vec4 sb_harness_frag;\nvoid main() { sb_harness_frag = vec4(0.0); }\n";
    k.first_chunk = 0;
    k.chunks = batch.out_chunks;
    w += sampler;
    // sb_harness_base: the executor draws at most 4096 points at a time (softpipe's gl_VertexID
    // restarts at 0 every 4096 vertices of one draw).
    w += "uniform int sb_harness_base;\n";
    w += "vec4 sb_harness_fetch(int c) {\n";
    w += "    int i = gl_VertexID + sb_harness_base;\n";
    w += "    return texelFetch(sb_harness_in, ivec2(i % " + W + ", (i / " + W + ") * " + N + " + c), 0);\n}\n";
    for (int i = 0; i < k.chunks; ++i) {
      w += "out vec4 sb_harness_out" + std::to_string(i) + ";\n";
      k.captured.push_back("sb_harness_out" + std::to_string(i));
    }
    w += "void main() {\n";
    w += inputs("sb_harness_fetch(#)");
    w += calls(0, k.chunks);
    for (int i = 0; i < k.chunks; ++i) w += "    sb_harness_out" + std::to_string(i) + " = r" + std::to_string(i) + ";\n";
    w += "    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);\n}\n";
    k.wrapper = w;
    return k;
  }

  const int rows = grid.height * chunks;
  // Chunk c of the sample at pixel (x, y) is texel (x, y * N + c) (staging.hpp): a sample's chunks
  // on adjacent rows, so the fetches of a quad share a tile of softpipe's direct-mapped texture
  // cache (16 tiles of 32 x 32 texels; chunks 128 rows apart, as they were, mapped 4 tiles apart
  // and evicted each other whenever a kernel read more than four). A NEAREST fetch at a texel's
  // centre is exact; texelFetch from GLSL 1.30 / ES 3.00 on.
  auto fetch = [&](const std::string& texel, bool vertex) {
    if (core)
      return "vec4 sb_harness_fetch(int c) {\n    ivec2 p = ivec2(" + texel + ");\n    return texelFetch(sb_harness_in, ivec2(p.x, p.y * " +
             N + " + c), 0);\n}\n";
    return "vec4 sb_harness_fetch(float c) {\n    vec2 p = vec2(" + texel + ".x, (" + texel + ".y - 0.5) * " +
           flt(chunks) + " + c + 0.5);\n    return " + (vertex ? "texture2DLod" : "texture2D") +
           "(sb_harness_in, p / vec2(" + flt(grid.width) + ", " + flt(rows) + ")" + (vertex ? ", 0.0" : "") + ");\n}\n";
  };
  const std::string fetch_chunk = core ? "sb_harness_fetch(#)" : "sb_harness_fetch(float(#))";

  if (stage == Stage::vert) {
    // One point per sample, on its pixel: sb_harness_texel is that pixel's centre, where the
    // vertex shader fetches the sample's inputs (no gl_VertexID before GLSL 1.30 / ES 3.00, and
    // vertex attributes would cap the inputs at 16 vec4s). This pass's output chunks leave
    // through varyings, which the harness's fragment shader writes to the RGBA32F render targets
    // unchanged: a point's varyings are its vertex's own, with nothing to interpolate.
    k.capture = Capture::render_targets;
    k.attributes = {"sb_harness_pos", "sb_harness_texel"};
    w += vin(0, "vec2", "sb_harness_pos") + vin(1, "vec2", "sb_harness_texel");
    w += sampler + fetch("sb_harness_texel", true);
    std::string f = version + "\n" + (draw_buffers ? ext : mrt) + prec;
    for (int i = 0; i < k.chunks; ++i) {
      w += vout(i, "sb_harness_v" + std::to_string(i));
      f += fin(i, "sb_harness_v" + std::to_string(i)) + fout(i);
    }
    f += "void main() {\n";
    for (int i = 0; i < k.chunks; ++i) f += fwrite(i, "sb_harness_v" + std::to_string(i));
    f += "}\n";
    k.other = f;
    w += "void main() {\n";
    w += inputs(fetch_chunk);
    w += calls(k.first_chunk, k.chunks);
    for (int i = 0; i < k.chunks; ++i)
      w += "    sb_harness_v" + std::to_string(i) + " = r" + std::to_string(k.first_chunk + i) + ";\n";
    w += "    gl_Position = vec4(sb_harness_pos, 0.0, 1.0);\n    gl_PointSize = 1.0;\n}\n";
    k.wrapper = w;
    return k;
  }

  // The fragment stage: one triangle covering the viewport, the sample at gl_FragCoord.
  k.capture = Capture::render_targets;
  k.attributes.push_back("sb_harness_pos");
  k.other = version + "\n" + prec + vin(0, "vec2", "sb_harness_pos") +
            "void main() { gl_Position = vec4(sb_harness_pos, 0.0, 1.0); }\n";
  w += sampler + fetch("gl_FragCoord.xy", false);
  for (int i = 0; i < k.chunks; ++i) w += fout(i);
  w += "void main() {\n";
  w += inputs(fetch_chunk);
  w += calls(k.first_chunk, k.chunks);
  for (int i = 0; i < k.chunks; ++i) w += fwrite(i, "r" + std::to_string(k.first_chunk + i));
  w += "}\n";
  k.wrapper = w;
  return k;
}

}  // namespace shadebook::harness
