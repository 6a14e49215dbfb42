// shadebook check: the main job. Validates the library (tools/validate), then runs
// every library function on real GL (Mesa llvmpipe and softpipe through EGL and OSMesa, a vendor
// driver through EGL's device platform where there is one) and compares it with its CPU
// reference under error budgets derived from the GLSL spec (harness/README.md).
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "reports.hpp"
#include "shadebook/harness/report.hpp"
#include "shadebook/harness/runner.hpp"
#include "shadebook/io/atomic_file.hpp"
#include "shadebook/preprocess/preprocess.hpp"
#include "shadebook/validate/validate.hpp"

namespace shadebook::cli {
namespace {

struct Cli {
  std::string backend = "all", driver = "all", format = "text", output, glsl, known_file, shard, costs;
  std::vector<std::string> stages;
  bool strict = false, no_validate = false;
  harness::RunOptions o;
};

// The validator first (tools/validate): every library file compiled by glslang for every target
// it claims, and linted. A library that does not validate is not run on GL: its findings are
// printed (mapped to the user's files) and check exits 1.
int validate_first(const std::string& glsl_root) {
  std::vector<pp::Diagnostic> problems;
  std::vector<std::string> files = validate::collect({glsl_root}, problems);
  validate::Options vo;
  vo.targets = validate::TargetMode::automatic;
  vo.library_dir = glsl_root;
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
  const std::string &backend = cli.backend, &driver = cli.driver, &format = cli.format, &output = cli.output;
  std::string &glsl = cli.glsl, &known_file = cli.known_file;
  const bool strict = cli.strict, validate = !cli.no_validate;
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
    std::ifstream in(known_file);
    if (!in) return usage_error("check", "cannot read --known file '" + known_file + "'");
    std::stringstream ss;
    ss << in.rdbuf();
    known_text = ss.str();
    std::vector<std::string> bad;
    known = harness::parse_known_failures(known_text, &bad);
    if (!bad.empty()) return usage_error("check", known_file + ": " + bad.front());
  }
  o.glsl_root = glsl;
  // --shard K/N: checked before anything runs; the share is dealt once the cells are known.
  shard::Spec spec;
  nlohmann::json costs;
  std::string cost_source = "estimates (no cost table)";
  if (!cli.shard.empty()) {
    std::string why;
    auto s = shard::parse(cli.shard, why);
    if (!s) return usage_error("check", "--shard " + why);
    spec = *s;
    std::string file = !cli.costs.empty() ? cli.costs : check_shard::default_costs_file(glsl);
    if (!file.empty()) {
      if (std::string err = check_shard::load_costs(file, costs); !err.empty()) {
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
    int v = validate_first(glsl);
    if (v != 0) return v;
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

  std::vector<harness::Config> configs;
  for (const auto& c : harness::default_configs()) {
    if (backend != "all" && c.backend != backend) continue;
    if (driver != "all" && c.driver != driver) continue;
    configs.push_back(c);
  }
  if (driver == "vendor" && configs.empty()) {
    configs.push_back({"egl", "vendor"});  // asked for: its worker says why there is none
  }
  if (driver == "all") {
    std::string name;
    if (!harness::has_vendor_device(&name)) info.notes.push_back("no hardware EGL device: Mesa's drivers only");
  }
  if (configs.empty()) return usage_error("check", "no configuration matches --backend " + backend + " --driver " + driver);
  if (spec.active()) {
    check_shard::Plan plan;
    if (std::string err = check_shard::plan(spec, lib, o, configs, costs, cost_source, known_text, strict, plan); !err.empty())
      return usage_error("check", err);
    o.only_units = plan.only;
    info.shard = plan.shard;
    info.notes.push_back(plan.note);
  }

  const bool tty = ::isatty(2) != 0;
  if (tty) {
    o.progress = [](const std::string& config, const std::string& what) {
      std::fprintf(stderr, "\r\033[K[%s] %s", config.c_str(), what.c_str());
      std::fflush(stderr);
    };
  }
  harness::RunStats stats;  // where the time went: the JSON report's "timings" (shadebook bench check)
  std::vector<harness::Result> results = harness::run_isolated(configs, lib, o, &stats);
  if (tty) std::fprintf(stderr, "\r\033[K");
  harness::mark_known(known, results);
  info.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  info.timings = &stats;
  info.validate_seconds = validate_seconds;

  return write_check_report(results, info, format, output);
}

}  // namespace

int write_check_report(const std::vector<harness::Result>& results, const harness::RunInfo& info, const std::string& format,
                       const std::string& output, const char* command) {
  std::string text = format == "json" ? harness::report_json(results, info)
                     : format == "md" ? harness::report_markdown(results, info)
                     : format == "html" ? harness::report_html(results, info)
                                        : harness::report_text(results, info);
  std::string err = io::atomic_write(output.empty() ? "-" : output, text);
  if (!err.empty()) {
    std::fprintf(stderr, "shadebook %s: error: %s\n", command, err.c_str());
    return 1;
  }
  harness::Summary s = harness::summarize(results);
  if (!output.empty() || format != "text") {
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
      "Runs every function of the library on real OpenGL and compares it with its CPU reference in\n"
      "double precision, under a per-sample error budget derived from the GLSL spec's precision table.\n"
      "Each configuration (backend x driver) runs in its own worker process.");
  d.choice("--backend", cli->backend, {"egl", "osmesa", "all"}, "egl|osmesa|all (default all)", "backend", "B");
  d.choice("--driver", cli->driver, {"llvmpipe", "softpipe", "vendor", "all"},
           "llvmpipe|softpipe|vendor|all (default all: llvmpipe and softpipe, and vendor\n"
           "where an EGL device with a hardware driver exists)",
           "driver", "D");
  d.targets("--targets,--target", o.targets, "T,...",
            "among gl110 gl120 gl330 gl450 es100 es300 vk450 (default: each function's own)");
  d.list("--stages,--stage", cli->stages, {"frag", "vert", "comp"}, "S,...",
         "frag, vert, comp (default: all three, where target and context have them)", "stage");
  d.number("--samples", o.samples, 0, 100000000, "N",
           "random samples per function and configuration, on top of the special values\n"
           "and edges (default 16384)");
  d.number("--seed", o.seed, 0, UINT64_MAX, "S", "the seed of the random samples (default 1592635404); printed in every report");
  d.texts("--filter", o.filters, "GLOB", "only functions whose name, signature or file matches (repeatable)");
  d.choice("--format", cli->format, {"text", "json", "md", "html"}, "text|json|md|html (default text)", "format", "F");
  d.output(cli->output, "write the report to FILE, atomically (default: standard output)");
  d.text("--glsl", cli->glsl, "DIR", "the library to check (default: the installed or source tree's glsl/)", Complete::dir);
  d.jobs(o.jobs, 1, 64, "worker processes at once (default 2)", "the number of worker processes");
  d.number("--timeout", o.timeout_s, 1, 86400, "S",
           "kill a configuration's worker after S seconds: an error, not a hang (default 900)");
  d.text("--known", cli->known_file, "FILE",
         "failures listed in FILE (\"CONFIG TARGET[/STAGE] FUNCTION-KEY  # why\", globs) are\n"
         "shown as known and do not fail the check (default: the known driver\n"
         "deviations shipped beside the library, harness/known_deviations.txt)",
         Complete::file);
  d.flag("--strict", cli->strict, "known deviations fail the check too");
  d.flag("--no-validate", cli->no_validate, "skip the validator (glslang for every claimed target, and the lint)");
  d.text("--shard", cli->shard, "K/N",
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

Registration reg{"check", "run the library on real GL against its CPU references", define};

}  // namespace

}  // namespace shadebook::cli
