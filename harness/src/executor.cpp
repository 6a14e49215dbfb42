// harness/src/executor.cpp: compile, upload, draw or dispatch, read back.
#include "shadebook/harness/executor.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <utility>

#include "shadebook/harness/hlsl_kernel.hpp"
#include "shadebook/compile/compile.hpp"
#include "staging.hpp"

namespace shadebook::harness {

struct Executor::Program {
  GLuint id = 0;
  bool drawn = false;  // its first draw is where llvmpipe makes its machine code
  KernelText text;
  const Gl* gl = nullptr;
  ~Program() {
    if (id) gl->DeleteProgram(id);
  }
};

namespace {

using Clock = std::chrono::steady_clock;

// Adds the time since it was made (or since the last lap) to one of the Timings.
class Stopwatch {
 public:
  Stopwatch() : t_(Clock::now()) {}
  double lap(double& into) {
    const auto now = Clock::now();
    const double d = std::chrono::duration<double>(now - t_).count();
    into += d;
    t_ = now;
    return d;
  }

 private:
  Clock::time_point t_;
};

// The GL version a context reports ("4.5 (Core Profile) Mesa 22.3.6", "OpenGL ES 3.2 Mesa ...").
std::pair<int, int> gl_version(const std::string& v) {
  std::size_t i = v.find_first_of("0123456789");
  int major = 0, minor = 0;
  if (i != std::string::npos) std::sscanf(v.c_str() + i, "%d.%d", &major, &minor);
  return {major, minor};
}

compile::Stage validator_stage(GLenum type) {
  return type == GL_COMPUTE_SHADER ? compile::Stage::comp
         : type == GL_VERTEX_SHADER ? compile::Stage::vert
                                    : compile::Stage::frag;
}

// A batch's sizes in what the executor moves: per member its floats and chunks, and where its
// chunks sit among the batch's; samples per draw. For a batch of one function the layout, packing
// and unpacking below are staging.hpp's, which the other engines use (they run one function per
// kernel); a batch puts each member's chunks in its own span of the texture or buffer.
struct Sizes {
  struct Part {
    std::size_t in_floats, out_floats, in_chunk, in_chunks, out_chunk, out_chunks;
  };
  Sizes(const Batch& b, const Grid& g)
      : in_chunks(static_cast<std::size_t>(std::max(1, b.in_chunks))),
        out_chunks(static_cast<std::size_t>(b.out_chunks)),
        per_draw(static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.height)) {
    for (const Member& m : b.members)
      parts.push_back({static_cast<std::size_t>(m.layout.in_floats), static_cast<std::size_t>(m.layout.out_floats),
                       static_cast<std::size_t>(m.in_chunk), static_cast<std::size_t>(m.layout.in_chunks()),
                       static_cast<std::size_t>(m.out_chunk), static_cast<std::size_t>(m.layout.out_chunks())});
  }
  std::vector<Part> parts;
  std::size_t in_chunks, out_chunks, per_draw;
  // The member whose outputs hold batch output chunk c.
  std::size_t owner(std::size_t c) const {
    std::size_t m = 0;
    while (m + 1 < parts.size() && parts[m + 1].out_chunk <= c) ++m;
    return m;
  }
};

// How many of member m's samples a draw from sample `base` holds.
std::size_t in_draw(const std::vector<Executor::Samples>& in, std::size_t m, std::size_t base, std::size_t per_draw) {
  return in[m].count > base ? std::min(per_draw, in[m].count - base) : 0;
}
// The samples a draw from `base` covers: the most any member has there.
std::size_t draw_size(const std::vector<Executor::Samples>& in, std::size_t base, std::size_t per_draw) {
  std::size_t n = 0;
  for (std::size_t m = 0; m < in.size(); ++m) n = std::max(n, in_draw(in, m, base, per_draw));
  return n;
}
std::size_t most_samples(const std::vector<Executor::Samples>& in) {
  std::size_t n = 0;
  for (const auto& x : in) n = std::max(n, x.count);
  return n;
}

// The inputs of the draw from sample `base`: each member's samples in its own span of the batch's
// chunks, in staging.hpp's layouts (the input texture's texels, a `g.width` wide grid; with
// sample_major a storage buffer's elements). Every float of `out` is written: the inputs, and
// zeros in the unused lanes, chunks and samples.
void pack(const Sizes& z, const Grid& g, const std::vector<Executor::Samples>& in, std::size_t base,
          std::vector<float>& out, bool sample_major) {
  std::fill(out.begin(), out.end(), 0.f);
  for (std::size_t m = 0; m < z.parts.size(); ++m) {
    const auto& p = z.parts[m];
    const std::size_t n = in_draw(in, m, base, z.per_draw);
    if (n == 0) continue;
    const float* src = in[m].values->data() + base * p.in_floats;
    if (sample_major) staging::place_elements(src, n, p.in_floats, p.in_chunk, z.in_chunks, out.data());
    else staging::place_texels(src, n, p.in_floats, p.in_chunk, z.in_chunks, static_cast<std::size_t>(g.width), out.data());
  }
}

// Results of the draw from `base`, sample-major as buffers hold them (each sample's out_chunks
// vec4s), into each member's outputs.
void unpack(const Sizes& z, const std::vector<Executor::Samples>& in, std::size_t base, std::size_t n, const float* from,
            Executor::Outputs& out) {
  for (std::size_t m = 0; m < z.parts.size(); ++m) {
    const auto& p = z.parts[m];
    const std::size_t k = std::min(n, in_draw(in, m, base, z.per_draw));
    for (std::size_t s = 0; s < k; ++s)
      std::memcpy(out[m].data() + (base + s) * p.out_floats, from + (s * z.out_chunks + p.out_chunk) * 4,
                  p.out_floats * sizeof(float));
  }
}

// Releases a run's GL objects however the run ends; done() releases them now and checks GL.
class Release {
 public:
  Release(const Gl& gl, std::function<void()> f) : gl_(gl), f_(std::move(f)) {}
  ~Release() {
    if (f_) f_();
  }
  Release(const Release&) = delete;
  Release& operator=(const Release&) = delete;
  void done(const char* step) {
    std::exchange(f_, nullptr)();
    check_gl(gl_, step);
  }

