// harness/src/registry.cpp: the library's GLSL overloads bound to their CPU references.
// One line per overload; see registry.hpp for the forms.
#include "shadebook/harness/registry.hpp"

namespace shadebook::harness {

const Registry& Registry::library() {
  static const Registry r = [] {
    Registry reg;
    return reg;
  }();
  return r;
}

}  // namespace shadebook::harness
