// harness/src/osmesa_backend.cpp: Mesa's off-screen library. Desktop GL only (no GLES); the
// context is made current on a 1x1 client buffer and renders into the harness's framebuffers.
// glcorearb.h first (through backend.hpp): osmesa.h pulls in GL/gl.h, which would hide the
// core typedefs of GL 1.1 functions.
#include "shadebook/harness/backend.hpp"

#include "osmesa_api.hpp"  // after backend.hpp: osmesa.h pulls in GL/gl.h

#include <string>

namespace shadebook::harness {
namespace {

void* osmesa_proc(const char* name) { return reinterpret_cast<void*>(osmesa::api().GetProcAddress(name)); }

class OsmesaContext : public Context {
 public:
  explicit OsmesaContext(OSMesaContext ctx) : ctx_(ctx) {}
  ~OsmesaContext() override { osmesa::api().DestroyContext(ctx_); }
  void init(const ContextRequest& r) {
    request_ = r;
    if (!osmesa::api().MakeCurrent(ctx_, pixel_, GL_UNSIGNED_BYTE, 1, 1)) throw GlError("OSMesaMakeCurrent failed");
    gl_.load(osmesa_proc);
    info_.backend = "osmesa";
    info_.platform = "osmesa";
    info_.renderer = reinterpret_cast<const char*>(gl_.GetString(GL_RENDERER));
    info_.version = reinterpret_cast<const char*>(gl_.GetString(GL_VERSION));
    info_.glsl = reinterpret_cast<const char*>(gl_.GetString(GL_SHADING_LANGUAGE_VERSION));
    info_.extensions = context_extensions(gl_);
    check_gl(gl_, "context creation");
  }

 private:
  OSMesaContext ctx_;
  unsigned char pixel_[16] = {};
};

class OsmesaBackend : public Backend {
 public:
  explicit OsmesaBackend(std::string_view driver) : driver_(driver) {
    if (driver_ == "vendor") throw ContextError("osmesa: renders in software only (no vendor driver)");
  }
  std::string_view name() const override { return "osmesa"; }
  std::string_view driver() const override { return driver_; }
  std::unique_ptr<Context> create(const ContextRequest& r) override {
    std::string where = "osmesa: cannot create " + describe(r) + ": ";
    if (r.api == Api::gles) throw ContextError(where + "OSMesa makes desktop GL contexts only");
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0,
                           OSMESA_PROFILE, r.api == Api::gl_core ? OSMESA_CORE_PROFILE : OSMESA_COMPAT_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION, r.major, OSMESA_CONTEXT_MINOR_VERSION, r.minor, 0};
    OSMesaContext ctx = osmesa::api().CreateContextAttribs(attribs, nullptr);
    if (!ctx) throw ContextError(where + "OSMesaCreateContextAttribs returned null (version not offered by " + driver_ + ")");
    auto c = std::make_unique<OsmesaContext>(ctx);
    try {
      c->init(r);
      verify_driver(*c, driver_);
    } catch (const GlError& e) {
      throw ContextError(where + e.what());
    }
    return c;
  }

 private:
  std::string driver_;
};

}  // namespace

std::unique_ptr<Backend> open_osmesa(std::string_view driver) { return std::make_unique<OsmesaBackend>(driver); }

}  // namespace shadebook::harness