 private:
  const Gl& gl_;
  std::function<void()> f_;
};

// The draw from sample `base` into the RGBA32F input texture `tex`: chunk c of sample s at texel
// (s % width, (s / width) * in_chunks + c). `rows` is the texture's height now; it is reallocated
// only when a batch needs another (glTexSubImage2D otherwise): the kernels before GLSL 1.30
// address it in normalised coordinates, so its height must be exactly the batch's.
void upload_texture(const Gl& gl, GLuint tex, GLsizei& rows, const Grid& g, const Sizes& z,
                    const std::vector<Executor::Samples>& inputs, std::size_t base, std::vector<float>& texels) {
  texels.resize(z.per_draw * z.in_chunks * 4);
  pack(z, g, inputs, base, texels, false);
  gl.BindTexture(GL_TEXTURE_2D, tex);
  const GLsizei need = g.height * static_cast<GLsizei>(z.in_chunks);
  if (need != rows) {
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, g.width, need, 0, GL_RGBA, GL_FLOAT, texels.data());
    rows = need;
  } else {
    gl.TexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, g.width, need, GL_RGBA, GL_FLOAT, texels.data());
  }
  check_gl(gl, "uploading the inputs");
}

// Maps the buffer bound to `binding` and hands its first n samples of results (out_chunks vec4s
// each) to unpack.
void read_mapped(const Gl& gl, GLenum binding, const Sizes& z, const std::vector<Executor::Samples>& in, std::size_t base,
                 std::size_t n, Executor::Outputs& out) {
  const auto bytes = static_cast<GLsizeiptr>(n * z.out_chunks * 4 * sizeof(float));
  const auto* mapped = static_cast<const float*>(gl.MapBufferRange(binding, 0, bytes, GL_MAP_READ_BIT));
  check_gl(gl, "mapping the results");
  if (!mapped) throw GlError("glMapBufferRange returned null for the results");
  unpack(z, in, base, n, mapped, out);
  gl.UnmapBuffer(binding);
  check_gl(gl, "unmapping the results");
}

Executor::Outputs sized_outputs(const Sizes& z, const std::vector<Executor::Samples>& in) {
  Executor::Outputs out(z.parts.size());
  for (std::size_t m = 0; m < out.size(); ++m) out[m].resize(in[m].count * z.parts[m].out_floats);
  return out;
}

// The limits the context reports; what it does not say stays GL's minimum.
KernelLimits read_limits(const Gl& gl, const ContextInfo& info) {
  KernelLimits l;
  auto get = [&](GLenum e, GLint fallback) {
    GLint v = 0;
    gl.GetIntegerv(e, &v);
    return gl.GetError() == GL_NO_ERROR && v > 0 ? v : fallback;
  };
  const bool es = info.version.find("OpenGL ES") != std::string::npos;
  l.draw_buffers = std::min(get(GL_MAX_DRAW_BUFFERS, 4), get(GL_MAX_COLOR_ATTACHMENTS, 4));
  l.feedback_chunks = get(GL_MAX_TRANSFORM_FEEDBACK_INTERLEAVED_COMPONENTS, 64) / 4;
  // Vertex outputs besides gl_Position: GL_MAX_VARYING_VECTORS exists in GL 4.1+ and ES; the
  // components count everywhere from GL 3.2 and ES 3.0.
  l.vertex_outputs = get(GL_MAX_VERTEX_OUTPUT_COMPONENTS, es ? 64 : 64) / 4 - 1;
  l.texture_rows = get(GL_MAX_TEXTURE_SIZE, 2048);
  if (es && has_extension(info.extensions, "GL_EXT_draw_buffers")) l.es100_draw_buffers = l.draw_buffers;
  return l;
}

}  // namespace

