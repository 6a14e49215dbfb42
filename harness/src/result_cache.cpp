#include "shadebook/harness/result_cache.hpp"

#include <glob.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string_view>

#include "shadebook/browser/browser.hpp"
#include "shadebook/io/atomic_file.hpp"
#include "shadebook/io/limits.hpp"
#include "shadebook/preprocess/preprocess.hpp"

extern char** environ;

namespace shadebook::harness {
namespace {

using nlohmann::json;

// The format of a payload; another format is another key (the "payload" part).
constexpr std::string_view kPayloadFormat = "cells 1";

// The environment a driver reads: Mesa's and Gallium's variables, LLVM's, the Vulkan loader's and
// layers', the dynamic linker's, and shadebook's own test switches.
bool driver_variable(std::string_view name) {
  static constexpr std::string_view prefixes[] = {"GALLIUM_", "LP_", "MESA_", "LIBGL_", "EGL_", "GALLIVM_", "SOFTPIPE_",
                                                  "ST_", "NIR_", "GLSL_", "DRI", "VK_", "LVP_", "VKD3D", "LD_", "SHADEBOOK_",
                                                  "__GLX_", "__EGL_", "GBM_", "DISPLAY", "WAYLAND_"};
  if (name.rfind("SHADEBOOK_CACHE", 0) == 0) return false;  // where the cache is changes no result
  return std::any_of(std::begin(prefixes), std::end(prefixes), [&](std::string_view p) { return name.rfind(p, 0) == 0; });
}

// The folder the system's libraries are in: Debian's multiarch folder (/usr/lib/x86_64-linux-gnu),
// else the first of the usual ones that exists.
std::string system_libdir() {
  for (const char* d : {"/usr/lib/x86_64-linux-gnu", "/usr/lib/aarch64-linux-gnu", "/usr/lib64", "/usr/lib"}) {
    struct stat st {};
    if (::stat(d, &st) == 0 && S_ISDIR(st.st_mode)) return d;
  }
  return "/usr/lib";
}

void add_glob(const std::string& pattern, std::vector<std::string>& files) {
  glob_t g{};
  if (::glob(pattern.c_str(), 0, nullptr, &g) == 0)
    for (std::size_t i = 0; i < g.gl_pathc; ++i) files.emplace_back(g.gl_pathv[i]);
  ::globfree(&g);
}

// The files whose bytes make a backend's results: its drivers.
std::vector<std::string> driver_files(const std::string& backend) {
  const std::string lib = system_libdir();
  std::vector<std::string> files;
  const bool gl = backend == "egl" || backend == "osmesa", vk = backend == "vulkan";
  const bool web = backend.rfind("web", 0) == 0;
  const bool known = gl || vk || web;
  if (gl || !known) {
    for (const char* p : {"/libEGL*.so*", "/libGL*.so*", "/libOSMesa*.so*", "/libglapi*.so*", "/libgallium*.so*",
                          "/libgbm*.so*", "/libdrm*.so*", "/dri/*.so"})
      add_glob(lib + p, files);
    add_glob("/usr/share/glvnd/egl_vendor.d/*.json", files);
  }
  if (vk || !known) {
    add_glob(lib + "/libvulkan*.so*", files);
    add_glob("/usr/share/vulkan/icd.d/*.json", files);
    add_glob("/usr/share/vulkan/explicit_layer.d/*.json", files);
    add_glob("/usr/share/vulkan/implicit_layer.d/*.json", files);
    add_glob("/etc/vulkan/icd.d/*.json", files);
  }
  if (gl || vk || !known) add_glob(lib + "/libLLVM*.so*", files);
  if (web || !known) {
    const std::string exe = browser::find_executable();
    if (!exe.empty()) {
      files.push_back(exe);
      const std::string dir = io::parent_folder(exe);
      add_glob(dir + "/*.so*", files);
      add_glob(dir + "/*.pak", files);
    }
  }
  std::sort(files.begin(), files.end());
  files.erase(std::unique(files.begin(), files.end()), files.end());
  return files;
}


}  // namespace

std::string engine_identity(const Config& c) {
  std::vector<std::string> lines;
  lines.push_back("config " + c.name());
  for (char** e = environ; e && *e; ++e) {
    std::string_view v = *e;
    if (driver_variable(v.substr(0, v.find('=')))) lines.push_back("env " + std::string(v));
  }
  for (const std::string& f : driver_files(c.backend)) lines.push_back("file " + cache::file_identity(f));
  std::sort(lines.begin() + 1, lines.end());
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}

struct CellKeys::Impl {
  const Library& lib;
  const RunOptions& o;
  pp::FileSystemHost host;
  std::map<pp::Target, std::unique_ptr<pp::Preprocessor>> pps;
  std::map<std::string, std::string> flat;  // file + "|" + target -> digest of its flattened text
  std::map<std::string, std::string> raw;   // file -> digest of its bytes
  std::map<std::string, std::string> functions;  // file|key -> digest of its part of the key
  std::string options;                      // digest of the run's options
  std::string canonical_root;               // the library's folder, real path, with a '/'
  std::mutex mutex;                         // over the maps; the preprocessors run under it

