// shadebook/harness/render_gl.hpp: the GL entry points beyond the harness's table that the
// renderer and the fixed-function proof need: the compatibility profile's fixed-function lighting
// (glLight*, glMaterial*, glLightModel*, glColorMaterial, immediate mode, matrices), colour
// clamping, uniform blocks. Loaded through the same GetProcAddress the context's backend uses.
#pragma once

#include <GL/glcorearb.h>

#include "shadebook/harness/backend.hpp"

namespace shadebook::harness {

// Fixed-function tokens (GL 2.1 compatibility; glcorearb.h leaves them out).
namespace ff {
inline constexpr GLenum LIGHTING = 0x0B50, LIGHT0 = 0x4000, NORMALIZE = 0x0BA1, RESCALE_NORMAL = 0x803A;
inline constexpr GLenum AMBIENT = 0x1200, DIFFUSE = 0x1201, SPECULAR = 0x1202, POSITION = 0x1203;
inline constexpr GLenum SPOT_DIRECTION = 0x1204, SPOT_EXPONENT = 0x1205, SPOT_CUTOFF = 0x1206;
inline constexpr GLenum CONSTANT_ATTENUATION = 0x1207, LINEAR_ATTENUATION = 0x1208, QUADRATIC_ATTENUATION = 0x1209;
inline constexpr GLenum EMISSION = 0x1600, SHININESS = 0x1601, AMBIENT_AND_DIFFUSE = 0x1602;
inline constexpr GLenum LIGHT_MODEL_LOCAL_VIEWER = 0x0B51, LIGHT_MODEL_TWO_SIDE = 0x0B52, LIGHT_MODEL_AMBIENT = 0x0B53;
inline constexpr GLenum LIGHT_MODEL_COLOR_CONTROL = 0x81F8, SINGLE_COLOR = 0x81F9, SEPARATE_SPECULAR_COLOR = 0x81FA;
inline constexpr GLenum COLOR_MATERIAL = 0x0B57, FLAT = 0x1D00, SMOOTH = 0x1D01;
inline constexpr GLenum MODELVIEW = 0x1700, PROJECTION = 0x1701;
inline constexpr GLenum CLAMP_VERTEX_COLOR = 0x891A, CLAMP_FRAGMENT_COLOR = 0x891B;
}  // namespace ff

#define SHADEBOOK_RENDER_GL_FUNCTIONS(X)                                                       \
  X(void, Enable, (GLenum cap)) X(void, Lightfv, (GLenum light, GLenum pname, const GLfloat* p)) \
  X(void, Lightf, (GLenum light, GLenum pname, GLfloat p))                                   \
  X(void, Materialfv, (GLenum face, GLenum pname, const GLfloat* p))                         \
  X(void, Materialf, (GLenum face, GLenum pname, GLfloat p))                                 \
  X(void, LightModelfv, (GLenum pname, const GLfloat* p)) X(void, LightModeli, (GLenum pname, GLint p)) \
  X(void, ColorMaterial, (GLenum face, GLenum mode)) X(void, ShadeModel, (GLenum mode))      \
  X(void, MatrixMode, (GLenum mode)) X(void, LoadMatrixf, (const GLfloat* m))                \
  X(void, LoadIdentity, (void)) X(void, Begin, (GLenum mode)) X(void, End, (void))           \
  X(void, Vertex3fv, (const GLfloat* v)) X(void, Normal3fv, (const GLfloat* v))              \
  X(void, Color4fv, (const GLfloat* v)) X(void, ClampColor, (GLenum target, GLenum clamp))   \
  X(void, ClearColor, (GLfloat r, GLfloat g, GLfloat b, GLfloat a)) X(void, Clear, (GLbitfield mask)) \
  X(GLuint, GetUniformBlockIndex, (GLuint program, const GLchar* name))                     \
  X(void, UniformBlockBinding, (GLuint program, GLuint index, GLuint binding))              \
  X(void, BindBufferBase, (GLenum target, GLuint index, GLuint buffer))                     \
  X(void, BufferSubData, (GLenum target, GLintptr offset, GLsizeiptr size, const void* data)) \
  X(void, Uniform2f, (GLint loc, GLfloat x, GLfloat y)) X(void, Uniform1f, (GLint loc, GLfloat x)) \
  X(void, Uniform3f, (GLint loc, GLfloat x, GLfloat y, GLfloat z))                          \
  X(void, Uniform4f, (GLint loc, GLfloat x, GLfloat y, GLfloat z, GLfloat w))               \
  X(void, UniformMatrix4fv, (GLint loc, GLsizei n, GLboolean transpose, const GLfloat* m))  \
  X(void, Enablei, (GLenum cap, GLuint index))

// Loaded lazily: a core context offers no glLightfv, so `load` fills what it finds and
// `require` names the first missing one of the entries a caller needs.
struct RenderGl {
#define SHADEBOOK_RENDER_GL_MEMBER(R, N, A) R(APIENTRYP N) A = nullptr;
  SHADEBOOK_RENDER_GL_FUNCTIONS(SHADEBOOK_RENDER_GL_MEMBER)
#undef SHADEBOOK_RENDER_GL_MEMBER

  // Loads every entry point the context's backend (egl or osmesa) resolves.
  void load(const Context& c);
  // Throws GlError when `fn` was not found ("the GL context offers no glLightfv").
  template <typename F>
  F need(F fn, const char* name) const {
    if (!fn) throw GlError(std::string("the GL context offers no gl") + name);
    return fn;
  }
};

}  // namespace shadebook::harness
