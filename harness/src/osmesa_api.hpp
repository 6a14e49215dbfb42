// harness/src/osmesa_api.hpp: OSMesa, loaded when first used. Linking libOSMesa would load Mesa
// and LLVM into every run of the shadebook program (`shadebook include` too: 4x its start-up time
// and 50 MiB of memory), so the backend opens it with dlopen instead.
#pragma once

#include <GL/osmesa.h>

namespace shadebook::harness::osmesa {

struct Api {
  decltype(&::OSMesaCreateContextAttribs) CreateContextAttribs = nullptr;
  decltype(&::OSMesaDestroyContext) DestroyContext = nullptr;
  decltype(&::OSMesaMakeCurrent) MakeCurrent = nullptr;
  decltype(&::OSMesaGetProcAddress) GetProcAddress = nullptr;
};

// The loaded library's entry points; throws ContextError naming the library and dlerror() when
// it cannot be loaded.
const Api& api();

}  // namespace shadebook::harness::osmesa