std::string context_unsupported(const ContextInfo& info, pp::Target target, Stage stage) {
  const auto [major, minor] = gl_version(info.version);
  const bool es = info.version.find("OpenGL ES") != std::string::npos;
  if (stage == Stage::comp && !(es ? major > 3 || (major == 3 && minor >= 1) : major > 4 || (major == 4 && minor >= 3)))
    return "the context (" + info.version + ") has no compute shaders (GL 4.3 / GLES 3.1)";
  if (target == pp::Target::vk450 && !has_extension(info.extensions, "GL_ARB_gl_spirv"))
    return "the context (" + info.version + ") offers no GL_ARB_gl_spirv";
  return "";
}

Executor::Executor(Context& context, std::string glsl_root, Grid grid)
    : ctx_(context), root_(glsl_root), grid_(grid), flattener_(std::move(glsl_root)) {
  const Gl& gl = ctx_.gl();
  // One triangle that covers the viewport.
  gl.GenVertexArrays(1, &vao_);
  gl.BindVertexArray(vao_);
  gl.GenBuffers(1, &vbo_);
  gl.BindBuffer(GL_ARRAY_BUFFER, vbo_);
  gl.BufferData(GL_ARRAY_BUFFER, sizeof staging::kTriangle, staging::kTriangle, GL_STATIC_DRAW);
  gl.EnableVertexAttribArray(0);
  gl.VertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
  check_gl(gl, "vertex buffer setup");
  // The inputs' texture, read at texel centres only.
  gl.GenTextures(1, &inputs_);
  gl.BindTexture(GL_TEXTURE_2D, inputs_);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  gl.BindTexture(GL_TEXTURE_2D, 0);
  check_gl(gl, "input texture setup");
  limits_ = read_limits(gl, ctx_.info());
  check_gl(gl, "reading the context's limits");
}

Executor::~Executor() {
  const Gl& gl = ctx_.gl();
  programs_.clear();
  gl.DeleteTextures(1, &inputs_);
  gl.DeleteBuffers(1, &vbo_);
  gl.DeleteVertexArrays(1, &vao_);
}

GLuint Executor::shader(const KernelText& k, GLenum type, const std::string& text, const pp::SourceMap* map,
                        const std::string& what) {
  const Gl& gl = ctx_.gl();
  if (!k.spirv) return compile_shader(gl, type, text, map, what);
  const pp::SourceMap none;
  compile::Spirv spv = compile::spirv_for_opengl(text, map ? *map : none, validator_stage(type), what);
  if (!spv.ok()) {
    std::string log;
    for (const auto& d : spv.diagnostics) log += pp::format(d);
    throw CompileError(what + " does not compile to SPIR-V (glslang, OpenGL client):\n" + log);
  }
  return spirv_shader(gl, type, spv.words, what);
}

