// shadebook/io/process.hpp: child processes, the one way every tool starts them: a function run
// in a forked copy of this process (validate's and check's workers, a benchmark's drivers) or a
// program spawned (a benchmark's timed runs), its output read through a pipe, waited for with a
// deadline, killed, and its end described in the words the reports use.
//
// Every descriptor made here is close-on-exec, and a forked child closes the pipes of the
// children started before it, so a pipe reaches end-of-file as soon as its own child ends. A
// Child that goes out of scope while its process runs kills and reaps it: no zombies.
#pragma once

#include <sys/types.h>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace shadebook::io {

// How a child process ended.
struct Ended {
  bool started = false;   // false: it never ran (`error` says why)
  bool exited = false;    // it returned or called exit: `code` is its status
  int code = -1;
  int signal = 0;         // it was killed by this signal (exited false)
  bool timed_out = false; // this side killed it at its deadline
  double cpu_s = 0;       // user + system time of the child
  long max_rss_kib = 0;   // its peak resident memory
  std::string error;      // why it did not start

  bool ok() const { return exited && code == 0; }
  // "exit status 3", "killed by signal 11", or `error` when it never ran.
  std::string how() const;
};

struct SpawnOptions {
  std::string cwd;              // the folder it runs in ("" for this one)
  bool capture_stdout = false;  // stdout to the pipe (read_some/read_all); otherwise /dev/null
  bool keep_stderr = false;     // stderr is this process's; otherwise /dev/null
};

class Child {
 public:
  Child() = default;
  Child(Child&& o) noexcept;
  Child& operator=(Child&& o) noexcept;
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;
  ~Child();  // a child still running is killed and reaped; the pipe is closed

  // What runs there, for a report ("the egl/llvmpipe worker").
  const std::string& what() const { return what_; }
  // "<what> ended (<how>)" once ended.
  std::string report(const Ended& e) const { return what_ + " ended (" + e.how() + ")"; }

  bool started() const { return pid_ > 0; }
  pid_t pid() const { return pid_; }
  // The read end of the child's pipe: -1 when it has none or its end was reached.
  int fd() const { return fd_; }
  // Why it could not start ("" when it did).
  const std::string& error() const { return error_; }

  // One read of what the child wrote (it may block until it writes): appends to `into`, false
  // at end-of-file (the pipe is then closed).
  bool read_some(std::string& into);
  // Everything the child writes until it closes its end, or until `timeout_s` from now, when
  // it is killed (the result is what it wrote by then, and wait() says timed_out).
  std::string read_all(std::optional<double> timeout_s = std::nullopt);

  // SIGKILL (a child already ended or reaped is left alone).
  void kill();
  // Reaps it, waiting up to `timeout_s` (forever when none), killing it at the deadline.
  Ended wait(std::optional<double> timeout_s = std::nullopt);

 private:
  friend Child fork_child(std::string what, const std::function<int(int)>& body);
  friend Child spawn(std::string what, const std::vector<std::string>& argv, const SpawnOptions& o);
  void close_fd();
  void end();
  std::string what_;
  pid_t pid_ = -1;
  int fd_ = -1;
  bool timed_out_ = false;
  std::string error_;
};

// Runs body(fd) in a forked copy of this process, `fd` the write end of a pipe to the parent, and
// ends the child with its return value as the exit status (an exception: status 1), by _exit:
// none of the parent's destructors or atexit handlers run twice. stdio is flushed first, so
// nothing buffered is written twice. When it cannot fork, the Child is not started().
Child fork_child(std::string what, const std::function<int(int)>& body);

// Runs argv[0], found on PATH when it has no '/', with argv, no shell between (command lines
// can exceed a shell's limits).
Child spawn(std::string what, const std::vector<std::string>& argv, const SpawnOptions& o = {});

// Waits up to `timeout_ms` (-1: until one is ready) for any of `children` to have output or to
// have closed its pipe; returns the indexes of those ready (empty on timeout or a signal).
std::vector<std::size_t> ready(const std::vector<Child*>& children, int timeout_ms);

// Everything each child writes until it closes its pipe, read from all at once: a child that
// writes more than a pipe holds never waits on one that is read after it.
std::vector<std::string> read_all(const std::vector<Child*>& children);

}  // namespace shadebook::io
