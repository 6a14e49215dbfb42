// tools/cli/cmd_bench_validate.cpp: the options of `shadebook bench validate`; shadebook::bench measures.
#include <memory>

#include "cli_support.hpp"
#include "shadebook/bench/bench.hpp"

namespace shadebook::cli {

Runner define_bench_validate(Definition& d) {
  auto o = std::make_shared<bench::ValidateOptions>();
  d.usage("shadebook bench validate [--format text|json] [-j N] [--budget SECONDS] [--startup-rounds S]");
  d.description(
      "Times shadebook validate over the library and a synthetic include tree, all targets, against\n"
      "glslangValidator once per file and target (sampled and scaled past --budget, default 120 s)\n"
      "and glslangValidator -t over all GL-target units in one invocation. Start-up apart: shadebook\n"
      "validate --help and one small file for one target, beside /bin/true and a minimal C++ program,\n"
      "S interleaved runs each (default 100), CPU and wall medians.");
  d.choice("--format", o->format, {"text", "json"}, "text|json (default text)", "format", "F");
  d.jobs(o->jobs, 1, 1024, "threads of shadebook validate (default: the number of cores)", "the number of threads");
  d.number("--budget", o->budget, 1, 86400, "SECONDS",
           "time glslangValidator once per file and target for about this long, then\n"
           "sample and scale (default 120)");
  d.number("--startup-rounds", o->rounds, 1, 100000, "S", "interleaved runs of each start-up row (default 100)");
  return [o] { return bench::run_validate(*o); };
}

}  // namespace shadebook::cli