  std::string function_part(const Function& fn);

  Impl(const Library& l, const RunOptions& opts) : lib(l), o(opts) {
    std::string t = "targets";
    for (pp::Target x : o.targets) t += " " + std::string(pp::target_name(x));
    t += "\nstages";
    for (Stage s : o.stages) t += " " + std::string(stage_name(s));
    t += "\nlangs";
    for (const auto& x : o.langs) t += " " + x;
    t += "\nshader models";
    for (const auto& x : o.shader_models) t += " " + x;
    t += "\ngrid " + std::to_string(o.grid.width) + "x" + std::to_string(o.grid.height);
    t += "\nsamples " + std::to_string(o.samples) + "\nseed " + std::to_string(o.seed) + "\n";
    options = cache::digest(t);
    char* real = ::realpath(lib.root.c_str(), nullptr);
    canonical_root = (real ? std::string(real) : lib.root) + "/";
    std::free(real);
  }

  std::string flattened(const std::string& file, pp::Target t) {
    std::lock_guard<std::mutex> l(mutex);
    const std::string k = file + "|" + std::string(pp::target_name(t));
    if (auto it = flat.find(k); it != flat.end()) return it->second;
    auto& pp = pps[t];
    if (!pp) {
      pp::Options po;
      po.include_dirs = {lib.root};
      po.target = t;
      po.lines = pp::LineMode::none;
      po.source_table = false;
      pp = std::make_unique<pp::Preprocessor>(host, po);
    }
    pp::Result r = pp->run(lib.root + "/" + file);
    // A file that does not preprocess: its errors are the text (its cells are errors, and a fix
    // is a new key).
    std::string text = r.ok ? r.text : "does not preprocess: " + std::to_string(r.errors) + " errors";
    // The files read, by their names under the library's folder where they are there: a checkout
    // moved elsewhere (another CI workspace) keeps its keys.
    for (const auto& d : r.dependencies)
      text += "\ndependency " + (d.rfind(canonical_root, 0) == 0 ? d.substr(canonical_root.size()) : d);
    return flat[k] = cache::digest(text);
  }

