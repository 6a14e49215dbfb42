// shadebook bench export: shadebook export against shadebook include of the same input, side by
// side in one run, each a process of its own with its output discarded:
//   per function   `shadebook export SIGNATURE` of every public function (a paste-ready block: the
//                  call graphs of all seven targets) against `shadebook include FILE` of its file
//   --from         `shadebook export --from SHADER` on a shader that includes the whole library
//                  (shadebook.glsl) and calls a function of each family, against `shadebook
//                  include SHADER`
// Both with the index of glslang's answers that the build records (the default) and without it
// (SHADEBOOK_EXPORT_INDEX=none: glslang asked every time, the cold case). Medians of wall and CPU
// time (user + system: the load on a shared machine inflates wall time more), and each series' first
// run (the one that may find the program and the files outside the page cache). Targets (issue 12):
// one function's export under 2x the include of its file; --from on the whole library under 3x.
// HLSL (issue 13): `export --lang hlsl SIGNATURE` of every function beside its GLSL export, and the
// whole library (every public function and struct, 'sb_*') in both; target: one function's HLSL
// export under 3x its GLSL export. WGSL: `export --lang wgsl SIGNATURE` of every function beside
// its GLSL export in the same run; target: under 1.5x.
#include <algorithm>
#include <memory>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "shadebook/bench/bench.hpp"
#include "shadebook/bench/support.hpp"
#include "shadebook/export/export.hpp"
#include "shadebook/io/atomic_file.hpp"
#include "shadebook/preprocess/preprocess.hpp"

namespace shadebook::bench {
namespace {

struct Side {
  std::vector<double> wall, cpu;
  int failures = 0;
  void add(const Timed& t) {
    wall.push_back(t.wall_s);
    cpu.push_back(t.cpu_s);
    if (t.status != 0) ++failures;
  }
  double wall_ms() const { return median(wall) * 1e3; }
  double cpu_ms() const { return median(cpu) * 1e3; }
  // The first run of the series: the only one that may find the program and the library's files
  // outside the page cache (the bench does not drop the system's caches).
  double first_wall_ms() const { return wall.empty() ? 0 : wall.front() * 1e3; }
};

Timed timed(const std::vector<std::string>& argv, const std::string& cwd, bool cold) {
  if (cold) ::setenv("SHADEBOOK_EXPORT_INDEX", "none", 1);
  Timed t = run(argv, cwd);
  if (cold) ::unsetenv("SHADEBOOK_EXPORT_INDEX");
  return t;
}

// A shader that includes the whole library and calls a function of each family.
constexpr const char* kWholeLibrary = R"(#version 330 core
#include "shadebook.glsl"
in vec3 vNormal;
in vec3 vPosition;
in vec2 vUv;
uniform sb_Light uLight;
uniform sb_Material uMaterial;
uniform vec4 uOrientation;
out vec4 color;
void main() {
    vec3 N = sb_quatRotate(uOrientation, sb_safeNormalize(vNormal, vec3(0.0, 0.0, 1.0)));
    vec4 lit = sb_blinnPhongShade(uLight, uMaterial, vec4(0.1), vPosition, N);
    vec3 T = sb_tangentCentral(vPosition, N);
    float s = sb_smoothstep(0.0, 1.0, vUv.x) * sb_catmullRom(0.0, 0.2, 0.8, 1.0, vUv.y);
    color = vec4(lit.rgb * s + sb_lerp(vec3(0.0), T, SB_EPSILON), lit.a);
}
)";

}  // namespace

