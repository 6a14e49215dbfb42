// tools/docs/src/code.cpp: splitting a source file into its top-level declarations.
#include "code.hpp"

#include <cctype>
#include <regex>

namespace shadebook::docs {
namespace {

enum Kind : char { code, comment, string, directive };

// What each byte is: code, comment, string or preprocessor directive.
std::vector<char> classify(std::string_view s) {
  std::vector<char> k(s.size(), code);
  bool line_start = true;
  for (std::size_t i = 0; i < s.size();) {
    const char c = s[i];
    if (c == '\n') {
      line_start = true;
      ++i;
      continue;
    }
    if (c == ' ' || c == '\t' || c == '\r') {
      ++i;
      continue;
    }
    if (line_start && c == '#') {
      while (i < s.size() && !(s[i] == '\n' && (i == 0 || s[i - 1] != '\\'))) k[i++] = directive;
      continue;
    }
    line_start = false;
    if (c == '/' && i + 1 < s.size() && s[i + 1] == '/') {
      while (i < s.size() && s[i] != '\n') k[i++] = comment;
      continue;
    }
    if (c == '/' && i + 1 < s.size() && s[i + 1] == '*') {
      std::size_t e = s.find("*/", i + 2);
      e = e == std::string_view::npos ? s.size() : e + 2;
      for (; i < e; ++i)
        if (s[i] != '\n') k[i] = comment;
      continue;
    }
    if (c == '"' || c == '\'') {
      std::size_t e = i + 1;
      while (e < s.size() && s[e] != c && s[e] != '\n') e += s[e] == '\\' ? 2 : 1;
      e = std::min(e + 1, s.size());
      for (; i < e; ++i) k[i] = string;
      continue;
    }
    ++i;
  }
  return k;
}

}  // namespace

std::vector<Chunk> top_level(std::string_view s, int depth) {
  const std::vector<char> kind = classify(s);
  std::vector<std::size_t> line_start{0};
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s[i] == '\n') line_start.push_back(i + 1);
  auto line_of = [&](std::size_t off) {
    return static_cast<int>(std::upper_bound(line_start.begin(), line_start.end(), off) - line_start.begin());
  };
  auto line_text = [&](int line) {
    const std::size_t a = line_start[static_cast<std::size_t>(line - 1)];
    const std::size_t b = static_cast<std::size_t>(line) < line_start.size() ? line_start[static_cast<std::size_t>(line)] - 1 : s.size();
    return std::pair<std::size_t, std::size_t>{a, b};
  };
  // A line is a comment line when every byte that is not blank is a comment's.
  auto comment_line = [&](int line) {
    auto [a, b] = line_text(line);
    bool any = false;
    for (std::size_t i = a; i < b; ++i) {
      if (std::isspace(static_cast<unsigned char>(s[i]))) continue;
      if (kind[i] != comment) return false;
      any = true;
    }
    return any;
  };
  std::vector<Chunk> out;
  int d = 0;
  bool open = false;
  std::size_t start = 0, head_end = 0;
  bool has_head = false;
  int prev_last = 0;
  auto close = [&](std::size_t end) {
    Chunk c;
    c.head_line = line_of(start);
    c.last_line = line_of(end);
    c.first_line = c.head_line;
    while (c.first_line - 1 > prev_last && comment_line(c.first_line - 1)) --c.first_line;
    const std::size_t a = line_text(c.first_line).first, b = line_text(c.last_line).second;
    c.text = std::string(s.substr(a, b - a));
    c.head = std::string(s.substr(start, (has_head ? head_end : end + 1) - start));
    prev_last = c.last_line;
    out.push_back(std::move(c));
    open = false;
    has_head = false;
  };
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (kind[i] != code) continue;
    const char c = s[i];
    if (std::isspace(static_cast<unsigned char>(c))) continue;
    if (d == depth && !open && c != '}' && c != ';') {
      open = true;
      start = i;
    }
    if (c == '{') {
      if (d == depth && open && !has_head) {
        has_head = true;
        head_end = i;
      }
      ++d;
    } else if (c == '}') {
      --d;
      if (d == depth && open) close(i);
      if (d < depth) open = false;
    } else if (c == ';' && d == depth && open) {
      close(i);
    }
  }
  return out;
}

std::vector<const Chunk*> declaring(const std::vector<Chunk>& chunks, std::string_view name) {
  const std::regex re("(^|[^\\w.:])" + std::string(name) + "\\s*\\(");
  std::vector<const Chunk*> out;
  for (const Chunk& c : chunks)
    if (c.head.find('(') != std::string::npos && std::regex_search(c.head, re) && c.head.find("struct ") != 0) out.push_back(&c);
  return out;
}

const Chunk* struct_chunk(const std::vector<Chunk>& chunks, std::string_view name) {
  const std::regex re("\\bstruct\\s+" + std::string(name) + "\\b");
  for (const Chunk& c : chunks)
    if (std::regex_search(c.head, re)) return &c;
  return nullptr;
}

}  // namespace shadebook::docs
