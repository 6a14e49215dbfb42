// shadebook/preprocess/preprocess.hpp: the shader-include preprocessor.
//
// Flattens a GLSL shader and everything it #includes into one driver-legal string, and keeps a
// map from every line of that string back to the file and line the user wrote. The core never
// touches the file system: every read and every diagnostic goes through a Host (bgfx's pp.h
// model), so the same engine serves the CLI (FileSystemHost), tests (MemoryHost) and engines with
// their own virtual file system.
//
// Typical use:
//   shadebook::pp::FileSystemHost host;
//   shadebook::pp::Preprocessor pp(host, {.include_dirs = {"glsl"}});
//   shadebook::pp::Result r = pp.run("shaders/lit.frag");
//   if (r.ok) compile(r.text); else /* diagnostics went to host.report() */;
//   std::string mapped = r.map.map_log(driver_info_log);  // "lit.frag:12:5: error: ..."
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace shadebook::pp {

// --- targets ----------------------------------------------------------------------------------

enum class Target { gl110, gl120, gl330, gl450, es100, es300, vk450 };

inline constexpr Target all_targets[] = {Target::gl110, Target::gl120, Target::gl330, Target::gl450,
                                         Target::es100, Target::es300, Target::vk450};

std::string_view target_name(Target t);                 // "gl330"
std::optional<Target> parse_target(std::string_view s);  // "gl330" -> Target::gl330
int target_version(Target t);                            // 110, 120, 330, 450, 100, 300, 450
bool target_is_es(Target t);
std::string_view target_version_line(Target t);  // "#version 300 es"

// --- diagnostics ------------------------------------------------------------------------------

enum class Severity { error, warning, note };

// One step of an include chain: `file` included the next file on `line`.
struct IncludeSite {
  std::string file;  // display name
  int line = 0;
};

struct Diagnostic {
  Severity severity = Severity::error;
  std::string file;  // display name of the file the user wrote ("" for the command line)
  int line = 0;      // 1-based; 0 when the diagnostic is about the whole file
  int column = 0;    // 1-based; 0 when unknown
  std::string message;
  std::vector<IncludeSite> chain;   // innermost first: who included `file`, and so on to the root
  std::vector<std::string> notes;   // extra lines ("searched: glsl/shadebook/x.glsl", ...)
};

// "file:line:col: error: message" then "note: included from file:line" for each level, then the
// notes; each line ends in '\n'.
std::string format(const Diagnostic& d);

// --- the host ---------------------------------------------------------------------------------

enum class EntryKind { missing, file, directory, unreadable };

struct Resolved {
  EntryKind kind = EntryKind::missing;
  std::string canonical;  // identity of the file: symbolic links and "a/../" resolved
  std::string error;      // why, for unreadable
};

struct ReadResult {
  bool ok = false;
  std::string data;
  std::string error;  // why not, when !ok ("permission denied")
};

class Host {
 public:
  virtual ~Host() = default;
  // Canonicalise `path` (an absolute or cwd-relative path joined by the preprocessor with '/').
  virtual Resolved resolve(const std::string& path) = 0;
  // Read a file by the canonical name resolve() returned.
  virtual ReadResult read(const std::string& canonical) = 0;
  // How to name a canonical path to the user (relative to the working directory, say).
  virtual std::string display(const std::string& canonical) { return canonical; }
  // Every diagnostic of a run arrives here, in order.
  virtual void report(const Diagnostic& d) = 0;
};

// The real file system: realpath(3), read(2); diagnostics to a stream or collected.
class FileSystemHost : public Host {
 public:
  Resolved resolve(const std::string& path) override;
  ReadResult read(const std::string& canonical) override;
  std::string display(const std::string& canonical) override;
  void report(const Diagnostic& d) override;  // appended to diagnostics; printed if print_to set
  std::vector<Diagnostic> diagnostics;
  std::FILE* print_to = nullptr;

 private:
  std::string cwd_;  // read once: display() runs for every file
};

// An in-memory tree: paths are '/'-separated, "a/../b" is normalised lexically, folders are
// implied by the files under them; `links` maps a path prefix to another (a symbolic link).
class MemoryHost : public Host {
 public:
  void add(std::string path, std::string data);
  void add_unreadable(std::string path);
  void link(std::string from, std::string to);
  Resolved resolve(const std::string& path) override;
  ReadResult read(const std::string& canonical) override;
  void report(const Diagnostic& d) override { diagnostics.push_back(d); }
  std::vector<Diagnostic> diagnostics;
  std::size_t reads = 0;  // how many read() calls (to prove shared includes are read once)

 private:
  std::map<std::string, std::string> files_;
  std::map<std::string, std::string> links_;
  std::vector<std::string> unreadable_;
};

// --- options and results ----------------------------------------------------------------------

enum class LineMode {
  numeric,  // "#line N S" with integer source numbers: every GL driver accepts it
  google,   // "#line N \"file\"" with GL_GOOGLE_cpp_style_line_directive: for glslang
  none,     // no #line directives; the SourceMap still maps every output line
};

struct Options {
  std::vector<std::string> include_dirs;  // roots, in search order (the library's glsl/ too)
  std::vector<std::pair<std::string, std::string>> defines;  // NAME, VALUE ("1" when none given)
  std::optional<Target> target;          // sets #version, or checks the file's, and adds what it needs
  bool default_precision = true;          // with an ES target: the default precision before the first code
  LineMode lines = LineMode::numeric;
  bool source_table = true;               // the comment block naming every source number
  std::size_t max_output = 64u << 20;     // bytes; a fan-out bomb stops here
  int max_include_depth = 200;
  int max_if_depth = 64;
};

// Where one line of the flattened text came from.
struct Origin {
  int source = -1;  // index into SourceMap::sources; -1 for lines the preprocessor generated
  int line = 0;     // 1-based line in that source
};

struct Source {
  std::string name;       // root-relative name ("shadebook/lighting/phong.glsl"), as in #line
  std::string display;    // how diagnostics name it (host.display())
  std::string canonical;  // identity
  int parent = -1;        // the source that included this one; -1 for the root
  int parent_line = 0;    // the line of the #include in the parent
};

class SourceMap {
 public:
  // Numbered as in "#line N S": 0 is the flattened text itself (the lines the preprocessor
  // generates before the first #line: #version, defines, precision), 1 is the root file, then
  // one number per inclusion. sources[0] describes the output.
  std::vector<Source> sources;
  std::vector<Origin> lines;     // per output line (index 0 = output line 1)
  LineMode mode = LineMode::numeric;

  // Map a location the compiler reported. For numeric mode, `source` is the source-string number
  // the compiler printed (0 means a line of the output itself, as in none mode); for google
  // mode pass the name through map_named().
  std::optional<Origin> map(int source, int line) const;
  std::optional<Origin> map_named(std::string_view name, int line) const;
  std::optional<Origin> map_output_line(int output_line) const;
  // The include chain of a source, innermost first.
  std::vector<IncludeSite> chain(int source) const;
  // Rewrite a compiler's info log (glslang "ERROR: 0:12: ...", Mesa "0:12(5): error: ...",
  // NVIDIA "0(12) : error C0000: ...", google-style "ERROR: file:12: ...") into the user's
  // "file:line:col: error: message" with "note: included from" lines. Lines it cannot parse
  // pass through unchanged.
  std::string map_log(std::string_view log) const;
  // Parse one log line into a mapped Diagnostic; nullopt if it is not a diagnostic.
  std::optional<Diagnostic> map_log_line(std::string_view line) const;
  // {"sources":[{"number":0,"name":...,"path":...,"included_from":...}],"lines":[[src,line],...]}
  std::string to_json() const;
};

struct Result {
  bool ok = false;
  std::string text;                       // the flattened shader (empty when !ok)
  SourceMap map;
  // Every file read, canonical (absolute) paths in first-read order: depfiles name them so, since
  // a build tool reads relative paths against its own folder, not the compiler's.
  std::vector<std::string> dependencies;
  int errors = 0;
};

// One preprocessor, many inputs: file contents and resolutions are cached across run() calls, so
// a shared include is read once however many roots use it.
class Preprocessor {
 public:
  Preprocessor(Host& host, Options options);
  ~Preprocessor();
  Preprocessor(const Preprocessor&) = delete;
  Preprocessor& operator=(const Preprocessor&) = delete;

  // Flatten a file (any path the host resolves).
  Result run(const std::string& path);
  // Flatten text that is not a file (stdin): `name` is how diagnostics call it, includes with
  // quotes look beside `dir`.
  Result run_text(std::string_view text, const std::string& name, const std::string& dir);

  const Options& options() const;

  struct Impl;  // implementation detail

 private:
  std::unique_ptr<Impl> impl_;
};

// What makes text unusable as GLSL source: a NUL byte, invalid UTF-8 (overlong and surrogate
// sequences included), or a byte-order mark anywhere but the start (strip that one first).
struct EncodingProblem {
  std::size_t offset = 0;  // of the offending byte
  std::string message;     // "NUL byte", "invalid UTF-8", ...
};
std::optional<EncodingProblem> check_encoding(std::string_view text);

// The library's own glsl/ folder: $SHADEBOOK_GLSL_DIR, else beside the running program
// (<prefix>/share/shadebook/glsl for an installed one), else the source tree it was built from.
std::string library_glsl_dir();

}  // namespace shadebook::pp
