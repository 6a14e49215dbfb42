#include "shadebook/io/atomic_file.hpp"

#include "shadebook/io/text.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

namespace shadebook::io {

static_assert(AT_FDCWD == -100, "read_file's default dir_fd");

namespace {

std::string kind_of(mode_t m) {
  if (S_ISDIR(m)) return "a folder";
  if (S_ISCHR(m)) return "a character device";
  if (S_ISBLK(m)) return "a block device";
  if (S_ISFIFO(m)) return "a pipe";
  if (S_ISSOCK(m)) return "a socket";
  return S_ISREG(m) ? "" : "not a file";
}

std::string size_text(std::size_t bytes) {
  if (bytes >= limits::MiB) return std::to_string(bytes / limits::MiB) + " MiB";
  return std::to_string(bytes) + " bytes";
}

std::string over(std::size_t size, const Limit& limit) {
  return "it is " + (size == 0 ? "more than " + size_text(limit.bytes) : size_text(size)) + ", over the " +
         size_text(limit.bytes) + " limit for " + std::string(limit.what);
}

}  // namespace

namespace {

// Whether a file of this kind and size can be read under `limit`: "" or the reason.
std::string fits(const struct stat& st, const Limit& limit) {
  const bool stream = S_ISFIFO(st.st_mode) || S_ISCHR(st.st_mode) || S_ISSOCK(st.st_mode);
  if (!S_ISREG(st.st_mode) && !(stream && limit.streams))
    return S_ISDIR(st.st_mode) ? std::string(std::strerror(EISDIR)) : "it is not a regular file (" + kind_of(st.st_mode) + ")";
  if (S_ISREG(st.st_mode) && static_cast<std::size_t>(st.st_size) > limit.bytes) return over(static_cast<std::size_t>(st.st_size), limit);
  return {};
}

}  // namespace

std::string check_input(const std::string& path, const Limit& limit) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return std::strerror(errno);
  return fits(st, limit);
}

std::string not_regular(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return "";
  return kind_of(st.st_mode);
}

std::string read_file(const std::string& path, std::string& data, const Limit& limit, int dir_fd) {
  data.clear();
  const int fd = ::openat(dir_fd, path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) return std::strerror(errno);
  // A regular file: one read asking a byte more than fstat's size, which ends when it gets the
  // size (a file that grew since goes on to its end). A stream: to the read that gives 0.
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const int e = errno;
    ::close(fd);
    return std::strerror(e);
  }
  const bool regular = S_ISREG(st.st_mode);
  if (std::string why = fits(st, limit); !why.empty()) {
    ::close(fd);
    return why;
  }
  if (!regular) ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);  // opened without waiting for a writer
  const std::size_t size = regular ? static_cast<std::size_t>(st.st_size) : 0;
  std::size_t want = regular ? size + 1 : 65536;
  std::size_t have = 0;
  while (true) {
    if (have + want > limit.bytes + 1) want = limit.bytes + 1 - have;
    data.resize(have + want);
    const ssize_t n = ::read(fd, data.data() + have, want);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int e = errno;
      ::close(fd);
      data.clear();
      return std::strerror(e);
    }
    have += static_cast<std::size_t>(n);
    if (have > limit.bytes) {
      ::close(fd);
      data.clear();
      data.shrink_to_fit();
      return over(0, limit);
    }
    if (n == 0 || (regular && have == size && static_cast<std::size_t>(n) < want)) break;
    want = 65536;
  }
  data.resize(have);
  ::close(fd);
  return {};
}

MappedFile::MappedFile(MappedFile&& o) noexcept : data_(o.data_), size_(o.size_), mapped_(o.mapped_) {
  o.data_ = nullptr;
  o.size_ = 0;
  o.mapped_ = false;
}

MappedFile& MappedFile::operator=(MappedFile&& o) noexcept {
  if (this != &o) {
    release();
    data_ = o.data_;
    size_ = o.size_;
    mapped_ = o.mapped_;
    o.data_ = nullptr;
    o.size_ = 0;
    o.mapped_ = false;
  }
  return *this;
}

MappedFile::~MappedFile() { release(); }

void MappedFile::release() {
  if (mapped_) ::munmap(const_cast<char*>(data_), size_);
  data_ = nullptr;
  size_ = 0;
  mapped_ = false;
}

std::string MappedFile::open(const std::string& path, const Limit& limit) {
  release();
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) return std::strerror(errno);
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const int e = errno;
    ::close(fd);
    return std::strerror(e);
  }
  if (std::string why = fits(st, Limit{limit.bytes, limit.what, false}); !why.empty()) {
    ::close(fd);
    return why;
  }
  if (st.st_size > 0) {
    void* p = ::mmap(nullptr, static_cast<std::size_t>(st.st_size), PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
    if (p == MAP_FAILED) {
      const int e = errno;
      ::close(fd);
      return std::strerror(e);
    }
    data_ = static_cast<const char*>(p);
    size_ = static_cast<std::size_t>(st.st_size);
    mapped_ = true;
  }
  ::close(fd);
  return {};
}

