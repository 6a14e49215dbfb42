// shadebook export: engine-ready GLSL from the library: only what the roots reach, under the
// engine's names, with a banner that says what was measured (tools/export does the work).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "command.hpp"
#include "shadebook/export/export.hpp"
#include "shadebook/export/hlsl.hpp"
#include "shadebook/io/atomic_file.hpp"
#include "shadebook/io/text.hpp"
#include "shadebook/preprocess/preprocess.hpp"

namespace shadebook::cli {
namespace {

constexpr const char* kUsage = R"(usage: shadebook export [options] ROOT...
       shadebook export [options] --from SHADER

Writes one self-contained GLSL text with exactly the library functions the roots reach (every call
resolved to its overload by glslang), the structs, macros and globals they use, each function's
doc comment and its file's header lines, under a banner that says where it came from and what
`shadebook check --export` measured for exactly this text. --lang hlsl writes the same selection as
HLSL, translated from the GLSL (docs/hlsl.md).

ROOT: a function (sb_blinnPhong; every overload), a glob ('sb_quat*'), a signature
('sb_safeNormalize(vec3,vec3)'), a struct or macro (sb_Light, SB_PI), or a library file
(shadebook/lighting/phong.glsl; a bundle file stands for the files it includes).
)";

constexpr const char* kFooter = R"(
The prefix replaces sb_ literally and SB_ by its upper case: --prefix my_ gives my_blinnPhong,
my_Light and MY_PI; --prefix eng gives engblinnPhong, engLight and ENGPI; --prefix '' drops it.

exit status: 0 written, 1 errors in the roots, the shader or the library (nothing written),
2 usage errors
)";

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

}  // namespace

