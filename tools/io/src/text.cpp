#include "shadebook/io/text.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>

namespace shadebook::io {

namespace {
std::string depfile_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == ' ' || c == '#' || c == '\\') o += '\\';
    if (c == '$') o += '$';
    o += c;
  }
  return o;
}
}  // namespace

std::string depfile(const std::string& target, const std::vector<std::string>& dependencies) {
  std::string out = depfile_escape(target) + ":";
  for (const auto& d : dependencies) out += " \\\n  " + depfile_escape(d);
  return out + "\n";
}

std::string json_quote(std::string_view s) {
  std::string o = "\"";
  for (char ch : s) {
    switch (ch) {
      case '"': o += "\\\""; break;
      case '\\': o += "\\\\"; break;
      case '\n': o += "\\n"; break;
      case '\r': o += "\\r"; break;
      case '\t': o += "\\t"; break;
      default:
        if (static_cast<unsigned char>(ch) < 0x20) {
          char b[8];
          std::snprintf(b, sizeof b, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(ch)));
          o += b;
        } else {
          o += ch;
        }
    }
  }
  return o + "\"";
}

std::string markup_escape(std::string_view s) {
  std::string o;
  o.reserve(s.size());
  for (char ch : s) {
    switch (ch) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      case '\'': o += "&apos;"; break;
      default:
        if (static_cast<unsigned char>(ch) < 0x20 && ch != '\t' && ch != '\n' && ch != '\r') o += ' ';
        else o += ch;
    }
  }
  return o;
}

std::string base64_encode(std::string_view bytes) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 3 <= bytes.size(); i += 3) {
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16 | static_cast<unsigned char>(bytes[i + 1]) << 8 |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += kAlphabet[v >> 18];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += kAlphabet[v & 63];
  }
  if (const std::size_t rest = bytes.size() - i; rest > 0) {
    unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    if (rest == 2) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    out += kAlphabet[v >> 18];
    out += kAlphabet[(v >> 12) & 63];
    out += rest == 2 ? kAlphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

bool base64_decode(std::string_view text, std::string& bytes) {
  auto value = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    return -1;
  };
  bytes.clear();
  if (text.size() % 4 != 0) return false;
  bytes.reserve(text.size() / 4 * 3);
  for (std::size_t i = 0; i < text.size(); i += 4) {
    const bool last = i + 4 == text.size();
    const int pad = last ? (text[i + 3] == '=') + (text[i + 2] == '=') : 0;
    if (pad == 1 && text[i + 2] == '=') return false;  // "x=y=": padding in the middle
    unsigned v = 0;
    for (int k = 0; k < 4 - pad; ++k) {
      const int d = value(text[i + static_cast<std::size_t>(k)]);
      if (d < 0) return false;
      v |= static_cast<unsigned>(d) << (18 - 6 * k);
    }
    bytes += static_cast<char>(v >> 16);
    if (pad < 2) bytes += static_cast<char>((v >> 8) & 255);
    if (pad < 1) bytes += static_cast<char>(v & 255);
  }
  return true;
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t prev = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cur = row[j];
      const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) == std::tolower(static_cast<unsigned char>(b[j - 1]));
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, prev + (same ? 0 : 1)});
      prev = cur;
    }
  }
  return row[b.size()];
}

std::string fnv1a64(std::string_view text) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  static const char* hex = "0123456789abcdef";
  std::string out(16, '0');
  for (int i = 15; i >= 0; --i, h >>= 4) out[static_cast<std::size_t>(i)] = hex[h & 0xf];
  return out;
}

std::string make_dirs(const std::string& dir, bool* created) {
  if (created) *created = false;
  for (std::size_t i = 1; i <= dir.size(); ++i) {
    if (i != dir.size() && dir[i] != '/') continue;
    const std::string p = dir.substr(0, i);
    struct stat st {};
    if (::stat(p.c_str(), &st) == 0) {
      if (!S_ISDIR(st.st_mode)) return "cannot create folder '" + p + "': a file is in the way";
    } else if (::mkdir(p.c_str(), 0777) == 0) {
      if (created) *created = true;
    } else if (errno != EEXIST) {
      return "cannot create folder '" + p + "': " + std::strerror(errno);
    }
  }
  return {};
}

