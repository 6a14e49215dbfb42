// tools/bench/src/check.cpp: `shadebook bench check`, the harness's speed per driver, and where a
// check's time goes.
//
// Each driver (EGL surfaceless llvmpipe and softpipe; OSMesa's for context creation and the
// pass-through kernel) is measured in its own forked process, since Mesa reads GALLIUM_DRIVER when
// the first context of a process is made, with Mesa's on-disk shader cache off (compile times are
// cold ones, as a fresh machine's check sees them). The kernels run through the harness's own
// Executor from a scratch copy of the library, beside two bench-only files (tools/bench/glsl/,
// installed as share/shadebook/bench/):
//   shadebook_bench/identity.glsl  a pass-through kernel: vec4 in, the same vec4 out
//   shadebook_bench/notes.glsl     the notes' lighting formulas transcribed literally, each with the
//                                  signature and input domain of the library function it mirrors
// Measured, medians of repeated runs:
//   context creation     backend->create(request_for(target)) for each distinct request
//   compile              Executor::compile() per kernel (generation apart), and the first draw
//                        after it (llvmpipe compiles its machine code there)
//   samples per second   Executor::run() over the pass-through kernel in each stage (upload,
//                        draw or dispatch, readback), at the check's grid and at a 1024x1024 one;
//                        every library function (fragment stage, gl330 or its first target) and
//                        its cost per sample relative to the pass-through kernel
//   lighting             each library lighting function against the notes' formula, interleaved
//                        runs, and Blinn-Phong against Phong
//   check                `shadebook check --format json` as a subprocess, twice: cold, with Mesa's
//                        shader cache in a new, empty folder (a fresh machine's first run, CI's
//                        every run), then warm, with the same folder as the cold run left it; the
//                        wall and CPU time of each, and how it splits between the harness's own work
//                        and the driver's (the report's "timings": RunStats from
//                        harness/src/runner.cpp, with each worker's CPU seconds and first draws)
//   languages            `shadebook check --lang glsl` against `--lang all` (HLSL and WGSL too):
//                        the first (cold) run of each, then the median of warm runs
#include <signal.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "shadebook/bench/bench.hpp"
#include "shadebook/bench/support.hpp"
#include "shadebook/io/atomic_file.hpp"
#include "shadebook/harness/backend.hpp"
#include "shadebook/harness/executor.hpp"
#include "shadebook/harness/kernel.hpp"
#include "shadebook/harness/oracle.hpp"
#include "shadebook/harness/runner.hpp"
#include "shadebook/io/atomic_file.hpp"
#include "shadebook/io/process.hpp"
#include "shadebook/preprocess/preprocess.hpp"

