// The preprocessor's core: resolves #include, keeps #version first, emits #line directives, and
// records where every output line came from. It never touches the file system: all reads and
// diagnostics go through the Host.
//
// It does not evaluate #if: conditionals pass through to the driver, and includes are resolved in
// every branch. Include-once therefore has to stay correct when a branch turns out inactive: a
// guarded file is skipped only after an inclusion that no conditional encloses (a second copy
// inside its own guard is harmless), and a `#pragma once` file first included under a conditional
// is wrapped in a generated guard (SB_PP_ONCE_<n>) so every later copy is a no-op for the driver.
#include <algorithm>
#include <set>
#include <unordered_map>

#include "shadebook/preprocess/preprocess.hpp"
#include "shadebook/syntax/syntax.hpp"

namespace shadebook::pp {

namespace {

// --- lexical analysis of one file (cached by canonical path) ---------------------------------

enum class Kind { text, include, version, drop_extension, pragma_once, if_open, if_else, if_close, other };

using PhysLine = syntax::PhysLine;

// A logical line (shadebook::syntax reads them) and what the preprocessor makes of it.
struct LogicalLine : syntax::LogicalLine {
  Kind kind = Kind::text;
};

using EncodingError = EncodingProblem;

struct FileInfo {
  std::string canonical;
  std::string name;     // root-relative
  std::string display;  // for diagnostics
  std::string text;     // BOM stripped
  std::string read_error;
  std::optional<EncodingError> encoding_error;
  std::vector<PhysLine> phys;
  std::vector<LogicalLine> lines;
  std::optional<std::string> guard;  // the include-guard macro, when the whole file is wrapped
  int guard_open = -1, guard_close = -1;  // logical line indices of its #ifndef and #endif
  bool once = false;
  bool analysed = false;
};

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\f' || c == '\v' || c == '\r'; }
bool is_ident(char c) { return syntax::ident_char(c); }

void analyse(FileInfo& f) {
  f.analysed = true;
  syntax::Lines ls = syntax::lines(f.text);
  f.phys = std::move(ls.phys);
  std::vector<int> if_stack;  // logical line indices
  int first_significant = -1;
  bool anything_after_guard_close = false;
  f.lines.reserve(ls.logical.size());
  for (auto& sl : ls.logical) {
    LogicalLine ll;
    static_cast<syntax::LogicalLine&>(ll) = std::move(sl);
    if (ll.directive) {
      const std::string& word = ll.keyword;
      const std::string& rest = ll.rest;
      auto trimmed = [&] {
        std::string r = rest;
        while (!r.empty() && is_space(r.front())) r.erase(r.begin());
        while (!r.empty() && is_space(r.back())) r.pop_back();
        return r;
      };
      if (word == "include") {
        ll.kind = Kind::include;
      } else if (word == "version") {
        ll.kind = Kind::version;
      } else if (word == "extension") {
        std::string r = trimmed();
        std::string ext = r.substr(0, r.find_first_of(" \t:"));
        ll.kind = (ext == "GL_GOOGLE_include_directive" || ext == "GL_ARB_shading_language_include")
                      ? Kind::drop_extension
                      : Kind::other;
      } else if (word == "pragma" && trimmed() == "once") {
        ll.kind = Kind::pragma_once;
        f.once = true;
      } else if (word == "if" || word == "ifdef" || word == "ifndef") {
        ll.kind = Kind::if_open;
        const int idx = static_cast<int>(f.lines.size());
        if (word == "ifndef" && first_significant < 0 && if_stack.empty()) {
          std::string r = trimmed();
          std::size_t e = 0;
          while (e < r.size() && is_ident(r[e])) ++e;
          if (e > 0 && e == r.size()) {
            f.guard = r;
            f.guard_open = idx;
          }
        }
        if_stack.push_back(idx);
      } else if (word == "elif" || word == "else") {
        ll.kind = Kind::if_else;
      } else if (word == "endif") {
        ll.kind = Kind::if_close;
        if (!if_stack.empty()) {
          if (if_stack.back() == f.guard_open && f.guard_open >= 0) f.guard_close = static_cast<int>(f.lines.size());
          if_stack.pop_back();
        }
      } else {
        ll.kind = Kind::other;
      }
      const int idx = static_cast<int>(f.lines.size());
      if (first_significant < 0) first_significant = idx;
      if (f.guard_close >= 0 && idx > f.guard_close) anything_after_guard_close = true;
    } else {
      ll.kind = Kind::text;
      if (ll.has_code) {
        if (first_significant < 0) first_significant = static_cast<int>(f.lines.size());
        if (f.guard_close >= 0) anything_after_guard_close = true;
      }
    }
    f.lines.push_back(std::move(ll));
  }
  if (f.guard && (f.guard_close < 0 || anything_after_guard_close)) f.guard.reset();
}

// The guard's #define may be separated from #ifndef by blank or comment-only lines: recheck that
// rule here, simply, on the analysed lines.
void confirm_guard(FileInfo& f) {
  if (!f.guard) return;
  int i = f.guard_open + 1;
  for (; i < static_cast<int>(f.lines.size()); ++i) {
    const auto& ll = f.lines[static_cast<std::size_t>(i)];
    if (ll.kind != Kind::text) break;
    if (ll.has_code) {
      f.guard.reset();
      return;
    }
  }
  if (i >= static_cast<int>(f.lines.size()) || f.lines[static_cast<std::size_t>(i)].kind != Kind::other ||
      f.lines[static_cast<std::size_t>(i)].keyword != "define") {
    f.guard.reset();
    return;
  }
  const std::string& r = f.lines[static_cast<std::size_t>(i)].rest;
  std::size_t s = r.find_first_not_of(" \t");
  std::size_t e = s;
  while (e < r.size() && is_ident(r[e])) ++e;
  if (s == std::string::npos || r.substr(s, e - s) != *f.guard) f.guard.reset();
}

struct Line {
  int line = 0, column = 0;
};

Line line_of(const FileInfo& f, std::size_t offset) {
  Line l{1, 1};
  for (std::size_t i = 0; i < offset && i < f.text.size(); ++i) {
    if (f.text[i] == '\n') ++l.line, l.column = 1;
    else ++l.column;
  }
  return l;
}

std::string trim(std::string s) {
  while (!s.empty() && is_space(s.front())) s.erase(s.begin());
  while (!s.empty() && is_space(s.back())) s.pop_back();
  return s;
}

bool starts_with_dir(const std::string& path, const std::string& dir) {
  if (dir == "/") return !path.empty() && path[0] == '/';
  return path.size() > dir.size() && path.compare(0, dir.size(), dir) == 0 && path[dir.size()] == '/';
}

std::string dir_of(const std::string& path) {
  auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

std::string human_size(std::size_t bytes) {
  if (bytes % (1u << 20) == 0) return std::to_string(bytes >> 20) + " MiB";
  if (bytes % (1u << 10) == 0) return std::to_string(bytes >> 10) + " KiB";
  return std::to_string(bytes) + " bytes";
}

}  // namespace

std::optional<EncodingProblem> check_encoding(std::string_view s) {
  const auto* p = reinterpret_cast<const unsigned char*>(s.data());
  const std::size_t n = s.size();
  for (std::size_t i = 0; i < n;) {
    unsigned char c = p[i];
    if (c == 0) return EncodingProblem{i, "NUL byte"};
    if (c < 0x80) {
      ++i;
      continue;
    }
    int len = 0;
    unsigned cp = 0;
    if ((c & 0xE0) == 0xC0) len = 2, cp = c & 0x1Fu;
    else if ((c & 0xF0) == 0xE0) len = 3, cp = c & 0x0Fu;
    else if ((c & 0xF8) == 0xF0) len = 4, cp = c & 0x07u;
    else return EncodingProblem{i, "invalid UTF-8"};
    if (i + static_cast<std::size_t>(len) > n) return EncodingProblem{i, "invalid UTF-8 (truncated sequence)"};
    for (int k = 1; k < len; ++k) {
      if ((p[i + k] & 0xC0) != 0x80) return EncodingProblem{i, "invalid UTF-8"};
      cp = (cp << 6) | (p[i + k] & 0x3Fu);
    }
    if ((len == 2 && cp < 0x80) || (len == 3 && cp < 0x800) || (len == 4 && cp < 0x10000) || cp > 0x10FFFF ||
        (cp >= 0xD800 && cp <= 0xDFFF))
      return EncodingProblem{i, "invalid UTF-8 (overlong or out-of-range sequence)"};
    if (cp == 0xFEFF) return EncodingProblem{i, "byte-order mark (U+FEFF) inside the file"};
    i += static_cast<std::size_t>(len);
  }
  return std::nullopt;
}

// --- the preprocessor -------------------------------------------------------------------------

struct Preprocessor::Impl {
  Host& host;
  Options options;
  std::vector<std::string> roots;  // canonical include dirs
  std::unordered_map<std::string, std::unique_ptr<FileInfo>> files;    // by canonical path
  std::unordered_map<std::string, Resolved> resolutions;              // by joined path

