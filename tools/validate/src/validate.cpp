// The validator's core: plan file x target checks, run them on a pool of threads, map every
// compiler message back to the user's files.
#include <dirent.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <thread>
#include <unordered_map>
#include <functional>
#include <future>

#include "internal.hpp"
#include "shadebook/browser/browser.hpp"
#include "shadebook/cache/cache.hpp"
#include "shadebook/io/atomic_file.hpp"
#include "shadebook/io/process.hpp"
#include "shadebook/validate/validate.hpp"

namespace shadebook::validate {

namespace {

constexpr std::string_view kExtensions[] = {".glsl", ".vert", ".frag", ".comp", ".geom", ".tesc", ".tese"};

bool ends_with(std::string_view s, std::string_view e) {
  return s.size() >= e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0;
}

bool is_shader_name(std::string_view name) {
  for (auto e : kExtensions)
    if (ends_with(name, e)) return true;
  return false;
}

// `ancestors`: the folders (device, inode) the walk is inside, so that a symbolic link back up
// the tree (`ln -s . loop`, /proc/self/root) is not walked again: two such links made the walk
// exponential in the path length.
void walk(const std::string& dir, std::vector<std::string>& out, std::set<std::pair<dev_t, ino_t>>& ancestors) {
  struct stat self {};
  if (::stat(dir.c_str(), &self) != 0 || !ancestors.insert({self.st_dev, self.st_ino}).second) return;
  DIR* d = ::opendir(dir.c_str());
  if (d == nullptr) {
    ancestors.erase({self.st_dev, self.st_ino});
    return;
  }
  std::vector<std::string> names;
  while (dirent* e = ::readdir(d)) {
    std::string name = e->d_name;
    if (name == "." || name == ".." || name[0] == '.') continue;
    names.push_back(name);
  }
  ::closedir(d);
  std::sort(names.begin(), names.end());
  for (const auto& name : names) {
    std::string p = dir == "." ? name : (ends_with(dir, "/") ? dir + name : dir + "/" + name);
    struct stat st {};
    if (::stat(p.c_str(), &st) != 0) continue;
    if (S_ISDIR(st.st_mode)) walk(p, out, ancestors);
    else if (S_ISREG(st.st_mode) && is_shader_name(name)) out.push_back(p);
  }
  ancestors.erase({self.st_dev, self.st_ino});
}

// Where the text has a definition of main (comments ignored).
bool has_main(std::string_view code) {
  std::size_t i = 0;
  while ((i = code.find("main", i)) != std::string_view::npos) {
    bool start = i == 0 || !(std::isalnum(static_cast<unsigned char>(code[i - 1])) || code[i - 1] == '_');
    std::size_t j = i + 4;
    bool end = j >= code.size() || !(std::isalnum(static_cast<unsigned char>(code[j])) || code[j] == '_');
    if (start && end) {
      std::size_t k = i;
      while (k > 0 && std::isspace(static_cast<unsigned char>(code[k - 1]))) --k;
      bool after_void = k >= 4 && code.compare(k - 4, 4, "void") == 0;
      while (j < code.size() && std::isspace(static_cast<unsigned char>(code[j]))) ++j;
      if (after_void && j < code.size() && code[j] == '(') return true;
    }
    i += 4;
  }
  return false;
}

Stage stage_of(const std::string& path, std::string_view code, Stage asked) {
  if (asked != Stage::automatic) return asked;
  if (ends_with(path, ".vert")) return Stage::vert;
  if (ends_with(path, ".frag")) return Stage::frag;
  if (ends_with(path, ".comp")) return Stage::comp;
  if (ends_with(path, ".geom")) return Stage::geom;
  if (ends_with(path, ".tesc")) return Stage::tesc;
  if (ends_with(path, ".tese")) return Stage::tese;
  if (!has_main(code)) return Stage::lib;
  // A .glsl with main: guess the stage from what it writes.
  if (code.find("local_size_x") != std::string_view::npos) return Stage::comp;
  if (code.find("gl_Position") != std::string_view::npos && code.find("gl_FragCoord") == std::string_view::npos)
    return Stage::vert;
  return Stage::frag;
}

// The file's own #version (number, es), if it has one before any code.
std::optional<std::pair<int, bool>> own_version(std::string_view code) {
  // A leading byte-order mark is not code (the preprocessor strips it): "#version 330" after one
  // is the file's version, not a file without one (which would be GLSL 1.10).
  std::size_t i = code.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
  while (i < code.size()) {
    std::size_t nl = code.find('\n', i);
    std::string_view line = code.substr(i, nl == std::string_view::npos ? std::string_view::npos : nl - i);
    i = nl == std::string_view::npos ? code.size() : nl + 1;
    std::size_t a = line.find_first_not_of(" \t\r");
    if (a == std::string_view::npos) continue;
    line = line.substr(a);
    if (line[0] != '#') {
      return std::nullopt;
    }
    std::size_t b = line.find_first_not_of(" \t", 1);
    if (b == std::string_view::npos || line.compare(b, 7, "version") != 0) continue;
    std::string_view rest = line.substr(b + 7);
    int n = 0;
    std::size_t k = rest.find_first_of("0123456789");
    if (k == std::string_view::npos) return std::nullopt;
    while (k < rest.size() && std::isdigit(static_cast<unsigned char>(rest[k]))) n = n * 10 + (rest[k++] - '0');
    bool es = rest.find("es", k) != std::string_view::npos || n == 100;
    return std::make_pair(n, es);
  }
  return std::nullopt;
}

std::optional<pp::Target> target_for_version(int n, bool es) {
  for (pp::Target t : pp::all_targets)
    if (t != pp::Target::vk450 && pp::target_version(t) == n && pp::target_is_es(t) == es) return t;
  return std::nullopt;
}

std::string target_list(const std::vector<pp::Target>& ts) {
  std::string s;
  for (auto t : ts) s += (s.empty() ? "" : " ") + std::string(pp::target_name(t));
  return s;
}

// Replace comments by spaces (newlines kept), for has_main and stage detection.
std::string strip_comments(std::string_view s) {
  std::string o(s);
  for (std::size_t i = 0; i + 1 < o.size(); ++i) {
    if (o[i] == '/' && o[i + 1] == '/') {
      while (i < o.size() && o[i] != '\n') o[i++] = ' ';
    } else if (o[i] == '/' && o[i + 1] == '*') {
      o[i] = o[i + 1] = ' ';
      i += 2;
      while (i + 1 < o.size() && !(o[i] == '*' && o[i + 1] == '/')) {
        if (o[i] != '\n') o[i] = ' ';
        ++i;
      }
      if (i + 1 < o.size()) o[i] = o[i + 1] = ' ';
      ++i;
    }
  }
  return o;
}

// Why a file cannot be validated at all (size, binary, encoding); "" when it can.
std::string input_problem(const std::string& data, std::size_t max) {
  if (data.size() > max)
    return "file is " + std::to_string(data.size() >> 20) + " MiB, over the " + std::to_string(max >> 20) +
           " MiB limit for a shader";
  // The preprocessor's own check (a leading byte-order mark is allowed: it strips it).
  const std::size_t bom = data.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
  if (auto p = pp::check_encoding(std::string_view(data).substr(bom))) {
    const std::size_t at = p->offset + bom;
    if (data[at] == '\0') return "binary file (NUL byte at offset " + std::to_string(at) + "), not GLSL source";
    char b[8];
    std::snprintf(b, sizeof b, "%02X", static_cast<unsigned>(static_cast<unsigned char>(data[at])));
    return "not UTF-8 text (" + p->message + ", byte 0x" + b + " at offset " + std::to_string(at) + ")";
  }
  return {};
}

bool read_file(const std::string& path, std::string& data, std::string& err, std::size_t max) {
  // Under the limit, and a regular file only (a device such as /dev/zero would never end).
  err = io::read_file(path, data, io::Limit{max, "a shader"});
  if (err.compare(0, 6, "it is ") == 0 && err.find(" limit for ") != std::string::npos) err = "file is " + err.substr(6);
  return err.empty();
}

bool under_library(const std::string& path, const std::string& library_dir) {
  char buf[4096];
  std::string canon = ::realpath(path.c_str(), buf) != nullptr ? buf : path;
  if (!library_dir.empty()) {
    std::string lib = ::realpath(library_dir.c_str(), buf) != nullptr ? buf : library_dir;
    if (canon.compare(0, lib.size() + 11, lib + "/shadebook/") == 0) return true;
  }
  return canon.find("/glsl/shadebook/") != std::string::npos;
}

// One unit of work: one file for one target.
struct Job {
  std::size_t file;
  std::size_t check;
  std::optional<pp::Target> target;  // nullopt: the file's own #version
  std::optional<WebTarget> web;      // webgl1/webgl2: `target` is its ES target, ANGLE compiles it
};

struct Planned {
  std::string code;  // comments stripped
  std::string canonical;  // realpath
  bool library = false;
  bool main = false;
};

// Per thread: one host and one preprocessor per target (the preprocessor caches file contents).
struct Worker {
  explicit Worker(const Options& o) : options(o) {}
  const Options& options;
  pp::FileSystemHost host;
  std::map<int, std::unique_ptr<pp::Preprocessor>> pre;  // key: target index, -1 for none
  compile::SourceCache sources;

