// shadebook bench validate: `shadebook validate` against glslangValidator on the same inputs.
//
// Inputs: the library (glsl/shadebook/) and the synthetic include tree of the spine issue (650
// files, 1-12 includes each, nesting up to 8, ~2 KB per file, guards everywhere, fixed seed), every
// file for all seven targets. Measured, in one run:
//   shadebook      `shadebook validate --targets all` over the folder: one process, every file x target
//                  (and, for comparison, the same with --full-closures: no reuse of included bodies)
//   per-invocation glslangValidator once per file and target, on the translation unit shadebook
//                  checks (flattened, with #version and precision; library files with an empty main);
//                  vk450 with -V (SPIR-V, as shadebook generates and validates it). When the full run
//                  would take over ~2 minutes a regular sample is timed and scaled; the output says so.
//   batch          glslangValidator -t given every GL-target unit in one invocation; vk450 is left
//                  out of this one because glslangValidator -V links all its inputs into one module
//                  (so shadebook is timed on the six GL targets for this ratio).
//   start-up       apart, beside the floors (/bin/true, a minimal C++ program: bench_support.hpp):
//                  shadebook validate --help (the program's start-up) and one small file for one
//                  target (what a build system pays per file and target).
#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "shadebook/bench/bench.hpp"
#include "shadebook/bench/support.hpp"
#include "shadebook/io/atomic_file.hpp"
#include "shadebook/preprocess/preprocess.hpp"
#include "shadebook/validate/validate.hpp"

