// tools/cli/cmd_bench_export.cpp: the options of `shadebook bench export`; shadebook::bench measures.
#include <memory>

#include "cli_support.hpp"
#include "shadebook/bench/bench.hpp"

namespace shadebook::cli {

Runner define_bench_export(Definition& d) {
  auto o = std::make_shared<bench::ExportOptions>();
  d.usage("shadebook bench export [--format text|json] [--sample N] [--repeat R]");
  d.description(
      "Times `shadebook export SIGNATURE` of every public function (--sample N: N of them, evenly\n"
      "spaced) against `shadebook include` of its file, and `export --from` on a shader including the\n"
      "whole library against `include` of that shader (R runs, default 3), each in its own process,\n"
      "with the build's index of glslang's answers and without it (cold), and glslang's floor (a shader\n"
      "that is only main()); `export --lang hlsl SIGNATURE` of each beside its GLSL export (with the\n"
      "index and without), and the whole library ('sb_*', R runs) in both languages; `export --lang\n"
      "wgsl SIGNATURE` of each beside its GLSL export; medians of wall\n"
      "and CPU time, and each series' first run (the one that may find the program and the library\n"
      "outside the page cache).");
  d.choice("--format", o->format, {"text", "json"}, "text|json (default text)", "format", "F");
  d.number("--sample", o->sample, 1, 100000, "N", "time only N of the public functions, evenly spaced");
  d.number("--repeat", o->repeat, 1, 1000, "R", "runs of --from and of 'sb_*' on the whole library (default 3)");
  return [o] { return bench::run_export(*o); };
}

}  // namespace shadebook::cli
