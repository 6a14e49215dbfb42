// tools/cli/command.hpp: how a subcommand of the shadebook program registers itself.
//
// Each tools/cli/cmd_*.cpp defines one command and registers it with a static Registration, so
// adding a command touches no shared table:
//   static shadebook::cli::Registration reg{"include", "flatten #includes into one shader", define};
// `define` declares the command's options (tools/cli/cli_support.hpp shows the pattern) and returns
// what runs once they are parsed. A command returns the process exit status: 0 success, 1 findings
// or errors, 2 usage errors.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace shadebook::cli {

using Runner = std::function<int()>;
class Definition;
using DefineFn = Runner (*)(Definition&);

struct Command {
  std::string_view name;
  std::string_view summary;
  DefineFn define;
};

struct Registration {
  Registration(std::string_view name, std::string_view summary, DefineFn define);
};

const std::vector<Command>& commands();

// "shadebook <cmd>: error: <message>" and "run 'shadebook <cmd> --help' for its options" on
// stderr; returns 2 (usage) for convenience.
int usage_error(std::string_view command, std::string_view message);

}  // namespace shadebook::cli
