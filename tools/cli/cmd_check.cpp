// shadebook check: the main job. Validates the library (tools/validate), then runs
// every library function on real GL (Mesa llvmpipe and softpipe through EGL and OSMesa, a vendor
// driver through EGL's device platform where there is one), on Mesa's Vulkan (lavapipe) and on
// Chrome's WebGL (ANGLE on SwiftShader, docs/backends.md) and compares it with its CPU
// reference under error budgets derived from the GLSL spec (harness/README.md).
#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "reports.hpp"
#include "shadebook/harness/engine.hpp"
#include "shadebook/export/export.hpp"
#include "shadebook/harness/report.hpp"
#include "shadebook/harness/runner.hpp"
#include "shadebook/io/atomic_file.hpp"
#include "shadebook/preprocess/preprocess.hpp"
#include "shadebook/validate/validate.hpp"

namespace shadebook::cli {
namespace {

struct Cli {
  const CLI::Option* shard_given = nullptr;
  std::vector<std::string> backends;  // empty: all
  std::string driver = "all", format = "text", output, glsl, known_file, shard, costs;
  std::vector<std::string> stages;
  bool strict = false, no_validate = false, quiet = false, verbose = false;
  bool as_export = false;              // --export: every function as its shadebook export
  std::string export_prefix = "xp_", proof_out;
  std::string lang = "glsl", shader_model = "all";  // the languages of the cells; HLSL's shader models
  CacheChoice cache;                   // --cache DIR, --no-cache
  harness::RunOptions o;
};

// On a terminal, one line on stderr redrawn as the check runs: the phase or, per configuration,
// the function runs done of its total, the running one, and the time since the start.
class ProgressLine {
 public:
  explicit ProgressLine(bool on) : on_(on), start_(std::chrono::steady_clock::now()) {}
  ~ProgressLine() { clear(); }
  void phase(const std::string& what) {
    phase_ = what;
    draw();
  }
  void update(const harness::Progress& p) {
    if (p.config == "reference") {
      phase(p.what);
      return;
    }
    phase_.clear();
    auto it = std::find_if(configs_.begin(), configs_.end(), [&](const auto& c) { return c.config == p.config; });
    if (it == configs_.end()) configs_.push_back(p);
    else *it = p;
    draw();
  }
  void clear() {
    if (on_ && drawn_) std::fputs("\r\033[K", stderr), std::fflush(stderr);
    drawn_ = false;
  }