namespace shadebook::bench {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using Clock = std::chrono::steady_clock;
using harness::Stage;
using pp::Target;

// Per-kernel times in milliseconds (compile and link, or the first draw after it), summed up.
json kernel_times(const json& ms) {
  std::vector<double> v;
  double sum = 0;
  for (const auto& x : ms) v.push_back(x.get<double>()), sum += x.get<double>();
  return json{{"kernels", v.size()},
              {"median_ms", median(v)},
              {"max_ms", v.empty() ? 0.0 : *std::max_element(v.begin(), v.end())},
              {"total_s", sum / 1e3}};
}

// Targets of issue 6, on this project's 2-core machine.
constexpr double kPassthroughTarget = 10e6;   // samples per second through the pass-through kernel, llvmpipe frag
constexpr double kOverheadTarget = 0.25;      // the harness's share of a check's wall time
constexpr double kCheckTarget = 90;           // seconds for the full default check (issue 6: Mesa's GL)
constexpr double kCheckAllTarget = 180;       // ... with every backend, cold (issue 14: Vulkan and WebGL too)
constexpr double kColdCheckTarget = 45;       // the full default check, cold (issue 15)
constexpr double kWarmCheckTarget = 20;       // and warm


// Library lighting function -> its literal transcription (same signature, same domain).
const std::vector<std::pair<std::string, std::string>>& lighting_pairs() {
  static const std::vector<std::pair<std::string, std::string>> pairs{
      {"sb_attenuation(float,float,float,float)", "sb_benchNotesAttenuation"},
      {"sb_spotFactor(vec3,vec3,float)", "sb_benchNotesSpotFactor"},
      {"sb_lambert(vec3,vec3)", "sb_benchNotesLambert"},
      {"sb_lightVector(vec4,vec3)", "sb_benchNotesLightVector"},
      {"sb_lightDistance(vec4,vec3)", "sb_benchNotesLightDistance"},
      {"sb_viewVector(vec3)", "sb_benchNotesViewVector"},
      {"sb_reflectedLight(vec3,vec3)", "sb_benchNotesReflectedLight"},
      {"sb_phong(vec3,vec3,vec3,float)", "sb_benchNotesPhong"},
      {"sb_halfway(vec3,vec3)", "sb_benchNotesHalfway"},
      {"sb_blinnPhong(vec3,vec3,vec3,float)", "sb_benchNotesBlinnPhong"},
  };
  return pairs;
}

struct Settings {
  bool quick = false;
  int repeat = 5;                        // runs per figure (median)
  int lighting_repeat = 9;               // interleaved Blinn-Phong / Phong pairs (library / notes: 2 fewer)
  int contexts = 7;                      // creations per context request
  std::size_t passthrough = 1u << 20;    // samples per pass-through run (llvmpipe)
  std::size_t function = 1u << 18;       // per library function run
  std::size_t lighting = 1u << 20;       // per lighting run
  std::size_t softpipe_divisor = 16;     // softpipe runs the same kernels with fewer samples
};

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// --- one driver, in a forked child --------------------------------------------------------------

struct Kernel {
  const harness::Function* fn = nullptr;
  harness::Layout layout;
  harness::Inputs inputs;
};

// The harness's own inputs for fn (specials, edges, then random samples in its domain), exactly
// `samples` of them, so that a run is a whole number of draws.
Kernel kernel_for(const harness::Function& fn, const harness::Library& lib, std::size_t samples) {
  Kernel k;
  k.fn = &fn;
  k.layout = harness::layout_of(fn.sig, lib.structs);
  const std::size_t fixed = harness::make_inputs(fn, k.layout, 0, 0x5eedb00c).count;
  k.inputs = harness::make_inputs(fn, k.layout, samples > fixed ? samples - fixed : 0, 0x5eedb00c);
  return k;
}

// The pass-through kernel's inputs: exactly `samples` vec4s (a whole number of draws; the
// harness's own inputs add specials and edges on top of a random count), values in [-1, 1).
Kernel identity_kernel(const harness::Function& fn, const harness::Library& lib, std::size_t samples) {
  Kernel k;
  k.fn = &fn;
  k.layout = harness::layout_of(fn.sig, lib.structs);
  k.inputs.count = samples;
  k.inputs.values.resize(samples * 4);
  for (std::size_t i = 0; i < k.inputs.values.size(); ++i)
    k.inputs.values[i] = static_cast<float>(i % 2048) / 1024.f - 1.f;
  return k;
}

// CPU seconds of this process, every thread (llvmpipe's rasteriser threads included: they block,
// they do not spin, while they wait for work).
double cpu_now() {
  timespec ts{};
  ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

struct Run {
  double io = 0;       // upload + execute + readback: what Executor::run costs past compiling
  double execute = 0;  // the draw or dispatch alone
  double cpu = 0;      // CPU seconds of the whole Executor::run: what a shared machine's load does not inflate
};

Run run_once(harness::Executor& ex, const harness::Library& lib, const Kernel& k, Target t, Stage s) {
  ex.reset_timings();
  const double c0 = cpu_now();
  ex.run(*k.fn, lib.structs, t, s, k.inputs.values, k.inputs.count);
  const double cpu = cpu_now() - c0;
  const harness::Timings& tm = ex.timings();
  return {tm.upload + tm.execute + tm.readback, tm.execute, cpu};
}

// Compiles the kernel (timed), runs it once on one grid (the first draw), then `repeat` times.
json measure_kernel(harness::Executor& ex, const harness::Library& lib, const Kernel& k, Target t, Stage s, int repeat) {
  json j;
  ex.reset_timings();
  ex.compile(*k.fn, lib.structs, t, s);
  j["generate_ms"] = ex.timings().generate * 1e3;
  j["compile_ms"] = ex.timings().compile * 1e3;
  j["programs"] = ex.timings().programs;
  const std::size_t grid = static_cast<std::size_t>(ex.grid().width) * static_cast<std::size_t>(ex.grid().height);
  Kernel first = k;
  first.inputs.count = std::min(grid, k.inputs.count);
  first.inputs.values.resize(first.inputs.count * static_cast<std::size_t>(k.layout.in_floats));
  j["first_draw_ms"] = run_once(ex, lib, first, t, s).execute * 1e3;
  std::vector<double> io, exec, cpu;
  for (int r = 0; r < repeat; ++r) {
    Run run = run_once(ex, lib, k, t, s);
    io.push_back(run.io);
    exec.push_back(run.execute);
    cpu.push_back(run.cpu);
  }
  const double n = static_cast<double>(k.inputs.count);
  j["samples"] = k.inputs.count;
  j["runs"] = repeat;
  j["run_s"] = median(io);
  j["execute_s"] = median(exec);
  j["samples_per_s"] = n / median(io);
  j["execute_samples_per_s"] = n / median(exec);
  j["ns_per_sample"] = median(io) / n * 1e9;
  j["cpu_ns_per_sample"] = median(cpu) / n * 1e9;  // what load does not inflate: the relative costs
  return j;
}

// Interleaved runs of two kernels with the same inputs layout (so the same upload and readback):
// medians, and in how many runs a cost less CPU time than b.
json race(harness::Executor& ex, const harness::Library& lib, const Kernel& a, const Kernel& b, Target t, int repeat) {
  ex.compile(*a.fn, lib.structs, t, Stage::frag);
  ex.compile(*b.fn, lib.structs, t, Stage::frag);
  run_once(ex, lib, a, t, Stage::frag);  // first draws: machine code
  run_once(ex, lib, b, t, Stage::frag);
  std::vector<double> ea, eb, ca, cb;
  int a_wins = 0;
  for (int r = 0; r < repeat; ++r) {
    Run x = run_once(ex, lib, a, t, Stage::frag);
    Run y = run_once(ex, lib, b, t, Stage::frag);
    ea.push_back(x.execute);
    eb.push_back(y.execute);
    ca.push_back(x.cpu);
    cb.push_back(y.cpu);
    a_wins += x.cpu < y.cpu;
  }
  const double na = static_cast<double>(a.inputs.count), nb = static_cast<double>(b.inputs.count);
  return json{{"samples", a.inputs.count},
              {"runs", repeat},
              {"a_cpu_ns_per_sample", median(ca) / na * 1e9},
              {"b_cpu_ns_per_sample", median(cb) / nb * 1e9},
              {"a_execute_ns_per_sample", median(ea) / na * 1e9},
              {"b_execute_ns_per_sample", median(eb) / nb * 1e9},
              {"a_cheaper_runs", a_wins}};
}

const harness::Function* find_key(const harness::Library& lib, const std::string& key) {
  for (const harness::Function* f : lib.functions())
    if (f->sig.key() == key) return f;
  return nullptr;
}
const harness::Function* find_name(const harness::Library& lib, const std::string& name) {
  for (const harness::Function* f : lib.functions())
    if (f->sig.name == name) return f;
  return nullptr;
}

// The target a library function is timed on: gl330 where it claims it, else the first it claims
// that this configuration runs in the fragment stage.
std::optional<Target> bench_target(const harness::Function& fn, const harness::Config& c) {
  const auto& ts = fn.contract.targets;
  if (std::find(ts.begin(), ts.end(), Target::gl330) != ts.end()) return Target::gl330;
  for (Target t : ts)
    if (harness::unsupported_reason(c, t, Stage::frag).empty()) return t;
  return std::nullopt;
}

// One context at a time (backend.hpp): `with_context` makes it, runs `body`, and drops it.
template <class F>
void with_context(harness::Backend& backend, Target t, Stage s, json& errors, F&& body) {
  std::unique_ptr<harness::Context> ctx;
  try {
    ctx = backend.create(harness::request_for(t, s));
  } catch (const std::exception& e) {
    errors.push_back(std::string(pp::target_name(t)) + " " + std::string(harness::stage_name(s)) + ": " + e.what());
    return;
  }
  if (std::string why = harness::context_unsupported(ctx->info(), t, s); !why.empty()) {
    errors.push_back(why);
    return;
  }
  body(*ctx);
}

json measure_driver(const harness::Config& c, const std::string& root, const Settings& st) {
  json out{{"backend", c.backend}, {"driver", c.driver}};
  json errors = json::array();
  const std::size_t div = c.driver == "softpipe" ? st.softpipe_divisor : 1;
  const std::size_t grid = 128 * 128;
  auto scaled = [&](std::size_t n) { return std::max(grid, n / div); };
  harness::Library lib = harness::scan_library(root);
  auto t0 = Clock::now();
  std::unique_ptr<harness::Backend> backend = harness::open_backend(c.backend, c.driver);
  out["open_backend_ms"] = seconds_since(t0) * 1e3;

  // Context creation: the first (the driver's screen is made there), then each distinct request.
  std::vector<Target> targets;
  for (Target t : {Target::gl120, Target::gl330, Target::gl450, Target::es300})
    if (harness::unsupported_reason(c, t, Stage::frag).empty()) targets.push_back(t);
  json contexts = json::array();
  std::vector<double> all;
  bool first = true;
  for (Target t : targets) {
    std::vector<double> v;
    const harness::ContextRequest rq = harness::request_for(t, Stage::frag);
    const int n = st.contexts + (first ? 1 : 0);
    for (int i = 0; i < n; ++i) {
      try {
        t0 = Clock::now();
        auto ctx = backend->create(rq);
        const double s = seconds_since(t0);
        if (first) {
          out["renderer"] = ctx->info().renderer;
          out["first_context_ms"] = s * 1e3;
          first = false;
        } else {
          v.push_back(s);
        }
      } catch (const std::exception& e) {
        errors.push_back(e.what());
        break;
      }
    }
    if (v.empty()) continue;
    all.insert(all.end(), v.begin(), v.end());
    contexts.push_back(json{{"request", harness::describe(rq)}, {"target", pp::target_name(t)},
                            {"median_ms", median(v) * 1e3}, {"runs", v.size()}});
  }
  out["contexts"] = contexts;
  out["context_median_ms"] = median(all) * 1e3;

  const harness::Function* identity = find_name(lib, "sb_benchIdentity");
  if (!identity) throw std::runtime_error("the pass-through kernel did not parse");
  json passthrough = json::array();
  auto add_passthrough = [&](harness::Context& ctx, Target t, Stage s, harness::Grid g) {
    try {
      harness::Executor ex(ctx, root, g);
      const std::size_t per_draw = static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.height);
      const std::size_t n = (std::max(per_draw, scaled(st.passthrough)) + per_draw - 1) / per_draw * per_draw;
      Kernel k = identity_kernel(*identity, lib, n);
      json j = measure_kernel(ex, lib, k, t, s, st.repeat);
      j["stage"] = harness::stage_name(s);
      j["target"] = pp::target_name(t);
      j["grid"] = std::to_string(g.width) + "x" + std::to_string(g.height);
      if (s == Stage::frag && per_draw == grid) {
        // What a draw costs whole: one grid of samples, and one sample more (a second, nearly
        // empty draw, which the executor still rasterises and reads back in full).
        std::vector<double> one, more;
        Kernel a = identity_kernel(*identity, lib, per_draw), b = identity_kernel(*identity, lib, per_draw + 1);
        for (int r = 0; r < st.repeat; ++r) {
          one.push_back(run_once(ex, lib, a, t, s).io);
          more.push_back(run_once(ex, lib, b, t, s).io);
        }
        j["one_draw_ms"] = median(one) * 1e3;
        j["one_draw_and_one_sample_ms"] = median(more) * 1e3;
      }
      passthrough.push_back(j);
    } catch (const std::exception& e) {
      errors.push_back(std::string("pass-through ") + std::string(harness::stage_name(s)) + ": " + e.what());
    }
  };
  const bool osmesa = c.backend == "osmesa";  // context creation and the fragment pass-through only

  // Library functions, grouped by the target they are timed on (one context per group).
  std::map<Target, std::vector<const harness::Function*>> by_target;
  std::vector<std::string> skipped;
  for (const harness::Function* f : lib.functions()) {
    if (f->file.rfind("shadebook/", 0) != 0) continue;  // the bench's own files
    if (auto t = bench_target(*f, c)) by_target[*t].push_back(f);
    else skipped.push_back(f->sig.display());
  }
  json functions = json::array(), compile_ms = json::array(), first_draw_ms = json::array();
  double passthrough_ns = 0;
  auto add_functions = [&](harness::Executor& ex, Target t) {
    for (const harness::Function* f : by_target[t]) {
      json j{{"function", f->sig.display()}, {"key", f->sig.key()}, {"file", f->file}, {"target", pp::target_name(t)}};
      try {
        Kernel k = kernel_for(*f, lib, scaled(st.function));
        j.update(measure_kernel(ex, lib, k, t, Stage::frag, std::max(1, st.repeat - 2)));
        if (passthrough_ns > 0) j["relative_to_passthrough"] = j["cpu_ns_per_sample"].get<double>() / passthrough_ns;
        compile_ms.push_back(j["compile_ms"]);
        first_draw_ms.push_back(j["first_draw_ms"]);
      } catch (const std::exception& e) {
        j["error"] = e.what();
        errors.push_back(f->sig.display() + ": " + e.what());
      }
      functions.push_back(j);
    }
  };

  json lighting = json::array(), blinn = json::object();
  with_context(*backend, Target::gl330, Stage::frag, errors, [&](harness::Context& ctx) {
    add_passthrough(ctx, Target::gl330, Stage::frag, {});
    if (!passthrough.empty()) passthrough_ns = passthrough.back()["cpu_ns_per_sample"].get<double>();
    if (osmesa) return;
    add_passthrough(ctx, Target::gl330, Stage::frag, {1024, 1024});
    add_passthrough(ctx, Target::gl330, Stage::vert, {});
    harness::Executor ex(ctx, root);
    add_functions(ex, Target::gl330);

    // Each lighting function against the notes' formula, then Blinn-Phong against Phong: on the
    // large grid where the sample count fills it (fewer, larger draws: less common cost per sample).
    const std::size_t nl = scaled(st.lighting);
    harness::Executor big(ctx, root, nl >= 1024 * 1024 ? harness::Grid{1024, 1024} : harness::Grid{});
    const std::size_t per_draw = static_cast<std::size_t>(big.grid().width) * static_cast<std::size_t>(big.grid().height);
    auto kernel = [&](const harness::Function* f) { return kernel_for(*f, lib, (nl + per_draw - 1) / per_draw * per_draw); };
    for (const auto& [key, notes] : lighting_pairs()) {
      const harness::Function* a = find_key(lib, key);
      const harness::Function* b = find_name(lib, notes);
      if (!a || !b) {
        errors.push_back("lighting: " + key + " or " + notes + " not found");
        continue;
      }
      try {
        json r = race(big, lib, kernel(a), kernel(b), Target::gl330, std::max(3, st.lighting_repeat - 2));
        r["grid"] = std::to_string(big.grid().width) + "x" + std::to_string(big.grid().height);
        lighting.push_back(json{{"library", a->sig.display()},
                                {"notes", b->sig.display()},
                                {"samples", r["samples"]},
                                {"runs", r["runs"]},
                                {"grid", r["grid"]},
                                {"library_cpu_ns_per_sample", r["a_cpu_ns_per_sample"]},
                                {"notes_cpu_ns_per_sample", r["b_cpu_ns_per_sample"]},
                                {"ratio", r["a_cpu_ns_per_sample"].get<double>() / r["b_cpu_ns_per_sample"].get<double>()},
                                {"library_execute_ns_per_sample", r["a_execute_ns_per_sample"]},
                                {"notes_execute_ns_per_sample", r["b_execute_ns_per_sample"]},
                                {"library_cheaper_runs", r["a_cheaper_runs"]}});
      } catch (const std::exception& e) {
        errors.push_back("lighting " + key + ": " + e.what());
      }
    }
    auto versus = [&](const char* name, const harness::Function* bp, const harness::Function* ph) {
      if (!bp || !ph) return;
      try {
        json r = race(big, lib, kernel(bp), kernel(ph), Target::gl330, st.lighting_repeat);
        const double b_ns = r["a_cpu_ns_per_sample"], p_ns = r["b_cpu_ns_per_sample"];
        // A verdict only where the runs agree: the lower median and at least two runs in three.
        const int wins = r["a_cheaper_runs"], runs = r["runs"];
        const char* verdict = b_ns < p_ns && 3 * wins >= 2 * runs   ? "cheaper"
                              : b_ns > p_ns && 3 * wins <= runs ? "costlier"
                                                                 : "within noise";
        blinn[name] = json{{"blinn_phong", bp->sig.display()},
                           {"phong", ph->sig.display()},
                           {"samples", r["samples"]},
                           {"runs", r["runs"]},
                           {"grid", std::to_string(big.grid().width) + "x" + std::to_string(big.grid().height)},
                           {"blinn_phong_cpu_ns_per_sample", b_ns},
                           {"phong_cpu_ns_per_sample", p_ns},
                           {"blinn_phong_over_phong", b_ns / p_ns},
                           {"blinn_phong_execute_ns_per_sample", r["a_execute_ns_per_sample"]},
                           {"phong_execute_ns_per_sample", r["b_execute_ns_per_sample"]},
                           {"blinn_phong_cheaper_runs", r["a_cheaper_runs"]},
                           {"verdict", verdict},
                           {"blinn_phong_cheaper", std::string(verdict) == "cheaper"}};
      } catch (const std::exception& e) {
        errors.push_back(std::string("blinn-phong vs phong ") + name + ": " + e.what());
      }
    };
    versus("library", find_key(lib, "sb_blinnPhong(vec3,vec3,vec3,float)"), find_key(lib, "sb_phong(vec3,vec3,vec3,float)"));
    // H given (sb_halfway once per light: a directional light, a viewer at infinity), the form the
    // notes' "more computationally efficient" holds for (glsl/README.md, correction 13).
    versus("library_given_h", find_key(lib, "sb_blinnPhongHalfway(vec3,vec3,vec3,float)"),
           find_key(lib, "sb_phong(vec3,vec3,vec3,float)"));
    versus("notes", find_name(lib, "sb_benchNotesBlinnPhong"), find_name(lib, "sb_benchNotesPhong"));
    versus("notes_given_h", find_name(lib, "sb_benchNotesBlinnPhongGivenH"), find_name(lib, "sb_benchNotesPhong"));
  });
  if (!osmesa && harness::unsupported_reason(c, Target::gl450, Stage::comp).empty())
    with_context(*backend, Target::gl450, Stage::comp, errors,
                 [&](harness::Context& ctx) { add_passthrough(ctx, Target::gl450, Stage::comp, {}); });
  if (!osmesa) {
    for (const auto& group : by_target) {
      const Target t = group.first;
      if (t == Target::gl330 || group.second.empty()) continue;
      with_context(*backend, t, Stage::frag, errors, [&](harness::Context& ctx) {
        harness::Executor ex(ctx, root);
        add_functions(ex, t);
      });
    }
  }
  out["passthrough"] = passthrough;
  {
    // The check's own inputs (16384 random samples, then specials and edges): how many draws of
    // its 128x128 grid each function's fragment kernel takes.
    std::size_t lo = SIZE_MAX, hi = 0, over = 0, n = 0;
    for (const harness::Function* f : lib.functions()) {
      if (f->file.rfind("shadebook/", 0) != 0) continue;
      try {
        const std::size_t m = harness::make_inputs(*f, harness::layout_of(f->sig, lib.structs), 16384, 0x5eedb00c).count;
        lo = std::min(lo, m), hi = std::max(hi, m), over += m > grid, ++n;
      } catch (const std::exception&) {
      }
    }
    out["check_inputs"] = json{{"functions", n}, {"min_samples", n ? lo : 0}, {"max_samples", hi}, {"more_than_one_draw", over}};
  }
  if (!osmesa) {
    // Compile and link (Executor::compile), and the first draw after it: llvmpipe makes the
    // shader's machine code when it is first drawn with, so that is part of a kernel's cost too.
    out["compile"] = kernel_times(compile_ms);
    out["first_draw"] = kernel_times(first_draw_ms);
    out["functions"] = functions;
    out["lighting"] = lighting;
    out["blinn_phong_vs_phong"] = blinn;
    out["functions_not_timed"] = skipped;
  }
  out["errors"] = errors;
  return out;
}

// --- the engines beyond Mesa's GL (vulkan, webgl), in a forked child too ------------------------

// What a Session costs past compiling, for one run of k.
Run run_session(harness::Session& ss, const harness::Library& lib, const Kernel& k) {
  ss.reset_timings();
  const double c0 = cpu_now();
  ss.run(*k.fn, lib.structs, k.inputs.values, k.inputs.count);
  const double cpu = cpu_now() - c0;
  const harness::Timings& tm = ss.timings();
  return {tm.upload + tm.execute + tm.readback, tm.execute, cpu};
}

// The engine's start (Vulkan: the instance and the lavapipe device; WebGL: the browser, its page
// and the page's script), a session per target and stage (its pipelines' set-up, or the page's
// WebGL context), the pass-through kernel's compile, first draw and samples per second through
// Session::run in every stage, and every library function's compile and first draw (one grid) in
// the fragment stage of vk450 or es300. Compile is glslang for Vulkan with the pipeline, and
// ANGLE's for WebGL (SwiftShader makes its machine code at the first draw).
json measure_engine(const harness::Config& c, const std::string& root, const Settings& st) {
  json out{{"backend", c.backend}, {"driver", c.driver}, {"engine", true}};
  json errors = json::array();
  const harness::Library lib = harness::scan_library(root);
  harness::EngineOptions eo;
  eo.glsl_root = root;
  const std::size_t grid = static_cast<std::size_t>(eo.grid.width) * static_cast<std::size_t>(eo.grid.height);
  auto t0 = Clock::now();
  std::unique_ptr<harness::Engine> engine = harness::open_engine(c, eo);
  out["start_ms"] = seconds_since(t0) * 1e3;
  const harness::Function* identity = find_name(lib, "sb_benchIdentity");
  if (!identity) throw std::runtime_error("the pass-through kernel did not parse");
  const bool web = c.backend == "webgl";
  const std::vector<std::pair<Target, Stage>> ways =
      web ? std::vector<std::pair<Target, Stage>>{{Target::es100, Stage::frag}, {Target::es100, Stage::vert},
                                                  {Target::es300, Stage::frag}, {Target::es300, Stage::vert}}
          : std::vector<std::pair<Target, Stage>>{{Target::vk450, Stage::comp}, {Target::vk450, Stage::frag},
                                                  {Target::vk450, Stage::vert}};
  // A browser page moves its samples through a protocol: fewer per run than a Mesa driver.
  const std::size_t n = std::max(grid, (web ? st.passthrough / 4 : st.passthrough) / grid * grid);
  json sessions = json::array(), passthrough = json::array();
  for (auto [t, s] : ways) {
    const std::string where = std::string(pp::target_name(t)) + " " + std::string(harness::stage_name(s));
    try {
      std::string why;
      t0 = Clock::now();
      auto session = engine->open(t, s, why);
      const double open_s = seconds_since(t0);
      if (!session) {
        errors.push_back(where + ": " + why);
        continue;
      }
      out["renderer"] = session->info().renderer;
      out["version"] = session->info().version;
      sessions.push_back(json{{"target", pp::target_name(t)}, {"stage", harness::stage_name(s)}, {"open_ms", open_s * 1e3}});
      Kernel k = identity_kernel(*identity, lib, n);
      json j;
      session->reset_timings();
      session->compile(*k.fn, lib.structs);
      j["compile_ms"] = session->timings().compile * 1e3;
      Kernel first = identity_kernel(*identity, lib, grid);
      j["first_draw_ms"] = run_session(*session, lib, first).execute * 1e3;
      std::vector<double> io, exec;
      for (int r = 0; r < st.repeat; ++r) {
        Run run = run_session(*session, lib, k);
        io.push_back(run.io);
        exec.push_back(run.execute);
      }
      j["stage"] = harness::stage_name(s);
      j["target"] = pp::target_name(t);
      j["grid"] = std::to_string(eo.grid.width) + "x" + std::to_string(eo.grid.height);
      j["through"] = "Session::run";
      j["samples"] = n;
      j["runs"] = st.repeat;
      j["samples_per_s"] = static_cast<double>(n) / median(io);
      j["execute_samples_per_s"] = static_cast<double>(n) / median(exec);
      passthrough.push_back(j);
    } catch (const std::exception& e) {
      errors.push_back(where + ": " + e.what());
    }
  }
  out["sessions"] = sessions;
  out["passthrough"] = passthrough;

  // Every library function: compile, then its first draw of one grid of its own inputs.
  const Target ft = web ? Target::es300 : Target::vk450;
  json compile_ms = json::array(), first_draw_ms = json::array();
  try {
    std::string why;
    auto session = engine->open(ft, Stage::frag, why);
    if (!session) throw std::runtime_error(why);
    std::size_t timed = 0;
    for (const harness::Function* f : lib.functions()) {
      if (f->file.rfind("shadebook/", 0) != 0) continue;  // the bench's own files
      const auto& ts = f->contract.targets;
      if (std::find(ts.begin(), ts.end(), ft) == ts.end()) continue;
      if (st.quick && timed >= 16) break;  // --quick: the first sixteen
      ++timed;
      try {
        session->reset_timings();
        session->compile(*f, lib.structs);
        compile_ms.push_back(session->timings().compile * 1e3);
        first_draw_ms.push_back(run_session(*session, lib, kernel_for(*f, lib, grid)).execute * 1e3);
      } catch (const std::exception& e) {
        errors.push_back(f->sig.display() + ": " + e.what());
      }
    }
  } catch (const std::exception& e) {
    errors.push_back(std::string("library functions: ") + e.what());
  }
  out["compile"] = kernel_times(compile_ms);
  out["first_draw"] = kernel_times(first_draw_ms);
  out["compile_target"] = pp::target_name(ft);
  out["errors"] = errors;
  return out;
}

// Runs measure_driver in a child process (GALLIUM_DRIVER is read once per process) and returns
// what it sent back, or an object with "fatal".
json in_child(const harness::Config& c, const std::string& root, const Settings& st) {
  io::Child child = io::fork_child("the measuring process", [&](int fd) {
    ::alarm(600);  // a hung driver ends as a lost child, never a hung benchmark
    const bool engine = c.backend == "vulkan" || c.backend == "webgl";
    if (!engine) ::setenv("GALLIUM_DRIVER", c.driver.c_str(), 1);
    ::setenv("MESA_SHADER_CACHE_DISABLE", "true", 1);
    std::string text;
    try {
      text = (engine ? measure_engine(c, root, st) : measure_driver(c, root, st)).dump();
    } catch (const std::exception& e) {
      text = json{{"backend", c.backend}, {"driver", c.driver}, {"fatal", e.what()}}.dump();
    }
    io::write_all(fd, text);
    return 0;
  });
  if (!child.started()) return json{{"backend", c.backend}, {"driver", c.driver}, {"fatal", child.error()}};
  const std::string text = child.read_all();
  const io::Ended ended = child.wait();
  json j = json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) {
    std::string how = ended.exited ? "no result" : ended.how();
    return json{{"backend", c.backend}, {"driver", c.driver}, {"fatal", "the measuring process ended: " + how}};
  }
  return j;
}