  pp::Preprocessor& preprocessor(std::optional<pp::Target> t) {
    int key = t ? static_cast<int>(*t) : -1;
    auto& p = pre[key];
    if (!p) {
      pp::Options po;
      po.include_dirs = options.include_dirs;
      if (std::string lib = options.library_dir; !lib.empty()) po.include_dirs.push_back(lib);
      po.defines = options.defines;
      po.target = t;
      po.lines = pp::LineMode::numeric;
      po.source_table = false;
      p = std::make_unique<pp::Preprocessor>(host, po);
    }
    return *p;
  }
};

// Flattens, reuses and compiles `jobs` (checks of `rep`) on n threads; each fills its own Check
// (compiled, diagnostics, seconds, dependencies, reused bodies) and nothing else.
void execute(Report& rep, const std::vector<Planned>& plan, const std::vector<Job>& jobs, const Options& o, unsigned n) {
  // Run the jobs on a pool; each writes only its own slot, so the order is fixed.
  n = static_cast<unsigned>(std::min<std::size_t>(n, std::max<std::size_t>(1, jobs.size())));
  std::vector<std::unique_ptr<Worker>> workers;
  for (unsigned t = 0; t < n; ++t) workers.push_back(std::make_unique<Worker>(o));

  // glslang builds a target's built-in symbol tables (every stage's, about 0.13 s of CPU for the
  // seven targets) the first time any thread parses a unit for it, under one process-wide lock
  // that every parse takes first: one table at a time, and no parse starts while one is built.
  // With more than one thread, one more builds the tables the jobs need at once, while the others
  // preprocess; the last worker waits for it before it joins in, so no more than n threads work
  // at a time. It runs no check, and what it builds is what the first unit would have built.
  std::shared_future<void> tables;
  if (n > 1) {
    std::vector<pp::Target> needed;
    for (pp::Target t : pp::all_targets)
      if (std::any_of(jobs.begin(), jobs.end(), [&](const Job& j) { return j.target == t; })) needed.push_back(t);
    // The longest first (ms on the development machine), so that they overlap the preprocessing;
    // the short ones fit between the first compiles.
    auto cost = [](pp::Target t) {
      switch (t) {
        case pp::Target::gl450: return 52;
        case pp::Target::vk450: return 51;
        case pp::Target::gl330: return 17;
        case pp::Target::es300: return 5;
        default: return 1;  // gl110 gl120 es100
      }
    };
    std::stable_sort(needed.begin(), needed.end(), [&](pp::Target a, pp::Target b) { return cost(a) > cost(b); });
    if (!needed.empty())
      tables = std::async(std::launch::async, [needed = std::move(needed)] { compile::build_builtin_tables(needed); }).share();
  }
  auto parallel = [&](const std::vector<std::size_t>& list, auto&& fn) {
    std::atomic<std::size_t> next{0};
    auto work = [&](Worker& w) {
      for (std::size_t x; (x = next.fetch_add(1)) < list.size();) fn(w, list[x]);
    };
    unsigned m = static_cast<unsigned>(std::min<std::size_t>(n, list.size()));
    if (m <= 1) {
      work(*workers[0]);
    } else {
      std::vector<std::thread> pool;
      for (unsigned t = 0; t < m; ++t)
        pool.emplace_back([&, t] {
          if (t == n - 1 && tables.valid()) tables.wait();  // its place was the tables' thread
          work(*workers[t]);
        });
      for (auto& t : pool) t.join();
    }
  };
  auto unit_input = [&](const Job& j) {
    const FileReport& fr = rep.files[j.file];
    compile::Unit in;
    in.path = fr.path;
    in.stage = fr.stage;
    in.vulkan = j.target == pp::Target::vk450;
    in.append_main = fr.stage == Stage::lib && !plan[j.file].main;
    in.spirv_all_functions = o.spirv_all_functions;
    return in;
  };

  // 1. Flatten every unit (the preprocessor caches what it reads, per thread and target).
  std::vector<std::vector<std::string>> deps(jobs.size());
  std::vector<Prepared> prepared(jobs.size());
  std::vector<double> seconds(jobs.size());
  // per unit: the files that come after its own first code (see `late` below)
  std::vector<std::vector<std::string>> late_names(jobs.size());
  std::vector<std::size_t> all(jobs.size());
  for (std::size_t k = 0; k < jobs.size(); ++k) all[k] = k;
  parallel(all, [&](Worker& w, std::size_t k) {
    const Job& j = jobs[k];
    auto t0 = std::chrono::steady_clock::now();
    const compile::Unit in = unit_input(j);
    prepare_unit(w.host, w.preprocessor(j.target), in, rep.files[j.file].checks[j.check], deps[k], prepared[k]);
    if (o.reuse_included_bodies && in.append_main && prepared[k].ok)
      for (int si : sources_after_own_code(prepared[k].text, prepared[k].map, plan[j.file].canonical))
        late_names[k].push_back(prepared[k].map.sources[static_cast<std::size_t>(si)].canonical);
    seconds[k] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  });

  // 2. Reuse of included bodies: a library unit whose included files are checked on their own for
  // the same target in this run needs only their declarations. Providers: (file, target) -> job.
  std::unordered_map<std::string, int> canon_id;
  auto intern = [&](const std::string& c) { return canon_id.emplace(c, static_cast<int>(canon_id.size())).first->second; };
  auto lookup = [&](const std::string& c) {
    auto it = canon_id.find(c);
    return it == canon_id.end() ? -1 : it->second;
  };
  std::vector<int> self(jobs.size(), -1);
  std::vector<std::vector<int>> closure(jobs.size());  // sorted canonical ids of what the unit read, itself excluded
  std::map<std::pair<int, int>, std::size_t> provider;
  std::vector<char> eligible(jobs.size(), 0);
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    const Job& j = jobs[k];
    const compile::Unit in = unit_input(j);
    if (!o.reuse_included_bodies || !in.append_main || !j.target || j.web || !prepared[k].ok) continue;
    if (in.vulkan && o.spirv_all_functions) continue;  // every function goes into the SPIR-V: keep them whole
    eligible[k] = 1;
    self[k] = intern(plan[j.file].canonical);
    for (const auto& d : deps[k])
      if (int id = intern(d); id != self[k]) closure[k].push_back(id);
    std::sort(closure[k].begin(), closure[k].end());
    closure[k].erase(std::unique(closure[k].begin(), closure[k].end()), closure[k].end());
    provider.emplace(std::pair{self[k], static_cast<int>(*j.target)}, k);
  }
  // Files of a unit's closure that its own bodies cannot see in its own unit (included after its
  // first code): in an including unit they may come first, so their names count as foreign.
  std::vector<std::vector<int>> late(jobs.size());
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    for (const auto& c : late_names[k]) late[k].push_back(intern(c));
    std::sort(late[k].begin(), late[k].end());
  }
  // Levels: a unit runs after every unit it could reuse (include cycles: the later one keeps bodies).
  std::vector<int> level(jobs.size(), -1);  // -2: being computed
  std::function<int(std::size_t)> level_of = [&](std::size_t k) -> int {
    if (level[k] >= 0) return level[k];
    if (level[k] == -2) return -1;
    level[k] = -2;
    int l = 0;
    if (eligible[k])
      for (int d : closure[k]) {
        auto it = provider.find({d, static_cast<int>(*jobs[k].target)});
        if (it != provider.end()) l = std::max(l, level_of(it->second) + 1);
      }
    return level[k] = l;
  };
  int levels = 0;
  for (std::size_t k = 0; k < jobs.size(); ++k) levels = std::max(levels, level_of(k) + 1);
  std::vector<std::vector<std::size_t>> waves(static_cast<std::size_t>(levels));
  for (std::size_t k = 0; k < jobs.size(); ++k) waves[static_cast<std::size_t>(level[k])].push_back(k);
  // Target by target within a wave: where a target's built-in tables are not built yet (-j 1, or
  // the tables' thread is still on them), the first unit that needs them builds them under
  // glslang's lock, so threads that start on the same target overlap the next target's table with
  // compiling (file-major order would have them queue for seven tables at once).
  for (auto& w : waves)
    std::stable_sort(w.begin(), w.end(), [&](std::size_t a, std::size_t b) {
      return (jobs[a].target ? static_cast<int>(*jobs[a].target) : -1) < (jobs[b].target ? static_cast<int>(*jobs[b].target) : -1);
    });

