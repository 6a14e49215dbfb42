// shadebook validate: check GLSL files for every target they claim, with glslang in-process.
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>

#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "reports.hpp"
#include "shadebook/io/atomic_file.hpp"
#include "shadebook/io/text.hpp"
#include "shadebook/preprocess/preprocess.hpp"
#include "shadebook/validate/validate.hpp"

namespace shadebook::cli {
namespace {

struct Cli {
  const CLI::Option* shard_given = nullptr;
  validate::Options o;
  std::vector<std::string> paths, targets, defines;
  std::string format = "text", output, depfile, dep_target, shard, costs;
  bool matrix = false, md = false, full_closures = false, no_lint = false;
  CacheChoice cache;  // --cache DIR, --no-cache
};

bool valid_identifier(std::string_view s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

int run(Cli& cli) {
  validate::Options& o = cli.o;
  const std::vector<std::string>& paths = cli.paths;
  const std::string &format = cli.format, &output = cli.output, &depfile = cli.depfile, &dep_target = cli.dep_target;
  const bool matrix = cli.matrix;
  for (const std::string& v : cli.defines) {
    auto eq = v.find('=');
    std::string name = v.substr(0, eq);
    if (!valid_identifier(name)) return usage_error("validate", "-D " + v + ": '" + name + "' is not a macro name");
    o.defines.emplace_back(name, eq == std::string::npos ? "1" : v.substr(eq + 1));
  }
  const bool all = std::find(cli.targets.begin(), cli.targets.end(), "all") != cli.targets.end();
  const bool automatic = std::find(cli.targets.begin(), cli.targets.end(), "auto") != cli.targets.end();
  if ((all || automatic) && cli.targets.size() > 1)
    return usage_error("validate", "--targets " + std::string(all ? "all" : "auto") + " stands alone, not in a list");
  if (all) {
    o.targets = validate::TargetMode::all;
  } else if (!automatic && !cli.targets.empty()) {
    o.targets = validate::TargetMode::list;
    for (const auto& name : cli.targets) {
      if (auto w = validate::parse_web_target(name)) {
        if (std::find(o.web_targets.begin(), o.web_targets.end(), *w) == o.web_targets.end()) o.web_targets.push_back(*w);
      } else if (auto t = pp::parse_target(name);
                 std::find(o.target_list.begin(), o.target_list.end(), *t) == o.target_list.end()) {
        o.target_list.push_back(*t);
      }
    }
  }
  if (cli.full_closures) o.reuse_included_bodies = false;
  if (cli.no_lint) o.lint = false;
  if (paths.empty()) return usage_error("validate", "no files or folders to validate");
  for (const std::string* out : {&output, &depfile}) {
    // The folder made where missing, and refused when it cannot be written, before spending time
    // on the files.
    if (out->empty()) continue;
    const std::string dir = io::parent_folder(*out);
    if (std::string err = io::make_output_dir(dir, "shadebook validate"); !err.empty())
      return usage_error("validate", (out == &output ? "-o " : "-MF ") + *out + ": " + err);
    if (::access(dir.c_str(), W_OK) != 0)
      return usage_error("validate", (out == &output ? "-o " : "-MF ") + *out + ": folder '" + dir + "' is not writable");
  }
  o.matrix = matrix;
  shard::Spec spec;
  if (!cli.shard.empty() || (cli.shard_given && cli.shard_given->count() > 0)) {  // --shard '': an error, not unsharded
    std::string why;
    auto s = shard::parse(cli.shard, why);
    if (!s) return usage_error("validate", "--shard " + why);
    spec = *s;
  } else if (!cli.costs.empty()) {
    return usage_error("validate", "--costs is for --shard K/N");
  }

  std::vector<pp::Diagnostic> input_errors;
  std::vector<std::string> files = validate::collect(paths, input_errors);
  // --shard K/N: this shard's files (and the paths that were not there, in shard 1).
  validate_shard::Plan share;
  std::string strip;  // the matrix's paths are shown without the one folder given
  if (matrix && paths.size() == 1) strip = paths[0].back() == '/' ? paths[0] : paths[0] + "/";
  if (spec.active()) {
    if (std::string err = validate_shard::plan(spec, input_errors, files, o, cli.costs, strip, share); !err.empty()) {
      if (err.find(": error: ") != std::string::npos) {  // a --costs file that is not a report
        std::fprintf(stderr, "shadebook validate: %s\n", err.c_str());
        return 2;
      }
      return usage_error("validate", err);
    }
    files = share.mine;
    if (!share.errors_mine) input_errors.clear();
  }
  std::string cache_usage;
  std::unique_ptr<cache::Store> store = cli.cache.open("validate", cache_usage);
  if (!cache_usage.empty()) return usage_error("validate", cache_usage);
  o.cache = store.get();
  validate::Report r = validate::run(files, o);
  finish_cache(store.get(), "validate");
  r.shard = share.shard;
  // Paths that were not there, or folders without shaders, are failures of the run too.
  for (auto it = input_errors.rbegin(); it != input_errors.rend(); ++it) {
    validate::FileReport fr;
    fr.path = it->file;
    fr.diagnostics.push_back(*it);
    r.files.insert(r.files.begin(), std::move(fr));
    ++r.errors;
  }

  if (!depfile.empty()) {
    std::vector<std::string> deps;
    for (const auto& f : r.files)
      for (const auto& c : f.checks)
        for (const auto& d : c.dependencies)
          if (std::find(deps.begin(), deps.end(), d) == deps.end()) deps.push_back(d);
    std::string target = !dep_target.empty() ? dep_target : !output.empty() ? output : depfile.substr(0, depfile.size() - (depfile.size() > 2 && depfile.compare(depfile.size() - 2, 2, ".d") == 0 ? 2 : 0));
    const std::string text = io::depfile(target, deps);
    if (auto err = io::write_output(depfile, text, "shadebook validate"); !err.empty()) {
      std::fprintf(stderr, "shadebook validate: error: %s\n", err.c_str());
      return 2;
    }
  }

  // --matrix --format json: that run's JSON report (a shard's, for report merge --format md).
  return write_validate_report(r, matrix && format != "json" ? "md" : format, output, strip);
}

}  // namespace

int write_validate_report(const validate::Report& r, const std::string& format, const std::string& output, const std::string& strip,
                          const char* command) {
  std::string report;
  if (format == "md") {
    report = validate::format_matrix(r, strip);
  } else if (format == "json") {
    report = validate::format_json(r);
  } else if (format == "junit") {
    report = validate::format_junit(r);
  } else if (format == "sarif") {
    report = validate::format_sarif(r);
  }
  if (format == "text") {
    std::string diags = validate::format_text(r), summary = validate::format_summary(r);
    if (output.empty()) {
      std::fputs(diags.c_str(), stderr);  // findings to stderr, the result to stdout
      std::fputs(summary.c_str(), stdout);
    } else if (auto err = io::write_output(output, diags + summary, "shadebook " + std::string(command)); !err.empty()) {
      std::fprintf(stderr, "shadebook %s: error: %s\n", command, err.c_str());
      return 2;
    }
  } else {
    if (auto err = io::write_output(output.empty() ? "-" : output, report, "shadebook " + std::string(command)); !err.empty()) {
      std::fprintf(stderr, "shadebook %s: error: %s\n", command, err.c_str());
      return 2;
    }
    if (format == "md" || !output.empty()) std::fputs(validate::format_text(r).c_str(), stderr);
  }
  return r.passed() ? 0 : 1;
}

namespace {

Runner define(Definition& d) {
  auto cli = std::make_shared<Cli>();
  validate::Options& o = cli->o;
  d.usage("shadebook validate [options] PATH...\nshadebook validate --matrix [options] PATH...");
  d.description(
      "Checks GLSL files (folders recursively: .glsl .vert .frag .comp .geom .tesc .tese) for every\n"
      "target they claim, with glslang linked in: GL targets as an OpenGL driver compiles them, ES with\n"
      "the ES profile, vk450 to SPIR-V and through the SPIR-V validator; webgl1 and webgl2 through ANGLE\n"
      "in a headless browser (chromium-headless-shell), which applies WebGL's own rules (GLSL ES 1.00\n"
      "Appendix A's loop and indexing limits, reserved webgl_ names, identifier lengths). Includes are\n"
      "resolved by shadebook's preprocessor; every message names the file and line you wrote, with the\n"
      "include chain.");
  std::vector<std::string> targets;
  for (pp::Target t : pp::all_targets) targets.emplace_back(pp::target_name(t));
  for (validate::WebTarget w : validate::all_web_targets) targets.emplace_back(validate::web_target_name(w));
  targets.insert(targets.end(), {"all", "auto"});
  d.list("--targets,--target", cli->targets, targets, "LIST|all|auto",
         "gl110 gl120 gl330 gl450 es100 es300 vk450 webgl1 webgl2, comma- or\n"
         "space-separated (webgl1: es100 through WebGL 1, webgl2: es300 through\n"
         "WebGL 2; a file claims them when it claims es100, es300); all: every\n"
         "target, WebGL's too; auto (default): what a library file's\n"
         "' * targets:' header line claims, a full shader's own #version",
         "target");
  std::vector<std::pair<std::string, validate::Stage>> stages;
  for (const char* s : {"auto", "vert", "frag", "comp", "geom", "tesc", "tese", "lib"}) stages.emplace_back(s, *validate::parse_stage(s));
  d.choice("--stage", o.stage, stages,
           "auto (default: by extension; a .glsl without main is a library file)\n"
           "vert frag comp geom tesc tese, or lib: an include file, wrapped in a\n"
           "generated translation unit per target and type-checked",
           "stage", "S");
  d.texts("-I", o.include_dirs, "DIR", "add an include root (before the library's glsl/)", Complete::dir);
  d.texts("-D", cli->defines, "NAME[=VALUE]", "add '#define NAME VALUE' after #version");
  d.flag("--spirv-all-functions", o.spirv_all_functions,
         "vk450, library files: every function into the SPIR-V and through\n"
         "the validator, not only what main calls (slower on large trees)");
  d.flag("--full-closures", cli->full_closures,
         "compile every library file's whole include closure, bodies and all\n"
         "(default: the bodies of included files that pass their own checks in\n"
         "the same run are reused, as prototypes; the verdicts are the same)");
  d.flag("--werror", o.werror, "lint warnings are errors");
  cli->cache.define(d);
  d.flag("--no-lint", cli->no_lint, "no lint warnings");
  d.choice("--format", cli->format, {"text", "json", "junit", "sarif"},
           "text (default): file:line:col: severity: message; json; junit; sarif", "format", "F");
  d.output(cli->output, "write the report to FILE (atomically) instead of standard output");
  d.output(cli->depfile, "write a Make/Ninja depfile listing every file read (for build systems)", "-MF");
  d.text("-MT", cli->dep_target, "TARGET", "the depfile's target (default: the -o file, else FILE without .d)");
  d.flag("-MD", cli->md, "accepted for symmetry with shadebook include; -MF names the depfile");
  d.jobs(o.jobs, 1, 1024, "workers (default: the number of cores)", "the number of threads");
  d.choice("--workers", o.workers, {{"processes", validate::Workers::processes}, {"threads", validate::Workers::threads}},
           "processes (default): each of the N workers a process of its own,\n"
           "given whole targets, so that glslang builds their built-in tables\n"
           "side by side; threads: N threads in one process. The same report.",
           "kind of workers", "W");
  cli->shard_given = d.text("--shard", cli->shard, "K/N",
         "check shard K of N: a share of the files, dealt by cost (--costs, else\n"
         "each file's size and targets), the same on every machine; its JSON report\n"
         "joins the others' with shadebook report merge (docs/sharding.md)");
  d.text("--costs", cli->costs, "REPORT.json",
         "--shard's costs: the seconds an earlier JSON report of validate measured\n"
         "per file (unsharded or merged)",
         Complete::file);
  d.flag("--matrix", cli->matrix,
         "print the portability matrix (file x target: pass / fail / not\n"
         "claimed) as a Markdown table, WebGL's columns with --targets all (with\n"
         "--format json: that run's JSON)");
  d.positionals("PATH", cli->paths);
  d.footer("exit status: 0 all passed, 1 a file failed (or could not be read), 2 usage errors");
  return [cli] { return run(*cli); };
}

Registration reg{"validate", "check GLSL files for every target they claim (glslang in-process)", define};

}  // namespace
}  // namespace shadebook::cli