// --- the check as a subprocess -----------------------------------------------------------------

// `cache`: the folder Mesa's shader cache is in for this run (MESA_SHADER_CACHE_DIR).
json measure_check(const std::string& scratch, bool quick, const std::string& cache) {
  const std::string report = scratch + "/check.json";
  // --no-cache: the check's own time is measured, not the results cache's (docs/cache.md).
  std::vector<std::string> argv{self_exe(), "check", "--no-cache", "--format", "json", "-o", report};
  if (quick) {  // a small check: the same machinery, one file's functions, few samples
    for (const char* a : {"--filter", "shadebook/lighting/lambert.glsl", "--samples", "1024"}) argv.push_back(a);
  }
  const char* had_dir = std::getenv("MESA_SHADER_CACHE_DIR");
  const char* had_off = std::getenv("MESA_SHADER_CACHE_DISABLE");
  const std::string saved_dir = had_dir ? had_dir : "", saved_off = had_off ? had_off : "";
  ::setenv("MESA_SHADER_CACHE_DIR", cache.c_str(), 1);
  ::unsetenv("MESA_SHADER_CACHE_DISABLE");
  Timed t = run(argv);
  if (had_dir) ::setenv("MESA_SHADER_CACHE_DIR", saved_dir.c_str(), 1);
  else ::unsetenv("MESA_SHADER_CACHE_DIR");
  if (had_off) ::setenv("MESA_SHADER_CACHE_DISABLE", saved_off.c_str(), 1);
  std::string shown = "shadebook";
  for (std::size_t i = 1; i < argv.size(); ++i) shown += " " + (argv[i] == report ? std::string("REPORT.json") : argv[i]);
  json out{{"command", shown}, {"full", !quick}, {"wall_s", t.wall_s}, {"cpu_s", t.cpu_s}, {"status", t.status},
           {"max_rss_mib", static_cast<double>(t.max_rss_kib) / 1024.0}};
  std::ifstream in(report);
  std::stringstream ss;
  ss << in.rdbuf();
  json r = json::parse(ss.str(), nullptr, false);
  if (r.is_discarded() || !r.contains("timings")) {
    out["error"] = "no JSON report with timings from shadebook check (exit " + std::to_string(t.status) + ")";
    return out;
  }
  out["summary"] = r["summary"];
  const json& tm = r["timings"];
  const double validate = tm.value("validate_s", 0.0), prepare = tm.value("prepare_s", 0.0), isolated = tm.value("wall_s", 0.0);
  // Summed over the workers: the harness's work (generation, upload, readback, comparison, and
  // what the worker does besides: results, JSON) against the driver's (contexts, compile, execute).
  double harness_w = 0, driver_w = 0, wall_w = 0;
  json phases = json::object();
  for (const char* k : {"context_s", "compile_s", "execute_s", "first_draw_s", "generate_s", "upload_s", "readback_s", "compare_s",
                        "wall_s", "cpu_s"})
    phases[k] = 0.0;
  for (const auto& c : tm["configs"]) {
    for (auto& [k, v] : phases.items()) v = v.get<double>() + c.value(k, 0.0);
    const double driver = c.value("context_s", 0.0) + c.value("compile_s", 0.0) + c.value("execute_s", 0.0);
    driver_w += driver;
    harness_w += c.value("wall_s", 0.0) - driver;
    wall_w += c.value("wall_s", 0.0);
  }
  // The workers run side by side: their shares of the parallel part's wall time, in proportion.
  const double parallel = std::max(0.0, isolated - prepare);
  const double harness_share = wall_w > 0 ? parallel * harness_w / wall_w : 0;
  const double driver_share = wall_w > 0 ? parallel * driver_w / wall_w : 0;
  const double outside = std::max(0.0, t.wall_s - validate - isolated);  // start-up, scanning, the report
  const double harness_total = prepare + harness_share + outside;
  out["validate_s"] = validate;
  out["prepare_s"] = prepare;
  out["run_isolated_s"] = isolated;
  out["outside_run_s"] = outside;
  out["workers"] = tm["configs"];
  out["worker_sums_s"] = phases;
  out["harness_s"] = harness_total;
  out["driver_s"] = driver_share;
  out["harness_fraction"] = t.wall_s > 0 ? harness_total / t.wall_s : 0;
  out["driver_fraction"] = t.wall_s > 0 ? driver_share / t.wall_s : 0;
  out["validate_fraction"] = t.wall_s > 0 ? validate / t.wall_s : 0;
  return out;
}

