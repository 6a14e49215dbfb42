// shadebook bench: benchmarks, one subcommand each, in a table.
#include <cstdio>
#include <string>

#include "command.hpp"

namespace shadebook::cli {

int bench_validate(Args args);  // cmd_bench_validate.cpp
int bench_include(Args args);   // cmd_bench_include.cpp
int bench_check(Args args);     // cmd_bench_check.cpp
int bench_export(Args args);    // cmd_bench_export.cpp

namespace {

struct Bench {
  std::string_view name;
  std::string_view summary;
  RunFn run;
};

constexpr Bench kBenches[] = {
    {"check", "the harness per driver: contexts, compile, samples/s, lighting vs the notes, a full check's time split",
     bench_check},
    {"export", "shadebook export of each function and --from the whole library vs shadebook include of the same", bench_export},
    {"include", "shadebook include vs glslc -E and glslangValidator -E over a synthetic tree", bench_include},
    {"validate", "shadebook validate vs glslangValidator over the library and a synthetic tree", bench_validate},
};

void help(std::FILE* to) {
  std::fprintf(to, "usage: shadebook bench <benchmark> [--format text|json]\n\nbenchmarks:\n");
  for (const auto& b : kBenches)
    std::fprintf(to, "  %-10.*s %.*s\n", static_cast<int>(b.name.size()), b.name.data(), static_cast<int>(b.summary.size()),
                 b.summary.data());
}

int run(Args args) {
  if (args.empty()) {
    help(stderr);
    return 2;
  }
  if (args[0] == "-h" || args[0] == "--help") {
    help(stdout);
    return 0;
  }
  for (const auto& b : kBenches)
    if (b.name == args[0]) return b.run(args.subspan(1));
  return usage_error("bench", "unknown benchmark '" + args[0] + "'");
}

Registration reg{"bench", "benchmarks: shadebook against the reference tools", run};

}  // namespace
}  // namespace shadebook::cli
