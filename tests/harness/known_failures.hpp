// tests/harness/known_failures.hpp: reads known_failures.txt (cells that fail for a stated reason
// outside the harness).
#pragma once

#include <fnmatch.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "shadebook/harness/oracle.hpp"

namespace shadebook::harness::testing {

struct KnownFailure {
  std::string config, target, key, why;
};

inline std::vector<KnownFailure> known_failures() {
  std::vector<KnownFailure> out;
  std::ifstream in(SHADEBOOK_SOURCE_DIR "/tests/harness/known_failures.txt");
  for (std::string line; std::getline(in, line);) {
    std::string why;
    if (auto h = line.find('#'); h != std::string::npos) {
      why = line.substr(h + 1);
      line = line.substr(0, h);
    }
    std::istringstream ws(line);
    KnownFailure k;
    if (!(ws >> k.config >> k.target >> k.key)) continue;
    k.why = why;
    out.push_back(k);
  }
  return out;
}

// The reason a cell is allowed to fail, or "".
inline std::string known_reason(const Result& r) {
  static const auto list = known_failures();
  const std::string config = r.backend + "/" + r.driver;
  for (const auto& k : list)
    if (fnmatch(k.config.c_str(), config.c_str(), 0) == 0 && fnmatch(k.target.c_str(), r.target.c_str(), 0) == 0 &&
        fnmatch(k.key.c_str(), r.key.c_str(), 0) == 0)
      return k.why.empty() ? "listed" : k.why;
  return "";
}

}  // namespace shadebook::harness::testing
