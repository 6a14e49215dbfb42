// glslang's answers (the exact overload of every call, the built-in functions of a target), asked
// of glslang or read from the index that `shadebook export --write-index` records.
//
// The index is plain text, one record a line, fields separated by tabs:
//   shadebook-export-index 4 <glslang version>
//   U <key> <key>...                          units with the same call graph: each key the fnv1a64 of
//                                             a unit's flattened text (no target), ':', the target
//   F <file> <line> <mangled> <callee>...     a function of that unit (root-relative file, 1-based line)
//   G <callee>...                             calls outside every function
//   B <target> <name>...                      glslang's built-in functions for a target
//   L <library digest> <version> <commit>     the library and the program the C and N lines are of
//   C <file>|<signature> <hash>=<target>,...  a public function's closure hash for the targets it
//                                             claims ("-": no export for them), as closure_hash says
//   N <name> <file>...                        the files that define a function of that name
//   E <bytes> <fnv1a64>                       the end: the bytes before this line and their digest
// An index that does not end with an E line that verifies (cut short, edited) is not used: every
// answer is then glslang's (issue 23: a cut-short index gave "no function 'sb_blinnPhongShade'").
// An entry is used only for the unit whose text hashes to its key, and the C and N lines only for
// the library and program whose L line they follow, so a stale index is never wrong, only unused.
#include <glslang/build_info.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "internal.hpp"
#include "shadebook/io/atomic_file.hpp"
#include "shadebook/io/text.hpp"