  std::string bytes_of(const std::string& file) {
    std::lock_guard<std::mutex> l(mutex);
    if (auto it = raw.find(file); it != raw.end()) return it->second;
    std::string data;
    std::string why = io::read_file(lib.root + "/" + file, data, io::limits::source);
    return raw[file] = cache::digest(why.empty() ? data : "unreadable: " + why);
  }
};

CellKeys::CellKeys(const Library& lib, const RunOptions& o) : impl_(new Impl(lib, o)) {}
CellKeys::~CellKeys() { delete impl_; }

std::string CellKeys::Impl::function_part(const Function& fn) {
  const std::string unit = fn.file + "|" + fn.sig.key();
  {
    std::lock_guard<std::mutex> l(mutex);
    if (auto it = functions.find(unit); it != functions.end()) return it->second;
  }
  cache::Key k("function");
  k.add_digest("options", options);
  k.add("function", unit);
  k.add_digest("file", bytes_of(fn.file));
  // Per target it may run: the library text that target's kernels compile, and the wrappers.
  std::vector<pp::Target> targets = fn.contract.targets;
  if (!o.targets.empty()) {
    std::vector<pp::Target> kept;
    for (pp::Target t : targets)
      if (std::find(o.targets.begin(), o.targets.end(), t) != o.targets.end()) kept.push_back(t);
    targets = kept;
  }
  for (pp::Target t : targets) {
    const std::string tn(pp::target_name(t));
    const KernelSource* src = nullptr;
    if (o.sources) {
      auto it = o.sources->find(kernel_source_key(fn, t));
      if (it != o.sources->end()) src = &it->second;
      k.add("export " + tn, src ? src->text + "\n" + src->function + "\n" + src->error : std::string("none"));
    } else {
      k.add_digest("library " + tn, flattened(fn.file, t));
    }
    std::string wrappers;
    for (Stage s : o.stages) {
      try {
        wrappers += generate(fn, lib.structs, t, s, o.grid, 0, Dialect::gl, src).wrapper;
      } catch (const std::exception& e) {
        wrappers += std::string("none: ") + e.what();
      }
      wrappers += "\n---\n";
    }
    k.add("wrappers " + tn, wrappers);
  }
  // The references and the inputs they are given: made by this program (program) from the
  // contract (file), the seed and the sample count (options), unless the run names references of
  // its own (a user's, built apart from this program).
  k.add("references", o.reference_identity);
  std::string d = k.digest();
  std::lock_guard<std::mutex> l(mutex);
  return functions[unit] = d;
}

cache::Key CellKeys::key(const std::string& engine, const Config& c, const Function& fn) {
  cache::Key k("check");
  k.add("payload", kPayloadFormat);
  k.add_digest("program", cache::program_identity());
  k.add_digest("engine", engine);
  k.add("config", c.name());
  k.add_digest("function", impl_->function_part(fn));
  return k;
}

std::string cells_payload(const std::vector<Result>& cells) {
  json arr = json::array();
  for (const auto& r : cells) arr.push_back(to_json(r));
  // CBOR: a third of the time JSON text takes to read back, and every double exactly.
  const std::vector<std::uint8_t> bytes = json::to_cbor(json{{"format", kPayloadFormat}, {"cells", arr}});
  return std::string(bytes.begin(), bytes.end());
}

std::optional<std::vector<Result>> cells_from_payload(std::string_view payload) {
  json j = json::from_cbor(payload.begin(), payload.end(), true, false);
  if (j.is_discarded() || !j.is_object() || j.value("format", "") != kPayloadFormat || !j.contains("cells") ||
      !j["cells"].is_array())
    return std::nullopt;
  std::vector<Result> out;
  try {
    for (const auto& c : j["cells"]) out.push_back(result_from_json(c, "cell"));
  } catch (const std::exception&) {
    return std::nullopt;
  }
  return out;
}

bool cell_before(const Result& a, const Result& b, const std::map<std::string, std::size_t>& order,
                 const std::vector<Stage>& stages) {
  auto lang_rank = [](const Result& r) { return r.lang == "glsl" ? 0 : r.lang == "hlsl" ? 1 : 2; };
  auto target_rank = [](const Result& r) -> std::size_t {
    for (std::size_t i = 0; i < std::size(pp::all_targets); ++i)
      if (pp::target_name(pp::all_targets[i]) == r.target) return i;
    return std::size(pp::all_targets);
  };
  auto stage_rank = [&](const Result& r) -> std::size_t {
    for (std::size_t i = 0; i < stages.size(); ++i)
      if (stage_name(stages[i]) == r.stage) return i;
    return stages.size();
  };
  auto fn_rank = [&](const Result& r) {
    auto it = order.find(r.file + "|" + r.key);
    return it == order.end() ? order.size() : it->second;
  };
  const int la = lang_rank(a), lb = lang_rank(b);
  if (la != lb) return la < lb;
  if (la == 2 && a.lang != b.lang) return a.lang < b.lang;
  if (la == 0) {
    if (target_rank(a) != target_rank(b)) return target_rank(a) < target_rank(b);
    if (stage_rank(a) != stage_rank(b)) return stage_rank(a) < stage_rank(b);
  } else {
    if (stage_rank(a) != stage_rank(b)) return stage_rank(a) < stage_rank(b);
    if (a.target != b.target) return a.target < b.target;
  }
  return fn_rank(a) < fn_rank(b);
}

}  // namespace shadebook::harness
