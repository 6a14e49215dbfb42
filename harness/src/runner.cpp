// harness/src/runner.cpp: worker processes, one per configuration.
#include "shadebook/harness/runner.hpp"

#include <fnmatch.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <random>
#include <nlohmann/json.hpp>
#include <thread>

#include "shadebook/export/export.hpp"
#include "shadebook/harness/engine.hpp"
#include "shadebook/harness/kernel_language.hpp"
#include "shadebook/harness/result_cache.hpp"
#include "shadebook/io/atomic_file.hpp"
#include "shadebook/io/json_input.hpp"
#include "shadebook/io/process.hpp"

namespace shadebook::exporter {
// The name an overload has in a WGSL export (tools/export/src/wgsl_backend.cpp; declared in the
// export's internal.hpp, not yet in export.hpp).
std::string wgsl_function_name(const Selection& s, const std::string& name, const std::string& return_type, std::size_t params);
}  // namespace shadebook::exporter

namespace shadebook::harness {

using nlohmann::json;

ContextRequest request_for(pp::Target t, Stage s) {
  if (s == Stage::comp && t == pp::Target::es300) return {Api::gles, 3, 1};
  switch (t) {
    case pp::Target::gl110:
    case pp::Target::gl120: return {Api::gl_compat, 3, 0};
    case pp::Target::gl330: return {Api::gl_core, 3, 3};
    case pp::Target::gl450:
    case pp::Target::vk450: return {Api::gl_core, 4, 5};
    case pp::Target::es100:
    case pp::Target::es300: return {Api::gles, 3, 0};
  }
  return {};
}

bool matches(const std::vector<std::string>& filters, const Function& fn) {
  if (filters.empty()) return true;
  for (const auto& f : filters) {
    if (fnmatch(f.c_str(), fn.sig.name.c_str(), 0) == 0 || fnmatch(f.c_str(), fn.sig.key().c_str(), 0) == 0 ||
        fnmatch(f.c_str(), fn.file.c_str(), 0) == 0)
      return true;
  }
  return false;
}

bool selected(const RunOptions& o, const Function& fn) {
  const std::string unit = fn.file + "|" + fn.sig.key();
  return matches(o.filters, fn) && (o.only_units.empty() || o.only_units.count(unit) != 0) && o.skip_units.count(unit) == 0;
}

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

void add(Timings& into, const Timings& t) {
  into.generate += t.generate;
  into.compile += t.compile;
  into.upload += t.upload;
  into.execute += t.execute;
  into.first_draw += t.first_draw;
  into.readback += t.readback;
  into.samples += t.samples;
  into.programs += t.programs;
}

Result blank(const Function& fn, const Config& c, pp::Target t, Stage s, const RunOptions& o) {
  Result r;
  r.function = fn.sig.display();
  r.name = fn.sig.name;
  r.key = fn.sig.key();
  r.file = fn.file;
  r.backend = c.backend;
  r.driver = c.driver;
  r.target = std::string(pp::target_name(t));
  r.stage = std::string(stage_name(s));
  r.seed = o.seed;
  return r;
}

// The engine's session for target t and stage s. Null with `why` set: what the engine made cannot
// run this stage (no compute, no GL_ARB_gl_spirv), which is unsupported; null with `error` set
// (the engine's own error when there is no engine): it failed, an error row.
std::unique_ptr<Session> open_session(Engine* engine, pp::Target t, Stage s, std::string& why, std::string& error) {
  std::unique_ptr<Session> session;
  if (why.empty() && engine) {
    try {
      session = engine->open(t, s, why);
    } catch (const std::exception& e) {
      error = e.what();
    }
  }
  return session;
}

// A cell before it runs: the session's renderer, platform and version, and its verdict where it
// cannot run (unsupported with `why`, an error without a session). True: the cell runs.
bool ready(Result& r, const Session* session, const std::string& why, const std::string& session_error) {
  if (session) {
    r.renderer = session->info().renderer;
    r.platform = session->info().platform;
    r.gl_version = session->info().version;
  }
  if (!why.empty()) {
    r.status = Status::unsupported;
    r.message = why;
    return false;
  }
  if (!session) {
    r.status = Status::error;
    r.message = session_error;
    return false;
  }
  return true;
}

std::vector<pp::Target> targets_of(const Function& fn, const RunOptions& o) {
  std::vector<pp::Target> out;
  for (auto t : fn.contract.targets)
    if (o.targets.empty() || std::find(o.targets.begin(), o.targets.end(), t) != o.targets.end()) out.push_back(t);
  return out;
}

}  // namespace

