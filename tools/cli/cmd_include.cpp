// shadebook include: flatten a shader's #includes into one driver-legal shader.
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <iostream>
#include <iterator>
#include <optional>
#include <string>
#include <vector>

#include "command.hpp"
#include "shadebook/io/atomic_file.hpp"
#include "shadebook/io/text.hpp"
#include "shadebook/preprocess/preprocess.hpp"

namespace shadebook::cli {
namespace {

constexpr const char* kHelp = R"(usage: shadebook include [options] FILE|-
       shadebook include [options] --out-dir DIR FILE...

Flattens FILE and everything it #includes into one shader that any GL driver accepts.
The library's glsl/ folder is always an include root: #include "shadebook/lighting/phong.glsl".

options:
  -I DIR               add an include root (searched in order, before the library's)
  -D NAME[=VALUE]      add '#define NAME VALUE' after #version (VALUE defaults to 1)
  --target T           gl110|gl120|gl330|gl450|es100|es300|vk450: set #version (or check the
                       file's) and add what the target needs (ES: a default float precision)
  --lines MODE         numeric (default): '#line N S' plus a table of source numbers;
                       google: '#line N "file"' (GL_GOOGLE_cpp_style_line_directive, for glslang);
                       none: no #line directives
  --map FILE.json      write the source table and the per-line map as JSON
  -o FILE              write the result to FILE (atomically; default: standard output)
  -MD                  write a Make/Ninja depfile listing every file read
  -MF FILE             the depfile's name (default: the output's name plus .d)
  -MT TARGET           the depfile's target (default: the output's name)
  --out-dir DIR        flatten every FILE to the same relative path under DIR, in one process
  --emit glsl|cpp      cpp: a C++ header holding the shader as a constexpr std::string_view
  --symbol NAME        the C++ name for --emit cpp (may contain '::')
  --max-output BYTES   stop when the output would exceed BYTES (default 64 MiB)
  -h, --help           this text

exit status: 0 written, 1 errors in the input (nothing written), 2 usage errors
)";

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
};

