// The report formats: text for editors and build logs, JSON for tools, JUnit XML for CI test
// reports, SARIF 2.1.0 for code-scanning annotations, and the Markdown portability matrix.
#include <algorithm>
#include <cstdio>
#include <map>
#include <tuple>

#include <nlohmann/json.hpp>

#include "shadebook/io/json_input.hpp"
#include "shadebook/io/text.hpp"
#include "shadebook/validate/validate.hpp"

namespace shadebook::validate {
namespace {

std::string json_str(std::string_view s) { return io::json_quote(s); }

std::string xml(std::string_view s) { return io::markup_escape(s); }

const char* sev_name(pp::Severity s) {
  return s == pp::Severity::error ? "error" : s == pp::Severity::warning ? "warning" : "note";
}

// "[keyword]" at the end of a lint message names its rule; compiler messages are "compile".
std::string rule_of(const pp::Diagnostic& d) {
  const std::string& m = d.message;
  if (!m.empty() && m.back() == ']') {
    auto b = m.rfind('[');
    if (b != std::string::npos) return m.substr(b + 1, m.size() - b - 2);
  }
  if (m.find("not self-contained") != std::string::npos) return "self-contained";
  if (m.find("does not claim target") != std::string::npos) return "target";
  return "compile";
}

std::string json_diag(const pp::Diagnostic& d, const std::string& target) {
  std::string o = "{\"severity\": " + json_str(sev_name(d.severity)) + ", \"file\": " + json_str(d.file) +
                  ", \"line\": " + std::to_string(d.line) + ", \"column\": " + std::to_string(d.column) +
                  ", \"rule\": " + json_str(rule_of(d));
  if (!target.empty()) o += ", \"target\": " + json_str(target);
  o += ", \"message\": " + json_str(d.message) + ", \"included_from\": [";
  for (std::size_t i = 0; i < d.chain.size(); ++i)
    o += (i ? ", " : "") + std::string("{\"file\": ") + json_str(d.chain[i].file) + ", \"line\": " +
         std::to_string(d.chain[i].line) + "}";
  o += "], \"notes\": [";
  for (std::size_t i = 0; i < d.notes.size(); ++i) o += (i ? ", " : "") + json_str(d.notes[i]);
  return o + "]}";
}

int count_checks(const Report& r, bool failed) {
  int n = 0;
  for (const auto& f : r.files)
    for (const auto& c : f.checks)
      if ((c.claimed || !c.diagnostics.empty() || c.compiled) && (failed ? !c.passed : c.passed)) ++n;
  return n;
}

}  // namespace

std::string format_text(const Report& r) {
  std::string out;
  for (const auto& f : r.files) {
    for (const auto& d : f.diagnostics) out += pp::format(d);
    // The same message for several targets is printed once, naming them.
    using Key = std::tuple<std::string, int, int, int, std::string>;
    std::vector<Key> order;
    std::map<Key, std::pair<const pp::Diagnostic*, std::string>> merged;
    for (const auto& c : f.checks)
      for (const auto& d : c.diagnostics) {
        Key k{d.file, d.line, d.column, static_cast<int>(d.severity), d.message};
        auto [it, fresh] = merged.try_emplace(k, &d, c.target);
        if (fresh) order.push_back(k);
        else it->second.second += " " + c.target;
      }
    for (const auto& k : order) {
      pp::Diagnostic d = *merged[k].first;
      d.message += " (" + merged[k].second + ")";
      out += pp::format(d);
    }
  }
  return out;
}

std::string format_summary(const Report& r) {
  int checks = 0;
  for (const auto& f : r.files)
    for (const auto& c : f.checks)
      if (c.claimed || c.compiled || !c.diagnostics.empty()) ++checks;
  int failed_files = 0;
  for (const auto& f : r.files) failed_files += f.passed ? 0 : 1;
  return "shadebook validate: " + std::to_string(r.files.size()) + " files, " + std::to_string(checks) +
         " file x target checks: " + std::to_string(count_checks(r, false)) + " passed, " +
         std::to_string(count_checks(r, true)) + " failed; " + std::to_string(failed_files) + " files failed, " +
         std::to_string(r.errors) + " errors, " + std::to_string(r.warnings) + " warnings\n";
}

std::string format_json(const Report& r) {
  std::string o = "{\n  \"tool\": \"shadebook validate\",\n  \"passed\": " + std::string(r.passed() ? "true" : "false") +
                  ",\n  \"errors\": " + std::to_string(r.errors) + ",\n  \"warnings\": " + std::to_string(r.warnings) +
                  (r.shard.empty() ? std::string() : ",\n  \"shard\": " + r.shard) + ",\n  \"files\": [";
  for (std::size_t i = 0; i < r.files.size(); ++i) {
    const auto& f = r.files[i];
    o += i ? ",\n    {" : "\n    {";
    o += "\"path\": " + json_str(f.path) + ", \"stage\": " + json_str(stage_name(f.stage)) +
         ", \"passed\": " + (f.passed ? "true" : "false") + ", \"library\": " + (f.library ? "true" : "false") +
         ",\n     \"diagnostics\": [";
    for (std::size_t k = 0; k < f.diagnostics.size(); ++k) o += (k ? ",\n       " : "\n       ") + json_diag(f.diagnostics[k], "");
    o += "],\n     \"checks\": [";
    for (std::size_t k = 0; k < f.checks.size(); ++k) {
      const auto& c = f.checks[k];
      char secs[32];
      std::snprintf(secs, sizeof secs, "%.6f", c.seconds);
      o += (k ? ",\n       " : "\n       ") + std::string("{\"target\": ") + json_str(c.target) +
           ", \"claimed\": " + (c.claimed ? "true" : "false") + ", \"compiled\": " + (c.compiled ? "true" : "false") +
           ", \"passed\": " + (c.passed ? "true" : "false") + ", \"seconds\": " + secs + ", \"diagnostics\": [";
      for (std::size_t m = 0; m < c.diagnostics.size(); ++m) o += (m ? ", " : "") + json_diag(c.diagnostics[m], c.target);
      o += "], \"includes\": [";
      for (std::size_t m = 0; m < c.includes.size(); ++m) o += (m ? ", " : "") + json_str(c.includes[m]);
      o += "]}";
    }
    o += "]}";
  }
  return o + "\n  ]\n}\n";
}

Report parse_json(std::string_view text, std::string& error) {
  using nlohmann::json;
  using io::json_input::Field;
  Report r;
  error.clear();
  const json j = json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) {
    error = "not JSON";
    return r;
  }
  if (!j.contains("tool") || j["tool"] != "shadebook validate" || !j.contains("files") || !j["files"].is_array()) {
    error = "not a JSON report of shadebook validate (no \"files\")";
    return r;
  }
  // Every field through a checked Field: the report is untrusted (report merge, --costs).
  constexpr std::uint64_t lines = 1u << 31, most = 10000000;
  auto diag = [&](const Field& d) {
    pp::Diagnostic x;
    const std::string sev = d.string("severity", "error");
    x.severity = sev == "warning" ? pp::Severity::warning : sev == "note" ? pp::Severity::note : pp::Severity::error;
    x.file = d.string("file", "");
    x.line = static_cast<int>(d.whole("line", 0, 0, lines));
    x.column = static_cast<int>(d.whole("column", 0, 0, lines));
    x.message = d.string("message", "");
    if (auto inc = d.find("included_from"))
      inc->each(most, [&](const Field& site) {
        x.chain.push_back({site.string("file", ""), static_cast<int>(site.whole("line", 0, 0, lines))});
      });
    if (auto ns = d.find("notes")) ns->each(most, [&](const Field& n) { x.notes.push_back(n.string()); });
    return x;
  };
  std::string why = io::json_input::checked("", [&] {
    const Field top(j, "");
    r.errors = static_cast<int>(top.whole("errors", 0, 0, lines));
    r.warnings = static_cast<int>(top.whole("warnings", 0, 0, lines));
    if (j.contains("shard")) r.shard = j["shard"].dump();
    top.at("files").each(most, [&](const Field& f) {
      FileReport fr;
      fr.path = f.at("path").string();
      fr.stage = parse_stage(f.string("stage", "auto")).value_or(Stage::automatic);
      fr.passed = f.boolean("passed", false);
      fr.library = f.boolean("library", false);
      if (auto ds = f.find("diagnostics")) ds->each(most, [&](const Field& d) { fr.diagnostics.push_back(diag(d)); });
      if (auto cs = f.find("checks"))
        cs->each(most, [&](const Field& c) {
          Check k;
          k.target = c.at("target").string();
          k.claimed = c.boolean("claimed", true);
          k.compiled = c.boolean("compiled", false);
          k.passed = c.boolean("passed", false);
          k.seconds = c.number("seconds", 0.0, 0, 1e9);
          if (auto ds = c.find("diagnostics")) ds->each(most, [&](const Field& d) { k.diagnostics.push_back(diag(d)); });
          if (auto is = c.find("includes")) is->each(most, [&](const Field& i) { k.includes.push_back(i.string()); });
          fr.checks.push_back(std::move(k));
        });
      r.files.push_back(std::move(fr));
    });
  });
  // checked() names the file first (": error: "); the callers do that.
  if (!why.empty()) {
    error = why.substr(why.find(": error: ") + 9);
    r.files.clear();
  }
  return r;
}

