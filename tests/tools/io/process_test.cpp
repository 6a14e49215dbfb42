// tests/tools/io/process_test.cpp: shadebook::io's child processes, which validate's and check's
// workers and the benchmarks run on: a child that crashes, hangs, floods its pipe or exits early
// is reported as such, and none leaves a zombie or a descriptor behind.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <string>
#include <stdexcept>
#include <utility>
#include <vector>

#include "shadebook/io/atomic_file.hpp"
#include "shadebook/io/process.hpp"

namespace shadebook::io {
namespace {

namespace fs = std::filesystem;

std::size_t open_descriptors() {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator("/proc/self/fd")) ++n;
  return n;
}

// No child of this process is left, ended or not (a zombie is one not reaped).
bool no_children() {
  siginfo_t info{};
  return ::waitid(P_ALL, 0, &info, WEXITED | WNOHANG | WNOWAIT) != 0 && errno == ECHILD;
}

TEST(Process, ACrashIsReportedNamingWhatRan) {
  Child c = fork_child("the crashing worker", [](int fd) {
    write_all(fd, "partial");
    std::signal(SIGSEGV, SIG_DFL);  // a sanitizer's handler would turn the signal into an exit
    ::kill(::getpid(), SIGSEGV);
    return 0;
  });
  ASSERT_TRUE(c.started()) << c.error();
  EXPECT_EQ(c.read_all(), "partial");
  const Ended e = c.wait();
  EXPECT_TRUE(e.started);
  EXPECT_FALSE(e.exited);
  EXPECT_FALSE(e.ok());
  EXPECT_EQ(e.signal, SIGSEGV);
  EXPECT_EQ(e.how(), "killed by signal 11");
  EXPECT_EQ(c.report(e), "the crashing worker ended (killed by signal 11)");
  EXPECT_TRUE(no_children());
}

TEST(Process, AHungChildIsKilledAtItsDeadline) {
  Child c = fork_child("the hung worker", [](int fd) {
    write_all(fd, "started\n");
    for (;;) ::pause();
    return 0;
  });
  ASSERT_TRUE(c.started());
  EXPECT_EQ(c.read_all(0.3), "started\n");  // what it wrote before it hung
  const Ended e = c.wait();
  EXPECT_TRUE(e.timed_out);
  EXPECT_EQ(e.signal, SIGKILL);
  EXPECT_TRUE(no_children());

  Child s = spawn("sleep", {"sleep", "30"});
  ASSERT_TRUE(s.started()) << s.error();
  const Ended w = s.wait(0.2);
  EXPECT_TRUE(w.timed_out);
  EXPECT_EQ(w.how(), "killed by signal 9");
  EXPECT_TRUE(no_children());
}

TEST(Process, ChildrenThatFloodTheirPipesAreReadWhole) {
  // Each writes many times what a pipe holds: read one after another, the second would wait on
  // the parent, which waits on the first; read together, both finish.
  constexpr std::size_t size = 8u << 20;
  std::vector<Child> cs;
  for (char ch : {'a', 'b', 'c'})
    cs.push_back(fork_child(std::string("flood ") + ch, [ch](int fd) { return write_all(fd, std::string(size, ch)) ? 0 : 1; }));
  std::vector<Child*> ps;
  for (auto& c : cs) ps.push_back(&c);
  const auto out = read_all(ps);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[0], std::string(size, 'a'));
  EXPECT_EQ(out[1], std::string(size, 'b'));
  EXPECT_EQ(out[2], std::string(size, 'c'));
  for (auto& c : cs) EXPECT_TRUE(c.wait().ok());
  EXPECT_TRUE(no_children());
}