bool valid_identifier(std::string_view s) {
  if (s.empty()) return false;
  if (!(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

// Parses the arguments; returns an exit status when parsing ends the run (usage error, help).
std::optional<int> parse(Args args, Cli& cli) {
  auto value = [&](std::size_t& i, std::string_view opt, std::string& out) -> bool {
    if (i + 1 >= args.size()) return false;
    out = args[++i];
    (void)opt;
    return true;
  };
  bool only_files = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    std::string v;
    auto need = [&](std::string_view opt) -> std::optional<int> {
      if (!value(i, opt, v)) return usage_error("include", std::string(opt) + " needs a value");
      return std::nullopt;
    };
    if (only_files || a == "-" || a.empty() || a[0] != '-') {
      cli.inputs.push_back(a);
    } else if (a == "--") {
      only_files = true;
    } else if (a == "-h" || a == "--help") {
      std::fputs(kHelp, stdout);
      return 0;
    } else if (a == "-I" || (a.size() > 2 && a.compare(0, 2, "-I") == 0)) {
      if (a == "-I") {
        if (auto r = need("-I")) return r;
      } else {
        v = a.substr(2);
      }
      cli.options.include_dirs.push_back(v);
    } else if (a == "-D" || (a.size() > 2 && a.compare(0, 2, "-D") == 0)) {
      if (a == "-D") {
        if (auto r = need("-D")) return r;
      } else {
        v = a.substr(2);
      }
      auto eq = v.find('=');
      std::string name = v.substr(0, eq);
      if (!valid_identifier(name)) return usage_error("include", "-D " + v + ": '" + name + "' is not a macro name");
      if (name.compare(0, 3, "GL_") == 0 || name.find("__") != std::string::npos)
        return usage_error("include", "-D " + name + ": names with GL_ or __ are reserved in GLSL");
      cli.options.defines.emplace_back(name, eq == std::string::npos ? "1" : v.substr(eq + 1));
    } else if (a == "--target") {
      if (auto r = need(a)) return r;
      auto t = pp::parse_target(v);
      if (!t) return usage_error("include", "unknown target '" + v + "' (gl110 gl120 gl330 gl450 es100 es300 vk450)");
      cli.options.target = t;
    } else if (a == "--lines") {
      if (auto r = need(a)) return r;
      if (v == "numeric") cli.options.lines = pp::LineMode::numeric;
      else if (v == "google") cli.options.lines = pp::LineMode::google;
      else if (v == "none") cli.options.lines = pp::LineMode::none;
      else return usage_error("include", "unknown --lines mode '" + v + "' (numeric, google, none)");
    } else if (a == "--map") {
      if (auto r = need(a)) return r;
      cli.map_file = v;
    } else if (a == "-o") {
      if (auto r = need(a)) return r;
      cli.output = v;
    } else if (a == "-MD") {
      cli.depfile = true;
    } else if (a == "-MF") {
      if (auto r = need(a)) return r;
      cli.depfile_name = v;
      cli.depfile = true;
    } else if (a == "-MT") {
      if (auto r = need(a)) return r;
      cli.dep_target = v;
    } else if (a == "--out-dir") {
      if (auto r = need(a)) return r;
      cli.out_dir = v;
    } else if (a == "--emit") {
      if (auto r = need(a)) return r;
      if (v == "cpp") cli.emit_cpp = true;
      else if (v != "glsl") return usage_error("include", "unknown --emit kind '" + v + "' (glsl, cpp)");
    } else if (a == "--symbol") {
      if (auto r = need(a)) return r;
      if (!io::valid_cpp_symbol(v)) return usage_error("include", "--symbol '" + v + "' is not a C++ name");
      cli.symbol = v;
    } else if (a == "--max-output") {
      if (auto r = need(a)) return r;
      char* end = nullptr;
      unsigned long long n = std::strtoull(v.c_str(), &end, 10);
      if (v.empty() || *end != '\0' || n == 0) return usage_error("include", "--max-output needs a positive number of bytes");
      cli.options.max_output = static_cast<std::size_t>(n);
    } else {
      return usage_error("include", "unknown option '" + a + "'");
    }
  }
  if (cli.inputs.empty()) return usage_error("include", "no input file (give FILE, or - for standard input)");
  if (cli.out_dir.empty() && cli.inputs.size() > 1) return usage_error("include", "several inputs need --out-dir DIR");
  if (!cli.out_dir.empty() && !cli.output.empty()) return usage_error("include", "-o and --out-dir exclude each other");
  if (!cli.out_dir.empty() && !cli.map_file.empty()) return usage_error("include", "--map takes one input, not --out-dir");
  if (!cli.out_dir.empty() && !cli.depfile_name.empty())
    return usage_error("include", "-MF names one depfile; with --out-dir use -MD (one OUT.d beside each output)");
  if (cli.depfile && cli.out_dir.empty() && cli.output.empty() && cli.depfile_name.empty())
    return usage_error("include", "-MD needs -o FILE or -MF FILE");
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
    std::string text((std::istreambuf_iterator<char>(std::cin)), std::istreambuf_iterator<char>());
    r = pre.run_text(text, "<stdin>", ".");
  } else {
    r = pre.run(input);
  }
  if (!r.ok) return 1;
  const std::string shown = output.empty() ? "-" : output;
  const std::string data = cli.emit_cpp ? io::cpp_header(r.text, cli.symbol, "shadebook include from " + input) : r.text;
  if (auto err = io::atomic_write(shown, data); !err.empty()) return fail(err);
  if (!cli.map_file.empty())
    if (auto err = io::atomic_write(cli.map_file, r.map.to_json()); !err.empty()) return fail(err);
  if (cli.depfile) {
    std::string target = !cli.dep_target.empty() ? cli.dep_target : output;
    if (auto err = io::atomic_write(depfile_name, io::depfile(target, r.dependencies)); !err.empty())
      return fail(err);
  }
  return 0;
}

int run(Args args) {
  Cli cli;
  if (auto status = parse(args, cli)) return *status;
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
    if (std::string err = io::make_dirs(out.substr(0, out.find_last_of('/'))); !err.empty()) {
      status = std::max(status, fail(err));
      continue;
    }
    status = std::max(status, one(pre, cli, in, out, out + ".d"));
  }
  return status;
}

Registration reg{"include", "flatten a shader's #includes into one driver-legal shader", run};

}  // namespace
}  // namespace shadebook::cli
