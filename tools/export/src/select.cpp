// The selection: roots, glslang's call graph, the closure, the order, the pieces and the renames.
#include <fnmatch.h>

#include <cstdio>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <functional>
#include <set>

#include "internal.hpp"
#include "shadebook/export/engine.hpp"

namespace shadebook::exporter {

namespace {

namespace fs = std::filesystem;
using syntax::DeclKind;

std::string no_spaces(std::string_view s) {
  std::string out;
  for (char c : s)
    if (c != ' ' && c != '\t') out += c;
  return out;
}


std::string target_list(const std::vector<pp::Target>& ts) {
  std::string s;
  for (pp::Target t : ts) s += (s.empty() ? "" : " ") + std::string(pp::target_name(t));
  return s;
}

std::string version_name(pp::Target t) {
  const int v = pp::target_version(t);
  std::string s = (pp::target_is_es(t) ? "GLSL ES " : "GLSL ") + std::to_string(v / 100) + "." + (v % 100 < 10 ? "0" : "") +
                  std::to_string(v % 100);
  if (t == pp::Target::vk450) s += " for Vulkan";
  return s;
}

// Which declarations a name may refer to textually: macros, structs, globals, blocks.
bool named_kind(const syntax::Declaration& d) {
  return !d.guard && (d.kind == DeclKind::macro || d.kind == DeclKind::structure || d.kind == DeclKind::variable ||
                      d.kind == DeclKind::block);
}

// The exportable declarations of a file, for a file root.
bool exportable(const syntax::Declaration& d) {
  return !d.guard && (d.kind == DeclKind::function || d.kind == DeclKind::macro || d.kind == DeclKind::structure ||
                      d.kind == DeclKind::variable || d.kind == DeclKind::block);
}

// The file system, and an engine's chunks under a folder of their own (chunk_root()), so that
// `#include <common>` finds three.js's ShaderChunk common as three.js resolves it.
class EngineHost : public pp::FileSystemHost {
 public:
  explicit EngineHost(const Engine* engine) : engine_(engine) {}
  std::string chunk_root() const { return "/<" + std::string(engine_ ? engine_->name() : "engine") + " chunks>"; }
  pp::Resolved resolve(const std::string& path) override {
    if (engine_) {
      const std::string root = chunk_root();
      if (path == root) return {pp::EntryKind::directory, root, ""};
      if (path.compare(0, root.size() + 1, root + "/") == 0) {
        if (engine_->chunk(path.substr(root.size() + 1))) return {pp::EntryKind::file, path, ""};
        return {pp::EntryKind::missing, path, ""};
      }
    }
    return pp::FileSystemHost::resolve(path);
  }
  pp::ReadResult read(const std::string& canonical) override {
    const std::string root = chunk_root();
    if (engine_ && canonical.compare(0, root.size() + 1, root + "/") == 0) {
      if (auto c = engine_->chunk(canonical.substr(root.size() + 1))) return {true, *c, ""};
      return {false, "", "no such chunk"};
    }
    return pp::FileSystemHost::read(canonical);
  }
  std::string display(const std::string& canonical) override {
    const std::string root = chunk_root();
    if (engine_ && canonical.compare(0, root.size() + 1, root + "/") == 0)
      return engine_->chunk_display(canonical.substr(root.size() + 1));
    return pp::FileSystemHost::display(canonical);
  }

 private:
  const Engine* engine_;
};

// glslang's longest identifier (MaxTokenLength in its scanner).
constexpr std::size_t kMaxIdentifier = 1024;

class Selector {
 public:
  Selector(const Library& lib, const Options& o, Export& out, Oracle& oracle) : lib_(lib), o_(o), out_(out), oracle_(oracle) {}

  bool run() {
    if (!check_options()) return false;
    if (!o_.from.empty()) {
      if (!o_.roots.empty()) return usage("give roots or --from, not both");
      if (!from_shader()) return false;
    } else {
      if (o_.roots.empty()) return usage("nothing to export: give a function, glob, signature or file, or --from SHADER");
      if (!resolve_roots()) return false;
      if (!pick_targets()) return false;
      if (!library_graphs()) return false;
    }
    close_over_calls();
    close_over_names();
    order();
    make_pieces();
    if (!rename()) return false;
    out_.selection.dependencies.insert(out_.selection.dependencies.end(), deps_.begin(), deps_.end());
    return true;
  }

 private:
  const Library& lib_;
  const Options& o_;
  Export& out_;
  Oracle& oracle_;
  std::vector<DeclRef> roots_;          // root declarations (functions and others)
  std::set<DeclRef> optional_;          // helpers a glob matched: dropped where compiled out
  std::vector<pp::Target> targets_;
  std::map<DeclRef, std::set<DeclRef>> edges_;  // function -> the functions it calls
  std::set<DeclRef> present_;           // functions glslang compiled (in some target's unit)
  std::set<DeclRef> kept_;
  std::vector<DeclRef> ordered_;
  Flat order_unit_;                     // the flattened text whose order the export keeps
  std::set<std::string> user_names_;    // names a --from shader declares
  std::map<std::string, std::string> user_where_;  // name -> "file:line"
  std::vector<std::string> deps_;
  Defines defines_;

  // -- diagnostics
  bool fail(std::string msg, std::vector<std::string> notes = {}, std::string file = "", int line = 0) {
    out_.diagnostics.push_back({pp::Severity::error, std::move(file), line, 0, std::move(msg), {}, std::move(notes)});
    return false;
  }
  bool usage(std::string msg) {
    out_.usage_error = true;
    return fail(std::move(msg));
  }

