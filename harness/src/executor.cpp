// harness/src/executor.cpp: compile, upload, draw, read back.
#include "shadebook/harness/executor.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>

namespace shadebook::harness {

struct Executor::Program {
  GLuint id = 0;
  KernelText text;
  const Gl* gl = nullptr;
  ~Program() {
    if (id) gl->DeleteProgram(id);
  }
};

namespace {

}  // namespace

Executor::Executor(Context& context, std::string glsl_root, Grid grid)
    : ctx_(context), root_(std::move(glsl_root)), grid_(grid) {
  const Gl& gl = ctx_.gl();
  // One triangle that covers the viewport.
  const float tri[] = {-1.f, -1.f, 3.f, -1.f, -1.f, 3.f};
  gl.GenVertexArrays(1, &vao_);
  gl.BindVertexArray(vao_);
  gl.GenBuffers(1, &vbo_);
  gl.BindBuffer(GL_ARRAY_BUFFER, vbo_);
  gl.BufferData(GL_ARRAY_BUFFER, sizeof tri, tri, GL_STATIC_DRAW);
  gl.EnableVertexAttribArray(0);
  gl.VertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
  check_gl(gl, "vertex buffer setup");
}

// The vertex stage: one point per sample, inputs by gl_VertexID, every output chunk captured by
// transform feedback (interleaved) into one buffer; nothing is rasterised.
std::vector<float> Executor::run_vertex(const Function& fn, const StructTable& structs, pp::Target target,
                                        const std::vector<float>& inputs, std::size_t count) {
  const Gl& gl = ctx_.gl();
  const Layout l = layout_of(fn.sig, structs);
  const int W = grid_.width, H = grid_.height;
  const std::size_t per_draw = static_cast<std::size_t>(W) * static_cast<std::size_t>(H);
  const int in_chunks = std::max(1, l.in_chunks());
  const auto in_floats = static_cast<std::size_t>(l.in_floats), out_floats = static_cast<std::size_t>(l.out_floats);
  const auto out_chunks = static_cast<std::size_t>(l.out_chunks());
  std::vector<float> out(count * out_floats);
  Program& p = program(fn, structs, target, Stage::vert, 0);
  GLuint tex = 0, buf = 0, vao = 0, fbo = 0, rt = 0;
  gl.GenTextures(1, &tex);
  gl.GenBuffers(1, &buf);
  gl.GenVertexArrays(1, &vao);  // no attributes: the sample is gl_VertexID
  // A complete framebuffer even though nothing is rasterised: a surfaceless context has none.
  gl.GenFramebuffers(1, &fbo);
  gl.GenTextures(1, &rt);
  auto cleanup = [&] {
    gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
    gl.DeleteFramebuffers(1, &fbo);
    gl.DeleteTextures(1, &rt);
    gl.BindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, 0);
    gl.Disable(GL_RASTERIZER_DISCARD);
    gl.DeleteVertexArrays(1, &vao);
    gl.DeleteBuffers(1, &buf);
    gl.DeleteTextures(1, &tex);
  };
  try {
    gl.ActiveTexture(GL_TEXTURE0);
    gl.BindTexture(GL_TEXTURE_2D, tex);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl.BindTexture(GL_TEXTURE_2D, rt);
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, 1, 1, 0, GL_RGBA, GL_FLOAT, nullptr);
    gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
    gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, rt, 0);
    const GLenum buf0 = GL_COLOR_ATTACHMENT0;
    gl.DrawBuffers(1, &buf0);
    gl.Viewport(0, 0, 1, 1);
    gl.BindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, buf);
    gl.BufferData(GL_TRANSFORM_FEEDBACK_BUFFER, static_cast<GLsizeiptr>(per_draw * out_chunks * 4 * sizeof(float)),
                  nullptr, GL_STREAM_READ);
    check_gl(gl, "transform feedback setup");
    std::vector<float> texels(per_draw * static_cast<std::size_t>(in_chunks) * 4);
    for (std::size_t base = 0; base < count; base += per_draw) {
      const std::size_t n = std::min(per_draw, count - base);
      std::fill(texels.begin(), texels.end(), 0.f);
      for (std::size_t s = 0; s < n; ++s)
        for (std::size_t f = 0; f < in_floats; ++f)
          texels[((f / 4) * per_draw + s) * 4 + f % 4] = inputs[(base + s) * in_floats + f];
      gl.BindTexture(GL_TEXTURE_2D, tex);
      gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, W, H * in_chunks, 0, GL_RGBA, GL_FLOAT, texels.data());
      check_gl(gl, "uploading the inputs");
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
        check_gl(gl, "drawing with transform feedback");
        const auto bytes = static_cast<GLsizeiptr>(m * out_chunks * 4 * sizeof(float));
        const auto* mapped =
            static_cast<const float*>(gl.MapBufferRange(GL_TRANSFORM_FEEDBACK_BUFFER, 0, bytes, GL_MAP_READ_BIT));
        check_gl(gl, "mapping the captured results");
        if (!mapped) throw GlError("glMapBufferRange returned null for the captured results");
        for (std::size_t s = 0; s < m; ++s)
          for (std::size_t f = 0; f < out_floats; ++f)
            out[(base + sub + s) * out_floats + f] = mapped[s * out_chunks * 4 + f];
        gl.UnmapBuffer(GL_TRANSFORM_FEEDBACK_BUFFER);
        check_gl(gl, "unmapping the captured results");
      }
    }
    gl.UseProgram(0);
    gl.BindVertexArray(vao_);
  } catch (...) {
    cleanup();
    throw;
  }
  cleanup();
  check_gl(gl, "releasing the transform feedback buffer");
  return out;
}

