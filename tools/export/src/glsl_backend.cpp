// The GLSL back end: the pieces as the library has them, renamed token by token (comments too),
// under the banner, with the target's #version and precision written by the preprocessor as
// `shadebook include --target` writes them.
#include <algorithm>
#include <cstdio>
#include <mutex>

#include "internal.hpp"
#include "shadebook/export/engine.hpp"

namespace shadebook::exporter {
namespace {

std::string wrap(const std::string& first, const std::string& rest, const std::string& text, std::size_t width = 100) {
  // "//   key:       text..." continued on "//              more" lines at word boundaries.
  std::vector<std::string> out;
  std::string line = first;
  std::size_t i = 0;
  bool fresh = true;
  while (i < text.size()) {
    std::size_t j = text.find(' ', i);
    if (j == std::string::npos) j = text.size();
    std::string word = text.substr(i, j - i);
    if (!fresh && line.size() + 1 + word.size() > width) {
      out.push_back(line);
      line = rest;
      fresh = true;
    }
    line += (fresh ? "" : " ") + word;
    fresh = false;
    i = j + 1;
  }
  out.push_back(line);
  std::string s;
  for (const auto& l : out) s += l + "\n";
  return s;
}

std::string version_name(pp::Target t) {
  const int v = pp::target_version(t);
  return std::string(pp::target_is_es(t) ? "GLSL ES " : "GLSL ") + std::to_string(v / 100) + "." + (v % 100 < 10 ? "0" : "") +
         std::to_string(v % 100) + (t == pp::Target::vk450 ? " for Vulkan" : "");
}

}  // namespace

// Renames every identifier of `text` that `renames` has, in code and in comments.
std::string apply_renames(const std::string& text, const std::map<std::string, std::string>& renames) {
  if (renames.empty()) return text;
  std::string out;
  out.reserve(text.size() + text.size() / 16);
  std::size_t at = 0;
  auto word = [&](std::size_t b, std::size_t e) {
    auto it = renames.find(std::string(text, b, e - b));
    out.append(text, at, b - at);
    out += it == renames.end() ? text.substr(b, e - b) : it->second;
    at = e;
  };
  for (const auto& t : syntax::tokenize(text)) {
    if (t.kind == syntax::TokenKind::identifier) {
      word(t.offset, t.offset + t.size);
    } else if (t.kind == syntax::TokenKind::comment) {
      // The words of a comment that name an exported thing.
      const std::size_t end = t.offset + t.size;
      for (std::size_t k = t.offset; k < end;) {
        if (syntax::ident_start(text[k]) && (k == 0 || !syntax::ident_char(text[k - 1]))) {
          std::size_t e = k;
          while (e < end && syntax::ident_char(text[e])) ++e;
          word(k, e);
          k = e;
        } else {
          ++k;
        }
      }
    }
  }
  out.append(text, at, std::string::npos);
  return out;
}

std::string guard_name(const std::string& exported_name, const std::vector<std::string>* param_types) {
  std::string g = "SHADEBOOK_" + exported_name;
  if (param_types) {
    for (const auto& t : *param_types) {
      g += '_';
      for (char c : t) g += syntax::ident_char(c) ? c : '_';
    }
    if (param_types->empty()) g += "_void";
  }
  return g;
}

// The guard that opens around one piece (Options::item_guards): "#ifndef G\n#define G\n" for a
// function, struct, global or block, "#ifndef NAME\n" for a macro that no `#ifndef` of its own
// name encloses already (an option default), "" for anything else (prototypes stay as they are: a
// second one is legal, and its guard would hide the definition after it). Names as exported.
std::string item_guard(const Selection& s, const Piece& p) {
  if (p.kind != Piece::Kind::declaration || !p.file) return "";
  auto renamed = [&](const std::string& n) {
    auto it = s.renames.find(n);
    return it == s.renames.end() ? n : it->second;
  };
  const syntax::Declaration& d = p.file->unit().decls[p.decl];
  switch (d.kind) {
    case syntax::DeclKind::function: {
      std::vector<std::string> types;
      for (const auto& prm : d.params) types.push_back(renamed(prm.type) + (prm.array.empty() ? "" : "_array"));
      const std::string g = guard_name(renamed(d.name), &types);
      return "#ifndef " + g + "\n#define " + g + "\n";
    }
    case syntax::DeclKind::structure:
    case syntax::DeclKind::variable:
    case syntax::DeclKind::block: {
      const std::string& n = d.name.empty() ? (d.names.empty() ? std::string() : d.names.front()) : d.name;
      if (n.empty()) return "";
      const std::string g = guard_name(renamed(n), nullptr);
      return "#ifndef " + g + "\n#define " + g + "\n";
    }
    case syntax::DeclKind::macro: {
      // The text is renamed after: `#ifndef SB_PI` becomes `#ifndef MY_PI` with it.
      if (d.keyword != "define" || d.name.empty()) return "";
      for (std::uint32_t c : d.conditions) {
        const syntax::Declaration& cd = p.file->unit().decls[c];
        const syntax::Lines ls = syntax::lines(std::string_view(p.file->text).substr(cd.begin, cd.end - cd.begin));
        for (const auto& ll : ls.logical) {
          std::string rest = ll.rest;
          while (!rest.empty() && (rest.back() == ' ' || rest.back() == '\t' || rest.back() == '\r')) rest.pop_back();
          while (!rest.empty() && (rest.front() == ' ' || rest.front() == '\t')) rest.erase(0, 1);
          if (ll.directive && ll.keyword == "ifndef" && rest == d.name) return "";
        }
      }
      return "#ifndef " + d.name + "\n";
    }
    default:
      return "";
  }
}

// `text` (one piece, in any language, its doc comment first) under the guard `open`: the doc
// comment stays right above the declaration it documents.
std::string guard_item(const std::string& text, const std::string& open) {
  if (open.empty()) return text;
  return open + text + (text.empty() || text.back() == '\n' ? "" : "\n") + "#endif\n";
}

// The pieces' text (Selection::closure_text's) with each piece under its own guard.
static std::string guarded_text(const Selection& s) {
  std::string out;
  for (const auto& p : s.pieces) {
    const bool ends_blank = out.size() >= 2 && out.compare(out.size() - 2, 2, "\n\n") == 0;
    if (p.blank_before && !out.empty() && !ends_blank) out += "\n";
    out += guard_item(p.text, item_guard(s, p));
  }
  return out;
}

namespace {

class GlslBackend : public Backend {
 public:
  std::string_view language() const override { return "glsl"; }

