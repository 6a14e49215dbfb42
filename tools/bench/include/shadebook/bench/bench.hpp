// shadebook/bench/bench.hpp: the benchmarks `shadebook bench` runs, each measured side by side in
// one run (ratios, medians, the machine's load) and reported as text or JSON. The program's
// cmd_bench_*.cpp parse the options and call these; each returns the program's exit status
// (0 measured and written, 1 an error, said on stderr).
#pragma once

#include <algorithm>
#include <string>
#include <thread>

namespace shadebook::bench {

// The harness per driver and engine (contexts, compile, samples per second, the library's
// lighting against the notes' formulas), then `shadebook check` cold and warm and with HLSL
// beside GLSL; with `costs_out`, the cost table `check --shard` deals its shares by.
struct CheckOptions {
  std::string format = "text", output, costs_out;
  bool quick = false;
};
int run_check(const CheckOptions& o);

// `shadebook export` of each function and --from the whole library against `shadebook include`.
struct ExportOptions {
  std::string format = "text";
  unsigned repeat = 3, sample = 0;
};
int run_export(const ExportOptions& o);

// `shadebook include` against glslc -E and glslangValidator -E over a synthetic include tree.
struct IncludeOptions {
  std::string format = "text";
  unsigned files = 650, repeat = 5, sample = 0, rounds = 200;
  bool keep = false;
};
int run_include(const IncludeOptions& o);

// `shadebook validate` against glslangValidator over the library and a synthetic tree.
struct ValidateOptions {
  std::string format = "text";
  unsigned jobs = std::max(1u, std::thread::hardware_concurrency());
  unsigned budget = 120;
  unsigned rounds = 100;
};
int run_validate(const ValidateOptions& o);

}  // namespace shadebook::bench