namespace shadebook::bench {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// Wall time of argv (run), with its exit status and CPU seconds when asked.
double run_timed(const std::vector<std::string>& argv, int* status = nullptr, double* cpu = nullptr) {
  const Timed t = run(argv);
  if (status) *status = t.status;
  if (cpu) *cpu = t.cpu_s;
  return t.wall_s;
}

std::vector<std::string> split_args(std::vector<std::string> head, const std::vector<std::string>& tail) {
  head.insert(head.end(), tail.begin(), tail.end());
  return head;
}


struct Unit {
  std::string path;  // the translation unit written for glslangValidator
  bool vulkan;
};

struct Figures {
  std::string name;
  std::size_t files = 0, units = 0, gl_units = 0;
  double shadebook_s = 0, shadebook_gl_s = 0, shadebook_full_s = 0, shadebook_full_cpu = 0;
  double shadebook_gl_threads_s = 0, shadebook_gl_threads_cpu = 0;  // --workers threads: one process
  double shadebook_cpu = 0, shadebook_gl_cpu = 0, per_invocation_cpu = 0, batch_cpu = 0;  // user + system
  int shadebook_status = 0;
  double per_invocation_s = 0;  // total, scaled when sampled
  std::size_t sampled = 0;      // invocations actually timed
  double batch_s = 0;
  int per_invocation_failures = 0, batch_status = 0;
};

// Writes the units shadebook validates (one per file x target) for glslangValidator.
std::vector<Unit> write_units(const std::vector<std::string>& files, const std::vector<std::string>& includes,
                              const std::string& out) {
  std::vector<Unit> units;
  pp::FileSystemHost host;
  for (pp::Target t : pp::all_targets) {
    pp::Options o;
    o.include_dirs = includes;
    o.include_dirs.push_back(pp::library_glsl_dir());
    o.target = t;
    o.source_table = false;
    pp::Preprocessor pre(host, o);
    const std::string dir = out + "/" + std::string(pp::target_name(t));
    fs::create_directories(dir);
    for (std::size_t i = 0; i < files.size(); ++i) {
      const std::string& f = files[i];
      std::size_t slash = f.find_last_of('/');
      pp::Result r = pre.run_text("#include \"" + f.substr(slash + 1) + "\"\nvoid main() {}\n", "unit", f.substr(0, slash));
      if (!r.ok) continue;
      std::string path = dir + "/u" + std::to_string(i) + ".frag";
      if (!io::atomic_write(path, r.text).empty()) continue;
      units.push_back({path, t == pp::Target::vk450});
    }
  }
  return units;
}

Figures measure(const std::string& name, const std::string& folder, const std::vector<std::string>& includes,
                const std::string& scratch, unsigned jobs, double per_invocation_budget_s) {
  Figures fg;
  fg.name = name;
  std::vector<pp::Diagnostic> errs;
  std::vector<std::string> files = validate::collect({folder}, errs);
  fg.files = files.size();
  std::vector<std::string> inc;
  for (const auto& i : includes) inc.push_back("-I"), inc.push_back(i);
  const std::string exe = self_exe();
  const std::string j = std::to_string(jobs);
  fg.shadebook_s = run_timed(split_args({exe, "validate", "--targets", "all", "--no-lint", "-j", j}, split_args(inc, {folder})),
                             &fg.shadebook_status, &fg.shadebook_cpu);
  fg.shadebook_gl_s = run_timed(split_args({exe, "validate", "--targets", "gl110,gl120,gl330,gl450,es100,es300", "--no-lint", "-j", j},
                                           split_args(inc, {folder})), nullptr, &fg.shadebook_gl_cpu);
  fg.shadebook_gl_threads_s =
      run_timed(split_args({exe, "validate", "--targets", "gl110,gl120,gl330,gl450,es100,es300", "--no-lint", "-j", j, "--workers", "threads"},
                           split_args(inc, {folder})), nullptr, &fg.shadebook_gl_threads_cpu);

  // The plain path (every unit the whole flattened closure), to show what reusing included bodies buys.
  fg.shadebook_full_s = run_timed(split_args({exe, "validate", "--full-closures", "--targets", "all", "--no-lint", "-j", j},
                                             split_args(inc, {folder})), nullptr, &fg.shadebook_full_cpu);

  std::vector<Unit> units = write_units(files, includes, scratch + "/" + name);
  fg.units = units.size();
  auto invocation = [](const Unit& u) {
    return u.vulkan ? std::vector<std::string>{"glslangValidator", "-V", "--target-env", "vulkan1.0", "-o", "/dev/null", u.path}
                    : std::vector<std::string>{"glslangValidator", u.path};
  };
  // Per invocation: estimate from 20 units spread over the set, then time every unit, or a regular
  // sample of them when the whole run would exceed the budget (scaled to the full count).
  double probe = 0;
  const std::size_t probe_n = std::min<std::size_t>(20, units.size());
  for (std::size_t k = 0; k < probe_n; ++k) probe += run_timed(invocation(units[k * units.size() / probe_n]));
  const double full_estimate = probe / static_cast<double>(std::max<std::size_t>(1, probe_n)) * static_cast<double>(units.size());
  std::size_t stride = 1;
  if (full_estimate > per_invocation_budget_s)
    stride = static_cast<std::size_t>(std::ceil(full_estimate / per_invocation_budget_s));
  double t = 0, cpu = 0;
  std::size_t timed = 0;
  for (std::size_t i = stride / 2; i < units.size(); i += stride) {
    int st = 0;
    double c = 0;
    t += run_timed(invocation(units[i]), &st, &c);
    cpu += c;
    fg.per_invocation_failures += st != 0;
    ++timed;
  }
  fg.sampled = timed;
  fg.per_invocation_s = t / static_cast<double>(timed) * static_cast<double>(units.size());
  fg.per_invocation_cpu = cpu / static_cast<double>(timed) * static_cast<double>(units.size());

  // Batch: every GL-target unit in one glslangValidator -t invocation.
  std::vector<std::string> batch = {"glslangValidator", "-t"};
  for (const auto& u : units)
    if (!u.vulkan) batch.push_back(u.path), ++fg.gl_units;
  fg.batch_s = run_timed(batch, &fg.batch_status, &fg.batch_cpu);
  return fg;
}

std::string fmt(double v, int prec = 3) { return fixed(v, prec); }

}  // namespace