  Impl(Host& h, Options o) : host(h), options(std::move(o)) {
    for (const auto& d : options.include_dirs) {
      Resolved r = host.resolve(d);
      if (r.kind == EntryKind::directory) roots.push_back(r.canonical);
      else
        host.report({Severity::warning, "", 0, 0,
                     "include folder '" + d + "' " + (r.kind == EntryKind::file ? "is a file, not a folder" : "does not exist") +
                         "; ignored",
                     {}, {}});
    }
  }

  const Resolved& resolve(const std::string& path) {
    auto it = resolutions.find(path);
    if (it != resolutions.end()) return it->second;
    return resolutions.emplace(path, host.resolve(path)).first->second;
  }

  FileInfo& load(const std::string& canonical, const std::vector<std::string>& run_roots) {
    auto it = files.find(canonical);
    if (it != files.end()) return *it->second;
    auto f = std::make_unique<FileInfo>();
    f->canonical = canonical;
    f->display = host.display(canonical);
    f->name = f->display;
    for (const auto& r : run_roots)
      if (starts_with_dir(canonical, r)) {
        f->name = canonical.substr(r == "/" ? 1 : r.size() + 1);
        break;
      }
    ReadResult rr = host.read(canonical);
    if (!rr.ok) {
      f->read_error = rr.error.empty() ? "cannot be read" : rr.error;
    } else {
      f->text = std::move(rr.data);
      if (f->text.compare(0, 3, "\xEF\xBB\xBF") == 0) f->text.erase(0, 3);
      f->encoding_error = check_encoding(f->text);
      if (!f->encoding_error) {
        analyse(*f);
        confirm_guard(*f);
      }
    }
    return *files.emplace(canonical, std::move(f)).first->second;
  }
};

namespace {

// One run: flattening one root.
class Run {
 public:
  Run(Preprocessor::Impl& impl, std::vector<std::string> roots) : p_(impl), roots_(std::move(roots)) {}

