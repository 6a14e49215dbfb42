// shadebook export: engine-ready GLSL from the library: only what the roots reach, under the
// engine's names, with a banner that says what was measured (tools/export does the work).
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "shadebook/export/engine.hpp"
#include "shadebook/export/export.hpp"
#include "shadebook/export/hlsl.hpp"
#include "shadebook/export/wgsl.hpp"
#include "shadebook/io/atomic_file.hpp"
#include "shadebook/io/text.hpp"
#include "shadebook/preprocess/preprocess.hpp"

namespace shadebook::cli {
namespace {

constexpr const char* kDescription = R"(Writes one self-contained GLSL text with exactly the library functions the roots reach (every call
resolved to its overload by glslang), the structs, macros and globals they use, each function's
doc comment and its file's header lines, under a banner that says where it came from and what
`shadebook check --export` measured for exactly this text. --lang hlsl writes the same selection as
HLSL, translated from the GLSL (docs/hlsl.md); --lang wgsl as WGSL (docs/wgsl.md).

ROOT: a function (sb_blinnPhong; every overload), a glob ('sb_quat*'), a signature
('sb_safeNormalize(vec3,vec3)'), a struct or macro (sb_Light, SB_PI), or a library file
(shadebook/lighting/phong.glsl; a bundle file stands for the files it includes).)";

constexpr const char* kFooter = R"(The prefix replaces sb_ literally and SB_ by its upper case: --prefix my_ gives my_blinnPhong,
my_Light and MY_PI; --prefix eng gives engblinnPhong, engLight and ENGPI; --prefix '' drops it.

exit status: 0 written, 1 errors in the roots, the shader or the library (nothing written),
2 usage errors)";

// An argument as a POSIX shell reads it back: bare when it can be, else in '...', and in $'...'
// with escapes when it holds a control character (a newline would end the banner's comment).
std::string shell_quoted(const std::string& a) {
  bool control = false;
  for (unsigned char c : a) control = control || c < 0x20 || c == 0x7f;
  if (control) {
    std::string q = "$'";
    for (unsigned char c : a) {
      if (c == '\n') q += "\\n";
      else if (c == '\t') q += "\\t";
      else if (c == '\'' || c == '\\') q += std::string("\\") + static_cast<char>(c);
      else if (c < 0x20 || c == 0x7f) {
        char b[8];
        std::snprintf(b, sizeof b, "\\x%02x", c);
        q += b;
      } else q += static_cast<char>(c);
    }
    return q + "'";
  }
  if (!a.empty() && a.find_first_of(" \t'\"*?[]()$\\;&|<>`!#~{}") == std::string::npos) return a;
  std::string q = "'";
  for (char c : a) {
    if (c == '\'') q += "'\\''";
    else q += c;
  }
  return q + "'";
}

// The words of a command line written by shell_quoted() (bare, '...', $'...' with its escapes).
std::vector<std::string> unquoted(const std::string& line) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && line[i] == ' ') ++i;
    if (i >= line.size()) break;
    std::string w;
    while (i < line.size() && line[i] != ' ') {
      if (line[i] == '\'') {
        std::size_t e = line.find('\'', i + 1);
        if (e == std::string::npos) e = line.size();
        w += line.substr(i + 1, e - i - 1);
        i = e + 1;
      } else if (line.compare(i, 2, "$'") == 0) {
        i += 2;
        while (i < line.size() && line[i] != '\'') {
          if (line[i] == '\\' && i + 1 < line.size()) {
            const char c = line[i + 1];
            if (c == 'n') w += '\n', i += 2;
            else if (c == 't') w += '\t', i += 2;
            else if (c == 'x' && i + 3 < line.size()) w += static_cast<char>(std::stoi(line.substr(i + 2, 2), nullptr, 16)), i += 4;
            else w += c, i += 2;
          } else {
            w += line[i++];
          }
        }
        ++i;
      } else if (line[i] == '\\' && i + 1 < line.size()) {
        w += line[i + 1];
        i += 2;
      } else {
        w += line[i++];
      }
    }
    out.push_back(w);
  }
  return out;
}