  // 3. Compile, wave by wave.
  auto has_error = [](const Check& c) {
    return std::any_of(c.diagnostics.begin(), c.diagnostics.end(),
                       [](const pp::Diagnostic& d) { return d.severity == pp::Severity::error; });
  };
  for (const auto& wave : waves) {
    parallel(wave, [&](Worker& w, std::size_t k) {
      const Job& j = jobs[k];
      if (j.web) return;  // compiled by ANGLE below, in one browser
      Check& c = rep.files[j.file].checks[j.check];
      Prepared& p = prepared[k];
      auto t0 = std::chrono::steady_clock::now();
      const compile::Unit in = unit_input(j);
      if (!p.ok) {
        c.compiled = false;
      } else {
        std::string reduced;
        bool use_reduced = false;
        if (eligible[k]) {
          const int target = static_cast<int>(*j.target);
          std::vector<int> src_canon(p.map.sources.size(), -1);
          std::vector<std::size_t> src_provider(p.map.sources.size(), jobs.size());
          std::vector<char> reducible(p.map.sources.size(), 0);
          bool included_failed = false, any = false;
          for (std::size_t si = 1; si < p.map.sources.size(); ++si) {
            int id = lookup(p.map.sources[si].canonical);
            src_canon[si] = id;
            if (id < 0 || id == self[k]) continue;
            auto it = provider.find({id, target});
            if (it == provider.end() || level[it->second] >= level[k]) continue;
            src_provider[si] = it->second;
            const Check& pc = rep.files[jobs[it->second].file].checks[jobs[it->second].check];
            if ((!pc.compiled || has_error(pc))) included_failed = true;
            else if (pc.diagnostics.empty()) reducible[si] = 1, any = true;
          }
          // An included file that fails on its own: the unit is compiled whole, as the plain path does.
          if (any && !included_failed) {
            auto foreign = [&](int body_src, int decl_src) {
              const int b = src_canon[static_cast<std::size_t>(body_src)];
              const int h = decl_src >= 0 && static_cast<std::size_t>(decl_src) < src_canon.size()
                                ? src_canon[static_cast<std::size_t>(decl_src)]
                                : -1;
              if (h >= 0 && h == b) return false;
              const std::size_t q = src_provider[static_cast<std::size_t>(body_src)];
              if (h < 0 || q >= jobs.size()) return true;
              return !std::binary_search(closure[q].begin(), closure[q].end(), h) ||
                     std::binary_search(late[q].begin(), late[q].end(), h);
            };
            ReduceStats st;
            reduced = reduce_included_bodies(p.text, p.map, reducible, src_canon, foreign, &st);
            use_reduced = st.reduced > 0;
            c.reused_bodies = st.reduced;
          }
        }
        c.compiled = compile::compile_text(use_reduced ? reduced : p.text, p.map, w.sources, in, c.diagnostics);
      }
      p = Prepared{};  // free the text
      c.seconds = seconds[k] + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      c.dependencies = deps[k];
    });
  }

