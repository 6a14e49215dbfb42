// glslang's answers (the exact overload of every call, the built-in functions of a target), asked
// of glslang or read from the index that `shadebook export --write-index` records.
//
// The index is plain text, one record a line, fields separated by tabs:
//   shadebook-export-index 1 <glslang version>
//   U <key>                                   a unit: fnv1a64 of its flattened text and target
//   F <file> <line> <mangled> <callee>...     a function of that unit (root-relative file, 1-based line)
//   G <callee>...                             calls outside every function
//   B <target> <name>...                      glslang's built-in functions for a target
// An entry is used only for the unit whose text hashes to its key, so a stale index is never
// wrong, only unused.
#include <glslang/build_info.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "internal.hpp"
#include "shadebook/io/atomic_file.hpp"

namespace shadebook::exporter {

std::string fnv1a64(std::string_view text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  static const char* const hex = "0123456789abcdef";
  std::string out(16, '0');
  for (int i = 15; i >= 0; --i, h >>= 4) out[static_cast<std::size_t>(i)] = hex[h & 15u];
  return out;
}

namespace {

std::string glslang_version() {
  return std::to_string(GLSLANG_VERSION_MAJOR) + "." + std::to_string(GLSLANG_VERSION_MINOR) + "." +
         std::to_string(GLSLANG_VERSION_PATCH);
}

std::string header_line() { return "shadebook-export-index 1 " + glslang_version(); }

std::string exe_dir() {
  char buf[4096];
  ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return "";
  std::string p(buf, static_cast<std::size_t>(n));
  return p.substr(0, p.find_last_of('/'));
}

std::vector<std::string_view> fields(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i <= line.size()) {
    std::size_t t = line.find('\t', i);
    if (t == std::string_view::npos) t = line.size();
    out.push_back(line.substr(i, t - i));
    i = t + 1;
  }
  return out;
}

}  // namespace

Oracle::Oracle(const Library& lib) : lib_(lib) {}

const std::string& Oracle::index() {
  if (index_loaded_) return index_;
  index_loaded_ = true;
  std::vector<std::string> candidates;
  if (const char* env = std::getenv("SHADEBOOK_EXPORT_INDEX")) {
    if (std::string(env) == "none") return index_;
    candidates.push_back(env);
  } else {
    const std::string dir = exe_dir();
    candidates = {dir + "/export_index.txt", dir + "/../share/shadebook/export_index.txt"};
  }
  for (const auto& c : candidates) {
    std::ifstream in(c, std::ios::binary);
    if (!in) continue;
    std::stringstream ss;
    ss << in.rdbuf();
    std::string text = ss.str();
    if (text.compare(0, header_line().size() + 1, header_line() + "\n") != 0) continue;  // another glslang
    index_ = std::move(text);
    index_path_ = c;
    break;
  }
  return index_;
}

std::string Oracle::key_of(const Flat& flat, pp::Target t) const {
  return fnv1a64(flat.text + "\x1f" + std::string(pp::target_name(t)));
}

bool Oracle::from_index(const std::string& key, UnitGraph& g) {
  const std::string& ix = index();
  if (ix.empty()) return false;
  const std::string needle = "\nU\t" + key + "\n";
  std::size_t at = ix.find(needle);
  if (at == std::string::npos) return false;
  std::size_t i = at + needle.size();
  g.compiled = true;
  while (i < ix.size()) {
    std::size_t nl = ix.find('\n', i);
    if (nl == std::string::npos) nl = ix.size();
    std::string_view line(ix.data() + i, nl - i);
    i = nl + 1;
    if (line.empty() || (line[0] != 'F' && line[0] != 'G')) break;
    auto f = fields(line);
    if (line[0] == 'G') {
      for (std::size_t k = 1; k < f.size(); ++k) g.global_calls.emplace_back(f[k]);
      continue;
    }
    if (f.size() < 4) return false;
    UnitGraph::Fn fn;
    const LibraryFile* file = lib_.file(f[1]);
    if (file == nullptr) return false;
    const int line_no = std::atoi(std::string(f[2]).c_str());
    bool found = false;
    for (std::size_t d = 0; d < file->unit.decls.size(); ++d) {
      const auto& decl = file->unit.decls[d];
      if (decl.kind == syntax::DeclKind::function && decl.line <= line_no && line_no <= decl.last_line) {
        fn.decl = {file, d};
        found = true;
        break;
      }
    }
    if (!found) return false;
    fn.mangled = std::string(f[3]);
    fn.name = fn.mangled.substr(0, fn.mangled.find('('));
    for (std::size_t k = 4; k < f.size(); ++k) fn.calls.emplace_back(f[k]);
    g.functions.push_back(std::move(fn));
  }
  return true;
}