// The options whose value is a path, and whether it names the output (left out of --explain's run).
struct PathOption {
  const char* name;
  bool output;
};
constexpr PathOption kPathOptions[] = {{"-o", true},     {"--output", true}, {"-MF", true},     {"--from", false},
                                       {"-I", false},    {"--glsl", false},  {"--proof", false}, {"--three", false}};

// `path` as the banner shows it: relative to the output's folder (or to here, for standard output).
std::string shown_path(const std::string& path, const std::string& output) {
  namespace fs = std::filesystem;
  if (path.empty() || path == "-") return path;
  std::error_code ec;
  const fs::path base = output.empty() || output == "-" ? fs::current_path(ec) : fs::absolute(output, ec).parent_path();
  fs::path r = fs::weakly_canonical(fs::absolute(path, ec), ec).lexically_relative(fs::weakly_canonical(base, ec));
  return ec || r.empty() ? path : r.string();
}

// The command line for the banner, as it would be run from the output's folder (or from here,
// for standard output): every path argument relative to it, so that no absolute path of the
// user's machine lands in a file they keep.
std::string banner_command(const std::vector<std::string>& args, const std::string& output) {
  auto rel = [&](const std::string& v) { return shown_path(v, output); };
  std::string cmd = "shadebook export";
  bool operands = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    std::string word = a;
    if (!operands && a == "--") operands = true;
    else if (!operands)
      for (const auto& p : kPathOptions) {
        const std::string n = p.name;
        if (a == n && i + 1 < args.size()) {
          cmd += " " + shell_quoted(a);
          word = rel(args[++i]);
          break;
        }
        if (a.compare(0, n.size() + 1, n + "=") == 0) {
          word = n + "=" + rel(a.substr(n.size() + 1));
          break;
        }
        if (n == "-I" && a.size() > 2 && a.compare(0, 2, "-I") == 0) {
          word = "-I" + rel(a.substr(2));
          break;
        }
      }
    cmd += " " + shell_quoted(word);
  }
  return cmd;
}

int fail(const std::string& message) {
  std::fprintf(stderr, "shadebook export: error: %s\n", message.c_str());
  return 1;
}

struct Cli {
  exporter::Options o;
  std::vector<std::string> roots, defines;
  std::optional<pp::Target> target;
  std::string prefix, output, depfile_name, dep_target, symbol, glsl, write_index, explain;
  std::string emit = "glsl", banner = "short";
  bool depfile = false, no_banner = false, no_version = false, verify_proof = false, no_item_guards = false;
  const CLI::Option* prefix_given = nullptr;
  std::vector<std::string> args;  // the words after "export", as given: the banner's command line
};

