// shadebook/io/file_set.hpp: a set of files written as one output (docs' site, render's pictures):
// all or nothing. Every path is checked before anything is written; the files are written into a
// staging folder beside the output folder, then renamed into place, so a failed run leaves no
// part of the set (docs -o DIR, with a file where DIR/plots goes, used to write 18 to 33 pages
// before it failed).
#pragma once

#include <map>
#include <string>
#include <string_view>

namespace shadebook::io {

// Writes `files` (a path inside `dir` -> its bytes) under `dir`, made with the folders above it
// where missing (said on stderr, as make_output_dir says it, `who` being "shadebook docs").
// Files already in `dir` that the set does not name are kept. Returns "" or why nothing was
// written ("cannot write 'site/plots/a.svg': 'site/plots' is a file, not a folder").
std::string write_file_set(const std::string& dir, const std::map<std::string, std::string>& files, std::string_view who);

}  // namespace shadebook::io
