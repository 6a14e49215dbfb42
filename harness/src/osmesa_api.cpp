// backend.hpp (glcorearb.h) before osmesa.h, which pulls in GL/gl.h.
#include "shadebook/harness/backend.hpp"
#include "osmesa_api.hpp"

#include <dlfcn.h>

#include <mutex>
#include <string>
#include <type_traits>

namespace shadebook::harness::osmesa {

const Api& api() {
  static Api a;
  static std::string error;
  static std::once_flag once;
  std::call_once(once, [] {
    void* lib = ::dlopen("libOSMesa.so.8", RTLD_NOW | RTLD_LOCAL);
    if (lib == nullptr) {
      const char* e = ::dlerror();
      error = std::string("cannot load libOSMesa.so.8 (Debian package libosmesa6): ") + (e ? e : "unknown error");
      return;
    }
    auto sym = [&](auto& fn, const char* name) { fn = reinterpret_cast<std::remove_reference_t<decltype(fn)>>(::dlsym(lib, name)); };
    sym(a.CreateContextAttribs, "OSMesaCreateContextAttribs");
    sym(a.DestroyContext, "OSMesaDestroyContext");
    sym(a.MakeCurrent, "OSMesaMakeCurrent");
    sym(a.GetProcAddress, "OSMesaGetProcAddress");
    if (!a.CreateContextAttribs || !a.DestroyContext || !a.MakeCurrent || !a.GetProcAddress)
      error = "libOSMesa.so.8 lacks OSMesaCreateContextAttribs and friends (Mesa 11.2 or later needed)";
  });
  if (!error.empty()) throw ContextError("osmesa: " + error);
  return a;
}

}  // namespace shadebook::harness::osmesa