Executor::Program& Executor::program(const Batch& b, const StructTable& structs, pp::Target target, Stage stage,
                                     int pass) {
  std::string key;
  for (const Member& m : b.members) key += m.fn->file + "|" + m.fn->sig.key() + "|";
  key += std::string(pp::target_name(target)) + "|" + std::string(stage_name(stage)) + "|" + std::to_string(pass) + "/" +
         std::to_string(b.outputs_per_pass) + (includes_ == Includes::driver ? "|driver" : "") + (sources_ ? "|export" : "");
  // HLSL: the text is the program's identity (shader models whose texts are the same share it).
  if (hlsl_) key += "|hlsl " + hlsl_->function + "|" + hlsl_->source;
  auto it = programs_.find(key);
  if (it != programs_.end()) return *it->second;

  const Function& fn = *b.members[0].fn;
  const bool one = b.members.size() == 1;
  Stopwatch watch;
  const Gl& gl = ctx_.gl();
  auto p = std::make_unique<Program>();
  p->gl = &gl;
  if (hlsl_) {
    if (!one) throw GlError("a batch of HLSL kernels");  // run_hlsl runs one function
    // HLSL: glslang's HLSL front end for the kernel, its GLSL front end for the harness's vertex
    // shader, both SPIR-V for OpenGL; nothing to preprocess (the export is self-contained).
    p->text = generate_hlsl(fn, structs, hlsl_->source, hlsl_->function, stage, grid_, pass);
    const std::string what = std::string(stage_name(stage)) + " HLSL kernel of " + fn.sig.display() + " (shader model " +
                             hlsl_->model + ")";
    watch.lap(timings_.generate);
    const GLenum type = stage == Stage::comp ? GL_COMPUTE_SHADER : GL_FRAGMENT_SHADER;
    std::vector<GLuint> shaders;
    try {
      compile::Spirv spv = compile::spirv_for_opengl_from_hlsl(p->text.wrapper, stage == Stage::comp ? compile::Stage::comp
                                                                                                     : compile::Stage::frag,
                                                                "<" + what + ">");
      if (!spv.ok()) {
        std::string log;
        for (const auto& d : spv.diagnostics) log += pp::format(d);
        throw CompileError(what + " does not compile to SPIR-V (glslang's HLSL front end):\n" + log);
      }
      shaders.push_back(spirv_shader(gl, type, spv.words, what));
      if (!p->text.other.empty()) shaders.push_back(shader(p->text, GL_VERTEX_SHADER, p->text.other, nullptr, "the harness's shader for " + what));
    } catch (...) {
      for (GLuint sh : shaders) gl.DeleteShader(sh);
      throw;
    }
    p->id = gl.CreateProgram();
    for (GLuint sh : shaders) gl.AttachShader(p->id, sh);
    gl.LinkProgram(p->id);
    for (GLuint sh : shaders) gl.DeleteShader(sh);
    check_gl(gl, ("linking " + what).c_str());
    GLint linked = 0;
    gl.GetProgramiv(p->id, GL_LINK_STATUS, &linked);
    if (!linked) throw CompileError(what + " does not link:\n" + program_log(gl, p->id));
    watch.lap(timings_.compile);
    ++timings_.programs;
    auto& ref = *p;
    programs_[key] = std::move(p);
    return ref;
  }
  // An export holds one function (run_all does not batch them).
  const KernelSource* src = one ? find_kernel_source(sources_, fn, target) : nullptr;
  if (!one && sources_) throw GlError("a batch of exported functions");
  p->text = one ? generate(fn, structs, target, stage, grid_, pass, Dialect::gl, src) : generate(b, structs, target, stage, grid_, pass);

  if (includes_ == Includes::driver) {
    // The driver's own #include: no preprocessor, no SourceMap (its log names its own strings).
    if (pp::target_is_es(target) || stage != Stage::frag || p->text.spirv)
      throw GlError("driver includes: GL_ARB_shading_language_include is for desktop GL fragment kernels here");
    register_named_strings();
    const std::string text = std::string(pp::target_version_line(target)) +
                             "\n#extension GL_ARB_shading_language_include : require\n" + p->text.wrapper;
    const std::string what = "driver-included kernel of " + fn.sig.display();
    watch.lap(timings_.generate);
    GLuint vs = compile_shader(gl, GL_VERTEX_SHADER, p->text.other, nullptr, "vertex shader for " + what);
    GLuint fs = 0;
    try {
      // Search path "/.": Mesa 22.3 rejects "/" itself (GL_INVALID_VALUE).
      fs = compile_shader(gl, GL_FRAGMENT_SHADER, text, nullptr, what, "/.");
    } catch (...) {
      gl.DeleteShader(vs);
      throw;
    }
    p->id = link_program(gl, {vs, fs}, {{0, "sb_harness_pos"}}, what);
    watch.lap(timings_.compile);
    ++timings_.programs;
    auto& ref = *p;
    programs_[key] = std::move(p);
    return ref;
  }

  std::string listed = fn.sig.name;
  for (std::size_t i = 1; i < b.members.size(); ++i) listed += "," + b.members[i].fn->sig.name;
  const std::string display = one ? fn.sig.display() : std::to_string(b.members.size()) + " functions (" + listed + ")";
  // A batch is flattened under its first function's name; one that does not preprocess is run
  // again one function at a time (run_all), so the error a cell gets is its own function's.
  const FlatKernel r = flattener_.flatten(fn, p->text, target, stage, pass);
  watch.lap(timings_.generate);
  const std::string what = std::string(stage_name(stage)) + " kernel of " + display + " for " +
                           std::string(pp::target_name(target));
  // The library kernel is the stage under test; the other one is the harness's own.
  const GLenum kernel_type = stage == Stage::comp ? GL_COMPUTE_SHADER
                             : stage == Stage::vert ? GL_VERTEX_SHADER
                                                    : GL_FRAGMENT_SHADER;
  const GLenum other_type = stage == Stage::vert ? GL_FRAGMENT_SHADER : GL_VERTEX_SHADER;
  std::vector<GLuint> shaders;
  try {
    shaders.push_back(shader(p->text, kernel_type, r.text, &r.map, what));
    if (!p->text.other.empty())
      shaders.push_back(shader(p->text, other_type, p->text.other, nullptr, "the harness's shader for " + what));
  } catch (...) {
    for (GLuint s : shaders) gl.DeleteShader(s);
    throw;
  }
  p->id = gl.CreateProgram();
  for (GLuint s : shaders) gl.AttachShader(p->id, s);
  if (!p->text.spirv)  // SPIR-V carries its locations
    for (std::size_t i = 0; i < p->text.attributes.size(); ++i)
      gl.BindAttribLocation(p->id, static_cast<GLuint>(i), p->text.attributes[i].c_str());
  if (p->text.capture == Capture::transform_feedback) {
    std::vector<const char*> names;
    for (const auto& n : p->text.captured) names.push_back(n.c_str());
    gl.TransformFeedbackVaryings(p->id, static_cast<GLsizei>(names.size()), names.data(), GL_INTERLEAVED_ATTRIBS);
  }
  gl.LinkProgram(p->id);
  for (GLuint s : shaders) gl.DeleteShader(s);
  check_gl(gl, ("linking " + what).c_str());
  GLint ok = 0;
  gl.GetProgramiv(p->id, GL_LINK_STATUS, &ok);
  if (!ok) throw CompileError(what + " does not link:\n" + r.map.map_log(program_log(gl, p->id)));
  watch.lap(timings_.compile);
  ++timings_.programs;
  auto& ref = *p;
  programs_[key] = std::move(p);
  return ref;
}