std::string format_junit(const Report& r) {
  struct Case {
    std::string classname, name;
    double time;
    bool skipped, failed;
    std::string message, body;
  };
  std::vector<Case> cases;
  for (const auto& f : r.files) {
    std::string file_text, first_file_error;
    bool file_errors = false;
    for (const auto& d : f.diagnostics) {
      file_text += pp::format(d);
      if (d.severity == pp::Severity::error) {
        if (!file_errors) first_file_error = d.message;
        file_errors = true;
      }
    }
    if (f.checks.empty()) {
      cases.push_back({f.path, f.path, 0, false, true, first_file_error, file_text});
      continue;
    }
    for (const auto& c : f.checks) {
      Case k{f.path, f.path + " [" + c.target + "]", c.seconds, false, false, "", file_text};
      if (!c.claimed && c.diagnostics.empty() && !c.compiled) {
        k.skipped = true;
        k.message = "the file does not claim " + c.target;
      } else if (!c.passed) {
        k.failed = true;
      }
      for (const auto& d : c.diagnostics) {
        if (k.message.empty() && d.severity == pp::Severity::error) k.message = d.message;
        k.body += pp::format(d);
      }
      if (k.failed && k.message.empty()) k.message = file_errors ? first_file_error : "failed";
      cases.push_back(std::move(k));
    }
  }
  int failures = 0, skipped = 0;
  double total = 0;
  for (const auto& c : cases) failures += c.failed, skipped += c.skipped, total += c.time;
  char t[32];
  std::snprintf(t, sizeof t, "%.6f", total);
  std::string o = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"shadebook validate\" tests=\"" +
                  std::to_string(cases.size()) + "\" failures=\"" + std::to_string(failures) + "\" errors=\"0\" skipped=\"" +
                  std::to_string(skipped) + "\" time=\"" + t + "\">\n  <testsuite name=\"shadebook validate\" tests=\"" +
                  std::to_string(cases.size()) + "\" failures=\"" + std::to_string(failures) + "\" errors=\"0\" skipped=\"" +
                  std::to_string(skipped) + "\" time=\"" + t + "\">\n";
  for (const auto& c : cases) {
    std::snprintf(t, sizeof t, "%.6f", c.time);
    o += "    <testcase classname=\"" + xml(c.classname) + "\" name=\"" + xml(c.name) + "\" time=\"" + t + "\"";
    if (!c.skipped && !c.failed && c.body.empty()) {
      o += "/>\n";
      continue;
    }
    o += ">\n";
    if (c.skipped) o += "      <skipped message=\"" + xml(c.message) + "\"/>\n";
    else if (c.failed) o += "      <failure message=\"" + xml(c.message) + "\" type=\"error\">" + xml(c.body) + "</failure>\n";
    else o += "      <system-out>" + xml(c.body) + "</system-out>\n";
    o += "    </testcase>\n";
  }
  return o + "  </testsuite>\n</testsuites>\n";
}

