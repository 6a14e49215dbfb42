// shadebook/io/limits.hpp: how much of each kind of file shadebook reads before it stops
// (docs/reliability.md lists every input, its limit and what a malformed one gets). A file is
// untrusted: a limit bounds the memory and time a read can take, so that /dev/zero, a 50 MB
// "shader" or a report of a billion cells is refused with a message, never an abort.
#pragma once

#include <cstddef>
#include <string_view>

namespace shadebook::io {

struct Limit {
  std::size_t bytes;      // the most read; a larger file is refused before it is read
  std::string_view what;  // for the message: "over the 16 MiB limit for a shader"
  bool streams = false;   // a pipe or character device is read too (up to `bytes`), not refused
};

namespace limits {
inline constexpr std::size_t MiB = std::size_t{1} << 20;
// A shader or a file it includes, a library file (the preprocessor's output limit, a fan-out
// bomb's, is the same 64 MiB).
inline constexpr Limit source{64 * MiB, "a shader source"};
// The same read from standard input (include -).
inline constexpr Limit source_stream{64 * MiB, "a shader source", true};
// A shader given to export --from: compiled by glslang whole, as validate does (validate's 16 MiB).
inline constexpr Limit compiled_shader{16 * MiB, "a shader export compiles"};
// A JSON report (check's, validate's: a shard's for report merge, --results, validate --costs);
// the whole default check is about 6 MiB.
inline constexpr Limit report{256 * MiB, "a JSON report"};
// check's cost table (--costs) and export's proof record (--proof): about 0.25 MiB each.
inline constexpr Limit cost_table{16 * MiB, "a cost table"};
inline constexpr Limit proof{64 * MiB, "a proof record"};
// The export index (export_index.txt: about 0.1 MiB), known deviations, a matrix for render,
// the library's README.
inline constexpr Limit index{64 * MiB, "an export index"};
inline constexpr Limit text{16 * MiB, "a text file"};
}  // namespace limits

}  // namespace shadebook::io