  // The WebGL checks: the same prepared units, compiled by ANGLE in one headless browser (per
  // worker process whose targets have them).
  {
    std::vector<WebUnit> units;
    for (std::size_t k = 0; k < jobs.size(); ++k) {
      const Job& j = jobs[k];
      if (!j.web) continue;
      Check& c = rep.files[j.file].checks[j.check];
      c.dependencies = deps[k];
      c.seconds = seconds[k];
      if (!prepared[k].ok) {
        c.compiled = false;
        continue;
      }
      units.push_back({&prepared[k].text, &prepared[k].map, unit_input(j), *j.web, &c});
    }
    if (!units.empty()) {
      compile::SourceCache sources;
      compile_webgl(units, sources, o.webgl_timeout_s);
    }
    for (std::size_t k = 0; k < jobs.size(); ++k)
      if (jobs[k].web) prepared[k] = Prepared{};
  }
}

// --- worker processes --------------------------------------------------------------------------
//
// glslang builds a target's built-in symbol tables under one lock per process, so threads build
// them one at a time; processes each have their own. With worker processes, the jobs are split by
// target (every job of a target in one process: reusing included bodies and the not-self-contained
// check only ever look at jobs of the same target), the groups balanced by an estimate of their
// cost; the parent forks one process per group but the first, which it runs itself, and reads
// back what each child's jobs put in their Checks, so the report is the one threads make.

// What a target's jobs cost, in the development machine's milliseconds: its built-in tables
// (every stage's), then each unit (glslang's fixed cost per unit grows with the built-ins).
double estimated_ms(std::optional<pp::Target> t, std::size_t units) {
  double table = 1, unit = 0.6;
  if (t) switch (*t) {
      case pp::Target::gl450: table = 52, unit = 1.5; break;
      case pp::Target::vk450: table = 51, unit = 2.5; break;  // SPIR-V and its validator too
      case pp::Target::gl330: table = 17, unit = 1.0; break;
      case pp::Target::es300: table = 5, unit = 0.8; break;
      default: break;  // gl110 gl120 es100
    }
  return table + unit * static_cast<double>(units);
}