// --explain FILE: the export in FILE made again from its banner's command, run from FILE's
// folder, with the full banner and a line per cell of every function's proof; only the banner is
// printed. Nothing is written but a temporary file, removed.
int explain(const Cli& cli) {
  namespace fs = std::filesystem;
  std::string text;
  if (std::string e = io::read_file(cli.explain, text, io::limits::source); !e.empty()) return fail(cli.explain + ": " + e);
  std::string command;
  bool in = false;
  std::istringstream lines(text);
  for (std::string l; std::getline(lines, l);) {
    const std::string key = "//   command:   ", more = "//              ";
    if (l.compare(0, key.size(), key) == 0) {
      command = l.substr(key.size());
      in = true;
    } else if (in && l.compare(0, more.size(), more) == 0) {
      command += " " + l.substr(more.size());
    } else if (in) {
      break;
    }
  }
  const std::vector<std::string> words = unquoted(command);
  if (words.size() < 2 || words[0] != "shadebook" || words[1] != "export")
    return fail(cli.explain + ": no shadebook export banner with its command (export without --no-banner writes one)");
  std::vector<std::string> args{"export"};
  for (std::size_t i = 2; i < words.size(); ++i) {
    // The banner is the file's, and a file may come from anyone: its command selects, it never
    // writes or runs anything else (what writes is dropped above, these are refused).
    for (const char* never : {"--explain", "--write-index", "--verify-proof"})
      if (words[i] == never || words[i].rfind(std::string(never) + "=", 0) == 0)
        return fail(cli.explain + ": its banner's command holds " + never + ", which --explain does not run");
    bool drop = false;
    for (const auto& p : kPathOptions) {
      const std::string n = p.name;
      if (!p.output) continue;
      if (words[i] == n) drop = true, ++i;
      else if (words[i].compare(0, n.size() + 1, n + "=") == 0) drop = true;
    }
    if (words[i] == "-MD" || words[i] == "--banner" || words[i] == "--no-banner") {
      if (words[i] == "--banner") ++i;
      drop = true;
    }
    if (words[i].compare(0, 9, "--banner=") == 0 || words[i] == "-MT") {
      if (words[i] == "-MT") ++i;
      drop = true;
    }
    if (!drop && i < words.size()) args.push_back(words[i]);
  }
  std::error_code ec;
  const fs::path dir = fs::absolute(cli.explain, ec).parent_path();
  const char* tmpdir = std::getenv("TMPDIR");
  std::string tmp = std::string(tmpdir && *tmpdir ? tmpdir : "/tmp") + "/shadebook-explain.XXXXXX";
  char* tmpl = tmp.data();
  const int fd = ::mkstemp(tmpl);
  if (fd < 0) return fail("cannot make a temporary file for --explain");
  ::close(fd);
  args.insert(args.end(), {"--banner", "cells", "-o", tmpl});
  const fs::path here = fs::current_path(ec);
  fs::current_path(dir, ec);
  int rc = ec ? 1 : Program().run(args);
  fs::current_path(here, ec);
  std::string made;
  if (rc == 0) io::read_file(tmpl, made, io::limits::source);
  ::unlink(tmpl);
  if (rc != 0)
    return fail(cli.explain + ": its banner's command no longer exports from this library (run from " + dir.string() + "): " +
                command);
  std::size_t end = made.find("\n\n");
  std::fwrite(made.data(), 1, end == std::string::npos ? made.size() : end + 1, stdout);
  return 0;
}