 private:
  void draw() {
    if (!on_) return;
    const long s = static_cast<long>(std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count());
    char clock[32];
    std::snprintf(clock, sizeof clock, "%ld:%02ld", s / 60, s % 60);
    std::string line = std::string("shadebook check ") + clock + "  ";
    if (!phase_.empty()) {
      line += phase_;
    } else {
      for (const auto& c : configs_) {
        line += c.config + " " + std::to_string(c.done) + "/" + std::to_string(c.total) + " functions";
        if (c.done < c.total) line += " (" + c.what + ")";
        line += "  ";
      }
    }
    struct winsize ws {};
    const std::size_t width = ::ioctl(2, TIOCGWINSZ, &ws) == 0 && ws.ws_col > 1 ? ws.ws_col - 1u : 79u;
    if (line.size() > width) line.resize(width);
    std::fprintf(stderr, "\r\033[K%s", line.c_str());
    std::fflush(stderr);
    drawn_ = true;
  }
  bool on_, drawn_ = false;
  std::chrono::steady_clock::time_point start_;
  std::string phase_;
  std::vector<harness::Progress> configs_;
};

// The validator first (tools/validate): every library file compiled by glslang for every target
// it claims, and linted. A library that does not validate is not run on GL: its findings are
// printed (mapped to the user's files) and check exits 1.
int validate_first(const std::string& glsl_root, cache::Store* store) {
  std::vector<pp::Diagnostic> problems;
  std::vector<std::string> files = validate::collect({glsl_root}, problems);
  validate::Options vo;
  vo.targets = validate::TargetMode::automatic;
  vo.library_dir = glsl_root;
  vo.cache = store;
  validate::Report r = validate::run(files, vo);
  for (const auto& d : problems) std::fputs(pp::format(d).c_str(), stderr);
  if (!r.passed() || !problems.empty()) {
    std::fputs(validate::format_text(r).c_str(), stderr);
    std::fprintf(stderr, "shadebook check: error: the library does not validate (%d errors); not run on GL\n",
                 r.errors + static_cast<int>(problems.size()));
    return 1;
  }
  return 0;
}


int run_check(Cli& cli) {
  harness::RunOptions& o = cli.o;
  const std::string &driver = cli.driver, &format = cli.format, &output = cli.output;
  std::string &glsl = cli.glsl, &known_file = cli.known_file;
  const bool strict = cli.strict, validate = !cli.no_validate;
  const bool as_export = cli.as_export;
  const std::string &export_prefix = cli.export_prefix, &proof_out = cli.proof_out;
  if (!proof_out.empty() && !as_export) return usage_error("check", "--proof-out is for --export");
  std::string cache_usage;
  std::unique_ptr<cache::Store> store = cli.cache.open("check", cache_usage);
  if (!cache_usage.empty()) return usage_error("check", cache_usage);
  if (o.cache_verify > 0 && !store) return usage_error("check", "--cache-verify checks the results cache: not with --no-cache");
  // Progress only for a person watching: stderr a terminal, and not --quiet.
  ProgressLine progress(!cli.quiet && ::isatty(2) != 0);
  o.langs = cli.lang == "all" ? std::vector<std::string>{"glsl", "hlsl", "wgsl"} : std::vector<std::string>{cli.lang};
  o.shader_models = cli.shader_model == "all" ? std::vector<std::string>{"5.0", "6.0"} : std::vector<std::string>{cli.shader_model};
  if (!cli.stages.empty()) {
    o.stages.clear();
    for (const auto& s : cli.stages) o.stages.push_back(*harness::parse_stage(s));
  }
  if (glsl.empty()) glsl = pp::library_glsl_dir();
  if (known_file.empty() && !strict) {
    // The source tree keeps it in harness/, an installed package beside glsl/ in share/shadebook/.
    for (const char* rel : {"/../harness/known_deviations.txt", "/../known_deviations.txt"})
      if (std::ifstream(glsl + rel)) {
        known_file = glsl + rel;
        break;
      }
  }
  if (strict) known_file.clear();
  std::vector<harness::KnownFailure> known;
  std::string known_text;
  if (!known_file.empty()) {
    if (std::string why = io::read_file(known_file, known_text, io::limits::text); !why.empty())
      return usage_error("check", "cannot read --known file '" + known_file + "': " + why);
    std::vector<std::string> bad;
    known = harness::parse_known_failures(known_text, &bad);
    if (!bad.empty()) return usage_error("check", known_file + ": " + bad.front());
  }
  o.glsl_root = glsl;
  // --shard K/N: checked before anything runs; the share is dealt once the cells are known.
  shard::Spec spec;
  nlohmann::json costs;
  std::string cost_source = "estimates (no cost table)";
  if (!cli.shard.empty() || (cli.shard_given && cli.shard_given->count() > 0)) {  // --shard '': an error, not unsharded
    std::string why;
    auto s = shard::parse(cli.shard, why);
    if (!s) return usage_error("check", "--shard " + why);
    spec = *s;
    std::string file = !cli.costs.empty() ? cli.costs : check_shard::default_costs_file(glsl);
    if (!file.empty()) {
      if (std::string err = shard::read_costs(file, costs); !err.empty()) {
        std::fprintf(stderr, "shadebook check: %s\n", err.c_str());
        return 2;
      }
      cost_source = "the cost table " + (cli.costs.empty() ? std::string("shipped beside the library") : file);
    }
  } else if (!cli.costs.empty()) {
    return usage_error("check", "--costs is for --shard K/N");
  }

  double validate_seconds = 0;
  if (validate) {
    const auto t0 = std::chrono::steady_clock::now();
    progress.phase("validating the library (glslang, every target each file claims)");
    int v = validate_first(glsl, store.get());
    progress.clear();
    if (v != 0) {
      finish_cache(store.get(), "check");
      return v;
    }
    validate_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }

  const auto start = std::chrono::steady_clock::now();
  harness::Library lib = harness::scan_library(glsl);
  harness::RunInfo info;
  info.seed = o.seed;
  info.samples = o.samples;
  info.glsl_root = glsl;
  for (const auto& e : lib.errors()) {
    std::fprintf(stderr, "%s\n", e.c_str());
    info.notes.push_back(e);
  }
  if (lib.functions().empty()) {
    std::fprintf(stderr, "shadebook check: error: no library functions under '%s'\n", glsl.c_str());
    return 1;
  }

  std::size_t selected = 0;
  for (const harness::Function* f : lib.functions()) selected += harness::matches(o.filters, *f);
  if (selected == 0) return usage_error("check", "no library function matches the --filter given");

  // --backend: one, several (egl,webgl), or all; the configurations in the default order.
  const std::vector<std::string>& backends = cli.backends;
  const bool all_backends = backends.empty() || std::find(backends.begin(), backends.end(), "all") != backends.end();
  auto wanted = [&](const std::string& b) {
    return all_backends || std::find(backends.begin(), backends.end(), b) != backends.end();
  };
  std::vector<harness::Config> configs;
  std::vector<std::string> absent;
  for (const auto& c : harness::default_configs(&absent, o.langs)) {
    if (!wanted(c.backend)) continue;
    if (driver != "all" && c.driver != driver) continue;
    configs.push_back(c);
  }
  // Asked for by name but not on this machine: its worker says why it cannot run.
  if (configs.empty() && driver == "vendor" && wanted("egl")) configs.push_back({"egl", "vendor"});
  if (!all_backends)
    for (const auto& b : backends) {
      if (b == "egl" || b == "osmesa") continue;
      if (std::any_of(configs.begin(), configs.end(), [&](const harness::Config& c) { return c.backend == b; })) continue;
      for (const auto& d : harness::default_drivers(b))
        if (driver == "all" || driver == d) configs.push_back({b, d});
    }
  // What the default run leaves out, and why (a machine without a browser, a GPU or lavapipe).
  if (all_backends && driver == "all")
    for (const auto& n : absent) info.notes.push_back(n);
  if (configs.empty()) {
    std::string asked;
    for (const auto& b : backends) asked += (asked.empty() ? "" : ",") + b;
    return usage_error("check", "no configuration matches --backend " + (asked.empty() ? "all" : asked) + " --driver " + driver);
  }
  if (spec.active()) {
    check_shard::Plan plan;
    if (std::string err = check_shard::plan(spec, lib, o, configs, costs, cost_source, known_text, strict, plan); !err.empty())
      return usage_error("check", err);
    o.only_units = plan.only;
    info.shard = plan.shard;
    info.notes.push_back(plan.note);
  }

  // --export: every selected function's export for every target it runs on, made here, before the
  // workers fork (they inherit it), with the hash the proof record keeps.
  harness::KernelSources sources;
  std::map<std::string, std::map<std::string, std::string>> hashes;  // file|key -> target -> hash
  if (as_export) {
    std::string err;
    auto elib = exporter::Library::open(glsl, &err);
    if (!elib) return usage_error("check", err);
    for (const harness::Function* f : lib.functions()) {
      if (!harness::matches(o.filters, *f)) continue;
      const exporter::LibraryFunction* ef = nullptr;
      for (const auto& x : elib->functions())
        if (x.file->name == f->file && x.signature == f->sig.key()) ef = &x;
      for (pp::Target t : f->contract.targets) {
        if (!o.targets.empty() && std::find(o.targets.begin(), o.targets.end(), t) == o.targets.end()) continue;
        harness::KernelSource& ks = sources[harness::kernel_source_key(*f, t)];
        if (ef == nullptr) {
          ks.error = "shadebook export does not find it";
          continue;
        }
        exporter::Export e = exporter::export_function(*elib, *ef, t, export_prefix);
        if (!e.ok) {
          for (const auto& d : e.diagnostics) ks.error += pp::format(d);
          continue;
        }
        ks.text = e.text;
        auto renamed = [&](const std::string& n) {
          auto it = e.selection.renames.find(n);
          return it == e.selection.renames.end() ? n : it->second;
        };
        ks.function = renamed(f->sig.name);
        for (const auto& [from, to] : e.selection.renames) ks.types[from] = to;
        hashes[f->file + "|" + f->sig.key()][std::string(pp::target_name(t))] = exporter::text_hash(e.selection.closure_text());
      }
    }
    o.sources = &sources;
    info.notes.push_back("every function ran as its shadebook export: alone, tree-shaken, renamed sb_ to " + export_prefix);
  }

  o.cache = store.get();
  o.progress = [&progress](const harness::Progress& p) { progress.update(p); };
  harness::RunStats stats;  // where the time went: the JSON report's "timings" (shadebook bench check)
  std::vector<harness::Result> results = harness::run_isolated(configs, lib, o, &stats);
  progress.clear();
  if (store) {
    finish_cache(store.get(), "check");
    if (!cli.quiet && stats.cached_functions > 0)
      std::fprintf(stderr, "shadebook check: %zu cells from the results cache (%zu of %zu functions x configurations), %s\n",
                   stats.cached_cells, stats.cached_functions, stats.cached_functions + stats.run_functions,
                   store->dir().c_str());
    for (const auto& d : stats.cache_differences) std::fprintf(stderr, "shadebook check: error: results cache: %s\n", d.c_str());
    if (o.cache_verify > 0 && !cli.quiet)
      std::fprintf(stderr, "shadebook check: results cache verified: %zu stored functions x configurations run again, %zu differ\n",
                   stats.verified, stats.cache_differences.size());
  }
  harness::mark_known(known, results);
  info.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  info.timings = &stats;
  info.validate_seconds = validate_seconds;

  int rc = write_check_report(results, info, format, output, cli.verbose, cli.quiet);
  if (!stats.cache_differences.empty()) rc = 1;
  if (!proof_out.empty()) {
    // The proof record: per function, the hash of its export per target and every cell it ran in.
    exporter::ProofRecord rec;
    rec.shadebook = std::string(exporter::version()) + " (commit " + std::string(exporter::commit()) + ")";
    rec.command = "shadebook check --export" + std::string(export_prefix == "xp_" ? "" : " --export-prefix " + export_prefix) +
                  " --proof-out " + proof_out;
    rec.seed = o.seed;
    rec.samples = o.samples;
    rec.prefix = export_prefix;
    std::map<std::string, exporter::ProofFunction> fns;
    for (const auto& [key, per_target] : hashes) {
      fns[key].key = key;
      fns[key].hashes = per_target;
    }
    for (const auto& r : results) {
      const std::string key = r.file + "|" + r.key;
      auto it = fns.find(key);
      if (it == fns.end()) continue;
      exporter::ProofCell c;
      c.config = r.backend + "/" + r.driver;
      c.target = r.target;
      c.stage = r.stage;
      c.status = r.pass() ? "pass" : !r.known.empty() ? "known" : std::string(harness::status_name(r.status));
      c.budget_ratio = r.budget_ratio;
      c.gl_version = r.gl_version;
      it->second.cells.push_back(std::move(c));
    }
    for (auto& [key, f] : fns) rec.functions.push_back(std::move(f));
    if (std::string w = io::write_output(proof_out, exporter::proof_to_json(rec), "shadebook check"); !w.empty()) {
      std::fprintf(stderr, "shadebook check: error: %s\n", w.c_str());
      return 1;
    }
  }
  return rc;
}

}  // namespace

int write_check_report(const std::vector<harness::Result>& results, const harness::RunInfo& info, const std::string& format,
                       const std::string& output, bool verbose, bool quiet, const char* command) {
  std::string text = format == "json" ? harness::report_json(results, info)
                     : format == "md" ? harness::report_markdown(results, info)
                     : format == "html" ? harness::report_html(results, info)
                                        : harness::report_text(results, info, verbose);
  std::string err = io::write_output(output.empty() ? "-" : output, text, "shadebook " + std::string(command));
  if (!err.empty()) {
    std::fprintf(stderr, "shadebook %s: error: %s\n", command, err.c_str());
    return 1;
  }
  harness::Summary s = harness::summarize(results);
  if (!quiet && (!output.empty() || format != "text")) {
    std::fprintf(stderr, "shadebook %s: %zu of %zu cells pass, %zu fail, %zu known failures, %zu errors (seed %llu)\n", command,
                 s.passed, s.cells - s.unsupported, s.failed, s.known, s.errors, static_cast<unsigned long long>(info.seed));
  }
  return s.ok() ? 0 : 1;
}

namespace {

Runner define(Definition& d) {
  auto cli = std::make_shared<Cli>();
  harness::RunOptions& o = cli->o;
  d.usage("shadebook check [options]");
  d.description(
      "Runs every function of the library on real OpenGL, Vulkan (lavapipe) and WebGL (Chromium's ANGLE\n"
      "on SwiftShader) and compares it with its CPU reference in double precision, under a per-sample\n"
      "error budget derived from the GLSL spec's precision table. Each configuration (backend x driver)\n"
      "runs in its own worker process.");
  std::vector<std::string> backend_names = harness::engine_backends();  // the engines open_engine knows
  backend_names.push_back("all");
  d.list("--backend", cli->backends, backend_names, "B,...",
         "egl, osmesa, vulkan, webgl, webgpu or all (default all: every backend present on\n"
         "this machine that runs a language of --lang, webgpu with wgsl; one asked for by name\n"
         "that is not present is an error row saying why)",
         "backend");
  d.choice("--driver", cli->driver, {"llvmpipe", "softpipe", "vendor", "lavapipe", "swiftshader", "all"},
           "llvmpipe|softpipe|vendor|lavapipe|swiftshader|all (default all: llvmpipe and\n"
           "softpipe for egl and osmesa, and vendor where an EGL device with a hardware driver\n"
           "exists; lavapipe for vulkan; swiftshader for webgl and webgpu)",
           "driver", "D");
  d.targets("--targets,--target", o.targets, "T,...",
            "among gl110 gl120 gl330 gl450 es100 es300 vk450 (default: each function's own)");
  d.list("--stages,--stage", cli->stages, {"frag", "vert", "comp"}, "S,...",
         "frag, vert, comp (default: all three, where target and context have them)", "stage");
  d.choice("--lang", cli->lang, {"glsl", "hlsl", "wgsl", "all"},
           "glsl|hlsl|wgsl|all (default glsl): hlsl runs every function's `shadebook export --lang\n"
           "hlsl` in an HLSL kernel (glslang's HLSL front end, GL_ARB_gl_spirv), fragment and\n"
           "compute stages, as its own columns (hlsl5.0, hlsl6.0; docs/hlsl.md); wgsl its\n"
           "export --lang wgsl in a WGSL kernel on the webgpu engine (Chromium's WebGPU: Dawn and\n"
           "Tint on SwiftShader), compute and fragment stages, as the wgsl column (docs/wgsl.md)",
           "language", "L");
  d.choice("--shader-model", cli->shader_model, {"5.0", "6.0", "all"}, "5.0|6.0|all (default all): the shader models of the HLSL cells",
           "shader model", "M");
  d.number("--samples", o.samples, 0, 100000000, "N",
           "random samples per function and configuration, on top of the special values\n"
           "and edges (default 16384)");
  d.number("--seed", o.seed, 0, UINT64_MAX, "S", "the seed of the random samples (default 1592635404); printed in every report");
  d.texts("--filter", o.filters, "GLOB", "only functions whose name, signature or file matches (repeatable)");
  d.choice("--format", cli->format, {"text", "json", "md", "html"}, "text|json|md|html (default text)", "format", "F");
  d.output(cli->output, "write the report to FILE, atomically (default: standard output)");
  d.text("--glsl", cli->glsl, "DIR", "the library to check (default: the installed or source tree's glsl/)", Complete::dir);
  d.jobs(o.jobs, 1, 64, "worker processes at once (default 2; with more than one, the webgl worker,\n"
         "which mostly waits on its browser, runs beside them)", "the number of worker processes");
  d.number("--timeout", o.timeout_s, 1, 86400, "S",
           "kill a configuration's worker after S seconds: an error, not a hang (default 900)");
  d.number("--kernel-timeout", o.kernel_timeout_s, 1, 86400, "S",
           "one function's run on the Vulkan device or in the browser: past S seconds it is an\n"
           "error row naming it, and the browser is killed and restarted (default 120)");
  d.text("--known", cli->known_file, "FILE",
         "failures listed in FILE (\"CONFIG TARGET[/STAGE] FUNCTION-KEY  # why\", globs) are\n"
         "shown as known and do not fail the check (default: the known driver\n"
         "deviations shipped beside the library, harness/known_deviations.txt)",
         Complete::file);
  d.flag("--strict", cli->strict, "known deviations fail the check too");
  d.flag("--no-validate", cli->no_validate, "skip the validator (glslang for every claimed target, and the lint)");
  cli->cache.define(d);
  d.number("--cache-verify", o.cache_verify, 0, 1000000, "N",
           "run N of the functions x configurations found in the results cache again (a\n"
           "choice made from --seed) and fail if any differs from what is stored (shadebook\n"
           "cache verify)");
  d.flag("--export", cli->as_export,
         "run every function as its `shadebook export` instead: alone, tree-shaken and\n"
         "renamed (sb_ to --export-prefix), in a kernel that holds that text in place of\n"
         "the #include; the same references, inputs and budgets");
  d.text("--export-prefix", cli->export_prefix, "P", "the prefix --export renames to (default xp_)");
  d.output(cli->proof_out,
           "with --export: write the proof record (each function's export hash per target\n"
           "and its cells) that `shadebook export` banners read (harness/export_proof.json)",
           "--proof-out");
  d.flag("-v,--verbose", cli->verbose,
         "the text report with the whole matrix (every configuration side by side,\n"
         "then function x target x stage per configuration; json, md and html always\n"
         "have it)");
  d.flag("-q,--quiet", cli->quiet, "no progress on the terminal, no summary line on stderr");
  cli->shard_given = d.text("--shard", cli->shard, "K/N",
         "run shard K of N: a share of the functions (all their cells), dealt by\n"
         "measured cost, the same on every machine; its JSON report joins the others'\n"
         "with shadebook report merge (a CI job matrix: docs/sharding.md)");
  d.text("--costs", cli->costs, "FILE",
         "--shard's cost table (shadebook bench check --costs-out FILE; default: the\n"
         "table shipped beside the library, harness/check_costs.json)",
         Complete::file);
  d.footer("exit status: 0 every cell passes, 1 any failure or error (or nothing could run), 2 usage errors");
  return [cli] { return run_check(*cli); };
}

Registration reg{"check", "run the library on real GL, Vulkan and WebGL against its CPU references", define};

}  // namespace

}  // namespace shadebook::cli