  Result go(FileInfo& root) {
    result_.map.mode = p_.options.lines;
    Source out_src;
    out_src.name = "<output>";
    out_src.display = "<output>";
    result_.map.sources.push_back(out_src);
    note_dependency(root);

    // #version: the root's, checked against --target, or the target's.
    find_version(root);
    if (errors_ == 0) {
      if (p_.options.target) {
        Target t = *p_.options.target;
        if (version_line_.empty()) {
          version_line_ = std::string(target_version_line(t));
        } else if (version_number_ != target_version(t) || version_es_ != target_is_es(t)) {
          error(root, version_at_, 1,
                "the file says '" + version_line_ + "' but --target " + std::string(target_name(t)) + " needs '" +
                    std::string(target_version_line(t)) + "'");
        }
        version_number_ = target_version(t);
        version_es_ = target_is_es(t);
        precision_pending_ = target_is_es(t) && p_.options.default_precision;
      }
    }
    if (errors_ == 0) {
      emit_file(root, 0, 0);
      flush_precision();  // a root with no code at all still gets it
    }
    if (errors_ > 0 || fatal_) {
      result_.ok = false;
      result_.errors = errors_;
      result_.text.clear();
      return std::move(result_);
    }
    assemble();
    result_.ok = true;
    return std::move(result_);
  }

 private:
  struct Frame {
    FileInfo* file;
    int source;
    int line;  // the #include line being processed in this file (for chains)
    int if_depth = 0;
    int cond_depth = 0;  // conditionals other than the file's own include guard
  };

