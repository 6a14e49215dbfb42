// shadebook check: the main job. Until the GPU harness lands, it runs what exists: every library
// file flattened through the preprocessor for every target.
#include <dirent.h>
#include <sys/stat.h>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "command.hpp"
#include "shadebook/preprocess/preprocess.hpp"

namespace shadebook::cli {
namespace {

void walk(const std::string& dir, std::vector<std::string>& out) {
  DIR* d = ::opendir(dir.c_str());
  if (d == nullptr) return;
  while (dirent* e = ::readdir(d)) {
    std::string name = e->d_name;
    if (name == "." || name == "..") continue;
    std::string p = dir + "/" + name;
    struct stat st {};
    if (::stat(p.c_str(), &st) != 0) continue;
    if (S_ISDIR(st.st_mode)) walk(p, out);
    else if (name.size() > 5 && name.compare(name.size() - 5, 5, ".glsl") == 0) out.push_back(p);
  }
  ::closedir(d);
  std::sort(out.begin(), out.end());
}

int run(Args args) {
  for (const auto& a : args) {
    if (a == "-h" || a == "--help") {
      std::puts("usage: shadebook check\n\nFlattens every library file for every target (the GPU conformance run joins here).");
      return 0;
    }
    return usage_error("check", "unknown option '" + a + "'");
  }
  const std::string lib = pp::library_glsl_dir();
  if (lib.empty()) {
    std::fprintf(stderr, "shadebook check: error: cannot find the library's glsl/ folder\n");
    return 1;
  }
  std::vector<std::string> files;
  walk(lib, files);
  int failures = 0, runs = 0;
  for (pp::Target t : pp::all_targets) {
    pp::FileSystemHost host;
    host.print_to = stderr;
    pp::Options o;
    o.include_dirs = {lib};
    o.target = t;
    pp::Preprocessor pre(host, o);
    for (const auto& f : files) {
      ++runs;
      if (!pre.run(f).ok) ++failures;
    }
  }
  std::printf("shadebook check: %zu library files x %zu targets flattened: %d failed\n", files.size(),
              std::size(pp::all_targets), failures);
  (void)runs;
  return failures == 0 ? 0 : 1;
}

Registration reg{"check", "validate and run the library (the main job)", run};

}  // namespace
}  // namespace shadebook::cli
