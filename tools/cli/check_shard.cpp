// shadebook check --shard K/N and report merge of its shards (reports.hpp, shard.hpp).
#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <tuple>

#include "reports.hpp"
#include "shadebook/harness/kernel_language.hpp"
#include "shadebook/io/atomic_file.hpp"
#include "shadebook/io/json_input.hpp"
#include "shadebook/io/text.hpp"

namespace shadebook::cli::check_shard {

using nlohmann::json;

namespace {

// When the table has no figure for a driver at all: the development machine's typical figures
// for a library function on llvmpipe (bench check: about 40 ms to compile and draw first, about
// 150 ns per sample through a batch).
constexpr double kCompileS = 0.04, kSampleS = 150e-9;

// The most results a report is taken to hold: every function x configuration x target x stage
// of a check many times the library's (the default check has 5671).
constexpr std::size_t kMaxResults = 10000000;

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2;
}

struct Cost {
  double compile = kCompileS, sample = kSampleS;
};

// The table's figures per driver, with each driver's medians for functions it does not list.
struct Table {
  std::map<std::string, std::map<std::string, Cost>> by_driver;
  std::map<std::string, Cost> medians;
  Cost lookup(const std::string& driver, const std::string& unit) const {
    auto d = by_driver.find(driver);
    if (d == by_driver.end()) d = by_driver.find("llvmpipe");  // vendor, or a driver never measured
    if (d == by_driver.end()) return {};
    auto f = d->second.find(unit);
    return f != d->second.end() ? f->second : medians.at(d->first);
  }
};

Table read_table(const json& t) {
  Table out;
  if (!t.is_object() || !t.contains("drivers") || !t["drivers"].is_object()) return out;
  // A driver timed by kernel rather than by function (bench check's engines): one figure for all.
  static const json none = json::object();
  const json& defaults = t.contains("defaults") && t["defaults"].is_object() ? t["defaults"] : none;
  for (const auto& [driver, c] : defaults.items()) {
    out.by_driver[driver];
    out.medians[driver] = Cost{c.value("compile_s", kCompileS), c.value("sample_s", kSampleS)};
  }
  for (const auto& [driver, fns] : t["drivers"].items()) {
    if (!fns.is_object()) continue;
    std::vector<double> compile, sample;
    for (const auto& [unit, c] : fns.items()) {
      Cost k{c.value("compile_s", kCompileS), c.value("sample_s", kSampleS)};
      out.by_driver[driver][unit] = k;
      compile.push_back(k.compile);
      sample.push_back(k.sample);
    }
    if (!out.medians.count(driver)) out.medians[driver] = compile.empty() ? Cost{} : Cost{median(compile), median(sample)};
  }
  return out;
}

std::string unit_of(const harness::Function& f) { return f.file + "|" + f.sig.key(); }

std::vector<pp::Target> targets_of(const harness::Function& fn, const harness::RunOptions& o) {
  std::vector<pp::Target> out;
  for (auto t : fn.contract.targets)
    if (o.targets.empty() || std::find(o.targets.begin(), o.targets.end(), t) != o.targets.end()) out.push_back(t);
  return out;
}

std::string read_text(const std::string& path) {
  std::string text;
  return io::read_file(path, text, io::limits::source).empty() ? text : std::string("(unreadable)");
}

}  // namespace

std::string default_costs_file(const std::string& glsl_root) {
  for (const char* rel : {"/../harness/check_costs.json", "/../check_costs.json"})
    if (std::ifstream(glsl_root + rel)) return glsl_root + rel;
  return "";
}

