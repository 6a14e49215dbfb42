// harness/src/render_gl.cpp: loading the renderer's extra GL entry points from the backend the
// context came from.
#include "shadebook/harness/render_gl.hpp"

#include "egl_api.hpp"

// glcorearb.h first (through render_gl.hpp): osmesa.h pulls in GL/gl.h.
#include "osmesa_api.hpp"

namespace shadebook::harness {

void RenderGl::load(const Context& c) {
  const bool osmesa = c.info().backend == "osmesa";
  auto proc = [osmesa](const char* name) -> void* {
    return osmesa ? reinterpret_cast<void*>(osmesa::api().GetProcAddress(name))
                  : reinterpret_cast<void*>(egl::api().GetProcAddress(name));
  };
#define SHADEBOOK_RENDER_GL_LOAD(R, N, A) N = reinterpret_cast<R(APIENTRYP) A>(proc("gl" #N));
  SHADEBOOK_RENDER_GL_FUNCTIONS(SHADEBOOK_RENDER_GL_LOAD)
#undef SHADEBOOK_RENDER_GL_LOAD
}

}  // namespace shadebook::harness
