// shadebook/harness/engine.hpp: the one seam between the harness and what runs its kernels.
//
// A configuration (backend / driver) opens an Engine; for each target and stage the engine opens a
// Session, which runs a function's generated kernel (generator.hpp: the same text for every
// engine that takes that target) over its inputs and returns the floats it computed. Everything
// above this seam (the runner, the oracle, the reports and the known deviations) is one piece of
// code for every backend:
//
//   egl, osmesa   OpenGL and OpenGL ES on Mesa (llvmpipe, softpipe) or a vendor driver: a
//                 Backend makes a Context, the Executor compiles, draws and reads back
//   vulkan        Mesa's lavapipe through the Vulkan API: vk450 kernels compiled by glslang for
//                 the Vulkan client, in the compute, fragment and vertex stages
//   webgl         Chromium's WebGL (ANGLE on SwiftShader) in a headless browser: es100 through
//                 WebGL 1 and es300 through WebGL 2, fragment and vertex stages
//   webgpu        Chromium's WebGPU (Dawn and Tint on SwiftShader's Vulkan) in the same headless
//                 browser: WGSL kernels only (check --lang wgsl), compute and fragment stages
//
// A language other than the library's GLSL is data passed through the same seam: the function's
// export in that language as a Kernel, in a Session opened for that language (open(language, s)).
//
//   auto engine = open_engine({"vulkan", "lavapipe"}, {glsl_root});
//   std::string why;
//   auto session = engine->open(pp::Target::vk450, Stage::comp, why);   // null: n/a, `why` says why
//   std::vector<float> out = session->run(fn, lib.structs, inputs, count);
//   auto wgsl = engine->open("wgsl", Stage::comp, why);                 // a language's session
//   out = wgsl->run(fn, lib.structs, Kernel{"wgsl", text, "sb_lerp3", ""}, inputs, count);
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "shadebook/harness/generator.hpp"
#include "shadebook/harness/kernel.hpp"

namespace shadebook::harness {

struct Config {
  std::string backend;  // "egl", "osmesa", "vulkan", "webgl", "webgpu"
  std::string driver;   // "llvmpipe", "softpipe", "vendor" (GL); "lavapipe" (Vulkan); "swiftshader" (WebGL, WebGPU)
  std::string name() const { return backend + "/" + driver; }
};

// Where an engine's time went (seconds, summed over every run() since the last reset).
struct Timings {
  double generate = 0;  // kernel text and the preprocessor
  double compile = 0;   // compile (glslang to SPIR-V included) and link, or pipeline creation
  double upload = 0;    // packing the inputs and handing them to the driver (or the page)
  double execute = 0;   // draws and dispatches, until they are done
  double first_draw = 0; // of execute, each program's first draw or dispatch (llvmpipe compiles there)
  double readback = 0;  // reading the results back and unpacking them
  std::size_t samples = 0;
  int programs = 0;
  double total() const { return generate + compile + upload + execute + readback; }
};

// What a Result records of where it ran.
struct SessionInfo {
  std::string platform;  // "surfaceless", "osmesa", "lavapipe (Vulkan 1.3.230)", "Chromium 150.0 (WebGL 2)"
  std::string renderer;  // GL_RENDERER, the Vulkan device name, or WebGL's unmasked renderer
  std::string version;   // GL_VERSION, the Vulkan API and driver version, or WebGL's VERSION
};

// A failure of the engine itself (not of a kernel): a device lost, a browser that crashed.
class EngineError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A function's kernel in a language of its own (check --lang hlsl, wgsl): its export in that
// language, which the language's kernel wrapper (kernel_language.hpp) reads the inputs for, calls
// and writes the outputs of, over the same inputs as the GLSL kernels.
struct Kernel {
  std::string language;  // "hlsl", "wgsl"
  std::string text;      // the function's export alone (tree-shaken, banner-less)
  std::string function;  // its name there
  std::string variant;   // HLSL's shader model ("5.0"); "" where a language has none
};

// Kernels of one target in one stage. Throws CompileError (gl.hpp) when a kernel does not compile,
// with the log mapped to the library's file and line, and EngineError or GlError when running fails.
class Session {
 public:
  virtual ~Session() = default;
  const SessionInfo& info() const { return info_; }
  // Compiles every pass of fn's kernel now (run() does so on first use).
  virtual void compile(const Function& fn, const StructTable& structs) = 0;
  // Runs fn over `count` samples of layout_of(fn).in_floats floats each; returns count *
  // out_floats floats, bit for bit what the kernel wrote.
  virtual std::vector<float> run(const Function& fn, const StructTable& structs, const std::vector<float>& inputs,
                                 std::size_t count) = 0;
  // A kernel in another language (a session Engine::open(language, stage) made): fn run as
  // `k`, in that language's kernel wrapper of this session's stage, over the same inputs as
  // run(). Other sessions throw EngineError.
  virtual std::vector<float> run(const Function& fn, const StructTable& structs, const Kernel& k,
                                 const std::vector<float>& inputs, std::size_t count);
  virtual const Timings& timings() const = 0;
  virtual void reset_timings() = 0;

