// shadebook/io/atomic_file.hpp: write an output so that a failed run never leaves it half-written;
// read a file whole.
#pragma once

#include <string>
#include <cstddef>
#include <string_view>

namespace shadebook::io {

// Writes `data` to a temporary file beside `path`, then renames it over `path`. On failure the
// previous `path` (if any) is untouched, the temporary is removed, and the reason is returned
// ("cannot write 'out/x.glsl': folder 'out' does not exist"); an empty string means success.
// "-" writes to standard output.
std::string atomic_write(const std::string& path, std::string_view data);

// What a command does before it writes into an output folder: makes `dir` and the folders above
// it where missing and, when it made any, says so on stderr ("shadebook render: created folder
// 'out'", `who` being "shadebook render"). Returns "" or why the folder cannot be had.
std::string make_output_dir(const std::string& dir, std::string_view who);

// A command's output file: the folders above `path` made where missing (make_output_dir), then
// atomic_write. Every command that writes a file the user names goes through this.
std::string write_output(const std::string& path, std::string_view data, std::string_view who);

// The folder a file `path` goes into: "out" for "out/x.glsl", "." for "x.glsl", "/" for "/x".
std::string parent_folder(const std::string& path);

// Writes all of `data` to the file descriptor (a pipe between processes), through short writes
// and EINTR; false when the descriptor fails (a reader that went away).
bool write_all(int fd, std::string_view data);

// Reads the whole file `path` into `data` (replacing what it held), in as few system calls as its
// size allows (the tools read many small files, and a system call costs microseconds in a VM);
// a relative `path` is taken from the folder open as `dir_fd` when one is given (openat: no walk
// of the folders above it). Returns "" or the system's reason ("No such file or directory");
// `data` is then empty.
std::string read_file(const std::string& path, std::string& data, int dir_fd = -100 /* AT_FDCWD */);

// A whole file mapped read-only and populated at once: no copy and no page faults, for the
// tools' own large files that are only ever replaced by rename (atomic_write), never rewritten in
// place (a mapped file truncated under its reader faults it). Empty when not open.
class MappedFile {
 public:
  MappedFile() = default;
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;
  MappedFile(MappedFile&& o) noexcept;
  MappedFile& operator=(MappedFile&& o) noexcept;
  ~MappedFile();
  // Maps `path` (what was mapped before is let go); "" or the system's reason.
  std::string open(const std::string& path);
  std::string_view text() const { return {data_, size_}; }

 private:
  void release();
  const char* data_ = nullptr;
  std::size_t size_ = 0;
  bool mapped_ = false;
};

}  // namespace shadebook::io
