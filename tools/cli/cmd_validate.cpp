// shadebook validate: check GLSL files for every target they claim, with glslang in-process.
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>

#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "command.hpp"
#include "shadebook/io/atomic_file.hpp"
#include "shadebook/io/text.hpp"
#include "shadebook/preprocess/preprocess.hpp"
#include "shadebook/validate/validate.hpp"

namespace shadebook::cli {
namespace {

constexpr const char* kHelp = R"(usage: shadebook validate [options] PATH...
       shadebook validate --matrix [options] PATH...

Checks GLSL files (folders recursively: .glsl .vert .frag .comp .geom .tesc .tese) for every
target they claim, with glslang linked in: GL targets as an OpenGL driver compiles them, ES with
the ES profile, vk450 to SPIR-V and through the SPIR-V validator. Includes are resolved by
shadebook's preprocessor; every message names the file and line you wrote, with the include chain.

options:
  --targets LIST|all|auto  gl110 gl120 gl330 gl450 es100 es300 vk450, comma- or space-separated;
                           all: every target; auto (default): what a library file's
                           ' * targets:' header line claims, a full shader's own #version
  --stage S                auto (default: by extension; a .glsl without main is a library file)
                           vert frag comp geom tesc tese, or lib: an include file, wrapped in a
                           generated translation unit per target and type-checked
  -I DIR                   add an include root (before the library's glsl/)
  -D NAME[=VALUE]          add '#define NAME VALUE' after #version
  --spirv-all-functions    vk450, library files: every function into the SPIR-V and through
                           the validator, not only what main calls (slower on large trees)
  --full-closures          compile every library file's whole include closure, bodies and all
                           (default: the bodies of included files that pass their own checks in
                           the same run are reused, as prototypes; the verdicts are the same)
  --werror                 lint warnings are errors
  --no-lint                no lint warnings
  --format F               text (default): file:line:col: severity: message; json; junit; sarif
  -o FILE                  write the report to FILE (atomically) instead of standard output
  -MF FILE                 write a Make/Ninja depfile listing every file read (for build systems)
  -MT TARGET               the depfile's target (default: the -o file, else FILE without .d)
  -j N                     workers (default: the number of cores)
  --workers W              processes (default): each of the N workers a process of its own,
                           given whole targets, so that glslang builds their built-in tables
                           side by side; threads: N threads in one process. The same report.
  --matrix                 print the portability matrix (file x target: pass / fail / not
                           claimed) as a Markdown table
  -h, --help               this text

exit status: 0 all passed, 1 a file failed (or could not be read), 2 usage errors
)";

bool valid_identifier(std::string_view s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

int run(Args args) {
  validate::Options o;
  std::vector<std::string> paths;
  std::string format = "text", output, depfile, dep_target;
  bool matrix = false, only_paths = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    std::string v;
    auto need = [&](std::string_view opt) -> bool {
      if (i + 1 >= args.size()) return false;
      v = args[++i];
      (void)opt;
      return true;
    };
    auto joined = [&](std::string_view opt) {  // -Ifoo, -DX=1
      if (a.size() > opt.size()) {
        v = a.substr(opt.size());
        return true;
      }
      return need(opt);
    };
    if (only_paths || a.empty() || a[0] != '-') {
      paths.push_back(a);
    } else if (a == "--") {
      only_paths = true;
    } else if (a == "-h" || a == "--help") {
      std::fputs(kHelp, stdout);
      return 0;
    } else if (a.compare(0, 2, "-I") == 0) {
      if (!joined("-I")) return usage_error("validate", "-I needs a folder");
      o.include_dirs.push_back(v);
    } else if (a.compare(0, 2, "-D") == 0) {
      if (!joined("-D")) return usage_error("validate", "-D needs NAME[=VALUE]");
      auto eq = v.find('=');
      std::string name = v.substr(0, eq);
      if (!valid_identifier(name)) return usage_error("validate", "-D " + v + ": '" + name + "' is not a macro name");
      o.defines.emplace_back(name, eq == std::string::npos ? "1" : v.substr(eq + 1));
    } else if (a == "--targets" || a == "--target") {
      if (!need(a)) return usage_error("validate", "--targets needs a list, all or auto");
      if (v == "auto") {
        o.targets = validate::TargetMode::automatic;
      } else if (v == "all") {
        o.targets = validate::TargetMode::all;
      } else {
        o.targets = validate::TargetMode::list;
        o.target_list.clear();
        std::size_t p = 0;
        while (p <= v.size()) {
          std::size_t q = v.find_first_of(", ", p);
          if (q == std::string::npos) q = v.size();
          std::string name = v.substr(p, q - p);
          p = q + 1;
          if (name.empty()) continue;
          auto t = pp::parse_target(name);
          if (!t) return usage_error("validate", "unknown target '" + name + "' (gl110 gl120 gl330 gl450 es100 es300 vk450, all, auto)");
          if (std::find(o.target_list.begin(), o.target_list.end(), *t) == o.target_list.end()) o.target_list.push_back(*t);
        }
        if (o.target_list.empty()) return usage_error("validate", "--targets needs at least one target");
      }
    } else if (a == "--stage") {
      if (!need(a)) return usage_error("validate", "--stage needs a stage");
      auto s = validate::parse_stage(v);
      if (!s) return usage_error("validate", "unknown stage '" + v + "' (auto vert frag comp geom tesc tese lib)");
      o.stage = *s;
    } else if (a == "--werror") {
      o.werror = true;
    } else if (a == "--spirv-all-functions") {
      o.spirv_all_functions = true;
    } else if (a == "--full-closures") {
      o.reuse_included_bodies = false;
    } else if (a == "--no-lint") {
      o.lint = false;
    } else if (a == "--format") {
      if (!need(a)) return usage_error("validate", "--format needs text, json, junit or sarif");
      if (v != "text" && v != "json" && v != "junit" && v != "sarif")
        return usage_error("validate", "unknown format '" + v + "' (text json junit sarif)");
      format = v;
    } else if (a == "-o") {
      if (!need(a)) return usage_error("validate", "-o needs a file name");
      output = v;
    } else if (a == "--workers") {
      if (!need(a) || (v != "processes" && v != "threads"))
        return usage_error("validate", "--workers needs processes or threads");
      o.workers = v == "threads" ? validate::Workers::threads : validate::Workers::processes;
    } else if (a.compare(0, 2, "-j") == 0) {
      if (!joined("-j")) return usage_error("validate", "-j needs a number of threads");
      char* end = nullptr;
      long n = std::strtol(v.c_str(), &end, 10);
      if (v.empty() || *end != '\0' || n < 1 || n > 1024)
        return usage_error("validate", "-j " + v + ": the number of threads must be 1 to 1024");
      o.jobs = static_cast<unsigned>(n);
    } else if (a == "-MF") {
      if (!need(a)) return usage_error("validate", "-MF needs a file name");
      depfile = v;
    } else if (a == "-MT") {
      if (!need(a)) return usage_error("validate", "-MT needs a target name");
      dep_target = v;
    } else if (a == "-MD") {
      // accepted for symmetry with shadebook include; -MF names the file
    } else if (a == "--matrix") {
      matrix = true;
    } else {
      return usage_error("validate", "unknown option '" + a + "'");
    }
  }
  if (paths.empty()) return usage_error("validate", "no files or folders to validate");
  if (!output.empty()) {
    // Refuse an output place that cannot be written before spending time on the files.
    std::string dir = output.find('/') == std::string::npos ? "." : output.substr(0, output.find_last_of('/'));
    if (dir.empty()) dir = "/";
    struct stat st {};
    if (::stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
      return usage_error("validate", "-o " + output + ": folder '" + dir + "' does not exist");
    if (::access(dir.c_str(), W_OK) != 0)
      return usage_error("validate", "-o " + output + ": folder '" + dir + "' is not writable");
  }
  o.matrix = matrix;

  std::vector<pp::Diagnostic> input_errors;
  std::vector<std::string> files = validate::collect(paths, input_errors);
  validate::Report r = validate::run(files, o);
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
    if (auto err = io::atomic_write(depfile, text); !err.empty()) {
      std::fprintf(stderr, "shadebook validate: error: %s\n", err.c_str());
      return 2;
    }
  }

  std::string report;
  if (matrix) {
    std::string strip;
    if (paths.size() == 1) strip = paths[0].back() == '/' ? paths[0] : paths[0] + "/";
    report = validate::format_matrix(r, strip);
  } else if (format == "json") {
    report = validate::format_json(r);
  } else if (format == "junit") {
    report = validate::format_junit(r);
  } else if (format == "sarif") {
    report = validate::format_sarif(r);
  }
  if (format == "text" && !matrix) {
    std::string diags = validate::format_text(r), summary = validate::format_summary(r);
    if (output.empty()) {
      std::fputs(diags.c_str(), stderr);  // findings to stderr, the result to stdout
      std::fputs(summary.c_str(), stdout);
    } else if (auto err = io::atomic_write(output, diags + summary); !err.empty()) {
      std::fprintf(stderr, "shadebook validate: error: %s\n", err.c_str());
      return 2;
    }
  } else {
    if (auto err = io::atomic_write(output.empty() ? "-" : output, report); !err.empty()) {
      std::fprintf(stderr, "shadebook validate: error: %s\n", err.c_str());
      return 2;
    }
    if (matrix || !output.empty()) std::fputs(validate::format_text(r).c_str(), stderr);
  }
  return r.passed() ? 0 : 1;
}

Registration reg{"validate", "check GLSL files for every target they claim (glslang in-process)", run};

}  // namespace
}  // namespace shadebook::cli