int run_export(const ExportOptions& opt) {
  const bool json = opt.format == "json";
  const unsigned repeat = opt.repeat, sample = opt.sample;
  const std::string glsl = pp::library_glsl_dir();
  std::string err;
  auto lib = exporter::Library::open(glsl, &err);
  if (!lib) {
    std::fprintf(stderr, "shadebook bench export: error: %s\n", err.c_str());
    return 1;
  }
  std::vector<const exporter::LibraryFunction*> fns;
  for (const auto& f : lib->functions())
    if (f.is_public) fns.push_back(&f);
  std::vector<const exporter::LibraryFunction*> picks;
  const std::size_t n = sample == 0 ? fns.size() : std::min<std::size_t>(sample, fns.size());
  for (std::size_t k = 0; k < n; ++k) picks.push_back(fns[k * fns.size() / n]);
  const std::string scratch = scratch_dir("export");
  if (scratch.empty()) return 1;
  if (std::string w = io::atomic_write(scratch + "/empty.frag", "#version 330 core\nvoid main() {}\n"); !w.empty()) {
    std::fprintf(stderr, "shadebook bench export: error: %s\n", w.c_str());
    return 1;
  }
  if (std::string w = io::atomic_write(scratch + "/whole.frag", kWholeLibrary); !w.empty()) {
    std::fprintf(stderr, "shadebook bench export: error: %s\n", w.c_str());
    return 1;
  }
  const std::string exe = self_exe();
  const std::string load_start = load_average();

  // Per function, interleaved: export (index), include of its file, export (cold).
  Side fn_export, fn_include, fn_cold, fn_hlsl, fn_hlsl_cold, fn_wgsl;
  std::vector<double> ratios, hlsl_ratios, wgsl_ratios;
  for (const auto* f : picks) {
    Timed e = timed({exe, "export", f->signature}, scratch, false);
    Timed i = timed({exe, "include", f->file->path}, scratch, false);
    Timed c = timed({exe, "export", f->signature}, scratch, true);
    Timed h = timed({exe, "export", "--lang", "hlsl", f->signature}, scratch, false);
    fn_export.add(e);
    fn_include.add(i);
    fn_cold.add(c);
    fn_hlsl.add(h);
    fn_hlsl_cold.add(timed({exe, "export", "--lang", "hlsl", f->signature}, scratch, true));
    if (i.cpu_s > 0) ratios.push_back(e.wall_s / i.wall_s);
    if (e.wall_s > 0) hlsl_ratios.push_back(h.wall_s / e.wall_s);
    bench::Timed w = timed({exe, "export", "--lang", "wgsl", f->signature}, scratch, false);
    fn_wgsl.add(w);
    if (e.wall_s > 0) wgsl_ratios.push_back(w.wall_s / e.wall_s);
  }
  // The whole library in each language: every public function and struct.
  Side lib_glsl, lib_hlsl;
  for (unsigned k = 0; k < repeat; ++k) {
    lib_glsl.add(timed({exe, "export", "sb_*"}, scratch, false));
    lib_hlsl.add(timed({exe, "export", "--lang", "hlsl", "sb_*"}, scratch, false));
  }
  // --from on the whole library; and glslang's floor: a shader that is only main(), compiled in
  // one process (shadebook validate), which pays glslang's built-in tables for the target as
  // --from must to compile the user's shader.
  Side from_export, from_include, from_cold, floor;
  for (unsigned k = 0; k < repeat; ++k) {
    from_export.add(timed({exe, "export", "--from", "whole.frag"}, scratch, false));
    from_include.add(timed({exe, "include", "whole.frag"}, scratch, false));
    from_cold.add(timed({exe, "export", "--from", "whole.frag"}, scratch, true));
    floor.add(timed({exe, "validate", "--no-lint", "--targets", "gl330", "empty.frag"}, scratch, false));
  }
  const std::string load_end = load_average();
  std::system(("rm -rf '" + scratch + "'").c_str());

  const double fn_ratio = fn_export.wall_ms() / fn_include.wall_ms();
  const double fn_ratio_cpu = fn_export.cpu_ms() / std::max(1e-3, fn_include.cpu_ms());
  const double from_ratio = from_export.wall_ms() / from_include.wall_ms();
  const double from_ratio_cpu = from_export.cpu_ms() / std::max(1e-3, from_include.cpu_ms());
  const bool fn_met = fn_ratio < 2, from_met = from_ratio < 3;
  const double hlsl_ratio = fn_hlsl.wall_ms() / fn_export.wall_ms();
  const double hlsl_ratio_cpu = fn_hlsl.cpu_ms() / std::max(1e-3, fn_export.cpu_ms());
  const double lib_ratio = lib_hlsl.wall_ms() / std::max(1e-3, lib_glsl.wall_ms());
  const bool hlsl_met = hlsl_ratio < 3;
  const double wgsl_ratio = fn_wgsl.wall_ms() / fn_export.wall_ms();
  const double wgsl_ratio_cpu = fn_wgsl.cpu_ms() / std::max(1e-3, fn_export.cpu_ms());
  const bool wgsl_met = wgsl_ratio < 1.5;
  std::string out;
  if (json) {
    auto side = [](const Side& s) {
      return "{\"median_wall_ms\": " + fixed(s.wall_ms(), 3) + ", \"median_cpu_ms\": " + fixed(s.cpu_ms(), 3) +
             ", \"first_run_wall_ms\": " + fixed(s.first_wall_ms(), 3) + ", \"runs\": " +
             std::to_string(s.wall.size()) + ", \"failures\": " + std::to_string(s.failures) + "}";
    };
    out = "{\n  \"benchmark\": \"export\",\n  \"functions\": " + std::to_string(picks.size()) +
          ",\n  \"load_average_1min\": {\"start\": " + load_start + ", \"end\": " + load_end + "}" +
          ",\n  \"per_function\": {\"export\": " + side(fn_export) + ", \"include\": " + side(fn_include) +
          ", \"export_cold\": " + side(fn_cold) + ", \"ratio_wall\": " + fixed(fn_ratio, 3) +
          ", \"ratio_cpu\": " + fixed(fn_ratio_cpu, 3) + ", \"median_per_function_ratio\": " +
          fixed(median(ratios), 3) + "},\n  \"from_whole_library\": {\"export\": " + side(from_export) +
          ", \"include\": " + side(from_include) + ", \"export_cold\": " + side(from_cold) +
          ", \"glslang_floor\": " + side(floor) + ", \"floor_vs_include_cpu\": " +
          fixed(floor.cpu_ms() / std::max(1e-3, from_include.cpu_ms()), 3) +
          ", \"ratio_wall\": " + fixed(from_ratio, 3) + ", \"ratio_cpu\": " + fixed(from_ratio_cpu, 3) +
          "},\n  \"hlsl\": {\"per_function\": {\"hlsl\": " + side(fn_hlsl) + ", \"glsl\": " + side(fn_export) +
          ", \"ratio_wall\": " + fixed(hlsl_ratio, 3) + ", \"ratio_cpu\": " + fixed(hlsl_ratio_cpu, 3) +
          ", \"median_per_function_ratio\": " + fixed(median(hlsl_ratios), 3) +
          ", \"hlsl_cold\": " + side(fn_hlsl_cold) + ", \"glsl_cold\": " + side(fn_cold) +
          ", \"ratio_cold_wall\": " + fixed(fn_hlsl_cold.wall_ms() / std::max(1e-3, fn_cold.wall_ms()), 3) +
          "}, \"whole_library\": {\"hlsl\": " + side(lib_hlsl) + ", \"glsl\": " + side(lib_glsl) +
          ", \"ratio_wall\": " + fixed(lib_ratio, 3) + "}}" +
          ",\n  \"wgsl\": {\"per_function\": {\"wgsl\": " + side(fn_wgsl) + ", \"glsl\": " + side(fn_export) +
          ", \"ratio_wall\": " + fixed(wgsl_ratio, 3) + ", \"ratio_cpu\": " + fixed(wgsl_ratio_cpu, 3) +
          ", \"median_per_function_ratio\": " + fixed(median(wgsl_ratios), 3) + "}}" +
          ",\n  \"targets\": {\"function_under_2x_include\": " + (fn_met ? "true" : "false") +
          ", \"from_under_3x_include\": " + (from_met ? "true" : "false") +
          ", \"hlsl_function_under_3x_glsl\": " + (hlsl_met ? "true" : "false") +
          ", \"wgsl_function_under_1_5x_glsl\": " + (wgsl_met ? "true" : "false") + "}\n}\n";
  } else {
    auto row = [](const std::string& what, const Side& s) {
      std::string r = "  " + what;
      r.resize(std::max<std::size_t>(r.size() + 1, 52), ' ');
      return r + fixed(s.wall_ms(), 2) + " ms wall, " + fixed(s.cpu_ms(), 2) + " ms CPU; first run " +
             fixed(s.first_wall_ms(), 2) + " ms wall" +
             (s.failures ? "  (" + std::to_string(s.failures) + " failed)" : "") + "\n";
    };
    out = "shadebook bench export: " + std::to_string(picks.size()) + " public functions, --from on the whole library " +
          std::to_string(repeat) + " times; load average " + load_start + " at start, " + load_end + " at the end\n\n";
    out += "one function (medians over the functions, each run in its own process):\n";
    out += row("shadebook export SIGNATURE", fn_export);
    out += row("shadebook include FILE (its file)", fn_include);
    out += row("shadebook export SIGNATURE, no index (cold)", fn_cold);
    out += "  ratio " + fixed(fn_ratio, 2) + "x wall (" + fixed(fn_ratio_cpu, 2) + "x CPU; median of the per-function ratios " +
           fixed(median(ratios), 2) + "x)  target < 2x: " + (fn_met ? "met" : "NOT met") + "\n\n";
    out += "--from on a shader that includes shadebook.glsl (medians):\n";
    out += row("shadebook export --from SHADER", from_export);
    out += row("shadebook include SHADER", from_include);
    out += row("shadebook export --from SHADER, no index (cold)", from_cold);
    out += row("floor: glslang on a shader that is only main()", floor);
    out += "  ratio " + fixed(from_ratio, 2) + "x wall (" + fixed(from_ratio_cpu, 2) +
           "x CPU)  target < 3x: " + (from_met ? "met" : "NOT met") + "; glslang's floor alone is " +
           fixed(floor.cpu_ms() / std::max(1e-3, from_include.cpu_ms()), 2) + "x the include (CPU)\n\n";
    out += "HLSL (medians):\n";
    out += row("shadebook export --lang hlsl SIGNATURE", fn_hlsl);
    out += row("shadebook export SIGNATURE (GLSL)", fn_export);
    out += "  ratio " + fixed(hlsl_ratio, 2) + "x wall (" + fixed(hlsl_ratio_cpu, 2) +
           "x CPU; median of the per-function ratios " + fixed(median(hlsl_ratios), 2) +
           "x)  target < 3x: " + (hlsl_met ? "met" : "NOT met") + "\n";
    out += row("shadebook export --lang hlsl SIGNATURE, no index (cold)", fn_hlsl_cold);
    out += row("shadebook export SIGNATURE, no index (cold)", fn_cold);
    out += "  ratio " + fixed(fn_hlsl_cold.wall_ms() / std::max(1e-3, fn_cold.wall_ms()), 2) + "x wall (cold)\n";
    out += row("shadebook export --lang hlsl 'sb_*' (the library)", lib_hlsl);
    out += row("shadebook export 'sb_*' (GLSL)", lib_glsl);
    out += "  ratio " + fixed(lib_ratio, 2) + "x wall\n";
    out += row("shadebook export --lang wgsl SIGNATURE", fn_wgsl);
    out += "  ratio " + fixed(wgsl_ratio, 2) + "x wall (" + fixed(wgsl_ratio_cpu, 2) +
           "x CPU; median of the per-function ratios " + fixed(median(wgsl_ratios), 2) +
           "x) against the GLSL export above  target < 1.5x: " + (wgsl_met ? "met" : "NOT met") + "\n";
  }
  std::fputs(out.c_str(), stdout);
  return fn_export.failures || fn_include.failures || from_export.failures || from_include.failures || fn_hlsl.failures || fn_hlsl_cold.failures ||
                 lib_hlsl.failures || fn_wgsl.failures
             ? 1
             : 0;
}

}  // namespace shadebook::bench