Flat Oracle::flatten_file(const LibraryFile& file, pp::Target t, const Defines& defines) const {
  pp::MemoryHost host;
  for (const auto& f : lib_.files()) host.add(f->canonical, f->text);
  pp::Options po;
  po.include_dirs = {lib_.root()};
  po.target = t;
  po.lines = pp::LineMode::none;
  po.source_table = false;
  po.defines = defines;
  pp::Preprocessor pre(host, po);
  pp::Result r = pre.run_text("#include \"" + file.name + "\"\n", "<shadebook export>", lib_.root());
  Flat flat;
  flat.ok = r.ok;
  flat.text = std::move(r.text);
  flat.map = std::move(r.map);
  flat.dependencies = std::move(r.dependencies);
  flat.diagnostics = std::move(host.diagnostics);
  return flat;
}

void Oracle::attach(const Flat& flat, const validate::CallGraph& cg, UnitGraph& g) const {
  g.compiled = cg.compiled;
  g.diagnostics = cg.diagnostics;
  g.global_calls = cg.global_calls;
  for (const auto& f : cg.functions) {
    UnitGraph::Fn fn;
    fn.mangled = f.mangled;
    fn.name = f.name;
    fn.calls = f.calls;
    if (auto o = flat.map.map_output_line(f.line); o && o->source >= 0 &&
                                                    static_cast<std::size_t>(o->source) < flat.map.sources.size()) {
      const pp::Source& src = flat.map.sources[static_cast<std::size_t>(o->source)];
      if (const LibraryFile* file = lib_.file(src.canonical)) {
        for (std::size_t d = 0; d < file->unit.decls.size(); ++d) {
          const auto& decl = file->unit.decls[d];
          if (decl.kind == syntax::DeclKind::function && decl.line <= o->line && o->line <= decl.last_line) {
            fn.decl = {file, d};
            break;
          }
        }
      }
      fn.user_file = src.display;
      fn.user_line = o->line;
    }
    g.functions.push_back(std::move(fn));
  }
}

UnitGraph Oracle::graph_of(const Flat& flat, pp::Target t, validate::Stage stage, const std::string& name) const {
  UnitGraph g;
  validate::CallGraph cg = validate::call_graph(flat.text, flat.map, t, stage, name);
  attach(flat, cg, g);
  return g;
}

const UnitGraph& Oracle::file_graph(const LibraryFile& file, pp::Target t, const Defines& defines) {
  const Flat flat = flatten_file(file, t, defines);
  const std::string key = key_of(flat, t);
  auto it = graphs_.find(key);
  if (it != graphs_.end()) return it->second;
  UnitGraph g;
  if (!flat.ok) {
    g.diagnostics = flat.diagnostics;
  } else if (!from_index(key, g)) {
    g = graph_of(flat, t, validate::Stage::lib, file.name);
  }
  return graphs_.emplace(key, std::move(g)).first->second;
}

const std::vector<std::string>& Oracle::builtins(pp::Target t) {
  auto it = builtins_.find(t);
  if (it != builtins_.end()) return it->second;
  std::vector<std::string> names;
  const std::string& ix = index();
  const std::string needle = "\nB\t" + std::string(pp::target_name(t)) + "\t";
  std::size_t at = ix.empty() ? std::string::npos : ix.find(needle);
  if (at != std::string::npos) {
    std::size_t nl = ix.find('\n', at + 1);
    auto f = fields(std::string_view(ix).substr(at + 1, nl == std::string::npos ? std::string::npos : nl - at - 1));
    for (std::size_t k = 2; k < f.size(); ++k) names.emplace_back(f[k]);
  } else {
    names = validate::builtin_functions(t);
  }
  return builtins_.emplace(t, std::move(names)).first->second;
}

std::string Oracle::index_text() {
  std::string out = header_line() + "\n";
  for (const auto& f : lib_.files()) {
    std::vector<pp::Target> ts;
    if (const syntax::HeaderEntry* e = f->header.targets()) ts = parse_targets(e->value);
    if (ts.empty()) ts.assign(std::begin(pp::all_targets), std::end(pp::all_targets));
    for (pp::Target t : ts) {
      const Flat flat = flatten_file(*f, t, {});
      if (!flat.ok) continue;
      UnitGraph g = graph_of(flat, t, validate::Stage::lib, f->name);
      if (!g.compiled) continue;
      out += "U\t" + key_of(flat, t) + "\n";
      for (const auto& fn : g.functions) {
        if (fn.decl.file == nullptr) continue;
        out += "F\t" + fn.decl.file->name + "\t" + std::to_string(fn.decl.get().line) + "\t" + fn.mangled;
        for (const auto& c : fn.calls) out += "\t" + c;
        out += "\n";
      }
      if (!g.global_calls.empty()) {
        out += "G";
        for (const auto& c : g.global_calls) out += "\t" + c;
        out += "\n";
      }
    }
  }
  for (pp::Target t : pp::all_targets) {
    out += "B\t" + std::string(pp::target_name(t));
    for (const auto& n : validate::builtin_functions(t)) out += "\t" + n;
    out += "\n";
  }
  return out;
}

std::string write_index(const Library& lib, const std::string& path) {
  Oracle o(lib);
  return io::atomic_write(path, o.index_text());
}

}  // namespace shadebook::exporter
