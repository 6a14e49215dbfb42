#include "egl_api.hpp"

#include <dlfcn.h>

#include <mutex>
#include <string>
#include <type_traits>

#include "shadebook/harness/backend.hpp"

namespace shadebook::harness::egl {

const Api& api() {
  static Api a;
  static std::string error;
  static std::once_flag once;
  std::call_once(once, [] {
    void* lib = ::dlopen("libEGL.so.1", RTLD_NOW | RTLD_LOCAL);
    if (lib == nullptr) {
      const char* e = ::dlerror();
      error = std::string("cannot load libEGL.so.1 (Debian package libegl1): ") + (e ? e : "unknown error");
      return;
    }
    std::string missing;
#define SHADEBOOK_EGL_LOAD(N)                                                          \
  a.N = reinterpret_cast<std::remove_reference_t<decltype(a.N)>>(::dlsym(lib, "egl" #N)); \
  if (!a.N) missing += " egl" #N;
    SHADEBOOK_EGL_FUNCTIONS(SHADEBOOK_EGL_LOAD)
#undef SHADEBOOK_EGL_LOAD
    if (!missing.empty()) error = "libEGL.so.1 lacks" + missing;
  });
  if (!error.empty()) throw ContextError("egl: " + error);
  return a;
}

}  // namespace shadebook::harness::egl
