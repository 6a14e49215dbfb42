// harness/src/egl_api.hpp: EGL, loaded when first used (as OSMesa is, osmesa_api.hpp). Linking
// libEGL would load it and libGLdispatch into every run of the shadebook program, `shadebook
// include` and `validate` from a build system included, which never make a context.
#pragma once

#include <EGL/egl.h>

namespace shadebook::harness::egl {

// X(name): the EGL 1.4 entry points the backend calls directly; extensions (eglGetPlatformDisplayEXT,
// eglQueryDevicesEXT, ...) come through GetProcAddress.
#define SHADEBOOK_EGL_FUNCTIONS(X) \
  X(GetProcAddress) X(QueryString) X(GetError) X(Initialize) X(Terminate) X(BindAPI) X(CreateContext) \
  X(DestroyContext) X(MakeCurrent)

struct Api {
#define SHADEBOOK_EGL_MEMBER(N) decltype(&::egl##N) N = nullptr;
  SHADEBOOK_EGL_FUNCTIONS(SHADEBOOK_EGL_MEMBER)
#undef SHADEBOOK_EGL_MEMBER
};

// The loaded library's entry points; throws ContextError naming the library and dlerror() when
// it cannot be loaded.
const Api& api();

}  // namespace shadebook::harness::egl