std::string format_sarif(const Report& r) {
  static const char* rules[][2] = {
      {"compile", "glslang, the SPIR-V validator or (webgl1, webgl2) ANGLE rejected the file for a target"},
      {"keyword", "a declared name is a keyword or reserved word in some GLSL / ESSL version"},
      {"reserved-name", "a name contains '__' or starts with gl_ / GL_"},
      {"prefix", "a public name of a library file lacks the sb_ / SB_ prefix"},
      {"self-contained", "a library file compiles only when something else is included first"},
      {"target", "the file does not claim a target it was asked for"},
  };
  std::string o =
      "{\n  \"$schema\": \"https://json.schemastore.org/sarif-2.1.0.json\",\n  \"version\": \"2.1.0\",\n  \"runs\": [{\n"
      "    \"tool\": {\"driver\": {\"name\": \"shadebook validate\", \"informationUri\": \"https://github.com/shadebook/shadebook\", "
      "\"rules\": [";
  for (std::size_t i = 0; i < std::size(rules); ++i)
    o += (i ? ", " : "") + std::string("{\"id\": ") + json_str(rules[i][0]) + ", \"shortDescription\": {\"text\": " +
         json_str(rules[i][1]) + "}}";
  o += "]}},\n    \"results\": [";
  bool first = true;
  auto result = [&](const pp::Diagnostic& d, const std::string& target) {
    o += first ? "\n      " : ",\n      ";
    first = false;
    std::string msg = d.message + (target.empty() ? "" : " (" + target + ")");
    o += "{\"ruleId\": " + json_str(rule_of(d)) + ", \"level\": " + json_str(sev_name(d.severity)) +
         ", \"message\": {\"text\": " + json_str(msg) + "}, \"locations\": [{\"physicalLocation\": {\"artifactLocation\": {\"uri\": " +
         json_str(d.file) + "}";
    if (d.line > 0) {
      o += ", \"region\": {\"startLine\": " + std::to_string(d.line);
      if (d.column > 0) o += ", \"startColumn\": " + std::to_string(d.column);
      o += "}";
    }
    o += "}}]";
    if (!d.chain.empty()) {
      o += ", \"relatedLocations\": [";
      for (std::size_t i = 0; i < d.chain.size(); ++i)
        o += (i ? ", " : "") + std::string("{\"id\": ") + std::to_string(i) +
             ", \"message\": {\"text\": \"included from here\"}, \"physicalLocation\": {\"artifactLocation\": {\"uri\": " +
             json_str(d.chain[i].file) + "}, \"region\": {\"startLine\": " + std::to_string(std::max(1, d.chain[i].line)) + "}}}";
      o += "]";
    }
    if (!target.empty()) o += ", \"properties\": {\"target\": " + json_str(target) + "}";
    o += "}";
  };
  for (const auto& f : r.files) {
    for (const auto& d : f.diagnostics) result(d, "");
    for (const auto& c : f.checks)
      for (const auto& d : c.diagnostics) result(d, c.target);
  }
  return o + "\n    ]\n  }]\n}\n";
}