std::string hlsl_target(const std::string& model) { return kernel_language("hlsl")->column(model); }
std::string hlsl_model_of(const std::string& target) { return target.rfind("hlsl", 0) == 0 ? target.substr(4) : ""; }

std::vector<std::string> language_variants(const KernelLanguage& l, const RunOptions& o) {
  return l.shader_models ? o.shader_models : std::vector<std::string>{""};
}

namespace {

bool wants(const RunOptions& o, std::string_view lang) {
  return std::find(o.langs.begin(), o.langs.end(), lang) != o.langs.end();
}

// The export's view of the library, once per folder (prepare runs on several threads).
const exporter::Library* export_library(const std::string& root, std::string& error) {
  static std::mutex m;
  static std::map<std::string, std::unique_ptr<exporter::Library>> libs;
  static std::map<std::string, std::string> errors;
  std::lock_guard<std::mutex> lock(m);
  auto it = libs.find(root);
  if (it == libs.end()) {
    std::string e;
    it = libs.emplace(root, exporter::Library::open(root, &e)).first;
    errors[root] = e;
  }
  error = errors[root];
  return it->second.get();
}

// fn's export in language `l`, once per column (HLSL: per shader model), into p.kernels.
void prepare_export(const Function& fn, const KernelLanguage& l, const RunOptions& o, Prepared& p) {
  // prepare_all runs on several threads, and an exporter::Library reads its files when first asked
  // (File::unit(), the functions' signatures): one export at a time.
  static std::mutex one_at_a_time;
  std::lock_guard<std::mutex> lock(one_at_a_time);
  const std::string lang(l.name);
  std::string err;
  const exporter::Library* elib = export_library(o.glsl_root, err);
  const exporter::LibraryFunction* ef = nullptr;
  if (elib)
    for (const auto& x : elib->functions())
      if (x.file->name == fn.file && x.signature == fn.sig.key()) ef = &x;
  const exporter::Backend* writer = exporter::backend(lang);
  // One selection (the function and what it reaches), rendered once per variant.
  exporter::Export sel;
  if (elib && ef && writer) {
    exporter::Options so;
    so.roots = {ef->signature};
    so.language = lang;
    so.banner = false;
    so.proof = "-";
    sel = exporter::select(*elib, so);
  }
  for (const auto& variant : language_variants(l, o)) {
    Prepared::Export& h = p.kernels[l.column(variant)];
    if (!writer) {
      h.error = "this build's shadebook export has no " + lang + " writer (export --lang " + lang + ")";
      continue;
    }
    if (!elib) {
      h.error = "shadebook export cannot read the library: " + err;
      continue;
    }
    if (!ef) {
      h.error = "shadebook export does not find " + fn.sig.key() + " in " + fn.file;
      continue;
    }
    std::vector<pp::Diagnostic> problems = sel.diagnostics;
    if (sel.ok) {
      exporter::Options ro;
      ro.language = lang;
      if (l.shader_models) ro.shader_model = variant;
      ro.banner = false;
      h.text = writer->render(sel.selection, ro, problems);
    }
    if (!sel.ok || !problems.empty()) {
      h.text.clear();
      h.error = "shadebook export --lang " + lang + (l.shader_models ? " --shader-model " + variant : "") + " fails:\n";
      for (const auto& d : problems) h.error += pp::format(d);
      continue;
    }
    auto r = sel.selection.renames.find(fn.sig.name);
    h.function = r == sel.selection.renames.end() ? fn.sig.name : r->second;
    // WGSL has no overloading: each overload has a name of its own (the export's scheme).
    if (lang == "wgsl")
      h.function = exporter::wgsl_function_name(sel.selection, fn.sig.name, ef->declaration().return_type,
                                                ef->declaration().params.size());
  }
}

}  // namespace

Prepared prepare(const Function& fn, const Library& lib, const RunOptions& o) {
  const Registry& reg = o.registry ? *o.registry : Registry::library();
  Prepared p;
  try {
    p.layout = layout_of(fn.sig, lib.structs);
    const Registry::Entry* e = reg.find(fn.sig.key());
    if (!e) {
      p.error = "no CPU reference bound to " + fn.sig.key() + " (harness/src/registry.cpp)";
      return p;
    }
    p.inputs = make_inputs(fn, p.layout, o.samples, o.seed);
    Reference rf = e->make_float ? e->make_float(fn.sig) : Reference{};
    p.expected = expect(fn, p.layout, p.inputs, e->make(fn.sig), e->make_float ? &rf : nullptr);
    for (const KernelLanguage& l : kernel_languages())
      if (wants(o, l.name)) {
        prepare_export(fn, l, o, p);
        if (rules_differ(fn.contract, l.name))
          p.expected_by_language[std::string(l.name)] =
              expect(fn, p.layout, p.inputs, e->make(fn.sig), e->make_float ? &rf : nullptr, l.name);
      }
  } catch (const std::exception& ex) {
    p.error = ex.what();
  }
  return p;
}

