// harness/src/backend.cpp: backend names, request descriptions, and the fallback order.
#include "shadebook/harness/backend.hpp"

#include <string>

namespace shadebook::harness {

std::unique_ptr<Backend> open_egl(std::string_view driver);     // egl_backend.cpp
std::unique_ptr<Backend> open_osmesa(std::string_view driver);  // osmesa_backend.cpp

std::string_view api_name(Api a) {
  switch (a) {
    case Api::gl_core: return "core";
    case Api::gl_compat: return "compatibility";
    case Api::gles: return "es";
  }
  return "?";
}

std::string describe(const ContextRequest& r) {
  std::string v = std::to_string(r.major) + "." + std::to_string(r.minor);
  if (r.api == Api::gles) return "OpenGL ES " + v;
  return "OpenGL " + v + " " + std::string(api_name(r.api));
}

const std::vector<std::string>& backend_names() {
  static const std::vector<std::string> names{"egl", "osmesa"};
  return names;
}

const std::vector<std::string>& driver_names() {
  static const std::vector<std::string> names{"llvmpipe", "softpipe", "vendor"};
  return names;
}

std::unique_ptr<Backend> open_backend(std::string_view backend, std::string_view driver) {
  if (backend == "egl") return open_egl(driver);
  if (backend == "osmesa") return open_osmesa(driver);
  throw ContextError("unknown backend '" + std::string(backend) + "' (egl, osmesa)");
}

void verify_driver(const Context& c, std::string_view driver) {
  if (driver == "vendor") return;
  if (c.info().renderer.rfind(driver, 0) != 0)
    throw GlError("asked for " + std::string(driver) + " but the renderer is '" + c.info().renderer +
                  "' (is GALLIUM_DRIVER set before the first context?)");
}

Opened open_first(const std::vector<std::string>& order, std::string_view driver,
                  const ContextRequest& request) {
  std::string reasons;
  for (const auto& name : order) {
    try {
      Opened o;
      o.backend = open_backend(name, driver);
      o.context = o.backend->create(request);
      return o;
    } catch (const std::exception& e) {
      reasons += "\n  ";
      reasons += e.what();
    }
  }
  throw ContextError("no backend could make " + describe(request) + " on " + std::string(driver) +
                     ":" + reasons);
}

}  // namespace shadebook::harness