// --- the check with HLSL beside GLSL --------------------------------------------------------------

// `check --lang glsl` against `check --lang all` (every function's HLSL export too, and its WGSL
// export on the webgpu engine, a browser of its own beside the others), each
// with a Mesa shader cache of its own that starts empty: its first run is the cold one (every kernel
// compiled by the driver, as on a fresh machine), the next `warm_runs` (interleaved, glsl then all)
// find the driver's code in that cache; medians of those. glslang (the SPIR-V of vk450 and of the
// HLSL kernels) runs in every run: no cache holds its work. Target: --lang all under 1.5x.
json measure_languages(const std::string& scratch, bool quick, int warm_runs) {
  const std::vector<std::string> langs{"glsl", "all"};
  auto check = [&](const std::string& lang) {
    const std::string report = scratch + "/lang-" + lang + ".json", cache = scratch + "/mesa-cache-" + lang;
    std::vector<std::string> argv{self_exe(), "check", "--no-cache", "--lang", lang, "--format", "json", "-o", report};
    if (quick)
      for (const char* a : {"--filter", "shadebook/lighting/lambert.glsl", "--samples", "1024"}) argv.push_back(a);
    ::unsetenv("MESA_SHADER_CACHE_DISABLE");
    ::setenv("MESA_SHADER_CACHE_DIR", cache.c_str(), 1);
    const Timed t = run(argv);
    ::unsetenv("MESA_SHADER_CACHE_DIR");
    return t;
  };
  json out = json::object();
  std::map<std::string, std::vector<double>> wall, cpu;
  std::map<std::string, int> failures;
  for (const auto& lang : langs) {
    const Timed t = check(lang);
    out["cold"][lang] = json{{"wall_s", t.wall_s}, {"cpu_s", t.cpu_s}, {"status", t.status}};
    // What the run covered: its report's cells.
    std::ifstream in(scratch + "/lang-" + lang + ".json");
    std::stringstream ss;
    ss << in.rdbuf();
    json r = json::parse(ss.str(), nullptr, false);
    if (!r.is_discarded() && r.contains("summary")) out["cells"][lang] = r["summary"]["cells"];
  }
  for (int k = 0; k < warm_runs; ++k)
    for (const auto& lang : langs) {
      const Timed t = check(lang);
      wall[lang].push_back(t.wall_s);
      cpu[lang].push_back(t.cpu_s);
      if (t.status != 0) ++failures[lang];
    }
  for (const auto& lang : langs)
    out["warm"][lang] = json{{"wall_s", median(wall[lang])}, {"cpu_s", median(cpu[lang])}, {"runs", warm_runs},
                             {"failures", failures[lang]}};
  for (const char* mode : {"cold", "warm"}) {
    json& m = out[mode];
    auto ratio = [&](const char* k) {
      const double g = m["glsl"][k].get<double>(), a = m["all"][k].get<double>();
      return g > 0 ? a / g : 0.0;
    };
    m["ratio_wall"] = ratio("wall_s");
    m["ratio_cpu"] = ratio("cpu_s");
  }
  std::string shown = "shadebook check --lang glsl|all --format json";
  if (quick) shown += " --filter shadebook/lighting/lambert.glsl --samples 1024";
  out["command"] = shown;
  return out;
}

