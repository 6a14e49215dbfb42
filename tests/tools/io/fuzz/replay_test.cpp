// Replays each JSON reader's seed corpus (the real files: the shipped cost table and proof record,
// shard and check reports) and every saved crash input (regressions/) in every build, so a fixed
// bug stays fixed, and a few hostile inputs named in issue 23.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "json_readers.hpp"

namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

template <class F>
int replay(const char* kind, F&& one, std::vector<fs::path> extra = {}) {
  const fs::path dir = fs::path(SHADEBOOK_SOURCE_DIR) / "tests/tools/io/fuzz";
  std::vector<fs::path> files = std::move(extra);
  for (const fs::path& sub : {dir / kind, dir / "regressions" / kind})
    if (fs::is_directory(sub))
      for (const auto& e : fs::directory_iterator(sub)) files.push_back(e.path());
  for (const auto& f : files) {
    SCOPED_TRACE(f.string());
    const std::string data = slurp(f);
    one(reinterpret_cast<const std::uint8_t*>(data.data()), data.size());
  }
  return static_cast<int>(files.size());
}

}  // namespace

TEST(JsonFuzzReplay, MergeCorpusRunsCleanly) { EXPECT_GT(replay("merge", shadebook::fuzz::merge_one), 2); }

TEST(JsonFuzzReplay, CostsCorpusRunsCleanly) {
  EXPECT_GT(replay("costs", shadebook::fuzz::costs_one, {fs::path(SHADEBOOK_SOURCE_DIR) / "harness/check_costs.json"}), 1);
}

TEST(JsonFuzzReplay, ProofCorpusRunsCleanly) {
  EXPECT_GT(replay("proof", shadebook::fuzz::proof_one, {fs::path(SHADEBOOK_SOURCE_DIR) / "harness/export_proof.json"}), 1);
}

TEST(JsonFuzzReplay, ResultsCorpusRunsCleanly) { EXPECT_GT(replay("results", shadebook::fuzz::results_one), 1); }
