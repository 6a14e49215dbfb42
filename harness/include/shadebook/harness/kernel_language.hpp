// shadebook/harness/kernel_language.hpp: the languages a function's export runs in beside the
// library's own GLSL (`shadebook check --lang`), one row each.
//
// A row is everything the harness knows of a language: its report columns (one per variant:
// HLSL's shader models; WGSL has one), the stages its kernel wrapper has, and the wrapper itself
// (hlsl_kernel.hpp, wgsl_kernel.hpp), which reads a sample's input chunks from a buffer, builds
// the arguments, calls the export's function and writes the output chunks. The runner prepares
// each function's export per row and runs it in the Session an Engine opens for the row's name;
// a new language is a row here, a wrapper, and an engine that opens sessions for it.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "shadebook/harness/engine.hpp"
#include "shadebook/harness/generator.hpp"

namespace shadebook::harness {

struct KernelLanguage {
  std::string_view name;   // "hlsl": check --lang, export --lang, Kernel::language, Result::lang
  bool shader_models;      // its columns are one per RunOptions::shader_models; else one, `name`
  // The column (Result::target) of a variant: "hlsl5.0"; "wgsl".
  std::string (*column)(const std::string& variant);
  // "" when the wrapper has stage `s`, else why not.
  std::string (*stage_unsupported)(Stage s);
  // The kernel of pass `pass` (fragment stage: the outputs one pass writes; compute: one pass).
  KernelText (*generate)(const Function& fn, const StructTable& structs, const Kernel& k, Stage s, const Grid& g, int pass);
};

// Every row, in the order the reports show their columns.
const std::vector<KernelLanguage>& kernel_languages();
const KernelLanguage* kernel_language(std::string_view name);  // null: no such row

}  // namespace shadebook::harness
