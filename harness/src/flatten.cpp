// harness/src/flatten.cpp: the generator's wrapper through the preprocessor, for every engine.
#include "shadebook/harness/flatten.hpp"

#include <cstdio>
#include <cstdlib>
#include <functional>

#include "shadebook/harness/gl.hpp"

namespace shadebook::harness {

Flattener::Flattener(std::string glsl_root) : root_(std::move(glsl_root)) {}
Flattener::~Flattener() = default;

pp::Preprocessor& Flattener::preprocessor(pp::Target target) {
  auto& pre = preprocessors_[target];
  if (!pre) {
    pp::Options opt;
    opt.include_dirs = {root_};
    opt.target = target;
    // No #line directives: Mesa 22.3 applies "#line N S"'s line but prints source 0 in its logs,
    // so numeric mode would map library errors to the wrapper. Without them, a compiler reports
    // the flattened text's own lines in source 0, which the SourceMap maps to the file the user wrote.
    opt.lines = pp::LineMode::none;
    pre = std::make_unique<pp::Preprocessor>(host_, opt);
  }
  return *pre;
}

FlatKernel Flattener::flatten(const Function& fn, const KernelText& k, pp::Target target, Stage stage, int pass) {
  const std::string name = "<harness " + fn.sig.name + " " + std::string(pp::target_name(target)) + ">";
  host_.diagnostics.clear();
  pp::Result r = preprocessor(target).run_text(k.wrapper, name, root_);
  if (!r.ok) {
    std::string log;
    for (const auto& d : host_.diagnostics) log += pp::format(d);
    throw CompileError("the kernel for " + fn.sig.display() + " does not preprocess:\n" + log);
  }
  if (!k.version.empty()) {
    // The preprocessor wrote the target's #version on the first line; the kernel needs another
    // (es300's compute kernels are ES 3.10: ES 3.00 has no compute stage).
    const std::string_view own = pp::target_version_line(target);
    if (r.text.compare(0, own.size(), own) == 0) r.text.replace(0, own.size(), k.version);
  }
  if (const char* keep = std::getenv("SHADEBOOK_KEEP_KERNELS")) {
    const std::string key = fn.file + "|" + fn.sig.key();
    const std::string path = std::string(keep) + "/" + fn.sig.name + "_" +
                             std::to_string(std::hash<std::string>{}(key) % 100000) + "_" +
                             std::string(pp::target_name(target)) + "_" + std::string(stage_name(stage)) + "_" +
                             std::to_string(pass) + (k.dialect == Dialect::webgl ? "_webgl" : "") + ".glsl";
    if (std::FILE* f = std::fopen(path.c_str(), "w")) {
      std::fputs(r.text.c_str(), f);
      std::fclose(f);
    }
  }
  return {std::move(r.text), std::move(r.map)};
}

}  // namespace shadebook::harness