  Preprocessor::Impl& p_;
  std::vector<std::string> roots_;
  Result result_;
  std::string body_;
  std::vector<Origin> body_origins_;
  std::vector<Frame> stack_;
  std::set<std::string> definite_;     // guarded/once files included with no conditional around
  std::set<std::string> seen_;          // once files emitted at least once
  std::map<std::string, int> once_ids_;
  int errors_ = 0;
  bool fatal_ = false;
  std::string version_line_;
  int version_number_ = 110;
  bool version_es_ = false;
  int version_at_ = 0;  // 1-based physical line of the root's #version; 0 when none
  bool precision_pending_ = false;
  std::set<std::string> deps_seen_;

  // -- diagnostics
  std::vector<IncludeSite> chain() const {
    std::vector<IncludeSite> c;
    for (auto it = stack_.rbegin(); it != stack_.rend(); ++it) {
      if (it == stack_.rbegin()) continue;
      c.push_back({it->file->display, it->line});
    }
    return c;
  }
  void report(Severity sev, const FileInfo& f, int line, int col, std::string msg, std::vector<std::string> notes = {}) {
    Diagnostic d{sev, f.display, line, col, std::move(msg), chain(), std::move(notes)};
    if (sev == Severity::error) ++errors_;
    p_.host.report(d);
  }
  void error(const FileInfo& f, int line, int col, std::string msg, std::vector<std::string> notes = {}) {
    report(Severity::error, f, line, col, std::move(msg), std::move(notes));
  }

  void note_dependency(const FileInfo& f) {
    if (deps_seen_.insert(f.canonical).second) result_.dependencies.push_back(f.canonical);
  }

  // -- output
  bool charge(std::size_t bytes, const FileInfo& f, int line) {
    if (fatal_) return false;
    if (body_.size() + bytes > p_.options.max_output) {
      error(f, line, 0,
            "output exceeds the " + human_size(p_.options.max_output) +
                " limit (is the same unguarded file included many times?)");
      fatal_ = true;
      return false;
    }
    return true;
  }
  void put_line(std::string_view text, Origin origin) {
    body_.append(text);
    body_ += '\n';
    body_origins_.push_back(origin);
  }
  void put_phys(const FileInfo& f, int phys, int source, bool last_of_root) {
    const PhysLine& pl = f.phys[static_cast<std::size_t>(phys)];
    body_.append(f.text, pl.offset, pl.length + pl.eol);
    if (pl.eol == 0 && !last_of_root) body_ += '\n';  // the next file must start on a new line
    body_origins_.push_back({source, phys + 1});
  }
  void line_directive(int next_line, int source, const std::string& name) {
    if (p_.options.lines == LineMode::none) return;
    put_line(line_directive_text(next_line, source, name), {-1, 0});
  }
  std::string line_directive_text(int next_line, int source, const std::string& name) const {
    // GLSL >= 3.30 and ES: the next line is N; before 3.30, N + 1.
    const bool next_is_n = version_es_ || version_number_ >= 330;
    const int n = next_is_n ? next_line : next_line - 1;
    std::string d = "#line " + std::to_string(n) + " ";
    if (p_.options.lines == LineMode::google) {
      std::string quoted;
      for (char c : name) {
        if (c == '"' || c == '\\') quoted += '\\';
        quoted += c;
      }
      d += '"' + quoted + '"';
    } else {
      d += std::to_string(source);
    }
    return d;
  }
  // The default precision an ES target needs goes before the root's first code, outside every
  // conditional: when that code sits inside an #if, it is inserted before the outermost #if.
  // Returns true when the lines went at the end (the caller then needs a #line before its next
  // line), false when they were inserted at the anchor with a #line of their own.
  bool flush_precision() {
    if (!precision_pending_) return false;
    precision_pending_ = false;
    std::vector<std::string> lines;
    if (version_number_ == 100)
      lines = {"#ifdef GL_FRAGMENT_PRECISION_HIGH", "precision highp float;", "#else", "precision mediump float;", "#endif"};
    else
      lines = {"precision highp float;", "precision highp int;"};
    if (!anchor_ || anchor_->body_at == body_.size()) {
      for (const auto& l : lines) put_line(l, {-1, 0});
      return true;
    }
    if (p_.options.lines != LineMode::none && body_.compare(anchor_->body_at, 6, "#line ") != 0) lines.push_back(line_directive_text(anchor_->line, 1, stack_.front().file->name));
    std::string text;
    for (const auto& l : lines) text += l + "\n";
    body_.insert(anchor_->body_at, text);
    body_origins_.insert(body_origins_.begin() + static_cast<std::ptrdiff_t>(anchor_->origins_at), lines.size(), Origin{-1, 0});
    return false;
  }
  struct Mark {
    std::size_t body_at, origins_at;
    int line;
  };
  // The start of the root's latest line that began outside every comment and conditional: where
  // the precision statement may go.
  std::optional<Mark> anchor_;