// The jobs by target, in at most `n` groups of whole targets (longest processing time first);
// each group's jobs in their order.
std::vector<std::vector<std::size_t>> target_groups(const std::vector<Job>& jobs, unsigned n) {
  std::map<int, std::vector<std::size_t>> by_target;  // -1: a full shader's own #version
  for (std::size_t k = 0; k < jobs.size(); ++k) by_target[jobs[k].target ? static_cast<int>(*jobs[k].target) : -1].push_back(k);
  std::vector<std::pair<double, int>> costs;
  for (const auto& [t, ks] : by_target)
    costs.emplace_back(estimated_ms(t < 0 ? std::nullopt : std::optional<pp::Target>(static_cast<pp::Target>(t)), ks.size()), t);
  std::stable_sort(costs.begin(), costs.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  const std::size_t g = std::min<std::size_t>(std::max(1u, n), costs.size());
  std::vector<double> load(g, 0);
  std::vector<std::vector<int>> targets(g);
  for (const auto& [cost, t] : costs) {
    const std::size_t i = static_cast<std::size_t>(std::min_element(load.begin(), load.end()) - load.begin());
    load[i] += cost;
    targets[i].push_back(t);
  }
  std::vector<std::vector<std::size_t>> groups;
  for (auto& ts : targets) {
    std::vector<std::size_t> ks;
    for (int t : ts) ks.insert(ks.end(), by_target[t].begin(), by_target[t].end());
    std::sort(ks.begin(), ks.end());
    if (!ks.empty()) groups.push_back(std::move(ks));
  }
  return groups;
}

// A child's Checks on its pipe: for each job, its index and what execute() filled.
class Wire {
 public:
  void u64(std::uint64_t v) { data_.append(reinterpret_cast<const char*>(&v), sizeof v); }
  void i64(std::int64_t v) { u64(static_cast<std::uint64_t>(v)); }
  void f64(double v) { data_.append(reinterpret_cast<const char*>(&v), sizeof v); }
  void str(const std::string& v) {
    u64(v.size());
    data_ += v;
  }
  const std::string& data() const { return data_; }

 private:
  std::string data_;
};

class Unwire {
 public:
  explicit Unwire(std::string_view d) : d_(d) {}
  bool u64(std::uint64_t& v) { return take(&v, sizeof v); }
  bool i64(std::int64_t& v) {
    std::uint64_t u = 0;
    if (!u64(u)) return false;
    v = static_cast<std::int64_t>(u);
    return true;
  }
  bool f64(double& v) { return take(&v, sizeof v); }
  bool str(std::string& v) {
    std::uint64_t n = 0;
    if (!u64(n) || n > d_.size() - at_) return false;
    v.assign(d_.substr(at_, n));
    at_ += n;
    return true;
  }
  bool done() const { return at_ == d_.size(); }

 private:
  bool take(void* out, std::size_t n) {
    if (n > d_.size() - at_) return false;
    std::memcpy(out, d_.data() + at_, n);
    at_ += n;
    return true;
  }
  std::string_view d_;
  std::size_t at_ = 0;
};

void wire_check(Wire& w, std::size_t k, const Check& c) {
  w.u64(k);
  w.u64(c.compiled ? 1 : 0);
  w.f64(c.seconds);
  w.i64(c.reused_bodies);
  w.u64(c.dependencies.size());
  for (const auto& d : c.dependencies) w.str(d);
  w.u64(c.diagnostics.size());
  for (const auto& d : c.diagnostics) {
    w.u64(static_cast<std::uint64_t>(d.severity));
    w.str(d.file);
    w.i64(d.line);
    w.i64(d.column);
    w.str(d.message);
    w.u64(d.chain.size());
    for (const auto& site : d.chain) {
      w.str(site.file);
      w.i64(site.line);
    }
    w.u64(d.notes.size());
    for (const auto& n : d.notes) w.str(n);
  }
}

// Reads one job's Check; false when the data is cut short or malformed.
bool unwire_check(Unwire& u, std::size_t& k, Check& c) {
  std::uint64_t kk = 0, compiled = 0, n = 0;
  std::int64_t reused = 0;
  if (!u.u64(kk) || !u.u64(compiled) || !u.f64(c.seconds) || !u.i64(reused) || !u.u64(n)) return false;
  k = static_cast<std::size_t>(kk);
  c.compiled = compiled != 0;
  c.reused_bodies = static_cast<int>(reused);
  c.dependencies.clear();
  for (std::uint64_t i = 0; i < n; ++i) {
    std::string d;
    if (!u.str(d)) return false;
    c.dependencies.push_back(std::move(d));
  }
  if (!u.u64(n)) return false;
  c.diagnostics.clear();
  for (std::uint64_t i = 0; i < n; ++i) {
    pp::Diagnostic d;
    std::uint64_t sev = 0, sites = 0, notes = 0;
    std::int64_t line = 0, col = 0;
    if (!u.u64(sev) || !u.str(d.file) || !u.i64(line) || !u.i64(col) || !u.str(d.message) || !u.u64(sites)) return false;
    d.severity = static_cast<pp::Severity>(sev);
    d.line = static_cast<int>(line);
    d.column = static_cast<int>(col);
    for (std::uint64_t s = 0; s < sites; ++s) {
      pp::IncludeSite site;
      std::int64_t l = 0;
      if (!u.str(site.file) || !u.i64(l)) return false;
      site.line = static_cast<int>(l);
      d.chain.push_back(std::move(site));
    }
    if (!u.u64(notes)) return false;
    for (std::uint64_t s = 0; s < notes; ++s) {
      std::string note;
      if (!u.str(note)) return false;
      d.notes.push_back(std::move(note));
    }
    c.diagnostics.push_back(std::move(d));
  }
  return true;
}

void execute_in_processes(Report& rep, const std::vector<Planned>& plan, const std::vector<Job>& jobs, const Options& o,
                          unsigned n, const std::vector<std::vector<std::size_t>>& groups) {
  const unsigned threads = std::max(1u, n / static_cast<unsigned>(groups.size()));
  auto subset = [&](const std::vector<std::size_t>& g) {
    std::vector<Job> mine;
    for (std::size_t k : g) mine.push_back(jobs[k]);
    return mine;
  };
  std::vector<io::Child> children(groups.size());
  for (std::size_t g = 1; g < groups.size(); ++g) {
    std::string targets;
    for (std::size_t k : groups[g]) {
      const std::string& t = rep.files[jobs[k].file].checks[jobs[k].check].target;
      if (targets.find(t) == std::string::npos) targets += (targets.empty() ? "" : " ") + t;
    }
    children[g] = io::fork_child("the validator's worker process for " + targets, [&](int fd) {
      execute(rep, plan, subset(groups[g]), o, threads);
      Wire w;
      for (std::size_t k : groups[g]) wire_check(w, k, rep.files[jobs[k].file].checks[jobs[k].check]);
      return io::write_all(fd, w.data()) ? 0 : 1;
    });
  }
  execute(rep, plan, subset(groups[0]), o, threads);
  std::vector<io::Child*> all;  // those not started have no pipe: nothing is read from them
  for (auto& c : children) all.push_back(&c);
  const std::vector<std::string> sent = io::read_all(all);
  for (std::size_t g = 1; g < groups.size(); ++g) {
    if (!children[g].started()) {  // could not fork: run it here
      execute(rep, plan, subset(groups[g]), o, threads);
      continue;
    }
    const io::Ended ended = children[g].wait();
    const std::string& data = sent[g];
    Unwire u(data);
    std::size_t got = 0;
    bool ok = ended.ok();
    for (; ok && got < groups[g].size(); ++got) {
      std::size_t k = 0;
      Check c;
      if (!unwire_check(u, k, c) || k != groups[g][got]) {
        ok = false;
        break;
      }
      Check& into = rep.files[jobs[k].file].checks[jobs[k].check];
      into.compiled = c.compiled;
      into.seconds = c.seconds;
      into.reused_bodies = c.reused_bodies;
      into.dependencies = std::move(c.dependencies);
      into.diagnostics = std::move(c.diagnostics);
    }
    if (ok && u.done()) continue;
    // The child ended without its report (glslang crashed on some input): its checks fail, saying so.
    for (std::size_t k : groups[g]) {
      Check& c = rep.files[jobs[k].file].checks[jobs[k].check];
      c.compiled = false;
      c.reused_bodies = 0;
      c.diagnostics = {{pp::Severity::error, rep.files[jobs[k].file].path, 0, 0,
                        children[g].report(ended) +
                            " before it reported; --workers threads -j 1 runs every check in one process",
                        {}, {}}};
    }
  }
}

}  // namespace

