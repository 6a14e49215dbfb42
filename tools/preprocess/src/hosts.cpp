// The two hosts that ship with the preprocessor: the real file system and an in-memory tree.
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "shadebook/io/atomic_file.hpp"
#include "shadebook/preprocess/preprocess.hpp"

namespace shadebook::pp {

// --- FileSystemHost ---------------------------------------------------------------------------

Resolved FileSystemHost::resolve(const std::string& path) {
  Resolved r;
  char buf[PATH_MAX];
  if (::realpath(path.c_str(), buf) == nullptr) {
    r.kind = EntryKind::missing;
    r.error = std::strerror(errno);
    return r;
  }
  r.canonical = buf;
  struct stat st {};
  if (::stat(buf, &st) != 0) {
    r.kind = EntryKind::unreadable;
    r.error = std::strerror(errno);
  } else if (S_ISDIR(st.st_mode)) {
    r.kind = EntryKind::directory;
  } else {
    r.kind = EntryKind::file;
  }
  return r;
}

ReadResult FileSystemHost::read(const std::string& canonical) {
  // A shader or a file it includes: a regular file under the limit (io::limits::source), never a
  // device or a pipe (an #include of /dev/zero would never end).
  ReadResult r;
  r.error = io::read_file(canonical, r.data, io::limits::source);
  r.ok = r.error.empty();
  return r;
}

std::string FileSystemHost::display(const std::string& canonical) {
  if (cwd_.empty()) {
    char buf[PATH_MAX];
    cwd_ = ::getcwd(buf, sizeof buf) != nullptr ? buf : "/";
  }
  const std::string& cwd = cwd_;
  if (cwd != "/" && canonical.size() > cwd.size() && canonical.compare(0, cwd.size(), cwd) == 0 &&
      canonical[cwd.size()] == '/')
    return canonical.substr(cwd.size() + 1);
  return canonical;
}

void FileSystemHost::report(const Diagnostic& d) {
  diagnostics.push_back(d);
  if (print_to != nullptr) {
    std::string s = format(d);
    std::fwrite(s.data(), 1, s.size(), print_to);
  }
}

// --- MemoryHost -------------------------------------------------------------------------------

namespace {

// "/a/./b/../c" -> "/a/c"; ".." above the top is kept, so it lands outside every root.
std::string normalise(const std::string& path) {
  std::vector<std::string> parts;
  std::size_t i = 0;
  while (i <= path.size()) {
    std::size_t j = path.find('/', i);
    if (j == std::string::npos) j = path.size();
    std::string part = path.substr(i, j - i);
    if (part.empty() || part == ".") {
    } else if (part == "..") {
      if (!parts.empty() && parts.back() != "..") parts.pop_back();
      else parts.push_back("..");
    } else {
      parts.push_back(part);
    }
    i = j + 1;
  }
  std::string out;
  for (const auto& p : parts) out += "/" + p;
  return out.empty() ? "/" : out;
}

}  // namespace

void MemoryHost::add(std::string path, std::string data) { files_[normalise(path)] = std::move(data); }
void MemoryHost::add_unreadable(std::string path) {
  files_[normalise(path)] = "";
  unreadable_.push_back(normalise(path));
}
void MemoryHost::link(std::string from, std::string to) { links_[normalise(from)] = normalise(to); }

Resolved MemoryHost::resolve(const std::string& path) {
  Resolved r;
  std::string p = normalise(path);
  for (int hops = 0; hops < 40; ++hops) {  // like ELOOP
    bool changed = false;
    for (const auto& [from, to] : links_) {
      if (p == from || (p.size() > from.size() && p.compare(0, from.size(), from) == 0 && p[from.size()] == '/')) {
        p = normalise(to + p.substr(from.size()));
        changed = true;
        break;
      }
    }
    if (!changed) break;
  }
  r.canonical = p;
  if (files_.count(p) != 0) {
    r.kind = EntryKind::file;  // an unreadable file resolves; read() then fails
    return r;
  }
  const std::string prefix = p == "/" ? "/" : p + "/";
  auto it = files_.lower_bound(prefix);
  if (it != files_.end() && it->first.compare(0, prefix.size(), prefix) == 0) {
    r.kind = EntryKind::directory;
    return r;
  }
  r.kind = EntryKind::missing;
  r.error = "No such file or directory";
  return r;
}

ReadResult MemoryHost::read(const std::string& canonical) {
  ++reads;
  ReadResult r;
  if (std::find(unreadable_.begin(), unreadable_.end(), canonical) != unreadable_.end()) {
    r.error = "Permission denied";
    return r;
  }
  auto it = files_.find(canonical);
  if (it == files_.end()) {
    r.error = "No such file or directory";
    return r;
  }
  r.ok = true;
  r.data = it->second;
  return r;
}

// --- where the library lives ------------------------------------------------------------------

std::string library_glsl_dir() {
  struct stat st {};
  auto is_dir = [&](const std::string& p) { return ::stat(p.c_str(), &st) == 0 && S_ISDIR(st.st_mode); };
  if (const char* env = std::getenv("SHADEBOOK_GLSL_DIR"); env != nullptr && *env != '\0') return env;
  char buf[PATH_MAX];
  ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n > 0) {
    buf[n] = '\0';
    std::string exe_dir(buf);
    exe_dir.erase(exe_dir.find_last_of('/'));
    std::string installed = exe_dir + "/../share/shadebook/glsl";
    if (is_dir(installed)) {
      char real[PATH_MAX];
      if (::realpath(installed.c_str(), real) != nullptr) return real;
    }
  }
#ifdef SHADEBOOK_SOURCE_GLSL_DIR
  if (is_dir(SHADEBOOK_SOURCE_GLSL_DIR)) return SHADEBOOK_SOURCE_GLSL_DIR;
#endif
  return {};
}

}  // namespace shadebook::pp
