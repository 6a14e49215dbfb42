// shadebook/harness/gl.hpp: the GL entry points the harness uses, loaded through the backend's
// GetProcAddress (eglGetProcAddress or OSMesaGetProcAddress), so one table serves every backend
// and no GL symbol is linked directly.
#pragma once

#include <GL/glcorearb.h>

#include <cstdint>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "shadebook/preprocess/preprocess.hpp"

namespace shadebook::harness {

// X(type-suffix, name): PFN<NAME>PROC is the pointer type from glcorearb.h.
#define SHADEBOOK_GL_FUNCTIONS(X)                                                              \
  X(GETERROR, GetError) X(GETSTRING, GetString) X(GETSTRINGI, GetStringi) X(GETINTEGERV, GetIntegerv)                    \
  X(CREATESHADER, CreateShader) X(SHADERSOURCE, ShaderSource) X(COMPILESHADER, CompileShader)  \
  X(GETSHADERIV, GetShaderiv) X(GETSHADERINFOLOG, GetShaderInfoLog)                           \
  X(CREATEPROGRAM, CreateProgram) X(ATTACHSHADER, AttachShader)                                \
  X(BINDATTRIBLOCATION, BindAttribLocation) X(LINKPROGRAM, LinkProgram)                        \
  X(GETPROGRAMIV, GetProgramiv) X(GETPROGRAMINFOLOG, GetProgramInfoLog)                        \
  X(USEPROGRAM, UseProgram) X(DELETESHADER, DeleteShader) X(DELETEPROGRAM, DeleteProgram)      \
  X(GETUNIFORMLOCATION, GetUniformLocation) X(UNIFORM1I, Uniform1i)                            \
  X(GENTEXTURES, GenTextures) X(BINDTEXTURE, BindTexture) X(TEXPARAMETERI, TexParameteri)      \
  X(TEXIMAGE2D, TexImage2D) X(TEXSUBIMAGE2D, TexSubImage2D) X(DELETETEXTURES, DeleteTextures) X(ACTIVETEXTURE, ActiveTexture)  \
  X(GENFRAMEBUFFERS, GenFramebuffers) X(BINDFRAMEBUFFER, BindFramebuffer)                      \
  X(FRAMEBUFFERTEXTURE2D, FramebufferTexture2D)                                                \
  X(CHECKFRAMEBUFFERSTATUS, CheckFramebufferStatus) X(DELETEFRAMEBUFFERS, DeleteFramebuffers)  \
  X(DRAWBUFFERS, DrawBuffers) X(READBUFFER, ReadBuffer) X(READPIXELS, ReadPixels)              \
  X(VIEWPORT, Viewport) X(GENBUFFERS, GenBuffers) X(BINDBUFFER, BindBuffer)                    \
  X(BUFFERDATA, BufferData) X(DELETEBUFFERS, DeleteBuffers)                                    \
  X(GENVERTEXARRAYS, GenVertexArrays) X(BINDVERTEXARRAY, BindVertexArray)                      \
  X(DELETEVERTEXARRAYS, DeleteVertexArrays)                                                    \
  X(ENABLEVERTEXATTRIBARRAY, EnableVertexAttribArray)                                          \
  X(VERTEXATTRIBPOINTER, VertexAttribPointer) X(DRAWARRAYS, DrawArrays) X(FINISH, Finish)      \
  X(PIXELSTOREI, PixelStorei) X(DISABLE, Disable) X(ENABLE, Enable)                            \
  X(TRANSFORMFEEDBACKVARYINGS, TransformFeedbackVaryings)                                      \
  X(BEGINTRANSFORMFEEDBACK, BeginTransformFeedback) X(ENDTRANSFORMFEEDBACK, EndTransformFeedback) \
  X(BINDBUFFERBASE, BindBufferBase) X(MAPBUFFERRANGE, MapBufferRange) X(UNMAPBUFFER, UnmapBuffer)

struct Gl {
#define SHADEBOOK_GL_MEMBER(T, N) PFNGL##T##PROC N = nullptr;
  SHADEBOOK_GL_FUNCTIONS(SHADEBOOK_GL_MEMBER)
#undef SHADEBOOK_GL_MEMBER

  // GL_ARB_shading_language_include, where the context offers it (null otherwise): the driver's
  // own #include, which the harness uses to cross-check the preprocessor.
  PFNGLNAMEDSTRINGARBPROC NamedStringARB = nullptr;
  PFNGLCOMPILESHADERINCLUDEARBPROC CompileShaderIncludeARB = nullptr;
  // Compute shaders (GL 4.3, GLES 3.1) and GL_ARB_gl_spirv, where offered (null otherwise).
  PFNGLDISPATCHCOMPUTEPROC DispatchCompute = nullptr;
  PFNGLMEMORYBARRIERPROC MemoryBarrier = nullptr;
  PFNGLSHADERBINARYPROC ShaderBinary = nullptr;
  PFNGLSPECIALIZESHADERARBPROC SpecializeShaderARB = nullptr;

  // Loads every entry point; throws GlError naming the first one missing (the optional ones
  // above are left null).
  using ProcLoader = void* (*)(const char* name);
  void load(ProcLoader loader);
};

// A failed GL step: which step, and the GL error or log.
class GlError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A shader or program that does not compile or link; what() holds the log, mapped to the user's
// files when a SourceMap was given.
class CompileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "GL_INVALID_OPERATION"
std::string gl_error_name(GLenum e);

// Throws GlError("<step>: GL_INVALID_ENUM") when glGetError reports anything; drains the queue.
void check_gl(const Gl& gl, const char* step);

// The info logs of a shader and a program.
std::string shader_log(const Gl& gl, GLuint shader);
std::string program_log(const Gl& gl, GLuint program);

// Compiles one shader. A failure throws CompileError("<what> does not compile:" + the log, mapped
// through `map` to the files the user wrote when given). With `include_search`, the driver
// resolves #include itself (glCompileShaderIncludeARB with that one search path).
GLuint compile_shader(const Gl& gl, GLenum type, const std::string& text, const pp::SourceMap* map,
                      const std::string& what = "shader", const char* include_search = nullptr);
// Creates a shader from a SPIR-V module (GL_ARB_gl_spirv: glShaderBinary, then
// glSpecializeShaderARB with entry point "main"); a failure throws CompileError with the log.
GLuint spirv_shader(const Gl& gl, GLenum type, const std::vector<std::uint32_t>& words, const std::string& what);

// The current context's GL extensions (glGetStringi), space-separated.
std::string context_extensions(const Gl& gl);

// Whether the context's extension string names `name` (a whole word).
bool has_extension(const std::string& extensions, std::string_view name);

// Links the shaders (binding the attribute locations first) and deletes them; a failure throws
// CompileError with the program's log.
GLuint link_program(const Gl& gl, std::initializer_list<GLuint> shaders,
                    std::initializer_list<std::pair<GLuint, const char*>> attribs = {},
                    const std::string& what = "program");

}  // namespace shadebook::harness