TEST(Process, AChildThatExitsEarlyEndsItsPipeAndSaysHow) {
  Child c = fork_child("the early worker", [](int fd) {
    write_all(fd, "half");
    ::_exit(3);
    return 0;
  });
  EXPECT_EQ(c.read_all(), "half");
  const Ended e = c.wait();
  EXPECT_TRUE(e.exited);
  EXPECT_EQ(e.code, 3);
  EXPECT_EQ(c.report(e), "the early worker ended (exit status 3)");

  Child t = fork_child("the throwing worker", [](int) -> int { throw std::runtime_error("no"); });
  EXPECT_EQ(t.read_all(), "");
  EXPECT_EQ(t.wait().how(), "exit status 1");

  Child s = spawn("sh", {"sh", "-c", "exit 4"});
  EXPECT_EQ(s.wait().code, 4);
  EXPECT_TRUE(no_children());
}

TEST(Process, AProgramThatCannotRunIsNotStartedAndSaysWhy) {
  Child c = spawn("nothing", {"/nonexistent/program"});
  EXPECT_FALSE(c.started());
  EXPECT_EQ(c.error(), "cannot run /nonexistent/program: No such file or directory");
  const Ended e = c.wait();
  EXPECT_FALSE(e.started);
  EXPECT_EQ(e.how(), c.error());
  EXPECT_FALSE(spawn("nothing", {}).started());
}

TEST(Process, ASpawnedProgramRunsInItsFolderAndIsMeasured) {
  Child c = spawn("pwd", {"pwd"}, {"/", true, false});
  EXPECT_EQ(c.read_all(), "/\n");
  const Ended e = c.wait();
  EXPECT_TRUE(e.ok());
  EXPECT_GT(e.max_rss_kib, 0);
}

TEST(Process, NoDescriptorLeaksIntoThisProcessOrAnyChild) {
  const std::size_t before = open_descriptors();
  {
    // A child forked while another runs holds none of the other's pipe: that pipe ends when its
    // own child does.
    Child first = fork_child("the first", [](int) {
      for (;;) ::pause();
      return 0;
    });
    const int first_fd = first.fd();
    ASSERT_GE(first_fd, 0);
    EXPECT_NE(::fcntl(first_fd, F_GETFD) & FD_CLOEXEC, 0);
    Child second = fork_child("the second", [first_fd](int fd) {
      write_all(fd, ::fcntl(first_fd, F_GETFD) == -1 && errno == EBADF ? "closed" : "open");
      return 0;
    });
    EXPECT_EQ(second.read_all(), "closed");
    // A program run gets none of them either: no descriptor of it is that pipe.
    struct stat st {};
    ASSERT_EQ(::fstat(first_fd, &st), 0);
    const std::string pipe_name = "pipe:[" + std::to_string(st.st_ino) + "]";
    Child ls = spawn("ls", {"ls", "-l", "/proc/self/fd"}, {"", true, false});
    const std::string all = ls.read_all();
    EXPECT_NE(all.find("/proc/"), std::string::npos) << all;  // ls's own, so the listing is real
    EXPECT_EQ(all.find(pipe_name), std::string::npos) << all;
    EXPECT_TRUE(ls.wait().ok());
    for (int i = 0; i < 50; ++i) {
      Child c = fork_child("a quick one", [](int fd) { return write_all(fd, "x") ? 0 : 1; });
      EXPECT_EQ(c.read_all(), "x");
    }
  }  // `first` still runs here: it is killed and reaped
  EXPECT_EQ(open_descriptors(), before);
  EXPECT_TRUE(no_children());
}

TEST(Process, AChildLeftRunningOrUnreapedIsReapedWithItsObject) {
  {
    Child running = fork_child("running", [](int) {
      for (;;) ::pause();
      return 0;
    });
    Child ended = fork_child("ended", [](int) { return 0; });
    EXPECT_EQ(ended.read_all(), "");  // ended, never waited for
  }
  EXPECT_TRUE(no_children());
  Child moved = fork_child("moved", [](int) { return 7; });
  Child into = std::move(moved);
  EXPECT_FALSE(moved.started());
  EXPECT_EQ(into.wait().code, 7);
  EXPECT_TRUE(no_children());
}

}  // namespace
}  // namespace shadebook::io
