#include "shard.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <numeric>

#include "shadebook/io/atomic_file.hpp"
#include "shadebook/io/json_input.hpp"
#include "shadebook/io/text.hpp"

namespace shadebook::cli::shard {

using nlohmann::json;

namespace {

// A whole number in [lo, hi] written in decimal, nothing else.
std::optional<unsigned> whole(const std::string& s, unsigned lo, unsigned hi) {
  if (s.empty() || s.size() > 9 || !std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return std::nullopt;
  const unsigned long v = std::stoul(s);
  if (v < lo || v > hi) return std::nullopt;
  return static_cast<unsigned>(v);
}

std::string shown(const json& shard) {
  return std::to_string(shard.value("index", 0u)) + "/" + std::to_string(shard.value("count", 0u));
}

// Where `a` and `b` (two "run" objects) first differ, in words ("seed" is 1 here and 2 there).
std::string first_difference(const json& here, const json& there) {
  for (const auto& [k, v] : here.items()) {
    if (!there.contains(k)) return "\"" + k + "\" is only here";
    if (v == there[k] || k == "partition") continue;  // the partition follows from the rest: last
    if (k == "units") {
      const json &a = v, &b = there[k];
      for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i)
        if (a[i] != b[i]) return "unit " + std::to_string(i + 1) + " is " + a[i].dump() + " here and " + b[i].dump() + " there";
      return std::to_string(a.size()) + " units here and " + std::to_string(b.size()) + " there";
    }
    std::string a = v.dump(), b = there[k].dump();
    if (a.size() > 80) a = a.substr(0, 77) + "...";
    if (b.size() > 80) b = b.substr(0, 77) + "...";
    return "\"" + k + "\" is " + a + " here and " + b + " there";
  }
  for (const auto& [k, v] : there.items())
    if (!here.contains(k)) return "\"" + k + "\" is only there";
  if (here.value("partition", "") != there.value("partition", ""))
    return "the units are shared out differently (the shards had different cost tables)";
  return "";
}

// The shard object's fields, as describe() writes them: whatever the rest of the merge reads of
// it is one of these, of the type and in the range checked here.
void check_shard_object(const io::json_input::Field& s, const std::string& tool) {
  s.at("index").whole(1, kMaxShards);
  s.at("count").whole(1, kMaxShards);
  const io::json_input::Field run = s.at("run");
  const std::size_t units = run.at("units").each(kMaxUnits, [](const io::json_input::Field& u) { u.string(); });
  run.string("partition", "");
  if (auto c = run.find("cells")) c->each(units, [](const io::json_input::Field& x) { x.whole(0, kMaxUnits); });
  for (const char* k : {"configs", "stages"})
    if (auto f = run.find(k)) f->each(kMaxUnits, [](const io::json_input::Field& x) { x.string(); });
  run.whole("seed", 0, 0, UINT64_MAX);
  run.whole("samples", 0, 0, UINT64_MAX);
  // validate's run says "auto", "all" or "list" (its target_list the list); check's lists them.
  if (auto t = run.find("targets")) {
    if (tool == "shadebook validate") t->string();
    else t->each(kMaxUnits, [](const io::json_input::Field& x) { x.string(); });
  }
  if (auto t = run.find("target_list")) t->each(kMaxUnits, [](const io::json_input::Field& x) { x.string(); });
  run.string("matrix_strip", "");
  run.boolean("werror", false);
  s.at("assigned").each(units, [&](const io::json_input::Field& a) { a.whole(0, units == 0 ? 0 : units - 1); });
  s.string("note", "");
}

}  // namespace

std::optional<Spec> parse(const std::string& text, std::string& error) {
  const auto slash = text.find('/');
  if (slash == std::string::npos || text.find('/', slash + 1) != std::string::npos) {
    error = "'" + text + "' is not K/N (this shard's number K of N shards, as in 2/3)";
    return std::nullopt;
  }
  const std::string k = text.substr(0, slash), n = text.substr(slash + 1);
  const auto count = whole(n, 1, kMaxShards);
  if (!count) {
    error = "'" + text + "': N must be a whole number from 1 to " + std::to_string(kMaxShards) + ", not '" + n + "'";
    return std::nullopt;
  }
  const auto index = whole(k, 1, *count);
  if (!index) {
    error = "'" + text + "': K must be a whole number from 1 to " + std::to_string(*count) + ", not '" + k + "'";
    return std::nullopt;
  }
  return Spec{*index, *count};
}

std::vector<unsigned> partition(const std::vector<double>& costs, unsigned n) {
  std::vector<std::size_t> order(costs.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return costs[a] > costs[b]; });
  std::vector<double> load(std::max(1u, n), 0.0);
  std::vector<std::size_t> units(load.size(), 0);
  std::vector<unsigned> owner(costs.size(), 0);
  for (std::size_t u : order) {
    unsigned best = 0;
    for (unsigned s = 1; s < load.size(); ++s)
      if (load[s] < load[best] || (load[s] == load[best] && units[s] < units[best])) best = s;
    owner[u] = best;
    load[best] += std::max(0.0, costs[u]);
    ++units[best];
  }
  return owner;
}