PreparedSet prepare_all(const Library& lib, const RunOptions& o) {
  std::vector<const Function*> fns;
  for (const Function* f : lib.functions())
    if (selected(o, *f)) fns.push_back(f);
  // Each function's inputs and references depend on it and the seed alone: one thread per core,
  // before any worker forks (threads end here), the same set whatever the thread count.
  std::vector<Prepared> done(fns.size());
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t i; (i = next.fetch_add(1)) < fns.size();) done[i] = prepare(*fns[i], lib, o);
  };
  const unsigned n = std::max(1u, std::min<unsigned>(std::thread::hardware_concurrency(), static_cast<unsigned>(fns.size())));
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < n; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  PreparedSet set;
  for (std::size_t i = 0; i < fns.size(); ++i) set.emplace(fns[i]->file + "|" + fns[i]->sig.key(), std::move(done[i]));
  return set;
}

std::vector<Result> run_config(const Config& c, const Library& lib, const RunOptions& o, const PreparedSet* pre,
                               ConfigTimings* timings) {
  const auto started = Clock::now();
  ConfigTimings tm;
  tm.config = c.name();
  std::vector<const Function*> fns;
  for (const Function* f : lib.functions())
    if (selected(o, *f)) fns.push_back(f);
  std::vector<Result> results;

  std::unique_ptr<Engine> engine;
  std::string engine_error;
  auto t0 = Clock::now();
  try {
    EngineOptions eo;
    eo.glsl_root = o.glsl_root;
    eo.grid = o.grid;
    eo.kernel_timeout_s = o.kernel_timeout_s;
    eo.sources = o.sources;
    engine = open_engine(c, eo);
  } catch (const std::exception& e) {
    engine_error = e.what();
  }
  tm.context += since(t0);

  std::map<std::string, Prepared> local;
  auto prepared = [&](const Function& fn) -> const Prepared& {
    const std::string key = fn.file + "|" + fn.sig.key();
    if (pre) {
      auto it = pre->find(key);
      if (it != pre->end()) return it->second;
    }
    auto it = local.find(key);
    if (it == local.end()) it = local.emplace(key, prepare(fn, lib, o)).first;
    return it->second;
  };

  // Every function run (function x target x stage) this configuration makes, for the progress.
  Progress progress{c.name(), "", 0, 0};
  for (pp::Target t : pp::all_targets)
    if (wants(o, "glsl") && (o.targets.empty() || std::find(o.targets.begin(), o.targets.end(), t) != o.targets.end()))
      for (const Function* f : fns) {
        auto ts = targets_of(*f, o);
        if (std::find(ts.begin(), ts.end(), t) != ts.end()) progress.total += o.stages.size();
      }
  for (const KernelLanguage& l : kernel_languages())  // every function in each stage it has, per column
    if (wants(o, l.name))
      for (Stage s : o.stages)
        if (l.stage_unsupported(s).empty()) progress.total += fns.size() * language_variants(l, o).size();

  for (pp::Target t : pp::all_targets) {
    if (!wants(o, "glsl")) break;
    if (!o.targets.empty() && std::find(o.targets.begin(), o.targets.end(), t) == o.targets.end()) continue;
    for (Stage s : o.stages) {
      std::vector<const Function*> here;
      for (const Function* f : fns) {
        auto ts = targets_of(*f, o);
        if (std::find(ts.begin(), ts.end(), t) != ts.end()) here.push_back(f);
      }
      if (here.empty()) continue;
      std::string why = unsupported_reason(c, t, s);
      std::string session_error = engine_error;
      t0 = Clock::now();
      std::unique_ptr<Session> session = open_session(engine.get(), t, s, why, session_error);
      tm.context += since(t0);
      // The cells in order; those that can run go to the session together, which runs them in as
      // few kernels as its engine can (Session::run_all; the GL engine batches several functions
      // per kernel) and gives each its own outputs or error.
      std::vector<Result> cells;
      std::vector<const Prepared*> inputs;
      std::vector<Session::Job> jobs;
      for (const Function* f : here) {
        Result r = blank(*f, c, t, s, o);
        const Prepared* p = nullptr;
        if (ready(r, session.get(), why, session_error)) {
          p = &prepared(*f);
          if (!p->error.empty()) {
            r.status = Status::error;
            r.message = p->error;
            p = nullptr;
          } else {
            jobs.push_back({f, {&p->inputs.values, p->inputs.count}});
          }
        }
        cells.push_back(std::move(r));
        inputs.push_back(p);
      }
      const std::size_t done_before = progress.done;
      std::vector<Session::Outcome> outcomes;
      if (session && !jobs.empty())
        outcomes = session->run_all(jobs, lib.structs, [&](const Function& f, std::size_t n) {
          if (!o.progress) return;
          // "sb_lerp +3 gl330 frag": the kernel's first function and how many more it holds.
          progress.what = f.sig.name + (n > 1 ? " +" + std::to_string(n - 1) : "") + " " +
                          std::string(pp::target_name(t)) + " " + std::string(stage_name(s));
          o.progress(progress);
          progress.done += n;
        });
      for (std::size_t i = 0, j = 0; i < cells.size(); ++i) {
        Result& r = cells[i];
        if (const Prepared* p = inputs[i]) {
          Session::Outcome& out = outcomes[j++];
          if (!out.error.empty()) {
            r.status = Status::error;
            r.message = out.error;
          } else {
            try {
              t0 = Clock::now();
              compare(p->layout, p->inputs, p->expected, out.outputs, r);
              tm.compare += since(t0);
            } catch (const std::exception& e) {
              r.status = Status::error;
              r.message = e.what();
            }
          }
        }
        results.push_back(std::move(r));
      }
      progress.done = done_before + here.size();
      if (session) add(tm.executor, session->timings());
    }
  }
  // The other languages (kernel_language.hpp): each function's export per column, in the session
  // the engine opens for the language (egl, osmesa, vulkan: HLSL in vk450's context; webgpu:
  // WGSL), in each stage the language's kernels have. One session per stage for every column: a
  // text the columns share is compiled once.
  for (const KernelLanguage& l : kernel_languages()) {
    if (!wants(o, l.name)) continue;
    for (Stage s : o.stages) {
      if (!l.stage_unsupported(s).empty()) continue;
      std::string why = language_unsupported(c.backend, std::string(l.name)), session_error = engine_error;
      std::unique_ptr<Session> session;
      t0 = Clock::now();
      if (engine && why.empty()) {
        try {
          session = engine->open(std::string(l.name), s, why);
        } catch (const std::exception& e) {
          session_error = e.what();
        }
      }
      tm.context += since(t0);
      for (const std::string& variant : language_variants(l, o)) {
        for (const Function* f : fns) {
          Result r = blank(*f, c, pp::Target::vk450, s, o);
          r.lang = std::string(l.name);
          r.target = l.column(variant);
          if (ready(r, session.get(), why, session_error)) {
            if (o.progress) {
              progress.what = f->sig.name + " " + r.target + " " + r.stage;
              o.progress(progress);
            }
            const Prepared& p = prepared(*f);
            auto h = p.kernels.find(r.target);
            if (!p.error.empty()) {
              r.status = Status::error;
              r.message = p.error;
            } else if (h == p.kernels.end() || !h->second.error.empty()) {
              r.status = Status::error;
              r.message = h == p.kernels.end() ? "no " + r.lang + " export prepared" : h->second.error;
            } else {
              try {
                const Kernel k{r.lang, h->second.text, h->second.function, variant};
                auto gpu = session->run(*f, lib.structs, k, p.inputs.values, p.inputs.count);
                t0 = Clock::now();
                compare(p.layout, p.inputs, p.expected_for(r.lang), gpu, r);
                tm.compare += since(t0);
              } catch (const std::exception& e) {
                r.status = Status::error;
                r.message = e.what();
              }
            }
          }
          results.push_back(std::move(r));
          ++progress.done;
        }
      }
      if (session) add(tm.executor, session->timings());
    }
  }
  tm.wall = since(started);
  if (timings) *timings = tm;
  return results;
}

