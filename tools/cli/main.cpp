// tools/cli/main.cpp: the shadebook program: parses the command line (tools/cli/cli_support.hpp)
// and runs the registered subcommand it names.
#include <string>
#include <vector>

#include "cli_support.hpp"

int main(int argc, char** argv) { return shadebook::cli::program().run(std::vector<std::string>(argv + 1, argv + argc)); }
