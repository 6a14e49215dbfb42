// The library as export reads it: every file parsed once, every function with its claims, and the
// corrections to the notes from glsl/README.md.
#include <dirent.h>
#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <cctype>
#include <filesystem>
#include <functional>

#include "internal.hpp"
#include "shadebook/io/atomic_file.hpp"

namespace shadebook::exporter {

namespace fs = std::filesystem;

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

void LibraryFile::parse() const {
  if (parsed_) return;
  parsed_ = true;
  unit_ = syntax::parse(text);
  header_ = syntax::header(text, unit_.tokens);
  for (std::size_t i = 0; i < unit_.decls.size(); ++i) {
    const auto& d = unit_.decls[i];
    if (d.kind != syntax::DeclKind::function) continue;
    LibraryFunction fn;
    fn.file = this;
    fn.decl = i;
    fn.name = d.name;
    fn.signature = d.signature();
    fn.display = display_of(d);
    fn.is_public = public_name(d.name);
    fn.targets_line = header_.targets(d.name);
    if (fn.targets_line) {
      std::string_view v = fn.targets_line->value;
      if (v.substr(0, d.name.size() + 1) == d.name + ":") v.remove_prefix(d.name.size() + 1);
      fn.targets = parse_targets(v);
    }
    functions_.push_back(std::move(fn));
  }
}

const syntax::Unit& LibraryFile::unit() const {
  parse();
  return unit_;
}

const syntax::Header& LibraryFile::header() const {
  parse();
  return header_;
}

const std::vector<LibraryFunction>& LibraryFile::functions() const {
  parse();
  return functions_;
}

namespace {

struct Found {
  std::string path;
  bool link = false;
  std::string text;
};

// The .glsl files under `dir` (regular files, or links to them; linked folders are not followed,
// as std::filesystem's walk does not follow them), read as they are found: readdir's entry types
// answer without a stat of each file, and each is opened from its folder (openat).
bool walk(const std::string& dir, std::vector<Found>& out, std::string& error) {
  DIR* d = ::opendir(dir.c_str());
  if (d == nullptr) {
    error = "cannot read the library folder '" + dir + "': " + std::strerror(errno);
    return false;
  }
  std::vector<std::string> folders;
  bool ok = true;
  while (const dirent* e = ::readdir(d)) {
    const std::string_view n = e->d_name;
    if (n == "." || n == "..") continue;
    std::string p = dir + "/" + std::string(n);
    unsigned char type = e->d_type;
    bool link = type == DT_LNK;
    if (type == DT_UNKNOWN || link) {
      struct stat st {};
      if (type == DT_UNKNOWN && ::lstat(p.c_str(), &st) == 0 && S_ISLNK(st.st_mode)) link = true;
      if (::stat(p.c_str(), &st) != 0) continue;  // a dangling link
      type = S_ISDIR(st.st_mode) ? DT_DIR : S_ISREG(st.st_mode) ? DT_REG : DT_UNKNOWN;
      if (link && type == DT_DIR) continue;
    }
    if (type == DT_DIR) {
      folders.push_back(std::move(p));
    } else if (type == DT_REG && n.size() > 5 && n.substr(n.size() - 5) == ".glsl") {
      Found f{std::move(p), link, {}};
      if (std::string why = io::read_file(std::string(n), f.text, io::limits::source, ::dirfd(d)); !why.empty()) {
        error = "cannot read '" + f.path + "': " + why;
        ok = false;
        break;
      }
      out.push_back(std::move(f));
    }
  }
  ::closedir(d);
  if (!ok) return false;
  for (const auto& f : folders)
    if (!walk(f, out, error)) return false;
  return true;
}

}  // namespace

std::unique_ptr<Library> Library::open(const std::string& glsl_root, std::string* error) {
  std::error_code ec;
  const fs::path root = fs::canonical(glsl_root, ec);
  if (ec || !fs::is_directory(root)) {
    if (error) *error = "cannot read the library folder '" + glsl_root + "'" + (ec ? ": " + ec.message() : ": not a folder");
    return nullptr;
  }
  auto lib = std::unique_ptr<Library>(new Library());
  lib->root_ = root.string();
  std::vector<Found> found;
  std::string why;
  if (!walk(lib->root_, found, why)) {
    if (error) *error = why;
    return nullptr;
  }
  std::sort(found.begin(), found.end(), [](const Found& a, const Found& b) { return a.path < b.path; });
  for (auto& x : found) {
    auto f = std::make_unique<LibraryFile>();
    f->path = std::move(x.path);
    f->name = f->path.substr(lib->root_.size() + 1);  // under the root: the walk's paths start with it
    f->canonical = x.link ? fs::canonical(f->path, ec).string() : f->path;
    f->text = std::move(x.text);
    if (f->text.compare(0, 3, "\xEF\xBB\xBF") == 0) f->text.erase(0, 3);
    lib->by_name_[f->name] = f.get();
    lib->by_name_[f->canonical] = f.get();
    lib->files_.push_back(std::move(f));
  }
  return lib;
}

const std::vector<LibraryFunction>& Library::functions() const {
  if (!all_) {
    all_ = true;
    for (const auto& f : files_)
      for (const auto& fn : f->functions()) functions_.push_back(fn);
  }
  return functions_;
}

std::vector<const LibraryFunction*> Library::functions_named(std::string_view name) const {
  // Asked again for every target of an export's proof: the files are scanned once per name.
  if (auto it = named_.find(name); it != named_.end()) return it->second;
  std::vector<const LibraryFunction*> out;
  for (const auto& f : files_) {
    if (f->text.find(name) == std::string::npos) continue;
    for (const auto& fn : f->functions())
      if (fn.name == name) out.push_back(&fn);
  }
  return named_.emplace(std::string(name), out).first->second;
}

const LibraryFile* Library::file(std::string_view name) const {
  auto it = by_name_.find(name);
  if (it != by_name_.end()) return it->second;
  for (const auto& f : files_)
    if (f->path == name) return f.get();
  return nullptr;
}

const LibraryFunction* Library::function(const LibraryFile* file, std::size_t decl) const {
  if (file == nullptr) return nullptr;
  for (const auto& fn : file->functions())
    if (fn.decl == decl) return &fn;
  return nullptr;
}

const std::string& Library::readme() const {
  if (!readme_read_) {
    readme_read_ = true;
    io::read_file(root_ + "/README.md", readme_, io::limits::text);  // none: no corrections
  }
  return readme_;
}

const std::string& Library::digest() const {
  if (digest_.empty()) {
    // Each part's length goes in too, so that no two libraries' parts run together the same way.
    const std::hash<std::string_view> h;
    std::uint64_t d = 0x9e3779b97f4a7c15ull;
    auto mix = [&](std::string_view part) {
      d = (d ^ h(part)) * 0x100000001b3ull;
      d = (d ^ part.size()) * 0x100000001b3ull;
    };
    for (const auto& f : files_) {
      mix(f->name);
      mix(f->text);
    }
    mix(readme());
    static const char* hex = "0123456789abcdef";
    digest_.assign(16, '0');
    for (int i = 15; i >= 0; --i, d >>= 4) digest_[static_cast<std::size_t>(i)] = hex[d & 0xf];
  }
  return digest_;
}

std::vector<std::string> Library::corrections(const std::string& function) const {
  if (!corrections_read_) {
    corrections_read_ = true;
    // The corrections to the notes: the items "N. **§x.y, what.** ..." of glsl/README.md's section.
    const std::string& readme = this->readme();
    std::size_t at = readme.find("\n## Corrections to the notes");
    std::size_t end = at == std::string::npos ? at : readme.find("\n## ", at + 1);
    const std::string section = at == std::string::npos ? "" : readme.substr(at, end == std::string::npos ? end : end - at);
    std::size_t i = 0;
    while (i < section.size()) {
      // An item: a line "N. **title**", to the next such line.
      std::size_t line = section.find('\n', i);
      if (line == std::string::npos) break;
      std::size_t k = line + 1;
      while (k < section.size() && std::isdigit(static_cast<unsigned char>(section[k]))) ++k;
      if (k == line + 1 || section.compare(k, 4, ". **") != 0) {
        i = line + 1;
        continue;
      }
      const int number = std::atoi(section.c_str() + line + 1);
      std::size_t close = section.find("**", k + 4);
      std::string title = section.substr(k + 4, close == std::string::npos ? std::string::npos : close - k - 4);
      while (!title.empty() && (title.back() == '.' || title.back() == ' ')) title.pop_back();
      std::size_t next = k;
      while (true) {
        next = section.find('\n', next + 1);
        if (next == std::string::npos) break;
        std::size_t d = next + 1;
        while (d < section.size() && std::isdigit(static_cast<unsigned char>(section[d]))) ++d;
        if (d > next + 1 && section.compare(d, 4, ". **") == 0) break;
      }
      const std::string item = section.substr(line, next == std::string::npos ? std::string::npos : next - line);
      const std::string text = "the notes' " + title + " (correction " + std::to_string(number) + " in glsl/README.md)";
      std::vector<std::string> seen;
      for (std::size_t p = item.find("sb_"); p != std::string::npos; p = item.find("sb_", p + 3)) {
        if (p > 0 && syntax::ident_char(item[p - 1])) continue;
        std::size_t e = p;
        while (e < item.size() && syntax::ident_char(item[e])) ++e;
        std::string name = item.substr(p, e - p);
        if (std::find(seen.begin(), seen.end(), name) != seen.end()) continue;
        seen.push_back(name);
        corrections_[name].push_back(text);
      }
      i = next == std::string::npos ? section.size() : next;
    }
  }
  auto it = corrections_.find(function);
  return it == corrections_.end() ? std::vector<std::string>{} : it->second;
}

std::string_view version() { return SHADEBOOK_VERSION_STRING; }
std::string_view commit() { return SHADEBOOK_COMMIT_STRING; }

}  // namespace shadebook::exporter