  bool check_options() {
    if (backend(o_.language) == nullptr) {
      std::string have;
      for (const auto& l : languages()) have += (have.empty() ? "" : ", ") + l;
      return usage("unknown language '" + o_.language + "' (" + have + ")");
    }
    if (o_.prefix) {
      const std::string& p = *o_.prefix;
      if (!p.empty() && !syntax::is_identifier(p))
        return usage("--prefix '" + p + "' is not the start of an identifier (letters, digits and '_', not first a digit)");
      std::string low = p;
      for (auto& c : low) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      if (low.compare(0, 3, "gl_") == 0)
        return usage("--prefix '" + p + "' starts with gl_ (or GL_), which GLSL reserves for itself");
      if (p.find("__") != std::string::npos || (!p.empty() && p.back() == '_' && p.size() >= 2 && p[p.size() - 2] == '_'))
        return usage("--prefix '" + p + "' contains '__', which GLSL reserves");
    }
    if (!o_.guard.empty()) {
      if (!syntax::is_identifier(o_.guard)) return usage("--guard '" + o_.guard + "' is not an identifier");
      if (o_.guard.find("__") != std::string::npos || o_.guard.compare(0, 3, "GL_") == 0)
        return usage("--guard '" + o_.guard + "': names with GL_ or __ are reserved in GLSL");
      if (o_.guard == "defined") return usage("--guard 'defined' is the preprocessor's operator, not a macro name");
      if (o_.item_guards && o_.guard.compare(0, 10, "SHADEBOOK_") == 0)
        return usage("--guard '" + o_.guard + "': names SHADEBOOK_... are the guards of each exported function, struct and global");
      for (pp::Target t : pp::all_targets)
        if (syntax::reserved_in(o_.guard, pp::target_version(t), pp::target_is_es(t)))
          return usage("--guard '" + o_.guard + "' is a keyword or reserved word of " + version_name(t) +
                       " (a macro of that name would replace it in the code)");
      if (o_.guard.size() > kMaxIdentifier) return usage("--guard is longer than glslang's " + std::to_string(kMaxIdentifier) + " characters");
    }
    for (const auto& [name, value] : o_.defines) {
      if (!syntax::is_identifier(name)) return usage("-D " + name + ": not a macro name");
      if (value.find_first_of("\n\r") != std::string::npos)
        return usage("-D " + name + ": the value holds a line break, which would end the #define and put the rest in the code");
      defines_.push_back({name, value});
    }
    return true;
  }

  // -- roots
  std::vector<std::string> suggestions(const std::string& wanted) const {
    std::vector<std::pair<std::size_t, std::string>> all;
    std::set<std::string> seen;
    auto consider = [&](const std::string& n) {
      if (!seen.insert(n).second) return;
      all.push_back({edit_distance(wanted, n), n});
    };
    for (const auto& fn : lib_.functions())
      if (fn.is_public) consider(fn.name);
    for (const auto& f : lib_.files())
      for (const auto& d : f->unit().decls)
        if (d.kind == DeclKind::structure && !d.name.empty()) consider(d.name);
    std::sort(all.begin(), all.end());
    std::vector<std::string> out;
    for (std::size_t i = 0; i < all.size() && i < 3; ++i) out.push_back(all[i].second);
    return out;
  }

  void add_root(DeclRef r) {
    if (std::find(roots_.begin(), roots_.end(), r) == roots_.end()) roots_.push_back(r);
  }

  void add_file_root(const LibraryFile& f, std::set<const LibraryFile*>& seen) {
    if (!seen.insert(&f).second) return;
    bool any = false;
    for (std::size_t d = 0; d < f.unit().decls.size(); ++d) {
      const auto& decl = f.unit().decls[d];
      if (!exportable(decl)) continue;
      if (decl.kind == DeclKind::function && !public_name(decl.name)) continue;  // helpers come as needed
      add_root({&f, d});
      any = true;
    }
    if (any) return;
    // A bundle: the files it includes.
    for (const auto& decl : f.unit().decls) {
      if (decl.kind != DeclKind::directive || decl.keyword != "include") continue;
      syntax::DirectiveText dt = syntax::directive_text(f.unit().text, f.unit().tokens[decl.first_token]);
      std::size_t a = dt.rest.find_first_of("\"<"), b = dt.rest.find_last_of("\">");
      if (a == std::string::npos || b == std::string::npos || b <= a) continue;
      const std::string name = dt.rest.substr(a + 1, b - a - 1);
      const LibraryFile* inc = lib_.file(name);
      if (inc == nullptr) {
        const std::string beside = f.name.substr(0, f.name.find_last_of('/') + 1) + name;
        inc = lib_.file(beside);
      }
      if (inc) add_file_root(*inc, seen);
    }
  }

  bool resolve_roots() {
    bool ok = true;
    for (const std::string& r : o_.roots) {
      out_.selection.roots.push_back(r);
      if (r.find_first_not_of(" \t\n") == std::string::npos) {  // '' would be "closest: sb_lerp"
        ok = fail("an empty root: give a function, glob, signature, struct, macro or library file");
        continue;
      }
      if (r.find('(') != std::string::npos) {
        const std::string want = no_spaces(r);
        const std::string name = want.substr(0, want.find('('));
        std::vector<const LibraryFunction*> named = oracle_.functions_named(name);
        if (named.empty()) {
          ok = unknown(name);
          continue;
        }
        const LibraryFunction* hit = nullptr;
        for (const auto* fn : named)
          if (fn->signature == want) hit = fn;
        if (hit == nullptr) {
          std::vector<std::string> notes;
          for (const auto* fn : named) notes.push_back("there is: " + fn->signature + "   (" + fn->file->name + ":" + std::to_string(fn->declaration().line) + ")");
          ok = fail("no overload '" + want + "' in the library", notes);
          continue;
        }
        optional_.erase({hit->file, hit->decl});
        add_root({hit->file, hit->decl});
      } else if (r.size() > 5 && (r.substr(r.size() - 5) == ".glsl" || r.find('/') != std::string::npos)) {
        const LibraryFile* f = lib_.file(r);
        if (f == nullptr) {
          std::error_code ec;
          const std::string canon = fs::canonical(r, ec).string();
          if (!ec) f = lib_.file(canon);
        }
        if (f == nullptr) {
          ok = fail("'" + r + "' is not a file of the library", {"library: " + lib_.root()});
          continue;
        }
        std::set<const LibraryFile*> seen;
        const std::size_t before = roots_.size();
        add_file_root(*f, seen);
        if (roots_.size() == before) ok = fail("'" + r + "' declares nothing to export");
      } else if (r.find_first_of("*?[") != std::string::npos) {
        // A glob selects what the names it matches select one by one (below): every function of
        // that name, helpers too (sb_fixedFunction_lighting exports by name, so 'sb_fixedFunction_l*'
        // has it), and the structs and macros of that name.
        std::size_t before = roots_.size();
        for (const auto& fn : lib_.functions())
          if (fnmatch(r.c_str(), fn.name.c_str(), 0) == 0) {
            // A helper the glob matches is taken where it is compiled (an #if the user's -D
            // decides may leave it out: sb_fixedFunction_lightingBlock); a name asks for it.
            // HLSL: the public functions, as before; the helpers that export by name are the
            // fixed-function pipeline's, GLSL's alone (a uniform block, VULKAN and GL_ES tests).
            if (!fn.is_public && o_.language == "hlsl") continue;
            if (!fn.is_public && std::find(roots_.begin(), roots_.end(), DeclRef{fn.file, fn.decl}) == roots_.end())
              optional_.insert({fn.file, fn.decl});
            add_root({fn.file, fn.decl});
          }
        for (const auto& f : lib_.files())
          for (std::size_t d = 0; d < f->unit().decls.size(); ++d) {
            const auto& decl = f->unit().decls[d];
            if (decl.guard || (decl.kind != DeclKind::structure && decl.kind != DeclKind::macro)) continue;
            for (const auto& n : decl.names)
              if (fnmatch(r.c_str(), n.c_str(), 0) == 0) {
                add_root({f.get(), d});
                break;
              }
          }
        if (roots_.size() == before) ok = fail("'" + r + "' matches no function, struct or macro of the library");
      } else {
        std::size_t before = roots_.size();
        for (const LibraryFunction* fn : oracle_.functions_named(r)) {
          optional_.erase({fn->file, fn->decl});  // named: wanted, wherever a glob had it
          add_root({fn->file, fn->decl});
        }
        if (roots_.size() == before)
          for (const auto& f : lib_.files())
            for (std::size_t d = 0; f->text.find(r) != std::string::npos && d < f->unit().decls.size(); ++d) {
              const auto& decl = f->unit().decls[d];
              if (named_kind(decl) && decl.kind != DeclKind::variable &&
                  std::find(decl.names.begin(), decl.names.end(), r) != decl.names.end())
                add_root({f.get(), d});
            }
        if (roots_.size() == before) ok = unknown(r);
      }
    }
    return ok;
  }