std::string format_matrix(const Report& r, const std::string& strip_prefix) {
  // Every glslang target, then the WebGL targets the run compiled (--targets all, or listed).
  std::vector<std::string> columns;
  for (pp::Target t : pp::all_targets) columns.emplace_back(pp::target_name(t));
  for (WebTarget w : all_web_targets) {
    const std::string name(web_target_name(w));
    if (std::any_of(r.files.begin(), r.files.end(), [&](const FileReport& f) {
          return std::any_of(f.checks.begin(), f.checks.end(), [&](const Check& c) { return c.target == name; });
        }))
      columns.push_back(name);
  }
  std::string o = "| file |";
  std::string rule = "|---|";
  for (const auto& c : columns) o += " " + c + " |", rule += ":---:|";
  o += "\n" + rule + "\n";
  for (const auto& f : r.files) {
    std::string name = f.path;
    if (!strip_prefix.empty() && name.compare(0, strip_prefix.size(), strip_prefix) == 0) name = name.substr(strip_prefix.size());
    o += "| `" + name + "` |";
    for (const auto& t : columns) {
      const Check* c = nullptr;
      for (const auto& k : f.checks)
        if (k.target == t) c = &k;
      const char* cell = c == nullptr || !c->claimed ? "not claimed" : c->passed ? "pass" : "**fail**";
      if (c == nullptr && f.checks.empty()) cell = "**fail**";
      o += std::string(" ") + cell + " |";
    }
    o += "\n";
  }
  return o;
}

}  // namespace shadebook::validate