// --- output ------------------------------------------------------------------------------------

std::string fmt(double v, int d = 1) { return fixed(v, d); }
std::string rate(double v) { return fmt(v / 1e6, 2) + " M/s"; }
double num(const json& j, const char* k) { return j.contains(k) && j[k].is_number() ? j[k].get<double>() : 0.0; }

const json* find_driver(const json& drivers, const std::string& backend, const std::string& driver) {
  for (const auto& d : drivers)
    if (d.value("backend", "") == backend && d.value("driver", "") == driver) return &d;
  return nullptr;
}
const json* find_passthrough(const json& d, const std::string& stage, const std::string& grid = "128x128") {
  if (!d.contains("passthrough")) return nullptr;
  for (const auto& p : d["passthrough"])
    if (p.value("stage", "") == stage && p.value("grid", "") == grid) return &p;
  return nullptr;
}

json verdicts(const json& drivers, const json& cold, const json& check) {
  json t = json::array();
  if (const json* d = find_driver(drivers, "egl", "llvmpipe"))
    if (const json* p = find_passthrough(*d, "frag")) {
      const double v = num(*p, "samples_per_s");
      t.push_back(json{{"name", "pass-through, llvmpipe, frag (check's 128x128 grid)"}, {"value", v}, {"unit", "samples/s"},
                       {"target", ">= 10 M/s"}, {"met", v >= kPassthroughTarget}});
    }
  for (const auto& d : drivers)
    for (auto [form, what] : {std::pair{"library", "H per sample"}, std::pair{"library_given_h", "H given"}})
      if (d.contains("blinn_phong_vs_phong") && d["blinn_phong_vs_phong"].contains(form)) {
        const json& b = d["blinn_phong_vs_phong"][form];
        t.push_back(json{{"name", std::string("Blinn-Phong (") + what + ") cheaper than Phong, " + d.value("driver", "")},
                         {"value", num(b, "blinn_phong_over_phong")}, {"unit", "cost ratio"}, {"target", "< 1"},
                         {"met", b.value("blinn_phong_cheaper", false)}});
      }
  if (check.contains("languages"))
    for (const char* mode : {"cold", "warm"}) {
      const double r = num(check["languages"][mode], "ratio_wall");
      t.push_back(json{{"name", std::string("check --lang all against --lang glsl, ") + mode + " (wall)"}, {"value", r},
                       {"unit", "x"}, {"target", "< 1.5x"}, {"met", r > 0 && r < 1.5}});
    }
  if (!check.contains("error")) {
    t.push_back(json{{"name", "harness overhead, share of the check's wall time"}, {"value", num(check, "harness_fraction")},
                     {"unit", "fraction"}, {"target", "< 25%"}, {"met", num(check, "harness_fraction") < kOverheadTarget}});
  }
  if (!cold.contains("error") && cold.value("full", false)) {
    // Issue 6's target was set for Mesa's GL alone: its workers' share of the cold run.
    double gl = 0, all = 0;
    for (const auto& w : cold.value("workers", json::array())) {
      const std::string cfg = w.value("config", "");
      all += w.value("wall_s", 0.0);
      if (cfg.rfind("egl/", 0) == 0 || cfg.rfind("osmesa/", 0) == 0) gl += w.value("wall_s", 0.0);
    }
    const double gl_share = all > 0 ? num(cold, "wall_s") * gl / all : num(cold, "wall_s");
    t.push_back(json{{"name", "full default check, Mesa's GL workers' share"}, {"value", gl_share}, {"unit", "s"},
                     {"target", "< 90 s"}, {"met", gl_share < kCheckTarget && cold.value("status", -1) == 0}});
    t.push_back(json{{"name", "full default check, every backend, cold"}, {"value", num(cold, "wall_s")}, {"unit", "s"},
                     {"target", "< 180 s"}, {"met", num(cold, "wall_s") < kCheckAllTarget && cold.value("status", -1) == 0}});
  }
  auto full = [&](const json& run, const char* name, double target) {
    if (run.contains("error") || !run.value("full", false)) return;
    t.push_back(json{{"name", name}, {"value", num(run, "wall_s")}, {"unit", "s"},
                     {"target", "< " + fixed(target, 0) + " s"},
                     {"met", num(run, "wall_s") < target && run.value("status", -1) == 0}});
  };
  full(cold, "full default check, cold (an empty shader cache)", kColdCheckTarget);
  full(check, "full default check, warm (the cold run's cache)", kWarmCheckTarget);
  return t;
}

