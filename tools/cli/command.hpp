// tools/cli/command.hpp: how a subcommand of the shadebook program registers itself.
//
// Each tools/cli/cmd_*.cpp defines one command and registers it with a static Registration, so
// adding a command touches no shared table:
//   static shadebook::cli::Registration reg{"include", "flatten #includes into one shader", run};
// A command returns the process exit status: 0 success, 1 findings or errors, 2 usage errors.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace shadebook::cli {

using Args = std::span<const std::string>;  // the arguments after the command's name
using RunFn = int (*)(Args args);

struct Command {
  std::string_view name;
  std::string_view summary;
  RunFn run;
};

struct Registration {
  Registration(std::string_view name, std::string_view summary, RunFn run);
};

const std::vector<Command>& commands();

// "shadebook <cmd>: error: <message>" on stderr; returns 2 (usage) for convenience.
int usage_error(std::string_view command, std::string_view message);

}  // namespace shadebook::cli
