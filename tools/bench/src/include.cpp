// shadebook bench include: the preprocessor against glslc -E and glslangValidator -E.
//
// Input: the synthetic include tree of the spine issue (validate::synthetic_tree: about 650 files,
// 1-12 includes each, nesting up to 8 deep, ~2 KB per file, a guard on every file), each file
// flattened as a root. Every tool gets the same root per file:
//   #version 450
//   #extension GL_GOOGLE_include_directive : require   (glslangValidator needs it; shadebook drops it)
//   #include "synthetic/lK/fN.glsl"
// Measured in one run, each as a separate process with its output discarded:
//   shadebook include, once per file             median and mean per file, peak memory
//   glslc -E, once per file                       median and mean per file
//   glslangValidator -E, once per file            median and mean per file
//   shadebook include --out-dir, whole tree       one process, median of --repeat runs, peak memory
//   glslangValidator -E, whole tree               one invocation, median of --repeat runs
//   start-up, apart                               shadebook include of a small shader beside the floors,
//                                                 /bin/true and a minimal C++ program (bench_support.hpp)
// Ratios use medians (the machine is shared and noisy). Targets (the spine issue): once per file
// at least 20x faster than the faster per-file peer; the whole tree at least 10x faster than
// glslangValidator in one invocation; peak memory under 64 MiB. Issue 15: the start-up of
// `shadebook include` of a small shader within 1.25x the minimal C++ program's (CPU time).
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "shadebook/bench/bench.hpp"
#include "shadebook/bench/support.hpp"
#include "shadebook/io/atomic_file.hpp"
#include "shadebook/validate/validate.hpp"