void check_text(std::ostringstream& o, const json& c) {
  const json& w = c["worker_sums_s"];
  o << fmt(num(c, "wall_s")) << " s wall, " << fmt(num(c, "cpu_s")) << " s CPU (exit " << c["status"] << ")\n"
    << "  validator " << fmt(num(c, "validate_s"), 2) << " s, inputs and references " << fmt(num(c, "prepare_s"), 2)
    << " s, workers side by side " << fmt(num(c, "run_isolated_s") - num(c, "prepare_s"), 2) << " s, start-up and report "
    << fmt(num(c, "outside_run_s"), 2) << " s\n"
    << "  worker seconds, summed: contexts " << fmt(num(w, "context_s"), 2) << ", compile " << fmt(num(w, "compile_s"), 2)
    << ", execute " << fmt(num(w, "execute_s"), 2) << " (of which first draws " << fmt(num(w, "first_draw_s"), 2)
    << ") (driver); generate " << fmt(num(w, "generate_s"), 2) << ", upload "
    << fmt(num(w, "upload_s"), 2) << ", readback " << fmt(num(w, "readback_s"), 2) << ", compare " << fmt(num(w, "compare_s"), 2)
    << " (harness), of " << fmt(num(w, "wall_s"), 2) << "\n"
    << "  wall time: harness " << fmt(num(c, "harness_s"), 1) << " s (" << fmt(num(c, "harness_fraction") * 100) << "%), driver "
    << fmt(num(c, "driver_s"), 1) << " s (" << fmt(num(c, "driver_fraction") * 100) << "%), validator "
    << fmt(num(c, "validate_s"), 1) << " s (" << fmt(num(c, "validate_fraction") * 100) << "%)\n";
  for (const auto& wk : c["workers"]) {
    char line[320];
    std::snprintf(line, sizeof line,
                  "  %-16s %5.1f s wall, %5.1f s CPU: %4d programs, compile %5.2f s, execute %6.2f s (first draws %6.2f s)\n",
                  wk.value("config", "?").c_str(), num(wk, "wall_s"), num(wk, "cpu_s"), wk.value("programs", 0), num(wk, "compile_s"),
                  num(wk, "execute_s"), num(wk, "first_draw_s"));
    o << line;
  }
}