std::string cpp_header(std::string_view text, const std::string& symbol, const std::string& generated_by) {
  std::string delim = "sb_";
  while (text.find(")" + delim + "\"") != std::string_view::npos) delim += "x";
  std::string ns, name = symbol;
  if (auto p = symbol.rfind("::"); p != std::string::npos) ns = symbol.substr(0, p), name = symbol.substr(p + 2);
  std::string out = "// Generated by " + generated_by + "; do not edit.\n#pragma once\n\n#include <string_view>\n\n";
  if (!ns.empty()) out += "namespace " + ns + " {\n\n";
  out += "inline constexpr std::string_view " + name + " =\n";
  // Pieces of at most 4 KiB, cut after a newline where possible (compilers limit one literal).
  std::size_t i = 0;
  if (text.empty()) out += "    \"\"";
  while (i < text.size()) {
    std::size_t n = std::min<std::size_t>(4096, text.size() - i);
    if (i + n < text.size()) {
      std::size_t nl = text.rfind('\n', i + n - 1);
      if (nl != std::string_view::npos && nl >= i) n = nl + 1 - i;
      while (n > 1 && (static_cast<unsigned char>(text[i + n]) & 0xC0) == 0x80) --n;  // not inside UTF-8
    }
    out += "    R\"" + delim + "(";
    out.append(text.substr(i, n));
    out += ")" + delim + "\"";
    i += n;
    if (i < text.size()) out += "\n";
  }
  out += ";\n";
  if (!ns.empty()) out += "\n}  // namespace " + ns + "\n";
  return out;
}

bool valid_cpp_symbol(std::string_view s) {
  // C++20's keywords and alternative tokens: none can name a variable or a namespace.
  static constexpr std::string_view keywords[] = {
      "alignas", "alignof", "and", "and_eq", "asm", "auto", "bitand", "bitor", "bool", "break", "case", "catch", "char",
      "char8_t", "char16_t", "char32_t", "class", "compl", "concept", "const", "consteval", "constexpr", "constinit",
      "const_cast", "continue", "co_await", "co_return", "co_yield", "decltype", "default", "delete", "do", "double",
      "dynamic_cast", "else", "enum", "explicit", "export", "extern", "false", "float", "for", "friend", "goto", "if",
      "inline", "int", "long", "mutable", "namespace", "new", "noexcept", "not", "not_eq", "nullptr", "operator", "or",
      "or_eq", "private", "protected", "public", "register", "reinterpret_cast", "requires", "return", "short", "signed",
      "sizeof", "static", "static_assert", "static_cast", "struct", "switch", "template", "this", "thread_local", "throw",
      "true", "try", "typedef", "typeid", "typename", "union", "unsigned", "using", "virtual", "void", "volatile",
      "wchar_t", "while", "xor", "xor_eq"};
  auto identifier = [](std::string_view p) {
    if (p.empty() || !(std::isalpha(static_cast<unsigned char>(p[0])) || p[0] == '_')) return false;
    for (char c : p)
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
    for (auto k : keywords)
      if (p == k) return false;
    // Reserved for the implementation: a double underscore anywhere, or _ and a capital first.
    if (p.find("__") != std::string_view::npos || (p.size() > 1 && p[0] == '_' && std::isupper(static_cast<unsigned char>(p[1]))))
      return false;
    return true;
  };
  std::size_t i = 0;
  while (true) {
    std::size_t j = s.find("::", i);
    if (!identifier(s.substr(i, j == std::string_view::npos ? std::string_view::npos : j - i))) return false;
    if (j == std::string_view::npos) return true;
    i = j + 2;
  }
}

}  // namespace shadebook::io
