// shadebook/harness/flatten.hpp: a generated kernel made into the one text a compiler gets.
//
// The generator's wrapper #includes the library file (the harness never pastes files); the
// preprocessor flattens it for the kernel's target, as users get it, and keeps the SourceMap that
// maps a compiler's message (Mesa's, glslang's, ANGLE's) back to the library's file and line.
// Every engine flattens through this one class.
#pragma once

#include <map>
#include <memory>
#include <string>

#include "shadebook/harness/generator.hpp"
#include "shadebook/preprocess/preprocess.hpp"

namespace shadebook::harness {

struct FlatKernel {
  std::string text;    // #version first; the library and the wrapper, no #line directives
  pp::SourceMap map;   // every line of `text` to the file the user wrote
};

class Flattener {
 public:
  explicit Flattener(std::string glsl_root);
  ~Flattener();
  Flattener(const Flattener&) = delete;
  Flattener& operator=(const Flattener&) = delete;

  // The kernel's wrapper flattened for `target` (with KernelText::version instead of the target's
  // #version where the generator asks for one). Throws CompileError (gl.hpp) with the
  // preprocessor's diagnostics when it does not preprocess. SHADEBOOK_KEEP_KERNELS=DIR keeps a
  // copy of every text flattened there (debugging: the exact text a driver compiled).
  FlatKernel flatten(const Function& fn, const KernelText& k, pp::Target target, Stage stage, int pass);

  const std::string& root() const { return root_; }

 private:
  pp::Preprocessor& preprocessor(pp::Target target);
  std::string root_;
  // One preprocessor per target, kept: it reads and analyses each library file once, not once
  // per kernel. Its host collects the diagnostics of the current run only.
  pp::FileSystemHost host_;
  std::map<pp::Target, std::unique_ptr<pp::Preprocessor>> preprocessors_;
};

}  // namespace shadebook::harness
