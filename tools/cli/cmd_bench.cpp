// shadebook bench: benchmarks, one subcommand each.
#include "cli_support.hpp"

namespace shadebook::cli {

Runner define_bench_check(Definition& d);     // cmd_bench_check.cpp
Runner define_bench_export(Definition& d);    // cmd_bench_export.cpp
Runner define_bench_include(Definition& d);   // cmd_bench_include.cpp
Runner define_bench_validate(Definition& d);  // cmd_bench_validate.cpp

namespace {

Runner define(Definition& d) {
  d.usage("shadebook bench <benchmark> [--format text|json]");
  d.subcommand_noun("benchmark");
  d.subcommand("check", "the harness per driver: contexts, compile, samples/s, lighting vs the notes, a full check's time split",
               define_bench_check);
  d.subcommand("export", "shadebook export of each function and --from the whole library vs shadebook include of the same",
               define_bench_export);
  d.subcommand("include", "shadebook include vs glslc -E and glslangValidator -E over a synthetic tree", define_bench_include);
  d.subcommand("validate", "shadebook validate vs glslangValidator over the library and a synthetic tree", define_bench_validate);
  return nullptr;
}

Registration reg{"bench", "benchmarks: shadebook against the reference tools", define};

}  // namespace
}  // namespace shadebook::cli
