// shadebook completion: shell completion generated from the program's own option definitions
// (tools/cli/cli_support.hpp), so it offers exactly the commands, options and values there are.
#include <cstdio>
#include <memory>
#include <string>

#include "cli_support.hpp"
#include "shadebook/io/atomic_file.hpp"

namespace shadebook::cli {
namespace {

Runner define_bash(Definition& d) {
  auto output = std::make_shared<std::string>();
  d.usage("shadebook completion bash [-o FILE]");
  d.description(
      "Prints the bash completion script: every command, option and enumerated value (targets,\n"
      "formats, stages, ...). The installed package has it in share/bash-completion/completions/;\n"
      "from a build:  source <(build/tools/cli/shadebook completion bash)");
  d.output(*output, "write the script to FILE, atomically (default: standard output)");
  return [output] {
    const std::string err = io::write_output(output->empty() ? "-" : *output, program().bash_completion(), "shadebook completion bash");
    if (err.empty()) return 0;
    std::fprintf(stderr, "shadebook completion bash: error: %s\n", err.c_str());
    return 1;
  };
}

Runner define(Definition& d) {
  d.usage("shadebook completion <shell>");
  d.subcommand_noun("shell");
  d.subcommand("bash", "the bash completion script", define_bash);
  return nullptr;
}

Registration reg{"completion", "shell completion for every command, option and value", define};

}  // namespace
}  // namespace shadebook::cli
