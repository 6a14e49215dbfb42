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

std::string read_file(const std::string& path, std::string& data, int dir_fd) {
  data.clear();
  const int fd = ::openat(dir_fd, path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return std::strerror(errno);
  // A regular file: one read asking a byte more than fstat's size, which ends when it gets the
  // size (a file that grew since goes on to its end). Anything else: to the read that gives 0.
  struct stat st {};
  const bool regular = ::fstat(fd, &st) == 0 && S_ISREG(st.st_mode);
  const std::size_t size = regular ? static_cast<std::size_t>(st.st_size) : 0;
  std::size_t want = regular ? size + 1 : 65536;
  std::size_t have = 0;
  while (true) {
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

std::string MappedFile::open(const std::string& path) {
  release();
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return std::strerror(errno);
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    const int e = S_ISDIR(st.st_mode) ? EISDIR : errno != 0 ? errno : EINVAL;
    ::close(fd);
    return std::strerror(e);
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

std::string atomic_write(const std::string& path, std::string_view data) {
  if (path == "-") {
    if (std::fwrite(data.data(), 1, data.size(), stdout) != data.size() || std::fflush(stdout) != 0)
      return "cannot write to standard output: " + std::string(std::strerror(errno));
    return {};
  }
  const std::string dir = parent_folder(path);
  struct stat st {};
  if (::stat(dir.c_str(), &st) != 0) return "cannot write '" + path + "': folder '" + dir + "' does not exist";
  if (!S_ISDIR(st.st_mode)) return "cannot write '" + path + "': '" + dir + "' is not a folder";
  if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
    return "cannot write '" + path + "': it is a folder";
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    // A device or a pipe (/dev/null, /dev/stdout, a FIFO): write into it; renaming over it would
    // replace the device with a file.
    int fd = ::open(path.c_str(), O_WRONLY);
    if (fd < 0) return "cannot write '" + path + "': " + std::strerror(errno);
    const bool ok = write_all(fd, data);
    const int e = errno;
    ::close(fd);
    return ok ? std::string() : "cannot write '" + path + "': " + std::strerror(e);
  }

  std::string tmp = dir + "/." + path.substr(path.find_last_of('/') + 1) + ".tmp.XXXXXX";
  int fd = ::mkstemp(tmp.data());
  if (fd < 0) return "cannot write '" + path + "': " + std::strerror(errno);
  const bool written = write_all(fd, data);
  const int write_errno = errno;
  // Keep the mode an ordinary new file would get (mkstemp makes 0600).
  mode_t mask = ::umask(0);
  ::umask(mask);
  ::fchmod(fd, 0666 & ~mask);
  if (!written || ::close(fd) != 0) {
    ::unlink(tmp.c_str());
    return "cannot write '" + path + "': " + std::strerror(written ? errno : write_errno);
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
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