std::string parent_folder(const std::string& path) {
  auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

std::string make_output_dir(const std::string& dir, std::string_view who) {
  if (dir.empty() || dir == "." || dir == "/") return {};
  bool created = false;
  std::string err = make_dirs(dir, &created);
  if (created)
    std::fprintf(stderr, "%.*s: created folder '%s'\n", static_cast<int>(who.size()), who.data(), dir.c_str());
  return err;
}

std::string write_output(const std::string& path, std::string_view data, std::string_view who) {
  if (path != "-")
    if (std::string err = make_output_dir(parent_folder(path), who); !err.empty())
      return "cannot write '" + path + "': " + err;
  return atomic_write(path, data);
}

namespace {

// The file a path names, through symbolic links (a dangling link: the path it points at).
std::string through_links(const std::string& path) {
  std::string p = path;
  for (int hops = 0; hops < 40; ++hops) {  // like ELOOP
    struct stat st {};
    if (::lstat(p.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return p;
    char buf[4096];
    const ssize_t n = ::readlink(p.c_str(), buf, sizeof buf - 1);
    if (n <= 0) return p;
    std::string to(buf, static_cast<std::size_t>(n));
    if (to[0] != '/') {
      const std::string dir = parent_folder(p);
      to = (p.find('/') == std::string::npos ? std::string() : dir + "/") + to;
    }
    p = to;
  }
  return p;
}

bool read_only(const struct stat& st) { return S_ISREG(st.st_mode) && (st.st_mode & 0222) == 0; }

}  // namespace

std::string check_output(const std::string& path, const std::vector<std::string>& inputs, bool folder) {
  if (path == "-" || path.empty()) return {};
  const std::string cannot = "cannot write '" + path + "': ";
  if (!folder && path.back() == '/') return cannot + "it names a folder; give the file's name";
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    if (!folder && S_ISDIR(st.st_mode)) return cannot + "it is a folder";
    if (folder && !S_ISDIR(st.st_mode)) return cannot + "it is a file, not a folder";
    if (read_only(st)) return cannot + "it is read-only (make it writable or remove it first)";
    if (!S_ISREG(st.st_mode)) return {};  // a device or a pipe: written into, replacing nothing
    for (const auto& in : inputs) {
      struct stat is {};
      if (in != "-" && ::stat(in.c_str(), &is) == 0 && is.st_dev == st.st_dev && is.st_ino == st.st_ino)
        return cannot + (in == path ? "it is an input of this run" : "it is the input '" + in + "' (the same file)") +
               "; nothing written";
    }
    return {};
  }
  // Not there yet: the folders above it must be folders, or not there (made when written).
  for (std::string dir = parent_folder(through_links(path));; dir = parent_folder(dir)) {
    if (::stat(dir.c_str(), &st) == 0) {
      if (!S_ISDIR(st.st_mode)) return cannot + "cannot create folder '" + dir + "': a file is in the way";
      return {};
    }
    if (dir == "." || dir == "/" || dir.find('/') == std::string::npos) return {};
  }
}

std::string atomic_write(const std::string& path, std::string_view data) {
  if (path == "-") {
    if (std::fwrite(data.data(), 1, data.size(), stdout) != data.size() || std::fflush(stdout) != 0)
      return "cannot write to standard output: " + std::string(std::strerror(errno));
    return {};
  }
  // Onto a symbolic link: through it, so the link stays and the file it names is replaced.
  const std::string target = through_links(path);
  const std::string dir = parent_folder(target);
  struct stat st {};
  if (::stat(dir.c_str(), &st) != 0) return "cannot write '" + path + "': folder '" + dir + "' does not exist";
  if (!S_ISDIR(st.st_mode)) return "cannot write '" + path + "': '" + dir + "' is not a folder";
  if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
    return "cannot write '" + path + "': it is a folder";
  const bool exists = ::stat(path.c_str(), &st) == 0;
  if (exists && read_only(st)) return "cannot write '" + path + "': it is read-only (make it writable or remove it first)";
  if (exists && !S_ISREG(st.st_mode)) {
    // A device or a pipe (/dev/null, /dev/stdout, a FIFO): write into it; renaming over it would
    // replace the device with a file.
    int fd = ::open(path.c_str(), O_WRONLY);
    if (fd < 0) return "cannot write '" + path + "': " + std::strerror(errno);
    const bool ok = write_all(fd, data);
    const int e = errno;
    ::close(fd);
    return ok ? std::string() : "cannot write '" + path + "': " + std::strerror(e);
  }

  std::string tmp = dir + "/." + target.substr(target.find_last_of('/') + 1) + ".tmp.XXXXXX";
  int fd = ::mkstemp(tmp.data());
  if (fd < 0) return "cannot write '" + path + "': " + std::strerror(errno);
  const bool written = write_all(fd, data);
  const int write_errno = errno;
  // Keep the mode of the file replaced, else the mode an ordinary new file would get (mkstemp
  // makes 0600).
  mode_t mask = ::umask(0);
  ::umask(mask);
  ::fchmod(fd, exists ? st.st_mode & 07777 : 0666 & ~mask);
  if (!written || ::close(fd) != 0) {
    ::unlink(tmp.c_str());
    return "cannot write '" + path + "': " + std::strerror(written ? errno : write_errno);
  }
  if (::rename(tmp.c_str(), target.c_str()) != 0) {
    const int e = errno;
    ::unlink(tmp.c_str());
    return "cannot write '" + path + "': " + std::strerror(e);
  }
  return {};
}

bool write_all(int fd, std::string_view data) {
  while (!data.empty()) {
    const ssize_t n = ::write(fd, data.data(), data.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    data.remove_prefix(static_cast<std::size_t>(n));
  }
  return true;
}

}  // namespace shadebook::io