int run(Cli& cli) {
  exporter::Options& o = cli.o;
  const std::string &output = cli.output, &depfile_name = cli.depfile_name, &dep_target = cli.dep_target,
                    &emit = cli.emit, &symbol = cli.symbol, &write_index = cli.write_index;
  std::string& glsl = cli.glsl;
  bool depfile = cli.depfile;
  if (!depfile_name.empty()) depfile = true;
  o.target = cli.target;
  if (cli.prefix_given && cli.prefix_given->count() > 0) o.prefix = cli.prefix;
  o.banner = !cli.no_banner;
  o.banner_style = cli.banner == "short"  ? exporter::Options::BannerStyle::brief
                   : cli.banner == "full" ? exporter::Options::BannerStyle::full
                                          : exporter::Options::BannerStyle::cells;
  o.version_line = !cli.no_version;
  o.item_guards = !cli.no_item_guards;
  if (!cli.explain.empty()) return explain(cli);
  if (cli.no_version && !o.target) return usage_error("export", "--no-version is for --target (without one there is no #version anyway)");
  if (!o.shader_model.empty() && o.language != "hlsl") return usage_error("export", "--shader-model is for --lang hlsl");
  if (o.language == "hlsl" && o.target)
    return usage_error("export", "--target names a GLSL version; HLSL takes --shader-model 5.0|6.0");
  if (o.language == "wgsl" && o.target) return usage_error("export", "--target names a GLSL version; WGSL has no versions");
  if (o.language == "wgsl" && !o.guard.empty())
    return usage_error("export", "--guard is GLSL's and HLSL's #ifndef; WGSL has no preprocessor (a module declares each name once)");
  if (o.language == "wgsl" && o.prefix && exporter::wgsl::reserved(*o.prefix))
    return usage_error("export", "--prefix '" + *o.prefix + "' is a WGSL keyword or reserved word: the names made with it (" +
                                     *o.prefix + "lambert) would read as one followed by a name; choose another, such as '" +
                                     *o.prefix + "_'");
  for (const auto& d : cli.defines) {
    auto eq = d.find('=');
    o.defines.emplace_back(d.substr(0, eq), eq == std::string::npos ? "1" : d.substr(eq + 1));
  }
  if (cli.verify_proof && (cli.roots.size() > 1 || (!cli.roots.empty() && !o.proof.empty())))
    return usage_error("export", "--verify-proof takes one proof record (FILE, or --proof FILE), not roots");
  o.roots = cli.roots;
  if (emit == "cpp" && symbol.empty()) return usage_error("export", "--emit cpp needs --symbol NAME");
  if (emit != "cpp" && !symbol.empty()) return usage_error("export", "--symbol is for --emit cpp");
  if (!symbol.empty() && !io::valid_cpp_symbol(symbol)) return usage_error("export", "--symbol '" + symbol + "' is not a C++ name");
  if (depfile && output.empty() && depfile_name.empty()) return usage_error("export", "-MD needs -o FILE or -MF FILE");
  if (depfile && output.empty() && dep_target.empty())
    return usage_error("export", "-MF without -o needs -MT TARGET: the depfile's target is the output, and there is none");
  o.command = banner_command(cli.args, output);
  o.from_shown = shown_path(o.from, output);
  if (!output.empty() && output != "-") o.explain = std::filesystem::path(output).filename().string();

  if (!o.from.empty()) {
    // A shader is read by name, its #includes found beside it: a pipe (/dev/stdin, a process
    // substitution) has neither a folder nor an end that glslang can wait for.
    if (std::string kind = io::not_regular(o.from); !kind.empty() && kind != "a folder")
      return usage_error("export", "--from '" + o.from + "' is " + kind +
                                       ", not a file: export reads the shader by name and finds its #includes beside it; "
                                       "write it to a file first");
    if (std::string why = io::check_input(o.from, io::limits::compiled_shader);
        !why.empty() && why != std::strerror(ENOENT) && why != std::strerror(EISDIR))  // those: export's own words
      return fail("cannot read '" + o.from + "': " + why);
  }
  if (glsl.empty()) glsl = pp::library_glsl_dir();
  std::string err;
  auto lib = exporter::Library::open(glsl, &err);
  if (!lib) return fail(err);

  // The outputs were checked against the inputs given (cli_support); the library's files and the
  // depfile beside the output are inputs and an output too.
  {
    std::vector<std::string> inputs;
    for (const auto& f : lib->files()) inputs.push_back(f->canonical);
    if (!o.from.empty()) inputs.push_back(o.from);
    if (!o.proof.empty() && o.proof != "-") inputs.push_back(o.proof);
    const std::string dep = depfile && depfile_name.empty() && !output.empty() ? output + ".d" : "";
    for (const std::string* out : {&output, &depfile_name, &write_index, &dep}) {
      if (std::string why = io::check_output(*out, {}); !why.empty()) return fail(why);
      if (std::string why = io::check_output(*out, inputs); !why.empty()) {
        std::fprintf(stderr, "shadebook export: error: %s\n", why.c_str());
        return 2;
      }
    }
  }
  if (!write_index.empty()) {
    if (std::string e = exporter::write_index(*lib, write_index); !e.empty()) return fail(e);
    return 0;
  }
  if (cli.verify_proof) {
    std::string path = !cli.roots.empty() ? cli.roots[0] : o.proof.empty() ? exporter::shipped_proof(lib->root()) : o.proof;
    if (path.empty()) return fail("no proof record beside the library (" + lib->root() + "/../harness/export_proof.json)");
    std::string text;
    if (std::string why = io::read_file(path, text, io::limits::proof); !why.empty())
      return fail("cannot read the proof record '" + path + "': " + why);
    auto record = exporter::proof_from_json(text, &err);
    if (!record) {  // a file that is not a record: malformed input, as --proof's (exit 2)
      std::fprintf(stderr, "shadebook export: %s: error: %s\n", path.c_str(), err.c_str());
      return 2;
    }
    const std::vector<std::string> stale = exporter::stale_proofs(*lib, *record);
    for (const auto& s : stale) std::fprintf(stderr, "%s: error: %s\n", path.c_str(), s.c_str());
    if (!stale.empty()) {
      std::fprintf(stderr,
                   "shadebook export: error: the proof record no longer proves %zu exports; regenerate it with\n"
                   "  tools/shadebook check --export --proof-out harness/export_proof.json\n",
                   stale.size());
      return 1;
    }
    std::printf("shadebook export: %s proves the current export of every public function, for every target it claims\n",
                path.c_str());
    return 0;
  }

  // A proof record the user names is read whole first: one that is not a record is an error
  // naming the field, not a banner that says it cannot be read (the shipped one is the build's).
  if (!o.proof.empty() && o.proof != "-") {
    std::string text;
    if (std::string why = io::read_file(o.proof, text, io::limits::proof); !why.empty()) {
      std::fprintf(stderr, "shadebook export: %s: error: cannot read the proof record: %s\n", o.proof.c_str(), why.c_str());
      return 2;
    }
    if (!exporter::proof_from_json(text, &err)) {
      std::fprintf(stderr, "shadebook export: %s: error: %s\n", o.proof.c_str(), err.c_str());
      return 2;
    }
  }
  exporter::Export e = exporter::run(*lib, o);
  for (const auto& d : e.diagnostics) std::fputs(pp::format(d).c_str(), stderr);
  if (e.usage_error) return usage_error("export", "the options above are wrong");
  if (!e.ok) {
    std::fprintf(stderr, "shadebook export: error: nothing written\n");
    return 1;
  }
  const std::string data = emit == "cpp" ? io::cpp_header(e.text, symbol, "shadebook export " + [&] {
    std::string r;
    for (const auto& x : e.selection.roots) r += (r.empty() ? "" : " ") + x;
    return r;
  }()) : e.text;
  if (std::string w = io::write_output(output.empty() ? "-" : output, data, "shadebook export"); !w.empty()) return fail(w);
  if (depfile) {
    std::vector<std::string> deps = e.selection.dependencies;
    for (const auto& f : lib->files())
      if (std::find(deps.begin(), deps.end(), f->canonical) == deps.end()) deps.push_back(f->canonical);
    if (!e.selection.proof_record_file.empty()) deps.push_back(e.selection.proof_record_file);
    const std::string name = !depfile_name.empty() ? depfile_name : output + ".d";
    if (std::string w = io::write_output(name, io::depfile(dep_target.empty() ? output : dep_target, deps), "shadebook export"); !w.empty())
      return fail(w);
  }
  return 0;
}