namespace shadebook::exporter {

namespace {

std::string glslang_version() {
  return std::to_string(GLSLANG_VERSION_MAJOR) + "." + std::to_string(GLSLANG_VERSION_MINOR) + "." +
         std::to_string(GLSLANG_VERSION_PATCH);
}

std::string header_line() { return "shadebook-export-index 4 " + glslang_version(); }

// Whether `ix` ends with the E line that index_text writes: the bytes before it and their digest.
bool verified(std::string_view ix) {
  if (ix.size() < 4 || ix.back() != '\n') return false;
  const std::size_t e = ix.rfind("\nE\t", ix.size() - 2);
  if (e == std::string_view::npos) return false;
  const std::string_view body = ix.substr(0, e + 1);
  return ix.substr(e + 1) == "E\t" + std::to_string(body.size()) + "\t" + io::fnv1a64(body) + "\n";
}

std::string library_line(const Library& lib) {
  return "L\t" + lib.digest() + "\t" + std::string(version()) + "\t" + std::string(commit());
}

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

pp::Resolved LibraryHost::resolve(const std::string& path) {
  const std::string n = std::filesystem::path(path).lexically_normal().string();
  if (const LibraryFile* f = lib_.file(n); f && f->canonical == n) return {pp::EntryKind::file, n, ""};
  if (n == lib_.root()) return {pp::EntryKind::directory, n, ""};
  if (n.compare(0, lib_.root().size() + 1, lib_.root() + "/") == 0) {
    for (const auto& f : lib_.files())
      if (f->canonical.compare(0, n.size() + 1, n + "/") == 0) return {pp::EntryKind::directory, n, ""};
  }
  return fs_.resolve(path);
}

pp::ReadResult LibraryHost::read(const std::string& canonical) {
  if (const LibraryFile* f = lib_.file(canonical); f && f->canonical == canonical) return {true, f->text, ""};
  return fs_.read(canonical);
}

Oracle::Oracle(const Library& lib) : lib_(lib), host_(lib) {}

std::string_view Oracle::index() {
  if (index_loaded_) return index_.text();
  index_loaded_ = true;
  std::vector<std::string> candidates;
  if (const char* env = std::getenv("SHADEBOOK_EXPORT_INDEX")) {
    if (std::string(env) == "none") return index_.text();
    candidates.push_back(env);
  } else {
    const std::string dir = exe_dir();
    candidates = {dir + "/export_index.txt", dir + "/../share/shadebook/export_index.txt"};
  }
  // Mapped, not read (90 KB; a fresh page costs as much as a system call here): the build writes
  // it by rename (io::atomic_write), so a mapped index is never cut short under its reader; an
  // install copying over it while an export runs is the one way to fault that export.
  for (const auto& c : candidates) {
    io::MappedFile m;
    if (!m.open(c, io::limits::index).empty()) continue;
    if (m.text().compare(0, header_line().size() + 1, header_line() + "\n") != 0) continue;  // another glslang
    if (!verified(m.text())) {
      std::fprintf(stderr, "shadebook export: note: the export index '%s' is cut short or edited; glslang answers instead\n",
                   c.c_str());
      continue;
    }
    index_ = std::move(m);
    index_path_ = c;
    break;
  }
  return index_.text();
}

std::string Oracle::key_of(const Flat& flat, pp::Target t) {
  if (flat.hash.empty()) flat.hash = fnv1a64(flat.text);
  return flat.hash + ":" + std::string(pp::target_name(t));
}

const UnitGraph* Oracle::from_index(const std::string& key) {
  const std::string_view ix = index();
  // The key on a "U" line: "\t<key>" followed by a tab or the line's end.
  std::size_t i = std::string::npos, u = 0;
  const std::string needle = "\t" + key;
  auto find = [&](std::size_t from) -> std::size_t {
    if (from >= ix.size()) return std::string::npos;
    const void* p = ::memmem(ix.data() + from, ix.size() - from, needle.data(), needle.size());
    return p ? static_cast<std::size_t>(static_cast<const char*>(p) - ix.data()) : std::string::npos;
  };
  for (std::size_t at = find(0); at != std::string::npos; at = find(at + 1)) {
    const std::size_t after = at + 1 + key.size();
    if (after < ix.size() && ix[after] != '\t' && ix[after] != '\n') continue;
    std::size_t line = ix.rfind('\n', at);
    if (line == std::string::npos || ix.compare(line + 1, 2, "U\t") != 0) continue;
    u = line + 1;
    i = ix.find('\n', at);
    if (i != std::string::npos) ++i;
    break;
  }
  if (i == std::string::npos) return nullptr;
  UnitGraph g;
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
    if (f.size() < 4) return nullptr;
    UnitGraph::Fn fn;
    const LibraryFile* file = lib_.file(f[1]);
    if (file == nullptr) return nullptr;
    const int line_no = std::atoi(std::string(f[2]).c_str());
    bool found = false;
    const auto& decls = file->unit().decls;
    for (std::size_t d = 0; d < decls.size(); ++d) {
      if (decls[d].kind == syntax::DeclKind::function && decls[d].line == line_no) {
        fn.decl = {file, d};
        found = true;
        break;
      }
    }
    if (!found) return nullptr;
    fn.mangled = std::string(f[3]);
    fn.name = fn.mangled.substr(0, fn.mangled.find('('));
    for (std::size_t k = 4; k < f.size(); ++k) fn.calls.emplace_back(f[k]);
    g.functions.push_back(std::move(fn));
  }
  // The targets with the same graph share the index's lines, and now this one graph.
  store_.push_back(std::move(g));
  const UnitGraph* shared = &store_.back();
  const std::size_t u_end = std::min(ix.find('\n', u), ix.size());
  const auto keys = fields(ix.substr(u, u_end - u));
  for (std::size_t k = 1; k < keys.size(); ++k) graphs_.emplace(std::string(keys[k]), shared);
  return shared;
}

pp::Preprocessor& Oracle::preprocessor(std::optional<pp::Target> t, const Defines& defines) {
  std::string key = t ? std::string(pp::target_name(*t)) : "";
  for (const auto& [n, v] : defines) key += "|" + n + "=" + v;
  auto& pre = preprocessors_[key];
  if (!pre) {
    pp::Options po;
    po.include_dirs = {lib_.root()};
    po.target = t;
    po.lines = pp::LineMode::none;
    po.source_table = false;
    po.defines = defines;
    pre = std::make_unique<pp::Preprocessor>(host_, po);
  }
  return *pre;
}

namespace {
Flat to_flat(pp::Result r, std::vector<pp::Diagnostic>& diagnostics) {
  Flat flat;
  flat.ok = r.ok;
  flat.text = std::move(r.text);
  flat.map = std::move(r.map);
  flat.dependencies = std::move(r.dependencies);
  flat.diagnostics = std::move(diagnostics);
  diagnostics.clear();
  return flat;
}
}  // namespace

const Flat& Oracle::flat(const LibraryFile& file, const Defines& defines) {
  std::string key = file.name;
  for (const auto& [n, v] : defines) key += "|" + n + "=" + v;
  auto it = flats_.find(key);
  if (it != flats_.end()) return it->second;
  pp::Result r = preprocessor(std::nullopt, defines).run_text("#include \"" + file.name + "\"\n", "<shadebook export>", lib_.root());
  return flats_.emplace(key, to_flat(std::move(r), host_.diagnostics)).first->second;
}

Flat Oracle::flatten_for(const LibraryFile& file, pp::Target t, const Defines& defines) {
  pp::Result r = preprocessor(t, defines).run_text("#include \"" + file.name + "\"\n", "<shadebook export>", lib_.root());
  return to_flat(std::move(r), host_.diagnostics);
}

Flat Oracle::flatten_text(const std::string& text) {
  pp::Result r = preprocessor(std::nullopt, {}).run_text(text, "<shadebook export>", lib_.root());
  return to_flat(std::move(r), host_.diagnostics);
}

void Oracle::attach(const Flat& flat, const compile::CallGraph& cg, UnitGraph& g) const {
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
      if (const LibraryFile* file = lib_.file(src.canonical); file && file->canonical == src.canonical) {
        const auto& decls = file->unit().decls;
        for (std::size_t d = 0; d < decls.size(); ++d) {
          if (decls[d].kind == syntax::DeclKind::function && decls[d].line <= o->line && o->line <= decls[d].last_line) {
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

UnitGraph Oracle::graph_of(const Flat& flat, pp::Target t, compile::Stage stage, const std::string& name) const {
  UnitGraph g;
  compile::CallGraph cg = compile::call_graph(flat.text, flat.map, t, stage, name);
  attach(flat, cg, g);
  return g;
}

const UnitGraph& Oracle::file_graph(const LibraryFile& file, pp::Target t, const Defines& defines) {
  const Flat& plain = flat(file, defines);
  const std::string key = key_of(plain, t);
  auto it = graphs_.find(key);
  if (it != graphs_.end()) return *it->second;
  if (plain.ok)
    if (const UnitGraph* g = from_index(key)) return *g;
  UnitGraph g;
  if (!plain.ok) {
    g.diagnostics = plain.diagnostics;
  } else {
    const Flat full = flatten_for(file, t, defines);
    if (!full.ok) g.diagnostics = full.diagnostics;
    else g = graph_of(full, t, compile::Stage::lib, file.name);
  }
  store_.push_back(std::move(g));
  return *graphs_.emplace(key, &store_.back()).first->second;
}

const std::vector<std::string>& Oracle::builtins(pp::Target t) {
  auto it = builtins_.find(t);
  if (it != builtins_.end()) return it->second;
  std::vector<std::string> names;
  const std::string_view ix = index();
  const std::string needle = "\nB\t" + std::string(pp::target_name(t)) + "\t";
  std::size_t at = ix.empty() ? std::string::npos : ix.find(needle);
  if (at != std::string::npos) {
    std::size_t nl = ix.find('\n', at + 1);
    auto f = fields(std::string_view(ix).substr(at + 1, nl == std::string::npos ? std::string::npos : nl - at - 1));
    for (std::size_t k = 2; k < f.size(); ++k) names.emplace_back(f[k]);
  } else {
    names = compile::builtin_functions(t);
  }
  return builtins_.emplace(t, std::move(names)).first->second;
}

bool Oracle::library_known() {
  if (library_section_ < 0) {
    const std::string_view ix = index();
    const std::string line = "\n" + library_line(lib_) + "\n";
    const void* p = ix.empty() ? nullptr : ::memmem(ix.data(), ix.size(), line.data(), line.size());
    library_section_ = p == nullptr ? 0 : static_cast<long>(static_cast<const char*>(p) - ix.data()) + static_cast<long>(line.size()) - 1;
  }
  return library_section_ > 0;
}

std::vector<std::string_view> Oracle::library_fields(char tag, std::string_view name) {
  if (!library_known()) return {};
  const std::string_view ix = index();
  const std::string needle = "\n" + std::string(1, tag) + "\t" + std::string(name) + "\t";
  const auto from = static_cast<std::size_t>(library_section_);
  const void* p = ::memmem(ix.data() + from, ix.size() - from, needle.data(), needle.size());
  if (p == nullptr) return {};
  const std::size_t b = static_cast<std::size_t>(static_cast<const char*>(p) - ix.data()) + 1;
  const std::size_t e = std::min(ix.find('\n', b), ix.size());
  return fields(std::string_view(ix).substr(b, e - b));
}

std::optional<std::string> Oracle::recorded_closure(const LibraryFunction& fn, pp::Target t) {
  if (!library_known()) return std::nullopt;
  // "C <key> <hash>=<target>,<target>... ...": the targets with one text share a field.
  const std::string_view tn = pp::target_name(t);
  for (const auto& f : library_fields('C', fn.file->name + "|" + fn.signature)) {
    const std::size_t eq = f.find('=');
    if (eq == std::string_view::npos) continue;
    for (std::string_view ts = f.substr(eq + 1); !ts.empty();) {
      const std::size_t comma = std::min(ts.find(','), ts.size());
      if (ts.substr(0, comma) == tn) return f.substr(0, eq) == "-" ? std::string() : std::string(f.substr(0, eq));
      ts.remove_prefix(std::min(comma + 1, ts.size()));
    }
  }
  return std::nullopt;
}

std::vector<const LibraryFunction*> Oracle::functions_named(std::string_view name) {
  if (!library_known()) return lib_.functions_named(name);
  // "N <name> <file>...": the files that define a function of that name; none such, no line.
  std::vector<const LibraryFunction*> out;
  const auto f = library_fields('N', name);
  for (std::size_t k = 2; k < f.size(); ++k)
    if (const LibraryFile* file = lib_.file(f[k]))
      for (const auto& fn : file->functions())
        if (fn.name == name) out.push_back(&fn);
  return out;
}

std::string Oracle::index_text() {
  // glslang's answers, not a previous index's: the program that wrote that one may have differed.
  index_loaded_ = true;
  index_ = io::MappedFile();
  index_path_.clear();
  library_section_ = 0;
  // Each file's call graph per target it claims; the targets whose graphs are the same share a line.
  std::string out = header_line() + "\n";
  for (const auto& f : lib_.files()) {
    std::vector<pp::Target> ts;
    if (const syntax::HeaderEntry* e = f->header().targets()) ts = parse_targets(e->value);
    if (ts.empty()) ts.assign(std::begin(pp::all_targets), std::end(pp::all_targets));
    const Flat& plain = flat(*f, {});
    if (!plain.ok) continue;
    std::vector<std::pair<std::string, std::string>> blocks;  // body, its keys
    for (pp::Target t : ts) {
      const Flat full = flatten_for(*f, t, {});
      if (!full.ok) continue;
      UnitGraph g = graph_of(full, t, compile::Stage::lib, f->name);
      store_.push_back(g);  // for the closures below
      graphs_.emplace(key_of(plain, t), &store_.back());
      if (!g.compiled) continue;
      std::string body;
      for (const auto& fn : g.functions) {
        if (fn.decl.file == nullptr) continue;
        body += "F\t" + fn.decl.file->name + "\t" + std::to_string(fn.decl.get().line) + "\t" + fn.mangled;
        for (const auto& c : fn.calls) body += "\t" + c;
        body += "\n";
      }
      if (!g.global_calls.empty()) {
        body += "G";
        for (const auto& c : g.global_calls) body += "\t" + c;
        body += "\n";
      }
      auto same = std::find_if(blocks.begin(), blocks.end(), [&](const auto& b) { return b.first == body; });
      if (same == blocks.end()) blocks.push_back({body, key_of(plain, t)});
      else same->second += "\t" + key_of(plain, t);
    }
    for (const auto& [body, keys] : blocks) out += "U\t" + keys + "\n" + body;
  }
  for (pp::Target t : pp::all_targets) {
    out += "B\t" + std::string(pp::target_name(t));
    for (const auto& n : builtins(t)) out += "\t" + n;
    out += "\n";
  }
  // Every public function's export alone per target it claims: what the banner's proof compares
  // with the proof record, so that an export need not select each function again to know it.
  out += library_line(lib_) + "\n";
  std::map<std::string, std::vector<std::string>> defined;  // function name -> the files defining one
  for (const auto& fn : lib_.functions()) {
    auto& files = defined[fn.name];
    if (std::find(files.begin(), files.end(), fn.file->name) == files.end()) files.push_back(fn.file->name);
    if (!fn.is_public) continue;
    std::vector<std::pair<std::string, std::string>> by_hash;  // hash ("-": none), its targets
    for (pp::Target t : fn.targets.empty() ? std::vector<pp::Target>(std::begin(pp::all_targets), std::end(pp::all_targets)) : fn.targets) {
      std::string h = closure_hash(lib_, fn, t, *this);
      if (h.empty()) h = "-";
      auto same = std::find_if(by_hash.begin(), by_hash.end(), [&](const auto& b) { return b.first == h; });
      if (same == by_hash.end()) by_hash.push_back({h, std::string(pp::target_name(t))});
      else same->second += "," + std::string(pp::target_name(t));
    }
    out += "C\t" + fn.file->name + "|" + fn.signature;
    for (const auto& [h, ts] : by_hash) out += "\t" + h + "=" + ts;
    out += "\n";
  }
  for (const auto& [name, files] : defined) {
    out += "N\t" + name;
    for (const auto& f : files) out += "\t" + f;
    out += "\n";
  }
  return out + "E\t" + std::to_string(out.size()) + "\t" + io::fnv1a64(out) + "\n";
}

std::string write_index(const Library& lib, const std::string& path) {
  Oracle o(lib);
  return io::atomic_write(path, o.index_text());
}

}  // namespace shadebook::exporter