std::string plan(const shard::Spec& s, const harness::Library& lib, const harness::RunOptions& o,
                 const std::vector<harness::Config>& configs, const json& costs, const std::string& cost_source,
                 const std::string& known, bool strict, Plan& out) {
  const Table table = read_table(costs);
  std::vector<const harness::Function*> fns;
  for (const harness::Function* f : lib.functions())
    if (harness::matches(o.filters, *f)) fns.push_back(f);
  if (fns.size() < s.count)
    return "--shard " + std::to_string(s.index) + "/" + std::to_string(s.count) + ": only " + std::to_string(fns.size()) +
           " functions to share out among " + std::to_string(s.count) + " shards";
  std::vector<double> cost(fns.size(), 0.0);
  json units = json::array(), cells = json::array();
  auto wants = [&](const char* lang) { return std::find(o.langs.begin(), o.langs.end(), lang) != o.langs.end(); };
  // The other languages' rows per function: each stage its kernels have, once per column.
  std::size_t language_rows = 0;
  for (const harness::KernelLanguage& l : harness::kernel_languages())
    if (wants(std::string(l.name).c_str()))
      for (harness::Stage st : o.stages)
        language_rows += l.stage_unsupported(st).empty() ? harness::language_variants(l, o).size() : 0;
  for (std::size_t i = 0; i < fns.size(); ++i) {
    const harness::Function& f = *fns[i];
    units.push_back(unit_of(f));
    // The rows one configuration gives this function (run_config: a row for every target and
    // stage, n/a included; HLSL's per shader model): what a shard's report must hold of it.
    cells.push_back((wants("glsl") ? targets_of(f, o).size() * o.stages.size() : 0) +
                    language_rows);
    for (const auto& c : configs)
      for (pp::Target t : targets_of(f, o))
        for (harness::Stage st : o.stages) {
          if (!harness::unsupported_reason(c, t, st).empty()) continue;  // a row, no work
          const Cost k = table.lookup(c.driver, unit_of(f));
          cost[i] += k.compile + static_cast<double>(o.samples) * k.sample;
        }
  }
  const std::vector<unsigned> owner = shard::partition(cost, s.count);

  // What every shard of the run must share: everything that decides the cells and their results.
  std::string library;
  for (const auto& file : lib.files) library += file.file + "\n" + read_text(lib.root + "/" + file.file) + "\n";
  json configs_j = json::array(), targets_j = json::array(), stages_j = json::array();
  for (const auto& c : configs) configs_j.push_back(c.name());
  for (pp::Target t : o.targets) targets_j.push_back(std::string(pp::target_name(t)));
  for (harness::Stage st : o.stages) stages_j.push_back(std::string(harness::stage_name(st)));
  json run{{"seed", o.seed},
           {"samples", o.samples},
           {"configs", configs_j},
           {"targets", targets_j},
           {"stages", stages_j},
           {"filters", o.filters},
           {"known_deviations", strict ? std::string("none (--strict)") : known.empty() ? std::string("none") : io::fnv1a64(known)},
           {"library", io::fnv1a64(library)},
           {"units", units},
           {"cells", cells}};
  out.units = fns.size();
  out.only.clear();
  for (std::size_t u : shard::share(s, owner)) out.only.insert(unit_of(*fns[u]));
  out.mine = out.only.size();
  out.note = "shard " + std::to_string(s.index) + "/" + std::to_string(s.count) + ": " + std::to_string(out.mine) + " of " +
             std::to_string(out.units) + " functions; shadebook report merge joins the shards' JSON reports";
  json d = shard::describe(s, run, owner, cost, cost_source);
  d["note"] = out.note;  // in the shard's notes, which the merge leaves out
  out.shard = d.dump();
  return "";
}