  // -- #version in the root
  void find_version(FileInfo& root) {
    for (std::size_t i = 0; i < root.lines.size(); ++i) {
      const LogicalLine& ll = root.lines[i];
      const PhysLine& pl = root.phys[static_cast<std::size_t>(ll.first)];
      if (ll.kind == Kind::version) {
        std::string rest = trim(ll.rest);
        std::size_t e = 0;
        while (e < rest.size() && rest[e] >= '0' && rest[e] <= '9') ++e;
        if (e == 0) {
          error(root, ll.first + 1, ll.column, "#version needs a number");
          return;
        }
        if (e > 3) {  // GLSL versions are 100 to 460 (a fuzzer found the overflow)
          error(root, ll.first + 1, ll.column, "#version " + rest.substr(0, e) + " is not a GLSL version");
          return;
        }
        version_number_ = std::stoi(rest.substr(0, e));
        std::string profile = trim(rest.substr(e));
        version_es_ = profile == "es" || version_number_ == 100;
        std::string_view raw(root.text.data() + pl.offset, pl.length);
        version_line_ = trim(std::string(raw));
        if (version_line_.find("//") != std::string::npos || version_line_.find("/*") != std::string::npos)
          version_line_ = "#version " + rest.substr(0, e) + (profile.empty() ? "" : " " + profile);
        version_at_ = ll.first + 1;
        version_index_ = static_cast<int>(i);
        return;
      }
      if (ll.has_code) return;  // code before any #version
    }
  }
  int version_index_ = -1;

  // -- include resolution
  FileInfo* resolve_include(const FileInfo& from, const LogicalLine& ll, const std::string& name, bool angled) {
    const int line = ll.first + 1;
    // '\' separates folders in an include name, as in glslang's own includer and the Windows
    // tools that write such names: "inc2\bar.h" is inc2/bar.h (messages quote the name as written).
    std::string path = name;
    std::replace(path.begin(), path.end(), '\\', '/');
    std::vector<std::string> candidates;
    if (!path.empty() && path[0] == '/') {
      candidates.push_back(path);
    } else {
      if (!angled) candidates.push_back(dir_of(from.canonical) + "/" + path);
      for (const auto& r : roots_) candidates.push_back((r == "/" ? "" : r) + "/" + path);
    }
    std::vector<std::string> searched;
    std::set<std::string> tried;
    for (const auto& c : candidates) {
      if (!tried.insert(c).second) continue;
      const Resolved& r = p_.resolve(c);
      if (r.kind == EntryKind::missing) {
        searched.push_back(c);  // named to the user only if nothing is found
        continue;
      }
      bool inside = false;
      for (const auto& root : roots_)
        if (starts_with_dir(r.canonical, root)) inside = true;
      if (!inside) {
        error(from, line, ll.column,
              "'" + name + "' resolves to '" + p_.host.display(r.canonical) +
                  "', which is outside every include folder",
              {"include folders: " + roots_list()});
        return nullptr;
      }
      if (r.kind == EntryKind::directory) {
        error(from, line, ll.column, "'" + name + "' names a folder, not a file");
        return nullptr;
      }
      if (r.kind == EntryKind::unreadable) {
        error(from, line, ll.column, "cannot read '" + name + "': " + r.error);
        return nullptr;
      }
      FileInfo& f = p_.load(r.canonical, roots_);
      return &f;
    }
    for (auto& c : searched) c = "searched: " + p_.host.display(c);
    error(from, line, ll.column, "cannot find '" + name + "'", searched);
    return nullptr;
  }