void Executor::first_draw(Program& p, double seconds) {
  if (!p.drawn) timings_.first_draw += seconds;
  p.drawn = true;
}

void Executor::register_named_strings() {
  if (named_strings_) return;
  const Gl& gl = ctx_.gl();
  if (!gl.NamedStringARB) throw GlError("driver includes: the context offers no GL_ARB_shading_language_include");
  // Every library file under its root-relative name: "/shadebook/lighting/phong.glsl".
  for (const auto& e : std::filesystem::recursive_directory_iterator(root_)) {
    if (!e.is_regular_file() || e.path().extension() != ".glsl") continue;
    std::ifstream in(e.path(), std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    const std::string name = "/" + std::filesystem::relative(e.path(), root_).generic_string();
    const std::string body = text.str();
    gl.NamedStringARB(GL_SHADER_INCLUDE_ARB, static_cast<GLint>(name.size()), name.c_str(), static_cast<GLint>(body.size()),
                      body.c_str());
  }
  check_gl(gl, "glNamedStringARB for the library");
  named_strings_ = true;
}

void Executor::compile(const Function& fn, const StructTable& structs, pp::Target target, Stage stage) {
  if (std::string why = stage_unsupported(target, stage); !why.empty()) throw std::runtime_error(why);
  const Batch b = single(fn, structs, target, stage);
  const int n = passes(b, target, stage);
  for (int pass = 0; pass < n; ++pass) program(b, structs, target, stage, pass);
}

std::vector<float> Executor::run(const Function& fn, const StructTable& structs, pp::Target target, Stage stage,
                                 const std::vector<float>& inputs, std::size_t count) {
  if (std::string why = context_unsupported(ctx_.info(), target, stage); !why.empty()) throw GlError(why);
  if (std::string why = stage_unsupported(target, stage); !why.empty()) throw std::runtime_error(why);
  return std::move(run(single(fn, structs, target, stage), structs, target, stage, {Samples{&inputs, count}})[0]);
}

std::vector<std::vector<float>> Executor::run(const Batch& b, const StructTable& structs, pp::Target target, Stage stage,
                                              const std::vector<Samples>& inputs) {
  if (std::string why = context_unsupported(ctx_.info(), target, stage); !why.empty()) throw GlError(why);
  if (inputs.size() != b.members.size()) throw std::invalid_argument("Executor::run: one input set per member of the batch");
  for (const auto& in : inputs) timings_.samples += in.count;
  if (stage == Stage::comp) return run_compute(b, structs, target, inputs);
  if (stage == Stage::vert && vertex_capture(target) == VertexCapture::transform_feedback)
    return run_feedback(b, structs, target, inputs);
  return run_targets(b, structs, target, stage, inputs);
}

std::vector<Executor::Outcome> Executor::run_all(const std::vector<Job>& jobs, const StructTable& structs, pp::Target target,
                                                 Stage stage, const std::function<void(const Function&, std::size_t)>& starting) {
  std::vector<Outcome> out(jobs.size());
  auto alone = [&](std::size_t i) {
    try {
      out[i].outputs = run(*jobs[i].fn, structs, target, stage, *jobs[i].inputs.values, jobs[i].inputs.count);
    } catch (const std::exception& e) {
      out[i].error = e.what();
      if (out[i].error.empty()) out[i].error = "unknown error";
    }
  };
  std::vector<const Function*> fns;
  for (const auto& j : jobs) fns.push_back(j.fn);
  std::vector<Batch> batches;
  try {
    // Not the driver's #include, and not exports (each is one function's code: two in one kernel
    // would define their helpers twice): those run one function per kernel.
    if (includes_ == Includes::flatten && !sources_ && stage_unsupported(target, stage).empty())
      batches = plan_batches(fns, structs, target, stage, grid_, limits_);
  } catch (const std::exception&) {
    batches.clear();  // each function alone says what is wrong
  }
  if (batches.empty()) {
    for (std::size_t i = 0; i < jobs.size(); ++i) {
      if (starting) starting(*jobs[i].fn, 1);
      alone(i);
    }
    return out;
  }
  std::size_t next = 0;  // plan_batches keeps the order: batch members are consecutive jobs
  for (const Batch& b : batches) {
    const std::size_t first = next;
    next += b.members.size();
    if (starting) starting(*b.members[0].fn, b.members.size());
    if (b.members.size() == 1) {
      alone(first);
      continue;
    }
    std::vector<Samples> in;
    for (std::size_t i = first; i < next; ++i) in.push_back(jobs[i].inputs);
    try {
      auto results = run(b, structs, target, stage, in);
      for (std::size_t i = first; i < next; ++i) out[i].outputs = std::move(results[i - first]);
    } catch (const std::exception&) {
      for (std::size_t i = first; i < next; ++i) alone(i);
    }
  }
  return out;
}

std::vector<float> Executor::run_hlsl(const Function& fn, const StructTable& structs, const HlslSource& src, Stage stage,
                                      const std::vector<float>& inputs, std::size_t count) {
  if (std::string why = hlsl_stage_unsupported(stage); !why.empty()) throw GlError(why);
  if (std::string why = context_unsupported(ctx_.info(), pp::Target::vk450, stage); !why.empty()) throw GlError(why);
  struct Reset {
    const HlslSource*& p;
    ~Reset() { p = nullptr; }
  } reset{hlsl_};
  hlsl_ = &src;
  return std::move(run(single(fn, structs, pp::Target::vk450, stage), structs, pp::Target::vk450, stage, {Samples{&inputs, count}})[0]);
}

// The compute stage: inputs and results in storage buffers, one invocation per sample.
Executor::Outputs Executor::run_compute(const Batch& b, const StructTable& structs, pp::Target target,
                                       const std::vector<Samples>& inputs) {
  const Gl& gl = ctx_.gl();
  if (!gl.DispatchCompute || !gl.MemoryBarrier) throw GlError("the context offers no glDispatchCompute");
  const Sizes z(b, grid_);
  const std::size_t batch = z.per_draw, count = most_samples(inputs);
  const std::size_t groups_per_batch = (batch + kComputeGroup - 1) / kComputeGroup;
  const std::size_t padded = groups_per_batch * kComputeGroup;  // every invocation has its element
  Outputs out = sized_outputs(z, inputs);
  Program& p = program(b, structs, target, Stage::comp, 0);
  GLuint bufs[2] = {0, 0};
  gl.GenBuffers(2, bufs);
  Release release(gl, [&] {
    gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, 0);
    gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, 0);
    gl.DeleteBuffers(2, bufs);
    gl.UseProgram(0);
  });
  {
    std::vector<float> elements(padded * z.in_chunks * 4);
    gl.BindBuffer(GL_SHADER_STORAGE_BUFFER, bufs[1]);
    gl.BufferData(GL_SHADER_STORAGE_BUFFER, static_cast<GLsizeiptr>(padded * z.out_chunks * 4 * sizeof(float)), nullptr,
                  GL_STREAM_READ);
    check_gl(gl, "storage buffer setup");
    for (std::size_t base = 0; base < count; base += batch) {
      const std::size_t n = draw_size(inputs, base, batch);
      Stopwatch watch;
      pack(z, grid_, inputs, base, elements, true);
      gl.BindBuffer(GL_SHADER_STORAGE_BUFFER, bufs[0]);
      gl.BufferData(GL_SHADER_STORAGE_BUFFER, static_cast<GLsizeiptr>(elements.size() * sizeof(float)), elements.data(),
                    GL_STREAM_DRAW);
      gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, bufs[0]);
      gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, bufs[1]);
      check_gl(gl, "uploading the inputs");
      watch.lap(timings_.upload);
      gl.UseProgram(p.id);
      // The groups this batch fills (a short last batch costs what it holds, not a full one).
      gl.DispatchCompute(static_cast<GLuint>((n + kComputeGroup - 1) / kComputeGroup), 1, 1);
      gl.MemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
      gl.Finish();
      check_gl(gl, "dispatching the compute kernel");
      first_draw(p, watch.lap(timings_.execute));
      gl.BindBuffer(GL_SHADER_STORAGE_BUFFER, bufs[1]);
      read_mapped(gl, GL_SHADER_STORAGE_BUFFER, z, inputs, base, n, out);
      watch.lap(timings_.readback);
    }
  }
  release.done("releasing the storage buffers");
  return out;
}

