// harness/src/engine.cpp: which engine a configuration opens, and what it cannot run by design.
#include "shadebook/harness/engine.hpp"

#include <algorithm>

#include "engines.hpp"
#include "shadebook/browser/browser.hpp"
#include "shadebook/harness/backend.hpp"

namespace shadebook::harness {

std::vector<Session::Outcome> Session::run_all(const std::vector<Job>& jobs, const StructTable& structs, const Starting& starting) {
  std::vector<Outcome> out(jobs.size());
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    if (starting) starting(*jobs[i].fn, 1);
    try {
      out[i].outputs = run(*jobs[i].fn, structs, *jobs[i].inputs.values, jobs[i].inputs.count);
    } catch (const std::exception& e) {
      out[i].error = e.what();
    }
  }
  return out;
}

const std::vector<std::string>& engine_backends() {
  static const std::vector<std::string> names{"egl", "osmesa", "vulkan", "webgl", "webgpu"};
  return names;
}

std::vector<std::string> engine_languages(const std::string& backend) {
  if (backend == "webgpu") return {"wgsl"};
  if (backend == "webgl") return {"glsl"};
  return {"glsl", "hlsl"};
}

std::vector<std::string> default_drivers(const std::string& backend) {
  if (backend == "egl" || backend == "osmesa") return {"llvmpipe", "softpipe"};
  if (backend == "vulkan") return {"lavapipe"};
  if (backend == "webgl" || backend == "webgpu") return {"swiftshader"};
  return {};
}

std::vector<float> Session::run(const Function& fn, const StructTable&, const Kernel& k, const std::vector<float>&,
                                std::size_t) {
  throw EngineError("this session runs no " + k.language + " kernels (" + fn.sig.display() + ")");
}

std::string language_unsupported(const std::string& backend, const std::string& language) {
  const auto runs = engine_languages(backend);
  if (std::find(runs.begin(), runs.end(), language) != runs.end()) return "";
  if (backend == "webgl") return "WebGL compiles GLSL ES only: a browser's WebGL takes no " + language + " (wgsl: the webgpu engine)";
  if (backend == "webgpu") return "WebGPU runs WGSL only: its cells are check --lang wgsl's";
  return "the " + backend + " engine runs no " + language + " kernels";
}

std::unique_ptr<Session> Engine::open(const std::string& language, Stage, std::string& why) {
  why = language_unsupported(config_.backend, language);
  if (why.empty()) why = "the " + config_.backend + " engine opens no " + language + " sessions";
  return nullptr;
}

std::unique_ptr<Engine> open_engine(const Config& c, const EngineOptions& o) {
  if (c.backend == "egl" || c.backend == "osmesa") return open_gl_engine(c, o);
  if (c.backend == "vulkan") return open_vulkan_engine(c, o);
  if (c.backend == "webgl") return open_webgl_engine(c, o);
  if (c.backend == "webgpu") return open_webgpu_engine(c, o);
  throw ContextError("unknown backend '" + c.backend + "' (egl, osmesa, vulkan, webgl, webgpu)");
}

std::string engine_absent(const std::string& backend) {
  const auto& all = engine_backends();
  if (std::find(all.begin(), all.end(), backend) == all.end()) return "unknown backend '" + backend + "'";
  if (backend == "vulkan") {
    try {
      open_engine({"vulkan", "lavapipe"}, EngineOptions{});
    } catch (const std::exception& e) {
      return e.what();
    }
  }
  if ((backend == "webgl" || backend == "webgpu") && browser::find_executable().empty())
    return "no chromium-headless-shell (Debian package chromium-headless-shell; or SHADEBOOK_CHROMIUM)";
  return "";  // egl and osmesa: their workers say what they cannot make
}

std::string unsupported_reason(const Config& c, pp::Target t, Stage s) {
  if (std::string why = stage_unsupported(t, s); !why.empty()) return why;
  if (c.backend == "vulkan" && t != pp::Target::vk450) return "Vulkan runs SPIR-V: the vk450 target only";
  if (c.backend == "webgl" && t != pp::Target::es100 && t != pp::Target::es300)
    return "WebGL runs GLSL ES: es100 (WebGL 1) and es300 (WebGL 2) only";
  if (c.backend == "webgl" && s == Stage::comp) return "WebGL has no compute stage";
  if (c.backend == "webgpu") return "WebGPU runs WGSL only: its cells are check --lang wgsl's";
  if (c.backend == "osmesa" && pp::target_is_es(t)) return "OSMesa makes desktop GL contexts only";
  if (c.driver == "softpipe" && (t == pp::Target::gl450 || t == pp::Target::vk450))
    return "softpipe offers OpenGL 3.3 at most";
  return "";
}

}  // namespace shadebook::harness
