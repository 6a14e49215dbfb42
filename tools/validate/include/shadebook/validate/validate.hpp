// shadebook/validate/validate.hpp: check GLSL files for every target they claim, in-process.
//
// Each file is flattened by shadebook::pp (so what is checked is what users get), compiled by
// glslang linked into this process (GL targets as an OpenGL driver would: no setEnv*; ES with the
// ES profile; vk450 to SPIR-V and through the SPIRV-Tools validator) or, for webgl1 and webgl2, by
// ANGLE in a headless browser, and linted. Every diagnostic names the file and line the user
// wrote, with the include chain.
//
//   shadebook::validate::Options o;
//   o.targets = shadebook::validate::TargetMode::automatic;
//   shadebook::validate::Report r = shadebook::validate::run({"glsl/shadebook/lighting/phong.glsl"}, o);
//   std::fputs(shadebook::validate::format_text(r).c_str(), stderr);
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "shadebook/compile/compile.hpp"
#include "shadebook/preprocess/preprocess.hpp"

namespace shadebook::cache {
class Store;  // shadebook/cache/cache.hpp
}

namespace shadebook::validate {

// The stages are the compiler's (shadebook::compile, the glslang driver every check goes through).
using Stage = compile::Stage;
using compile::parse_stage;
using compile::stage_name;

enum class TargetMode { automatic, all, list };
enum class Workers { processes, threads };

// The WebGL targets: compiled by ANGLE in a headless Chromium (shadebook::browser), which applies
// rules glslang does not (GLSL ES 1.00 Appendix A's loop and indexing limits, WebGL's reserved
// webgl_ / _webgl_ names and identifier lengths). webgl1 is es100 through WebGL 1, webgl2 es300
// through WebGL 2; a file claims one when it claims that ES target. Not in `auto`; in `all`.
enum class WebTarget { webgl1, webgl2 };
inline constexpr WebTarget all_web_targets[] = {WebTarget::webgl1, WebTarget::webgl2};
std::string_view web_target_name(WebTarget t);                 // "webgl1"
std::optional<WebTarget> parse_web_target(std::string_view s);  // "webgl2" -> WebTarget::webgl2
pp::Target web_target_base(WebTarget t);                        // es100, es300

struct Options {
  std::vector<std::string> include_dirs;                     // -I, before the library's glsl/
  std::vector<std::pair<std::string, std::string>> defines;  // -D
  TargetMode targets = TargetMode::automatic;
  std::vector<pp::Target> target_list;  // for TargetMode::list
  std::vector<WebTarget> web_targets;    // for TargetMode::list (TargetMode::all checks both)
  int webgl_timeout_s = 120;             // the browser's deadline for one batch of WebGL compiles
  Stage stage = Stage::automatic;
  bool werror = false;  // lint warnings become errors
  bool lint = true;
  // The portability matrix: every target is listed; those a file does not claim are marked so,
  // not compiled, and not failures.
  bool matrix = false;
  // vk450, library files: put every function into the SPIR-V so the validator sees every body
  // (glslang drops functions main does not call; about 7x the vk450 time on a large tree).
  bool spirv_all_functions = false;
  // A library file's unit gets the bodies of the files it includes as prototypes when those files
  // are checked on their own for the same target in this run and pass cleanly (their bodies are
  // type-checked there); verdicts and diagnostics are those of full closures. false: every unit
  // is the whole flattened closure (--full-closures).
  bool reuse_included_bodies = true;
  unsigned jobs = 0;    // 0: the number of cores
  // How the jobs share the cores. processes (with jobs above 1 and more than one target): worker
  // processes, forked from this one, each given whole targets, so that glslang builds their
  // built-in tables side by side (one lock per process); run() then forks, so call it where no
  // other thread of the process is inside glslang. threads: one process. The report is the same.
  Workers workers = Workers::processes;
  std::size_t max_file_size = 16u << 20;
  // The library root (glsl/): files under <root>/shadebook/ get the library lint rules.
  std::string library_dir = pp::library_glsl_dir();
  // The other input files of the whole run when this one is a shard of it (validate --shard):
  // what Check::includes names besides the files given to run().
  std::vector<std::string> peers;
  // The results cache (docs/cache.md): a check whose unit (the flattened text, its source map and
  // dependencies, the stage and target, the options, this program: glslang and SPIRV-Tools are
  // linked in; the browser for webgl1/webgl2) is stored is not compiled again. Null: no cache.
  cache::Store* cache = nullptr;
};

// One file checked for one target (a JUnit test case; a cell of the portability matrix).
struct Check {
  std::string target;        // "gl330"; for a full shader's own #version with no such target, "gl460"
  bool claimed = true;       // false: the file does not claim it (not compiled)
  bool compiled = false;     // glslang accepted it (and, for vk450, the SPIR-V validator)
  bool passed = false;       // compiled and no errors (lint errors with --werror included)
  double seconds = 0;
  std::vector<pp::Diagnostic> diagnostics;  // mapped to the user's files
  std::vector<std::string> dependencies;    // canonical paths of every file the check read
  int reused_bodies = 0;     // included function bodies given as prototypes (Options::reuse_included_bodies)
  // The other input files of the run (paths as given, Options::peers included) this check read:
  // what the not-self-contained check looks at, kept in the JSON report so that report merge can
  // look across shards.
  std::vector<std::string> includes;
};

struct FileReport {
  std::string path;   // as given (folders expanded)
  Stage stage = Stage::automatic;  // resolved
  std::vector<Check> checks;
  std::vector<pp::Diagnostic> diagnostics;  // about the whole file: input errors, lint
  bool passed = false;
  bool library = false;  // under the library's shadebook/ folder: library rules
};

struct Report {
  std::vector<FileReport> files;  // in the order of the inputs, folders sorted
  int errors = 0;
  int warnings = 0;
  bool passed() const { return errors == 0; }
  std::string shard;  // a shard's share (validate --shard K/N): the JSON report's "shard" object
};

// Expands folders (recursively, sorted; .glsl .vert .frag .comp .geom .tesc .tese). Problems (no
// such path, a folder with no shader files) are appended to `errors` as diagnostics.
std::vector<std::string> collect(const std::vector<std::string>& paths, std::vector<pp::Diagnostic>& errors);

// Validates the files (not folders: call collect first). Deterministic whatever o.jobs.
Report run(const std::vector<std::string>& files, const Options& o);

// What run() does once every check has run, over the whole report: a library file that fails alone
// for a target while another file that includes it passes is "not self-contained" (a warning, an
// error with `werror`), then the tally (errors, warnings, each check's and file's verdict). It
// looks at the report only, and redoes both from scratch, so report merge calls it on the shards
// joined.
void finish(Report& r, bool werror, TargetMode targets);

// A JSON report (format_json) read back: "" in `error`, or what is wrong with it.
Report parse_json(std::string_view text, std::string& error);

// What one more file x target unit costs glslang, in the development machine's milliseconds
// (the figures run() balances its worker processes with): validate --shard's estimates.
double estimated_unit_ms(std::optional<pp::Target> t);

// `text`, which has no #version of its own, checked as a library file for `target` is: the
// preprocessor writes #version and precision, an empty main() follows, glslang compiles it (vk450:
// to SPIR-V and through the validator). `name` names it in the diagnostics.
Check check_text(const std::string& text, pp::Target target, const std::string& name);

// Report formats. Text: "file:line:col: severity: message" plus notes, one block per finding,
// then a summary line. JSON: one object. JUnit: one testcase per file and target. SARIF 2.1.0.
std::string format_text(const Report& r);
// "shadebook validate: N files, M file x target checks: P passed, F failed; ..." and a newline.
std::string format_summary(const Report& r);
std::string format_json(const Report& r);
std::string format_junit(const Report& r);
std::string format_sarif(const Report& r);
// The portability matrix (file x target -> pass / fail / not claimed) as a Markdown table.
std::string format_matrix(const Report& r, const std::string& strip_prefix = "");

// --- lint (exposed for tests) -----------------------------------------------------------------

// Names a file declares that break some GLSL version, or collide: keywords and reserved words
// of any GLSL / ESSL version, "__", "gl_"/"GL_" prefixes, and (library == true) public names
// without the sb_ / SB_ prefix. `file` names the diagnostics.
std::vector<pp::Diagnostic> lint(std::string_view text, const std::string& file, bool library);

// The targets a library file's header claims (" * targets:  gl110 gl120 ..."); nullopt if none.
std::optional<std::vector<pp::Target>> claimed_targets(std::string_view text);

// --- a synthetic include tree, for benchmarks ---------------------------------------------------

struct SyntheticTree {
  std::vector<std::pair<std::string, std::string>> files;  // relative path, contents
};
// About `count` files, 1..12 includes each, nesting up to `depth`, ~2 KB each, a guard on every
// file; deterministic for a seed. Every file compiles as a library file for every target.
SyntheticTree synthetic_tree(unsigned count = 650, unsigned depth = 8, unsigned seed = 1);
// Writes it under `dir` (created); returns an error message or "".
std::string write_tree(const SyntheticTree& t, const std::string& dir);

}  // namespace shadebook::validate
