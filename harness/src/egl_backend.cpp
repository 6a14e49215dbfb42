// harness/src/egl_backend.cpp: offscreen contexts through EGL without a window system.
//
// Display: EGL_MESA_platform_surfaceless for Mesa's drivers; EGL_EXT_platform_device when the
// surfaceless platform is missing, and always for the "vendor" driver (the first device that is
// not EGL_MESA_device_software). Contexts are configless (EGL_KHR_no_config_context) and current
// without a surface (EGL_KHR_surfaceless_context): the harness renders into its own framebuffers.
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdlib>
#include <cstring>
#include <string>

#include "egl_api.hpp"
#include "shadebook/harness/backend.hpp"

namespace shadebook::harness {
namespace {

// libEGL, opened on first use (egl_api.hpp); throws ContextError when it cannot be loaded.
const egl::Api& E() { return egl::api(); }

std::string egl_error_name(EGLint e) {
  switch (e) {
#define SB_E(x) \
  case x: return #x;
    SB_E(EGL_SUCCESS) SB_E(EGL_NOT_INITIALIZED) SB_E(EGL_BAD_ACCESS) SB_E(EGL_BAD_ALLOC)
    SB_E(EGL_BAD_ATTRIBUTE) SB_E(EGL_BAD_CONTEXT) SB_E(EGL_BAD_CONFIG) SB_E(EGL_BAD_CURRENT_SURFACE)
    SB_E(EGL_BAD_DISPLAY) SB_E(EGL_BAD_SURFACE) SB_E(EGL_BAD_MATCH) SB_E(EGL_BAD_PARAMETER)
    SB_E(EGL_BAD_NATIVE_PIXMAP) SB_E(EGL_BAD_NATIVE_WINDOW) SB_E(EGL_CONTEXT_LOST)
#undef SB_E
    default: return "EGL error " + std::to_string(e);
  }
}

bool has_word(const char* list, const char* word) {
  if (!list) return false;
  std::size_t n = std::strlen(word);
  for (const char* p = list; (p = std::strstr(p, word)) != nullptr; p += n)
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  return false;
}

void* egl_proc(const char* name) { return reinterpret_cast<void*>(E().GetProcAddress(name)); }

struct Devices {
  PFNEGLQUERYDEVICESEXTPROC query = nullptr;
  PFNEGLQUERYDEVICESTRINGEXTPROC string = nullptr;
  std::vector<EGLDeviceEXT> list;
};

Devices devices() {
  Devices d;
  const char* client = E().QueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!has_word(client, "EGL_EXT_device_enumeration") && !has_word(client, "EGL_EXT_device_base"))
    return d;
  d.query = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(egl_proc("eglQueryDevicesEXT"));
  d.string = reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(egl_proc("eglQueryDeviceStringEXT"));
  if (!d.query || !d.string) return d;
  EGLint n = 0;
  if (!d.query(0, nullptr, &n) || n <= 0) return d;
  d.list.resize(static_cast<std::size_t>(n));
  d.query(n, d.list.data(), &n);
  d.list.resize(static_cast<std::size_t>(n));
  return d;
}

bool is_software(const Devices& d, EGLDeviceEXT dev) {
  return has_word(d.string(dev, EGL_EXTENSIONS), "EGL_MESA_device_software");
}

std::string device_name(const Devices& d, EGLDeviceEXT dev, std::size_t index) {
  std::string s = "device " + std::to_string(index);
#ifdef EGL_DRM_DEVICE_FILE_EXT
  if (has_word(d.string(dev, EGL_EXTENSIONS), "EGL_EXT_device_drm"))
    if (const char* f = d.string(dev, EGL_DRM_DEVICE_FILE_EXT)) s += std::string(" (") + f + ")";
#endif
  if (is_software(d, dev)) s += " (software)";
  return s;
}

class EglContext : public Context {
 public:
  EglContext(EGLDisplay dpy, EGLContext ctx) : dpy_(dpy), ctx_(ctx) {}
  ~EglContext() override {
    E().MakeCurrent(dpy_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    E().DestroyContext(dpy_, ctx_);
  }
  void init(const ContextRequest& r, ContextInfo info) {
    request_ = r;
    gl_.load(egl_proc);
    info.renderer = reinterpret_cast<const char*>(gl_.GetString(GL_RENDERER));
    info.version = reinterpret_cast<const char*>(gl_.GetString(GL_VERSION));
    info.glsl = reinterpret_cast<const char*>(gl_.GetString(GL_SHADING_LANGUAGE_VERSION));
    const std::string gl_ext = context_extensions(gl_);
    info.extensions += (info.extensions.empty() || gl_ext.empty() ? "" : " ") + gl_ext;
    info_ = std::move(info);
    check_gl(gl_, "context creation");
  }

 private:
  EGLDisplay dpy_;
  EGLContext ctx_;
};

class EglBackend : public Backend {
 public:
  explicit EglBackend(std::string_view driver) : driver_(driver) {
    const char* client = E().QueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!client) throw ContextError("egl: no client extensions (EGL 1.5 or EGL_EXT_client_extensions needed)");
    auto get_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(egl_proc("eglGetPlatformDisplayEXT"));
    if (!get_display) throw ContextError("egl: no eglGetPlatformDisplayEXT");
    std::string why;
    // SHADEBOOK_EGL_PLATFORM=device skips the surfaceless platform: the device path (what a GPU
    // machine's vendor driver takes) is then exercised on Mesa's software device too.
    const char* forced = std::getenv("SHADEBOOK_EGL_PLATFORM");
    const bool device_only = forced && std::string(forced) == "device";
    if (device_only) {
      why += "surfaceless platform skipped (SHADEBOOK_EGL_PLATFORM=device); ";
    } else if (driver_ != "vendor" && has_word(client, "EGL_MESA_platform_surfaceless")) {
      dpy_ = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
      if (dpy_ != EGL_NO_DISPLAY && initialize()) {
        platform_ = "surfaceless";
      } else {
        why += "surfaceless platform: " + egl_error_name(E().GetError()) + "; ";
        dpy_ = EGL_NO_DISPLAY;
      }
    } else if (driver_ != "vendor") {
      why += "no EGL_MESA_platform_surfaceless; ";
    }
    if (dpy_ == EGL_NO_DISPLAY && has_word(client, "EGL_EXT_platform_device")) {
      Devices d = devices();
      for (std::size_t i = 0; i < d.list.size() && dpy_ == EGL_NO_DISPLAY; ++i) {
        if (is_software(d, d.list[i]) == (driver_ == "vendor")) continue;
        EGLDisplay dpy = get_display(EGL_PLATFORM_DEVICE_EXT, d.list[i], nullptr);
        dpy_ = dpy;
        if (dpy != EGL_NO_DISPLAY && initialize()) {
          platform_ = device_name(d, d.list[i], i);
        } else {
          why += device_name(d, d.list[i], i) + ": " + egl_error_name(E().GetError()) + "; ";
          dpy_ = EGL_NO_DISPLAY;
        }
      }
      if (dpy_ == EGL_NO_DISPLAY && driver_ == "vendor") why += "no hardware EGL device; ";
    } else if (dpy_ == EGL_NO_DISPLAY) {
      why += "no EGL_EXT_platform_device; ";
    }
    if (dpy_ == EGL_NO_DISPLAY)
      throw ContextError("egl: no display for driver " + driver_ + ": " + why.substr(0, why.size() - 2));
    const char* ext = E().QueryString(dpy_, EGL_EXTENSIONS);
    extensions_ = ext ? ext : "";
    if (!has_word(ext, "EGL_KHR_no_config_context") && !has_word(ext, "EGL_MESA_configless_context"))
      throw ContextError("egl (" + platform_ + "): no EGL_KHR_no_config_context");
    if (!has_word(ext, "EGL_KHR_surfaceless_context"))
      throw ContextError("egl (" + platform_ + "): no EGL_KHR_surfaceless_context");
  }
  ~EglBackend() override {
    if (dpy_ != EGL_NO_DISPLAY) E().Terminate(dpy_);
  }
  std::string_view name() const override { return "egl"; }
  std::string_view driver() const override { return driver_; }