Executor::~Executor() {
  const Gl& gl = ctx_.gl();
  programs_.clear();
  gl.DeleteBuffers(1, &vbo_);
  gl.DeleteVertexArrays(1, &vao_);
}

Executor::Program& Executor::program(const Function& fn, const StructTable& structs, pp::Target target, Stage stage,
                                     int pass) {
  std::string key = fn.file + "|" + fn.sig.key() + "|" + std::string(pp::target_name(target)) + "|" +
                    std::string(stage_name(stage)) + "|" + std::to_string(pass) +
                    (includes_ == Includes::driver ? "|driver" : "");
  auto it = programs_.find(key);
  if (it != programs_.end()) return *it->second;

  const Gl& gl = ctx_.gl();
  auto p = std::make_unique<Program>();
  p->gl = &gl;
  p->text = generate(fn, structs, target, stage, grid_, pass);

  if (includes_ == Includes::driver) {
    // The driver's own #include: no preprocessor, no SourceMap (its log names its own strings).
    if (pp::target_is_es(target) || stage != Stage::frag)
      throw GlError("driver includes: GL_ARB_shading_language_include is for desktop GL fragment kernels here");
    register_named_strings();
    const std::string text = std::string(pp::target_version_line(target)) +
                             "\n#extension GL_ARB_shading_language_include : require\n" + p->text.wrapper;
    const std::string what = "driver-included kernel of " + fn.sig.display();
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
    auto& ref = *p;
    programs_[key] = std::move(p);
    return ref;
  }

  pp::FileSystemHost host;
  pp::Options opt;
  opt.include_dirs = {root_};
  opt.target = target;
  // No #line directives: Mesa 22.3 applies "#line N S"'s line but prints source 0 in its logs, so
  // numeric mode would map library errors to the wrapper. Without them, the driver reports the
  // flattened text's own lines in source 0, which the SourceMap maps to the file the user wrote.
  opt.lines = pp::LineMode::none;
  pp::Preprocessor pre(host, opt);
  const std::string name = "<harness " + fn.sig.name + " " + std::string(pp::target_name(target)) + ">";
  pp::Result r = pre.run_text(p->text.wrapper, name, root_);
  if (!r.ok) {
    std::string log;
    for (const auto& d : host.diagnostics) log += pp::format(d);
    throw CompileError("the kernel for " + fn.sig.display() + " does not preprocess:\n" + log);
  }
  if (const char* keep = std::getenv("SHADEBOOK_KEEP_KERNELS")) {  // debugging: the exact text compiled
    std::string path = std::string(keep) + "/" + fn.sig.name + "_" + std::to_string(std::hash<std::string>{}(key) % 100000) +
                       "_" + std::string(pp::target_name(target)) + "_" + std::to_string(pass) + ".frag";
    if (std::FILE* f = std::fopen(path.c_str(), "w")) {
      std::fputs(r.text.c_str(), f);
      std::fclose(f);
    }
  }
    const std::string what = std::string(stage_name(stage)) + " kernel of " + fn.sig.display() + " for " +
                           std::string(pp::target_name(target));
  // The library kernel is the stage under test; the other one is the harness's own.
  const bool vert = stage == Stage::vert;
  GLuint vs = 0, fs = 0;
  vs = vert ? compile_shader(gl, GL_VERTEX_SHADER, r.text, &r.map, what)
            : compile_shader(gl, GL_VERTEX_SHADER, p->text.other, nullptr, "vertex shader for " + what);
  try {
    fs = vert ? compile_shader(gl, GL_FRAGMENT_SHADER, p->text.other, nullptr, "fragment shader for " + what)
              : compile_shader(gl, GL_FRAGMENT_SHADER, r.text, &r.map, what);
  } catch (...) {
    gl.DeleteShader(vs);
    throw;
  }
  p->id = gl.CreateProgram();
  gl.AttachShader(p->id, vs);
  gl.AttachShader(p->id, fs);
  gl.BindAttribLocation(p->id, 0, "sb_harness_pos");
  if (vert) {
    std::vector<const char*> names;
    for (const auto& n : p->text.captured) names.push_back(n.c_str());
    gl.TransformFeedbackVaryings(p->id, static_cast<GLsizei>(names.size()), names.data(), GL_INTERLEAVED_ATTRIBS);
  }
  gl.LinkProgram(p->id);
  gl.DeleteShader(vs);
  gl.DeleteShader(fs);
  check_gl(gl, ("linking " + what).c_str());
  GLint ok = 0;
  gl.GetProgramiv(p->id, GL_LINK_STATUS, &ok);
  if (!ok) throw CompileError(what + " does not link:\n" + r.map.map_log(program_log(gl, p->id)));
  auto& ref = *p;
  programs_[key] = std::move(p);
  return ref;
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

std::vector<float> Executor::run(const Function& fn, const StructTable& structs, pp::Target target, Stage stage,
                                 const std::vector<float>& inputs, std::size_t count) {
  const Gl& gl = ctx_.gl();
  const Layout l = layout_of(fn.sig, structs);
  const int W = grid_.width, H = grid_.height;
  const std::size_t per_draw = static_cast<std::size_t>(W) * static_cast<std::size_t>(H);
  const int in_chunks = std::max(1, l.in_chunks());
  const auto in_floats = static_cast<std::size_t>(l.in_floats);
  const auto out_floats = static_cast<std::size_t>(l.out_floats);
  std::vector<float> out(count * out_floats);
  const int npass = passes(l, target, stage);

  if (stage == Stage::vert) return run_vertex(fn, structs, target, inputs, count);
  GLuint tex = 0, fbo = 0;
  std::vector<GLuint> targets(4);
  gl.GenTextures(1, &tex);
  gl.GenFramebuffers(1, &fbo);
  gl.GenTextures(4, targets.data());
  auto cleanup = [&] {
    gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
    gl.DeleteFramebuffers(1, &fbo);
    gl.DeleteTextures(4, targets.data());
    gl.DeleteTextures(1, &tex);
  };
  try {
    gl.ActiveTexture(GL_TEXTURE0);
    gl.BindTexture(GL_TEXTURE_2D, tex);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    check_gl(gl, "input texture setup");
    gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
    for (int i = 0; i < 4; ++i) {
      gl.BindTexture(GL_TEXTURE_2D, targets[static_cast<std::size_t>(i)]);
      gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
      gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
      gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, W, H, 0, GL_RGBA, GL_FLOAT, nullptr);
    }
    gl.BindTexture(GL_TEXTURE_2D, tex);
    check_gl(gl, "render target setup (RGBA32F)");
    gl.Viewport(0, 0, W, H);
    gl.Disable(GL_BLEND);
    gl.Disable(GL_DITHER);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 4);
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);

    std::vector<float> texels(per_draw * static_cast<std::size_t>(in_chunks) * 4);
    std::vector<float> readback(per_draw * 4);
    for (std::size_t base = 0; base < count; base += per_draw) {
      const std::size_t n = std::min(per_draw, count - base);
      std::fill(texels.begin(), texels.end(), 0.f);
      for (std::size_t s = 0; s < n; ++s)
        for (std::size_t f = 0; f < in_floats; ++f) {
          std::size_t c = f / 4;
          texels[(c * per_draw + s) * 4 + f % 4] = inputs[(base + s) * in_floats + f];
        }
      gl.BindTexture(GL_TEXTURE_2D, tex);
      gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, W, H * in_chunks, 0, GL_RGBA, GL_FLOAT, texels.data());
      check_gl(gl, "uploading the inputs");
      for (int pass = 0; pass < npass; ++pass) {
        Program& p = program(fn, structs, target, stage, pass);
        gl.UseProgram(p.id);
        GLint loc = gl.GetUniformLocation(p.id, "sb_harness_in");
        if (loc >= 0) gl.Uniform1i(loc, 0);
        check_gl(gl, "binding the kernel");
        std::vector<GLenum> bufs;
        for (int i = 0; i < p.text.chunks; ++i) {
          gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(i), GL_TEXTURE_2D,
                                  targets[static_cast<std::size_t>(i)], 0);
          bufs.push_back(GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(i));
        }
        for (int i = p.text.chunks; i < 4; ++i)
          gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(i), GL_TEXTURE_2D, 0, 0);
        gl.DrawBuffers(static_cast<GLsizei>(bufs.size()), bufs.data());
        check_gl(gl, "attaching the render targets");
        GLenum status = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
        if (status != GL_FRAMEBUFFER_COMPLETE)
          throw GlError("the RGBA32F framebuffer is incomplete (status 0x" + std::to_string(status) + ")");
        gl.BindVertexArray(vao_);
        gl.DrawArrays(GL_TRIANGLES, 0, 3);
        check_gl(gl, "drawing");
        for (int i = 0; i < p.text.chunks; ++i) {
          gl.ReadBuffer(GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(i));
          gl.ReadPixels(0, 0, W, H, GL_RGBA, GL_FLOAT, readback.data());
          check_gl(gl, "reading back the results");
          const std::size_t c = static_cast<std::size_t>(p.text.first_chunk + i);
          for (std::size_t s = 0; s < n; ++s)
            for (std::size_t j = 0; j < 4; ++j) {
              std::size_t f = c * 4 + j;
              if (f < out_floats) out[(base + s) * out_floats + f] = readback[s * 4 + j];
            }
        }
      }
    }
    gl.UseProgram(0);
  } catch (...) {
    cleanup();
    throw;
  }
  cleanup();
  check_gl(gl, "releasing the framebuffer");
  return out;
}

}  // namespace shadebook::harness
