// shadebook/harness/executor.hpp: runs a generated kernel on a Context (Amber's executor).
//
// Each kernel is flattened by the preprocessor (the wrapper #includes the library file; the
// harness never pastes files), compiled and linked with GL errors checked after every step; a
// compile or link log is mapped to the library's file:line through the preprocessor's SourceMap.
#pragma once

#include <cstddef>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "shadebook/harness/backend.hpp"
#include "shadebook/harness/generator.hpp"

namespace shadebook::harness {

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

  const Grid& grid() const { return grid_; }

  // How the library reaches the driver. flatten (the default): shadebook's preprocessor, as users
  // get it. driver: every library file as a named string and the kernel compiled with
  // glCompileShaderIncludeARB (GL_ARB_shading_language_include; desktop GL targets only), so the
  // driver resolves the #includes itself: results must be bit-identical to flatten's.
  enum class Includes { flatten, driver };
  void set_includes(Includes mode) { includes_ = mode; }

 private:
  struct Program;
  std::vector<float> run_vertex(const Function& fn, const StructTable& structs, pp::Target target,
                                const std::vector<float>& inputs, std::size_t count);
  Program& program(const Function& fn, const StructTable& structs, pp::Target target, Stage stage, int pass);
  Context& ctx_;
  std::string root_;
  Grid grid_;
  std::map<std::string, std::unique_ptr<Program>> programs_;
  Includes includes_ = Includes::flatten;
  bool named_strings_ = false;  // the library is registered with glNamedStringARB
  void register_named_strings();
  GLuint vao_ = 0, vbo_ = 0;
};

}  // namespace shadebook::harness
