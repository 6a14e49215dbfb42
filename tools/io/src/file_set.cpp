#include "shadebook/io/file_set.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <vector>

#include "shadebook/io/atomic_file.hpp"
#include "shadebook/io/text.hpp"

namespace shadebook::io {

std::string write_file_set(const std::string& dir, const std::map<std::string, std::string>& files, std::string_view who) {
  namespace fs = std::filesystem;
  // 1. Every path first: the folder itself, then each file and the folders on its way.
  if (std::string why = check_output(dir, {}, true); !why.empty()) return why;
  for (const auto& [rel, bytes] : files)
    if (std::string why = check_output(dir + "/" + rel, {}); !why.empty()) return why;
  // 2. Everything into a staging folder beside `dir` (the same file system: renames, not copies);
  // "out/" is the folder "out" (said as given).
  std::string folder = dir;
  while (folder.size() > 1 && folder.back() == '/') folder.pop_back();
  const std::string parent = parent_folder(folder);
  if (std::string e = make_output_dir(parent, who); !e.empty()) return "cannot write '" + dir + "': " + e;
  const std::string base = folder.substr(folder.find_last_of('/') + 1);
  std::string staging = parent + "/." + base + ".staging.XXXXXX";
  if (::mkdtemp(staging.data()) == nullptr) return "cannot write '" + dir + "': " + std::strerror(errno);
  std::error_code ec;
  auto fail = [&](const std::string& why) {
    fs::remove_all(staging, ec);
    return why;
  };
  // mkdtemp makes 0700; the site's folders are as any folder the user makes.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  ::chmod(staging.c_str(), 0777 & ~mask);
  for (const auto& [rel, bytes] : files) {
    const std::string full = staging + "/" + rel;
    if (std::string e = make_dirs(parent_folder(full)); !e.empty()) return fail("cannot write '" + dir + "/" + rel + "': " + e);
    if (std::string e = atomic_write(full, bytes); !e.empty()) return fail(e);
  }
  // 3. Into place: the whole folder at once when there is none yet; else file by file (each a
  // rename, which cannot fail on what step 1 checked but for the disk itself).
  struct stat st {};
  if (::stat(folder.c_str(), &st) != 0) {
    if (::rename(staging.c_str(), folder.c_str()) != 0) return fail("cannot write '" + dir + "': " + std::strerror(errno));
    std::fprintf(stderr, "%.*s: created folder '%s'\n", static_cast<int>(who.size()), who.data(), dir.c_str());
    return "";
  }
  for (const auto& [rel, bytes] : files) {
    const std::string to = folder + "/" + rel;
    if (std::string e = make_dirs(parent_folder(to)); !e.empty()) return fail("cannot write '" + to + "': " + e);
    if (::rename((staging + "/" + rel).c_str(), to.c_str()) != 0)
      return fail("cannot write '" + to + "': " + std::strerror(errno));
  }
  fs::remove_all(staging, ec);
  return "";
}

}  // namespace shadebook::io