  std::string roots_list() const {
    std::string s;
    for (const auto& r : roots_) s += (s.empty() ? "" : ", ") + p_.host.display(r);
    return s;
  }

  // Parses the text after `#include`; returns false (after reporting) when malformed.
  bool parse_include(const FileInfo& f, const LogicalLine& ll, std::string& name, bool& angled) {
    const int line = ll.first + 1;
    std::string r = ll.rest;
    std::size_t i = 0;
    while (i < r.size() && is_space(r[i])) ++i;
    if (i == r.size()) {
      error(f, line, ll.column, "#include expects \"FILE\" or <FILE>");
      return false;
    }
    char open = r[i];
    if (open != '"' && open != '<') {
      error(f, line, ll.column, "#include expects \"FILE\" or <FILE> (macro names are not expanded)");
      return false;
    }
    char close = open == '"' ? '"' : '>';
    std::size_t end = r.find(close, i + 1);
    if (end == std::string::npos) {
      error(f, line, ll.column, std::string("unterminated file name: missing closing ") + close);
      return false;
    }
    name = r.substr(i + 1, end - i - 1);
    angled = open == '<';
    if (name.empty()) {
      error(f, line, ll.column, "empty file name in #include");
      return false;
    }
    std::string tail = trim(r.substr(end + 1));
    if (!tail.empty()) {
      error(f, line, ll.column, "extra tokens after the file name in #include: '" + tail + "'");
      return false;
    }
    return true;
  }