  bool unknown(const std::string& name) {
    std::vector<std::string> s = suggestions(name);
    std::string closest;
    for (const auto& n : s) closest += (closest.empty() ? "" : ", ") + n;
    return fail("no function, struct or macro '" + name + "' in the library" + (closest.empty() ? "" : "; closest: " + closest));
  }

  // The targets a root claims (a function's own line, else its file's), and the header line saying so.
  std::vector<pp::Target> claims(DeclRef r, const syntax::HeaderEntry** line) const {
    const syntax::HeaderEntry* e = r.file->header().targets(r.get().kind == DeclKind::function ? r.get().name : "");
    if (line) *line = e;
    if (e == nullptr) return {std::begin(pp::all_targets), std::end(pp::all_targets)};
    std::string_view v = e->value;
    const std::string& n = r.get().name;
    if (!n.empty() && v.substr(0, n.size() + 1) == n + ":") v.remove_prefix(n.size() + 1);
    return parse_targets(v);
  }

  bool pick_targets() {
    if (o_.target) {
      bool ok = true;
      for (const DeclRef& r : roots_) {
        const syntax::HeaderEntry* line = nullptr;
        auto ts = claims(r, &line);
        if (std::find(ts.begin(), ts.end(), *o_.target) != ts.end()) continue;
        std::string quoted = line ? std::string(r.file->text.substr(line->begin, line->end - line->begin)) : "";
        while (!quoted.empty() && (quoted.back() == '\n' || quoted.back() == '\r')) quoted.pop_back();
        ok = fail(r.get().name + " is not available for " + std::string(pp::target_name(*o_.target)) + ": its header claims " +
                      target_list(ts),
                  {"'" + quoted + "'"}, r.file->name, line ? line->line : 0);
      }
      if (!ok) return false;
      targets_ = {*o_.target};
      return true;
    }
    targets_.assign(std::begin(pp::all_targets), std::end(pp::all_targets));
    for (const DeclRef& r : roots_) {
      auto ts = claims(r, nullptr);
      std::vector<pp::Target> both;
      for (pp::Target t : targets_)
        if (std::find(ts.begin(), ts.end(), t) != ts.end()) both.push_back(t);
      targets_ = both;
    }
    if (targets_.empty()) return fail("the roots have no target in common (see each file's targets: line); give --target");
    return true;
  }

  // -- glslang's call graph
  void add_graph(const UnitGraph& g) {
    std::map<std::string, DeclRef> by_mangled;
    for (const auto& fn : g.functions)
      if (fn.decl.file) by_mangled[fn.mangled] = fn.decl;
    for (const auto& fn : g.functions) {
      if (!fn.decl.file) continue;
      present_.insert(fn.decl);
      auto& e = edges_[fn.decl];
      for (const auto& c : fn.calls)
        if (auto it = by_mangled.find(c); it != by_mangled.end()) e.insert(it->second);
    }
  }