std::vector<std::size_t> share(const Spec& s, const std::vector<unsigned>& owner) {
  std::vector<std::size_t> out;
  for (std::size_t u = 0; u < owner.size(); ++u)
    if (owner[u] + 1 == s.index) out.push_back(u);
  return out;
}

json describe(const Spec& s, const json& run, const std::vector<unsigned>& owner, const std::vector<double>& costs,
              const std::string& cost_source) {
  json r = run;
  std::string owners;
  for (unsigned o : owner) owners += std::to_string(o) + ",";
  r["partition"] = io::fnv1a64(owners);
  std::vector<double> load(s.count, 0.0);
  for (std::size_t u = 0; u < owner.size(); ++u) load[owner[u]] += costs[u];
  json assigned = json::array();
  for (std::size_t u : share(s, owner)) assigned.push_back(u);
  const double total = std::accumulate(load.begin(), load.end(), 0.0);
  return json{{"index", s.index},
              {"count", s.count},
              {"run", r},
              {"assigned", assigned},
              {"cost", {{"source", cost_source},
                        {"unit", "estimated seconds"},
                        {"this_shard", load[s.index - 1]},
                        {"largest_shard", *std::max_element(load.begin(), load.end())},
                        {"total", total}}}};
}

namespace {

std::string is_report(const Input& in) {
  if (!in.report.is_object() || !in.report.contains("tool") || !in.report["tool"].is_string())
    return in.file + ": error: not a shadebook JSON report (no \"tool\"): write the shards with --format json";
  return "";
}

}  // namespace

std::string read(const std::string& file, Input& into) {
  into.file = file;
  if (std::string err = io::json_input::read(file, io::limits::report, into.report, "not a JSON report"); !err.empty()) return err;
  return is_report(into);
}

std::string parse_report(std::string_view text, const std::string& file, Input& into) {
  into.file = file;
  if (std::string err = io::json_input::parse(text, file, into.report, "not a JSON report"); !err.empty()) return err;
  return is_report(into);
}