std::vector<std::string> collect(const std::vector<std::string>& paths, std::vector<pp::Diagnostic>& errors) {
  std::vector<std::string> out;
  for (const auto& p : paths) {
    struct stat st {};
    if (::stat(p.c_str(), &st) != 0) {
      errors.push_back({pp::Severity::error, p, 0, 0, std::string("no such file or folder (") + std::strerror(errno) + ")", {}, {}});
      continue;
    }
    if (S_ISDIR(st.st_mode)) {
      std::size_t before = out.size();
      std::set<std::pair<dev_t, ino_t>> ancestors;
      walk(p, out, ancestors);
      if (out.size() == before)
        errors.push_back({pp::Severity::error, p, 0, 0,
                          "folder has no shader files (.glsl .vert .frag .comp .geom .tesc .tese)", {}, {}});
    } else {
      out.push_back(p);
    }
  }
  return out;
}

namespace {

// The key of each job's check (nullopt: not cached), from its unit as prepare_unit makes it.
std::vector<std::optional<cache::Key>> cache_keys(const Report& rep, const std::vector<Planned>& plan,
                                                  const std::vector<Job>& jobs, const Options& o) {
  std::string opts = "include dirs";
  for (const auto& d : o.include_dirs) opts += " " + d;
  opts += "\nlibrary " + o.library_dir + "\ndefines";
  for (const auto& [k, v] : o.defines) opts += " " + k + "=" + v;
  opts += "\nspirv all functions " + std::to_string(o.spirv_all_functions) + "\nreuse " +
          std::to_string(o.reuse_included_bodies) + "\n";
  const std::string options = cache::digest(opts);
  const std::string& program = cache::program_identity();
  std::string browser;  // what compiles webgl1 and webgl2
  std::vector<std::optional<cache::Key>> keys(jobs.size());
  Worker w(o);
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    const Job& j = jobs[k];
    const FileReport& fr = rep.files[j.file];
    compile::Unit in;
    in.path = fr.path;
    in.stage = fr.stage;
    in.vulkan = j.target == pp::Target::vk450;
    in.append_main = fr.stage == Stage::lib && !plan[j.file].main;
    in.spirv_all_functions = o.spirv_all_functions;
    Check scratch;
    std::vector<std::string> deps;
    Prepared p;
    prepare_unit(w.host, w.preprocessor(j.target), in, scratch, deps, p);
    cache::Key key("validate");
    key.add_digest("program", program).add_digest("options", options);
    key.add("path", fr.path).add("stage", stage_name(fr.stage)).add("library", fr.library ? "1" : "0");
    key.add("target", j.target ? pp::target_name(*j.target) : "own #version");
    key.add("unit", std::to_string(in.vulkan) + std::to_string(in.append_main));
    if (j.web) {
      if (browser.empty()) browser = cache::file_identity(browser::find_executable());
      key.add("web", web_target_name(*j.web)).add("browser", browser);
    }
    key.add("text", p.ok ? p.text : "does not preprocess");
    key.add("map", p.map.to_json());
    std::string d;
    for (const auto& x : deps) d += x + "\n";
    key.add("dependencies", d);
    Wire pre;
    wire_check(pre, 0, scratch);  // the preprocessor's own diagnostics
    key.add("preprocessor", pre.data());
    keys[k] = std::move(key);
  }
  return keys;
}

}  // namespace