  bool library_graphs() {
    std::vector<const LibraryFile*> files;
    for (const DeclRef& r : roots_)
      if (std::find(files.begin(), files.end(), r.file) == files.end()) files.push_back(r.file);
    std::vector<pp::Target> compiled_for;
    std::set<const UnitGraph*> added;  // targets with the same graph share it: its edges once
    for (pp::Target t : targets_) {
      std::set<DeclRef> here;
      for (const LibraryFile* f : files) {
        const UnitGraph& g = oracle_.file_graph(*f, t, defines_);
        if (!g.compiled) {
          for (const auto& d : g.diagnostics) out_.diagnostics.push_back(d);
          return fail(f->name + " does not compile for " + std::string(pp::target_name(t)) + " (shadebook validate says why)");
        }
        if (added.insert(&g).second) add_graph(g);
        for (const auto& fn : g.functions)
          if (fn.decl.file) here.insert(fn.decl);
      }
      // A root function the preprocessor leaves out for this target (an #if around it).
      bool all = true;
      for (const DeclRef& r : roots_)
        if (r.get().kind == DeclKind::function && !here.count(r) && !optional_.count(r)) all = false;
      if (all) compiled_for.push_back(t);
    }
    roots_.erase(std::remove_if(roots_.begin(), roots_.end(), [&](const DeclRef& r) { return optional_.count(r) && !present_.count(r); }),
                 roots_.end());
    for (const DeclRef& r : roots_) {
      if (r.get().kind != DeclKind::function || present_.count(r)) continue;
      std::string cond;
      for (std::uint32_t c : r.get().conditions) {
        const auto& cd = r.file->unit().decls[c];
        cond = std::string(r.file->text.substr(cd.begin, cd.end - cd.begin));
      }
      while (!cond.empty() && (cond.back() == '\n' || cond.back() == '\r')) cond.pop_back();
      return fail(r.get().name + " is compiled out for " + target_list(targets_) +
                      (cond.empty() ? "" : " by '" + cond + "'") + " (-D gives the macros it needs)",
                  {}, r.file->name, r.get().line);
    }
    if (compiled_for.empty()) return fail("the roots are never compiled together for " + target_list(targets_));
    targets_ = compiled_for;
    // The order: the unit that includes every root's file, in the order of the roots.
    if (files.size() == 1) {
      order_unit_ = oracle_.flat(*files.front(), defines_);
    } else {
      std::string text;
      for (const LibraryFile* f : files) text += "#include \"" + f->name + "\"\n";
      order_unit_ = oracle_.flatten_text(text);
    }
    for (const auto& d : order_unit_.dependencies)
      if (lib_.file(d)) deps_.push_back(d);  // not the generated text that includes them
    if (!order_unit_.ok) {
      for (const auto& d : order_unit_.diagnostics) out_.diagnostics.push_back(d);
      return fail("the library does not preprocess");
    }
    return true;
  }

  // -- --from: the user's shader
  // Every `#include <NAME>` of the shader is one of the engine's chunks.
  bool engine_includes(const Engine& engine) {
    std::string text;
    if (io::read_file(o_.from, text, io::limits::compiled_shader).empty()) {
      const syntax::Lines ls = syntax::lines(text);
      for (const auto& ll : ls.logical) {
        if (!ll.directive || ll.keyword != "include") continue;
        std::size_t a = ll.rest.find_first_not_of(" \t");
        if (a == std::string::npos || ll.rest[a] != '<') continue;
        const std::size_t b = ll.rest.find('>', a);
        const std::string name = ll.rest.substr(a + 1, b == std::string::npos ? std::string::npos : b - a - 1);
        if (!engine.chunk(name))
          return fail(engine.chunk_error(name), {}, o_.from, ll.first + 1);
      }
    }
    return true;
  }
  bool from_shader() {
    out_.selection.roots.push_back("--from " + (o_.from_shown.empty() ? o_.from : o_.from_shown));
    const Engine* engine = out_.selection.engine.get();
    std::string ext = o_.stage;
    if (ext.empty()) {
      std::size_t dot = o_.from.find_last_of('.');
      ext = dot == std::string::npos ? "" : o_.from.substr(dot + 1);
    }
    compile::Stage stage = compile::Stage::frag;
    if (auto st = compile::parse_stage(ext); st && *st != compile::Stage::automatic) stage = *st;
    EngineHost host(engine);
    pp::Options po;
    if (engine) po.include_dirs.push_back(host.chunk_root());
    po.include_dirs.insert(po.include_dirs.end(), o_.include_dirs.begin(), o_.include_dirs.end());
    po.include_dirs.push_back(lib_.root());
    po.target = o_.target;
    po.default_precision = !engine;  // the engine's prefix has it, or (RawShaderMaterial) the shader must
    po.lines = pp::LineMode::none;
    po.source_table = false;
    po.defines = defines_;
    pp::Preprocessor pre(host, po);
    pp::Result r;
    if (engine) {
      // As the engine compiles it: its prefix, then the shader, whose #include <chunk> lines are
      // the engine's chunks (an angle include that is not one is an error, as in the engine).
      if (!engine_includes(*engine)) return false;
      const std::string sv = stage == compile::Stage::vert ? "vert" : "frag";
      const std::filesystem::path from(o_.from);
      r = pre.run_text(engine->prefix(sv) + "#include \"" + from.filename().string() + "\"\n", engine->prefix_name(sv),
                       from.has_parent_path() ? from.parent_path().string() : ".");
    } else {
      r = pre.run(o_.from);
    }
    // Errors fail the export; a warning (an -I folder that is not there) is said as include and
    // validate say it, and the export goes on as theirs do (Export::diagnostics holds errors).
    for (const auto& d : host.diagnostics) {
      if (d.severity == pp::Severity::error) out_.diagnostics.push_back(d);
      else std::fputs(pp::format(d).c_str(), stderr);
    }
    if (!r.ok) return fail("cannot export from '" + o_.from + "': it does not preprocess (above)");
    for (const auto& d : r.dependencies) deps_.push_back(d);
    order_unit_.ok = true;
    order_unit_.text = r.text;
    order_unit_.map = r.map;
    // Its GLSL: --target, else its own #version.
    pp::Target t = pp::Target::gl110;
    if (o_.target) {
      t = *o_.target;
    } else {
      std::string first = r.text.substr(0, r.text.find('\n'));
      int v = 110;
      bool es = false;
      if (first.compare(0, 8, "#version") == 0) {
        v = std::atoi(first.c_str() + 8);
        es = first.find(" es") != std::string::npos || v == 100;
      }
      t = es ? (v >= 300 ? pp::Target::es300 : pp::Target::es100)
             : v >= 400 ? pp::Target::gl450 : v >= 330 ? pp::Target::gl330 : v >= 120 ? pp::Target::gl120 : pp::Target::gl110;
    }
    targets_ = {t};
    if (engine) {
      // Names the engine defines that glslang knows as built-ins of this GLSL though the spec has
      // none: glslang 12 declares an `average` for GLSL ES, which three.js's <common> defines
      // (and ANGLE, which three.js runs on, accepts). Only the call graph is asked of glslang:
      // it reads the text with those names spelled apart.
      const auto& builtins = oracle_.builtins(t);
      std::map<std::string, std::string> apart;
      for (const auto& [n, where] : engine->names())
        if (std::binary_search(builtins.begin(), builtins.end(), n)) apart[n] = "sb_engine_" + n;
      if (!apart.empty()) order_unit_.text = apply_renames(order_unit_.text, apart);
    }
    UnitGraph g = oracle_.graph_of(order_unit_, t, stage, o_.from);
    for (const auto& d : g.diagnostics)
      if (d.severity == pp::Severity::error) out_.diagnostics.push_back(d);
    if (!g.compiled) return fail("cannot export from '" + o_.from + "': it does not compile for " + std::string(pp::target_name(t)) + " (above)");
    add_graph(g);
    std::map<std::string, DeclRef> by_mangled;
    for (const auto& fn : g.functions)
      if (fn.decl.file) by_mangled[fn.mangled] = fn.decl;
    auto root_call = [&](const std::string& c) {
      if (auto it = by_mangled.find(c); it != by_mangled.end()) add_root(it->second);
    };
    for (const auto& fn : g.functions)
      if (!fn.decl.file)
        for (const auto& c : fn.calls) root_call(c);
    for (const auto& c : g.global_calls) root_call(c);
    // Library names the user's own lines use (structs, macros, globals), and the names they declare.
    const syntax::Unit flat = syntax::parse(order_unit_.text);
    std::map<std::string, std::vector<DeclRef>> table = name_table();
    for (const auto& tok : flat.tokens) {
      if (tok.kind != syntax::TokenKind::identifier) continue;
      auto o = order_unit_.map.map_output_line(static_cast<int>(tok.line) + 1);
      if (!o || o->source < 0 || lib_.file(order_unit_.map.sources[static_cast<std::size_t>(o->source)].canonical)) continue;
      auto it = table.find(std::string(tok.text(order_unit_.text)));
      if (it != table.end())
        for (const auto& d : it->second) add_root(d);
    }
    for (const auto& d : flat.decls) {
      auto o = order_unit_.map.map_output_line(d.line);
      if (!o || o->source < 0) continue;
      const pp::Source& src = order_unit_.map.sources[static_cast<std::size_t>(o->source)];
      if (lib_.file(src.canonical)) continue;
      for (const auto& n : d.names) {
        user_names_.insert(n);
        user_where_.emplace(n, src.display + ":" + std::to_string(o->line));
      }
    }
    if (roots_.empty())
      return fail("'" + o_.from + "' uses nothing from the library: no call of a library function and no library struct, "
                  "macro or global in its own code, so there is nothing to export");
    return true;
  }

