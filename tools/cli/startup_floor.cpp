// tools/cli/startup_floor.cpp: the floor `shadebook bench include` and `bench validate` measure the
// program's start-up against: a minimal C++ program, built with the same compiler and link options
// as shadebook, that prints its arguments through iostream (so libstdc++ is loaded and started).
#include <iostream>
#include <string>

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) std::cout << std::string(argv[i]) << '\n';
  return 0;
}