Report run(const std::vector<std::string>& files, const Options& o) {
  compile::initialize();
  Report rep;
  rep.files.resize(files.size());
  std::vector<Planned> plan(files.size());
  std::vector<Job> jobs;

  for (std::size_t i = 0; i < files.size(); ++i) {
    FileReport& fr = rep.files[i];
    fr.path = files[i];
    std::string data, err;
    auto file_error = [&](std::string msg) {
      fr.diagnostics.push_back({pp::Severity::error, fr.path, 0, 0, std::move(msg), {}, {}});
    };
    if (!read_file(fr.path, data, err, o.max_file_size)) {
      file_error(err.find("limit") != std::string::npos ? err : "cannot read: " + err);
      continue;
    }
    if (std::string why = input_problem(data, o.max_file_size); !why.empty()) {
      file_error(why);
      continue;
    }
    Planned& pl = plan[i];
    pl.code = strip_comments(data);
    pl.main = has_main(pl.code);
    pl.library = under_library(fr.path, o.library_dir);
    fr.library = pl.library;
    {
      char buf[4096];
      pl.canonical = ::realpath(fr.path.c_str(), buf) != nullptr ? buf : fr.path;
    }
    fr.stage = stage_of(fr.path, pl.code, o.stage);

    // Which targets the file claims.
    std::vector<pp::Target> claimed;
    std::optional<std::pair<int, bool>> version = own_version(pl.code);
    bool own_only = false;  // a full shader whose #version is not one of the seven targets
    if (fr.stage == Stage::lib) {
      if (auto c = claimed_targets(data)) claimed = *c;
      else claimed.assign(std::begin(pp::all_targets), std::end(pp::all_targets));
      if (pl.library && !claimed_targets(data))
        fr.diagnostics.push_back({pp::Severity::warning, fr.path, 0, 0,
                                  "library file has no ' * targets:' header line; checking every target", {}, {}});
    } else if (!version) {
      claimed = {pp::Target::gl110};  // GLSL: no #version means 1.10
      if (o.targets != TargetMode::automatic) claimed.assign(std::begin(pp::all_targets), std::end(pp::all_targets));
    } else if (auto t = target_for_version(version->first, version->second)) {
      claimed = {*t};
    } else {
      own_only = true;
    }

    auto add = [&](std::optional<pp::Target> t, std::string name, bool is_claimed,
                   std::optional<WebTarget> web = std::nullopt) {
      Check c;
      c.target = std::move(name);
      c.claimed = is_claimed;
      fr.checks.push_back(std::move(c));
      if (is_claimed || o.targets == TargetMode::all)
        jobs.push_back({i, fr.checks.size() - 1, t, web});
    };
    auto is_claimed = [&](pp::Target t) { return std::find(claimed.begin(), claimed.end(), t) != claimed.end(); };
    // The WebGL targets asked for: webgl1 and webgl2 for `all` (the matrix's columns too), those
    // listed for a list.
    std::vector<WebTarget> webs;
    if (o.targets == TargetMode::all) webs.assign(std::begin(all_web_targets), std::end(all_web_targets));
    if (o.targets == TargetMode::list) webs = o.web_targets;

    if (own_only) {
      std::string name = std::string(version->second ? "es" : "gl") + std::to_string(version->first);
      if (o.targets == TargetMode::list) {
        std::vector<std::string> asked;
        for (pp::Target t : o.target_list) asked.emplace_back(pp::target_name(t));
        for (WebTarget w : o.web_targets) asked.emplace_back(web_target_name(w));
        for (const auto& t : asked) {
          fr.checks.push_back({t, false, false, false, 0, {}, {}, 0, {}});
          fr.checks.back().diagnostics.push_back(
              {pp::Severity::error, fr.path, 0, 0, "does not claim target " + t + ": its #version says " + name, {}, {}});
        }
      } else {
        add(std::nullopt, name, true);
      }
      continue;
    }
    if (o.targets == TargetMode::list) {
      for (pp::Target t : o.target_list) {
        if (is_claimed(t)) {
          add(t, std::string(pp::target_name(t)), true);
        } else {
          fr.checks.push_back({std::string(pp::target_name(t)), false, false, false, 0, {}, {}, 0, {}});
          std::string why = fr.stage == Stage::lib ? "its header claims: " + target_list(claimed)
                                                   : "its #version means " + target_list(claimed);
          fr.checks.back().diagnostics.push_back(
              {pp::Severity::error, fr.path, 0, 0,
               "does not claim target " + std::string(pp::target_name(t)) + " (" + why + ")", {}, {}});
        }
      }
    } else if (o.targets == TargetMode::all || o.matrix) {
      for (pp::Target t : pp::all_targets) add(t, std::string(pp::target_name(t)), is_claimed(t));
    } else {
      for (pp::Target t : claimed) add(t, std::string(pp::target_name(t)), true);
    }
    for (WebTarget w : webs) {
      const pp::Target base = web_target_base(w);
      const std::string name(web_target_name(w));
      if (is_claimed(base) || o.targets == TargetMode::all) {
        add(base, name, is_claimed(base), w);
      } else {
        fr.checks.push_back({name, false, false, false, 0, {}, {}, 0, {}});
        std::string why = fr.stage == Stage::lib ? "its header claims: " + target_list(claimed)
                                                 : "its #version means " + target_list(claimed);
        fr.checks.back().diagnostics.push_back(
            {pp::Severity::error, fr.path, 0, 0,
             "does not claim target " + name + " (WebGL " + std::string(name == "webgl1" ? "1 runs es100" : "2 runs es300") +
                 "; " + why + ")",
             {}, {}});
      }
    }
    if (fr.stage != Stage::lib && version && o.targets == TargetMode::automatic) {
      // the full shader's own version: preprocess without --target so its #version line stays as written
      for (auto& j : jobs)
        if (j.file == i) j.target = std::nullopt;
    }

    if (o.lint) {
      for (auto& d : lint(data, fr.path, pl.library)) fr.diagnostics.push_back(std::move(d));
    }
  }

  // The results cache: each check's unit is flattened here to make its key; a stored check is
  // read back and its job dropped, and the jobs that run are stored after.
  std::vector<std::pair<std::size_t, cache::Key>> to_store;  // job index in `jobs` (after the drop), key
  if (o.cache && o.cache->on()) {
    std::vector<std::optional<cache::Key>> keys = cache_keys(rep, plan, jobs, o);
    std::vector<Job> left;
    for (std::size_t k = 0; k < jobs.size(); ++k) {
      Check& c = rep.files[jobs[k].file].checks[jobs[k].check];
      if (keys[k]) {
        if (auto payload = o.cache->get(*keys[k])) {
          Unwire u(*payload);
          std::size_t ignored = 0;
          Check got = c;
          if (unwire_check(u, ignored, got) && u.done()) {
            c = std::move(got);
            continue;
          }
        }
        to_store.emplace_back(left.size(), std::move(*keys[k]));
      }
      left.push_back(jobs[k]);
    }
    jobs = std::move(left);
  }
  unsigned n = o.jobs != 0 ? o.jobs : std::max(1u, std::thread::hardware_concurrency());
  if (o.workers == Workers::processes && n > 1) {
    const auto groups = target_groups(jobs, n);
    if (groups.size() > 1) execute_in_processes(rep, plan, jobs, o, n, groups);
    else execute(rep, plan, jobs, o, n);
  } else {
    execute(rep, plan, jobs, o, n);
  }
  for (const auto& [k, key] : to_store) {
    const Check& c = rep.files[jobs[k].file].checks[jobs[k].check];
    // A WebGL check that did not compile may be the browser's failure (a timeout, a crash), not
    // the text's: never stored.
    if (jobs[k].web && !c.compiled) continue;
    Wire w;
    wire_check(w, 0, c);
    o.cache->put(key, w.data());
  }
  // Which other input files each check read (Check::includes), by their canonical paths.
  std::map<std::string, std::string> inputs;  // canonical -> as given
  for (std::size_t f = 0; f < files.size(); ++f)
    if (!plan[f].canonical.empty()) inputs.emplace(plan[f].canonical, files[f]);
  for (const auto& p : o.peers) {
    char buf[4096];
    inputs.emplace(::realpath(p.c_str(), buf) != nullptr ? buf : p, p);
  }
  for (auto& fr : rep.files)
    for (auto& c : fr.checks) {
      if (!c.compiled) continue;
      for (const auto& d : c.dependencies)
        if (auto it = inputs.find(d); it != inputs.end() && it->second != fr.path &&
                                      std::find(c.includes.begin(), c.includes.end(), it->second) == c.includes.end())
          c.includes.push_back(it->second);
    }
  finish(rep, o.werror, o.targets);
  return rep;
}