int run_validate(const ValidateOptions& o) {
  const bool json = o.format == "json";
  const unsigned jobs = o.jobs;
  const double budget = o.budget;
  const unsigned rounds = o.rounds;
  int probe = 0;
  run_timed({"glslangValidator", "--version"}, &probe);
  if (probe != 0) {
    std::fprintf(stderr, "shadebook bench validate: error: glslangValidator not found (Debian package glslang-tools)\n");
    return 1;
  }
  const std::string scratch = scratch_dir("validate");
  if (scratch.empty()) return 1;
  const std::string tree = scratch + "/tree";
  if (auto e = validate::write_tree(validate::synthetic_tree(650, 8, 1), tree); !e.empty()) {
    std::fprintf(stderr, "shadebook bench validate: error: %s\n", e.c_str());
    return 1;
  }
  std::vector<Figures> all;
  const std::string lib = pp::library_glsl_dir();
  if (!lib.empty() && fs::is_directory(lib + "/shadebook")) all.push_back(measure("library", lib + "/shadebook", {}, scratch, jobs, budget));
  all.push_back(measure("synthetic", tree + "/synthetic", {tree}, scratch, jobs, budget));
  // Start-up, apart.
  const std::string small = scratch + "/small.glsl";
  if (auto e = io::atomic_write(small, "/* small.glsl: one function.\n * targets: gl330 */\nfloat sb_benchSmall(float x) { return 2.0 * x; }\n");
      !e.empty()) {
    std::fprintf(stderr, "shadebook bench validate: error: %s\n", e.c_str());
    return 1;
  }
  const Startup up = startup({{"shadebook validate --help", {self_exe(), "validate", "--help"}},
                                            {"shadebook validate small.glsl (one function, gl330)",
                                             {self_exe(), "validate", "--no-lint", small}}},
                                           static_cast<int>(rounds));
  std::error_code ec;
  fs::remove_all(scratch, ec);

  // The load while it ran: on a shared machine, other work slows both sides (and skews ratios).
  const std::string load = load_average();
  std::string out;
  if (json) {
    out = "{\n  \"benchmark\": \"validate\",\n  \"cores\": " + std::to_string(std::thread::hardware_concurrency()) +
          ",\n  \"load_average_1min\": " + load + ",\n  \"jobs\": " + std::to_string(jobs) + ",\n  \"targets\": 7,\n  \"sets\": [";
    for (std::size_t i = 0; i < all.size(); ++i) {
      const Figures& f = all[i];
      out += std::string(i ? "," : "") + "\n    {\"name\": \"" + f.name + "\", \"files\": " + std::to_string(f.files) +
             ", \"units\": " + std::to_string(f.units) + ", \"gl_units\": " + std::to_string(f.gl_units) +
             ",\n     \"shadebook_s\": " + fmt(f.shadebook_s, 4) + ", \"shadebook_status\": " + std::to_string(f.shadebook_status) +
             ", \"shadebook_gl_targets_s\": " + fmt(f.shadebook_gl_s, 4) +
             ", \"shadebook_gl_targets_threads_s\": " + fmt(f.shadebook_gl_threads_s, 4) +
             ", \"shadebook_full_closures_s\": " + fmt(f.shadebook_full_s, 4) +
             ",\n     \"glslang_per_invocation_s\": " + fmt(f.per_invocation_s, 4) + ", \"per_invocation_sampled\": " +
             std::to_string(f.sampled) + ", \"per_invocation_scaled\": " + (f.sampled < f.units ? "true" : "false") +
             ", \"per_invocation_failures_in_sample\": " + std::to_string(f.per_invocation_failures) +
             ",\n     \"glslang_batch_gl_targets_s\": " + fmt(f.batch_s, 4) + ", \"batch_status\": " + std::to_string(f.batch_status) +
             ",\n     \"ratio_vs_per_invocation\": " + fmt(f.per_invocation_s / f.shadebook_s, 2) +
             ", \"ratio_vs_batch\": " + fmt(f.batch_s / f.shadebook_gl_s, 2) +
             ", \"ratio_vs_batch_threads\": " + fmt(f.batch_s / f.shadebook_gl_threads_s, 2) +
             ",\n     \"cpu_s\": {\"shadebook\": " + fmt(f.shadebook_cpu, 4) + ", \"shadebook_gl_targets\": " + fmt(f.shadebook_gl_cpu, 4) +
             ", \"shadebook_gl_targets_threads\": " + fmt(f.shadebook_gl_threads_cpu, 4) +
             ", \"shadebook_full_closures\": " + fmt(f.shadebook_full_cpu, 4) +
             ", \"glslang_per_invocation\": " + fmt(f.per_invocation_cpu, 4) + ", \"glslang_batch_gl_targets\": " + fmt(f.batch_cpu, 4) +
             "}, \"cpu_ratio_vs_per_invocation\": " + fmt(f.per_invocation_cpu / f.shadebook_cpu, 2) +
             ", \"cpu_ratio_vs_batch\": " + fmt(f.batch_cpu / f.shadebook_gl_cpu, 2) + "}";
    }
    out += "\n  ],\n  \"startup\": " + startup_json(up) + "\n}\n";
  } else {
    out = "shadebook bench validate: " + std::to_string(std::thread::hardware_concurrency()) + " cores, -j " +
          std::to_string(jobs) + ", all seven targets, load average " + load + "\n";
    for (const auto& f : all) {
      out += "\n" + f.name + ": " + std::to_string(f.files) + " files, " + std::to_string(f.units) + " file x target units\n";
      out += "  shadebook validate (all targets, one process)      " + fmt(f.shadebook_s) + " s" +
             (f.shadebook_status ? " (exit " + std::to_string(f.shadebook_status) + ")" : "") + "\n";
      out += "  shadebook validate --full-closures (no reuse)      " + fmt(f.shadebook_full_s) + " s, CPU " +
             fmt(f.shadebook_full_cpu) + " s; reuse of included bodies " + fmt(f.shadebook_full_s / f.shadebook_s, 1) +
             "x faster\n";
      out += "  glslangValidator once per file and target          " + fmt(f.per_invocation_s) + " s" +
             (f.sampled < f.units ? "  (sampled " + std::to_string(f.sampled) + " of " + std::to_string(f.units) + ", scaled)" : "") +
             "\n";
      out += "  ratio                                              " + fmt(f.per_invocation_s / f.shadebook_s, 1) + "x\n";
      out += "  shadebook validate (six GL targets)                " + fmt(f.shadebook_gl_s) + " s (worker processes; threads: " +
             fmt(f.shadebook_gl_threads_s) + " s)\n";
      out += "  glslangValidator -t, " + std::to_string(f.gl_units) + " GL units in one invocation   " + fmt(f.batch_s) + " s" +
             (f.batch_status ? " (exit " + std::to_string(f.batch_status) + ")" : "") + "\n";
      out += "  ratio                                              " + fmt(f.batch_s / f.shadebook_gl_s, 1) + "x (threads: " +
             fmt(f.batch_s / f.shadebook_gl_threads_s, 1) + "x)\n";
      out += "  CPU seconds (user + system): shadebook " + fmt(f.shadebook_cpu) + " / " + fmt(f.shadebook_gl_cpu) +
             " (GL), per invocation " + fmt(f.per_invocation_cpu) + ", batch " + fmt(f.batch_cpu) + "; ratios " +
             fmt(f.per_invocation_cpu / f.shadebook_cpu, 1) + "x and " + fmt(f.batch_cpu / f.shadebook_gl_cpu, 1) + "x\n";
    }
    out += "\n(vk450 is not in the batch figure: glslangValidator -V links all its inputs into one module.)\n";
    out += "\n" + startup_text(up);
  }
  std::fputs(out.c_str(), stdout);
  return 0;
}

}  // namespace shadebook::bench
