// tools/cli/main.cpp: the shadebook program: dispatches to the registered subcommands.
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "command.hpp"

namespace shadebook::cli {

namespace {
std::vector<Command>& registry() {
  static std::vector<Command> r;
  return r;
}
}  // namespace

Registration::Registration(std::string_view name, std::string_view summary, RunFn run) {
  registry().push_back({name, summary, run});
  std::sort(registry().begin(), registry().end(),
            [](const Command& a, const Command& b) { return a.name < b.name; });
}

const std::vector<Command>& commands() { return registry(); }

int usage_error(std::string_view command, std::string_view message) {
  std::fprintf(stderr, "shadebook %.*s: error: %.*s\n", static_cast<int>(command.size()), command.data(),
               static_cast<int>(message.size()), message.data());
  std::fprintf(stderr, "run 'shadebook %.*s --help' for its options\n", static_cast<int>(command.size()),
               command.data());
  return 2;
}

}  // namespace shadebook::cli

namespace {
void print_help(std::FILE* to) {
  std::fprintf(to, "usage: shadebook <command> [options]\n\ncommands:\n");
  for (const auto& c : shadebook::cli::commands())
    std::fprintf(to, "  %-10.*s %.*s\n", static_cast<int>(c.name.size()), c.name.data(),
                 static_cast<int>(c.summary.size()), c.summary.data());
  std::fprintf(to, "\n'shadebook <command> --help' describes each one.\n");
}
}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "help" || args[0] == "--help" || args[0] == "-h") {
    print_help(args.empty() ? stderr : stdout);
    return args.empty() ? 2 : 0;
  }
  for (const auto& c : shadebook::cli::commands())
    if (c.name == args[0]) return c.run(shadebook::cli::Args(args).subspan(1));
  std::fprintf(stderr, "shadebook: error: unknown command '%s'\n", args[0].c_str());
  print_help(stderr);
  return 2;
}
