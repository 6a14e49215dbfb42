// tools/docs/src/sources.cpp: reading glsl/README.md, the notes and check reports.
#include "shadebook/docs/sources.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <regex>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>


#include "shadebook/harness/runner.hpp"
#include "shadebook/io/text.hpp"

namespace shadebook::docs {
namespace {

std::vector<std::string> lines_of(std::string_view text) {
  std::vector<std::string> out;
  std::size_t a = 0;
  while (a <= text.size()) {
    std::size_t e = text.find('\n', a);
    if (e == std::string_view::npos) e = text.size();
    std::string l(text.substr(a, e - a));
    if (!l.empty() && l.back() == '\r') l.pop_back();
    out.push_back(l);
    a = e + 1;
  }
  return out;
}

std::string trim(std::string_view s) {
  std::size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return std::string(s.substr(a, b - a));
}

void add_unique(std::vector<std::string>& v, const std::string& s) {
  if (std::find(v.begin(), v.end(), s) == v.end()) v.push_back(s);
}

// The cells of a Markdown table row ("| a | b \| c |"), unescaped pipes only.
std::vector<std::string> cells_of(const std::string& row) {
  std::vector<std::string> cells;
  std::string cur;
  bool started = false;
  for (std::size_t i = 0; i < row.size(); ++i) {
    if (row[i] == '\\' && i + 1 < row.size() && row[i + 1] == '|') {
      cur += '|';
      ++i;
    } else if (row[i] == '|') {
      if (started) cells.push_back(trim(cur));
      started = true;
      cur.clear();
    } else {
      cur += row[i];
    }
  }
  return cells;
}

// "float sb_lerp(float a, float b, float t)" -> "sb_lerp(float,float,float)"; "" if it is not one.
std::string key_of_signature(const std::string& sig) {
  static const std::regex re(R"((sb_\w+)\s*\(([^()]*)\))");
  std::smatch m;
  if (!std::regex_search(sig, m, re)) return {};
  std::string key = m[1].str() + "(";
  const std::string params = trim(m[2].str());
  if (params.find("...") != std::string::npos) return {};
  bool first = true;
  std::stringstream ps(params);
  for (std::string p; std::getline(ps, p, ',');) {
    std::vector<std::string> words;
    std::istringstream ws(p);
    for (std::string w; ws >> w;)
      if (w != "in" && w != "out" && w != "inout" && w != "const" && w != "highp" && w != "mediump" && w != "lowp") words.push_back(w);
    if (words.size() != 2) return {};
    key += (first ? "" : ",") + words[0];
    first = false;
  }
  return key + ")";
}

NotesColumn notes_column(const std::string& text, int line) {
  NotesColumn n;
  n.text = text;
  n.line = line;
  n.added = text.find("added") != std::string::npos;
  // Sections: the numbers before the first '(' or ';' ("3.1, 3.2 (...)"); GL spec sections follow a ';'.
  const std::string head = text.substr(0, text.find_first_of("(;"));
  static const std::regex sec(R"(^\s*(\d+(?:\.\d+){0,2})\s*(?:,|$|\s))");
  std::string rest = head;
  std::smatch m;
  while (std::regex_search(rest, m, sec)) {
    n.sections.push_back(m[1]);
    rest = m.suffix();
  }
  // Equations: x.y.z inside parentheses, and ranges "(a.b.c)–(a.b.d)".
  static const std::regex range(R"(\((\d+)\.(\d+)\.(\d+)\)\s*(?:–|-|&ndash;)\s*\((\d+)\.(\d+)\.(\d+)\))");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), range); it != std::sregex_iterator(); ++it) {
    const auto& r = *it;
    if (r[1] != r[4] || r[2] != r[5]) continue;
    for (int z = std::stoi(r[3]); z <= std::stoi(r[6]); ++z) add_unique(n.equations, r[1].str() + "." + r[2].str() + "." + std::to_string(z));
  }
  static const std::regex paren(R"(\(([^()]*)\))");
  static const std::regex eq(R"(\b(\d+\.\d+\.\d+)\b)");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), paren); it != std::sregex_iterator(); ++it) {
    const std::string inner = (*it)[1];
    for (auto e = std::sregex_iterator(inner.begin(), inner.end(), eq); e != std::sregex_iterator(); ++e) add_unique(n.equations, (*e)[1]);
  }
  std::sort(n.equations.begin(), n.equations.end(), [](const std::string& a, const std::string& b) {
    auto parts = [](const std::string& s) {
      std::vector<int> v;
      std::stringstream ss(s);
      for (std::string p; std::getline(ss, p, '.');) v.push_back(std::stoi(p));
      return v;
    };
    return parts(a) < parts(b);
  });
  return n;
}

}  // namespace