namespace {

json timings_json(const ConfigTimings& t) {
  const Timings& e = t.executor;
  return json{{"config", t.config},       {"wall_s", t.wall},         {"context_s", t.context},
              {"compare_s", t.compare},   {"generate_s", e.generate}, {"compile_s", e.compile},
              {"upload_s", e.upload},     {"execute_s", e.execute},   {"first_draw_s", e.first_draw},
              {"readback_s", e.readback}, {"programs", e.programs},   {"samples", e.samples},
              {"cpu_s", t.cpu}};
}

ConfigTimings timings_from_json(const json& j) {
  ConfigTimings t;
  t.config = j.value("config", "");
  t.wall = j.value("wall_s", 0.0);
  t.context = j.value("context_s", 0.0);
  t.compare = j.value("compare_s", 0.0);
  t.executor.generate = j.value("generate_s", 0.0);
  t.executor.compile = j.value("compile_s", 0.0);
  t.executor.upload = j.value("upload_s", 0.0);
  t.executor.execute = j.value("execute_s", 0.0);
  t.executor.first_draw = j.value("first_draw_s", 0.0);
  t.cpu = j.value("cpu_s", 0.0);
  t.executor.readback = j.value("readback_s", 0.0);
  t.executor.programs = j.value("programs", 0);
  t.executor.samples = j.value("samples", std::size_t{0});
  return t;
}

}  // namespace

