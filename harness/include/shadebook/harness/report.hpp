// shadebook/harness/report.hpp: the results of a check as text, JSON, Markdown or HTML.
//
// Every format carries the same facts: the matrix of functions (one row per overload) against
// configurations (backend / driver, then target and stage), each cell the error-to-budget ratio
// (1.0 = at the edge of what the spec allows) or why there is none; with several configurations,
// every configuration side by side (per function, the worst of its targets and stages on each:
// GL, Vulkan and WebGL next to one another); then one entry per failure with its worst input in
// %a. JSON holds one record per function and configuration. The text report puts the verdict and
// what needs a look first and carries the matrix only when verbose.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "shadebook/harness/oracle.hpp"
#include "shadebook/io/known_deviations.hpp"

namespace shadebook::harness {

struct RunStats;  // runner.hpp

struct RunInfo {
  std::uint64_t seed = 0;
  std::size_t samples = 0;  // random samples per function (specials and edges come on top)
  std::string glsl_root;
  double seconds = 0;
  std::vector<std::string> notes;  // contract warnings, configurations that could not run
  // Where the time went (JSON only, as "timings"; null: not recorded): the runner's RunStats and
  // the validator's seconds before the run.
  const RunStats* timings = nullptr;
  double validate_seconds = 0;
  // A shard's share (check --shard K/N): the JSON report's "shard" object, as JSON text; "" for a
  // whole run. What report merge needs to join the shards (tools/cli/shard.hpp).
  std::string shard;
};

struct Summary {
  std::size_t cells = 0, passed = 0, failed = 0, known = 0, errors = 0, unsupported = 0;
  // Known failures (listed with a reason) do not fail the check; they are still shown.
  bool ok() const { return failed == 0 && errors == 0 && cells > unsupported; }
};

// Known failures: lines "CONFIG TARGET[/STAGE] FUNCTION-KEY  # why", each field a glob (CONFIG is
// backend/driver; TARGET alone matches every stage). Lines that do not parse are returned in `errors`.
// The list's one reader is shadebook::io's (export's banner reads it too).
using KnownFailure = io::KnownDeviation;
inline std::vector<KnownFailure> parse_known_failures(const std::string& text, std::vector<std::string>* errors = nullptr) {
  return io::parse_known_deviations(text, errors);
}
// The reason `r` is allowed to fail, or "".
std::string known_reason(const std::vector<KnownFailure>& list, const Result& r);
// Marks every failing result the list names (Result::known).
void mark_known(const std::vector<KnownFailure>& list, std::vector<Result>& results);
Summary summarize(const std::vector<Result>& results);

// The text report: the verdict, a line per configuration (the known deviations' worst ratio apart),
// the problems, the known failures with their reasons, and the 10 passing cells closest to their
// budget; with `verbose`, the whole matrix too (json, md and html always carry it).
// Why the cells of a target prove nothing of their own, or "" where they do: hlsl6.0's run the
// same HLSL text through the same glslang compile as hlsl5.0's (docs/hlsl.md). Every report
// (check's, the docs site's) marks such a column with it.
std::string unverified_reason(const std::string& target);

std::string report_text(const std::vector<Result>& results, const RunInfo& info, bool verbose = false);
std::string report_json(const std::vector<Result>& results, const RunInfo& info);
std::string report_markdown(const std::vector<Result>& results, const RunInfo& info);
std::string report_html(const std::vector<Result>& results, const RunInfo& info);

}  // namespace shadebook::harness