  // -- emission
  void emit_file(FileInfo& f, int parent_source, int parent_line) {
    const int source = static_cast<int>(result_.map.sources.size());
    Source s;
    s.name = f.name;
    s.display = f.display;
    s.canonical = f.canonical;
    s.parent = parent_source == 0 && stack_.empty() ? -1 : parent_source;
    s.parent_line = parent_line;
    result_.map.sources.push_back(s);

    stack_.push_back({&f, source, 0});
    const bool is_root = stack_.size() == 1;
    if (!f.read_error.empty()) {
      error(f, 0, 0, "cannot read: " + f.read_error);
      stack_.pop_back();
      return;
    }
    if (f.encoding_error) {
      Line at = line_of(f, f.encoding_error->offset);
      error(f, at.line, at.column,
            f.encoding_error->message + " at byte offset " + std::to_string(f.encoding_error->offset));
      stack_.pop_back();
      return;
    }

    int next_phys = 0;  // physical lines already emitted
    // An included file always starts with a #line; the root only when something is put before
    // its first line (a #version it did not have there, defines, the table, an extension).
    bool need_line = !is_root || !(version_at_ == 1 || version_line_.empty() || !p_.options.target) ||
                     !p_.options.defines.empty() || p_.options.lines == LineMode::google ||
                     (p_.options.lines == LineMode::numeric && p_.options.source_table);
    if (is_root && !version_line_.empty() && version_at_ != 1) need_line = true;
    auto sync = [&](int phys_index) {
      if (need_line) {
        line_directive(phys_index + 1, source, f.name);
        need_line = false;
      }
    };
    if (is_root && version_index_ == 0 && f.lines[0].first == 0) {
      // #version on line 1: the body starts at line 2, already in step without any #line.
      next_phys = f.lines[0].count;
    }

    for (std::size_t li = 0; li < f.lines.size() && !fatal_; ++li) {
      const LogicalLine& ll = f.lines[li];
      if (ll.first < next_phys) continue;  // the root's #version on line 1
      Frame& fr = stack_.back();
      const int line = ll.first + 1;
      if (is_root && precision_pending_ && !ll.starts_in_comment && fr.if_depth == 0)
        anchor_ = Mark{body_.size(), body_origins_.size(), line};
      auto pass = [&] {
        std::size_t bytes = 0;
        for (int k = 0; k < ll.count; ++k) bytes += f.phys[static_cast<std::size_t>(ll.first + k)].length + 2;
        if (!charge(bytes, f, line)) return;
        sync(ll.first);
        for (int k = 0; k < ll.count; ++k) {
          const int ph = ll.first + k;
          put_phys(f, ph, source, is_root && ph + 1 == static_cast<int>(f.phys.size()));
        }
      };
      auto blank = [&] {  // a directive that produces nothing: keep the line count in step
        if (!charge(1, f, line)) return;
        sync(ll.first);
        for (int k = 0; k < ll.count; ++k) put_line("", {source, ll.first + k + 1});
      };
      switch (ll.kind) {
        case Kind::text: {
          if (precision_pending_ && is_root && ll.has_code && flush_precision()) need_line = true;
          pass();
          break;
        }
        case Kind::other:
        case Kind::if_else:
          if (ll.kind == Kind::if_else && fr.if_depth == 0) {
            error(f, line, ll.column, "#else or #elif without #if in this file");
            break;
          }
          pass();
          break;
        case Kind::if_open: {
          ++fr.if_depth;
          if (static_cast<int>(li) != f.guard_open || !f.guard) ++fr.cond_depth;
          int total = 0;
          for (const auto& s2 : stack_) total += s2.if_depth;
          if (total > p_.options.max_if_depth) {
            error(f, line, ll.column,
                  "#if nesting deeper than " + std::to_string(p_.options.max_if_depth) + " levels");
            fatal_ = true;
            break;
          }
          if_lines_.push_back(line);
          pass();
          break;
        }
        case Kind::if_close:
          if (fr.if_depth == 0) {
            error(f, line, ll.column, "#endif without #if in this file (an #if must be closed in the file that opens it)");
            break;
          }
          --fr.if_depth;
          if (static_cast<int>(li) != f.guard_close || !f.guard) --fr.cond_depth;
          if_lines_.pop_back();
          pass();
          break;
        case Kind::version:
          if (!is_root) {
            error(f, line, ll.column, "#version in an included file: only the main shader may have one");
          } else if (static_cast<int>(li) != version_index_) {
            error(f, line, ll.column, "#version must come before anything else in the shader");
          } else {
            blank();
          }
          break;
        case Kind::drop_extension:
        case Kind::pragma_once:
          blank();
          break;
        case Kind::include: {
          fr.line = line;
          std::string name;
          bool angled = false;
          if (!parse_include(f, ll, name, angled)) break;
          FileInfo* inc = resolve_include(f, ll, name, angled);
          if (inc == nullptr) break;
          note_dependency(*inc);
          if (is_root && precision_pending_ && flush_precision()) need_line = true;  // included code may need it
          include(*inc, f, ll, source);
          need_line = true;
          if (ll.opens_comment) {
            // The directive's trailing comment runs on: reopen it so the following lines stay
            // inside a comment.
            sync(ll.first);
            put_line("/*", {source, line});
            need_line = false;
          }
          break;
        }
      }
    }
    if (!fatal_ && stack_.back().if_depth > 0) {
      const int opened = if_lines_.empty() ? 0 : if_lines_[if_lines_.size() - static_cast<std::size_t>(stack_.back().if_depth)];
      error(f, opened, 0, "#if opened here is not closed in this file (an #if must be closed in the file that opens it)");
      if_lines_.resize(if_lines_.size() - static_cast<std::size_t>(stack_.back().if_depth));
    }
    stack_.pop_back();
  }
  std::vector<int> if_lines_;  // the lines of the open #ifs along the include stack

