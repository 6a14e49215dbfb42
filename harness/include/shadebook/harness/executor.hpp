// shadebook/harness/executor.hpp: runs a generated kernel on a GL Context (Amber's executor): the
// egl and osmesa engines' Session (engine.hpp) is a Context and an Executor.
//
// Each kernel is flattened by the Flattener (the wrapper #includes the library file; the
// harness never pastes files), compiled and linked with GL errors checked after every step; a
// compile or link log is mapped to the library's file:line through the preprocessor's SourceMap.
// vk450 kernels are compiled by glslang to SPIR-V for OpenGL (the validator's own glslang setup)
// and loaded with glShaderBinary + glSpecializeShaderARB.
#pragma once

#include <cstddef>
#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "shadebook/harness/backend.hpp"
#include "shadebook/harness/engine.hpp"
#include "shadebook/harness/flatten.hpp"
#include "shadebook/harness/generator.hpp"
#include "shadebook/harness/hlsl_kernel.hpp"

namespace shadebook::harness {

// "" when the context can run this stage and target, else why not (no compute shaders before GL
// 4.3 / GLES 3.1, no GL_ARB_gl_spirv for vk450).
std::string context_unsupported(const ContextInfo& info, pp::Target target, Stage stage);

class Executor {
 public:
  // `glsl_root`: the folder library files are included from (the library's glsl/ or a copy).
  Executor(Context& context, std::string glsl_root, Grid grid = {});
  ~Executor();
  Executor(const Executor&) = delete;
  Executor& operator=(const Executor&) = delete;

  // Runs fn over `count` samples of layout_of(fn).in_floats floats each; returns count *
  // out_floats floats. Throws CompileError or GlError.
  std::vector<float> run(const Function& fn, const StructTable& structs, pp::Target target, Stage stage,
                         const std::vector<float>& inputs, std::size_t count);

  // HLSL (shadebook check --lang hlsl): fn's kernel is the HLSL wrapper (hlsl_kernel.hpp) around
  // `source`, fn's HLSL export, in which it is called `function`; it runs in the GL 4.5 context of
  // vk450 (GL_ARB_gl_spirv), fragment or compute stage. `model` names the shader model the export
  // was written for (part of the program's identity). Throws CompileError or GlError.
  using HlslSource = harness::HlslSource;
  std::vector<float> run_hlsl(const Function& fn, const StructTable& structs, const HlslSource& src, Stage stage,
                              const std::vector<float>& inputs, std::size_t count);

  // Compiles and links every pass of fn's kernel now (run() does so on first use).
  void compile(const Function& fn, const StructTable& structs, pp::Target target, Stage stage);

  // A batch of functions in one kernel (plan_batches): member m's `count` samples of its
  // layout's in_floats each in inputs[m]; returns each member's count * out_floats floats.
  // Throws CompileError or GlError.
  using Samples = Session::Samples;
  using Outputs = std::vector<std::vector<float>>;
  std::vector<std::vector<float>> run(const Batch& batch, const StructTable& structs, pp::Target target, Stage stage,
                                      const std::vector<Samples>& inputs);

  // What one kernel may hold on this context, read from GL (draw buffers, transform feedback,
  // vertex outputs, texture size).
  const KernelLimits& limits() const { return limits_; }
  void set_limits(const KernelLimits& l) { limits_ = l; }

  // Every function of `jobs` for one target and stage, in as few kernels as limits() allow
  // (plan_batches): llvmpipe's cost of a program is mostly fixed, so a cold check compiles one
  // program for several functions instead of one each. The results are each function's own, as
  // run() gives them; a batch that fails in any way is run again one function at a time, so a
  // failure is the failing function's, with the message run() gives. `starting` (may be empty)
  // is called before each batch runs, with its first function and its size.
  using Job = Session::Job;
  using Outcome = Session::Outcome;
  std::vector<Outcome> run_all(const std::vector<Job>& jobs, const StructTable& structs, pp::Target target, Stage stage,
                               const std::function<void(const Function& first, std::size_t members)>& starting = {});

  const Grid& grid() const { return grid_; }
  const Timings& timings() const { return timings_; }
  void reset_timings() { timings_ = {}; }

  // How the library reaches the driver. flatten (the default): shadebook's preprocessor, as users
  // get it. driver: every library file as a named string and the kernel compiled with
  // glCompileShaderIncludeARB (GL_ARB_shading_language_include; desktop GL targets only), so the
  // driver resolves the #includes itself: results must be bit-identical to flatten's.
  enum class Includes { flatten, driver };
  void set_includes(Includes mode) { includes_ = mode; }

  // Kernels take each function's library code from its export (shadebook check --export) instead
  // of #include-ing its file; a function missing there is an error. null: the files (the default).
  void set_sources(const KernelSources* sources) { sources_ = sources; }

 private:
  struct Program;
  Outputs run_targets(const Batch& b, const StructTable& structs, pp::Target target, Stage stage,
                      const std::vector<Samples>& inputs);
  Outputs run_feedback(const Batch& b, const StructTable& structs, pp::Target target, const std::vector<Samples>& inputs);
  Outputs run_compute(const Batch& b, const StructTable& structs, pp::Target target, const std::vector<Samples>& inputs);
  Program& program(const Batch& b, const StructTable& structs, pp::Target target, Stage stage, int pass);
  GLuint shader(const KernelText& k, GLenum type, const std::string& text, const pp::SourceMap* map,
                const std::string& what);
  Context& ctx_;
  std::string root_;
  Grid grid_;
  std::map<std::string, std::unique_ptr<Program>> programs_;
  Flattener flattener_;
  Includes includes_ = Includes::flatten;
  const HlslSource* hlsl_ = nullptr;  // during run_hlsl
  const KernelSources* sources_ = nullptr;
  bool named_strings_ = false;  // the library is registered with glNamedStringARB
  void register_named_strings();
  void first_draw(Program& p, double seconds);
  GLuint vao_ = 0, vbo_ = 0;  // the triangle that covers the viewport
  GLuint inputs_ = 0;         // the RGBA32F texture of the inputs (fragment and vertex stages)
  GLsizei input_rows_ = 0;    // its height (grid height x the last function's input chunks)
  KernelLimits limits_;
  Timings timings_;
};

}  // namespace shadebook::harness