  std::unique_ptr<Context> create(const ContextRequest& r) override {
    std::string where = "egl (" + platform_ + "): cannot create " + describe(r) + ": ";
    if (!E().BindAPI(r.api == Api::gles ? EGL_OPENGL_ES_API : EGL_OPENGL_API))
      throw ContextError(where + "eglBindAPI: " + egl_error_name(E().GetError()));
    std::vector<EGLint> attribs{EGL_CONTEXT_MAJOR_VERSION, r.major, EGL_CONTEXT_MINOR_VERSION, r.minor};
    if (r.api != Api::gles && (r.major > 3 || (r.major == 3 && r.minor >= 2))) {
      attribs.push_back(EGL_CONTEXT_OPENGL_PROFILE_MASK);
      attribs.push_back(r.api == Api::gl_core ? EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT
                                               : EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT);
    }
    attribs.push_back(EGL_NONE);
    EGLContext ctx = E().CreateContext(dpy_, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attribs.data());
    if (ctx == EGL_NO_CONTEXT) throw ContextError(where + egl_error_name(E().GetError()));
    auto c = std::make_unique<EglContext>(dpy_, ctx);
    if (!E().MakeCurrent(dpy_, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx))
      throw ContextError(where + "eglMakeCurrent: " + egl_error_name(E().GetError()));
    ContextInfo info;
    info.backend = "egl";
    info.platform = platform_;
    info.extensions = extensions_;
    try {
      c->init(r, std::move(info));
      verify_driver(*c, driver_);
    } catch (const GlError& e) {
      throw ContextError(where + e.what());
    }
    return c;
  }

 private:
  bool initialize() {
    EGLint major = 0, minor = 0;
    return E().Initialize(dpy_, &major, &minor) == EGL_TRUE;
  }
  std::string driver_;
  std::string platform_;
  std::string extensions_;
  EGLDisplay dpy_ = EGL_NO_DISPLAY;
};

}  // namespace

std::unique_ptr<Backend> open_egl(std::string_view driver) { return std::make_unique<EglBackend>(driver); }

bool has_vendor_device(std::string* name) {
  try {
    E();
  } catch (const ContextError&) {
    return false;  // no libEGL: no device either
  }
  const char* client = E().QueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!has_word(client, "EGL_EXT_platform_device")) return false;
  Devices d = devices();
  for (std::size_t i = 0; i < d.list.size(); ++i)
    if (!is_software(d, d.list[i])) {
      if (name) *name = device_name(d, d.list[i], i);
      return true;
    }
  return false;
}

}  // namespace shadebook::harness
