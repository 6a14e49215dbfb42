// tests/docs/examples.hpp: the worked examples of the docs, as the tests of tests/docs run them:
// each `<!-- example:NAME -->` section's fenced blocks (the last of each language), up to the next
// "## " heading, and a sh block's lines run with the built program.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <map>
#include <sstream>
#include <string>

#include "../tools/validate/support.hpp"

namespace sbtest {

// NAME -> language -> text, for the sections whose NAME starts with `prefix`.
inline std::map<std::string, std::map<std::string, std::string>> examples(const std::string& text, const std::string& prefix = "") {
  std::map<std::string, std::map<std::string, std::string>> out;
  std::istringstream in(text);
  std::string line, current, lang, block;
  bool fenced = false;
  const std::string marker = "<!-- example:" + prefix;
  while (std::getline(in, line)) {
    if (!fenced && line.rfind(marker, 0) == 0) {
      current = line.substr(13, line.find(' ', 13) - 13);
      continue;
    }
    if (!fenced && line.rfind("## ", 0) == 0) current.clear();
    if (current.empty()) continue;
    if (line.rfind("```", 0) == 0) {
      if (!fenced) {
        fenced = true;
        lang = line.substr(3);
        block.clear();
      } else {
        fenced = false;
        out[current][lang] = block;
      }
      continue;
    }
    if (fenced) block += line + "\n";
  }
  return out;
}

// Runs each line of a sh block in `dir` ("tools/shadebook" is the program built here; empty lines
// and # comments skipped); every line must exit 0.
inline void run_commands(const std::string& sh, const std::string& dir) {
  std::istringstream lines(sh);
  for (std::string cmd; std::getline(lines, cmd);) {
    if (cmd.empty() || cmd[0] == '#') continue;
    if (cmd.rfind("tools/shadebook ", 0) == 0) cmd = "'" SHADEBOOK_EXE "'" + cmd.substr(15);
    const int st = std::system(("cd '" + dir + "' && " + cmd + " 2>'" + dir + "/err'").c_str());
    ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << cmd << "\n" << slurp(dir + "/err");
  }
}

}  // namespace sbtest
