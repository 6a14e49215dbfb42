// tests/harness/toy_registry.hpp: the toy library's references bound as the library's would be.
#pragma once

#include "shadebook/harness/registry.hpp"
#include "toy_reference.hpp"

SHADEBOOK_GLSL_STRUCT(toy::ToyLight<double>, "sb_ToyLight")

namespace shadebook::harness::testing {

inline std::string toy_root() { return SHADEBOOK_SOURCE_DIR "/tests/harness/data/toy"; }

// As the library's registry does it (SHADEBOOK_BIND), so the float instantiation (the budget's
// noise term) is exercised too; sb_toyLight stays a plain function pointer (double only).
#define SB_TOY(REG, NAME, ...) \
  (REG).bind_as<__VA_ARGS__>("sb_" #NAME, [](auto&&... a) { return ::toy::NAME(a...); })

inline Registry toy_registry() {
  using namespace ref_types;
  Registry r;
  SB_TOY(r, toyScale, f1, f1);
  SB_TOY(r, toyScale, v3, f1);
  r.bind("sb_toyLight", &toy::toyLight<double>);
  SB_TOY(r, toyRotate, m3, v3);
  SB_TOY(r, toyTranslate, m4, v3);
  SB_TOY(r, toyShade, const toy::ToyLight<double>&, v3);
  SB_TOY(r, toySplit, f1, int&, f1&);
  return r;
}

}  // namespace shadebook::harness::testing