  // -- the closure
  void close_over_calls() {
    std::vector<DeclRef> work;
    for (const DeclRef& r : roots_) {
      if (kept_.insert(r).second) work.push_back(r);
    }
    while (!work.empty()) {
      DeclRef d = work.back();
      work.pop_back();
      auto it = edges_.find(d);
      if (it == edges_.end()) continue;
      for (const DeclRef& c : it->second)
        if (kept_.insert(c).second) work.push_back(c);
    }
  }

  // The files whose declarations may be exported: those of the unit the order comes from.
  std::vector<const LibraryFile*> universe() const {
    std::vector<const LibraryFile*> out;
    for (std::size_t s = 1; s < order_unit_.map.sources.size(); ++s)
      if (const LibraryFile* f = lib_.file(order_unit_.map.sources[s].canonical))
        if (std::find(out.begin(), out.end(), f) == out.end()) out.push_back(f);
    return out;
  }

  std::map<std::string, std::vector<DeclRef>> name_table() const {
    std::map<std::string, std::vector<DeclRef>> table;
    for (const LibraryFile* f : universe())
      for (std::size_t d = 0; d < f->unit().decls.size(); ++d) {
        const auto& decl = f->unit().decls[d];
        if (!named_kind(decl)) continue;
        for (const auto& n : decl.names) table[n].push_back({f, d});
      }
    return table;
  }

  // The identifiers a declaration's code uses (comments left out, members after '.' too).
  std::vector<std::string_view> uses(const LibraryFile& f, const syntax::Declaration& d) const {
    std::vector<std::string_view> out;
    const auto& toks = f.unit().tokens;
    for (std::uint32_t k = d.first_token; k < d.end_token && k < toks.size(); ++k) {
      const auto& t = toks[k];
      if (t.kind != syntax::TokenKind::identifier) continue;
      if (k > 0 && toks[k - 1].is(f.text, '.')) continue;
      out.push_back(t.text(f.text));
    }
    return out;
  }

  // The directives emitted around a declaration: for each enclosing group, its directives up to
  // the branch the declaration is in.
  std::vector<std::size_t> condition_lines(const LibraryFile& f, const syntax::Declaration& d) const {
    std::vector<std::size_t> out;
    for (std::uint32_t c : d.conditions) {
      const auto& branch = f.unit().decls[c];
      for (std::size_t k = branch.group_open; k <= c; ++k) {
        const auto& g = f.unit().decls[k];
        if (g.kind == DeclKind::conditional && g.group_open == branch.group_open && g.conditions.size() == branch.conditions.size())
          out.push_back(k);
      }
    }
    return out;
  }

  void close_over_names() {
    const auto table = name_table();
    std::vector<DeclRef> work(kept_.begin(), kept_.end());
    auto use = [&](std::string_view n) {
      auto it = table.find(std::string(n));
      if (it == table.end()) return;
      for (const DeclRef& d : it->second)
        if (kept_.insert(d).second) work.push_back(d);
    };
    while (!work.empty()) {
      DeclRef d = work.back();
      work.pop_back();
      for (auto n : uses(*d.file, d.get())) use(n);
      for (std::size_t c : condition_lines(*d.file, d.get()))
        for (auto n : uses(*d.file, d.file->unit().decls[c])) use(n);
    }
    // Prototypes of kept functions and #extension lines of the files they come from.
    std::set<const LibraryFile*> files;
    for (const DeclRef& d : kept_) files.insert(d.file);
    for (const LibraryFile* f : universe()) {
      for (std::size_t k = 0; k < f->unit().decls.size(); ++k) {
        const auto& decl = f->unit().decls[k];
        if (decl.kind == DeclKind::directive && decl.keyword == "extension" && files.count(f)) kept_.insert({f, k});
        if (decl.kind != DeclKind::prototype) continue;
        for (const DeclRef& d : std::vector<DeclRef>(kept_.begin(), kept_.end()))
          if (d.get().kind == DeclKind::function && d.get().signature() == decl.signature()) kept_.insert({f, k});
      }
    }
  }

