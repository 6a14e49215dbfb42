// tools/cli/cmd_bench_check.cpp: the options of `shadebook bench check`; shadebook::bench measures.
#include <memory>

#include "cli_support.hpp"
#include "shadebook/bench/bench.hpp"

namespace shadebook::cli {

Runner define_bench_check(Definition& d) {
  auto o = std::make_shared<bench::CheckOptions>();
  d.usage("shadebook bench check [--format text|json] [--quick] [-o FILE] [--costs-out FILE]");
  d.description(
      "Measures the harness per driver (EGL llvmpipe and softpipe; OSMesa's context creation and\n"
      "pass-through kernel): context creation, shader compile time per kernel, samples per second through\n"
      "a pass-through kernel in each stage and through every library function, the library's lighting\n"
      "functions against the notes' formulas (and Blinn-Phong against Phong); the Vulkan (lavapipe) and\n"
      "WebGL (Chromium, SwiftShader) engines: their start, sessions, compile and first draw per kernel,\n"
      "pass-through samples per second in every stage; then runs the full default\n"
      "`shadebook check --format json` (every backend) twice, cold (Mesa's shader cache in an empty folder,\n"
      "every browser a fresh profile) then warm (the cache the cold run left), and splits its wall time\n"
      "between the harness and the drivers; then the check with --lang glsl and --lang all, cold once and\n"
      "warm three times each. Targets: >= 10 M samples/s pass-through on llvmpipe, harness overhead < 25%\n"
      "of a check, Mesa's GL share of the cold check < 90 s (issue 6), the cold check with every backend\n"
      "< 180 s (issue 14), the full check cold < 45 s and warm < 20 s (issue 15), --lang all < 1.5x\n"
      "--lang glsl (issue 13). About 25 minutes on two cores (--quick: seconds).");
  d.choice("--format", o->format, {"text", "json"}, "text|json (default text)", "format", "F");
  d.flag("--quick", o->quick, "reduced sample counts and a one-file check instead of the full one (seconds; for tests)");
  d.output(o->output, "write the report to FILE (default: standard output)");
  d.output(o->costs_out,
           "also write the cost table shadebook check --shard deals its shares by\n"
           "(each library function's compile and per-sample time, per driver;\n"
           "harness/check_costs.json is one)",
           "--costs-out");
  return [o] { return bench::run_check(*o); };
}

}  // namespace shadebook::cli
