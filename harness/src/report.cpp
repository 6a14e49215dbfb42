// harness/src/report.cpp: the four report formats over one matrix model.
#include "shadebook/harness/report.hpp"


#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <tuple>

#include "shadebook/harness/runner.hpp"
#include "shadebook/io/text.hpp"

namespace shadebook::harness {
namespace {

struct Matrix {
  std::vector<std::string> configs;                 // "egl/llvmpipe"
  std::vector<std::string> columns;                 // "gl330 frag"
  std::vector<std::pair<std::string, std::string>> rows;  // (file, function display)
  std::map<std::tuple<std::string, std::string, std::string>, const Result*> cell;  // (row key, config, column)
};

std::string row_key(const Result& r) { return r.file + "|" + r.function; }

Matrix build(const std::vector<Result>& results) {
  Matrix m;
  std::set<std::string> seen_rows;
  // GLSL's targets, then HLSL's shader models (their own columns).
  static const char* order[] = {"gl110", "gl120", "gl330", "gl450", "es100", "es300", "vk450", "hlsl5.0", "hlsl6.0", "wgsl"};
  std::set<std::string> cols;
  for (const auto& r : results) {
    if (r.target.empty()) continue;  // a worker that died: reported in the failures list
    std::string cfg = r.backend + "/" + r.driver;
    if (std::find(m.configs.begin(), m.configs.end(), cfg) == m.configs.end()) m.configs.push_back(cfg);
    cols.insert(r.target + " " + r.stage);
    if (seen_rows.insert(row_key(r)).second) m.rows.push_back({r.file, r.function});
    m.cell[{row_key(r), cfg, r.target + " " + r.stage}] = &r;
  }
  for (const char* t : order)
    for (const char* s : {"frag", "vert", "comp"})
      if (cols.count(std::string(t) + " " + s)) m.columns.push_back(std::string(t) + " " + s);
  std::stable_sort(m.rows.begin(), m.rows.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  return m;
}

// The columns that prove nothing of their own, and why. hlsl6.0's cells run the same HLSL text
// through the same glslang compile as hlsl5.0's (glslang's HLSL front end takes no shader model,
// and the library's text is the same for both), so they repeat hlsl5.0's results; no compiler
// that reads shader model 6.0 as DXC does runs here. Every report marks the column so.
const char* const kUnverifiedHlsl60 =
    "hlsl6.0 is unverified: its cells run the same HLSL text through the same glslang compile as hlsl5.0's "
    "(glslang ignores the shader model; no DXC here), so they repeat hlsl5.0's results and prove nothing of "
    "shader model 6.0";

bool has_hlsl60(const std::vector<Result>& results) {
  return std::any_of(results.begin(), results.end(), [](const Result& r) { return r.target == "hlsl6.0"; });
}

// "gl330" when every column is one stage, "gl330 vert" when the matrix has several; an unverified
// column says so in its title.
std::string column_title(const Matrix& m, const std::string& c) {
  std::set<std::string> stages;
  for (const auto& x : m.columns) stages.insert(x.substr(x.find(' ') + 1));
  std::string t = stages.size() > 1 ? c : c.substr(0, c.find(' '));
  if (c.rfind("hlsl6.0", 0) == 0) t += " (unverified)";
  return t;
}

// A cell's error-to-budget ratio as text: "0.12", "3.4e+03"; "NaN/Inf" where the GPU gave a value
// that is not finite (the ratio is then unbounded: never printed as "inf").
std::string ratio(const Result& r) {
  const double v = r.budget_ratio;
  if (!std::isfinite(v)) return r.first_nonfinite.set ? "NaN/Inf" : "unbounded";
  char buf[32];
  if (v >= 100) std::snprintf(buf, sizeof buf, "%.3g", v);
  else std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

// The short text of a cell: "0.12", "FAIL 3.4", "n/a", "ERROR", "" (not claimed).
std::string cell_text(const Result* r) {
  if (!r) return "";
  switch (r->status) {
    case Status::pass: return ratio(*r);
    case Status::fail: return (r->known.empty() ? "FAIL " : "known ") + ratio(*r);
    case Status::error: return "ERROR";
    case Status::unsupported: return "n/a";
  }
  return "?";
}

bool is_known(const Result& r) { return r.status == Status::fail && !r.known.empty(); }

// Orders cells by budget ratio, largest first (ties by configuration, target, stage, function).
bool closer_to_budget(const Result* a, const Result* b) {
  if (a->budget_ratio != b->budget_ratio) return a->budget_ratio > b->budget_ratio;
  return std::tie(a->backend, a->driver, a->target, a->stage, a->file, a->function) <
         std::tie(b->backend, b->driver, b->target, b->stage, b->file, b->function);
}

// One function's cells on one configuration, as one cell of the side-by-side table: the worst
// ratio when every cell that runs passes; FAIL (or known) with the worst failing ratio; ERROR;
// n/a when nothing applies there; "" when the function claims none of its targets.
std::string config_cell(const Matrix& m, const std::pair<std::string, std::string>& row, const std::string& cfg) {
  const Result *worst = nullptr, *worst_fail = nullptr;
  bool any = false, known_only = true, error = false;
  for (const auto& c : m.columns) {
    auto it = m.cell.find({row.first + "|" + row.second, cfg, c});
    if (it == m.cell.end()) continue;
    const Result& r = *it->second;
    any = true;
    if (r.status == Status::error) error = true;
    if (r.status == Status::fail) {
      known_only = known_only && !r.known.empty();
      if (!worst_fail || closer_to_budget(&r, worst_fail)) worst_fail = &r;
    }
    if (r.status == Status::pass && (!worst || closer_to_budget(&r, worst))) worst = &r;
  }
  if (!any) return "";
  if (error) return "ERROR";
  if (worst_fail) return (known_only ? "known " : "FAIL ") + ratio(*worst_fail);
  if (!worst) return "n/a";
  return ratio(*worst);
}

// A row of config_cell's that needs a look: a failure, a known deviation or an error somewhere.
bool row_needs_a_look(const Matrix& m, const std::pair<std::string, std::string>& row) {
  for (const auto& cfg : m.configs) {
    const std::string t = config_cell(m, row, cfg);
    if (t.rfind("FAIL", 0) == 0 || t.rfind("known", 0) == 0 || t == "ERROR") return true;
  }
  return false;
}

// The text report's side-by-side table: one row per function of `rows`, one column per
// configuration (GL, Vulkan and WebGL next to one another), each the worst of its targets and stages.
void side_by_side_text(std::ostringstream& o, const Matrix& m,
                       const std::vector<std::pair<std::string, std::string>>& rows, std::size_t w) {
  std::vector<int> width;
  for (const auto& cfg : m.configs) width.push_back(static_cast<int>(std::max<std::size_t>(cfg.size(), 13)));
  char buf[512];
  std::snprintf(buf, sizeof buf, "  %-*s", static_cast<int>(w), "function");
  o << buf;
  for (std::size_t i = 0; i < m.configs.size(); ++i) {
    std::snprintf(buf, sizeof buf, " %*s", width[i], m.configs[i].c_str());
    o << buf;
  }
  o << "\n";
  for (const auto& row : rows) {
    std::string name = row.second.size() > w ? row.second.substr(0, w - 3) + "..." : row.second;
    std::snprintf(buf, sizeof buf, "  %-*s", static_cast<int>(w), name.c_str());
    o << buf;
    for (std::size_t i = 0; i < m.configs.size(); ++i) {
      std::snprintf(buf, sizeof buf, " %*s", width[i], config_cell(m, row, m.configs[i]).c_str());
      o << buf;
    }
    o << "\n";
  }
}

// "egl/llvmpipe (llvmpipe ...): 1806/1819 pass, worst budget ratio 0.88, 13 known deviations (worst
// ratio NaN/Inf), 503 not applicable": the known deviations' ratio apart from the others'.
std::string config_line(const std::vector<Result>& results, const std::string& cfg) {
  std::size_t pass = 0, total = 0, na = 0, known = 0;
  const Result *worst = nullptr, *worst_known = nullptr;
  std::string renderer;
  for (const auto& r : results) {
    if (r.backend + "/" + r.driver != cfg) continue;
    if (r.status == Status::unsupported) { ++na; continue; }
    ++total;
    pass += r.pass();
    if (renderer.empty() && !r.renderer.empty()) renderer = r.renderer;
    if (r.status == Status::error) continue;
    const Result*& w = is_known(r) ? worst_known : worst;
    known += is_known(r);
    if (!w || closer_to_budget(&r, w)) w = &r;
  }
  std::ostringstream o;
  o << cfg << " (" << (renderer.empty() ? "no context" : renderer) << "): " << pass << "/" << total << " pass";
  if (worst) o << ", worst budget ratio " << ratio(*worst);
  if (known) o << ", " << known << " known deviation" << (known == 1 ? "" : "s") << " (worst ratio " << ratio(*worst_known) << ")";
  if (na) o << ", " << na << " not applicable";
  return o.str();
}

std::vector<const Result*> problems(const std::vector<Result>& results) {
  std::vector<const Result*> p;
  for (const auto& r : results)
    if ((r.status == Status::fail && r.known.empty()) || r.status == Status::error) p.push_back(&r);
  return p;
}

std::string header_line(const std::vector<Result>& results, const RunInfo& info) {
  Summary s = summarize(results);
  std::ostringstream o;
  o << s.passed << " of " << (s.cells - s.unsupported) << " cells pass";
  if (s.failed) o << ", " << s.failed << " fail";
  if (s.known) o << ", " << s.known << " known failures";
  if (s.errors) o << ", " << s.errors << " errors";
  if (s.unsupported) o << ", " << s.unsupported << " not applicable";
  o << " (seed " << info.seed << ", " << info.samples << " random samples per function and configuration";
  if (info.seconds > 0) {
    char buf[32];
    std::snprintf(buf, sizeof buf, ", %.1f s", info.seconds);
    o << buf;
  }
  o << ")";
  return o.str();
}

std::string html_escape(const std::string& s) { return io::markup_escape(s); }

std::vector<const Result*> known_list(const std::vector<Result>& results) {
  std::vector<const Result*> p;
  for (const auto& r : results)
    if (r.status == Status::fail && !r.known.empty()) p.push_back(&r);
  return p;
}

}  // namespace

std::string known_reason(const std::vector<KnownFailure>& list, const Result& r) {
  return io::known_reason(list, r.backend + "/" + r.driver, r.target, r.stage, r.key);
}

void mark_known(const std::vector<KnownFailure>& list, std::vector<Result>& results) {
  for (auto& r : results)
    if (r.status == Status::fail) r.known = known_reason(list, r);
}

Summary summarize(const std::vector<Result>& results) {
  Summary s;
  for (const auto& r : results) {
    ++s.cells;
    switch (r.status) {
      case Status::pass: ++s.passed; break;
      case Status::fail: ++(r.known.empty() ? s.failed : s.known); break;
      case Status::error: ++s.errors; break;
      case Status::unsupported: ++s.unsupported; break;
    }
  }
  return s;
}

std::string report_text(const std::vector<Result>& results, const RunInfo& info, bool verbose) {
  Matrix m = build(results);
  const Summary sum = summarize(results);
  std::ostringstream o;
  // The verdict first, then what needs a look: failures, known deviations with their reasons, the
  // cells closest to their budget. The whole matrix only when asked (and in json, md, html).
  o << "shadebook check: " << (sum.ok() ? "PASSED" : "FAILED") << ": " << header_line(results, info) << "\n";
  for (const auto& n : info.notes) o << "note: " << n << "\n";
  if (has_hlsl60(results)) o << "note: " << kUnverifiedHlsl60 << "\n";
  o << "\n";
  for (const auto& cfg : m.configs) o << "  " << config_line(results, cfg) << "\n";
  std::size_t w = 8;
  for (const auto& row : m.rows) w = std::max(w, row.second.size());
  w = std::min<std::size_t>(w, 72);
  if (m.configs.size() > 1 && !verbose) {
    // Where a function does not pass everywhere, every configuration side by side: a function
    // that fails on WebGL alone, or on every stack, reads at a glance.
    std::vector<std::pair<std::string, std::string>> look;
    for (const auto& row : m.rows)
      if (row_needs_a_look(m, row)) look.push_back(row);
    if (!look.empty()) {
      o << "\nthe " << look.size() << " function" << (look.size() == 1 ? "" : "s")
        << " not passing everywhere, every configuration side by side (the worst of its targets and stages):\n";
      side_by_side_text(o, m, look, w);
    }
  }
  auto p = problems(results);
  if (!p.empty()) {
    o << "\n" << p.size() << " problem" << (p.size() == 1 ? "" : "s") << ":\n";
    for (const Result* r : p) o << describe(*r);
  }
  auto k = known_list(results);
  if (!k.empty()) {
    o << "\n" << k.size() << " known failures (driver deviations, not counted against the check):\n";
    for (const Result* r : k)
      o << "  " << r->backend << "/" << r->driver << " " << r->target << "/" << r->stage << " " << r->key << " (ratio "
        << ratio(*r) << "): " << r->known << "\n";
  }
  std::vector<const Result*> passing;
  for (const auto& r : results)
    if (r.status == Status::pass) passing.push_back(&r);
  std::sort(passing.begin(), passing.end(), closer_to_budget);
  const std::size_t shown = std::min<std::size_t>(passing.size(), 10);
  if (shown > 0) {
    o << "\nthe " << shown << " passing cells closest to their budget (1.00 = the edge of what the spec allows):\n";
    for (std::size_t i = 0; i < shown; ++i) {
      const Result& r = *passing[i];
      char buf[128];
      std::snprintf(buf, sizeof buf, "  %6s  %-17s %-13s", ratio(r).c_str(), (r.backend + "/" + r.driver).c_str(),
                    (r.target + " " + r.stage).c_str());
      o << buf << r.function << "  [" << r.file << "]\n";
    }
  }
  if (!verbose) {
    o << "\nthe whole matrix (function x target x stage" << (m.configs.size() > 1 ? ", and every configuration side by side" : "")
      << "): --verbose, or --format md|html|json\n";
    return o.str();
  }
  if (m.configs.size() > 1) {
    o << "\nevery configuration side by side (per function, the worst of every target and stage each runs):\n";
    side_by_side_text(o, m, m.rows, w);
  }
  for (const auto& cfg : m.configs) {
    o << "\n" << config_line(results, cfg) << "\n";
    char buf[512];
    std::snprintf(buf, sizeof buf, "  %-*s", static_cast<int>(w), "function");
    o << buf;
    int cw = 11;
    for (const auto& c : m.columns) cw = std::max(cw, static_cast<int>(column_title(m, c).size()));
    for (const auto& c : m.columns) {
      std::snprintf(buf, sizeof buf, " %*s", cw, column_title(m, c).c_str());
      o << buf;
    }
    o << "\n";
    std::string file;
    for (const auto& row : m.rows) {
      if (row.first != file) {
        file = row.first;
        o << "  " << file << "\n";
      }
      std::string name = row.second.size() > w ? row.second.substr(0, w - 3) + "..." : row.second;
      std::snprintf(buf, sizeof buf, "  %-*s", static_cast<int>(w), name.c_str());
      o << buf;
      for (const auto& c : m.columns) {
        auto it = m.cell.find({row.first + "|" + row.second, cfg, c});
        std::snprintf(buf, sizeof buf, " %*s", cw, cell_text(it == m.cell.end() ? nullptr : it->second).c_str());
        o << buf;
      }
      o << "\n";
    }
  }
  return o.str();
}

std::string report_json(const std::vector<Result>& results, const RunInfo& info) {
  nlohmann::json j;
  Summary s = summarize(results);
  j["tool"] = "shadebook check";
  j["seed"] = info.seed;
  j["samples"] = info.samples;
  j["glsl"] = info.glsl_root;
  j["seconds"] = info.seconds;
  j["notes"] = info.notes;
  if (has_hlsl60(results)) j["unverified"] = {{"hlsl6.0", kUnverifiedHlsl60}};
  if (!info.shard.empty()) j["shard"] = nlohmann::json::parse(info.shard);
  if (info.timings) {
    j["timings"] = to_json(*info.timings);
    j["timings"]["validate_s"] = info.validate_seconds;
  }
  j["summary"] = {{"cells", s.cells}, {"passed", s.passed}, {"failed", s.failed}, {"known", s.known}, {"errors", s.errors},
                  {"unsupported", s.unsupported}, {"ok", s.ok()}};
  j["results"] = nlohmann::json::array();
  for (const auto& r : results) j["results"].push_back(to_json(r));
  return j.dump(2) + "\n";
}

std::string report_markdown(const std::vector<Result>& results, const RunInfo& info) {
  Matrix m = build(results);
  std::ostringstream o;
  o << "**shadebook check**: " << header_line(results, info) << "\n\n";
  o << "Cells are the worst error-to-budget ratio over every sample (1.00 = at the edge of what the GLSL spec "
       "allows); n/a: the configuration cannot run that target.\n";
  if (has_hlsl60(results)) o << "\n**" << kUnverifiedHlsl60 << ".**\n";
  if (m.configs.size() > 1) {
    o << "\n#### Every configuration side by side\n\nPer function, the worst of every target and stage a "
         "configuration runs (each configuration's own table below has them one by one).\n\n| function |";
    for (const auto& cfg : m.configs) o << " " << cfg << " |";
    o << "\n|---|";
    for (std::size_t i = 0; i < m.configs.size(); ++i) o << "---:|";
    o << "\n";
    for (const auto& row : m.rows) {
      o << "| `" << row.second << "` |";
      for (const auto& cfg : m.configs) {
        std::string t = config_cell(m, row, cfg);
        if (t.rfind("FAIL", 0) == 0 || t == "ERROR") t = "**" + t + "**";
        o << " " << t << " |";
      }
      o << "\n";
    }
  }
  for (const auto& cfg : m.configs) {
    o << "\n#### " << config_line(results, cfg) << "\n\n| function |";
    for (const auto& c : m.columns) o << " " << column_title(m, c) << " |";
    o << "\n|---|";
    for (std::size_t i = 0; i < m.columns.size(); ++i) o << "---:|";
    o << "\n";
    for (const auto& row : m.rows) {
      std::string fn = row.second;
      o << "| `" << fn << "` |";
      for (const auto& c : m.columns) {
        auto it = m.cell.find({row.first + "|" + row.second, cfg, c});
        std::string t = cell_text(it == m.cell.end() ? nullptr : it->second);
        if (t.rfind("FAIL", 0) == 0 || t == "ERROR") t = "**" + t + "**";
        o << " " << t << " |";
      }
      o << "\n";
    }
  }
  auto p = problems(results);
  if (!p.empty()) {
    o << "\n#### Problems\n\n```\n";
    for (const Result* r : p) o << describe(*r);
    o << "```\n";
  }
  for (const auto& n : info.notes) o << "\n- " << n;
  if (!info.notes.empty()) o << "\n";
  return o.str();
}

std::string report_html(const std::vector<Result>& results, const RunInfo& info) {
  Matrix m = build(results);
  std::ostringstream o;
  o << "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>shadebook check</title>\n<style>\n"
       "body{font:14px/1.4 system-ui,sans-serif;margin:2em;color:#222}table{border-collapse:collapse;margin:1em 0}"
       "th,td{border:1px solid #ccc;padding:2px 8px}td.r{text-align:right;font-family:monospace}"
       "td.pass{background:#e6f4e6}td.warn{background:#fff4cc}td.fail{background:#f8d0d0;font-weight:bold}"
       "td.na{color:#999}pre{background:#f6f6f6;padding:1em;overflow:auto}code{font-size:13px}\n"
       "</style></head><body>\n";
  o << "<h1>shadebook check</h1>\n<p>" << html_escape(header_line(results, info)) << "</p>\n";
  o << "<p>Cells: the worst error-to-budget ratio over every sample (1.00 = at the edge of what the GLSL spec "
       "allows). Hover a cell for its worst input.</p>\n";
  if (has_hlsl60(results)) o << "<p><strong>" << html_escape(kUnverifiedHlsl60) << ".</strong></p>\n";
  if (m.configs.size() > 1) {
    o << "<h2>Every configuration side by side</h2>\n<p>Per function, the worst of every target and stage a "
         "configuration runs.</p>\n<table><tr><th>function</th>";
    for (const auto& cfg : m.configs) o << "<th>" << html_escape(cfg) << "</th>";
    o << "</tr>\n";
    for (const auto& row : m.rows) {
      o << "<tr><td><code>" << html_escape(row.second) << "</code></td>";
      for (const auto& cfg : m.configs) {
        const std::string t = config_cell(m, row, cfg);
        const std::string cls = t.empty() || t == "n/a" ? "na" : t.rfind("FAIL", 0) == 0 || t == "ERROR" ? "fail"
                                : t.rfind("known", 0) == 0 ? "warn" : "pass";
        o << "<td class=\"r " << cls << "\">" << html_escape(t) << "</td>";
      }
      o << "</tr>\n";
    }
    o << "</table>\n";
  }
  for (const auto& cfg : m.configs) {
    o << "<h2>" << html_escape(config_line(results, cfg)) << "</h2>\n<table><tr><th>function</th>";
    for (const auto& c : m.columns) o << "<th>" << html_escape(c + (c.rfind("hlsl6.0", 0) == 0 ? " (unverified)" : "")) << "</th>";
    o << "</tr>\n";
    for (const auto& row : m.rows) {
      o << "<tr><td><code>" << html_escape(row.second) << "</code></td>";
      for (const auto& c : m.columns) {
        auto it = m.cell.find({row.first + "|" + row.second, cfg, c});
        const Result* r = it == m.cell.end() ? nullptr : it->second;
        std::string cls = !r ? "na" : r->status == Status::pass ? (r->budget_ratio > 0.5 ? "warn" : "pass")
                                    : r->status == Status::unsupported ? "na" : "fail";
        std::string title = r ? (r->worst_ratio.set ? r->worst_ratio.input : r->message) : "";
        o << "<td class=\"r " << cls << "\" title=\"" << html_escape(title) << "\">" << html_escape(cell_text(r))
          << "</td>";
      }
      o << "</tr>\n";
    }
    o << "</table>\n";
  }
  auto p = problems(results);
  if (!p.empty()) {
    o << "<h2>Problems</h2>\n<pre>";
    for (const Result* r : p) o << html_escape(describe(*r));
    o << "</pre>\n";
  }
  if (!info.notes.empty()) {
    o << "<h2>Notes</h2>\n<ul>";
    for (const auto& n : info.notes) o << "<li>" << html_escape(n) << "</li>";
    o << "</ul>\n";
  }
  o << "</body></html>\n";
  return o.str();
}

std::string unverified_reason(const std::string& target) { return target == "hlsl6.0" ? kUnverifiedHlsl60 : ""; }

}  // namespace shadebook::harness