// The vertex stage through transform feedback: one point per sample, inputs by gl_VertexID,
// every output chunk captured (interleaved) into one buffer; nothing is rasterised.
Executor::Outputs Executor::run_feedback(const Batch& b, const StructTable& structs, pp::Target target,
                                        const std::vector<Samples>& inputs) {
  const Gl& gl = ctx_.gl();
  const Sizes z(b, grid_);
  const std::size_t count = most_samples(inputs);
  Outputs out = sized_outputs(z, inputs);
  Program& p = program(b, structs, target, Stage::vert, 0);
  GLuint buf = 0, vao = 0, fbo = 0, rt = 0;
  gl.GenBuffers(1, &buf);
  gl.GenVertexArrays(1, &vao);  // no attributes: the sample is gl_VertexID
  // A complete framebuffer even though nothing is rasterised: a surfaceless context has none.
  gl.GenFramebuffers(1, &fbo);
  gl.GenTextures(1, &rt);
  Release release(gl, [&] {
    gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
    gl.DeleteFramebuffers(1, &fbo);
    gl.DeleteTextures(1, &rt);
    gl.BindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, 0);
    gl.Disable(GL_RASTERIZER_DISCARD);
    gl.DeleteVertexArrays(1, &vao);
    gl.DeleteBuffers(1, &buf);
    gl.UseProgram(0);
    gl.BindVertexArray(vao_);
  });
  {
    gl.ActiveTexture(GL_TEXTURE0);
    gl.BindTexture(GL_TEXTURE_2D, rt);
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, 1, 1, 0, GL_RGBA, GL_FLOAT, nullptr);
    gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
    gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, rt, 0);
    const GLenum buf0 = GL_COLOR_ATTACHMENT0;
    gl.DrawBuffers(1, &buf0);
    gl.Viewport(0, 0, 1, 1);
    gl.BindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, buf);
    gl.BufferData(GL_TRANSFORM_FEEDBACK_BUFFER, static_cast<GLsizeiptr>(z.per_draw * z.out_chunks * 4 * sizeof(float)),
                  nullptr, GL_STREAM_READ);
    check_gl(gl, "transform feedback setup");
    std::vector<float> texels;
    for (std::size_t base = 0; base < count; base += z.per_draw) {
      const std::size_t n = draw_size(inputs, base, z.per_draw);
      Stopwatch watch;
      upload_texture(gl, inputs_, input_rows_, grid_, z, inputs, base, texels);
      watch.lap(timings_.upload);
      gl.UseProgram(p.id);
      GLint loc = gl.GetUniformLocation(p.id, "sb_harness_in");
      if (loc >= 0) gl.Uniform1i(loc, 0);
      GLint base_loc = gl.GetUniformLocation(p.id, "sb_harness_base");
      gl.BindVertexArray(vao);
      // At most 4096 points per draw: softpipe's gl_VertexID restarts at 0 every 4096 vertices.
      constexpr std::size_t kPoints = 4096;
      for (std::size_t sub = 0; sub < n; sub += kPoints) {
        const std::size_t m = std::min(kPoints, n - sub);
        gl.Uniform1i(base_loc, static_cast<GLint>(sub));
        gl.Enable(GL_RASTERIZER_DISCARD);
        gl.BeginTransformFeedback(GL_POINTS);
        gl.DrawArrays(GL_POINTS, 0, static_cast<GLsizei>(m));
        gl.EndTransformFeedback();
        gl.Disable(GL_RASTERIZER_DISCARD);
        gl.Finish();
        check_gl(gl, "drawing with transform feedback");
        first_draw(p, watch.lap(timings_.execute));
        read_mapped(gl, GL_TRANSFORM_FEEDBACK_BUFFER, z, inputs, base + sub, m, out);
        watch.lap(timings_.readback);
      }
    }
  }
  release.done("releasing the transform feedback buffer");
  return out;
}