namespace {
constexpr std::string_view kNotSelfContained = "not self-contained: ";
}

void finish(Report& rep, bool werror, TargetMode targets) {
  // Not self-contained: a library file fails alone for a target while a file that includes it
  // passes (the first such file in the report's order is named). Redone from scratch: a shard's
  // report has those its own files show, the merged one those of all.
  for (auto& fr : rep.files)
    for (auto& c : fr.checks)
      c.diagnostics.erase(std::remove_if(c.diagnostics.begin(), c.diagnostics.end(),
                                         [&](const pp::Diagnostic& d) {
                                           return d.line == 0 && d.file == fr.path &&
                                                  std::string_view(d.message).substr(0, kNotSelfContained.size()) == kNotSelfContained;
                                         }),
                          c.diagnostics.end());
  for (std::size_t f = 0; f < rep.files.size(); ++f) {
    FileReport& fr = rep.files[f];
    if (!fr.library) continue;
    for (auto& c : fr.checks) {
      if (c.compiled || !c.claimed) continue;
      for (std::size_t g = 0; g < rep.files.size(); ++g) {
        if (g == f) continue;
        const auto& includer = rep.files[g];
        auto other = std::find_if(includer.checks.begin(), includer.checks.end(), [&](const Check& k) {
          return k.target == c.target && k.compiled && std::find(k.includes.begin(), k.includes.end(), fr.path) != k.includes.end();
        });
        if (other == includer.checks.end()) continue;
        c.diagnostics.push_back({werror ? pp::Severity::error : pp::Severity::warning, fr.path, 0, 0,
                                 std::string(kNotSelfContained) + "fails on its own for " + c.target + " but compiles when " +
                                     includer.path + " includes it first; include what it uses",
                                 {}, {}});
        break;
      }
    }
  }

  // Tally: werror turns warnings into errors; a file passes when none of its claimed checks fail.
  rep.errors = rep.warnings = 0;
  for (auto& fr : rep.files) {
    auto count = [&](std::vector<pp::Diagnostic>& ds) {
      for (auto& d : ds) {
        if (d.severity == pp::Severity::warning && werror) d.severity = pp::Severity::error;
        if (d.severity == pp::Severity::error) ++rep.errors;
        else if (d.severity == pp::Severity::warning) ++rep.warnings;
      }
    };
    count(fr.diagnostics);
    bool file_errors = std::any_of(fr.diagnostics.begin(), fr.diagnostics.end(),
                                   [](const pp::Diagnostic& d) { return d.severity == pp::Severity::error; });
    fr.passed = !file_errors && !(fr.checks.empty() && !fr.diagnostics.empty());
    for (auto& c : fr.checks) {
      count(c.diagnostics);
      bool errs = std::any_of(c.diagnostics.begin(), c.diagnostics.end(),
                              [](const pp::Diagnostic& d) { return d.severity == pp::Severity::error; });
      c.passed = c.claimed ? c.compiled && !errs && !file_errors : (targets == TargetMode::all ? c.compiled && !errs : false);
      bool counts = c.claimed || targets == TargetMode::all || !c.diagnostics.empty();
      if (counts && !c.passed) fr.passed = false;
    }
  }
}

double estimated_unit_ms(std::optional<pp::Target> t) { return estimated_ms(t, 1) - estimated_ms(t, 0); }

}  // namespace shadebook::validate