  void include(FileInfo& inc, const FileInfo& from, const LogicalLine& ll, int source) {
    const int line = ll.first + 1;
    const bool once_like = inc.guard.has_value() || inc.once;
    for (const auto& fr : stack_) {
      if (fr.file == &inc) {
        if (once_like) return;  // its guard is already defined at this point
        std::string cycle;
        bool on = false;
        for (const auto& fr2 : stack_) {
          if (fr2.file == &inc) on = true;
          if (on) cycle += fr2.file->display + " -> ";
        }
        cycle += inc.display;
        error(from, line, ll.column, "include cycle: " + cycle);
        fatal_ = true;
        return;
      }
    }
    if (once_like && definite_.count(inc.canonical) != 0) return;
    if (static_cast<int>(stack_.size()) >= p_.options.max_include_depth) {
      error(from, line, ll.column,
            "includes nested deeper than " + std::to_string(p_.options.max_include_depth) + " levels");
      fatal_ = true;
      return;
    }
    if (!charge(64, from, line)) return;  // every inclusion costs something, even an empty file
    int cond = 0;
    for (const auto& fr : stack_) cond += fr.cond_depth;
    const bool conditional = cond > 0;
    const bool wrap = inc.once && !inc.guard && (conditional || seen_.count(inc.canonical) != 0);
    std::string macro;
    if (wrap) {
      auto [it, fresh] = once_ids_.emplace(inc.canonical, static_cast<int>(once_ids_.size()) + 1);
      (void)fresh;
      macro = "SB_PP_ONCE_" + std::to_string(it->second);
      put_line("#ifndef " + macro, {-1, 0});
      put_line("#define " + macro, {-1, 0});
    }
    emit_file(inc, source, line);
    if (wrap) put_line("#endif", {-1, 0});
    if (inc.once) seen_.insert(inc.canonical);
    if (!conditional && once_like) definite_.insert(inc.canonical);
  }

  // -- final assembly: #version, the source table, defines, then the body
  void assemble() {
    std::string head;
    std::vector<Origin> head_origins;
    auto add = [&](const std::string& l) {
      head += l;
      head += '\n';
      head_origins.push_back({-1, 0});
    };
    if (!version_line_.empty()) {
      add(version_line_);
      if (version_at_ > 0) head_origins.back() = {1, version_at_};
    }
    if (p_.options.lines == LineMode::google) add("#extension GL_GOOGLE_cpp_style_line_directive : require");
    if (p_.options.lines == LineMode::numeric && p_.options.source_table && result_.map.sources.size() > 2) {
      add("// shadebook include: source numbers used by the #line directives below");
      for (std::size_t i = 1; i < result_.map.sources.size(); ++i)
        add("//   " + std::to_string(i) + "  " + result_.map.sources[i].name);
    }
    for (const auto& [name, value] : p_.options.defines) add("#define " + name + (value.empty() ? "" : " " + value));
    result_.text = head + body_;
    result_.map.lines = head_origins;
    result_.map.lines.insert(result_.map.lines.end(), body_origins_.begin(), body_origins_.end());
  }
};

}  // namespace

Preprocessor::Preprocessor(Host& host, Options options) : impl_(std::make_unique<Impl>(host, std::move(options))) {}
Preprocessor::~Preprocessor() = default;
const Options& Preprocessor::options() const { return impl_->options; }

Result Preprocessor::run(const std::string& path) {
  const Resolved& r = impl_->resolve(path);
  if (r.kind != EntryKind::file) {
    Result res;
    res.errors = 1;
    std::string why = r.kind == EntryKind::directory ? "is a folder, not a file"
                      : r.kind == EntryKind::missing  ? "no such file"
                                                      : "cannot be read: " + r.error;
    impl_->host.report({Severity::error, path, 0, 0, why, {}, {}});
    return res;
  }
  std::vector<std::string> roots = impl_->roots;
  const std::string dir = dir_of(r.canonical);
  if (std::find(roots.begin(), roots.end(), dir) == roots.end()) roots.push_back(dir);
  FileInfo& f = impl_->load(r.canonical, roots);
  Run run(*impl_, roots);
  return run.go(f);
}

Result Preprocessor::run_text(std::string_view text, const std::string& name, const std::string& dir) {
  const Resolved& d = impl_->resolve(dir);
  std::vector<std::string> roots = impl_->roots;
  std::string cdir = d.kind == EntryKind::directory ? d.canonical : dir;
  if (std::find(roots.begin(), roots.end(), cdir) == roots.end()) roots.push_back(cdir);
  FileInfo f;
  f.canonical = cdir + "/" + name;
  f.display = name;
  f.name = name;
  f.text = std::string(text);
  if (f.text.compare(0, 3, "\xEF\xBB\xBF") == 0) f.text.erase(0, 3);
  f.encoding_error = check_encoding(f.text);
  if (!f.encoding_error) {
    analyse(f);
    confirm_guard(f);
  }
  Run run(*impl_, roots);
  return run.go(f);
}

}  // namespace shadebook::pp
