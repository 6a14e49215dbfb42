// shadebook/bench/support.hpp: what the benchmarks share: running a program timed (wall, CPU and
// peak memory), medians, number formatting, and the machine's load.
#pragma once

#include <string>
#include <vector>

namespace shadebook::bench {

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

// Start-up, apart: each command run `rounds` times, interleaved (one run of each, then again), its
// CPU time (user + system of the process, what the machine's load inflates least) and wall time,
// medians. The floors go first: /bin/true (exec and the dynamic loader), then a minimal C++
// program built by the build with the same compiler and link options as this program (it prints
// its arguments through iostream: libstdc++ loaded and started), found beside this program.
struct StartupRow {
  std::string what;      // shown
  std::vector<std::string> argv;
  double cpu_ms = 0, wall_ms = 0;  // medians
  int failures = 0;
};
struct Startup {
  std::vector<StartupRow> rows;  // rows[0]: /bin/true, rows[1]: the C++ floor (when found), then the commands
  int rounds = 0;
  bool cxx_floor = false;          // the minimal C++ program was found
  const StartupRow* floor() const { return cxx_floor ? &rows[1] : nullptr; }
  std::string load;                // the load average after the runs
};
// `commands`: (shown, argv) to time beside the floors, in `cwd`.
Startup startup(const std::vector<std::pair<std::string, std::vector<std::string>>>& commands, int rounds,
                const std::string& cwd = "");
// The start-up rows as text lines ("  what   0.84 ms CPU  1.21 ms wall  1.05x the C++ floor") and as JSON.
std::string startup_text(const Startup& s);
std::string startup_json(const Startup& s);
// The minimal C++ program (shadebook-startup-floor beside this program), or "" when absent.
std::string cxx_floor();

}  // namespace shadebook::bench
