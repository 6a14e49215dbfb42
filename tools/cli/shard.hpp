// tools/cli/shard.hpp: a run split over a CI job matrix (`shadebook check --shard K/N`,
// `shadebook validate --shard K/N`) and joined again (`shadebook report merge`).
//
// A run's work is a list of units in the order one unsharded run reports them (check: the library
// functions the filters select; validate: the input files). Each unit has a cost (check: from the
// measured cost table `shadebook bench check --costs-out` writes; validate: a previous report's
// measured seconds, else an estimate from the file's size and targets), and partition() deals the
// units to N shards, largest first, each to the shard with the least cost so far: the same shares
// on every machine, whatever the order the jobs start in. A shard's JSON report carries a "shard"
// object: the run's settings (what must be the same in every shard), the units in order and which
// of them this shard ran; report merge checks that the files given are every shard of one run,
// once each, and puts their results back in the unsharded order.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace shadebook::cli::shard {

// The most shards a run is split into (--shard K/N), and the most units a report can hold.
inline constexpr unsigned kMaxShards = 100000;
inline constexpr std::size_t kMaxUnits = 1000000;

struct Spec {
  unsigned index = 0;  // K, 1-based
  unsigned count = 0;  // N; 0: not sharded
  bool active() const { return count != 0; }
};

// "K/N" (1 <= K <= N) or nullopt with `error` set ("'0/3': K must be from 1 to 3").
std::optional<Spec> parse(const std::string& text, std::string& error);

// Each unit's shard (0-based), for `costs` in the units' order: longest processing time first
// (ties by position), each unit to the shard with the least cost so far (ties: the one with fewer
// units, then the lowest number). Deterministic; with n <= costs.size() no shard is empty.
std::vector<unsigned> partition(const std::vector<double>& costs, unsigned n);

// The "shard" object of shard `s`'s report. `run`: the settings every shard of the run shares
// (compared by report merge), with "units": the names of the units in order; `owner`: partition()'s
// answer; `costs`: each unit's cost; `cost_source`: where the costs came from.
nlohmann::json describe(const Spec& s, const nlohmann::json& run, const std::vector<unsigned>& owner,
                        const std::vector<double>& costs, const std::string& cost_source);

// The units shard `s` runs (indices, ascending).
std::vector<std::size_t> share(const Spec& s, const std::vector<unsigned>& owner);

// A shard report read back (report merge).
struct Input {
  std::string file;       // as given on the command line
  nlohmann::json report;  // the whole JSON report
};

// Reads FILE as a JSON report; "" or an error naming the file and where ("a.json:3:7: error: not
// JSON: ...", "a.json: error: cannot read: No such file or directory").
std::string read(const std::string& file, Input& into);
// The same from the file's text.
std::string parse_report(std::string_view text, const std::string& file, Input& into);

// That `inputs` are every shard of one run, once each: the same tool, the same "run" (the first
// difference named), the same N, each K once, the units shared out without overlap or gap. ""
// or the error, naming the file.
std::string check_set(const std::vector<Input>& inputs);

// Reads check's cost table (--costs: what `shadebook bench check --costs-out` writes): "" or
// "FILE: error: ..." naming the field that is not a cost (a number of seconds from 0 to 86400).
std::string read_costs(const std::string& file, nlohmann::json& table);
std::string parse_costs(std::string_view text, const std::string& file, nlohmann::json& table);

}  // namespace shadebook::cli::shard