  // -- order: as in the flattened unit
  void order() {
    std::map<std::pair<std::string, int>, std::size_t> position;
    for (std::size_t i = 0; i < order_unit_.map.lines.size(); ++i) {
      const pp::Origin& o = order_unit_.map.lines[i];
      if (o.source < 1) continue;
      position.emplace(std::make_pair(order_unit_.map.sources[static_cast<std::size_t>(o.source)].canonical, o.line), i);
    }
    std::vector<std::pair<std::size_t, DeclRef>> at;
    for (const DeclRef& d : kept_) {
      auto it = position.find({d.file->canonical, d.get().line});
      at.push_back({it == position.end() ? static_cast<std::size_t>(-1) : it->second, d});
    }
    std::sort(at.begin(), at.end(), [](const auto& a, const auto& b) {
      return a.first != b.first ? a.first < b.first : a.second < b.second;
    });
    for (const auto& [p, d] : at) ordered_.push_back(d);
    for (const DeclRef& d : ordered_)
      if (d.get().kind == DeclKind::function)
        if (const LibraryFunction* fn = lib_.function(d.file, d.decl)) {
          out_.selection.functions.push_back(fn);
          if (std::find(roots_.begin(), roots_.end(), d) != roots_.end()) out_.selection.root_functions.push_back(fn);
        }
    out_.selection.targets = targets_;
    out_.selection.library = &lib_;
  }

  // -- pieces
  static std::string line_of(const LibraryFile& f, std::size_t begin, std::size_t end) {
    std::string s(f.text.substr(begin, end - begin));
    if (!s.empty() && s.back() != '\n') s += '\n';
    return s;
  }

  static bool blank_above(const LibraryFile& f, std::size_t at) {
    if (at == 0) return false;
    std::size_t e = at - 1;  // the newline ending the line above
    std::size_t b = e;
    while (b > 0 && f.text[b - 1] != '\n') --b;
    for (std::size_t k = b; k < e; ++k)
      if (f.text[k] != ' ' && f.text[k] != '\t' && f.text[k] != '\r') return false;
    return true;
  }

  // Whether a use: line of the header declares something exported from this file: a function
  // (its signature, where the line gives one that parses) or a struct.
  bool use_line_exported(const std::string& value, const std::set<std::string>& sigs, const std::set<std::string>& names) const {
    const std::vector<syntax::Token> toks = syntax::tokenize(value);
    auto ident = [&](std::size_t k) { return k < toks.size() && toks[k].kind == syntax::TokenKind::identifier; };
    auto word = [&](std::size_t k) { return std::string(toks[k].text(value)); };
    for (std::size_t k = 0; k < toks.size(); ++k) {
      if (ident(k) && word(k) == "struct" && ident(k + 1) && names.count(word(k + 1))) return true;
      if (!ident(k) || k + 1 >= toks.size() || !toks[k + 1].is(value, '(') || !names.count(word(k))) continue;
      // A declaration "TYPE NAME(...)": its signature, when it reads as a prototype.
      int depth = 0;
      std::size_t close = k + 1;
      for (; close < toks.size(); ++close) {
        if (toks[close].is(value, '(')) ++depth;
        else if (toks[close].is(value, ')') && --depth == 0) break;
      }
      if (k == 0 || !ident(k - 1) || close >= toks.size()) return true;
      const std::size_t from = toks[k - 1].offset, to = toks[close].offset + 1;
      const syntax::Unit u = syntax::parse(value.substr(from, to - from) + ";");
      if (u.decls.size() == 1 && u.decls[0].kind == DeclKind::prototype) {
        if (sigs.count(u.decls[0].signature())) return true;
        continue;  // another overload's line
      }
      return true;
    }
    return false;
  }

  std::string header_piece(const LibraryFile& f, const std::vector<DeclRef>& mine) const {
    std::set<std::string> names, sigs, functions;
    for (const DeclRef& d : mine) {
      for (const auto& n : d.get().names) names.insert(n);
      if (d.get().kind == DeclKind::function) {
        sigs.insert(d.get().signature());
        functions.insert(d.get().name);
      }
    }
    const syntax::Header& h = f.header();
    if (h.begin == h.end) return "";
    std::string out;
    if (h.title_line > 0) {
      std::size_t e = f.text.find('\n', h.begin);
      out += line_of(f, h.begin, e == std::string::npos ? f.text.size() : e + 1);
      std::size_t close = out.rfind("*/");
      if (close != std::string::npos) out = out.substr(0, close) + "\n";
    } else {
      out += "/* " + f.name + "\n";
    }
    auto value_names = [&](const std::string& v) {
      std::size_t colon = v.find(':');
      return colon == std::string::npos ? std::string() : v.substr(0, colon);
    };
    for (const auto& e : h.entries) {
      bool take = false;
      if (e.key == "use") take = use_line_exported(e.value, sigs, names);
      else if (e.key == "requires" || e.key == "ref") take = true;
      else if (e.key == "targets") {
        std::string n = value_names(e.value);
        take = !syntax::is_identifier(n) || functions.count(n);
      } else if (e.key == "domain" || e.key == "edges" || e.key == "offdomain") take = functions.count(value_names(e.value)) > 0;
      else if (e.key == "options") {
        for (auto id : syntax::tokenize(e.value))
          if (id.kind == syntax::TokenKind::identifier && names.count(std::string(id.text(e.value)))) take = true;
      }
      if (!take) continue;
      std::string lines = line_of(f, e.begin, e.end);
      // The header's first line may be this entry ("/* targets: ..."), and its last may close it.
      std::size_t lead = lines.find_first_not_of(" \t");
      if (lead != std::string::npos && lines.compare(lead, 2, "/*") == 0) lines.replace(lead, 2, " *");
      std::size_t close = lines.rfind("*/");
      if (close != std::string::npos && lines.find_first_not_of(" \t\r\n", close + 2) == std::string::npos) {
        lines.erase(close);
        while (!lines.empty() && (lines.back() == ' ' || lines.back() == '\t')) lines.pop_back();
        lines += "\n";
      }
      out += lines;
    }
    for (const auto& fn : functions)
      for (const auto& c : lib_.corrections(fn)) {
        const std::string line = " * corrects:  " + c + "\n";
        if (out.find(line) == std::string::npos) out += line;
      }
    out += " */\n";
    return out;
  }