std::string check_set(const std::vector<Input>& inputs) {
  if (inputs.empty()) return "error: no shard reports to merge";
  for (const auto& in : inputs) {
    const json& r = in.report;
    if (!r.contains("shard") || !r["shard"].is_object())
      return in.file + ": error: not a shard's report (no \"shard\" object): the shards are run with --shard K/N";
    const json& s = r["shard"];
    if (!s.contains("index") || !s.contains("count") || !s.contains("run") || !s["run"].is_object() ||
        !s["run"].contains("units") || !s.contains("assigned"))
      return in.file + ": error: the \"shard\" object lacks index, count, run, run.units or assigned";
    // What the file could honestly hold: N as --shard takes it, units the run's names.
    if (std::string err = io::json_input::checked(in.file, [&] { check_shard_object(io::json_input::Field(s, "shard"), r["tool"].get<std::string>()); });
        !err.empty())
      return err;
    const unsigned k = s["index"], n = s["count"];
    if (k > n) return in.file + ": error: shard " + shown(s) + ": K must be from 1 to N";
  }
  const Input& first = inputs.front();
  const json& s0 = first.report["shard"];
  const std::size_t units = s0["run"]["units"].size();
  std::vector<const Input*> by_index(s0["count"].get<unsigned>() + 1, nullptr);
  std::vector<const Input*> owner(units, nullptr);
  for (const auto& in : inputs) {
    const json& s = in.report["shard"];
    if (in.report["tool"] != first.report["tool"])
      return in.file + ": error: a report of " + in.report["tool"].get<std::string>() + ", but " + first.file + " is one of " +
             first.report["tool"].get<std::string>();
    if (s["count"] != s0["count"])
      return in.file + ": error: shard " + shown(s) + " of a run split " + std::to_string(s["count"].get<unsigned>()) +
             " ways, but " + first.file + " is shard " + shown(s0);
    if (std::string d = first_difference(s["run"], s0["run"]); !d.empty())
      return in.file + ": error: not a shard of the same run as " + first.file + ": " + d;
    const unsigned k = s["index"];
    if (by_index[k]) return in.file + ": error: shard " + shown(s) + " again (" + by_index[k]->file + " is shard " + shown(s) + ")";
    by_index[k] = &in;
    for (const auto& a : s["assigned"]) {
      if (!a.is_number_unsigned() || a.get<std::size_t>() >= units)
        return in.file + ": error: the share names unit " + a.dump() + ", and the run has " + std::to_string(units);
      const std::size_t u = a;
      if (owner[u])
        return in.file + ": error: " + s0["run"]["units"][u].dump() + " is in the share of " + owner[u]->file + " too";
      owner[u] = &in;
    }
  }
  std::string missing;
  for (std::size_t k = 1; k < by_index.size(); ++k)
    if (!by_index[k]) missing += (missing.empty() ? "" : ", ") + std::to_string(k) + "/" + std::to_string(by_index.size() - 1);
  if (!missing.empty()) {
    std::string given;
    for (const auto& in : inputs) given += (given.empty() ? "" : ", ") + in.file + " (" + shown(in.report["shard"]) + ")";
    return "error: shard" + std::string(missing.find(',') != std::string::npos ? "s " : " ") + missing +
           " missing; given: " + given;
  }
  for (std::size_t u = 0; u < units; ++u)
    if (!owner[u]) return "error: " + s0["run"]["units"][u].dump() + " is in no shard's share";
  return "";
}

std::string read_costs(const std::string& file, json& table) {
  std::string text;
  if (std::string err = io::read_file(file, text, io::limits::cost_table); !err.empty()) return file + ": error: cannot read: " + err;
  return parse_costs(text, file, table);
}

std::string parse_costs(std::string_view text, const std::string& file, json& table) {
  json t;
  if (std::string err = io::json_input::parse(text, file, t, "not a JSON report"); !err.empty()) return err;
  if (!t.is_object() || !t.contains("format") || t["format"] != "shadebook check costs" || !t.contains("drivers") ||
      !t["drivers"].is_object())
    return file + ": error: not a cost table of shadebook check (write one with shadebook bench check --costs-out FILE)";
  // Every figure read_table takes: seconds, finite and at most a day a kernel or a sample.
  using io::json_input::Field;
  auto cost = [](const std::string&, const Field& c) {
    c.number("compile_s", 0.04, 0, 86400);
    c.number("sample_s", 150e-9, 0, 86400);
  };
  if (std::string err = io::json_input::checked(file, [&] {
        const Field top(t, "");
        if (auto d = top.find("defaults"); d && d->raw().is_object()) d->items(kMaxUnits, cost);
        top.at("drivers").items(kMaxUnits, [&](const std::string&, const Field& fns) {
          if (fns.raw().is_object()) fns.items(kMaxUnits, cost);
        });
      });
      !err.empty())
    return err;
  table = std::move(t);
  return "";
}

}  // namespace shadebook::cli::shard
