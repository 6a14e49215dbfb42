// Replays the fuzzer's seed corpus and every saved crash or hang input (regressions/) in every
// build, so a fixed bug stays fixed.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "fuzz_one.hpp"

namespace fs = std::filesystem;

TEST(FuzzReplay, SeedCorpusAndRegressionsRunCleanly) {
  int n = 0;
  for (const char* sub : {"corpus", "regressions"}) {
    for (const auto& e : fs::directory_iterator(fs::path(SHADEBOOK_SOURCE_DIR) / "tests/tools/preprocess/fuzz" / sub)) {
      std::ifstream f(e.path(), std::ios::binary);
      std::stringstream s;
      s << f.rdbuf();
      const std::string data = s.str();
      SCOPED_TRACE(e.path().string());
      shadebook::fuzz::fuzz_one(reinterpret_cast<const std::uint8_t*>(data.data()), data.size());
      ++n;
    }
  }
  EXPECT_GT(n, 5);
}