json to_json(const RunStats& s) {
  json configs = json::array();
  for (const auto& c : s.configs) configs.push_back(timings_json(c));
  json j{{"prepare_s", s.prepare}, {"wall_s", s.wall}, {"configs", configs}};
  if (s.cached_functions + s.run_functions > 0)  // a run with the results cache
    j["cache"] = json{{"seconds", s.cache}, {"cached_functions", s.cached_functions}, {"run_functions", s.run_functions},
                      {"cached_cells", s.cached_cells}};
  return j;
}

json to_json(const Result& r) {
  auto worst = [](const Worst& w) {
    if (!w.set) return json(nullptr);
    char g[64], rf[64], b[64];
    std::snprintf(g, sizeof g, "%a", static_cast<double>(w.gpu));
    std::snprintf(rf, sizeof rf, "%a", w.ref);
    std::snprintf(b, sizeof b, "%a", w.budget);
    return json{{"value", w.value}, {"sample", w.sample}, {"output", w.output}, {"gpu", g},
                {"reference", rf},  {"budget", b},        {"input", w.input}};
  };
  json j{{"function", r.function},
         {"name", r.name},
         {"key", r.key},
         {"file", r.file},
         {"backend", r.backend},
         {"driver", r.driver},
         {"platform", r.platform},
         {"renderer", r.renderer},
         {"gl_version", r.gl_version},
         {"target", r.target},
         {"stage", r.stage},
         {"lang", r.lang},
         {"seed", r.seed},
         {"status", std::string(status_name(r.status))},
         {"pass", r.pass()},
         {"message", r.message},
         {"known", r.known.empty() ? json(nullptr) : json(r.known)},
         {"samples", r.samples},
         {"in_domain", r.in_domain},
         {"off_domain", r.off_domain},
         {"off_domain_nonfinite", r.off_domain_nonfinite},
         {"failures", r.failures},
         {"max_ulp", r.max_ulp},
         {"max_abs", r.max_abs},
         {"budget_ratio", r.budget_ratio},
         {"worst_input", r.worst_ratio.set ? json(r.worst_ratio.input) : json(nullptr)},
         {"worst", worst(r.worst_ratio)},
         {"worst_ulp", worst(r.worst_ulp)},
         {"worst_abs", worst(r.worst_abs)},
         {"first_nonfinite", worst(r.first_nonfinite)}};
  return j;
}

namespace {

struct Worker {
  Config config;
  const RunOptions* options = nullptr;  // the run's, less what came from the cache
  io::Child child;
  std::string buffer;
  std::string last;  // the last progress line
  std::chrono::steady_clock::time_point started;
  bool timed_out = false;
  std::vector<Result> results;
  bool got_results = false;
  bool holds_core = true;  // counts against RunOptions::jobs (see run_isolated)
  ConfigTimings timings;
};

using io::write_all;

// The worker's body in its child process; returns its exit status.
int worker_main(int fd, const Config& c, const Library& lib, RunOptions o, const PreparedSet* pre) {
  if (c.driver == "vendor") ::unsetenv("GALLIUM_DRIVER");
  else ::setenv("GALLIUM_DRIVER", c.driver.c_str(), 1);
  // With several workers at once the workers fill the cores, and llvmpipe's (and lavapipe's) own
  // rasterizer and compute threads, one per core in every worker, would only take turns with
  // them: each draws in its own thread instead (the same machine code, the same results, value
  // for value; 10% less time on egl/llvmpipe: docs/backends.md#speed). A value the user set stays.
  if (o.jobs > 1) ::setenv("LP_NUM_THREADS", "0", 0);
  o.progress = [fd](const Progress& p) {
    write_all(fd, json{{"progress", p.what}, {"done", p.done}, {"total", p.total}}.dump() + "\n");
  };
  int status = 0;
  try {
    ConfigTimings timings;
    auto results = run_config(c, lib, o, pre, &timings);
    struct rusage ru {};  // a forked child's own: its usage starts at zero
    if (::getrusage(RUSAGE_SELF, &ru) == 0)
      timings.cpu = static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
                    static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec) / 1e6;
    json arr = json::array();
    for (const auto& r : results) arr.push_back(to_json(r));
    write_all(fd, json{{"results", arr}, {"timings", timings_json(timings)}}.dump() + "\n");
  } catch (const std::exception& e) {
    write_all(fd, json{{"fatal", e.what()}}.dump() + "\n");
    status = 1;
  }
  ::close(fd);
  std::fflush(nullptr);
  return status;
}

