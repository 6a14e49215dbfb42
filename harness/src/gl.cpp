// harness/src/gl.cpp: loading the GL table and checking errors after every step.
#include "shadebook/harness/gl.hpp"

#include <string>

namespace shadebook::harness {

void Gl::load(ProcLoader loader) {
#define SHADEBOOK_GL_LOAD(T, N)                                              \
  N = reinterpret_cast<PFNGL##T##PROC>(loader("gl" #N));                     \
  if (!N) throw GlError("the GL context offers no gl" #N);
  SHADEBOOK_GL_FUNCTIONS(SHADEBOOK_GL_LOAD)
#undef SHADEBOOK_GL_LOAD
}

std::string gl_error_name(GLenum e) {
  switch (e) {
    case GL_NO_ERROR: return "GL_NO_ERROR";
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    case GL_STACK_UNDERFLOW: return "GL_STACK_UNDERFLOW";
    case GL_STACK_OVERFLOW: return "GL_STACK_OVERFLOW";
    default: return "GL error 0x" + std::to_string(e);
  }
}

void check_gl(const Gl& gl, const char* step) {
  std::string errors;
  for (int i = 0; i < 16; ++i) {  // a lost context can report errors forever: stop somewhere
    GLenum e = gl.GetError();
    if (e == GL_NO_ERROR) break;
    if (!errors.empty()) errors += ", ";
    errors += gl_error_name(e);
  }
  if (!errors.empty()) throw GlError(std::string(step) + ": " + errors);
}

}  // namespace shadebook::harness