Runner define(Definition& d) {
  auto cli = std::make_shared<Cli>();
  exporter::Options& o = cli->o;
  d.usage("shadebook export [options] ROOT...\nshadebook export [options] --from SHADER\nshadebook export --verify-proof [FILE]");
  d.description(kDescription);
  d.text("--from", o.from, "SHADER", "export what SHADER uses: its calls and the library names in its own code",
         Complete::file);
  d.texts("-I", o.include_dirs, "DIR", "an include folder for --from, searched before the library's", Complete::dir);
  d.choice("--stage", o.stage, {"vert", "frag", "comp", "geom", "tesc", "tese"},
           "--from's stage (default: its extension; frag when it says none)", "stage", "S");
  d.texts("-D", cli->defines, "NAME[=VALUE]", "a macro written first and used to compile the call graph");
  std::vector<std::pair<std::string, std::optional<pp::Target>>> targets;
  for (pp::Target t : pp::all_targets) targets.emplace_back(std::string(pp::target_name(t)), t);
  d.choice("--target", cli->target, targets,
           "the GLSL the text is for: #version and ES precision as `include --target`\n"
           "writes them, and that GLSL's rules; without it a block without #version to paste\n"
           "into a shader",
           "target", "T");
  d.flag("--no-version", cli->no_version,
         "with --target: that GLSL's rules but no #version or precision lines (for a shader\n"
         "that writes its own; for three.js, --engine three)");
  cli->prefix_given = d.text("--prefix", cli->prefix, "P", "rename sb_ to P and SB_ to P's upper case ('' drops it)");
  d.text("--guard", o.guard, "NAME", "wrap the whole text in #ifndef NAME / #define NAME / #endif as well");
  d.choice("--lang", o.language, exporter::languages(), "the language (default glsl; hlsl: docs/hlsl.md; wgsl: docs/wgsl.md)", "language", "L");
  d.choice("--shader-model", o.shader_model, exporter::hlsl::shader_models(), "hlsl: the shader model, 5.0 (default) or 6.0",
           "shader model", "M");
  d.choice("--emit", cli->emit, {"glsl", "cpp"}, "glsl (default) or cpp: a C++ header holding the text", "--emit kind",
           "glsl|cpp");
  d.text("--symbol", cli->symbol, "NS::NAME", "the C++ name for --emit cpp (may contain '::')");
  d.output(cli->output, "write to FILE, atomically (default: standard output)");
  d.flag("-MD", cli->depfile, "write a Make/Ninja depfile (every file the text depends on, absolute)");
  d.output(cli->depfile_name, "the depfile's name (default: the output's plus .d)", "-MF");
  d.text("-MT", cli->dep_target, "TARGET", "the depfile's target (default: the output)");
  d.text("--proof", o.proof, "FILE", "the proof record (default: the one shipped beside the library; - for none)",
         Complete::file);
  d.flag("--no-banner", cli->no_banner, "leave the banner out (the text then says nothing of its proof)");
  d.choice("--banner", cli->banner, {"short", "full", "cells"},
           "short (default): a line per function with its worst ratio; full: every configuration,\n"
           "seed and driver; cells: full and a line per cell",
           "banner", "short|full|cells");
  d.text("--explain", cli->explain, "FILE", "print the whole proof of the export in FILE (from its banner's command)",
         Complete::file);
  d.choice("--engine", o.engine, exporter::engines(), "the engine that compiles the text: three (three.js; docs/engines.md)",
           "engine", "E");
  d.choice("--material", o.material, exporter::engine_materials("three"),
           "with --engine three: the material kind (default ShaderMaterial)", "material", "M");
  d.text("--three", o.engine_package, "PATH",
         "with --engine three: the three.js package (node_modules/three; default: the one\n"
         "above --from's shader)",
         Complete::dir);
  d.flag("--no-item-guards", cli->no_item_guards,
         "no #ifndef around each function, struct, macro and global (they let exports be\n"
         "pasted together)");
  d.text("--glsl", cli->glsl, "DIR", "the library (default: the installed or source tree's glsl/)", Complete::dir);
  d.output(cli->write_index,
           "record glslang's call graph of every library file and its built-ins per target\n"
           "in FILE (a build step)",
           "--write-index");
  d.flag("--verify-proof", cli->verify_proof,
         "check that the proof record (FILE, --proof FILE, or the shipped one) proves the\n"
         "current export of every public function for every target it claims; exit 1\n"
         "naming those it does not");
  d.positionals("ROOT", cli->roots, Complete::none);
  d.footer(kFooter);
  d.arguments(cli->args);
  return [cli] { return run(*cli); };
}

Registration reg{"export", "engine-ready GLSL: only what the roots reach, renamed, with its proof", define};

}  // namespace
}  // namespace shadebook::cli
