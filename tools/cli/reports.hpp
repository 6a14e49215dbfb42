// tools/cli/reports.hpp: what check, validate and report merge share: writing a report in the
// format asked for (one piece of code per command, used by the command and by the merge of its
// shards), and each command's side of sharding (shard.hpp has the common part).
#pragma once

#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "shadebook/harness/report.hpp"
#include "shadebook/harness/runner.hpp"
#include "shadebook/preprocess/preprocess.hpp"
#include "shadebook/validate/validate.hpp"
#include "shard.hpp"

namespace shadebook::cli {

// --- writing (cmd_check.cpp, cmd_validate.cpp) --------------------------------------------------

// The check's report in `format` (text, json, md, html; `verbose`: the text with the whole matrix)
// to `output` ("" : standard output), atomically, and the summary line on stderr when the report
// goes elsewhere (not when `quiet`); returns the exit status: 0 every cell passes, 1 not.
int write_check_report(const std::vector<harness::Result>& results, const harness::RunInfo& info, const std::string& format,
                       const std::string& output, bool verbose = false, bool quiet = false, const char* command = "check");
// validate's report in `format` (text: findings to stderr and the summary to stdout, or both to
// `output`; json, junit, sarif; md: the portability matrix, with `strip` taken off the paths);
// returns 0 passed, 1 failed, 2 the output could not be written.
int write_validate_report(const validate::Report& r, const std::string& format, const std::string& output,
                          const std::string& strip = "", const char* command = "validate");

// --- check --shard K/N (check_shard.cpp) ----------------------------------------------------------

namespace check_shard {

// The table shipped beside the library (harness/check_costs.json in the source tree,
// share/shadebook/check_costs.json installed), or "" when there is none.
std::string default_costs_file(const std::string& glsl_root);

// What shard `s` of the check runs: `only` (for RunOptions::only_units) and the "shard" object of
// its report (RunInfo::shard), and the note the shard's report carries. Units are the functions
// o.filters selects, in library order; each costs, summed over its cells (configs x targets x
// stages that can run), the table's compile time plus o.samples times its time per sample.
// `known`: the known deviations' text (and `strict`), which the shards must share. Returns "" or
// a usage error's message.
struct Plan {
  std::set<std::string> only;
  std::string shard;  // JSON
  std::string note;
  std::size_t units = 0, mine = 0;
};
std::string plan(const shard::Spec& s, const harness::Library& lib, const harness::RunOptions& o,
                 const std::vector<harness::Config>& configs, const nlohmann::json& costs, const std::string& cost_source,
                 const std::string& known, bool strict, Plan& out);

// `shadebook report merge` of check shards: the report one unsharded run gives, in `format`.
int merge(const std::vector<shard::Input>& inputs, const std::string& format, const std::string& output, bool verbose);

}  // namespace check_shard

// --- validate --shard K/N (validate_shard.cpp) -----------------------------------------------------

namespace validate_shard {

// Shard `s` of validating `files` (collect's answer) with `input_errors` (paths that were not
// there: always shard 1's). Each file costs the seconds a previous JSON report of validate
// (`costs_report`, "" for none) measured for it, else an estimate from its size and the targets
// it is checked for. Sets `mine` (this shard's files, in order), `errors_mine` (whether this shard
// reports the input errors), `o.peers` and the "shard" object (JSON), which keeps `matrix_strip`
// (the folder the portability matrix leaves off its paths) for the merge. "" or the error.
struct Plan {
  std::vector<std::string> mine;
  bool errors_mine = false;
  std::string shard;  // JSON
};
std::string plan(const shard::Spec& s, const std::vector<pp::Diagnostic>& input_errors, const std::vector<std::string>& files,
                 validate::Options& o, const std::string& costs_report, const std::string& matrix_strip, Plan& out);

// `shadebook report merge` of validate shards.
int merge(const std::vector<shard::Input>& inputs, const std::string& format, const std::string& output);

}  // namespace validate_shard

}  // namespace shadebook::cli
