// SourceMap: from a line of the flattened text (or a compiler's message about it) back to the
// file and line the user wrote.
#include <charconv>

#include "shadebook/io/text.hpp"
#include "shadebook/preprocess/preprocess.hpp"

namespace shadebook::pp {

namespace {

bool parse_int(std::string_view s, int& out) {
  if (s.empty()) return false;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && p == s.data() + s.size();
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

void json_string(std::string& out, std::string_view s) { out += io::json_quote(s); }

}  // namespace

std::optional<Origin> SourceMap::map_output_line(int output_line) const {
  if (output_line < 1 || output_line > static_cast<int>(lines.size())) return std::nullopt;
  const Origin& o = lines[static_cast<std::size_t>(output_line - 1)];
  if (o.source < 0) return std::nullopt;
  return o;
}

std::optional<Origin> SourceMap::map(int source, int line) const {
  if (source == 0) return map_output_line(line);
  if (source < 0 || source >= static_cast<int>(sources.size()) || line < 1) return std::nullopt;
  return Origin{source, line};
}

std::optional<Origin> SourceMap::map_named(std::string_view name, int line) const {
  for (std::size_t i = 1; i < sources.size(); ++i)
    if (sources[i].name == name) return Origin{static_cast<int>(i), line};
  int n = 0;
  if (parse_int(name, n)) return map(n, line);
  return std::nullopt;
}

std::vector<IncludeSite> SourceMap::chain(int source) const {
  std::vector<IncludeSite> c;
  for (int s = source; s > 0 && s < static_cast<int>(sources.size());) {
    const Source& src = sources[static_cast<std::size_t>(s)];
    if (src.parent < 1) break;  // the root
    c.push_back({sources[static_cast<std::size_t>(src.parent)].display, src.parent_line});
    s = src.parent;
  }
  return c;
}

std::optional<Diagnostic> SourceMap::map_log_line(std::string_view raw) const {
  std::string_view line = trim(raw);
  Diagnostic d;
  std::string_view loc_file, loc_line, loc_col, msg;
  std::string severity;
  auto sev_of = [](std::string_view w) -> std::optional<Severity> {
    if (w == "ERROR" || w == "error") return Severity::error;
    if (w == "WARNING" || w == "warning") return Severity::warning;
    if (w == "NOTE" || w == "note" || w == "INFO" || w == "info") return Severity::note;
    return std::nullopt;
  };
  std::optional<Severity> sev;
  // glslang / AMD: "ERROR: 0:12: message" (or "ERROR: name:12: message" with google #lines)
  if (auto colon = line.find(": "); colon != std::string_view::npos && (sev = sev_of(line.substr(0, colon)))) {
    std::string_view rest = line.substr(colon + 2);
    // the location ends at the first ": " after a ":<digits>"
    std::size_t pos = 0;
    while (true) {
      std::size_t c = rest.find(':', pos);
      if (c == std::string_view::npos) return std::nullopt;
      std::size_t e = c + 1;
      while (e < rest.size() && rest[e] >= '0' && rest[e] <= '9') ++e;
      if (e > c + 1 && e < rest.size() && rest[e] == ':') {
        loc_file = rest.substr(0, c);
        loc_line = rest.substr(c + 1, e - c - 1);
        msg = trim(rest.substr(e + 1));
        break;
      }
      pos = c + 1;
    }
  } else if (auto paren = line.find('('); paren != std::string_view::npos && paren > 0) {
    // Mesa: "0:12(5): error: message"; NVIDIA: "0(12) : error C0000: message"
    std::string_view head = line.substr(0, paren);
    std::size_t close = line.find(')', paren);
    if (close == std::string_view::npos) return std::nullopt;
    std::string_view inside = line.substr(paren + 1, close - paren - 1);
    std::string_view after = trim(line.substr(close + 1));
    if (after.empty() || after[0] != ':') return std::nullopt;
    after = trim(after.substr(1));
    std::size_t sp = after.find_first_of(" :");
    if (sp == std::string_view::npos) return std::nullopt;
    std::string_view word = after.substr(0, sp);
    if (!(sev = sev_of(word))) return std::nullopt;
    msg = trim(after.substr(sp));
    if (!msg.empty() && msg[0] == ':') msg = trim(msg.substr(1));
    else if (auto c2 = msg.find(": "); c2 != std::string_view::npos && msg.substr(0, 1) == "C") msg = trim(msg.substr(c2 + 1));
    if (auto c = head.find(':'); c != std::string_view::npos) {  // Mesa
      loc_file = head.substr(0, c);
      loc_line = head.substr(c + 1);
      loc_col = inside;
    } else {  // NVIDIA
      loc_file = head;
      loc_line = inside;
    }
  } else {
    return std::nullopt;
  }
  int ln = 0, col = 0;
  if (!parse_int(loc_line, ln)) return std::nullopt;
  if (!loc_col.empty()) parse_int(loc_col, col);
  d.severity = *sev;
  d.message = std::string(msg);
  d.line = ln;
  d.column = col;
  std::optional<Origin> o = map_named(loc_file, ln);
  if (o && o->source > 0 && o->source < static_cast<int>(sources.size())) {
    d.file = sources[static_cast<std::size_t>(o->source)].display;
    d.line = o->line;
    d.chain = chain(o->source);
  } else {
    d.file = "<output>";  // a line the preprocessor generated (#version, -D, precision)
  }
  return d;
}

std::string SourceMap::map_log(std::string_view log) const {
  std::string out;
  std::size_t i = 0;
  while (i < log.size()) {
    std::size_t nl = log.find('\n', i);
    std::string_view line = log.substr(i, nl == std::string_view::npos ? std::string_view::npos : nl - i);
    i = nl == std::string_view::npos ? log.size() : nl + 1;
    if (trim(line).empty()) continue;
    if (auto d = map_log_line(line)) {
      out += format(*d);
    } else {
      out.append(line);
      out += '\n';
    }
  }
  return out;
}

std::string SourceMap::to_json() const {
  std::string out = "{\n  \"mode\": ";
  json_string(out, mode == LineMode::numeric ? "numeric" : mode == LineMode::google ? "google" : "none");
  out += ",\n  \"sources\": [";
  for (std::size_t i = 0; i < sources.size(); ++i) {
    const Source& s = sources[i];
    out += i ? ",\n    " : "\n    ";
    out += "{\"number\": " + std::to_string(i) + ", \"name\": ";
    json_string(out, s.name);
    out += ", \"path\": ";
    json_string(out, s.display);
    if (s.parent > 0) out += ", \"included_from\": {\"source\": " + std::to_string(s.parent) + ", \"line\": " + std::to_string(s.parent_line) + "}";
    out += "}";
  }
  out += "\n  ],\n  \"lines\": [";
  for (std::size_t i = 0; i < lines.size(); ++i) {
    out += i ? ", " : "";
    if (i % 16 == 0) out += "\n    ";
    out += "[" + std::to_string(lines[i].source) + ", " + std::to_string(lines[i].line) + "]";
  }
  out += "\n  ]\n}\n";
  return out;
}

}  // namespace shadebook::pp