namespace shadebook::bench {
namespace {

namespace fs = std::filesystem;

struct PerFile {
  explicit PerFile(std::string name) : tool(std::move(name)) {}
  std::string tool;
  std::vector<double> wall;
  long max_rss_kib = 0;
  int failures = 0;
  double median_ms() const { return median(wall) * 1e3; }
  double mean_ms() const {
    double s = 0;
    for (double w : wall) s += w;
    return wall.empty() ? 0 : s / static_cast<double>(wall.size()) * 1e3;
  }
};

struct Whole {
  explicit Whole(std::string name) : tool(std::move(name)) {}
  std::string tool;
  std::vector<double> wall;
  long max_rss_kib = 0;
  int status = 0;
  double median_s() const { return median(wall); }
};

std::string json_per_file(const PerFile& p) {
  return "{\"tool\": \"" + p.tool + "\", \"files\": " + std::to_string(p.wall.size()) +
         ", \"median_ms\": " + fixed(p.median_ms(), 4) + ", \"mean_ms\": " + fixed(p.mean_ms(), 4) +
         ", \"peak_rss_mib\": " + fixed(static_cast<double>(p.max_rss_kib) / 1024.0, 2) +
         ", \"failures\": " + std::to_string(p.failures) + "}";
}

std::string json_whole(const Whole& w) {
  return "{\"tool\": \"" + w.tool + "\", \"runs\": " + std::to_string(w.wall.size()) +
         ", \"median_s\": " + fixed(w.median_s(), 4) +
         ", \"peak_rss_mib\": " + fixed(static_cast<double>(w.max_rss_kib) / 1024.0, 2) +
         ", \"status\": " + std::to_string(w.status) + "}";
}

}  // namespace

int run_include(const IncludeOptions& o) {
  const bool json = o.format == "json";
  const unsigned files = o.files, repeat = o.repeat, sample = o.sample, rounds = o.rounds;
  const bool keep = o.keep;
  for (const char* tool : {"glslc", "glslangValidator"})
    if (!on_path(tool)) {
      std::fprintf(stderr, "shadebook bench include: error: %s not found (Debian packages glslc, glslang-tools)\n", tool);
      return 1;
    }

  const std::string scratch = scratch_dir("include");
  if (scratch.empty()) return 1;
  const std::string tree = scratch + "/tree";
  const validate::SyntheticTree t = validate::synthetic_tree(files, 8, 1);
  std::string err = validate::write_tree(t, tree);
  std::vector<std::string> roots;  // relative to scratch
  std::size_t bytes = 0;
  for (const auto& [rel, data] : t.files) {
    if (!err.empty()) break;
    bytes += data.size();
    const std::string root = "roots/" + rel;
    fs::create_directories((fs::path(scratch) / root).parent_path());
    err = io::atomic_write(scratch + "/" + root,
                           "#version 450\n#extension GL_GOOGLE_include_directive : require\n#include \"" + rel + "\"\n");
    roots.push_back(root);
  }
  if (!err.empty()) {
    std::fprintf(stderr, "shadebook bench include: error: %s\n", err.c_str());
    return 1;
  }
  const std::string exe = self_exe();
  const std::string inc = "-I" + tree;

  // Once per file.
  std::vector<std::size_t> picks;
  const std::size_t n = sample == 0 ? roots.size() : std::min<std::size_t>(sample, roots.size());
  for (std::size_t k = 0; k < n; ++k) picks.push_back(k * roots.size() / n);
  PerFile sb{"shadebook include"}, glslc{"glslc -E"}, gv{"glslangValidator -E"};
  for (std::size_t k : picks) {
    const std::string& r = roots[k];
    auto take = [&](PerFile& p, const std::vector<std::string>& argv) {
      Timed tm = run(argv, scratch);
      p.wall.push_back(tm.wall_s);
      p.max_rss_kib = std::max(p.max_rss_kib, tm.max_rss_kib);
      if (tm.status != 0) ++p.failures;
    };
    take(sb, {exe, "include", "-I", tree, r});
    take(glslc, {"glslc", "-E", "-fshader-stage=frag", inc, r});
    take(gv, {"glslangValidator", "-E", "-S", "frag", inc, r});
  }

  // The whole tree in one process.
  Whole sb_all{"shadebook include --out-dir"}, gv_all{"glslangValidator -E"};
  std::vector<std::string> sb_argv = {exe, "include", "-I", tree, "--out-dir", "out"};
  std::vector<std::string> gv_argv = {"glslangValidator", "-E", "-S", "frag", inc};
  sb_argv.insert(sb_argv.end(), roots.begin(), roots.end());
  gv_argv.insert(gv_argv.end(), roots.begin(), roots.end());
  for (unsigned k = 0; k < repeat; ++k) {
    std::error_code ec;
    fs::remove_all(fs::path(scratch) / "out", ec);
    for (auto* w : {&sb_all, &gv_all}) {
      Timed tm = run(w == &sb_all ? sb_argv : gv_argv, scratch);
      w->wall.push_back(tm.wall_s);
      w->max_rss_kib = std::max(w->max_rss_kib, tm.max_rss_kib);
      if (tm.status != 0) w->status = tm.status;
    }
  }
  // Start-up, apart: what a build system pays per file before any preprocessing.
  const std::string small = scratch + "/small.glsl";
  err = io::atomic_write(small, "#version 330\nfloat sb_benchSmall(float x) { return 2.0 * x; }\n");
  if (!err.empty()) {
    std::fprintf(stderr, "shadebook bench include: error: %s\n", err.c_str());
    return 1;
  }
  const Startup up = startup({{"shadebook include small.glsl (two lines)", {exe, "include", small}}}, static_cast<int>(rounds));
  const double up_ratio = up.floor() ? up.rows.back().cpu_ms / up.floor()->cpu_ms : 0;
  const bool up_met = up.floor() && up_ratio <= 1.25 && up.rows.back().failures == 0;

  std::error_code ec;
  if (keep) std::fprintf(stderr, "shadebook bench include: the tree is in %s\n", scratch.c_str());
  else fs::remove_all(scratch, ec);

  const double faster_peer_ms = std::min(glslc.median_ms(), gv.median_ms());
  const double per_file_ratio = faster_peer_ms / sb.median_ms();
  const double whole_ratio = gv_all.median_s() / sb_all.median_s();
  const double peak_mib = static_cast<double>(std::max(sb.max_rss_kib, sb_all.max_rss_kib)) / 1024.0;
  const bool per_file_met = per_file_ratio >= 20, whole_met = whole_ratio >= 10, memory_met = peak_mib < 64;
  const std::string load = load_average();

  std::string out;
  if (json) {
    out = "{\n  \"benchmark\": \"include\",\n  \"files\": " + std::to_string(roots.size()) +
          ",\n  \"tree_bytes\": " + std::to_string(bytes) + ",\n  \"per_file_sampled\": " + std::to_string(picks.size()) +
          ",\n  \"load_average_1min\": " + load + ",\n  \"per_file\": [\n    " + json_per_file(sb) + ",\n    " +
          json_per_file(glslc) + ",\n    " + json_per_file(gv) + "\n  ],\n  \"whole_tree\": [\n    " + json_whole(sb_all) +
          ",\n    " + json_whole(gv_all) + "\n  ],\n  \"ratios\": {\"per_file_vs_faster_peer\": " +
          fixed(per_file_ratio, 2) + ", \"whole_tree_vs_glslangValidator\": " + fixed(whole_ratio, 2) +
          "},\n  \"peak_rss_mib\": " + fixed(peak_mib, 2) + ",\n  \"targets\": {\"per_file_20x\": " +
          (per_file_met ? "true" : "false") + ", \"whole_tree_10x\": " + (whole_met ? "true" : "false") +
          ", \"memory_under_64_mib\": " + (memory_met ? "true" : "false") +
          ", \"startup_within_1_25x_cxx_floor\": " + (up_met ? "true" : "false") + "},\n  \"startup\": " +
          startup_json(up) + ",\n  \"startup_over_cxx_floor\": " + fixed(up_ratio, 3) + "\n}\n";
  } else {
    auto row = [](const std::string& what, const std::string& value) {
      std::string s = "  " + what;
      s.resize(48, ' ');
      return s + value + "\n";
    };
    out = "shadebook bench include: " + std::to_string(roots.size()) + " files (" + fixed(static_cast<double>(bytes) / 1024.0, 0) +
          " KiB), per-file runs over " + std::to_string(picks.size()) + " of them, load average " + load + "\n\n";
    out += "once per file (median / mean per file):\n";
    for (const PerFile* p : {&sb, &glslc, &gv})
      out += row(p->tool, fixed(p->median_ms(), 2) + " ms / " + fixed(p->mean_ms(), 2) + " ms" +
                              (p->failures ? "  (" + std::to_string(p->failures) + " failed)" : ""));
    out += row("ratio to the faster peer", fixed(per_file_ratio, 1) + "x  (target 20x: " +
                                              (per_file_met ? "met" : "NOT met") + ")");
    out += "\nthe whole tree in one process (median of " + std::to_string(repeat) + "):\n";
    for (const Whole* w : {&sb_all, &gv_all})
      out += row(w->tool, fixed(w->median_s() * 1e3, 1) + " ms" +
                              (w->status ? "  (exit " + std::to_string(w->status) + ")" : ""));
    out += row("ratio", fixed(whole_ratio, 1) + "x  (target 10x: " + (whole_met ? "met" : "NOT met") + ")");
    out += "\n" + row("peak memory of shadebook", fixed(peak_mib, 1) + " MiB  (target < 64 MiB: " +
                                                   (memory_met ? "met" : "NOT met") + ")");
    out += "\n" + startup_text(up);
    out += row("start-up of include vs the C++ floor", up.floor() ? fixed(up_ratio, 2) + "x CPU  (target <= 1.25x: " +
                                                             std::string(up_met ? "met" : "NOT met") + ")"
                                                       : std::string("no C++ floor beside the program"));
  }
  std::fputs(out.c_str(), stdout);
  return sb.failures || sb_all.status ? 1 : 0;
}

}  // namespace shadebook::bench
