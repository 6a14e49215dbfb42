// tests/harness/known_failures.hpp: harness/known_deviations.txt (cells that fail for a stated reason
// outside the harness), read with the same parser as shadebook check --known.
#pragma once

#include <fstream>
#include <sstream>
#include <string>

#include "shadebook/harness/report.hpp"

namespace shadebook::harness::testing {

inline const std::vector<KnownFailure>& known_failures() {
  static const std::vector<KnownFailure> list = [] {
    std::ifstream in(SHADEBOOK_SOURCE_DIR "/harness/known_deviations.txt");
    std::stringstream ss;
    ss << in.rdbuf();
    return parse_known_failures(ss.str());
  }();
  return list;
}

// The reason a cell is allowed to fail, or "".
inline std::string known_reason(const Result& r) { return harness::known_reason(known_failures(), r); }

}  // namespace shadebook::harness::testing
