// shadebook validate --shard K/N and report merge of its shards (reports.hpp, shard.hpp).
#include <algorithm>
#include <map>

#include "reports.hpp"
#include "shadebook/io/atomic_file.hpp"
#include "shadebook/io/text.hpp"

namespace shadebook::cli::validate_shard {

using nlohmann::json;

namespace {

// The targets a file is checked for, as run() will decide, closely enough for a cost: a list or
// all of them as asked; else what a library file's header claims, one for a full shader, every
// target for a header-less library file.
std::size_t target_count(const std::string& text, const validate::Options& o, std::vector<pp::Target>& out) {
  if (o.targets == validate::TargetMode::list) {
    out = o.target_list;
    for (validate::WebTarget w : o.web_targets) out.push_back(validate::web_target_base(w));  // ANGLE: counted as its ES target
  } else if (o.targets == validate::TargetMode::all) {
    out.assign(std::begin(pp::all_targets), std::end(pp::all_targets));
    for (validate::WebTarget w : validate::all_web_targets) out.push_back(validate::web_target_base(w));
  }
  else if (auto c = validate::claimed_targets(text)) out = *c;
  else if (text.find("#version") != std::string::npos || text.find("main") != std::string::npos) out = {pp::Target::gl110};
  else out.assign(std::begin(pp::all_targets), std::end(pp::all_targets));
  return out.size();
}

// glslang's cost of a file: its targets' cost per unit (validate's own figures, measured on the
// development machine), growing with the text it reads (a library file is about 4 KiB).
double estimate(const std::string& text, const validate::Options& o) {
  std::vector<pp::Target> ts;
  target_count(text, o, ts);
  double ms = 0;
  for (pp::Target t : ts) ms += validate::estimated_unit_ms(t);
  return ms / 1e3 * (0.5 + static_cast<double>(text.size()) / 4096.0);
}

}  // namespace

std::string plan(const shard::Spec& s, const std::vector<pp::Diagnostic>& input_errors, const std::vector<std::string>& files,
                 validate::Options& o, const std::string& costs_report, const std::string& matrix_strip, Plan& out) {
  if (files.size() < s.count)
    return "--shard " + std::to_string(s.index) + "/" + std::to_string(s.count) + ": only " + std::to_string(files.size()) +
           " files to share out among " + std::to_string(s.count) + " shards";
  // Measured seconds per file from a previous report (unsharded or merged), when given.
  std::map<std::string, double> measured;
  if (!costs_report.empty()) {
    shard::Input in;
    if (std::string err = shard::read(costs_report, in); !err.empty()) return err;
    if (in.report.value("tool", "") != "shadebook validate")
      return costs_report + ": error: --costs takes a JSON report of shadebook validate, and this is one of " +
             in.report["tool"].dump();
    std::string err;
    const validate::Report r = validate::parse_json(in.report.dump(), err);
    if (!err.empty()) return costs_report + ": error: " + err;
    for (const auto& f : r.files)
      for (const auto& c : f.checks) measured[f.path] += c.seconds;
  }
  std::vector<double> cost(files.size(), 0.0), est(files.size(), 0.0);
  std::string contents;
  double m_sum = 0, e_sum = 0;
  for (std::size_t i = 0; i < files.size(); ++i) {
    std::string text;
    const bool readable = io::read_file(files[i], text, io::limits::source).empty();
    contents += files[i] + "\n" + (readable ? text : std::string("(unreadable)")) + "\n";
    est[i] = estimate(text, o);
    if (auto m = measured.find(files[i]); m != measured.end()) {
      cost[i] = m->second;
      m_sum += m->second;
      e_sum += est[i];
    } else {
      cost[i] = -1;
    }
  }
  // Files the report did not measure: their estimate, in the measured files' units.
  const double scale = m_sum > 0 && e_sum > 0 ? m_sum / e_sum : 1.0;
  for (std::size_t i = 0; i < files.size(); ++i)
    if (cost[i] < 0) cost[i] = est[i] * scale;
  const std::vector<unsigned> file_owner = shard::partition(cost, s.count);

  // Units in report order: the paths that were not there (shard 1 reports them), then the files.
  json units = json::array();
  std::vector<unsigned> owner;
  std::vector<double> unit_cost;
  for (const auto& d : input_errors) {
    units.push_back(d.file);
    owner.push_back(0);
    unit_cost.push_back(0);
  }
  for (std::size_t i = 0; i < files.size(); ++i) {
    units.push_back(files[i]);
    owner.push_back(file_owner[i]);
    unit_cost.push_back(cost[i]);
  }
  json targets = json::array();
  for (pp::Target t : o.target_list) targets.push_back(std::string(pp::target_name(t)));
  for (validate::WebTarget w : o.web_targets) targets.push_back(std::string(validate::web_target_name(w)));
  json defines = json::array();
  for (const auto& [k, v] : o.defines) defines.push_back(k + "=" + v);
  const char* mode = o.targets == validate::TargetMode::all ? "all" : o.targets == validate::TargetMode::list ? "list" : "auto";
  json run{{"targets", mode},
           {"target_list", targets},
           {"stage", std::string(validate::stage_name(o.stage))},
           {"include_dirs", o.include_dirs},
           {"defines", defines},
           {"werror", o.werror},
           {"lint", o.lint},
           {"matrix", o.matrix},
           {"matrix_strip", matrix_strip},
           {"spirv_all_functions", o.spirv_all_functions},
           {"inputs", io::fnv1a64(contents)},
           {"units", units}};
  const std::string source = costs_report.empty() ? "estimates (each file's size and targets)"
                                                   : "seconds measured in " + costs_report + " (" + std::to_string(measured.size()) +
                                                         " files; estimates for the others)";
  out.shard = shard::describe(s, run, owner, unit_cost, source).dump();
  out.errors_mine = s.index == 1;
  out.mine.clear();
  for (std::size_t i = 0; i < files.size(); ++i)
    if (file_owner[i] + 1 == s.index) out.mine.push_back(files[i]);
  o.peers = files;
  return "";
}

int merge(const std::vector<shard::Input>& inputs, const std::string& format, const std::string& output) {
  const json& run = inputs.front().report["shard"]["run"];
  const std::size_t units = run["units"].size();
  std::vector<validate::FileReport> files(units);
  for (const auto& in : inputs) {
    std::string err;
    validate::Report r = validate::parse_json(in.report.dump(), err);
    if (!err.empty()) return std::fprintf(stderr, "shadebook report merge: %s: error: %s\n", in.file.c_str(), err.c_str()), 2;
    const json& assigned = in.report["shard"]["assigned"];
    if (r.files.size() != assigned.size())
      return std::fprintf(stderr, "shadebook report merge: %s: error: %zu files in the report, and its share has %zu\n",
                          in.file.c_str(), r.files.size(), assigned.size()),
             2;
    for (std::size_t i = 0; i < r.files.size(); ++i) {
      const std::size_t u = assigned[i];
      if (r.files[i].path != run["units"][u].get<std::string>())
        return std::fprintf(stderr, "shadebook report merge: %s: error: file %zu of the report is %s, and its share says %s\n",
                            in.file.c_str(), i + 1, r.files[i].path.c_str(), run["units"][u].dump().c_str()),
               2;
      // validate checks every file it reads for at least one target, or says why it cannot.
      if (r.files[i].checks.empty() && r.files[i].diagnostics.empty())
        return std::fprintf(stderr,
                            "shadebook report merge: %s: error: file %zu of the report, %s, has neither checks nor "
                            "diagnostics: the report is cut short or edited\n",
                            in.file.c_str(), i + 1, r.files[i].path.c_str()),
               2;
      files[u] = std::move(r.files[i]);
    }
  }
  validate::Report merged;
  merged.files = std::move(files);
  // What one process sees of all the files: not-self-contained across shards, then the tally.
  const std::string mode = run.value("targets", "auto");
  validate::finish(merged, run.value("werror", false),
                   mode == "all" ? validate::TargetMode::all : mode == "list" ? validate::TargetMode::list : validate::TargetMode::automatic);
  return write_validate_report(merged, format, output, run.value("matrix_strip", ""), "report merge");
}

}  // namespace shadebook::cli::validate_shard
