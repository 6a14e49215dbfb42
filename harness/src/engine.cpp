// harness/src/engine.cpp: which engine a configuration opens, and what it cannot run by design.
#include "shadebook/harness/engine.hpp"

#include <algorithm>

#include "engines.hpp"
#include "shadebook/harness/backend.hpp"

namespace shadebook::harness {

const std::vector<std::string>& engine_backends() {
  static const std::vector<std::string> names{"egl", "osmesa"};
  return names;
}

std::vector<std::string> default_drivers(const std::string& backend) {
  if (backend == "egl" || backend == "osmesa") return {"llvmpipe", "softpipe"};
  return {};
}

std::unique_ptr<Engine> open_engine(const Config& c, const EngineOptions& o) {
  if (c.backend == "egl" || c.backend == "osmesa") return open_gl_engine(c, o);
  throw ContextError("unknown backend '" + c.backend + "' (egl, osmesa)");
}

std::string engine_absent(const std::string& backend) {
  const auto& all = engine_backends();
  if (std::find(all.begin(), all.end(), backend) == all.end()) return "unknown backend '" + backend + "'";
  return "";  // egl and osmesa: their workers say what they cannot make
}

std::string unsupported_reason(const Config& c, pp::Target t, Stage s) {
  if (std::string why = stage_unsupported(t, s); !why.empty()) return why;
  if (c.backend == "osmesa" && pp::target_is_es(t)) return "OSMesa makes desktop GL contexts only";
  if (c.driver == "softpipe" && (t == pp::Target::gl450 || t == pp::Target::vk450))
    return "softpipe offers OpenGL 3.3 at most";
  return "";
}

}  // namespace shadebook::harness
