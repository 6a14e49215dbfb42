// The GLSL back end: the pieces as the library has them, renamed token by token (comments too),
// under the banner, with the target's #version and precision written by the preprocessor as
// `shadebook include --target` writes them.
#include <algorithm>
#include <mutex>

#include "internal.hpp"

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

namespace {

class GlslBackend : public Backend {
 public:
  std::string_view language() const override { return "glsl"; }

  std::string render(const Selection& s, const Options& o, std::vector<pp::Diagnostic>& errors) const override {
    std::string code = apply_renames(s.closure_text(), s.renames);
    std::string body;
    if (o.banner)
      for (const auto& l : banner_lines(s, o)) body += l + "\n";
    if (o.banner) body += "\n";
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

std::vector<std::string> banner_lines(const Selection& s, const Options& o) {
  std::string text;
  const std::string key = "//   ";
  auto field = [&](const std::string& name, const std::string& value) {
    std::string first = key + name + ":";
    first.resize(key.size() + 11, ' ');
    text += wrap(first, "//" + std::string(first.size() - 2, ' '), value);
  };
  auto renamed = [&](const std::string& n) {
    auto it = s.renames.find(n);
    return it == s.renames.end() ? n : it->second;
  };
  text += "// Exported by shadebook " + std::string(version()) + " (commit " + std::string(commit()) +
          ") from its GLSL library; regenerate it rather than edit it.\n";
  if (!o.command.empty()) field("command", o.command);
  std::string roots;
  for (const auto& r : s.roots) roots += (roots.empty() ? "" : ", ") + r;
  field("roots", roots);
  std::string fns;
  for (const LibraryFunction* f : s.functions) {
    std::string sig = f->signature;
    sig.replace(0, f->name.size(), renamed(f->name));
    fns += (fns.empty() ? "" : ", ") + sig;
  }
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
  if (o.target && o.version_line) {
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
  field("licence", std::string(SHADEBOOK_LICENSE_LINE) + " (shadebook's LICENSE); keep this notice with the code");
  bool first = true;
  for (const auto& p : s.proofs) {
    std::string v = renamed(p.function.substr(0, p.function.find('('))) + p.function.substr(p.function.find('(')) + ": " +
                    (p.measured ? "its export alone, before renaming, " + p.summary : "not measured (" + p.why_not + ")");
    if (first) field("proof", v);
    else text += wrap("//" + std::string(key.size() + 9, ' '), "//" + std::string(key.size() + 9, ' '), v);
    first = false;
  }
  if (s.proofs.empty()) field("proof", "not measured (nothing exported has a proof of its own)");
  if (!s.proof_record.empty()) field("record", s.proof_record + " (shadebook check --export --proof-out)");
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