// Results in RGBA32F render targets, inputs in a texture: the fragment stage (a triangle covering
// the viewport) and the vertex stage through varyings (one point per sample, on its pixel).
Executor::Outputs Executor::run_targets(const Batch& b, const StructTable& structs, pp::Target target, Stage stage,
                                       const std::vector<Samples>& inputs) {
  const Gl& gl = ctx_.gl();
  const Sizes z(b, grid_);
  const int W = grid_.width, H = grid_.height;
  const std::size_t count = most_samples(inputs);
  Outputs out = sized_outputs(z, inputs);
  const int npass = passes(b, target, stage);
  const int attachments = std::max(4, std::min(b.outputs_per_pass, b.out_chunks));  // render targets this batch draws to
  const bool points = stage == Stage::vert;  // one point per sample, which fetches its inputs itself
  if (points) {
    GLint units = 0;
    gl.GetIntegerv(GL_MAX_VERTEX_TEXTURE_IMAGE_UNITS, &units);
    if (units < 1) throw GlError("the context has no vertex texture units (GL_MAX_VERTEX_TEXTURE_IMAGE_UNITS is 0)");
  }

  GLuint fbo = 0, pvao = 0, pvbo = 0, ssbo = 0;
  std::vector<GLuint> targets(static_cast<std::size_t>(attachments));
  gl.GenFramebuffers(1, &fbo);
  gl.GenTextures(attachments, targets.data());
  if (hlsl_) gl.GenBuffers(1, &ssbo);  // HLSL kernels read their inputs from a structured buffer
  if (points) {
    gl.GenVertexArrays(1, &pvao);
    gl.GenBuffers(1, &pvbo);
  }
  Release release(gl, [&] {
    gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
    gl.DeleteFramebuffers(1, &fbo);
    gl.DeleteTextures(attachments, targets.data());
    if (ssbo) {
      gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, 0);
      gl.DeleteBuffers(1, &ssbo);
    }
    if (points) {
      gl.DeleteBuffers(1, &pvbo);
      gl.DeleteVertexArrays(1, &pvao);
    }
    gl.UseProgram(0);
    gl.BindVertexArray(vao_);
  });
  {
    gl.ActiveTexture(GL_TEXTURE0);
    gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
    for (int i = 0; i < attachments; ++i) {
      gl.BindTexture(GL_TEXTURE_2D, targets[static_cast<std::size_t>(i)]);
      gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
      gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
      gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, W, H, 0, GL_RGBA, GL_FLOAT, nullptr);
    }
    gl.BindTexture(GL_TEXTURE_2D, inputs_);
    check_gl(gl, "render target setup (RGBA32F)");
    gl.Viewport(0, 0, W, H);
    gl.Disable(GL_BLEND);
    gl.Disable(GL_DITHER);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 4);
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
    if (points) {
      // Point s: its pixel's centre in clip space (x, y), then in pixels (the texel it fetches).
      const std::vector<float> vertices = staging::point_vertices(grid_);
      gl.BindVertexArray(pvao);
      gl.BindBuffer(GL_ARRAY_BUFFER, pvbo);
      gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(float)), vertices.data(),
                    GL_STATIC_DRAW);
      for (GLuint a = 0; a < 2; ++a) {
        gl.EnableVertexAttribArray(a);
        gl.VertexAttribPointer(a, 2, GL_FLOAT, GL_FALSE, 4 * sizeof(float),
                               reinterpret_cast<const void*>(a * 2 * sizeof(float)));
      }
      check_gl(gl, "point vertices setup");
    }

    std::vector<float> texels;
    std::vector<float> readback(z.per_draw * 4);
    for (std::size_t base = 0; base < count; base += z.per_draw) {
      const std::size_t n = draw_size(inputs, base, z.per_draw);
      // Only the rows this draw fills: a short last draw costs what it holds, not a full one.
      const auto rows = static_cast<GLsizei>(staging::rows_for(n, grid_));
      Stopwatch watch;
      if (ssbo) {
        // Sample s's chunks at elements s * in_chunks ..: the layout of the compute stage.
        texels.resize(z.per_draw * z.in_chunks * 4);
        pack(z, grid_, inputs, base, texels, true);
        gl.BindBuffer(GL_SHADER_STORAGE_BUFFER, ssbo);
        gl.BufferData(GL_SHADER_STORAGE_BUFFER, static_cast<GLsizeiptr>(texels.size() * sizeof(float)), texels.data(),
                      GL_STREAM_DRAW);
        gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, ssbo);
        check_gl(gl, "uploading the inputs");
      } else {
        upload_texture(gl, inputs_, input_rows_, grid_, z, inputs, base, texels);
      }
      watch.lap(timings_.upload);
      for (int pass = 0; pass < npass; ++pass) {
        Program& p = program(b, structs, target, stage, pass);
        watch = Stopwatch();
        gl.UseProgram(p.id);
        GLint loc = p.text.spirv ? -1 : gl.GetUniformLocation(p.id, "sb_harness_in");
        if (loc >= 0) gl.Uniform1i(loc, 0);
        check_gl(gl, "binding the kernel");
        std::vector<GLenum> bufs;
        for (int i = 0; i < p.text.chunks; ++i) {
          gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(i), GL_TEXTURE_2D,
                                  targets[static_cast<std::size_t>(i)], 0);
          bufs.push_back(GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(i));
        }
        for (int i = p.text.chunks; i < attachments; ++i)
          gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(i), GL_TEXTURE_2D, 0, 0);
        gl.DrawBuffers(static_cast<GLsizei>(bufs.size()), bufs.data());
        check_gl(gl, "attaching the render targets");
        GLenum status = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
        if (status != GL_FRAMEBUFFER_COMPLETE)
          throw GlError("the RGBA32F framebuffer is incomplete (status 0x" + std::to_string(status) + ")");
        if (points) {
          gl.BindVertexArray(pvao);
          gl.DrawArrays(GL_POINTS, 0, static_cast<GLsizei>(n));
        } else {
          gl.BindVertexArray(vao_);
          gl.Viewport(0, 0, W, rows);  // the triangle covers these rows; gl_FragCoord is unchanged
          gl.DrawArrays(GL_TRIANGLES, 0, 3);
        }
        gl.Finish();
        check_gl(gl, "drawing");
        first_draw(p, watch.lap(timings_.execute));
        for (int i = 0; i < p.text.chunks; ++i) {
          gl.ReadBuffer(GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(i));
          gl.ReadPixels(0, 0, W, rows, GL_RGBA, GL_FLOAT, readback.data());
          check_gl(gl, "reading back the results");
          // Batch chunk c is chunk c - out_chunk of the member that owns it.
          const std::size_t c = static_cast<std::size_t>(p.text.first_chunk + i), m = z.owner(c);
          const auto& part = z.parts[m];
          const std::size_t k = in_draw(inputs, m, base, z.per_draw), lc = c - part.out_chunk;
          float* dst = out[m].data() + base * part.out_floats;
          for (std::size_t s = 0; s < k; ++s)
            for (std::size_t j = 0; j < 4; ++j) {
              std::size_t f = lc * 4 + j;
              if (f < part.out_floats) dst[s * part.out_floats + f] = readback[s * 4 + j];
            }
        }
        watch.lap(timings_.readback);
      }
    }
  }
  release.done("releasing the framebuffer");
  return out;
}

}  // namespace shadebook::harness