void consume(Worker& w, const RunOptions& o) {
  std::size_t nl;
  while ((nl = w.buffer.find('\n')) != std::string::npos) {
    std::string line = w.buffer.substr(0, nl);
    w.buffer.erase(0, nl + 1);
    json j = json::parse(line, nullptr, false);
    if (j.is_discarded()) continue;
    if (j.contains("progress")) {
      w.last = j["progress"].get<std::string>();
      if (o.progress) o.progress({w.config.name(), w.last, j.value("done", std::size_t{0}), j.value("total", std::size_t{0})});
    } else if (j.contains("results")) {
      for (const auto& r : j["results"]) w.results.push_back(result_from_json(r));
      if (j.contains("timings")) w.timings = timings_from_json(j["timings"]);
      w.got_results = true;
    } else if (j.contains("fatal")) {
      w.last = "fatal: " + j["fatal"].get<std::string>();
    }
  }
}

}  // namespace

std::vector<Result> run_isolated(const std::vector<Config>& configs, const Library& lib, const RunOptions& o,
                                 RunStats* stats) {
  const auto started = Clock::now();
  std::vector<Worker> workers(configs.size());
  for (std::size_t i = 0; i < configs.size(); ++i) workers[i].config = configs[i];
  // The results cache: a function whose cells in a configuration are stored is left out of that
  // configuration's worker, a worker with nothing left to run is not started, and a function
  // stored for every configuration is not prepared.
  std::vector<RunOptions> per_config(configs.size(), o);
  std::vector<std::vector<Result>> cached(configs.size());
  std::vector<std::map<std::string, cache::Key>> to_store(configs.size());  // unit -> its key
  std::size_t cached_functions = 0, run_functions = 0, cached_cells = 0;
  std::vector<std::map<std::string, std::vector<Result>>> verify(configs.size());  // unit -> stored cells
  const bool use_cache = o.cache && o.cache->on() &&
                         (!o.registry || o.registry == &Registry::library() || !o.reference_identity.empty());
  RunOptions prepare_options = o;
  if (use_cache) {
    CellKeys keys(lib, o);
    // Every function in every configuration: its key, and its cells when stored (read and decoded
    // on every core: decoding is most of a run that is all hits).
    struct Lookup {
      std::size_t config;
      const Function* fn;
      std::optional<cache::Key> key;
      std::optional<std::vector<Result>> cells;
    };
    std::vector<Lookup> lookups;
    std::vector<std::string> engines;
    for (std::size_t i = 0; i < configs.size(); ++i) {
      engines.push_back(cache::digest(engine_identity(configs[i])));
      for (const Function* f : lib.functions())
        if (selected(o, *f)) lookups.push_back({i, f, std::nullopt, std::nullopt});
    }
    std::atomic<std::size_t> next_lookup{0};
    auto look = [&] {
      for (std::size_t j; (j = next_lookup.fetch_add(1)) < lookups.size();) {
        Lookup& l = lookups[j];
        l.key = keys.key(engines[l.config], configs[l.config], *l.fn);
        if (auto payload = o.cache->get(*l.key)) l.cells = cells_from_payload(*payload);
      }
    };
    const unsigned threads = std::max(1u, std::min<unsigned>(std::thread::hardware_concurrency(), 8));
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < threads; ++t) pool.emplace_back(look);
    look();
    for (auto& t : pool) t.join();
    std::map<std::string, std::size_t> hits;  // unit -> configurations it came from the cache for
    // cache verify: a seeded choice among the hits, run anyway and compared with what is stored.
    if (o.cache_verify > 0) {
      std::vector<std::size_t> found;
      for (std::size_t j = 0; j < lookups.size(); ++j)
        if (lookups[j].cells) found.push_back(j);
      std::mt19937_64 rng(o.seed);
      std::shuffle(found.begin(), found.end(), rng);
      found.resize(std::min(found.size(), o.cache_verify));
      for (std::size_t j : found) {
        Lookup& l = lookups[j];
        verify[l.config].emplace(l.fn->file + "|" + l.fn->sig.key(), std::move(*l.cells));
        l.cells.reset();
      }
    }
    for (Lookup& l : lookups) {
      const std::string unit = l.fn->file + "|" + l.fn->sig.key();
      if (l.cells) {
        cached_cells += l.cells->size();
        ++cached_functions;
        ++hits[unit];
        for (auto& r : *l.cells) cached[l.config].push_back(std::move(r));
        per_config[l.config].skip_units.insert(unit);
      } else {
        ++run_functions;
        to_store[l.config].emplace(unit, std::move(*l.key));
      }
    }
    for (const auto& [unit, n] : hits)
      if (n == configs.size()) prepare_options.skip_units.insert(unit);
  }
  const double cache_seconds = since(started);
  // Inputs and expectations once, in the parent: every worker inherits them.
  if (o.progress) o.progress({"reference", "inputs and double-precision references", 0, 0});
  const PreparedSet pre = prepare_all(lib, prepare_options);
  const double prepared = since(started) - cache_seconds;
  for (std::size_t i = 0; i < configs.size(); ++i) workers[i].options = &per_config[i];
  std::size_t next = 0, running = 0, busy = 0;  // workers running; those of them that hold a core
  const std::size_t jobs = static_cast<std::size_t>(std::max(1, o.jobs));
  // A browser's worker spends most of its time waiting on the page (each function's inputs and
  // results cross the DevTools pipe, and SwiftShader draws in the browser's own processes: 8 s of
  // the worker's CPU in a 50 to 70 s run of the default check), so with more than one job it runs
  // beside the others instead of holding one of their cores; -j1 keeps every worker one after
  // the other (docs/backends.md#speed).
  for (auto& w : workers) w.holds_core = !(jobs > 1 && w.config.backend == "webgl");
  // The longest workers start first, so that the others run beside them rather than after: a
  // browser's WebGL, then Vulkan, then GL in the given order. Results stay in config order.
  std::vector<std::size_t> launch;
  for (std::size_t i = 0; i < workers.size(); ++i)
    if (!use_cache || !to_store[i].empty()) launch.push_back(i);
  auto weight = [&](std::size_t i) {
    const std::string& b = workers[i].config.backend;
    return b == "webgl" ? 0 : b == "vulkan" ? 1 : 2;
  };
  std::stable_sort(launch.begin(), launch.end(), [&](std::size_t a, std::size_t b) { return weight(a) < weight(b); });
  std::fflush(nullptr);
  while (next < launch.size() || running > 0) {
    while (next < launch.size() && (busy < jobs || !workers[launch[next]].holds_core)) {
      Worker& w = workers[launch[next++]];
      w.child = io::fork_child("the " + w.config.name() + " worker",
                               [&](int fd) { return worker_main(fd, w.config, lib, *w.options, &pre); });
      if (!w.child.started()) throw std::runtime_error(w.child.error());
      w.started = std::chrono::steady_clock::now();
      ++running;
      if (w.holds_core) ++busy;
    }
    std::vector<io::Child*> open;
    std::vector<Worker*> which;
    for (auto& w : workers)
      if (w.child.fd() >= 0) {
        open.push_back(&w.child);
        which.push_back(&w);
      }
    if (open.empty()) break;
    // A hung driver must not hang the check: past o.timeout_s the worker is killed (SIGKILL, by
    // its own pid) and its configuration becomes an error row.
    const auto now = std::chrono::steady_clock::now();
    for (Worker* w : which)
      if (!w->timed_out && now - w->started > std::chrono::seconds(o.timeout_s)) {
        w->timed_out = true;
        w->last = "timed out after " + std::to_string(o.timeout_s) + " s; last: " + w->last;
        w->child.kill();
      }
    for (std::size_t i : io::ready(open, 1000)) {
      Worker& w = *which[i];
      if (w.child.read_some(w.buffer)) {
        consume(w, o);
        continue;
      }
      const io::Ended ended = w.child.wait();
      --running;
      if (w.holds_core) --busy;
      if (!w.got_results) {
        Result e;
        e.backend = w.config.backend;
        e.driver = w.config.driver;
        e.function = "(worker)";
        e.status = Status::error;
        e.seed = o.seed;
        e.message = w.child.report(ended) + " without results" +
                    (w.last.empty() ? "" : "; last: " + w.last);
        w.results.push_back(e);
      }
    }
  }
  std::size_t verified = 0;
  std::vector<std::string> differences;
  std::map<std::string, std::size_t> order;  // for the cells from the cache: run_config's order
  for (const Function* f : lib.functions()) order.emplace(f->file + "|" + f->sig.key(), order.size());
  std::vector<Result> all;
  for (std::size_t i = 0; i < workers.size(); ++i) {
    Worker& w = workers[i];
    // A function's cells are stored when they all came from the worker and none is an error (a
    // crash, a timeout, a lost browser: not a function of the inputs alone).
    if (!to_store[i].empty()) {
      std::map<std::string, std::vector<Result>> by_unit;
      bool whole = true;
      for (const auto& r : w.results) {
        if (r.function == "(worker)") whole = false;
        by_unit[r.file + "|" + r.key].push_back(r);
      }
      for (auto& [unit, key] : to_store[i]) {
        auto it = by_unit.find(unit);
        if (auto v = verify[i].find(unit); v != verify[i].end()) {
          ++verified;
          const std::vector<Result> none;
          const std::vector<Result>& ran = it == by_unit.end() ? none : it->second;
          if (cells_payload(ran) != cells_payload(v->second))
            differences.push_back(unit + " " + configs[i].name() + ": the stored cells differ from a run now (" +
                                  std::to_string(v->second.size()) + " stored, " + std::to_string(ran.size()) +
                                  " run); the key misses an input");
          continue;  // what is stored stays: the difference is the report
        }
        if (!whole || it == by_unit.end()) continue;
        if (std::any_of(it->second.begin(), it->second.end(), [](const Result& r) { return r.status == Status::error; }))
          continue;
        o.cache->put(key, cells_payload(it->second));
      }
    }
    std::vector<Result> cells = std::move(w.results);
    if (!cached[i].empty()) {
      for (auto& r : cached[i]) cells.push_back(std::move(r));
      std::stable_sort(cells.begin(), cells.end(),
                       [&](const Result& a, const Result& b) { return cell_before(a, b, order, o.stages); });
    }
    for (auto& r : cells) all.push_back(std::move(r));
  }
  if (stats) {
    stats->prepare = prepared;
    stats->cache = cache_seconds;
    stats->cached_functions = cached_functions;
    stats->run_functions = run_functions;
    stats->cached_cells = cached_cells;
    stats->verified = verified;
    stats->cache_differences = differences;
    stats->wall = since(started);
    stats->configs.clear();
    for (auto& w : workers) {
      w.timings.config = w.config.name();
      stats->configs.push_back(w.timings);
    }
  }
  return all;
}

