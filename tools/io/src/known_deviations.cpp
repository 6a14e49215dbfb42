// The known driver deviations list: one reader for check and export.
#include "shadebook/io/known_deviations.hpp"

#include <fnmatch.h>

#include <filesystem>
#include <sstream>

namespace shadebook::io {

std::vector<KnownDeviation> parse_known_deviations(const std::string& text, std::vector<std::string>* errors) {
  std::vector<KnownDeviation> out;
  std::istringstream in(text);
  int n = 0;
  for (std::string line; std::getline(in, line);) {
    ++n;
    std::string why;
    if (auto h = line.find('#'); h != std::string::npos) {
      why = line.substr(h + 1);
      line = line.substr(0, h);
      while (!why.empty() && why.front() == ' ') why.erase(0, 1);
    }
    std::istringstream ws(line);
    std::vector<std::string> f;
    for (std::string w; ws >> w;) f.push_back(w);
    if (f.empty()) continue;
    if (f.size() != 3) {
      if (errors) errors->push_back("line " + std::to_string(n) + ": expected CONFIG TARGET[/STAGE] FUNCTION-KEY  # why");
      continue;
    }
    out.push_back({f[0], f[1], f[2], why.empty() ? "listed" : why});
  }
  return out;
}

std::string known_reason(const std::vector<KnownDeviation>& list, std::string_view config, std::string_view target,
                         std::string_view stage, std::string_view key) {
  const std::string c(config), t(target), cell = t + "/" + std::string(stage), k(key);
  for (const auto& d : list)
    // TARGET alone names every stage of the target; TARGET/STAGE one stage.
    if (fnmatch(d.config.c_str(), c.c_str(), 0) == 0 &&
        fnmatch(d.target.c_str(), (d.target.find('/') == std::string::npos ? t : cell).c_str(), 0) == 0 &&
        fnmatch(d.key.c_str(), k.c_str(), 0) == 0)
      return d.why;
  return "";
}

std::string shipped_known_deviations(const std::string& glsl_root) {
  for (const char* rel : {"/../harness/known_deviations.txt", "/../known_deviations.txt"}) {
    std::error_code ec;
    if (std::filesystem::is_regular_file(glsl_root + rel, ec)) return glsl_root + rel;
  }
  return "";
}

}  // namespace shadebook::io