  std::string render(const Selection& s, const Options& o, std::vector<pp::Diagnostic>& errors) const override {
    std::string code = apply_renames(o.item_guards ? guarded_text(s) : s.closure_text(), s.renames);
    std::string body;
    if (o.banner)
      for (const auto& l : banner_lines(s, o)) body += l + "\n";
    if (o.banner) body += "\n";
    if (s.engine) body += s.engine->block_start();
    for (const auto& [name, value] : o.defines) {
      auto it = s.renames.find(name);
      body += "#define " + (it == s.renames.end() ? name : it->second) + (value.empty() ? "" : " " + value) + "\n";
    }
    if (!o.guard.empty()) body += "#ifndef " + o.guard + "\n#define " + o.guard + "\n\n";
    body += code;
    if (!o.guard.empty()) body += "\n#endif\n";
    if (!o.target || !o.version_line) return body;
    // #version first and the default precision before the first code, as include --target does.
    pp::MemoryHost host;
    pp::Options po;
    po.target = o.target;
    po.lines = pp::LineMode::none;
    po.source_table = false;
    pp::Preprocessor pre(host, po);
    pp::Result r = pre.run_text(body, "<shadebook export>", "/");
    if (!r.ok) {
      for (const auto& d : host.diagnostics) errors.push_back(d);
      return "";
    }
    return r.text;
  }
};

std::mutex& registry_mutex() {
  static std::mutex m;
  return m;
}

std::vector<std::unique_ptr<Backend>>& registry() {
  static std::vector<std::unique_ptr<Backend>> r = [] {
    std::vector<std::unique_ptr<Backend>> v;
    v.push_back(std::make_unique<GlslBackend>());
    v.push_back(make_hlsl_backend());
    v.push_back(make_wgsl_backend());
    return v;
  }();
  return r;
}

}  // namespace

const Backend* backend(std::string_view language) {
  std::lock_guard<std::mutex> lock(registry_mutex());
  for (const auto& b : registry())
    if (b->language() == language) return b.get();
  return nullptr;
}

void add_backend(std::unique_ptr<Backend> b) {
  std::lock_guard<std::mutex> lock(registry_mutex());
  registry().push_back(std::move(b));
}

std::vector<std::string> languages() {
  std::lock_guard<std::mutex> lock(registry_mutex());
  std::vector<std::string> out;
  for (const auto& b : registry()) out.emplace_back(b->language());
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::string> banner_lines(const Selection& s, const Options& o, std::string (*type_name)(std::string_view),
                                      const std::map<std::string, std::string>* names) {
  std::string text;
  const std::string key = "//   ";
  // What a banner line says is never code: a line break or other control character in what the
  // user gave (a path, a root) is written as an escape, so that nothing can end the comment.
  auto safe = [](const std::string& v) {
    std::string out;
    for (unsigned char c : v) {
      if (c == '\n') out += "\\n";
      else if (c == '\r') out += "\\r";
      else if (c < 0x20 || c == 0x7f) {
        char b[8];
        std::snprintf(b, sizeof b, "\\x%02x", c);
        out += b;
      } else out += static_cast<char>(c);
    }
    return out;
  };
  auto field = [&](const std::string& name, const std::string& value) {
    std::string first = key + name + ":";
    first.resize(key.size() + 11, ' ');
    text += wrap(first, "//" + std::string(first.size() - 2, ' '), safe(value));
  };
  auto renamed = [&](const std::string& n) {
    auto it = s.renames.find(n);
    return it == s.renames.end() ? n : it->second;
  };
  // "sb_f(vec3,float)" under its new name, its types in the back end's language.
  auto signature = [&](const std::string& sig) {
    const std::size_t open = sig.find('(');
    auto named = names ? names->find(sig) : std::map<std::string, std::string>::const_iterator{};
    std::string out = (names && named != names->end() ? named->second : renamed(sig.substr(0, open))) + "(";
    std::size_t i = open + 1;
    bool first = true;
    while (i < sig.size() && sig[i] != ')') {
      std::size_t e = sig.find_first_of(",)", i);
      std::string t = renamed(sig.substr(i, e - i));
      out += (first ? "" : ",") + (type_name ? type_name(t) : t);
      first = false;
      i = sig[e] == ',' ? e + 1 : e;
    }
    return out + ")";
  };
  text += "// Exported by shadebook " + std::string(version()) + " (commit " + std::string(commit()) +
          ") from its GLSL library; regenerate it rather than edit it.\n";
  if (!o.command.empty()) field("command", o.command);
  std::string roots;
  for (const auto& r : s.roots) roots += (roots.empty() ? "" : ", ") + r;
  field("roots", roots);
  std::string fns;
  for (const LibraryFunction* f : s.functions) fns += (fns.empty() ? "" : ", ") + signature(f->signature);
  field("functions", fns.empty() ? "none (structs and macros only)" : fns);
  if (o.prefix && *o.prefix != "sb_") {
    std::string up = *o.prefix;
    for (auto& c : up) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    field("names", "shadebook's sb_ is " + (o.prefix->empty() ? std::string("dropped") : "'" + *o.prefix + "'") +
                       " here, and SB_ " + (up.empty() ? std::string("dropped") : "'" + up + "'") +
                       " (in the code and in the comments that name them)");
  }
  std::string targets;
  for (pp::Target t : s.targets) targets += (targets.empty() ? "" : ", ") + std::string(pp::target_name(t));
  if (s.engine) {
    field("engine", s.engine->description() + "; no name of the engine's own is defined here");
  } else if (o.target && o.version_line) {
    field("target", std::string(pp::target_name(*o.target)) + ": " + version_name(*o.target) + ", with its #version" +
                        (pp::target_is_es(*o.target) ? " and a default precision" : "") + " (a complete translation unit but main)");
  } else if (o.target) {
    field("target", std::string(pp::target_name(*o.target)) + ": " + version_name(*o.target) +
                        ", without #version: for a shader that writes its own" +
                        (pp::target_is_es(*o.target) ? " and a default precision statement before this text" : ""));
  } else {
    field("target", "none: a block without #version, to paste into a shader for " + targets +
                        "; in GLSL ES after the shader's default precision statement");
  }
  if (o.item_guards)
    field("guards", "each function, struct and global under its own #ifndef SHADEBOOK_<name>_<parameter types> (a "
                    "macro under its own name), so that exports can be pasted together");
  field("licence", std::string(SHADEBOOK_LICENSE_LINE) + " (shadebook's LICENSE); keep this notice with the code");
  const bool full = o.banner_style != Options::BannerStyle::brief;
  bool first = true;
  for (const auto& p : s.proofs) {
    std::string v = signature(p.function) + ": " +
                    (!p.measured ? "not measured (" + p.why_not + ")"
                     : full     ? "its export alone, before renaming, " + p.summary
                                : p.brief);
    if (first) field("proof", v);
    else text += wrap("//" + std::string(key.size() + 9, ' '), "//" + std::string(key.size() + 9, ' '), safe(v));
    first = false;
    if (o.banner_style == Options::BannerStyle::cells)
      for (const auto& c : p.cells) text += wrap("//" + std::string(key.size() + 11, ' '), "//" + std::string(key.size() + 13, ' '), c);
  }
  if (s.proofs.empty()) field("proof", "not measured (nothing exported has a proof of its own)");
  if (!s.proof_record.empty()) {
    if (full) field("record", s.proof_record + " (shadebook check --export --proof-out)");
    else
      field("record", s.proof_record + "; every cell, driver and seed: shadebook export --explain " +
                          (o.explain.empty() ? std::string("FILE") : o.explain));
  }
  std::vector<std::string> lines;
  std::size_t i = 0;
  while (i < text.size()) {
    std::size_t nl = text.find('\n', i);
    lines.push_back(text.substr(i, nl - i));
    i = nl + 1;
  }
  return lines;
}

Export run(const Library& lib, const Options& o) {
  Export e = select(lib, o);
  if (!e.ok) return e;
  e.text = backend(o.language)->render(e.selection, o, e.diagnostics);
  e.ok = e.diagnostics.empty();
  if (!e.ok) e.text.clear();
  return e;
}

}  // namespace shadebook::exporter
