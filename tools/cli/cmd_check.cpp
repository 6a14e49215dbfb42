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
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "command.hpp"
#include "shadebook/export/export.hpp"
#include "shadebook/harness/report.hpp"
#include "shadebook/harness/runner.hpp"
#include "shadebook/io/atomic_file.hpp"
#include "shadebook/preprocess/preprocess.hpp"
#include "shadebook/validate/validate.hpp"

namespace shadebook::cli {
namespace {

constexpr const char* kHelp = R"(usage: shadebook check [options]

Runs every function of the library on real OpenGL and compares it with its CPU reference in
double precision, under a per-sample error budget derived from the GLSL spec's precision table.
Each configuration (backend x driver) runs in its own worker process.

options:
  --backend B      egl|osmesa|all (default all)
  --driver D       llvmpipe|softpipe|vendor|all (default all: llvmpipe and softpipe, and vendor
                   where an EGL device with a hardware driver exists)
  --targets T,...  among gl110 gl120 gl330 gl450 es100 es300 vk450 (default: each function's own)
  --stages S,...   frag, vert, comp (default: all three, where target and context have them)
  --lang L         glsl|hlsl|all (default glsl): hlsl runs every function's `shadebook export --lang
                   hlsl` in an HLSL kernel (glslang's HLSL front end, GL_ARB_gl_spirv), fragment and
                   compute stages, as its own columns (hlsl5.0, hlsl6.0; docs/hlsl.md)
  --shader-model M 5.0|6.0|all (default all): the shader models of the HLSL cells
  --samples N      random samples per function and configuration, on top of the special values
                   and edges (default 16384)
  --seed S         the seed of the random samples (default 1592635404); printed in every report
  --filter GLOB    only functions whose name, signature or file matches (repeatable)
  --format F       text|json|md|html (default text)
  -o FILE          write the report to FILE, atomically (default: standard output)
  --glsl DIR       the library to check (default: the installed or source tree's glsl/)
  --jobs N         worker processes at once (default 2)
  --timeout S      kill a configuration's worker after S seconds: an error, not a hang (default 900)
  --known FILE     failures listed in FILE ("CONFIG TARGET[/STAGE] FUNCTION-KEY  # why", globs) are
                   shown as known and do not fail the check (default: the known driver
                   deviations shipped beside the library, harness/known_deviations.txt)
  --strict         known deviations fail the check too
  --no-validate    skip the validator (glslang for every claimed target, and the lint)
  --export         run every function as its `shadebook export` instead: alone, tree-shaken and
                   renamed (sb_ to --export-prefix), in a kernel that holds that text in place of
                   the #include; the same references, inputs and budgets
  --export-prefix P  the prefix --export renames to (default xp_)
  --proof-out FILE with --export: write the proof record (each function's export hash per target
                   and its cells) that `shadebook export` banners read (harness/export_proof.json)
  -h, --help       this text

exit status: 0 every cell passes, 1 any failure or error (or nothing could run), 2 usage errors
)";

std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == ',' || c == ' ') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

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

}  // namespace

int run_check(Args args) {
  std::string backend = "all", driver = "all", format = "text", output, glsl, known_file;
  bool strict = false;
  harness::RunOptions o;
  bool validate = true;
  bool as_export = false;
  std::string export_prefix = "xp_", proof_out;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](std::string& into) {
      if (i + 1 >= args.size()) return false;
      into = args[++i];
      return true;
    };
    std::string v;
    if (a == "-h" || a == "--help") {
      std::fputs(kHelp, stdout);
      return 0;
    } else if (a == "--backend") {
      if (!value(backend)) return usage_error("check", "--backend needs a value");
      if (backend != "egl" && backend != "osmesa" && backend != "all")
        return usage_error("check", "unknown backend '" + backend + "' (egl, osmesa, all)");
    } else if (a == "--driver") {
      if (!value(driver)) return usage_error("check", "--driver needs a value");
      if (driver != "llvmpipe" && driver != "softpipe" && driver != "vendor" && driver != "all")
        return usage_error("check", "unknown driver '" + driver + "' (llvmpipe, softpipe, vendor, all)");
    } else if (a == "--targets") {
      if (!value(v)) return usage_error("check", "--targets needs a value");
      for (const auto& t : split_list(v)) {
        auto pt = pp::parse_target(t);
        if (!pt) return usage_error("check", "unknown target '" + t + "'");
        o.targets.push_back(*pt);
      }
    } else if (a == "--lang") {
      if (!value(v)) return usage_error("check", "--lang needs a value");
      if (v == "all") o.langs = {"glsl", "hlsl"};
      else if (v == "glsl" || v == "hlsl") o.langs = {v};
      else return usage_error("check", "unknown language '" + v + "' (glsl, hlsl, all)");
    } else if (a == "--shader-model") {
      if (!value(v)) return usage_error("check", "--shader-model needs a value");
      if (v == "all") o.shader_models = {"5.0", "6.0"};
      else if (v == "5.0" || v == "6.0") o.shader_models = {v};
      else return usage_error("check", "unknown shader model '" + v + "' (5.0, 6.0, all)");
    } else if (a == "--stages") {
      if (!value(v)) return usage_error("check", "--stages needs a value");
      o.stages.clear();
      for (const auto& s : split_list(v)) {
        auto ps = harness::parse_stage(s);
        if (!ps) return usage_error("check", "unknown stage '" + s + "' (frag, vert, comp)");
        o.stages.push_back(*ps);
      }
    } else if (a == "--samples" || a == "--seed" || a == "--jobs" || a == "--timeout") {
      if (!value(v)) return usage_error("check", a + " needs a value");
      char* end = nullptr;
      unsigned long long n = std::strtoull(v.c_str(), &end, 0);
      if (v.empty() || *end != '\0' || v[0] == '-') return usage_error("check", a + " takes a number, not '" + v + "'");
      if (a == "--samples") o.samples = static_cast<std::size_t>(n);
      else if (a == "--seed") o.seed = n;
      else if (a == "--timeout") o.timeout_s = static_cast<int>(std::min<unsigned long long>(n, 86400));
      else if (n == 0 || n > 64) return usage_error("check", "--jobs takes 1 to 64");
      else o.jobs = static_cast<int>(n);
    } else if (a == "--filter") {
      if (!value(v)) return usage_error("check", "--filter needs a value");
      o.filters.push_back(v);
    } else if (a == "--format") {
      if (!value(format)) return usage_error("check", "--format needs a value");
      if (format != "text" && format != "json" && format != "md" && format != "html")
        return usage_error("check", "unknown format '" + format + "' (text, json, md, html)");
    } else if (a == "-o") {
      if (!value(output)) return usage_error("check", "-o needs a file");
    } else if (a == "--glsl") {
      if (!value(glsl)) return usage_error("check", "--glsl needs a folder");
    } else if (a == "--known") {
      if (!value(known_file)) return usage_error("check", "--known needs a file");
    } else if (a == "--strict") {
      strict = true;
    } else if (a == "--no-validate") {
      validate = false;
    } else if (a == "--export") {
      as_export = true;
    } else if (a == "--export-prefix") {
      if (!value(export_prefix)) return usage_error("check", "--export-prefix needs a value");
    } else if (a == "--proof-out") {
      if (!value(proof_out)) return usage_error("check", "--proof-out needs a file");
    } else {
      return usage_error("check", "unexpected argument '" + a + "'");
    }
  }
  if (!proof_out.empty() && !as_export) return usage_error("check", "--proof-out is for --export");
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
  if (!known_file.empty()) {
    std::ifstream in(known_file);
    if (!in) return usage_error("check", "cannot read --known file '" + known_file + "'");
    std::stringstream ss;
    ss << in.rdbuf();
    std::vector<std::string> bad;
    known = harness::parse_known_failures(ss.str(), &bad);
    if (!bad.empty()) return usage_error("check", known_file + ": " + bad.front());
  }
  o.glsl_root = glsl;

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

  std::string text = format == "json" ? harness::report_json(results, info)
                     : format == "md" ? harness::report_markdown(results, info)
                     : format == "html" ? harness::report_html(results, info)
                                        : harness::report_text(results, info);
  std::string err = io::atomic_write(output.empty() ? "-" : output, text);
  if (!err.empty()) {
    std::fprintf(stderr, "shadebook check: error: %s\n", err.c_str());
    return 1;
  }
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
    if (std::string w = io::atomic_write(proof_out, exporter::proof_to_json(rec)); !w.empty()) {
      std::fprintf(stderr, "shadebook check: error: %s\n", w.c_str());
      return 1;
    }
  }
  harness::Summary s = harness::summarize(results);
  if (!output.empty() || format != "text") {
    std::fprintf(stderr, "shadebook check: %zu of %zu cells pass, %zu fail, %zu known failures, %zu errors (seed %llu)\n",
                 s.passed, s.cells - s.unsupported, s.failed, s.known, s.errors, static_cast<unsigned long long>(o.seed));
  }
  return s.ok() ? 0 : 1;
}

namespace {
Registration reg{"check", "run the library on real GL against its CPU references", run_check};
}

}  // namespace shadebook::cli
