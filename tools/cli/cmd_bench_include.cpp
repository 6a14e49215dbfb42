// tools/cli/cmd_bench_include.cpp: the options of `shadebook bench include`; shadebook::bench measures.
#include <memory>

#include "cli_support.hpp"
#include "shadebook/bench/bench.hpp"

namespace shadebook::cli {

Runner define_bench_include(Definition& d) {
  auto o = std::make_shared<bench::IncludeOptions>();
  d.usage("shadebook bench include [--format text|json] [--files N] [--sample N] [--repeat R]\n"
          "                               [--startup-rounds S] [--keep]");
  d.description(
      "Flattens every file of a synthetic include tree (N files, default 650) as a root with\n"
      "shadebook include, glslc -E and glslangValidator -E, once per file (--sample N: only N of the\n"
      "files, evenly spaced, for the per-file runs), and the whole tree in one process (R runs,\n"
      "default 5); prints medians, ratios and peak memory. Start-up apart: shadebook include of a small\n"
      "shader beside /bin/true and a minimal C++ program, S interleaved runs each (default 200), CPU\n"
      "and wall medians. --keep leaves the tree in $TMPDIR (else /tmp) and says where.");
  d.choice("--format", o->format, {"text", "json"}, "text|json (default text)", "format", "F");
  d.number("--files", o->files, 1, 100000, "N", "files in the synthetic tree (default 650)");
  d.number("--sample", o->sample, 1, 100000, "N", "time only N of the files, evenly spaced, once per file");
  d.number("--repeat", o->repeat, 1, 1000, "R", "runs of the whole tree in one process (default 5)");
  d.number("--startup-rounds", o->rounds, 1, 100000, "S", "interleaved runs of each start-up row (default 200)");
  d.flag("--keep", o->keep, "leave the tree and say where");
  return [o] { return bench::run_include(*o); };
}

}  // namespace shadebook::cli
