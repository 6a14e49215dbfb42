// tests/harness/worker.hpp: run a piece of a test in a child process with GALLIUM_DRIVER set, as
// the harness's own workers do (Mesa reads the variable once, when the screen is created).
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <functional>
#include <string>

#include "shadebook/io/atomic_file.hpp"

namespace shadebook::harness::testing {

struct ChildResult {
  bool ok = false;     // the child returned normally
  std::string output;  // what the function returned (or the exception's message)
};

inline ChildResult in_child(const std::string& driver, const std::function<std::string()>& fn) {
  int fds[2];
  if (::pipe(fds) != 0) return {false, "pipe failed"};
  std::fflush(nullptr);
  pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fds[0]);
    ::setenv("GALLIUM_DRIVER", driver.c_str(), 1);
    std::string out;
    int code = 0;
    try {
      out = fn();
    } catch (const std::exception& e) {
      out = e.what();
      code = 3;
    }
    shadebook::io::write_all(fds[1], out);
    ::_exit(code);
  }
  ::close(fds[1]);
  std::string out;
  char buf[4096];
  for (ssize_t r; (r = ::read(fds[0], buf, sizeof buf)) > 0;) out.append(buf, static_cast<std::size_t>(r));
  ::close(fds[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return {WIFEXITED(status) && WEXITSTATUS(status) == 0, out};
}

}  // namespace shadebook::harness::testing
