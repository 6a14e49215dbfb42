#include "shadebook/cache/cache.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>

#define XXH_INLINE_ALL  // header-only: no library for a user of the installed package to link
#include <xxhash.h>

#include "shadebook/io/atomic_file.hpp"
#include "shadebook/io/limits.hpp"

namespace shadebook::cache {
namespace {

// The entries' format; a folder written by another format is another folder (v2/...), never read.
constexpr std::string_view kFormat = "v1";
constexpr std::string_view kMagic = "shadebook-cache-entry 1";
// No entry is larger (a check cell's results with its worst samples are a few KiB).
constexpr io::Limit kEntryLimit{64 * io::limits::MiB, "a results cache entry"};

std::string hex128(XXH128_hash_t h) {
  static constexpr char d[] = "0123456789abcdef";
  std::string s(32, '0');
  for (int i = 0; i < 16; ++i) {
    s[static_cast<std::size_t>(15 - i)] = d[(h.high64 >> (4 * i)) & 15];
    s[static_cast<std::size_t>(31 - i)] = d[(h.low64 >> (4 * i)) & 15];
  }
  return s;
}

bool valid_kind(std::string_view k) {
  return !k.empty() && std::all_of(k.begin(), k.end(), [](char c) { return (c >= 'a' && c <= 'z') || c == '-'; });
}

std::string errno_text(int e) { return std::strerror(e); }

// Makes `dir` and the folders above it where missing: "" or the reason.
std::string make_dirs(const std::string& dir) {
  struct stat st {};
  if (::stat(dir.c_str(), &st) == 0) return S_ISDIR(st.st_mode) ? std::string() : "it is a file, not a folder";
  if (errno != ENOENT) return errno_text(errno);
  const auto slash = dir.find_last_of('/');
  if (slash != std::string::npos && slash > 0) {
    std::string up = make_dirs(dir.substr(0, slash));
    if (!up.empty()) return up;
  }
  if (::mkdir(dir.c_str(), 0777) != 0 && errno != EEXIST) return errno_text(errno);
  if (::stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) return "it is a file, not a folder";
  return {};
}

// The folder's lifetime totals, one "name value" per line.
struct Totals {
  Counts c;
  static Totals parse(std::string_view t) {
    Totals r;
    while (!t.empty()) {
      auto nl = t.find('\n');
      std::string_view line = t.substr(0, nl);
      t = nl == std::string_view::npos ? std::string_view() : t.substr(nl + 1);
      auto sp = line.find(' ');
      if (sp == std::string_view::npos) continue;
      std::uint64_t v = std::strtoull(std::string(line.substr(sp + 1)).c_str(), nullptr, 10);
      std::string_view n = line.substr(0, sp);
      if (n == "hits") r.c.hits = v;
      else if (n == "misses") r.c.misses = v;
      else if (n == "stored") r.c.stored = v;
      else if (n == "damaged") r.c.damaged = v;
    }
    return r;
  }
  std::string text() const {
    return "hits " + std::to_string(c.hits) + "\nmisses " + std::to_string(c.misses) + "\nstored " +
           std::to_string(c.stored) + "\ndamaged " + std::to_string(c.damaged) + "\n";
  }
};

struct FileInfo {
  std::string path;
  std::uint64_t bytes = 0;
  std::int64_t used_ns = 0;
  bool temporary = false;  // a writer's ".NAME.tmp.XXXXXX", not yet renamed into place
};

// Every entry file under `root` (root/<kind>/<xx>/<rest>), in-progress temporaries included only
// when `temporaries` (they are named ".*.tmp.*").
void list_entries(const std::string& root, std::vector<FileInfo>& out, bool temporaries) {
  auto each = [](const std::string& dir, auto&& fn) {
    DIR* d = ::opendir(dir.c_str());
    if (!d) return;
    while (dirent* e = ::readdir(d)) {
      std::string_view n = e->d_name;
      if (n == "." || n == "..") continue;
      fn(dir + "/" + std::string(n), n);
    }
    ::closedir(d);
  };
  each(root, [&](const std::string& kind_dir, std::string_view kind) {
    if (!valid_kind(kind)) return;
    each(kind_dir, [&](const std::string& sub, std::string_view) {
      each(sub, [&](const std::string& file, std::string_view name) {
        const bool tmp = !name.empty() && name[0] == '.';
        if (tmp && !temporaries) return;
        struct stat st {};
        if (::lstat(file.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return;
        out.push_back({file, static_cast<std::uint64_t>(st.st_size),
                       static_cast<std::int64_t>(st.st_mtim.tv_sec) * 1000000000 + st.st_mtim.tv_nsec, tmp});
      });
    });
  });
}

// Runs `fn` holding the folder's lock (flock: released if the process dies).
template <class F>
std::string locked(const std::string& root, F&& fn) {
  const std::string lock = root + "/lock";
  int fd = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
  if (fd < 0) return "cannot open '" + lock + "': " + errno_text(errno);
  while (::flock(fd, LOCK_EX) != 0 && errno == EINTR) {
  }
  std::string r = fn();
  ::close(fd);
  return r;
}

}  // namespace

std::string digest(std::string_view data) { return hex128(XXH3_128bits(data.data(), data.size())); }

const std::string& program_identity() {
  static const std::string id = [] {
    io::MappedFile exe;
    const io::Limit limit{std::size_t{4} << 30, "the running program"};
    if (std::string why = exe.open("/proc/self/exe", limit); !why.empty()) {
      // No way to know what this program is: a key no other process shares (never a wrong hit).
      return digest("unknown program " + std::to_string(::getpid()) + " " + why);
    }
    return digest(exe.text());
  }();
  return id;
}

std::string file_identity(const std::string& path) {
  struct stat st {};
  if (path.empty() || ::stat(path.c_str(), &st) != 0) return path + " missing";
  char* real = ::realpath(path.c_str(), nullptr);
  std::string s = path + " -> " + (real ? real : path) + " " + std::to_string(st.st_size) + " " +
                  std::to_string(st.st_mtim.tv_sec) + "." + std::to_string(st.st_mtim.tv_nsec) + " " +
                  std::to_string(st.st_ino);
  std::free(real);
  return s;
}

Key::Key(std::string_view kind) : kind_(kind) {}

Key& Key::add(std::string_view name, std::string_view value) { return add_digest(name, cache::digest(value)); }

Key& Key::add_digest(std::string_view name, std::string digest) {
  parts_.emplace_back(std::string(name), std::move(digest));
  return *this;
}

Key& Key::add(std::string_view name, std::uint64_t value) { return add(name, std::to_string(value)); }

std::string Key::digest() const {
  // Names are the program's own words and digests are 32 hex digits: "name digest" lines cannot run
  // into each other.
  std::string t = kind_ + "\n";
  for (const auto& [n, d] : parts_) t += n + " " + d + "\n";
  return cache::digest(t);
}

std::string Key::describe() const {
  std::string s;
  for (const auto& [n, d] : parts_) s += n + " " + d + "\n";
  return s;
}

std::string default_dir() {
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x == '/') return std::string(x) + "/shadebook";
  if (const char* h = std::getenv("HOME"); h && *h) return std::string(h) + "/.cache/shadebook";
  return {};
}

std::string entry_text(std::string_view kind, std::string_view digest, std::string_view payload) {
  std::string t;
  t.reserve(payload.size() + 128);
  t.append(kMagic).append(" ").append(kind).append(" ").append(digest).append(" ");
  t += std::to_string(payload.size()) + " " + cache::digest(payload) + "\n";
  t.append(payload);
  return t;
}

std::optional<std::string> entry_payload(std::string_view text, std::string_view kind, std::string_view digest) {
  const auto nl = text.find('\n');
  if (nl == std::string_view::npos) return std::nullopt;
  const std::string_view head = text.substr(0, nl), body = text.substr(nl + 1);
  std::string expect = std::string(kMagic) + " " + std::string(kind) + " " + std::string(digest) + " " +
                       std::to_string(body.size()) + " ";
  if (head.size() != expect.size() + 32 || head.substr(0, expect.size()) != expect) return std::nullopt;
  if (head.substr(expect.size()) != cache::digest(body)) return std::nullopt;
  return std::string(body);
}

Store::Store(Options o) : options_(std::move(o)) {
  if (options_.dir.empty()) {
    problem_ = "no folder for the results cache (set XDG_CACHE_HOME or HOME, or give --cache DIR)";
    return;
  }
  const std::string root = options_.dir + "/" + std::string(kFormat);
  std::string why = make_dirs(options_.dir);
  if (why.empty()) why = make_dirs(root);
  if (why.empty() && ::access(root.c_str(), R_OK | W_OK | X_OK) != 0) why = errno_text(errno);
  if (!why.empty()) {
    problem_ = "cannot use the results cache '" + options_.dir + "': " + why;
    return;
  }
  on_ = opened_ = true;
}

bool Store::on() const {
  std::lock_guard<std::mutex> l(mutex_);
  return on_;
}

std::string Store::problem() const {
  std::lock_guard<std::mutex> l(mutex_);
  return problem_;
}

Counts Store::counts() const {
  std::lock_guard<std::mutex> l(mutex_);
  return counts_;
}

void Store::turn_off(std::string why) {
  std::lock_guard<std::mutex> l(mutex_);
  if (!on_) return;
  on_ = false;
  problem_ = std::move(why);
}

std::string Store::entry_path(const Key& key) const {
  const std::string d = key.digest();
  return options_.dir + "/" + std::string(kFormat) + "/" + key.kind() + "/" + d.substr(0, 2) + "/" + d.substr(2);
}

std::optional<std::string> Store::get(const Key& key) {
  if (!on() || !valid_kind(key.kind())) {
    std::lock_guard<std::mutex> l(mutex_);
    ++counts_.misses;
    return std::nullopt;
  }
  const std::string path = entry_path(key);
  std::string text;
  std::optional<std::string> payload;
  bool damaged = false;
  if (io::read_file(path, text, kEntryLimit).empty()) {
    payload = entry_payload(text, key.kind(), key.digest());
    if (!payload) {
      damaged = true;
      ::unlink(path.c_str());  // a job killed mid-write cannot leave one (rename), but a disk can
    } else {
      ::utimensat(AT_FDCWD, path.c_str(), nullptr, 0);  // its last use, for trim()
    }
  }
  std::lock_guard<std::mutex> l(mutex_);
  if (payload) ++counts_.hits;
  else ++counts_.misses;
  if (damaged) ++counts_.damaged;
  return payload;
}

void Store::put(const Key& key, std::string_view payload) {
  if (!on() || !valid_kind(key.kind())) return;
  const std::string path = entry_path(key);
  const std::string dir = io::parent_folder(path);
  std::string why = make_dirs(dir);
  if (why.empty()) why = io::atomic_write(path, entry_text(key.kind(), key.digest(), payload));
  else why = "cannot make '" + dir + "': " + why;
  if (!why.empty()) {
    turn_off("the results cache '" + options_.dir + "' failed (" + why + "); the run goes on without it");
    return;
  }
  std::lock_guard<std::mutex> l(mutex_);
  ++counts_.stored;
}

std::string Store::finish() {
  if (!on()) return problem();
  const std::string root = options_.dir + "/" + std::string(kFormat);
  const Counts mine = counts();
  return locked(root, [&]() -> std::string {
    std::string old;
    (void)io::read_file(root + "/stats", old, io::limits::text);
    Totals t = Totals::parse(old);
    t.c.hits += mine.hits;
    t.c.misses += mine.misses;
    t.c.stored += mine.stored;
    t.c.damaged += mine.damaged;
    std::string why = io::atomic_write(root + "/stats", t.text());
    if (!why.empty()) return why;
    std::vector<FileInfo> files;
    list_entries(root, files, true);
    std::uint64_t total = 0;
    const auto now = static_cast<std::int64_t>(::time(nullptr)) * 1000000000;
    for (auto it = files.begin(); it != files.end();) {
      // A temporary an hour old is one whose writer died between mkstemp and rename.
      if (it->temporary) {
        if (now - it->used_ns > 3600LL * 1000000000) ::unlink(it->path.c_str());
        it = files.erase(it);
        continue;
      }
      total += it->bytes;
      ++it;
    }
    if (total <= options_.max_bytes) return {};
    std::sort(files.begin(), files.end(), [](const FileInfo& a, const FileInfo& b) { return a.used_ns < b.used_ns; });
    const std::uint64_t goal = options_.max_bytes / 10 * 9;
    for (const auto& f : files) {
      if (total <= goal) break;
      if (::unlink(f.path.c_str()) == 0) total -= f.bytes;
    }
    return {};
  });
}

Stats Store::stats() const {
  Stats s;
  if (options_.dir.empty()) return s;
  const std::string root = options_.dir + "/" + std::string(kFormat);
  std::vector<FileInfo> files;
  list_entries(root, files, false);
  s.entries = files.size();
  for (const auto& f : files) s.bytes += f.bytes;
  std::string t;
  if (io::read_file(root + "/stats", t, io::limits::text).empty()) s.total = Totals::parse(t).c;
  return s;
}

std::string Store::clear() {
  if (!on()) return problem();
  const std::string root = options_.dir + "/" + std::string(kFormat);
  return locked(root, [&]() -> std::string {
    std::vector<FileInfo> files;
    list_entries(root, files, true);
    for (const auto& f : files)
      if (::unlink(f.path.c_str()) != 0 && errno != ENOENT) return "cannot remove '" + f.path + "': " + errno_text(errno);
    if (::unlink((root + "/stats").c_str()) != 0 && errno != ENOENT) return "cannot remove the totals: " + errno_text(errno);
    return {};
  });
}

std::vector<Store::Entry> Store::entries(std::string_view kind) const {
  std::vector<Entry> out;
  if (options_.dir.empty() || !valid_kind(kind)) return out;
  const std::string root = options_.dir + "/" + std::string(kFormat);
  std::vector<FileInfo> files;
  list_entries(root, files, false);
  const std::string prefix = root + "/" + std::string(kind) + "/";
  for (const auto& f : files) {
    if (f.path.compare(0, prefix.size(), prefix) != 0) continue;
    std::string rest = f.path.substr(prefix.size());  // "xx/yyyy..."
    if (rest.size() != 33 || rest[2] != '/') continue;
    const std::string d = rest.substr(0, 2) + rest.substr(3);
    std::string text;
    if (!io::read_file(f.path, text, kEntryLimit).empty()) continue;
    if (auto p = entry_payload(text, kind, d)) out.push_back({d, std::move(*p)});
  }
  std::sort(out.begin(), out.end(), [](const Entry& a, const Entry& b) { return a.digest < b.digest; });
  return out;
}

}  // namespace shadebook::cache
