#include "bench_support.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>

extern char** environ;

namespace shadebook::cli::bench {

Timed run(const std::vector<std::string>& argv, const std::string& cwd) {
  Timed t;
  std::vector<char*> av;
  for (const auto& a : argv) av.push_back(const_cast<char*>(a.c_str()));
  av.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
  if (!cwd.empty()) posix_spawn_file_actions_addchdir_np(&fa, cwd.c_str());
  const auto t0 = std::chrono::steady_clock::now();
  pid_t pid = 0;
  int st = -1;
  struct rusage ru {};
  if (posix_spawnp(&pid, av[0], &fa, nullptr, av.data(), environ) == 0) ::wait4(pid, &st, 0, &ru);
  t.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  t.cpu_s = static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
            static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec) / 1e6;
  t.max_rss_kib = ru.ru_maxrss;
  posix_spawn_file_actions_destroy(&fa);
  t.status = st >= 0 && WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return t;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string fixed(double v, int decimals) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", decimals, v);
  return b;
}

std::string self_exe() {
  char buf[4096];
  ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  return n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : "shadebook";
}

std::string load_average() {
  std::string load = "?";
  if (std::FILE* f = std::fopen("/proc/loadavg", "r")) {
    char b[64] = {};
    if (std::fgets(b, sizeof b, f)) load = std::string(b).substr(0, std::string(b).find(' '));
    std::fclose(f);
  }
  return load;
}

bool on_path(const std::string& program) { return run({program, "--version"}).status == 0; }

std::string scratch_dir(const std::string& what) {
  const char* tmp = std::getenv("TMPDIR");
  std::string tmpl = std::string(tmp && *tmp ? tmp : "/tmp") + "/shadebook-bench-" + what + "-XXXXXX";
  if (::mkdtemp(tmpl.data()) == nullptr) {
    std::fprintf(stderr, "shadebook bench %s: error: cannot create a scratch folder\n", what.c_str());
    return "";
  }
  return tmpl;
}

}  // namespace shadebook::cli::bench
