// tools/io/src/process.cpp: child processes (fork and posix_spawn), their pipes and their ends.
#include "shadebook/io/process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <thread>

extern char** environ;

namespace shadebook::io {

namespace {

using Clock = std::chrono::steady_clock;

// The read ends of the pipes of this process's children: a child forked later closes them, or
// it would hold its siblings' pipes open (close-on-exec does nothing for a fork without exec).
std::mutex open_mutex;
std::vector<int> open_pipes;

void forget_pipe(int fd) {
  std::lock_guard<std::mutex> lock(open_mutex);
  open_pipes.erase(std::remove(open_pipes.begin(), open_pipes.end(), fd), open_pipes.end());
}

std::string errno_text(const char* call, int err) { return std::string(call) + ": " + std::strerror(err); }

double cpu_seconds(const struct rusage& ru) {
  return static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
         static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec) / 1e6;
}

int remaining_ms(Clock::time_point deadline) {
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
  return static_cast<int>(std::clamp<long long>(left, 0, 1000));
}

Clock::time_point deadline_after(double seconds) {
  return Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

}  // namespace

std::string Ended::how() const {
  if (!started) return error;
  if (exited) return "exit status " + std::to_string(code);
  return "killed by signal " + std::to_string(signal);
}

Child::Child(Child&& o) noexcept { *this = std::move(o); }

Child& Child::operator=(Child&& o) noexcept {
  if (this != &o) {
    end();
    what_ = std::move(o.what_);
    pid_ = o.pid_;
    fd_ = o.fd_;
    timed_out_ = o.timed_out_;
    error_ = std::move(o.error_);
    o.pid_ = -1;
    o.fd_ = -1;
  }
  return *this;
}

Child::~Child() { end(); }

void Child::end() {
  close_fd();
  if (pid_ > 0) {
    kill();
    wait();
  }
}

void Child::close_fd() {
  if (fd_ < 0) return;
  forget_pipe(fd_);
  ::close(fd_);
  fd_ = -1;
}

bool Child::read_some(std::string& into) {
  if (fd_ < 0) return false;
  char buf[1 << 16];
  for (;;) {
    const ssize_t r = ::read(fd_, buf, sizeof buf);
    if (r > 0) {
      into.append(buf, static_cast<std::size_t>(r));
      return true;
    }
    if (r < 0 && errno == EINTR) continue;
    close_fd();
    return false;
  }
}

std::string Child::read_all(std::optional<double> timeout_s) {
  std::string out;
  const auto deadline = deadline_after(timeout_s.value_or(0));
  while (fd_ >= 0) {
    if (timeout_s) {
      if (Clock::now() >= deadline) {
        timed_out_ = true;
        kill();
        close_fd();
        break;
      }
      pollfd p{fd_, POLLIN, 0};
      if (::poll(&p, 1, remaining_ms(deadline)) <= 0) continue;
    }
    read_some(out);
  }
  return out;
}

void Child::kill() {
  if (pid_ > 0) ::kill(pid_, SIGKILL);
}

Ended Child::wait(std::optional<double> timeout_s) {
  Ended e;
  if (pid_ <= 0) {
    e.error = error_.empty() ? "it was not started" : error_;
    return e;
  }
  e.started = true;
  if (timeout_s) {
    // A pidfd is readable when the child ends; without one (an old kernel), a short sleep loop.
    const auto deadline = deadline_after(*timeout_s);
    const int pidfd = static_cast<int>(::syscall(SYS_pidfd_open, pid_, 0));
    for (;;) {
      if (pidfd >= 0) {
        pollfd p{pidfd, POLLIN, 0};
        if (::poll(&p, 1, remaining_ms(deadline)) > 0) break;
      } else {
        siginfo_t info{};
        if (::waitid(P_PID, static_cast<id_t>(pid_), &info, WEXITED | WNOHANG | WNOWAIT) != 0 || info.si_pid != 0) break;
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      }
      if (Clock::now() >= deadline) {
        timed_out_ = true;
        kill();
        break;
      }
    }
    if (pidfd >= 0) ::close(pidfd);
  }
  int status = 0;
  struct rusage ru {};
  pid_t r;
  while ((r = ::wait4(pid_, &status, 0, &ru)) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  e.timed_out = timed_out_;
  if (r < 0) {
    e.error = errno_text("waitpid", errno);
    return e;
  }
  e.cpu_s = cpu_seconds(ru);
  e.max_rss_kib = ru.ru_maxrss;
  if (WIFEXITED(status)) {
    e.exited = true;
    e.code = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    e.signal = WTERMSIG(status);
  }
  return e;
}

Child fork_child(std::string what, const std::function<int(int)>& body) {
  Child c;
  c.what_ = std::move(what);
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    c.error_ = errno_text("pipe", errno);
    return c;
  }
  std::fflush(nullptr);
  std::unique_lock<std::mutex> lock(open_mutex);
  const pid_t pid = ::fork();
  if (pid == 0) {
    for (int fd : open_pipes) ::close(fd);
    open_pipes.clear();
    lock.unlock();
    ::close(fds[0]);
    int status = 1;
    try {
      status = body(fds[1]);
    } catch (...) {
      status = 1;
    }
    ::_exit(status);
  }
  const int err = errno;
  ::close(fds[1]);
  if (pid < 0) {
    ::close(fds[0]);
    c.error_ = errno_text("fork", err);
    return c;
  }
  open_pipes.push_back(fds[0]);
  c.pid_ = pid;
  c.fd_ = fds[0];
  return c;
}

Child spawn(std::string what, const std::vector<std::string>& argv, const SpawnOptions& o) {
  Child c;
  c.what_ = std::move(what);
  if (argv.empty()) {
    c.error_ = "no program to run";
    return c;
  }
  int fds[2] = {-1, -1};
  if (o.capture_stdout && ::pipe2(fds, O_CLOEXEC) != 0) {
    c.error_ = errno_text("pipe", errno);
    return c;
  }
  std::vector<char*> av;
  for (const auto& a : argv) av.push_back(const_cast<char*>(a.c_str()));
  av.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  if (o.capture_stdout) posix_spawn_file_actions_adddup2(&fa, fds[1], 1);
  else posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  if (!o.keep_stderr) posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
  if (!o.cwd.empty()) posix_spawn_file_actions_addchdir_np(&fa, o.cwd.c_str());
  pid_t pid = 0;
  const int rc = ::posix_spawnp(&pid, av[0], &fa, nullptr, av.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (fds[1] >= 0) ::close(fds[1]);
  if (rc != 0) {
    if (fds[0] >= 0) ::close(fds[0]);
    c.error_ = "cannot run " + argv[0] + ": " + std::strerror(rc);
    return c;
  }
  c.pid_ = pid;
  if (fds[0] >= 0) {
    std::lock_guard<std::mutex> lock(open_mutex);
    open_pipes.push_back(fds[0]);
    c.fd_ = fds[0];
  }
  return c;
}

std::vector<std::size_t> ready(const std::vector<Child*>& children, int timeout_ms) {
  std::vector<pollfd> pfds;
  std::vector<std::size_t> which;
  for (std::size_t i = 0; i < children.size(); ++i)
    if (children[i] && children[i]->fd() >= 0) {
      pfds.push_back({children[i]->fd(), POLLIN, 0});
      which.push_back(i);
    }
  std::vector<std::size_t> out;
  if (pfds.empty()) return out;
  if (::poll(pfds.data(), pfds.size(), timeout_ms) <= 0) return out;
  for (std::size_t k = 0; k < pfds.size(); ++k)
    if (pfds[k].revents & (POLLIN | POLLHUP | POLLERR | POLLNVAL)) out.push_back(which[k]);
  return out;
}

std::vector<std::string> read_all(const std::vector<Child*>& children) {
  std::vector<std::string> out(children.size());
  for (;;) {
    const auto r = ready(children, -1);
    if (r.empty()) {
      const bool open = std::any_of(children.begin(), children.end(), [](const Child* c) { return c && c->fd() >= 0; });
      if (!open) break;
      continue;  // a signal
    }
    for (std::size_t i : r) children[i]->read_some(out[i]);
  }
  return out;
}

}  // namespace shadebook::io
