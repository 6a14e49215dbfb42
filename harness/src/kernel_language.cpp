// harness/src/kernel_language.cpp: the rows of kernel_language.hpp.
#include "shadebook/harness/kernel_language.hpp"

#include <algorithm>

#include "shadebook/harness/hlsl_kernel.hpp"
#include "shadebook/harness/wgsl_kernel.hpp"

namespace shadebook::harness {

const std::vector<KernelLanguage>& kernel_languages() {
  static const std::vector<KernelLanguage> rows{
      {"hlsl", true, [](const std::string& model) { return "hlsl" + model; }, hlsl_stage_unsupported,
       [](const Function& fn, const StructTable& structs, const Kernel& k, Stage s, const Grid& g, int pass) {
         return generate_hlsl(fn, structs, k.text, k.function, s, g, pass);
       }},
      {"wgsl", false, [](const std::string&) { return std::string("wgsl"); }, wgsl_stage_unsupported,
       [](const Function& fn, const StructTable& structs, const Kernel& k, Stage s, const Grid&, int) {
         return generate_wgsl(fn, structs, k.text, k.function, s);
       }},
  };
  return rows;
}

const KernelLanguage* kernel_language(std::string_view name) {
  const auto& rows = kernel_languages();
  auto it = std::find_if(rows.begin(), rows.end(), [&](const KernelLanguage& l) { return l.name == name; });
  return it == rows.end() ? nullptr : &*it;
}

}  // namespace shadebook::harness
