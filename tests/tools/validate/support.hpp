// Helpers for the validate tests: a scratch folder of shader files, and running the CLI.
#pragma once

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace sbtest {

// A fresh folder under the build tree, test-scratch/NAME.XXXXXX, removed at the end of the test.
// Its name is its own (mkdtemp): tests that ctest runs side by side never share a folder, even
// when two suites' tests give the same NAME (CheckShards and ValidateShards did, and the user's
// CI pass, which ran them at once, failed).
struct Scratch {
  std::filesystem::path dir;
  explicit Scratch(const std::string& name) {
    const std::filesystem::path root = std::filesystem::path(SHADEBOOK_BINARY_DIR) / "test-scratch";
    std::filesystem::create_directories(root);
    std::string t = (root / (name + ".XXXXXX")).string();
    if (::mkdtemp(t.data()) == nullptr) throw std::runtime_error("mkdtemp " + t + ": " + std::strerror(errno));
    dir = t;
  }
  ~Scratch() {
    std::error_code ec;
    std::filesystem::permissions(dir, std::filesystem::perms::owner_all, std::filesystem::perm_options::add, ec);
    std::filesystem::remove_all(dir, ec);
  }
  std::string write(const std::string& rel, const std::string& data) const {
    auto p = dir / rel;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << data;
    return p.string();
  }
  std::string path(const std::string& rel) const { return (dir / rel).string(); }
};

inline std::string slurp(const std::string& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

struct Run {
  int rc = -1;
  std::string out, err;
};

// Runs "shadebook ARGS" in folder `cwd`; ARGS is shell text.
inline Run shadebook(const std::string& args, const std::string& cwd) {
  std::string errfile = cwd + "/.stderr." + std::to_string(::getpid());
  std::string cmd = "cd '" + cwd + "' && '" SHADEBOOK_EXE "' " + args + " 2>'" + errfile + "'";
  Run r;
  std::FILE* p = ::popen(cmd.c_str(), "r");
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  int st = ::pclose(p);
  r.rc = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  r.err = slurp(errfile);
  std::remove(errfile.c_str());
  return r;
}

// A library-style file that compiles for every target.
inline const char* kCleanLib =
    "/* clean.glsl: a test library file.\n"
    " * targets:  gl110 gl120 gl330 gl450 es100 es300 vk450\n"
    " * ops:      sb_clean: mul 1, add 1\n"
    " * ops:      sb_cleanMix: clamp 1, mix 1 */\n"
    "#ifndef SB_TEST_CLEAN_GLSL\n"
    "#define SB_TEST_CLEAN_GLSL\n"
    "float sb_clean(float x) { return x * 0.5 + 0.25; }\n"
    "vec3 sb_cleanMix(vec3 a, vec3 b, float t) { return mix(a, b, clamp(t, 0.0, 1.0)); }\n"
    "#endif\n";

}  // namespace sbtest
