// shadebook include: flatten a shader's #includes into one driver-legal shader.
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <iostream>
#include <iterator>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "shadebook/io/atomic_file.hpp"
#include "shadebook/io/text.hpp"
#include "shadebook/preprocess/preprocess.hpp"

namespace shadebook::cli {
namespace {

struct Cli {
  pp::Options options;
  std::vector<std::string> inputs;
  std::string output;  // empty: stdout
  std::string map_file;
  bool depfile = false;
  std::string depfile_name, dep_target;
  std::string out_dir;
  bool emit_cpp = false;
  std::string symbol;
  std::vector<std::string> defines;  // -D NAME[=VALUE], checked after parsing
};

bool valid_identifier(std::string_view s) {
  if (s.empty()) return false;
  if (!(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

// Checks across options, once they are parsed; returns an exit status when they end the run.
std::optional<int> check(Cli& cli) {
  for (const std::string& v : cli.defines) {
    auto eq = v.find('=');
    std::string name = v.substr(0, eq);
    if (!valid_identifier(name)) return usage_error("include", "-D " + v + ": '" + name + "' is not a macro name");
    if (name.compare(0, 3, "GL_") == 0 || name.find("__") != std::string::npos)
      return usage_error("include", "-D " + name + ": names with GL_ or __ are reserved in GLSL");
    cli.options.defines.emplace_back(name, eq == std::string::npos ? "1" : v.substr(eq + 1));
  }
  if (!cli.symbol.empty() && !io::valid_cpp_symbol(cli.symbol))
    return usage_error("include", "--symbol '" + cli.symbol + "' is not a C++ name");
  if (!cli.depfile_name.empty()) cli.depfile = true;
  if (cli.inputs.empty()) return usage_error("include", "no input file (give FILE, or - for standard input)");
  if (cli.out_dir.empty() && cli.inputs.size() > 1) return usage_error("include", "several inputs need --out-dir DIR");
  if (!cli.out_dir.empty() && !cli.output.empty()) return usage_error("include", "-o and --out-dir exclude each other");
  if (!cli.out_dir.empty() && !cli.map_file.empty()) return usage_error("include", "--map takes one input, not --out-dir");
  if (!cli.out_dir.empty() && !cli.depfile_name.empty())
    return usage_error("include", "-MF names one depfile; with --out-dir use -MD (one OUT.d beside each output)");
  if (cli.depfile && cli.out_dir.empty() && cli.output.empty() && cli.depfile_name.empty())
    return usage_error("include", "-MD needs -o FILE or -MF FILE");
  if (cli.depfile && cli.out_dir.empty() && cli.output.empty() && cli.dep_target.empty())
    return usage_error("include", "-MF without -o needs -MT TARGET: the depfile's target is the output, and there is none");
  if (cli.emit_cpp && cli.symbol.empty()) return usage_error("include", "--emit cpp needs --symbol NAME");
  if (!cli.emit_cpp && !cli.symbol.empty()) return usage_error("include", "--symbol is for --emit cpp");
  if (!cli.out_dir.empty())
    for (const auto& in : cli.inputs)
      if (in == "-") return usage_error("include", "standard input cannot be used with --out-dir");
  return std::nullopt;
}

// Where --out-dir puts one input: the same relative path under DIR.
std::optional<std::string> relative_output(const std::string& input) {
  std::string rel = input;
  if (!rel.empty() && rel[0] == '/') {
    char buf[4096];
    std::string cwd = ::getcwd(buf, sizeof buf) != nullptr ? buf : "";
    if (!cwd.empty() && rel.compare(0, cwd.size() + 1, cwd + "/") == 0) rel = rel.substr(cwd.size() + 1);
    else rel = rel.substr(rel.find_last_of('/') + 1);
  }
  std::vector<std::string> parts;
  std::size_t i = 0;
  while (i <= rel.size()) {
    std::size_t j = rel.find('/', i);
    if (j == std::string::npos) j = rel.size();
    std::string p = rel.substr(i, j - i);
    if (p == "..") {
      if (parts.empty()) return std::nullopt;
      parts.pop_back();
    } else if (!p.empty() && p != ".") {
      parts.push_back(p);
    }
    i = j + 1;
  }
  std::string out;
  for (const auto& p : parts) out += (out.empty() ? "" : "/") + p;
  return out;
}

int fail(const std::string& message) {
  std::fprintf(stderr, "shadebook include: error: %s\n", message.c_str());
  return 1;
}

// Flatten one input and write it (and its depfile and map); returns the exit status.
int one(pp::Preprocessor& pre, const Cli& cli, const std::string& input, const std::string& output,
        const std::string& depfile_name) {
  pp::Result r;
  if (input == "-") {
    std::string text;
    if (std::string why = io::read_file("/dev/stdin", text, io::limits::source_stream); !why.empty())
      return fail("cannot read standard input: " + why);
    r = pre.run_text(text, "<stdin>", ".");
  } else {
    r = pre.run(input);
  }
  if (!r.ok) return 1;
  const std::string shown = output.empty() ? "-" : output;
  // No output may replace a file the shader includes (the operands were checked before the run).
  for (const std::string* out : {&shown, &cli.map_file, cli.depfile ? &depfile_name : nullptr})
    if (out)
      if (std::string why = io::check_output(*out, r.dependencies); !why.empty()) {
        std::fprintf(stderr, "shadebook include: error: %s\n", why.c_str());
        return io::check_output(*out, {}).empty() ? 2 : 1;
      }
  const std::string data = cli.emit_cpp ? io::cpp_header(r.text, cli.symbol, "shadebook include from " + input) : r.text;
  if (auto err = io::write_output(shown, data, "shadebook include"); !err.empty()) return fail(err);
  if (!cli.map_file.empty())
    if (auto err = io::write_output(cli.map_file, r.map.to_json(), "shadebook include"); !err.empty()) return fail(err);
  if (cli.depfile) {
    std::string target = !cli.dep_target.empty() ? cli.dep_target : output;
    if (auto err = io::write_output(depfile_name, io::depfile(target, r.dependencies), "shadebook include"); !err.empty())
      return fail(err);
  }
  return 0;
}

int run(Cli cli) {
  if (auto status = check(cli)) return *status;
  if (std::string lib = pp::library_glsl_dir(); !lib.empty()) cli.options.include_dirs.push_back(lib);
  pp::FileSystemHost host;
  host.print_to = stderr;
  pp::Preprocessor pre(host, cli.options);
  if (cli.out_dir.empty()) {
    const std::string depname = !cli.depfile_name.empty() ? cli.depfile_name : cli.output + ".d";
    return one(pre, cli, cli.inputs[0], cli.output, depname);
  }
  int status = 0;
  for (const auto& in : cli.inputs) {
    auto rel = relative_output(in);
    if (!rel || rel->empty()) {
      status = std::max(status, fail("'" + in + "' leads outside the working folder; cannot place it under --out-dir"));
      continue;
    }
    std::string out = cli.out_dir + "/" + *rel;
    if (cli.emit_cpp) out += ".hpp";
    if (std::string err = io::make_output_dir(io::parent_folder(out), "shadebook include"); !err.empty()) {
      status = std::max(status, fail(err));
      continue;
    }
    status = std::max(status, one(pre, cli, in, out, out + ".d"));
  }
  return status;
}

Runner define(Definition& d) {
  auto cli = std::make_shared<Cli>();
  pp::Options& o = cli->options;
  d.usage("shadebook include [options] FILE|-\nshadebook include [options] --out-dir DIR FILE...");
  d.description(
      "Flattens FILE and everything it #includes into one shader that any GL driver accepts.\n"
      "The library's glsl/ folder is always an include root: #include \"shadebook/lighting/phong.glsl\".");
  d.texts("-I", o.include_dirs, "DIR", "add an include root (searched in order, before the library's)", Complete::dir);
  d.texts("-D", cli->defines, "NAME[=VALUE]", "add '#define NAME VALUE' after #version (VALUE defaults to 1)");
  std::vector<std::pair<std::string, std::optional<pp::Target>>> targets;
  for (pp::Target t : pp::all_targets) targets.emplace_back(std::string(pp::target_name(t)), t);
  d.choice("--target", o.target, targets,
           "gl110|gl120|gl330|gl450|es100|es300|vk450: set #version (or check the\n"
           "file's) and add what the target needs (ES: a default float precision)",
           "target", "T");
  d.choice("--lines", o.lines,
           {{"numeric", pp::LineMode::numeric}, {"google", pp::LineMode::google}, {"none", pp::LineMode::none}},
           "numeric (default): '#line N S' plus a table of source numbers;\n"
           "google: '#line N \"file\"' (GL_GOOGLE_cpp_style_line_directive, for glslang);\n"
           "none: no #line directives",
           "--lines mode", "MODE");
  d.output(cli->map_file, "write the source table and the per-line map as JSON", "--map", "FILE.json");
  d.output(cli->output, "write the result to FILE (atomically; default: standard output)");
  d.flag("-MD", cli->depfile, "write a Make/Ninja depfile listing every file read");
  d.output(cli->depfile_name, "the depfile's name (default: the output's name plus .d)", "-MF");
  d.text("-MT", cli->dep_target, "TARGET", "the depfile's target (default: the output's name)");
  d.text("--out-dir", cli->out_dir, "DIR", "flatten every FILE to the same relative path under DIR, in one process",
         Complete::dir);
  d.choice("--emit", cli->emit_cpp, {{"glsl", false}, {"cpp", true}},
           "cpp: a C++ header holding the shader as a constexpr std::string_view", "--emit kind", "glsl|cpp");
  d.text("--symbol", cli->symbol, "NAME", "the C++ name for --emit cpp (may contain '::')");
  d.number("--max-output", o.max_output, 1, UINT64_MAX, "BYTES", "stop when the output would exceed BYTES (default 64 MiB)");
  d.positionals("FILE", cli->inputs);
  d.footer("exit status: 0 written, 1 errors in the input (nothing written), 2 usage errors");
  return [cli] { return run(*cli); };
}

Registration reg{"include", "flatten a shader's #includes into one driver-legal shader", define};

}  // namespace
}  // namespace shadebook::cli
