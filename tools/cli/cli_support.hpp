// tools/cli/cli_support.hpp: how every shadebook command declares its command line.
//
// All commands parse their arguments with CLI11 (Debian's libcli11-dev) through this one layer,
// so that every command accepts the same conventions: `--opt=value` and `--opt value`, `-j4` and
// `-j 4`, `--` to end the options, a mistyped option answered with the nearest one ("did you mean
// '--targets'?"), exit status 2 for every usage error, help in one layout, and bash completion
// generated from the same definitions (`shadebook completion bash`).
//
// THE PATTERN, for a new command (an `export` command, `docs`, `report merge`) or a new option
// (`check --backend webgl|vulkan`, `check --shard K/N`):
//
//   // tools/cli/cmd_export.cpp
//   #include "cli_support.hpp"
//   namespace shadebook::cli {
//   namespace {
//   struct Options {                       // what the command line sets, with its defaults
//     std::vector<pp::Target> targets;
//     std::string language = "hlsl", output;
//     std::vector<std::string> files;
//   };
//   int run(const Options& o) {            // 0 done, 1 findings or errors, 2 usage errors:
//     if (o.files.empty()) return usage_error("export", "no input file");   // checks across options
//     ...
//   }
//   Runner define(Definition& d) {         // declares the options; nothing is parsed or run here
//     auto o = std::make_shared<Options>();
//     d.usage("shadebook export [options] FILE...");
//     d.description("Writes ...");
//     d.targets("--targets", o->targets, "T,...", "among gl110 ... (default: every target it claims)");
//     d.choice("--language", o->language, {"hlsl", "msl", "glsl"}, "the language to write");
//     d.output(o->output, "write to FILE, atomically (default: standard output)");
//     d.positionals("FILE", o->files);
//     d.footer("exit status: 0 written, 1 errors in the input, 2 usage errors");
//     return [o] { return run(*o); };
//   }
//   Registration reg{"export", "one-line summary for 'shadebook --help'", define};
//   }  // namespace
//   }  // namespace shadebook::cli
//
// and add the file to tools/cli/CMakeLists.txt. A command with subcommands (`report merge`,
// `bench check`) declares each with d.subcommand("merge", "summary", define_merge); a new value of
// an enumerated option (`--backend webgl`) is one more entry in its choice() list, and help, the
// error for an unknown value and bash completion follow from it. Prefer the kinds below over raw
// CLI11 calls (d.app() is there for what they do not cover) so every command keeps the same
// behaviour:
//
//   flag        --strict                    bool, no value
//   text        --glsl DIR                  one string (the last occurrence wins)
//   texts       -I DIR, --filter GLOB       repeatable: every occurrence appended
//   output      -o FILE                     a file written (completion: files)
//   choice      --format text|json          one of a fixed set; the error lists the set
//   list        --stages frag,vert          comma- or space-separated, repeatable, each from a set
//   targets     --targets gl330,es300       list() over the preprocessor's target names
//   number      --samples N                 an integer in [lo, hi] (hex with 0x allowed)
//   jobs        -j N, --jobs N              number() named -j/--jobs
//   positionals FILE...                     the operands (completion: files)
//   arguments                               the words after the command path, as given (a banner
//                                           that quotes the command line)
//
// Names: "-o" (short), "--format" (long), "-j,--jobs" (both), and multi-letter single-dash names
// as compilers spell them ("-MD", "-MF"): declared as such, they are accepted exactly as written.
// Help text: `help` is one option's text; a '\n' in it starts a continuation line, aligned.
// Values are checked while parsing: a bad one is a usage error naming the option and the value.
// `--opt=` is the empty value (as `--opt ''` is), never the next word.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "command.hpp"
#include "shadebook/cache/cache.hpp"
#include "shadebook/preprocess/preprocess.hpp"

