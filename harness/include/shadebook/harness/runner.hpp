// shadebook/harness/runner.hpp: runs the conformance for configurations (backend x driver), each
// in its own worker process so that GALLIUM_DRIVER is read fresh by Mesa, and collects Results.
//
// A worker is fork()ed from a parent that has made no GL context; it sets GALLIUM_DRIVER, opens
// its backend, makes one context per target group (compatibility for gl110/gl120, core 3.3 for
// gl330, core 4.5 for gl450, GLES 3 for es100/es300), runs every selected function claiming the
// target, and sends its results back as JSON lines over a pipe. A worker that crashes becomes an
// error result naming the configuration and what it was doing, never a lost row.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "shadebook/harness/backend.hpp"
#include "shadebook/harness/engine.hpp"
#include "shadebook/harness/executor.hpp"
#include "shadebook/harness/generator.hpp"
#include "shadebook/harness/kernel.hpp"
#include "shadebook/harness/oracle.hpp"
#include "shadebook/harness/registry.hpp"

namespace shadebook::cache {
class Store;  // shadebook/cache/cache.hpp
}

namespace shadebook::harness {

// What a run is doing, for a progress display: `config` ("egl/llvmpipe", or "reference" while the
// parent makes inputs and references), `what` ("sb_lerp gl330 frag"), and how many of the
// configuration's function runs (one function on one target and stage) are done of `total`.
struct Progress {
  std::string config, what;
  std::size_t done = 0, total = 0;
};

struct RunOptions {
  std::string glsl_root;                 // the library (or a copy of it)
  std::vector<pp::Target> targets;       // empty: every target a function claims
  std::vector<Stage> stages{Stage::frag, Stage::vert, Stage::comp};  // each where the target and context have it
  // The languages the functions run in: "glsl" (the library's text, every target), and the rows of
  // kernel_language.hpp: "hlsl" (each function's shadebook export --lang hlsl in an HLSL kernel,
  // for each of `shader_models`, in the fragment and compute stages of the vk450 context), "wgsl"
  // (its export --lang wgsl in a WGSL kernel, on the webgpu engine, compute and fragment stages).
  std::vector<std::string> langs{"glsl"};
  std::vector<std::string> shader_models{"5.0", "6.0"};
  std::size_t samples = 16384;           // random samples per function, on top of specials and edges
  std::uint64_t seed = 0x5eedb00c;
  std::vector<std::string> filters;      // globs over names, keys or files; empty: all
  // A shard's share (check --shard K/N): only these of the functions the filters select, each as
  // "file|signature key"; empty: all of them.
  std::set<std::string> only_units;
  // The results cache (result_cache.hpp): a function whose cells in a configuration are stored is
  // not run there, and the cells that ran are stored. Null: no cache.
  cache::Store* cache = nullptr;
  // What the CPU references are, for the cache's key: "" for the references compiled into this
  // program (Registry::library(): the program's identity covers them). A run with a registry of
  // its own (`registry` below) uses the cache only when this names it (the digest of the library
  // its references were built into).
  std::string reference_identity;
  // `shadebook cache verify`: this many of the functions x configurations found in the cache (a
  // deterministic choice from `seed`) are run anyway and their cells compared with the stored ones;
  // every difference is a RunStats::cache_differences line (and a bug: the key misses an input).
  std::size_t cache_verify = 0;
  // Functions ("file|signature key") a worker leaves out: their cells came from the cache.
  std::set<std::string> skip_units;
  const Registry* registry = nullptr;    // null: Registry::library()
  // Each function's kernel takes its library code from its export (shadebook check --export).
  const KernelSources* sources = nullptr;
  Grid grid{};
  int jobs = 2;                          // worker processes at once
  int timeout_s = 900;                   // a worker still running after this is killed (an error row)
  int kernel_timeout_s = 120;            // one function's run on a Vulkan device or a browser page:
                                         // past this it is an error row (the browser is restarted)
  std::function<void(const Progress&)> progress;  // may be empty
};

// The context a target's kernels run in (the compute stage asks for GL 4.3 / GLES 3.1 at least).
ContextRequest request_for(pp::Target t, Stage s = Stage::frag);

bool matches(const std::vector<std::string>& filters, const Function& fn);
// Whether the run `o` runs `fn`: the filters select it, and it is in the shard's share.
bool selected(const RunOptions& o, const Function& fn);

// A function's inputs and expectations: the same for every configuration, so run_isolated
// computes them once, before it forks its workers. Keyed by file + "|" + signature key.
struct Prepared {
  Layout layout;
  Inputs inputs;
  Expected expected;
  std::string error;  // no reference, a type the harness cannot flatten
  // For each language of the run beside GLSL: the function's export, by column ("hlsl5.0", "wgsl").
  struct Export {
    std::string text;      // without banner
    std::string function;  // its name there
    std::string error;     // why there is none (export's diagnostics, or no writer)
  };
  std::map<std::string, Export> kernels;
  // The expectations under a language's own accuracy rules, where they differ from `expected`'s
  // for this function (rules_differ: WGSL's acos and asin), by language.
  std::map<std::string, Expected> expected_by_language;
  const Expected& expected_for(const std::string& language) const {
    auto it = expected_by_language.find(language);
    return it == expected_by_language.end() ? expected : it->second;
  }
};
// The target name of an HLSL cell ("hlsl5.0") and the shader model of one ("" for a GLSL target).
std::string hlsl_target(const std::string& model);
std::string hlsl_model_of(const std::string& target);
struct KernelLanguage;
// A language's variants in a run: HLSL's shader models, or one, "" (its columns: column(variant)).
std::vector<std::string> language_variants(const KernelLanguage& l, const RunOptions& o);
using PreparedSet = std::map<std::string, Prepared>;
Prepared prepare(const Function& fn, const Library& lib, const RunOptions& o);
PreparedSet prepare_all(const Library& lib, const RunOptions& o);  // the functions o.filters selects

// Where a run's time went, for `shadebook bench check`: the harness's own work (inputs and
// references, generation, upload, readback, comparison) against the driver's (contexts, compile,
// execute). Seconds; a worker's figures are summed over its targets and stages.
struct ConfigTimings {
  std::string config;    // "egl/llvmpipe"
  double wall = 0;       // the worker's run_config, start to end
  double context = 0;    // opening the backend, making contexts and executors
  double compare = 0;    // the oracle's comparison of the results
  double cpu = 0;        // the worker process's CPU seconds (user + system, its threads too)
  Timings executor;      // generate, compile, upload, execute, readback
};
struct RunStats {
  double prepare = 0;    // prepare_all, in the parent before any worker starts
  double cache = 0;      // making the keys and reading the results cache
  // Functions x configurations whose cells came from the results cache, and those that ran.
  std::size_t cached_functions = 0, run_functions = 0;
  std::size_t cached_cells = 0;  // the cells they held
  std::size_t verified = 0;      // of them, run again (RunOptions::cache_verify)
  std::vector<std::string> cache_differences;  // "file|key config: the stored cells differ (...)"
  double wall = 0;       // run_isolated, start to end (prepare included)
  std::vector<ConfigTimings> configs;  // in config order; a worker that sent none has zeros
};
nlohmann::json to_json(const RunStats& s);

// Runs one configuration in this process (the worker's body; also usable directly when the
// process has set GALLIUM_DRIVER itself and made no other context).
// `pre`: prepared inputs (prepare_all), or null to prepare each function here.
// `timings`, when given, receives where the time went.
std::vector<Result> run_config(const Config& c, const Library& lib, const RunOptions& o,
                               const PreparedSet* pre = nullptr, ConfigTimings* timings = nullptr);

// Runs each configuration in a worker process, `o.jobs` at a time; results in config order.
// `stats`, when given, receives where the time went (each worker's ConfigTimings).
std::vector<Result> run_isolated(const std::vector<Config>& configs, const Library& lib, const RunOptions& o,
                                 RunStats* stats = nullptr);

// The default configurations for a run in `langs`: every backend that runs one of them
// (engine_languages) and is present (engine_absent) with its default drivers (egl and osmesa x
// {llvmpipe, softpipe}, vulkan/lavapipe, webgl/swiftshader; webgpu/swiftshader with "wgsl", even
// without a browser: its rows then say why), plus egl/vendor where a hardware EGL device exists.
// `notes`, when given, receives what is not run and why.
std::vector<Config> default_configs(std::vector<std::string>* notes = nullptr,
                                    const std::vector<std::string>& langs = {"glsl"});

nlohmann::json to_json(const Result& r);
// A result read back from a report (report merge, docs --results): every field checked; a field of
// the wrong type or out of range throws a std::runtime_error (io::json_input::Invalid) naming it
// under `path` ("results[3].samples: expected a whole number ..., got the string \"x\"").
Result result_from_json(const nlohmann::json& j, const std::string& path = "result");

}  // namespace shadebook::harness