  void make_pieces() {
    std::vector<Piece>& pieces = out_.selection.pieces;
    struct Open {
      const LibraryFile* file;
      std::uint32_t group;
      std::uint32_t branch;
    };
    std::vector<Open> open;
    auto emit_directive = [&](const LibraryFile& f, std::size_t k) {
      const auto& d = f.unit().decls[k];
      Piece p;
      p.kind = Piece::Kind::conditional;
      p.file = &f;
      p.decl = k;
      p.text = line_of(f, d.begin, d.end);
      pieces.push_back(std::move(p));
    };
    auto close_to = [&](std::size_t level) {
      while (open.size() > level) {
        const Open& o = open.back();
        const auto& g = o.file->unit().decls[o.group];
        if (g.group_close != 0) emit_directive(*o.file, g.group_close);
        else {
          Piece p;
          p.kind = Piece::Kind::conditional;
          p.file = o.file;
          p.text = "#endif\n";
          pieces.push_back(std::move(p));
        }
        open.pop_back();
      }
    };
    // The directives of a group from (after) `from` up to `to`.
    auto branches = [&](const LibraryFile& f, std::uint32_t group, std::size_t from, std::size_t to) {
      const auto& g = f.unit().decls[group];
      for (std::size_t k = from; k <= to; ++k) {
        const auto& d = f.unit().decls[k];
        if (d.kind == DeclKind::conditional && d.group_open == group && d.conditions.size() == g.conditions.size() &&
            d.keyword != "endif")
          emit_directive(f, k);
      }
    };
    std::size_t i = 0;
    const LibraryFile* current = nullptr;
    std::set<const LibraryFile*> headed;
    while (i < ordered_.size()) {
      const DeclRef d = ordered_[i];
      if (d.file != current) {
        close_to(0);
        current = d.file;
        if (!headed.count(current)) {
          headed.insert(current);
          std::vector<DeclRef> mine;
          for (const DeclRef& k : ordered_)
            if (k.file == current) mine.push_back(k);
          std::string h = header_piece(*current, mine);
          if (!h.empty()) {
            Piece p;
            p.kind = Piece::Kind::header;
            p.file = current;
            p.text = std::move(h);
            p.blank_before = !pieces.empty();
            pieces.push_back(std::move(p));
          }
        }
      }
      const auto& decl = d.get();
      // Conditionals: keep the common prefix, close the rest, open what this one needs.
      std::size_t level = 0;
      while (level < open.size() && level < decl.conditions.size()) {
        const auto& b = d.file->unit().decls[decl.conditions[level]];
        if (open[level].file != d.file || open[level].group != b.group_open) break;
        if (open[level].branch != decl.conditions[level]) {
          close_to(level + 1);
          branches(*d.file, b.group_open, open[level].branch + 1, decl.conditions[level]);
          open[level].branch = decl.conditions[level];
        }
        ++level;
      }
      close_to(level);
      for (; level < decl.conditions.size(); ++level) {
        const std::uint32_t c = decl.conditions[level];
        const auto& b = d.file->unit().decls[c];
        branches(*d.file, b.group_open, b.group_open, c);
        open.push_back({d.file, b.group_open, c});
      }
      Piece p;
      p.kind = Piece::Kind::declaration;
      p.file = d.file;
      p.decl = d.decl;
      p.text = line_of(*d.file, decl.doc_begin, decl.end);
      p.blank_before = blank_above(*d.file, decl.doc_begin) && !pieces.empty() && pieces.back().kind != Piece::Kind::header;
      pieces.push_back(std::move(p));
      ++i;
    }
    close_to(0);
  }

  // -- renaming and its collisions
  std::string renamed(const std::string& n) const { return renamed_with(*o_.prefix, n); }

  // A name the export defines that its engine defines too (three.js's PI, transformDirection, ...).
  bool engine_names() {
    const Engine* engine = out_.selection.engine.get();
    if (!engine) return true;
    bool ok = true;
    std::set<std::string> seen;
    for (const DeclRef& d : ordered_) {
      const auto& decl = d.get();
      std::vector<std::string> names = decl.names;
      if (!decl.name.empty()) names.push_back(decl.name);
      for (const auto& n : names) {
        auto r = out_.selection.renames.find(n);
        const std::string now = r == out_.selection.renames.end() ? n : r->second;
        auto it = engine->names().find(now);
        if (it == engine->names().end() || !seen.insert(now).second) continue;
        ok = fail((now == n ? n : "renaming " + n + " to " + now) + " collides with " + engine->label() + "'s own " + now + " (" +
                      it->second + ")",
                  {n + " is at " + d.file->name + ":" + std::to_string(decl.line),
                   "choose a --prefix that " + engine->label() + " does not use: --prefix my_ gives " + renamed_with("my_", n)});
      }
    }
    return ok;
  }

  // `n` under the prefix `p`: sb_ becomes p, SB_ p's upper case.
  static std::string renamed_with(const std::string& p, const std::string& n) {
    if (n.compare(0, 3, "sb_") == 0) return p + n.substr(3);
    if (n.compare(0, 3, "SB_") == 0) {
      std::string up = p;
      for (auto& c : up) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
      return up + n.substr(3);
    }
    return n;
  }

  bool rename() {
    const bool ok = rename_names();
    const bool eng = engine_names();
    return guard_and_lengths() && eng && ok;
  }

  // --guard must not be a name the exported code uses (a parameter, a function, a library macro):
  // `#define GUARD` would replace it there. And no name may be longer than glslang takes.
  // Calls f(file, declaration, token, identifier) for every identifier token of the kept code, in
  // order, until f returns false.
  template <class F>
  void each_identifier(F f) const {
    for (const DeclRef& d : ordered_) {
      const LibraryFile& file = *d.file;
      const auto& decl = d.get();
      for (std::uint32_t k = decl.first_token; k < decl.end_token && k < file.unit().tokens.size(); ++k) {
        const auto& t = file.unit().tokens[k];
        if (t.kind == syntax::TokenKind::identifier && !f(file, decl, t, std::string(t.text(file.text)))) return;
      }
    }
  }

