#include "shadebook/bench/support.hpp"

#include "shadebook/io/process.hpp"
#include "shadebook/io/text.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <utility>

namespace shadebook::bench {

Timed run(const std::vector<std::string>& argv, const std::string& cwd) {
  Timed t;
  const auto t0 = std::chrono::steady_clock::now();
  io::Child c = io::spawn(argv.empty() ? "" : argv[0], argv, {cwd, false, false});
  const io::Ended e = c.wait();
  t.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  t.cpu_s = e.cpu_s;
  t.max_rss_kib = e.max_rss_kib;
  t.status = e.exited ? e.code : -1;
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

std::string cxx_floor() {
  const std::filesystem::path p = std::filesystem::path(self_exe()).parent_path() / "shadebook-startup-floor";
  std::error_code ec;
  return std::filesystem::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0 ? p.string() : "";
}

Startup startup(const std::vector<std::pair<std::string, std::vector<std::string>>>& commands, int rounds,
                const std::string& cwd) {
  Startup s;
  s.rounds = rounds;
  s.rows.push_back({"/bin/true", {"/bin/true"}, 0, 0, 0});
  if (std::string f = cxx_floor(); !f.empty()) {
    s.cxx_floor = true;
    s.rows.push_back({"minimal C++ program (iostream, the build's compiler)", {f, "a", "b"}, 0, 0, 0});
  }
  for (const auto& [what, argv] : commands) s.rows.push_back({what, argv, 0, 0, 0});
  std::vector<std::vector<double>> cpu(s.rows.size()), wall(s.rows.size());
  for (int r = 0; r < rounds; ++r)
    for (std::size_t i = 0; i < s.rows.size(); ++i) {
      const Timed t = run(s.rows[i].argv, cwd);
      cpu[i].push_back(t.cpu_s);
      wall[i].push_back(t.wall_s);
      if (t.status != 0) ++s.rows[i].failures;
    }
  for (std::size_t i = 0; i < s.rows.size(); ++i) {
    s.rows[i].cpu_ms = median(cpu[i]) * 1e3;
    s.rows[i].wall_ms = median(wall[i]) * 1e3;
  }
  s.load = load_average();
  return s;
}

std::string startup_text(const Startup& s) {
  std::string out = "start-up (CPU time of the process, user + system, and wall time; medians of " + std::to_string(s.rounds) +
                    " interleaved runs, load average " + s.load + " after them):\n";
  const StartupRow* f = s.floor();
  for (const auto& r : s.rows) {
    char line[512];
    std::snprintf(line, sizeof line, "  %-58s %7.3f ms CPU %7.3f ms wall", r.what.c_str(), r.cpu_ms, r.wall_ms);
    out += line;
    if (f && &r != f && f->cpu_ms > 0) out += "  " + fixed(r.cpu_ms / f->cpu_ms, 2) + "x the C++ floor";
    if (r.failures) out += "  (" + std::to_string(r.failures) + " failed)";
    out += "\n";
  }
  if (!f) out += "  (the minimal C++ program, shadebook-startup-floor, is built beside the program in a build tree only)\n";
  return out;
}

std::string startup_json(const Startup& s) {
  std::string out = "{\"rounds\": " + std::to_string(s.rounds) + ", \"load_average_1min\": " + s.load + ", \"rows\": [";
  const StartupRow* f = s.floor();
  for (std::size_t i = 0; i < s.rows.size(); ++i) {
    const auto& r = s.rows[i];
    out += std::string(i ? ", " : "") + "{\"what\": " + io::json_quote(r.what) + ", \"cpu_ms\": " + fixed(r.cpu_ms, 4) +
           ", \"wall_ms\": " + fixed(r.wall_ms, 4) + ", \"failures\": " + std::to_string(r.failures) +
           (f && f->cpu_ms > 0 ? ", \"cpu_over_cxx_floor\": " + fixed(r.cpu_ms / f->cpu_ms, 3) : std::string()) + "}";
  }
  return out + "]}";
}

}  // namespace shadebook::bench