std::string text_report(const json& j) {
  std::ostringstream o;
  o << "shadebook bench check: " << j["cores"] << " cores, load average " << j["load_average_1min"].dump() << " at start, "
    << j["load_average_1min_end"].dump() << " at the end" << (j["quick"].get<bool>() ? " (--quick: reduced sample counts)" : "")
    << "\nMesa's shader cache off in the measuring processes; medians of repeated runs; the full check cold (an empty\n"
       "shader cache) then warm (the cache the cold run left)\n\n";
  o << "targets\n";
  for (const auto& t : j["targets"]) {
    const std::string unit = t["unit"];
    const double v = t["value"];
    std::string shown = unit == "samples/s" ? rate(v) : unit == "fraction" ? fmt(v * 100, 1) + "%" : unit == "s" ? fmt(v, 1) + " s" : fmt(v, 3);
    char line[256];
    std::snprintf(line, sizeof line, "  %-56s %12s  target %-9s %s\n", t["name"].get<std::string>().c_str(), shown.c_str(),
                  t["target"].get<std::string>().c_str(), t["met"].get<bool>() ? "met" : "NOT MET");
    o << line;
  }
  for (const auto& d : j["drivers"]) {
    o << "\n" << d["backend"].get<std::string>() << "/" << d["driver"].get<std::string>();
    if (d.contains("fatal")) {
      o << ": " << d["fatal"].get<std::string>() << "\n";
      continue;
    }
    o << " (" << d.value("renderer", "?") << ")\n";
    if (d.value("engine", false)) {
      o << "  start (" << (d["backend"] == "webgl" ? "browser, page and script" : "instance and device") << "): "
        << fmt(num(d, "start_ms")) << " ms; sessions (" << (d["backend"] == "webgl" ? "a WebGL context" : "pipelines' set-up")
        << "):";
      for (const auto& x : d["sessions"])
        o << "  " << x["target"].get<std::string>() << " " << x["stage"].get<std::string>() << " " << fmt(num(x, "open_ms")) << " ms";
      o << "\n";
    } else {
      o << "  context creation: first " << fmt(num(d, "first_context_ms")) << " ms, then median " << fmt(num(d, "context_median_ms"))
        << " ms:";
      for (const auto& c : d["contexts"]) o << "  " << c["request"].get<std::string>() << " " << fmt(num(c, "median_ms")) << " ms";
      o << "\n";
    }
    o << "  pass-through kernel (vec4 in, vec4 out):\n";
    for (const auto& p : d["passthrough"]) {
      char line[256];
      std::snprintf(line, sizeof line,
                    "    %-4s %-5s grid %-9s %8zu samples  %9s through %s, %9s in the draw; compile %.1f ms, first draw %.1f ms\n",
                    p["stage"].get<std::string>().c_str(), p["target"].get<std::string>().c_str(), p["grid"].get<std::string>().c_str(),
                    p["samples"].get<std::size_t>(), rate(num(p, "samples_per_s")).c_str(), p.value("through", "Executor::run").c_str(),
                    rate(num(p, "execute_samples_per_s")).c_str(), num(p, "compile_ms"), num(p, "first_draw_ms"));
      o << line;
      if (p.contains("one_draw_ms"))
        o << "      one draw of the grid " << fmt(num(p, "one_draw_ms"), 2) << " ms, with one sample more (two draws) "
          << fmt(num(p, "one_draw_and_one_sample_ms"), 2) << " ms\n";
    }
    if (d.contains("check_inputs")) {
      const json& c = d["check_inputs"];
      o << "  the check's inputs: " << c["min_samples"] << " to " << c["max_samples"] << " samples per function (16384 random, then "
        << "specials and edges): " << c["more_than_one_draw"] << " of " << c["functions"] << " functions take two 128x128 draws\n";
    }
    if (d.contains("compile")) {
      const json& c = d["compile"];
      const json& f = d["first_draw"];
      o << "  compile (" << (d.value("engine", false) ? "Session::compile, " + d.value("compile_target", std::string()) + " "
                                                       : std::string("Executor::compile, "))
        << "fragment kernels): " << c["kernels"] << " kernels, median " << fmt(num(c, "median_ms"))
        << " ms, max " << fmt(num(c, "max_ms")) << " ms, total " << fmt(num(c, "total_s"), 2) << " s; first draw (one grid) median "
        << fmt(num(f, "median_ms")) << " ms, total " << fmt(num(f, "total_s"), 2) << " s\n";
    }
    if (d.contains("functions")) {
      o << "  library functions, fragment stage (samples/s through Executor::run; CPU time per sample / pass-through's):\n";
      for (const auto& f : d["functions"]) {
        char line[384];
        if (f.contains("error"))
          std::snprintf(line, sizeof line, "    %-64s error: %s\n", f["function"].get<std::string>().c_str(),
                        f["error"].get<std::string>().substr(0, 80).c_str());
        else
          std::snprintf(line, sizeof line, "    %-64s %-5s %9s  %5.2fx  compile %6.1f ms\n", f["function"].get<std::string>().c_str(),
                        f["target"].get<std::string>().c_str(), rate(num(f, "samples_per_s")).c_str(),
                        num(f, "relative_to_passthrough"), num(f, "compile_ms"));
        o << line;
      }
    }
    if (d.contains("lighting")) {
      o << "  lighting, library vs the notes' formula (CPU ns per sample of Executor::run, interleaved runs):\n";
      for (const auto& l : d["lighting"]) {
        char line[384];
        std::snprintf(line, sizeof line, "    %-60s %7.2f vs %7.2f ns  %5.2fx  (library cheaper in %d of %d runs)\n",
                      l["library"].get<std::string>().c_str(), num(l, "library_cpu_ns_per_sample"), num(l, "notes_cpu_ns_per_sample"),
                      num(l, "ratio"), l["library_cheaper_runs"].get<int>(), l["runs"].get<int>());
        o << line;
      }
    }
    if (d.contains("blinn_phong_vs_phong")) {
      o << "  Blinn-Phong vs Phong (CPU ns per sample of Executor::run, interleaved runs):\n";
      for (const auto& [name, b] : d["blinn_phong_vs_phong"].items()) {
        char line[256];
        std::snprintf(line, sizeof line, "    %-14s Blinn-Phong %6.2f ns, Phong %6.2f ns: %5.3fx, %s (cheaper in %d of %d runs)\n",
                      name.c_str(), num(b, "blinn_phong_cpu_ns_per_sample"), num(b, "phong_cpu_ns_per_sample"),
                      num(b, "blinn_phong_over_phong"), b["verdict"].get<std::string>().c_str(),
                      b["blinn_phong_cheaper_runs"].get<int>(), b["runs"].get<int>());
        o << line;
      }
    }
    for (const auto& e : d["errors"]) o << "  error: " << e.get<std::string>() << "\n";
  }
  for (const char* which : {"check_cold", "check"}) {
    const json& c = j[which];
    o << "\n" << c["command"].get<std::string>() << ", " << c.value("cache", "") << ": ";
    if (c.contains("error")) {
      o << c["error"].get<std::string>() << "\n";
      continue;
    }
    check_text(o, c);
  }
  const json& c = j["check"];
  if (c.contains("languages")) {
    const json& l = c["languages"];
    o << "\ncheck with HLSL and WGSL (" << l.value("command", "") << "; each language a Mesa shader cache of its own, empty at first)\n";
    if (l.contains("cells"))
      o << "  cells: --lang glsl " << l["cells"].value("glsl", 0) << ", --lang all " << l["cells"].value("all", 0) << "\n";
    for (const char* mode : {"cold", "warm"}) {
      const json& m = l[mode];
      const bool cold = std::string(mode) == "cold";
      o << "  " << (cold ? "cold (the first run)" : "warm (median of " + std::to_string(m["glsl"].value("runs", 0)) + " runs)")
        << ": --lang glsl " << fmt(num(m["glsl"], "wall_s")) << " s, --lang all " << fmt(num(m["all"], "wall_s"))
        << " s wall (CPU " << fmt(num(m["glsl"], "cpu_s")) << " s, " << fmt(num(m["all"], "cpu_s")) << " s): "
        << fmt(num(m, "ratio_wall"), 2) << "x wall, " << fmt(num(m, "ratio_cpu"), 2) << "x CPU; target < 1.5x\n";
    }
  }
  return o.str();
}

