// Targets and diagnostics: the small vocabulary shared by the preprocessor and its users.
#include <cstdio>

#include "shadebook/preprocess/preprocess.hpp"

namespace shadebook::pp {

std::string_view target_name(Target t) {
  switch (t) {
    case Target::gl110: return "gl110";
    case Target::gl120: return "gl120";
    case Target::gl330: return "gl330";
    case Target::gl450: return "gl450";
    case Target::es100: return "es100";
    case Target::es300: return "es300";
    case Target::vk450: return "vk450";
  }
  return "?";
}

std::optional<Target> parse_target(std::string_view s) {
  for (Target t : all_targets)
    if (target_name(t) == s) return t;
  return std::nullopt;
}

int target_version(Target t) {
  switch (t) {
    case Target::gl110: return 110;
    case Target::gl120: return 120;
    case Target::gl330: return 330;
    case Target::gl450: return 450;
    case Target::es100: return 100;
    case Target::es300: return 300;
    case Target::vk450: return 450;
  }
  return 0;
}

bool target_is_es(Target t) { return t == Target::es100 || t == Target::es300; }

std::string_view target_version_line(Target t) {
  switch (t) {
    case Target::gl110: return "#version 110";
    case Target::gl120: return "#version 120";
    case Target::gl330: return "#version 330 core";
    case Target::gl450: return "#version 450 core";
    case Target::es100: return "#version 100";
    case Target::es300: return "#version 300 es";
    case Target::vk450: return "#version 450";
  }
  return "";
}

std::string format(const Diagnostic& d) {
  std::string out;
  if (!d.file.empty()) {
    out += d.file;
    if (d.line > 0) {
      out += ':' + std::to_string(d.line);
      if (d.column > 0) out += ':' + std::to_string(d.column);
    }
    out += ": ";
  }
  out += d.severity == Severity::error ? "error: " : d.severity == Severity::warning ? "warning: " : "note: ";
  out += d.message;
  out += '\n';
  for (const auto& site : d.chain)
    out += "note: included from " + site.file + ':' + std::to_string(site.line) + '\n';
  for (const auto& n : d.notes) out += "note: " + n + '\n';
  return out;
}

}  // namespace shadebook::pp