namespace shadebook::cli {

// How bash completes an option's value (or the operands).
enum class Complete { none, file, dir, words, list };

// What the layer keeps about one option: its name as help shows it, its value's completion.
struct OptionInfo {
  std::string shown;                 // "-j, --jobs N", "--targets LIST|all|auto"
  std::vector<std::string> names;    // as a user types them: "-j", "--jobs", "-MD"
  Complete complete = Complete::none;
  std::vector<std::string> values;   // Complete::words and list: the allowed values
  bool takes_value = true;
};

class Program;

// One command (or subcommand) being declared; see the pattern above.
class Definition {
 public:
  Definition(Program& program, CLI::App& app, std::string path);

  Definition& usage(std::string text);        // "shadebook include [options] FILE|-"; more lines after '\n'
  Definition& description(std::string text);  // the paragraph after the usage
  Definition& footer(std::string text);       // "exit status: ..."
  // The word help and errors use for this command's subcommands ("benchmark" for bench).
  Definition& subcommand_noun(std::string noun);

  CLI::Option* flag(const std::string& names, bool& into, const std::string& help);
  CLI::Option* text(const std::string& names, std::string& into, const std::string& metavar, const std::string& help,
                    Complete complete = Complete::none);
  CLI::Option* texts(const std::string& names, std::vector<std::string>& into, const std::string& metavar,
                     const std::string& help, Complete complete = Complete::none);
  // An output: before the command runs, each one given is checked (io::check_output against every
  // input the command was given: operands and file options), so that nothing is written when any
  // output cannot be; metavar "DIR" is a folder.
  CLI::Option* output(std::string& into, const std::string& help, const std::string& names = "-o",
                      const std::string& metavar = "FILE");
  // One of `values`; an unknown value: "unknown NOUN 'x' (a, b, c)" (NOUN: the option's name).
  CLI::Option* choice(const std::string& names, std::string& into, std::vector<std::string> values,
                      const std::string& help, const std::string& noun = "", const std::string& metavar = "");
  template <class E>
  CLI::Option* choice(const std::string& names, E& into, std::vector<std::pair<std::string, E>> values,
                      const std::string& help, const std::string& noun = "", const std::string& metavar = "") {
    std::vector<std::string> words;
    for (const auto& v : values) words.push_back(v.first);
    return choice_impl(names, words, help, noun, metavar, [&into, values](const std::string& w) {
      for (const auto& v : values)
        if (v.first == w) into = v.second;
    });
  }
  // A list: comma- or space-separated words, each from `values`; occurrences add up; duplicates
  // are dropped. An empty list is an error.
  CLI::Option* list(const std::string& names, std::vector<std::string>& into, std::vector<std::string> values,
                    const std::string& metavar, const std::string& help, const std::string& noun = "");
  CLI::Option* targets(const std::string& names, std::vector<pp::Target>& into, const std::string& metavar,
                       const std::string& help);
  // An integer from lo to hi (decimal, or hex with 0x). `what`, when given, words the error:
  // "-j 0: the number of threads must be 1 to 1024"; else "--samples takes a number from 0 to N, not 'x'".
  CLI::Option* number(const std::string& names, std::uint64_t& into, std::uint64_t lo, std::uint64_t hi,
                      const std::string& metavar, const std::string& help, const std::string& what = "");
  template <class T>
  CLI::Option* number(const std::string& names, T& into, std::uint64_t lo, std::uint64_t hi, const std::string& metavar,
                      const std::string& help, const std::string& what = "") {
    return number_impl(names, lo, hi, metavar, help, what, [&into](std::uint64_t v) { into = static_cast<T>(v); });
  }
  template <class T>
  CLI::Option* jobs(T& into, std::uint64_t lo, std::uint64_t hi, const std::string& help, const std::string& what) {
    return number("-j,--jobs", into, lo, hi, "N", help, what);
  }
  CLI::Option* positionals(const std::string& name, std::vector<std::string>& into, Complete complete = Complete::file);
  // The command's words after its path, exactly as given ("--prefix=my_ sb_lambert"), set before it runs.
  void arguments(std::vector<std::string>& into);