LibraryReadme parse_library_readme(std::string_view text, const std::string& path, std::vector<std::string>& errors) {
  LibraryReadme r;
  r.path = path;
  const std::vector<std::string> lines = lines_of(text);
  auto err = [&](std::size_t i, const std::string& what) {
    errors.push_back(path + ":" + std::to_string(i + 1) + ": error: " + what);
  };
  static const std::regex name_re(R"(\bsb_[A-Za-z0-9_]+)");
  static const std::regex heading_eq(R"(\((\d+\.\d+\.\d+)\))");
  static const std::regex item_re(R"(^(\d+)\.\s+(.*)$)");
  std::size_t i = 0;
  std::string section;
  bool saw_corrections = false, saw_functions = false;
  while (i < lines.size()) {
    const std::string& l = lines[i];
    if (l.rfind("## ", 0) == 0) {
      section = trim(l.substr(3));
      saw_corrections |= section == "Corrections to the notes";
      saw_functions |= section == "The functions";
      ++i;
      continue;
    }
    if (section == "Corrections to the notes") {
      std::smatch m;
      if (std::regex_match(l, m, item_re)) {
        Correction c;
        c.number = std::stoi(m[1]);
        c.line = static_cast<int>(i + 1);
        std::string body = m[2];
        ++i;
        while (i < lines.size() && !lines[i].empty() && (lines[i][0] == ' ' || lines[i][0] == '\t')) body += " " + trim(lines[i++]);
        if (body.rfind("**", 0) != 0 || body.find("**", 2) == std::string::npos) {
          err(static_cast<std::size_t>(c.line - 1), "correction " + std::to_string(c.number) + " does not start with a **bold** heading");
          continue;
        }
        const std::size_t e = body.find("**", 2);
        c.heading = trim(body.substr(2, e - 2));
        c.text = trim(body.substr(e + 2));
        for (auto it = std::sregex_iterator(body.begin(), body.end(), name_re); it != std::sregex_iterator(); ++it) add_unique(c.names, it->str());
        for (auto it = std::sregex_iterator(c.heading.begin(), c.heading.end(), heading_eq); it != std::sregex_iterator(); ++it)
          add_unique(c.equations, (*it)[1]);
        if (!r.corrections.empty() && c.number != r.corrections.back().number + 1)
          err(i - 1, "correction " + std::to_string(c.number) + " follows " + std::to_string(r.corrections.back().number));
        r.corrections.push_back(std::move(c));
        continue;
      }
      if (!r.corrections.empty() && r.checked.empty() && l.rfind("Checked", 0) == 0) {
        std::string p = l;
        ++i;
        while (i < lines.size() && !trim(lines[i]).empty()) p += " " + trim(lines[i++]);
        r.checked = p;
        continue;
      }
    }
    if (section == "The functions" && l.rfind("| `", 0) == 0) {
      const std::vector<std::string> cells = cells_of(l);
      if (cells.size() >= 2 && cells[0].size() > 2 && cells[0].front() == '`') {
        const std::string sig = cells[0].substr(1, cells[0].rfind('`') - 1);
        const std::string key = key_of_signature(sig);
        if (!key.empty()) r.notes[key] = notes_column(cells[1], static_cast<int>(i + 1));
      }
    }
    ++i;
  }
  if (!saw_corrections) errors.push_back(path + ": error: no '## Corrections to the notes' section");
  else if (r.corrections.empty()) errors.push_back(path + ": error: '## Corrections to the notes' has no numbered entries");
  if (!saw_functions) errors.push_back(path + ": error: no '## The functions' section");
  return r;
}