int run_export(Args args) {
  exporter::Options o;
  std::vector<std::string> roots, defines;
  std::string target, output, depfile_name, dep_target, emit = "glsl", symbol, glsl, write_index;
  std::optional<std::string> prefix, verify_proof;
  bool depfile = false, no_banner = false;

  CLI::App app{kUsage, "shadebook export"};
  app.footer(kFooter);
  app.get_formatter()->column_width(26);
  app.add_option("ROOT", roots, "what to export (see above)");
  app.add_option("--from", o.from, "export what SHADER uses: its calls and the library names in its own code")
      ->type_name("SHADER");
  app.add_option("-I", o.include_dirs, "an include folder for --from, searched before the library's")->type_name("DIR");
  app.add_option("--stage", o.stage, "--from's stage: vert frag comp geom tesc tese (default: its extension)");
  app.add_option("-D", defines, "a macro for the text and for compiling it: NAME[=VALUE]")->type_name("NAME[=VALUE]");
  app.add_option("--target", target,
                 "gl110 gl120 gl330 gl450 es100 es300 vk450: #version and ES precision as `include --target` "
                 "writes them, and that GLSL's rules; without it a block without #version to paste into a shader");
  app.add_option("--prefix", prefix, "rename sb_ to P and SB_ to P's upper case ('' drops it)")->type_name("P");
  app.add_option("--guard", o.guard, "wrap the code in #ifndef NAME / #define NAME / #endif")->type_name("NAME");
  app.add_option("--lang", o.language, "the language: glsl (default) or hlsl (docs/hlsl.md)");
  app.add_option("--shader-model", o.shader_model, "hlsl: the shader model, 5.0 (default) or 6.0")->type_name("M");
  app.add_option("--emit", emit, "glsl (default) or cpp: a C++ header holding the text")->check(CLI::IsMember({"glsl", "cpp"}));
  app.add_option("--symbol", symbol, "the C++ name for --emit cpp (may contain '::')")->type_name("NS::NAME");
  app.add_option("-o", output, "write to FILE, atomically (default: standard output)")->type_name("FILE");
  app.add_flag("--MD", depfile, "write a Make/Ninja depfile (also spelt -MD)");
  app.add_option("--MF", depfile_name, "the depfile's name (default: the output's plus .d; also -MF)")->type_name("FILE");
  app.add_option("--MT", dep_target, "the depfile's target (default: the output; also -MT)")->type_name("TARGET");
  app.add_option("--proof", o.proof, "the proof record (default: the one shipped beside the library; - for none)")
      ->type_name("FILE");
  app.add_flag("--no-banner", no_banner, "leave the banner out (the text then says nothing of its proof)");
  app.add_option("--glsl", glsl, "the library (default: the installed or source tree's glsl/)")->type_name("DIR");
  app.add_option("--write-index", write_index,
                 "record glslang's call graph of every library file and its built-ins per target in FILE (a build step)")
      ->type_name("FILE");
  app.add_option("--verify-proof", verify_proof,
                 "check that the proof record (FILE, or the shipped one) proves the current export of every public "
                 "function for every target it claims; exit 1 naming those it does not")
      ->type_name("[FILE]")
      ->expected(0, 1);

  // Make's spellings of the depfile options, as `include` takes them.
  std::vector<std::string> argv;
  for (const auto& a : args) {
    if (a == "-MD" || a == "-MF" || a == "-MT") argv.push_back("-" + a);
    else argv.push_back(a);
  }
  std::reverse(argv.begin(), argv.end());  // CLI11 takes them last first
  try {
    app.parse(argv);
  } catch (const CLI::CallForHelp&) {
    std::fputs(app.help().c_str(), stdout);
    return 0;
  } catch (const CLI::ParseError& e) {
    return usage_error("export", e.what());
  }
  if (!depfile_name.empty()) depfile = true;
  {
    const auto langs = exporter::languages();
    if (std::find(langs.begin(), langs.end(), o.language) == langs.end()) {
      std::string have;
      for (const auto& l : langs) have += (have.empty() ? "" : ", ") + l;
      return usage_error("export", "unknown language '" + o.language + "' (" + have + ")");
    }
  }
  if (!o.shader_model.empty() && o.language != "hlsl")
    return usage_error("export", "--shader-model is for --lang hlsl");
  if (o.language == "hlsl") {
    const auto& models = exporter::hlsl::shader_models();
    if (!o.shader_model.empty() && std::find(models.begin(), models.end(), o.shader_model) == models.end())
      return usage_error("export", "unknown shader model '" + o.shader_model + "' (5.0, 6.0)");
    if (!target.empty())
      return usage_error("export", "--target names a GLSL version; HLSL takes --shader-model 5.0|6.0");
  }
  if (!target.empty()) {
    o.target = pp::parse_target(target);
    if (!o.target) return usage_error("export", "unknown target '" + target + "' (gl110 gl120 gl330 gl450 es100 es300 vk450)");
  }
  o.prefix = prefix;
  o.banner = !no_banner;
  for (const auto& d : defines) {
    auto eq = d.find('=');
    o.defines.emplace_back(d.substr(0, eq), eq == std::string::npos ? "1" : d.substr(eq + 1));
  }
  o.roots = roots;
  if (emit == "cpp" && symbol.empty()) return usage_error("export", "--emit cpp needs --symbol NAME");
  if (emit != "cpp" && !symbol.empty()) return usage_error("export", "--symbol is for --emit cpp");
  if (!symbol.empty() && !io::valid_cpp_symbol(symbol)) return usage_error("export", "--symbol '" + symbol + "' is not a C++ name");
  if (depfile && output.empty() && depfile_name.empty()) return usage_error("export", "-MD needs -o FILE or -MF FILE");
  {
    std::string cmd = "shadebook export";
    for (const auto& a : args) cmd += " " + quoted(a);
    o.command = cmd;
  }

  if (glsl.empty()) glsl = pp::library_glsl_dir();
  std::string err;
  auto lib = exporter::Library::open(glsl, &err);
  if (!lib) return fail(err);

  if (!write_index.empty()) {
    if (std::string e = exporter::write_index(*lib, write_index); !e.empty()) return fail(e);
    return 0;
  }
  if (verify_proof) {
    std::string path = verify_proof->empty() ? exporter::shipped_proof(lib->root()) : *verify_proof;
    if (path.empty()) return fail("no proof record beside the library (" + lib->root() + "/../harness/export_proof.json)");
    std::ifstream in(path, std::ios::binary);
    if (!in) return fail("cannot read the proof record '" + path + "'");
    std::stringstream ss;
    ss << in.rdbuf();
    auto record = exporter::proof_from_json(ss.str(), &err);
    if (!record) return fail(path + ": " + err);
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
  if (std::string w = io::atomic_write(output.empty() ? "-" : output, data); !w.empty()) return fail(w);
  if (depfile) {
    std::vector<std::string> deps = e.selection.dependencies;
    for (const auto& f : lib->files())
      if (std::find(deps.begin(), deps.end(), f->canonical) == deps.end()) deps.push_back(f->canonical);
    if (!e.selection.proof_record.empty()) deps.push_back(e.selection.proof_record);
    const std::string name = !depfile_name.empty() ? depfile_name : output + ".d";
    if (std::string w = io::atomic_write(name, io::depfile(dep_target.empty() ? output : dep_target, deps)); !w.empty())
      return fail(w);
  }
  return 0;
}

namespace {
Registration reg{"export", "engine-ready GLSL: only what the roots reach, renamed, with its proof", run_export};
}

}  // namespace shadebook::cli