  // Every function of a target and stage at once (the runner's cells), each with its own inputs:
  // the engine runs them in as few kernels as it can and gives each its own outputs, as run()
  // would, or the error run() would throw. The GL engine puts several functions in one kernel
  // (Executor::run_all: a cold check compiles one program for several functions, not one each);
  // this default runs them one by one. `starting` (may be empty) is called before each kernel
  // runs, with its first function and how many functions it holds.
  struct Samples {
    const std::vector<float>* values = nullptr;
    std::size_t count = 0;
  };
  struct Job {
    const Function* fn = nullptr;
    Samples inputs;
  };
  struct Outcome {
    std::vector<float> outputs;
    std::string error;  // non-empty: running it threw this
  };
  using Starting = std::function<void(const Function& first, std::size_t functions)>;
  virtual std::vector<Outcome> run_all(const std::vector<Job>& jobs, const StructTable& structs, const Starting& starting = {});

 protected:
  SessionInfo info_;
};

struct EngineOptions {
  std::string glsl_root;   // the library (or a copy of it)
  Grid grid{};
  int kernel_timeout_s = 120;  // one run() on a device or page: past this it is an error, not a hang
  // `shadebook check --export`: each function's export, which its kernel holds instead of the
  // #include of its file (null: the library's files). Every engine honours it.
  const KernelSources* sources = nullptr;
};

class Engine {
 public:
  virtual ~Engine() = default;
  const Config& config() const { return config_; }
  // What kernels of `t` in stage `s` run in (a context, a device's pipelines, a page's WebGL
  // context). Null, with `why` set, when what was made cannot run them (a context without compute
  // shaders or GL_ARB_gl_spirv): not applicable, not an error. Throws when it cannot be made.
  virtual std::unique_ptr<Session> open(pp::Target t, Stage s, std::string& why) = 0;
  // What kernels in `language` ("hlsl", "wgsl") run in, in stage `s`. Null, with `why` set, when
  // this engine or stage runs none (not applicable, not an error). By default none: an engine says
  // what it runs. Throws when what it needs cannot be made.
  virtual std::unique_ptr<Session> open(const std::string& language, Stage s, std::string& why);

 protected:
  Config config_;
};

// Opens the engine of a configuration; throws (ContextError, EngineError) with the reason when
// the backend cannot start (no EGL display, no Vulkan device, no browser). GL backends: call after
// GALLIUM_DRIVER is set (the runner's workers do).
std::unique_ptr<Engine> open_engine(const Config& c, const EngineOptions& o);

// Every backend open_engine knows, in the order the default check runs them.
const std::vector<std::string>& engine_backends();
// The languages a backend runs kernels in ("glsl", "hlsl"; "wgsl" for webgpu only): a default
// check opens a backend only when it runs one of the languages asked for.
std::vector<std::string> engine_languages(const std::string& backend);
// Why a backend runs no kernels in `language` ("" when it does).
std::string language_unsupported(const std::string& backend, const std::string& language);
// The drivers a backend runs by default ("llvmpipe", "softpipe" for egl and osmesa).
std::vector<std::string> default_drivers(const std::string& backend);

// Why a backend cannot run on this machine ("no chromium-headless-shell"), or "" when it can:
// the default check runs every backend present. Opens the engine to see (vulkan: an instance and
// its device), so call it in a child process when workers will fork from this one.
std::string engine_absent(const std::string& backend);

// Why the browser `product` (Browser.getVersion's: "HeadlessChrome/156.0.8078.159") cannot run the
// webgpu engine ("" when it can): what to install.
std::string webgpu_browser_unsupported(const std::string& product);

// Why configuration `c` cannot run target `t` in stage `s` by design ("softpipe offers OpenGL 3.3
// at most", "WebGL has no compute stage"), or "".
std::string unsupported_reason(const Config& c, pp::Target t, Stage s);

}  // namespace shadebook::harness
