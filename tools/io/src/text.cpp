#include "shadebook/io/text.hpp"

#include <sys/stat.h>

#include <cerrno>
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

}  // namespace shadebook::io
