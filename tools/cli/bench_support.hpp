// tools/cli/bench_support.hpp: what the benchmarks share: running a program timed (wall, CPU and
// peak memory), medians, number formatting, and the machine's load.
#pragma once

#include <string>
#include <vector>

namespace shadebook::cli::bench {

struct Timed {
  double wall_s = 0;
  double cpu_s = 0;           // user + system
  long max_rss_kib = 0;       // peak resident memory
  int status = -1;            // exit status; -1 when it did not run or was killed
};

// Runs argv directly (no shell: command lines can exceed a shell's limits) in `cwd` (or the
// current folder), output discarded.
Timed run(const std::vector<std::string>& argv, const std::string& cwd = "");

double median(std::vector<double> v);
std::string fixed(double v, int decimals = 3);
std::string self_exe();            // this program, for timing it as a separate process
std::string load_average();        // 1-minute load, "?" when unknown
bool on_path(const std::string& program);
// A fresh folder "$TMPDIR/shadebook-bench-<what>-XXXXXX" (/tmp without TMPDIR) for a benchmark's files; "" if it cannot be
// made, after printing "shadebook bench <what>: error: cannot create a scratch folder".
std::string scratch_dir(const std::string& what);

}  // namespace shadebook::cli::bench
