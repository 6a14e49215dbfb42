// The library as export reads it: every file parsed once, every function with its claims, and the
// corrections to the notes from glsl/README.md.
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "internal.hpp"

namespace shadebook::exporter {

namespace fs = std::filesystem;

bool public_name(std::string_view n) {
  if (n.size() < 4 || n.substr(0, 3) != "sb_" || !(n[3] >= 'a' && n[3] <= 'z')) return false;
  return std::all_of(n.begin() + 4, n.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0; });
}

std::vector<pp::Target> parse_targets(std::string_view value) {
  std::vector<pp::Target> out;
  std::size_t p = 0;
  while (p < value.size()) {
    while (p < value.size() && !std::isalnum(static_cast<unsigned char>(value[p]))) ++p;
    std::size_t q = p;
    while (q < value.size() && std::isalnum(static_cast<unsigned char>(value[q]))) ++q;
    if (q > p)
      if (auto t = pp::parse_target(value.substr(p, q - p))) out.push_back(*t);
    p = q;
  }
  return out;
}

std::string display_of(const syntax::Declaration& d) {
  std::string s = d.return_type + " " + d.name + "(";
  for (std::size_t i = 0; i < d.params.size(); ++i) {
    const auto& p = d.params[i];
    if (i) s += ", ";
    for (const auto& q : p.qualifiers)
      if (q == "out" || q == "inout") s += q + " ";
    s += p.type + (p.name.empty() ? "" : " " + p.name) + p.array;
  }
  return s + ")";
}

std::unique_ptr<Library> Library::open(const std::string& glsl_root, std::string* error) {
  std::error_code ec;
  const fs::path root = fs::canonical(glsl_root, ec);
  if (ec || !fs::is_directory(root)) {
    if (error) *error = "cannot read the library folder '" + glsl_root + "'" + (ec ? ": " + ec.message() : ": not a folder");
    return nullptr;
  }
  auto lib = std::unique_ptr<Library>(new Library());
  lib->root_ = root.string();
  std::vector<fs::path> paths;
  for (auto it = fs::recursive_directory_iterator(root, ec); !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
    if (it->is_regular_file() && it->path().extension() == ".glsl") paths.push_back(it->path());
  std::sort(paths.begin(), paths.end());
  for (const auto& p : paths) {
    auto f = std::make_unique<LibraryFile>();
    f->name = fs::relative(p, root).generic_string();
    f->path = p.string();
    f->canonical = fs::canonical(p, ec).string();
    if (ec) f->canonical = p.string();
    std::ifstream in(p, std::ios::binary);
    if (!in) {
      if (error) *error = "cannot read '" + p.string() + "'";
      return nullptr;
    }
    std::stringstream ss;
    ss << in.rdbuf();
    f->text = ss.str();
    if (f->text.compare(0, 3, "\xEF\xBB\xBF") == 0) f->text.erase(0, 3);
    f->unit = syntax::parse(f->text);
    f->header = syntax::header(f->text, f->unit.tokens);
    lib->files_.push_back(std::move(f));
  }
  for (const auto& f : lib->files_) {
    for (std::size_t i = 0; i < f->unit.decls.size(); ++i) {
      const auto& d = f->unit.decls[i];
      if (d.kind != syntax::DeclKind::function) continue;
      LibraryFunction fn;
      fn.file = f.get();
      fn.decl = i;
      fn.name = d.name;
      fn.signature = d.signature();
      fn.display = display_of(d);
      fn.is_public = public_name(d.name);
      fn.targets_line = f->header.targets(d.name);
      if (fn.targets_line) {
        std::string_view v = fn.targets_line->value;
        if (v.substr(0, d.name.size() + 1) == d.name + ":") v.remove_prefix(d.name.size() + 1);
        fn.targets = parse_targets(v);
      }
      lib->functions_.push_back(std::move(fn));
    }
  }

  // The corrections to the notes: "N. **§x.y, what.** ..." items of glsl/README.md's section.
  std::ifstream readme(root / "README.md", std::ios::binary);
  if (readme) {
    std::string line, item, title;
    int number = 0;
    bool in_section = false;
    auto flush = [&] {
      if (number == 0) return;
      std::string t = title;
      while (!t.empty() && (t.back() == '.' || t.back() == ' ')) t.pop_back();
      const std::string text = "the notes' " + t + " (correction " + std::to_string(number) + " in glsl/README.md)";
      const auto toks = syntax::tokenize(item);
      std::vector<std::string> seen;
      for (const auto& tok : toks) {
        if (tok.kind != syntax::TokenKind::identifier) continue;
        std::string name(tok.text(item));
        if (name.compare(0, 3, "sb_") != 0 || std::find(seen.begin(), seen.end(), name) != seen.end()) continue;
        seen.push_back(name);
        lib->corrections_[name].push_back(text);
      }
      number = 0;
      item.clear();
    };
    while (std::getline(readme, line)) {
      if (line.compare(0, 3, "## ") == 0) {
        flush();
        in_section = line.find("Corrections to the notes") != std::string::npos;
        continue;
      }
      if (!in_section) continue;
      std::size_t k = 0;
      while (k < line.size() && std::isdigit(static_cast<unsigned char>(line[k]))) ++k;
      if (k > 0 && line.compare(k, 4, ". **") == 0) {
        flush();
        number = std::stoi(line.substr(0, k));
        std::size_t close = line.find("**", k + 4);
        title = line.substr(k + 4, close == std::string::npos ? std::string::npos : close - k - 4);
        item = line;
      } else if (number != 0) {
        item += "\n" + line;
      }
    }
    flush();
  }
  return lib;
}

const LibraryFile* Library::file(std::string_view name) const {
  for (const auto& f : files_)
    if (f->name == name || f->canonical == name || f->path == name) return f.get();
  return nullptr;
}

const LibraryFunction* Library::function(const LibraryFile* file, std::size_t decl) const {
  for (const auto& fn : functions_)
    if (fn.file == file && fn.decl == decl) return &fn;
  return nullptr;
}

std::vector<std::string> Library::corrections(const std::string& function) const {
  auto it = corrections_.find(function);
  return it == corrections_.end() ? std::vector<std::string>{} : it->second;
}

std::string_view version() { return SHADEBOOK_VERSION_STRING; }
std::string_view commit() { return SHADEBOOK_COMMIT_STRING; }

}  // namespace shadebook::exporter
