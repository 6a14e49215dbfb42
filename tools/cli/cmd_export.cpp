// shadebook export: engine-ready GLSL from the library: only what the roots reach, under the
// engine's names, with a banner that says what was measured (tools/export does the work).
#include <algorithm>
#include <cerrno>
#include <cstring>
#include <cstdio>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "shadebook/export/export.hpp"
#include "shadebook/export/hlsl.hpp"
#include "shadebook/io/atomic_file.hpp"
#include "shadebook/io/text.hpp"
#include "shadebook/preprocess/preprocess.hpp"

namespace shadebook::cli {
namespace {

constexpr const char* kDescription = R"(Writes one self-contained GLSL text with exactly the library functions the roots reach (every call
resolved to its overload by glslang), the structs, macros and globals they use, each function's
doc comment and its file's header lines, under a banner that says where it came from and what
`shadebook check --export` measured for exactly this text. --lang hlsl writes the same selection as
HLSL, translated from the GLSL (docs/hlsl.md).

ROOT: a function (sb_blinnPhong; every overload), a glob ('sb_quat*'), a signature
('sb_safeNormalize(vec3,vec3)'), a struct or macro (sb_Light, SB_PI), or a library file
(shadebook/lighting/phong.glsl; a bundle file stands for the files it includes).)";

constexpr const char* kFooter = R"(The prefix replaces sb_ literally and SB_ by its upper case: --prefix my_ gives my_blinnPhong,
my_Light and MY_PI; --prefix eng gives engblinnPhong, engLight and ENGPI; --prefix '' drops it.

exit status: 0 written, 1 errors in the roots, the shader or the library (nothing written),
2 usage errors)";

std::string quoted(const std::string& a) {
  if (!a.empty() && a.find_first_of(" \t'\"*?[]()$\\;&|<>") == std::string::npos) return a;
  std::string q = "'";
  for (char c : a) {
    if (c == '\'') q += "'\\''";
    else q += c;
  }
  return q + "'";
}

int fail(const std::string& message) {
  std::fprintf(stderr, "shadebook export: error: %s\n", message.c_str());
  return 1;
}

struct Cli {
  exporter::Options o;
  std::vector<std::string> roots, defines;
  std::optional<pp::Target> target;
  std::string prefix, output, depfile_name, dep_target, symbol, glsl, write_index;
  std::string emit = "glsl";
  bool depfile = false, no_banner = false, no_version = false, verify_proof = false;
  const CLI::Option* prefix_given = nullptr;
  std::vector<std::string> args;  // the words after "export", as given: the banner's command line
};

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
  o.version_line = !cli.no_version;
  if (cli.no_version && !o.target) return usage_error("export", "--no-version is for --target (without one there is no #version anyway)");
  if (!o.shader_model.empty() && o.language != "hlsl") return usage_error("export", "--shader-model is for --lang hlsl");
  if (o.language == "hlsl" && o.target)
    return usage_error("export", "--target names a GLSL version; HLSL takes --shader-model 5.0|6.0");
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
  {
    std::string cmd = "shadebook export";
    for (const auto& a : cli.args) cmd += " " + quoted(a);
    o.command = cmd;
  }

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
         "with --target: that GLSL's rules but no #version or precision lines (for a host\n"
         "that writes them, as three.js does for glslVersion GLSL3)");
  cli->prefix_given = d.text("--prefix", cli->prefix, "P", "rename sb_ to P and SB_ to P's upper case ('' drops it)");
  d.text("--guard", o.guard, "NAME", "wrap the code in #ifndef NAME / #define NAME / #endif");
  d.choice("--lang", o.language, exporter::languages(), "the language (default glsl; hlsl: docs/hlsl.md)", "language", "L");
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
