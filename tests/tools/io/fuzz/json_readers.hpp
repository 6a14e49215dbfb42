// The JSON readers as their libFuzzer targets and the replay test run them: each reader of an
// untrusted JSON file (report merge's shards, check's --costs, export's --proof, docs' --results)
// on any bytes must answer "" or an error, and never throw past its checked() or crash.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "shard.hpp"
#include "shadebook/docs/sources.hpp"
#include "shadebook/export/export.hpp"
#include "shadebook/harness/runner.hpp"
#include "shadebook/io/json_input.hpp"

namespace shadebook::fuzz {

inline std::string text_of(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// report merge: a shard's report read, its "shard" object checked against itself and against a
// second copy of it (check_set), and each result read as the check merge reads it.
inline void merge_one(const std::uint8_t* data, std::size_t size) {
  cli::shard::Input in;
  if (!cli::shard::parse_report(text_of(data, size), "fuzz.json", in).empty()) return;
  std::vector<cli::shard::Input> set{in};
  cli::shard::check_set(set);
  set.push_back(in);
  cli::shard::check_set(set);
  if (in.report.contains("results"))
    io::json_input::checked(in.file, [&] {
      io::json_input::Field(in.report, "").at("results").each(1u << 20, [](const io::json_input::Field& r) {
        harness::result_from_json(r.raw(), r.path());
      });
    });
}

// check --costs: the cost table.
inline void costs_one(const std::uint8_t* data, std::size_t size) {
  nlohmann::json table;
  cli::shard::parse_costs(text_of(data, size), "fuzz.json", table);
}

// export --proof: the record read whole, and its functions' cells.
inline void proof_one(const std::uint8_t* data, std::size_t size) {
  std::string error;
  if (auto r = exporter::proof_from_json(text_of(data, size), &error))
    for (const auto& f : r->functions) (void)f.cells.size();
}

// docs --results: a check's report.
inline void results_one(const std::uint8_t* data, std::size_t size) {
  docs::Report r;
  std::string error;
  docs::parse_report(text_of(data, size), "fuzz.json", r, error);
}

}  // namespace shadebook::fuzz