bool concerns(const Correction& c, const std::string& name, const NotesColumn* notes) {
  if (std::find(c.names.begin(), c.names.end(), name) != c.names.end()) return true;
  if (notes == nullptr) return false;
  for (const auto& e : c.equations)
    if (std::find(notes->equations.begin(), notes->equations.end(), e) != notes->equations.end()) return true;
  return false;
}

std::string markdown_inline(std::string_view md) {
  std::string out;
  bool strong = false, em = false;
  for (std::size_t i = 0; i < md.size(); ++i) {
    const char c = md[i];
    if (c == '\\' && i + 1 < md.size() && std::string_view("\\`*_[]()|#+-.!").find(md[i + 1]) != std::string_view::npos) {
      out += io::markup_escape(md.substr(i + 1, 1));
      ++i;
    } else if (c == '`') {
      std::size_t e = md.find('`', i + 1);
      if (e == std::string_view::npos) {
        out += "`";
        continue;
      }
      out += "<code>" + io::markup_escape(md.substr(i + 1, e - i - 1)) + "</code>";
      i = e;
    } else if (c == '*' && i + 1 < md.size() && md[i + 1] == '*') {
      out += strong ? "</strong>" : "<strong>";
      strong = !strong;
      ++i;
    } else if (c == '*' && (em || (i + 1 < md.size() && md[i + 1] != ' '))) {
      out += em ? "</em>" : "<em>";
      em = !em;
    } else if (c == '[') {
      const std::size_t close = md.find(']', i + 1);
      if (close != std::string_view::npos && close + 1 < md.size() && md[close + 1] == '(') {
        const std::size_t end = md.find(')', close + 2);
        if (end != std::string_view::npos) {
          const std::string_view label = md.substr(i + 1, close - i - 1), url = md.substr(close + 2, end - close - 2);
          const bool absolute = url.rfind("https://", 0) == 0 || url.rfind("http://", 0) == 0;
          if (absolute) out += "<a href=\"" + io::markup_escape(url) + "\">" + markdown_inline(label) + "</a>";
          else out += markdown_inline(label);
          i = end;
          continue;
        }
      }
      out += "[";
    } else {
      out += io::markup_escape(md.substr(i, 1));
    }
  }
  if (em) out += "</em>";
  if (strong) out += "</strong>";
  return out;
}

Notes parse_notes(std::string_view text, const std::string& path) {
  Notes n;
  n.path = path;
  const std::string t(text);
  static const std::regex display(R"(\$\$([\s\S]*?)\$\$)");
  static const std::regex tag(R"(\\quad\s*\((\d+\.\d+\.\d+)\)\s*$)");
  for (auto it = std::sregex_iterator(t.begin(), t.end(), display); it != std::sregex_iterator(); ++it) {
    const std::string body = (*it)[1];
    std::smatch m;
    if (!std::regex_search(body, m, tag)) continue;  // an unnumbered equation
    n.equations[m[1]] = trim(body.substr(0, static_cast<std::size_t>(m.position(0))));
  }
  static const std::regex contents(R"(^(\d+(?:\.\d+)*)\t([^\t]+)\t\d+\s*$)");
  for (const std::string& l : lines_of(text)) {
    std::smatch m;
    if (std::regex_match(l, m, contents)) n.sections.emplace(m[1], trim(m[2].str()));
  }
  return n;
}

}  // namespace shadebook::docs