int merge(const std::vector<shard::Input>& inputs, const std::string& format, const std::string& output, bool verbose) {
  const json& run = inputs.front().report["shard"]["run"];
  std::map<std::string, int> config, stage, unit;
  for (const char* k : {"configs", "stages"}) {
    if (!run.contains(k) || !run[k].is_array()) continue;
    auto& into = std::string(k) == "configs" ? config : stage;
    for (const auto& x : run[k]) into.emplace(x.get<std::string>(), static_cast<int>(into.size()));
  }
  for (const auto& u : run["units"]) unit.emplace(u.get<std::string>(), static_cast<int>(unit.size()));
  auto index = [](const std::map<std::string, int>& m, const std::string& k) {
    auto it = m.find(k);
    return it == m.end() ? -1 : it->second;
  };
  // The order of one unsharded run: configurations, then targets, stages, and functions in
  // library order (harness::run_isolated, run_config); a worker's own error row first.
  using Key = std::tuple<int, int, int, int>;
  std::vector<std::pair<Key, harness::Result>> rows;
  harness::RunInfo info;
  std::vector<std::string> notes;
  for (const auto& in : inputs) {
    const json& r = in.report;
    if (!r.contains("results") || !r["results"].is_array())
      return std::fprintf(stderr, "shadebook report merge: %s: error: no \"results\" in the report\n", in.file.c_str()), 2;
    // The units of this shard's share: each result must be one of them (or the worker's own
    // error row, which names no function), and each of them must have its results.
    std::set<int> share, failed_configs;
    std::map<std::pair<int, int>, std::size_t> seen;  // (configuration, unit) -> rows
    std::set<std::string> cells;
    for (const auto& a : r["shard"]["assigned"]) share.insert(a.get<int>());
    std::string err = io::json_input::checked(in.file, [&] {
      using io::json_input::Field;
      const Field top(r, "");
      top.at("results").each(kMaxResults, [&](const Field& j) {
        harness::Result x = harness::result_from_json(j.raw(), j.path());
        const auto t = pp::parse_target(x.target);
        Key k{index(config, x.backend + "/" + x.driver), t ? static_cast<int>(*t) : -1, index(stage, x.stage),
              x.key.empty() ? -1 : index(unit, x.file + "|" + x.key)};
        if (!x.key.empty() && std::get<0>(k) < 0)
          throw io::json_input::Invalid(j.path() + ": " + x.backend + "/" + x.driver + " is not a configuration of this run");
        if (!x.key.empty() && !cells.insert(x.backend + "/" + x.driver + "|" + x.target + "|" + x.stage + "|" + x.lang + "|" +
                                            x.file + "|" + x.key).second)
          throw io::json_input::Invalid(j.path() + ": " + x.file + "|" + x.key + " (" + x.backend + "/" + x.driver + " " + x.target +
                                        " " + x.stage + ") again");
        if (!x.key.empty() && !share.count(std::get<3>(k)))
          throw io::json_input::Invalid(j.path() + ": " + x.file + "|" + x.key + " (" + x.backend + "/" + x.driver + " " + x.target +
                                        " " + x.stage + ") is not in this shard's share");
        if (x.key.empty()) failed_configs.insert(std::get<0>(k));  // a worker's own error: its rows are not there
        else ++seen[{std::get<0>(k), std::get<3>(k)}];
        rows.emplace_back(k, std::move(x));
      });
      const std::string own = top.at("shard").string("note", "");
      if (auto ns = top.find("notes"); ns && ns->raw().is_array())
        ns->each(kMaxResults, [&](const Field& n) {
          const std::string s = n.raw().is_string() ? n.string() : n.raw().dump();
          if (s == own) return;
          if (std::find(notes.begin(), notes.end(), s) == notes.end()) notes.push_back(s);
        });
      info.seconds = std::max(info.seconds, top.number("seconds", 0.0, 0, 1e9));  // the matrix's jobs run side by side
      top.string("glsl", "");
    });
    if (!err.empty()) return std::fprintf(stderr, "shadebook report merge: %s\n", err.c_str()), 2;
    // Every configuration's rows of every function in the share, as many as the run makes (the
    // run's "cells"; a report of before they were recorded: at least one).
    const bool counted = run.contains("cells") && run["cells"].is_array() && run["cells"].size() == run["units"].size();
    for (int u : share)
      for (int c = 0; c < std::max<int>(1, static_cast<int>(config.size())); ++c) {
        if (failed_configs.count(config.empty() ? -1 : c)) continue;
        auto it = seen.find({config.empty() ? -1 : c, u});
        const std::size_t have = it == seen.end() ? 0 : it->second;
        const std::size_t want = counted ? run["cells"][static_cast<std::size_t>(u)].get<std::size_t>() : 1;
        if (counted ? have != want : have == 0) {
          std::string where;
          for (const auto& [name, i] : config)
            if (i == c) where = " on " + name;
          return std::fprintf(stderr,
                              "shadebook report merge: %s: error: %zu results for %s%s, where its share has %zu: the report is "
                              "cut short or edited\n",
                              in.file.c_str(), have, run["units"][static_cast<std::size_t>(u)].get<std::string>().c_str(),
                              where.c_str(), want),
                 2;
        }
      }
  }
  std::stable_sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<harness::Result> results;
  for (auto& [k, r] : rows) results.push_back(std::move(r));
  const json& first = inputs.front().report;
  info.seed = run.value("seed", std::uint64_t{0});
  info.samples = run.value("samples", std::size_t{0});
  info.glsl_root = first.value("glsl", "");
  info.notes = notes;
  return write_check_report(results, info, format, output, verbose, false, "report merge");
}

}  // namespace shadebook::cli::check_shard