// The 1-minute load average as a number (null when unknown).
json load() {
  json v = json::parse(load_average(), nullptr, false);
  return v.is_number() ? v : json(nullptr);
}

// The cost table `shadebook check --shard K/N` deals its shares by (tools/cli/check_shard.cpp):
// per EGL driver, each library function's measured compile and first draw, and its time per
// sample through Executor::run (upload, execute, readback), as "file|signature key"; per engine
// (Vulkan, WebGL), which is timed by kernel, not by function here, a default for every function:
// its median compile and first draw, and the pass-through kernel's time per sample.
json cost_table(const json& drivers, const json& load_start, const json& load_end, bool quick) {
  json by_driver = json::object(), defaults = json::object();
  for (const auto& d : drivers) {
    if (d.value("engine", false) && d.contains("compile") && d.contains("first_draw")) {
      std::vector<double> per_sample;
      for (const auto& p : d.value("passthrough", json::array()))
        if (p.value("samples_per_s", 0.0) > 0) per_sample.push_back(1.0 / p["samples_per_s"].get<double>());
      defaults[d.value("driver", "?")] =
          json{{"compile_s", (num(d["compile"], "median_ms") + num(d["first_draw"], "median_ms")) / 1e3},
               {"sample_s", median(per_sample)}};
      continue;
    }
    if (d.value("backend", "") != "egl" || !d.contains("functions")) continue;
    json fns = json::object();
    for (const auto& f : d["functions"]) {
      if (f.contains("error") || !f.contains("compile_ms") || !f.contains("ns_per_sample")) continue;
      fns[f["file"].get<std::string>() + "|" + f["key"].get<std::string>()] =
          json{{"compile_s", (f["compile_ms"].get<double>() + f.value("first_draw_ms", 0.0)) / 1e3},
               {"sample_s", f["ns_per_sample"].get<double>() / 1e9}};
    }
    by_driver[d.value("driver", "?")] = fns;
  }
  return json{{"tool", "shadebook bench check"},
              {"format", "shadebook check costs"},
              {"version", 1},
              {"command", std::string("shadebook bench check") + (quick ? " --quick" : "") + " --costs-out FILE"},
              {"cores", std::thread::hardware_concurrency()},
              {"load_average_1min", load_start},
              {"load_average_1min_end", load_end},
              {"drivers", by_driver},
              {"defaults", defaults}};
}

}  // namespace

int run_check(const CheckOptions& o) {
  const bool json_out = o.format == "json";
  Settings st;
  st.quick = o.quick;
  const std::string& output = o.output;
  if (st.quick) {
    st.repeat = 3;
    st.lighting_repeat = 3;
    st.contexts = 3;
    st.passthrough = 1u << 16;
    st.function = 1u << 14;
    st.lighting = 1u << 15;
    st.softpipe_divisor = 4;
  }
  const std::string lib = pp::library_glsl_dir();
  if (lib.empty() || !fs::is_directory(lib + "/shadebook")) {
    std::fprintf(stderr, "shadebook bench check: error: the library (glsl/shadebook) is not found\n");
    return 1;
  }
  const std::string scratch = scratch_dir("check");
  if (scratch.empty()) return 1;
  const std::string root = scratch + "/glsl";
  std::error_code ec;
  fs::create_directories(root + "/shadebook_bench", ec);
  fs::copy(lib + "/shadebook", root + "/shadebook", fs::copy_options::recursive, ec);
  if (ec) {
    std::fprintf(stderr, "shadebook bench check: error: copying the library: %s\n", ec.message().c_str());
    return 1;
  }
  // The bench's own kernels, beside the library: tools/bench/glsl/ in the source tree, installed
  // as share/shadebook/bench/.
  std::string kernels;
  for (const char* rel : {"/../tools/bench/glsl", "/../bench"})
    if (fs::is_regular_file(lib + rel + "/shadebook_bench/identity.glsl")) {
      kernels = lib + rel + "/shadebook_bench";
      break;
    }
  if (kernels.empty()) {
    std::fprintf(stderr, "shadebook bench check: error: the bench kernels (shadebook_bench/*.glsl) are not beside the library %s\n",
                 lib.c_str());
    return 1;
  }
  fs::copy(kernels, root + "/shadebook_bench", fs::copy_options::recursive | fs::copy_options::overwrite_existing, ec);
  if (ec) {
    std::fprintf(stderr, "shadebook bench check: error: copying the bench kernels: %s\n", ec.message().c_str());
    return 1;
  }
  if (auto errs = harness::scan_library(root).errors(); !errs.empty()) {
    for (const auto& e : errs) std::fprintf(stderr, "%s\n", e.c_str());
    std::fprintf(stderr, "shadebook bench check: error: the bench kernels do not parse\n");
    return 1;
  }

  json j{{"benchmark", "check"}, {"cores", std::thread::hardware_concurrency()}, {"quick", st.quick}};
  j["load_average_1min"] = load();
  json drivers = json::array();
  for (const harness::Config& c : std::vector<harness::Config>{{"egl", "llvmpipe"}, {"egl", "softpipe"},
                                                               {"osmesa", "llvmpipe"}, {"osmesa", "softpipe"},
                                                               {"vulkan", "lavapipe"}, {"webgl", "swiftshader"}}) {
    std::fprintf(stderr, "shadebook bench check: %s\n", c.name().c_str());
    const auto t0 = Clock::now();
    drivers.push_back(in_child(c, root, st));
    drivers.back()["seconds"] = seconds_since(t0);
  }
  j["drivers"] = drivers;
  if (!o.costs_out.empty()) {
    if (std::string err = io::atomic_write(o.costs_out, cost_table(drivers, j["load_average_1min"], load(), st.quick).dump(1) + "\n");
        !err.empty()) {
      std::fprintf(stderr, "shadebook bench check: error: %s\n", err.c_str());
      return 1;
    }
    std::fprintf(stderr, "shadebook bench check: the cost table for check --shard is in %s\n", o.costs_out.c_str());
  }
  // The check cold, then warm: Mesa's shader cache in a folder of the scratch one, empty at first.
  const std::string cache = scratch + "/mesa-shader-cache";
  fs::create_directories(cache, ec);
  std::fprintf(stderr, "shadebook bench check: shadebook check%s, cold (an empty shader cache)\n", st.quick ? " (one file)" : "");
  j["check_cold"] = measure_check(scratch, st.quick, cache);
  j["check_cold"]["cache"] = "cold (an empty shader cache)";
  std::fprintf(stderr, "shadebook bench check: shadebook check%s, warm\n", st.quick ? " (one file)" : "");
  j["check"] = measure_check(scratch, st.quick, cache);
  j["check"]["cache"] = "warm (the cache the cold run left)";
  std::fprintf(stderr, "shadebook bench check: shadebook check --lang glsl and --lang all, cold and warm\n");
  j["check"]["languages"] = measure_languages(scratch, st.quick, st.quick ? 1 : 3);
  j["load_average_1min_end"] = load();
  j["targets"] = verdicts(drivers, j["check_cold"], j["check"]);
  fs::remove_all(scratch, ec);

  const std::string text = json_out ? j.dump(2) + "\n" : text_report(j);
  if (std::string err = io::write_output(output.empty() ? "-" : output, text, "shadebook bench check"); !err.empty()) {
    std::fprintf(stderr, "shadebook bench check: error: %s\n", err.c_str());
    return 1;
  }
  bool fatal = false;
  for (const auto& d : drivers) fatal |= d.contains("fatal");
  return fatal || j["check"].contains("error") || j["check_cold"].contains("error") ? 1 : 0;
}

}  // namespace shadebook::bench