std::vector<Config> default_configs(std::vector<std::string>* notes, const std::vector<std::string>& langs) {
  // Probed in a child: enumerating EGL and Vulkan devices loads drivers (and their threads), and
  // workers fork from this process. Bit 0: a hardware EGL device; bit 1: no Vulkan lavapipe.
  io::Child probe = io::fork_child("the device probe", [](int) {
    int bits = has_vendor_device() ? 1 : 0;
    if (!engine_absent("vulkan").empty()) bits |= 2;
    std::fflush(nullptr);
    return bits;
  });
  const io::Ended ended = probe.wait();
  const int bits = ended.exited ? ended.code : 2;
  std::vector<Config> c;
  for (const auto& b : engine_backends()) {
    const auto runs = engine_languages(b);
    if (std::none_of(runs.begin(), runs.end(), [&](const std::string& l) {
          return std::find(langs.begin(), langs.end(), l) != langs.end();
        }))
      continue;  // none of the languages asked for (webgpu: only with wgsl)
    // Asked for by its language, the webgpu engine always runs: without a browser (or WebGPU) its
    // cells are error rows that say what to install, beside the other engines' results.
    std::string why = b == "vulkan"   ? ((bits & 2) ? "no Vulkan lavapipe device (Debian package mesa-vulkan-drivers)" : "")
                      : b == "webgpu" ? ""
                                      : engine_absent(b);
    if (!why.empty()) {
      if (notes) notes->push_back(why + ": the " + b + " backend is not run");
      continue;
    }
    for (const auto& d : default_drivers(b)) c.push_back({b, d});
  }
  if (bits & 1) c.push_back({"egl", "vendor"});
  else if (notes) notes->push_back("no hardware EGL device: Mesa's drivers only");
  return c;
}

}  // namespace shadebook::harness
