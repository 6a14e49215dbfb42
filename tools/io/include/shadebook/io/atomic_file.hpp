// shadebook/io/atomic_file.hpp: write an output so that a failed run never leaves it half-written;
// read a file whole.
#pragma once

#include <string>
#include <cstddef>
#include <string_view>
#include <vector>

#include "shadebook/io/limits.hpp"

namespace shadebook::io {

// Writes `data` to a temporary file beside `path`, then renames it over `path`. On failure the
// previous `path` (if any) is untouched, the temporary is removed, and the reason is returned
// ("cannot write 'out/x.glsl': folder 'out' does not exist"); an empty string means success.
// "-" writes to standard output.
std::string atomic_write(const std::string& path, std::string_view data);

// Writes `data` over `path`, as atomic_write does: onto a symbolic link, through it (the file it
// names is replaced, the link stays); an existing file keeps its mode; a file without any write
// permission is refused ("it is read-only"), as cp without -f refuses it.

// What every command checks of each output before it does any work, so that a run that cannot
// write all its outputs writes none: "" or why `path` cannot be written ("cannot write 'x': ...").
// Refused: an output that is one of `inputs` (the same file by device and inode, through
// symbolic links), a folder where a file is meant (or a file where a folder is meant: `folder`),
// a name ending in '/' for a file, a read-only file, a file in the way of the folders above it.
// "-" (standard output) and a device or pipe (/dev/null) pass.
std::string check_output(const std::string& path, const std::vector<std::string>& inputs, bool folder = false);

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
// of the folders above it). At most `limit.bytes` are read: a regular file larger than that is
// refused before it is read, a pipe or character device (with `limit.streams`; else refused as
// not a regular file) when it gives more. Returns "" or the reason, to follow "cannot read 'x': "
// ("No such file or directory", "Is a directory", "it is not a regular file (a character
// device)", "it is 70 MiB, over the 64 MiB limit for a shader source"); `data` is then empty.
std::string read_file(const std::string& path, std::string& data, const Limit& limit, int dir_fd = -100 /* AT_FDCWD */);

// Whether `path` could be read under `limit` (read_file's checks before it reads): "" or the
// reason, as read_file words it.
std::string check_input(const std::string& path, const Limit& limit);

// What a file is, when it is not a regular file ("a folder", "a character device", "a pipe"), or
// "" for a regular file or one that is not there; follows symbolic links.
std::string not_regular(const std::string& path);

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
  // Maps `path` (what was mapped before is let go), a regular file of at most `limit.bytes`; ""
  // or the reason, as read_file gives it.
  std::string open(const std::string& path, const Limit& limit);
  std::string_view text() const { return {data_, size_}; }

 private:
  void release();
  const char* data_ = nullptr;
  std::size_t size_ = 0;
  bool mapped_ = false;
};

}  // namespace shadebook::io
