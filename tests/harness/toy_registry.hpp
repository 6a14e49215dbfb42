// tests/harness/toy_registry.hpp: the toy library's references bound as the library's would be.
#pragma once

#include "shadebook/harness/registry.hpp"
#include "toy_reference.hpp"

SHADEBOOK_GLSL_STRUCT(toy::ToyLight<double>, "sb_ToyLight")

namespace shadebook::harness::testing {

inline std::string toy_root() { return SHADEBOOK_SOURCE_DIR "/tests/harness/data/toy"; }

inline Registry toy_registry() {
  Registry r;
  r.bind("sb_toyScale", +[](double x, double k) { return toy::toyScale(x, k); });
  r.bind("sb_toyScale", +[](glm::dvec3 x, double k) { return toy::toyScale(x, k); });
  r.bind("sb_toyLight", &toy::toyLight<double>);
  r.bind("sb_toyRotate", &toy::toyRotate<double>);
  r.bind("sb_toyTranslate", &toy::toyTranslate<double>);
  r.bind("sb_toyShade", &toy::toyShade<double>);
  r.bind("sb_toySplit", &toy::toySplit<double>);
  return r;
}

}  // namespace shadebook::harness::testing
