// harness/src/gl.cpp: loading the GL table and checking errors after every step.
#include "shadebook/harness/gl.hpp"

#include <algorithm>
#include <cstring>
#include <string>

namespace shadebook::harness {

void Gl::load(ProcLoader loader) {
#define SHADEBOOK_GL_LOAD(T, N)                                              \
  N = reinterpret_cast<PFNGL##T##PROC>(loader("gl" #N));                     \
  if (!N) throw GlError("the GL context offers no gl" #N);
  SHADEBOOK_GL_FUNCTIONS(SHADEBOOK_GL_LOAD)
#undef SHADEBOOK_GL_LOAD
  NamedStringARB = reinterpret_cast<PFNGLNAMEDSTRINGARBPROC>(loader("glNamedStringARB"));
  CompileShaderIncludeARB = reinterpret_cast<PFNGLCOMPILESHADERINCLUDEARBPROC>(loader("glCompileShaderIncludeARB"));
  if (!NamedStringARB || !CompileShaderIncludeARB) NamedStringARB = nullptr, CompileShaderIncludeARB = nullptr;
  DispatchCompute = reinterpret_cast<PFNGLDISPATCHCOMPUTEPROC>(loader("glDispatchCompute"));
  MemoryBarrier = reinterpret_cast<PFNGLMEMORYBARRIERPROC>(loader("glMemoryBarrier"));
  ShaderBinary = reinterpret_cast<PFNGLSHADERBINARYPROC>(loader("glShaderBinary"));
  SpecializeShaderARB = reinterpret_cast<PFNGLSPECIALIZESHADERARBPROC>(loader("glSpecializeShaderARB"));
}

std::string context_extensions(const Gl& gl) {
  GLint n = 0;
  gl.GetIntegerv(GL_NUM_EXTENSIONS, &n);
  std::string out;
  for (GLint i = 0; i < n; ++i)
    if (const auto* e = reinterpret_cast<const char*>(gl.GetStringi(GL_EXTENSIONS, static_cast<GLuint>(i)))) {
      if (!out.empty()) out += ' ';
      out += e;
    }
  return out;
}

bool has_extension(const std::string& extensions, std::string_view name) {
  std::size_t pos = 0;
  while ((pos = extensions.find(name, pos)) != std::string::npos) {
    const std::size_t end = pos + name.size();
    if ((pos == 0 || extensions[pos - 1] == ' ') && (end == extensions.size() || extensions[end] == ' ')) return true;
    pos = end;
  }
  return false;
}

GLuint spirv_shader(const Gl& gl, GLenum type, const std::vector<std::uint32_t>& words, const std::string& what) {
  if (!gl.ShaderBinary || !gl.SpecializeShaderARB) throw GlError(what + ": the context offers no GL_ARB_gl_spirv");
  GLuint s = gl.CreateShader(type);
  gl.ShaderBinary(1, &s, GL_SHADER_BINARY_FORMAT_SPIR_V_ARB, words.data(),
                  static_cast<GLsizei>(words.size() * sizeof(std::uint32_t)));
  gl.SpecializeShaderARB(s, "main", 0, nullptr, nullptr);
  GLint ok = 0;
  gl.GetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    std::string log = shader_log(gl, s);
    gl.DeleteShader(s);
    check_gl(gl, "glSpecializeShaderARB");
    throw CompileError(what + " (SPIR-V) does not specialize:\n" + log);
  }
  check_gl(gl, ("loading the SPIR-V of " + what).c_str());
  return s;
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

std::string shader_log(const Gl& gl, GLuint s) {
  GLint n = 0;
  gl.GetShaderiv(s, GL_INFO_LOG_LENGTH, &n);
  std::string log(static_cast<std::size_t>(std::max(n, 1)), '\0');
  gl.GetShaderInfoLog(s, n, nullptr, log.data());
  log.resize(std::strlen(log.c_str()));
  return log;
}

std::string program_log(const Gl& gl, GLuint p) {
  GLint n = 0;
  gl.GetProgramiv(p, GL_INFO_LOG_LENGTH, &n);
  std::string log(static_cast<std::size_t>(std::max(n, 1)), '\0');
  gl.GetProgramInfoLog(p, n, nullptr, log.data());
  log.resize(std::strlen(log.c_str()));
  return log;
}

GLuint compile_shader(const Gl& gl, GLenum type, const std::string& text, const pp::SourceMap* map,
                      const std::string& what, const char* include_search) {
  if (include_search && !gl.CompileShaderIncludeARB)
    throw GlError(what + ": the context offers no GL_ARB_shading_language_include");
  GLuint s = gl.CreateShader(type);
  const char* src = text.c_str();
  gl.ShaderSource(s, 1, &src, nullptr);
  if (include_search) gl.CompileShaderIncludeARB(s, 1, &include_search, nullptr);
  else gl.CompileShader(s);
  check_gl(gl, ("compiling " + what).c_str());
  GLint ok = 0;
  gl.GetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    std::string log = shader_log(gl, s);
    gl.DeleteShader(s);
    throw CompileError(what + " does not compile:\n" + (map ? map->map_log(log) : log));
  }
  return s;
}

GLuint link_program(const Gl& gl, std::initializer_list<GLuint> shaders,
                    std::initializer_list<std::pair<GLuint, const char*>> attribs, const std::string& what) {
  GLuint prog = gl.CreateProgram();
  for (GLuint s : shaders) gl.AttachShader(prog, s);
  for (const auto& [i, n] : attribs) gl.BindAttribLocation(prog, i, n);
  gl.LinkProgram(prog);
  for (GLuint s : shaders) gl.DeleteShader(s);
  GLint ok = 0;
  gl.GetProgramiv(prog, GL_LINK_STATUS, &ok);
  if (!ok) {
    std::string log = program_log(gl, prog);
    gl.DeleteProgram(prog);
    throw CompileError(what + " does not link:\n" + log);
  }
  return prog;
}

}  // namespace shadebook::harness