  bool guard_and_lengths() {
    bool ok = true;
    const auto& renames = out_.selection.renames;
    if (!o_.guard.empty())
      each_identifier([&](const LibraryFile& f, const syntax::Declaration&, const syntax::Token& t, std::string id) {
        if (auto r = renames.find(id); r != renames.end()) id = r->second;
        if (id != o_.guard) return true;
        out_.usage_error = true;
        ok = fail("--guard '" + o_.guard + "' is a name the exported code uses (" + f.name + ":" + std::to_string(t.line + 1) +
                      "): its #define would replace it there; choose another",
                  {}, f.name, static_cast<int>(t.line) + 1);
        return false;
      });
    if (!ok) return false;
    for (const auto& [old_name, now] : renames)
      if (now.size() > kMaxIdentifier) {
        out_.usage_error = true;
        ok = fail("renaming " + old_name + " gives a name of " + std::to_string(now.size()) + " characters; glslang takes at most " +
                  std::to_string(kMaxIdentifier) + " (a shorter --prefix)");
        break;
      }
    return ok;
  }

  bool rename_names() {
    if (!o_.prefix || *o_.prefix == "sb_") return true;
    auto& renames = out_.selection.renames;
    std::map<std::string, std::string> by_new;  // new -> old
    std::map<std::string, std::string> where;   // old -> "file:line"
    bool ok = true;
    for (const DeclRef& d : ordered_) {
      const auto& decl = d.get();
      std::vector<std::string> names = decl.names;
      if (decl.kind == DeclKind::block && !decl.name.empty()) names.push_back(decl.name);
      for (const auto& n : names) {
        const std::string r = renamed(n);
        if (r == n) continue;
        renames[n] = r;
        where.emplace(n, d.file->name + ":" + std::to_string(decl.line));
        auto [it, fresh] = by_new.emplace(r, n);
        if (!fresh && it->second != n)
          ok = fail("renaming " + n + " to " + r + " collides with " + it->second + ", renamed to " + r + " too",
                    {n + " is at " + where[n], it->second + " is at " + where[it->second]});
      }
    }
    // Keywords, reserved words and built-in functions of the target's GLSL (another language's
    // back end checks its own: HLSL's keywords and intrinsics).
    for (const auto& [old_name, now] : renames) {
      if (o_.language != "glsl") break;
      for (pp::Target t : targets_) {
        if (syntax::reserved_in(now, pp::target_version(t), pp::target_is_es(t)) || now == "VULKAN") {
          ok = fail("renaming " + old_name + " to " + now + " collides with '" + now + "', a keyword or reserved word of " +
                        version_name(t) + " (" + std::string(pp::target_name(t)) + ")",
                    {old_name + " is at " + where[old_name]});
          break;
        }
        const auto& b = oracle_.builtins(t);
        if (std::binary_search(b.begin(), b.end(), now)) {
          ok = fail("renaming " + old_name + " to " + now + " collides with the built-in function " + now + " of " +
                        version_name(t) + " (" + std::string(pp::target_name(t)) + ")",
                    {old_name + " is at " + where[old_name]});
          break;
        }
      }
    }
    // A name the exported code uses that stays as it is (a parameter, a local, a field).
    each_identifier([&](const LibraryFile& f, const syntax::Declaration& decl, const syntax::Token& t, const std::string& id) {
      if (renames.count(id)) return true;
      auto it = by_new.find(id);
      if (it == by_new.end()) return true;
      ok = fail("renaming " + it->second + " to " + id + " collides with '" + id + "' in " +
                    (decl.name.empty() ? "the declaration" : decl.name) + " (" + f.name + ":" + std::to_string(t.line + 1) + ")",
                {it->second + " is at " + where[it->second]}, f.name, static_cast<int>(t.line) + 1);
      by_new.erase(it);  // once per name
      return true;
    });
    // A name the --from shader declares (its engine's are engine_names()'s).
    const Engine* engine = out_.selection.engine.get();
    for (const auto& [old_name, now] : renames)
      if (user_names_.count(now) && !(engine && engine->names().count(now)))
        ok = fail("renaming " + old_name + " to " + now + " collides with '" + now + "' declared at " + user_where_[now],
                  {old_name + " is at " + where[old_name]});
    return ok;
  }
};

}  // namespace

std::string Selection::closure_text() const {
  std::string out;
  for (const auto& p : pieces) {
    const bool ends_blank = out.size() >= 2 && out.compare(out.size() - 2, 2, "\n\n") == 0;
    if (p.blank_before && !out.empty() && !ends_blank) out += "\n";
    out += p.text;
  }
  return out;
}

bool apply_engine(const Library& lib, const Options& o, Options& eff, Export& e) {
  auto usage = [&](std::string msg) {
    e.usage_error = true;
    e.diagnostics.push_back({pp::Severity::error, "", 0, 0, std::move(msg), {}, {}});
    return false;
  };
  eff = o;
  if (o.engine.empty()) {
    if (!o.material.empty()) return usage("--material is for --engine");
    if (!o.engine_package.empty()) return usage("--three is for --engine three");
    return true;
  }
  if (o.language != "glsl") return usage("--engine " + o.engine + " takes GLSL (the engine compiles GLSL itself), not --lang " + o.language);
  if (o.target)
    return usage("--target is the engine's to decide with --engine " + o.engine + " (three.js compiles a ShaderMaterial as GLSL ES 3.00; "
                 "choose the material with --material)");
  EngineOptions eo;
  eo.name = o.engine;
  eo.material = o.material;
  eo.package = o.engine_package.empty() && !o.from.empty() && o.engine == "three" ? find_three_package(o.from) : o.engine_package;
  eo.data_dir = engine_data_dir(lib.root());
  std::string err;
  std::unique_ptr<Engine> engine = open_engine(eo, &err);
  if (!engine) return usage(err);
  eff.target = engine->target();
  eff.version_line = false;
  e.selection.engine = std::move(engine);
  return true;
}

Export select_only(const Library& lib, const Options& o, Oracle& oracle) {
  Export e;
  Options eff;
  if (!apply_engine(lib, o, eff, e)) return e;
  Selector s(lib, eff, e, oracle);
  e.ok = s.run();
  return e;
}

Export select(const Library& lib, const Options& o) {
  Oracle oracle(lib);
  Export e = select_only(lib, o, oracle);
  if (e.ok) read_proofs(lib, o, e.selection, oracle);
  return e;
}

}  // namespace shadebook::exporter