  // A subcommand ("bench check"), declared by its own define function.
  using Define = Runner (*)(Definition&);
  void subcommand(const std::string& name, const std::string& summary, Define define);

  CLI::App& app() { return app_; }

 private:
  CLI::Option* add(const std::string& names, const std::string& metavar, const std::string& help, bool takes_value,
                   const std::function<void(const std::string&)>& set, Complete complete,
                   std::vector<std::string> values = {}, bool repeat = false);
  CLI::Option* choice_impl(const std::string& names, const std::vector<std::string>& values, const std::string& help,
                           const std::string& noun, const std::string& metavar,
                           std::function<void(const std::string&)> set);
  CLI::Option* number_impl(const std::string& names, std::uint64_t lo, std::uint64_t hi, const std::string& metavar,
                           const std::string& help, const std::string& what, std::function<void(std::uint64_t)> set);
  Program& program_;
  CLI::App& app_;
  std::string path_;  // "include", "bench check"
};

// The whole command line: every registered command declared on one CLI11 App tree.
class Program {
 public:
  Program();
  // Parses `args` (after the program name), runs the command; returns the exit status.
  int run(std::vector<std::string> args);
  // The bash completion script for every command, option and enumerated value.
  std::string bash_completion();
  // The help of a command path ("" for the program, "bench check").
  std::string help(const std::string& path);

  struct Node {
    CLI::App* app = nullptr;
    std::string path, summary, usage, description, footer, noun = "command";
    std::vector<std::string> subcommands;
    Runner runner;
    std::vector<std::pair<const CLI::Option*, OptionInfo>> options;  // in declaration order
    std::string operands;  // the positional's name, "" when the command takes none
    Complete operand_complete = Complete::none;
    std::map<std::string, std::string> aliases;  // "-MD" -> "--MD"
    std::vector<std::string>* arguments = nullptr;  // Definition::arguments
    Definition::Define pending = nullptr;  // a command whose options are not defined yet (define)
    // What the command writes (output(): the value, its option's name, whether it is a folder) and
    // reads (file options and file operands), for the check before it runs.
    struct Output {
      const std::string* value;
      std::string name;
      bool folder;
    };
    std::vector<Output> outputs;
    std::vector<const std::string*> input_texts;
    std::vector<const std::vector<std::string>*> input_lists;
  };

 private:
  friend class Definition;
  Node& node(const std::string& path);
  // Declares command `name` under `parent` (its CLI11 App, its node, its summary), options not yet.
  Node& declare(CLI::App& parent, const std::string& parent_path, const std::string& name, const std::string& summary);
  const Node* find(const std::string& path) const;
  // Defines the options of the top-level command `name` (every command: define_all) if not yet.
  void define(const std::string& name);
  void define_all();
  std::string help(const Node& n) const;
  int usage_failure(const Node& n, const std::string& message) const;
  int run_guarded(const Node& n, const std::string& words) const;
  std::unique_ptr<CLI::App> root_;
  std::map<std::string, Node> nodes_;
};

// The program's definitions (built once, on first use).
Program& program();

// --cache DIR and --no-cache, for the commands whose results the results cache keeps (check,
// validate; docs/cache.md).
struct CacheChoice {
  std::string dir;  // "": the default folder, cache::default_dir()
  bool off = false;
  void define(Definition& d);
  // The store the command uses: null with --no-cache. Both options given: null, and `usage` says
  // so. A folder that cannot be used is said once on stderr, and the command runs without it.
  std::unique_ptr<cache::Store> open(std::string_view command, std::string& usage) const;
};
// The end of a run with the cache: its counts added to the folder's, the folder trimmed; a
// failure said once on stderr.
void finish_cache(cache::Store* store, std::string_view command);

}  // namespace shadebook::cli
