// shadebook/io/atomic_file.hpp: write an output so that a failed run never leaves it half-written.
#pragma once

#include <string>
#include <string_view>

namespace shadebook::io {

// Writes `data` to a temporary file beside `path`, then renames it over `path`. On failure the
// previous `path` (if any) is untouched, the temporary is removed, and the reason is returned
// ("cannot write 'out/x.glsl': folder 'out' does not exist"); an empty string means success.
// "-" writes to standard output.
std::string atomic_write(const std::string& path, std::string_view data);

// Writes all of `data` to the file descriptor (a pipe between processes), through short writes
// and EINTR; false when the descriptor fails (a reader that went away).
bool write_all(int fd, std::string_view data);

}  // namespace shadebook::io
