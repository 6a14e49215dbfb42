// shadebook/harness/backend.hpp: the engine side of the harness (Amber's model): a Backend makes
// offscreen GL contexts; everything above it (kernels, executor, oracle) sees only a Context.
//
// Backends: "egl" (EGL_MESA_platform_surfaceless first, then EGL_EXT_platform_device; the
// "vendor" driver uses the first EGL device that is not Mesa's software one, so a machine with a
// GPU runs its own driver) and "osmesa" (Mesa's off-screen library; desktop GL only). Mesa's
// driver is chosen by GALLIUM_DRIVER, which Mesa reads when the screen is created: set it before
// the first context of a process (the runner does this in a fresh worker process per driver).
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "shadebook/harness/gl.hpp"

namespace shadebook::harness {

enum class Api { gl_core, gl_compat, gles };

std::string_view api_name(Api a);  // "core", "compatibility", "es"

struct ContextRequest {
  Api api = Api::gl_core;
  int major = 3;
  int minor = 3;
};

std::string describe(const ContextRequest& r);  // "OpenGL 4.5 core", "OpenGL ES 3.0"

struct ContextInfo {
  std::string backend;   // "egl"
  std::string platform;  // "surfaceless", "device 0 (/dev/dri/renderD128)", "osmesa"
  std::string renderer;  // GL_RENDERER
  std::string version;   // GL_VERSION
  std::string glsl;      // GL_SHADING_LANGUAGE_VERSION
  std::string extensions;  // space-separated: the EGL display's and the context's, for reports
};

// A current, offscreen GL context. At most one Context of a process is used at a time.
class Context {
 public:
  virtual ~Context() = default;
  const Gl& gl() const { return gl_; }
  const ContextInfo& info() const { return info_; }
  const ContextRequest& request() const { return request_; }

 protected:
  Gl gl_;
  ContextInfo info_;
  ContextRequest request_;
};

// A context that cannot be made: the message names the backend, platform, version and the EGL
// (or OSMesa) error, e.g. "egl (surfaceless): cannot create OpenGL 4.5 core: EGL_BAD_MATCH".
class ContextError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Backend {
 public:
  virtual ~Backend() = default;
  virtual std::string_view name() const = 0;
  // The driver this backend was opened for ("llvmpipe", "softpipe", "vendor").
  virtual std::string_view driver() const = 0;
  // Makes a context and makes it current; throws ContextError.
  virtual std::unique_ptr<Context> create(const ContextRequest& request) = 0;
};

// Throws GlError when a Mesa driver was asked for and the renderer is another one (GALLIUM_DRIVER
// set too late, or a Mesa without that driver): a result must never be filed under the wrong name.
void verify_driver(const Context& c, std::string_view driver);

// "egl" or "osmesa" for a driver; throws ContextError when the backend itself cannot start
// (no EGL display, no OSMesa). Call after GALLIUM_DRIVER is set.
std::unique_ptr<Backend> open_backend(std::string_view backend, std::string_view driver);

// The backends this build has, in the order they are tried.
const std::vector<std::string>& backend_names();
// The drivers: "llvmpipe", "softpipe" (Mesa's two, always tried) and "vendor" (a hardware EGL
// device, only where one exists).
const std::vector<std::string>& driver_names();

// Whether this machine has an EGL device that is not Mesa's software renderer (probes EGL
// without creating a context; safe to call in the parent process).
bool has_vendor_device(std::string* name = nullptr);

// Tries each backend of `order` in turn for `request`; the first context made wins. When none
// can be made, throws ContextError listing every backend's reason.
struct Opened {
  std::unique_ptr<Backend> backend;
  std::unique_ptr<Context> context;
};
Opened open_first(const std::vector<std::string>& order, std::string_view driver,
                  const ContextRequest& request);

}  // namespace shadebook::harness
