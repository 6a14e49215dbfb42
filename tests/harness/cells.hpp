// tests/harness/cells.hpp: what the conformance suites (library_test, toy_test) share: one cell
// per function x backend x driver x claimed target x default stage that the configuration can run
// by design (every engine: egl and osmesa on llvmpipe and softpipe, vulkan on lavapipe, webgl on
// SwiftShader), its gtest name, and one run per configuration per process whose results every cell
// of it looks itself up in.
#pragma once

#include <algorithm>
#include <cctype>
#include <map>
#include <string>
#include <vector>

#include "shadebook/harness/runner.hpp"

namespace shadebook::harness::testing {

struct Cell {
  std::string key, name, file, backend, driver;
  pp::Target target;
  Stage stage;
  std::string model;  // an HLSL cell's shader model ("" for GLSL): its target is hlsl_target(model)
  std::string target_name() const { return model.empty() ? std::string(pp::target_name(target)) : hlsl_target(model); }
};

// With configurations in `hlsl_on` ("egl/llvmpipe"), their HLSL cells too: every shader model, the
// fragment and compute stages.
inline std::vector<Cell> cells_of(const Library& lib, const std::vector<std::string>& hlsl_on = {}) {
  std::vector<Cell> out;
  for (const Function* f : lib.functions())
    for (const auto& b : engine_backends())
      for (const std::string& d : default_drivers(b)) {
        for (auto t : f->contract.targets)
          for (Stage s : RunOptions{}.stages)  // the default: every stage
            if (unsupported_reason({b, d}, t, s).empty())
              out.push_back({f->sig.key(), f->sig.name, f->file, b, d, t, s, ""});
        if (std::find(hlsl_on.begin(), hlsl_on.end(), b + "/" + d) == hlsl_on.end()) continue;
        for (const auto& m : RunOptions{}.shader_models)
          for (Stage s : {Stage::frag, Stage::comp})
            out.push_back({f->sig.key(), f->sig.name, f->file, b, d, pp::Target::vk450, s, m});
      }
  return out;
}

// "sb_f_float__egl_llvmpipe_gl330_frag": a gtest name (letters, digits and '_').
inline std::string cell_name(const Cell& c) {
  std::string o;
  for (char ch : c.key) o += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
  std::string t = c.target_name();
  for (char& ch : t)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return o + "_" + c.backend + "_" + c.driver + "_" + t + "_" + std::string(stage_name(c.stage));
}

inline const Result* find_result(const std::vector<Result>& results, const Cell& c) {
  for (const auto& x : results)
    if (x.key == c.key && x.file == c.file && x.target == c.target_name() && x.stage == stage_name(c.stage))
      return &x;
  return nullptr;
}

// run_isolated for one configuration, once per process: `o` and `lib` must be the same on every call.
// The conformance suites' sample counts: the check's own on Mesa's GL; fewer on the engines whose
// kernels cost more per sample to run (lavapipe, a browser page), which keeps CI lean.
inline std::size_t suite_samples(const std::string& backend) {
  return backend == "vulkan" || backend == "webgl" ? 2048 : 16384;
}

// Whether a result's renderer is the driver its configuration names: "llvmpipe (LLVM ...)" for
// llvmpipe and for lavapipe (Mesa's Vulkan device has llvmpipe's name), "ANGLE (Google, Vulkan
// 1.3.0 (SwiftShader Device ..." for swiftshader.
inline bool renderer_is(const std::string& driver, const std::string& renderer) {
  if (driver == "lavapipe") return renderer.rfind("llvmpipe", 0) == 0;
  if (driver == "swiftshader") return renderer.find("SwiftShader") != std::string::npos;
  return renderer.rfind(driver, 0) == 0;
}

inline const std::vector<Result>& run_once(const Cell& c, const Library& lib, const RunOptions& o) {
  static std::map<std::string, std::vector<Result>> cache;
  auto& slot = cache[c.backend + "/" + c.driver];
  if (slot.empty()) slot = run_isolated({{c.backend, c.driver}}, lib, o);
  return slot;
}

}  // namespace shadebook::harness::testing
