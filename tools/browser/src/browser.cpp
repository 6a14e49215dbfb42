// tools/browser/src/browser.cpp: the browser process, its pipe and the DevTools protocol over it.
#include "shadebook/browser/browser.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <filesystem>
#include <map>

#include "shadebook/io/text.hpp"

extern char** environ;

namespace shadebook::browser {

using nlohmann::json;

namespace {

constexpr std::size_t kStderrTail = 4096;   // bytes of the browser's stderr kept for messages
constexpr std::size_t kMaxEvents = 4096;    // per session: unclaimed events beyond this are dropped
constexpr Duration kCloseGrace{5000};       // Browser.close: how long it may take to quit

std::string errno_text(const char* what) { return std::string(what) + ": " + std::strerror(errno); }

bool executable_file(const std::string& p) { return !p.empty() && ::access(p.c_str(), X_OK) == 0; }

std::string search_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::string all = path ? path : "/usr/bin:/bin";
  std::size_t a = 0;
  while (a <= all.size()) {
    std::size_t b = all.find(':', a);
    if (b == std::string::npos) b = all.size();
    std::string dir = all.substr(a, b - a);
    if (dir.empty()) dir = ".";
    if (executable_file(dir + "/" + name)) return dir + "/" + name;
    a = b + 1;
  }
  return "";
}

// A descriptor at 10 or above, close-on-exec: never 0-4, which the child's dup2s write.
int high_fd(int fd) {
  int h = ::fcntl(fd, F_DUPFD_CLOEXEC, 10);
  int saved = errno;
  ::close(fd);
  errno = saved;
  return h;
}

void set_nonblocking(int fd) { ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK); }

std::string describe_status(int status) {
  if (WIFEXITED(status)) return "exit status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) {
    const char* n = ::strsignal(WTERMSIG(status));
    return "killed by signal " + std::to_string(WTERMSIG(status)) + (n ? std::string(" (") + n + ")" : "");
  }
  return "status " + std::to_string(status);
}

std::string clip(const std::string& s, std::size_t n = 200) { return s.size() > n ? s.substr(0, n) + "..." : s; }

// A RemoteObject (Runtime domain) as text, as the console would show it.
std::string remote_text(const json& o) {
  if (o.contains("value")) return o["value"].is_string() ? o["value"].get<std::string>() : o["value"].dump();
  if (o.contains("unserializableValue")) return o["unserializableValue"].get<std::string>();
  if (o.contains("description")) return o["description"].get<std::string>();
  return o.value("type", "");
}

}  // namespace

struct Page::State {
  std::weak_ptr<Browser::Impl> browser;
  std::string target_id, session_id;
  std::deque<json> events;  // unclaimed events of this session
  std::vector<ConsoleMessage> console;
  std::vector<FailedRequest> failed;
  std::map<std::string, std::string> request_urls;  // Network requestId -> URL
  std::uint64_t loads = 0;                          // Page.loadEventFired so far
  bool dom = false;                                 // the DOM domain is enabled (set_input_files)
  std::string crashed;                              // why the page is gone, when it is
};

struct Browser::Impl {
  Options options;
  std::string executable, profile;
  pid_t pid = -1;
  bool reaped = true;
  std::string exit_status;  // once reaped
  int to_browser = -1, from_browser = -1, err = -1;
  std::string out;          // queued, not yet written
  std::string in;           // received, not yet a whole message
  std::string err_tail;
  int next_id = 1;
  std::map<int, json> responses;
  std::deque<json> events;  // the browser session's own
  std::map<std::string, std::weak_ptr<Page::State>> sessions;

  ~Impl() { shutdown(false); }

  bool running() const { return !reaped; }

  void close_fds() {
    for (int* fd : {&to_browser, &from_browser, &err})
      if (*fd >= 0) {
        ::close(*fd);
        *fd = -1;
      }
  }

  // Kills the process group (SIGKILL), reaps the browser, closes the pipe, removes the profile.
  void reap(bool kill_first) {
    if (!reaped) {
      if (kill_first) {
        ::kill(-pid, SIGKILL);
        ::kill(pid, SIGKILL);
      }
      int status = 0;
      pid_t r;
      while ((r = ::waitpid(pid, &status, 0)) < 0 && errno == EINTR) {
      }
      reaped = true;
      exit_status = r == pid ? describe_status(status) : errno_text("waitpid");
      ::kill(-pid, SIGKILL);  // whatever of its group is left (renderer, GPU process)
    }
    close_fds();
    if (!profile.empty()) {
      std::error_code ec;
      for (int attempt = 0; attempt < 3 && std::filesystem::exists(profile, ec); ++attempt)
        std::filesystem::remove_all(profile, ec);
      profile.clear();
    }
  }

  // The browser went away by itself (end of its pipe): reap it, naming how it ended.
  void lost() {
    if (reaped) return;
    // It closed its end: it is exiting. Give it no say in how long that takes.
    int status = 0;
    pid_t r = ::waitpid(pid, &status, WNOHANG);
    if (r == pid) {
      reaped = true;
      exit_status = describe_status(status);
      ::kill(-pid, SIGKILL);
    }
    reap(true);
  }

  void shutdown(bool graceful) {
    if (!reaped && graceful) {
      try {
        send({{"id", next_id++}, {"method", "Browser.close"}});
        const auto deadline = Clock::now() + kCloseGrace;
        while (!reaped && Clock::now() < deadline) pump(deadline);
      } catch (...) {
      }
    }
    reap(true);
  }

  std::string gone(const std::string& what) const {
    std::string s = "the browser (" + executable + ") ended (" + (exit_status.empty() ? "pipe closed" : exit_status) +
                    ") " + what;
    if (!err_tail.empty()) s += "; its last output: " + clip(err_tail, 1200);
    return s;
  }

  void send(const json& message) {
    out += message.dump(-1, ' ', false, json::error_handler_t::replace);
    out.push_back('\0');
  }

  void keep_stderr(const char* data, std::size_t n) {
    err_tail.append(data, n);
    if (err_tail.size() > kStderrTail) err_tail.erase(0, err_tail.size() - kStderrTail);
  }

  void route(json m) {
    if (m.contains("id") && m["id"].is_number_integer()) {
      const int id = m["id"].get<int>();  // before the move: json's operator= takes its argument by value
      responses[id] = std::move(m);
      return;
    }
    const std::string method = m.value("method", "");
    if (m.contains("sessionId")) {
      auto it = sessions.find(m["sessionId"].get<std::string>());
      if (it == sessions.end()) return;
      auto state = it->second.lock();
      if (!state) {
        sessions.erase(it);
        return;
      }
      observe(*state, method, m.contains("params") ? m["params"] : json::object());
      state->events.push_back(std::move(m));
      if (state->events.size() > kMaxEvents) state->events.pop_front();
      return;
    }
    if (method == "Target.detachedFromTarget" || method == "Target.targetCrashed") {
      const json& p = m["params"];
      for (auto& [id, weak] : sessions)
        if (auto s = weak.lock())
          if ((p.contains("sessionId") && p["sessionId"] == id) || (p.contains("targetId") && p["targetId"] == s->target_id))
            if (s->crashed.empty())
              s->crashed = method == "Target.targetCrashed" ? "the page crashed (" + p.value("status", "") + ")"
                                                            : "the page was detached from the browser";
    }
    events.push_back(std::move(m));
    if (events.size() > kMaxEvents) events.pop_front();
  }

  // What a page's events say about it: console, failed requests, loads, crashes.
  static void observe(Page::State& s, const std::string& method, const json& p) {
    if (method == "Runtime.consoleAPICalled") {
      ConsoleMessage c;
      c.source = "console";
      c.level = p.value("type", "log");
      if (c.level == "warning" || c.level == "warn") c.level = "warning";
      for (const auto& a : p.value("args", json::array())) c.text += (c.text.empty() ? "" : " ") + remote_text(a);
      if (p.contains("stackTrace") && !p["stackTrace"].value("callFrames", json::array()).empty()) {
        const json& f = p["stackTrace"]["callFrames"][0];
        c.url = f.value("url", "");
        c.line = f.value("lineNumber", -1) + 1;
      }
      s.console.push_back(std::move(c));
    } else if (method == "Runtime.exceptionThrown") {
      const json& d = p.value("exceptionDetails", json::object());
      ConsoleMessage c;
      c.source = "exception";
      c.level = "error";
      c.text = d.value("text", "exception");
      if (d.contains("exception") && d["exception"].contains("description"))
        c.text += ": " + d["exception"]["description"].get<std::string>();
      c.url = d.value("url", "");
      c.line = d.value("lineNumber", -1) + 1;
      s.console.push_back(std::move(c));
    } else if (method == "Log.entryAdded") {
      const json& e = p.value("entry", json::object());
      ConsoleMessage c;
      c.source = e.value("source", "other");
      c.level = e.value("level", "info");
      c.text = e.value("text", "");
      c.url = e.value("url", "");
      c.line = e.value("lineNumber", -1) + 1;
      s.console.push_back(std::move(c));
    } else if (method == "Network.requestWillBeSent") {
      s.request_urls[p.value("requestId", "")] = p.contains("request") ? p["request"].value("url", "") : "";
    } else if (method == "Network.loadingFailed") {
      FailedRequest f;
      auto it = s.request_urls.find(p.value("requestId", ""));
      f.url = it == s.request_urls.end() ? "" : it->second;
      f.error = p.value("errorText", "failed");
      if (p.value("canceled", false)) f.error += " (cancelled)";
      if (p.contains("blockedReason")) f.error += " (blocked: " + p["blockedReason"].get<std::string>() + ")";
      s.failed.push_back(std::move(f));
    } else if (method == "Network.responseReceived") {
      const json& r = p.value("response", json::object());
      const int status = r.value("status", 0);
      if (status >= 400) s.failed.push_back({r.value("url", ""), "HTTP " + std::to_string(status), status});
    } else if (method == "Page.loadEventFired") {
      ++s.loads;
    } else if (method == "Inspector.targetCrashed") {
      s.crashed = "the page's renderer crashed";
    } else if (method == "Inspector.detached") {
      if (s.crashed.empty()) s.crashed = "the page was detached (" + p.value("reason", "") + ")";
    }
  }

  void take_messages() {
    std::size_t start = 0, nul;
    while ((nul = in.find('\0', start)) != std::string::npos) {
      json m = json::parse(in.begin() + static_cast<std::ptrdiff_t>(start), in.begin() + static_cast<std::ptrdiff_t>(nul),
                           nullptr, false);
      start = nul + 1;
      if (!m.is_discarded() && m.is_object()) route(std::move(m));
    }
    in.erase(0, start);
  }

  // Writes what is queued and reads what has arrived, waiting at most until `deadline` for either.
  // Returns when something happened, or at the deadline; the browser's end of the pipe is `lost`.
  void pump(Clock::time_point deadline) {
    if (reaped) return;
    pollfd fds[3];
    nfds_t n = 0;
    fds[n++] = {from_browser, POLLIN, 0};
    if (err >= 0) fds[n++] = {err, POLLIN, 0};
    const bool writing = !out.empty();
    if (writing) fds[n++] = {to_browser, POLLOUT, 0};
    const auto left = std::chrono::duration_cast<Duration>(deadline - Clock::now()).count();
    int r = ::poll(fds, n, static_cast<int>(std::max<long long>(0, std::min<long long>(left, 1000))));
    if (r < 0) {
      if (errno == EINTR) return;
      throw Error(errno_text("poll on the browser's pipe"));
    }
    for (nfds_t i = 0; i < n; ++i) {
      if (!fds[i].revents) continue;
      if (fds[i].fd == to_browser) {
        ssize_t w = ::send(to_browser, out.data(), out.size(), MSG_NOSIGNAL);
        if (w > 0) out.erase(0, static_cast<std::size_t>(w));
        else if (w < 0 && errno != EAGAIN && errno != EINTR) return lost();
        continue;
      }
      char buf[1 << 16];
      ssize_t got = ::read(fds[i].fd, buf, sizeof buf);
      if (fds[i].fd == err) {
        if (got > 0) keep_stderr(buf, static_cast<std::size_t>(got));
        else if (got == 0 || (errno != EAGAIN && errno != EINTR)) {
          ::close(err);
          err = -1;
        }
        continue;
      }
      if (got > 0) {
        in.append(buf, static_cast<std::size_t>(got));
        take_messages();
      } else if (got == 0 || (errno != EAGAIN && errno != EINTR)) {
        // Drain what it said last on stderr before it went.
        if (err >= 0)
          for (ssize_t e; (e = ::read(err, buf, sizeof buf)) > 0;) keep_stderr(buf, static_cast<std::size_t>(e));
        return lost();
      }
    }
  }

  json call(const std::string& method, const json& params, const std::string& session, Duration timeout,
            const Page::State* page = nullptr) {
    if (reaped) throw Crashed(gone("before " + method));
    const int id = next_id++;
    json m{{"id", id}, {"method", method}, {"params", params}};
    if (!session.empty()) m["sessionId"] = session;
    send(m);
    const auto deadline = Clock::now() + timeout;
    for (;;) {
      if (auto it = responses.find(id); it != responses.end()) {
        json r = std::move(it->second);
        responses.erase(it);
        if (r.contains("error")) {
          const json& e = r["error"];
          throw ProtocolError(method + ": " + e.value("message", "error") +
                              (e.contains("data") ? " (" + e["data"].dump() + ")" : "") + " [code " +
                              std::to_string(e.value("code", 0)) + "]");
        }
        return r.value("result", json::object());
      }
      if (page && !page->crashed.empty()) throw Crashed(page->crashed + " during " + method);
      if (reaped) throw Crashed(gone("during " + method));
      if (Clock::now() >= deadline)
        throw Timeout("no answer to " + method + " within " + std::to_string(timeout.count()) + " ms");
      pump(deadline);
    }
  }

  // Runs until `done()` or the deadline; throws Crashed or Timeout naming `what`.
  template <typename F>
  void wait(F&& done, Clock::time_point deadline, const std::string& what, const Page::State* page) {
    while (!done()) {
      if (page && !page->crashed.empty()) throw Crashed(page->crashed + " while waiting for " + what);
      if (reaped) throw Crashed(gone("while waiting for " + what));
      if (Clock::now() >= deadline) throw Timeout("timed out waiting for " + what);
      pump(deadline);
    }
  }

  // Reads whatever has arrived, without waiting.
  void drain() {
    if (!reaped) pump(Clock::now());
  }

  void launch() {
    executable = find_executable(options.executable);
    if (executable.empty())
      throw Error(options.executable.empty()
                      ? "no browser: chromium-headless-shell is not installed (Debian package chromium-headless-shell; "
                        "or set SHADEBOOK_CHROMIUM to a Chromium program)"
                      : "no browser program '" + options.executable + "' (not found or not executable)");
    std::string tmpl = (std::getenv("TMPDIR") && *std::getenv("TMPDIR") ? std::string(std::getenv("TMPDIR")) : "/tmp") +
                       "/shadebook-browser-XXXXXX";
    if (!::mkdtemp(tmpl.data())) throw Error(errno_text(("cannot create a browser profile folder " + tmpl).c_str()));
    profile = tmpl;

    // fd 3: what the browser reads; fd 4: what it writes. Socket pairs, so that a write to a
    // browser that died fails with EPIPE (MSG_NOSIGNAL) instead of raising SIGPIPE here.
    int in_pair[2], out_pair[2], err_pipe[2];
    if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, in_pair) != 0) throw Error(errno_text("socketpair"));
    if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, out_pair) != 0) {
      ::close(in_pair[0]);
      ::close(in_pair[1]);
      throw Error(errno_text("socketpair"));
    }
    if (::pipe2(err_pipe, O_CLOEXEC) != 0) {
      for (int fd : {in_pair[0], in_pair[1], out_pair[0], out_pair[1]}) ::close(fd);
      throw Error(errno_text("pipe"));
    }
    const int child_in = high_fd(in_pair[1]), child_out = high_fd(out_pair[1]), child_err = high_fd(err_pipe[1]);
    to_browser = in_pair[0];
    from_browser = out_pair[0];
    err = err_pipe[0];
    set_nonblocking(to_browser);
    set_nonblocking(from_browser);
    set_nonblocking(err);

    std::vector<std::string> args{executable,
                                  "--headless",
                                  "--no-sandbox",
                                  "--remote-debugging-pipe",
                                  "--user-data-dir=" + profile,
                                  "--no-first-run",
                                  "--no-default-browser-check",
                                  "--disable-background-networking",
                                  "--disable-component-update",
                                  "--disable-sync",
                                  "--disable-quic",
                                  "--disable-extensions",
                                  "--disable-default-apps",
                                  "--disable-breakpad",
                                  "--mute-audio",
                                  "--window-size=" + std::to_string(options.width) + "," + std::to_string(options.height)};
    if (options.swiftshader_webgl) {
      args.emplace_back("--use-angle=swiftshader");
      args.emplace_back("--enable-unsafe-swiftshader");
    }
    if (options.webgpu) {
      args.emplace_back("--enable-unsafe-webgpu");
      args.emplace_back("--enable-features=Vulkan");
    }
    for (const auto& a : options.extra_args) args.push_back(a);
    args.emplace_back("about:blank");
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);

    posix_spawn_file_actions_t fa;
    posix_spawnattr_t attr;
    posix_spawn_file_actions_init(&fa);
    posix_spawnattr_init(&attr);
    posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_adddup2(&fa, child_err, 2);
    posix_spawn_file_actions_adddup2(&fa, child_in, 3);
    posix_spawn_file_actions_adddup2(&fa, child_out, 4);
    // Its own process group, so that kill(-pid) reaches the renderer and GPU processes too;
    // default signal handling and an empty mask, whatever this process has.
    sigset_t all, none;
    sigfillset(&all);
    sigemptyset(&none);
    posix_spawnattr_setsigdefault(&attr, &all);
    posix_spawnattr_setsigmask(&attr, &none);
    posix_spawnattr_setpgroup(&attr, 0);
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);
    pid_t child = -1;
    const int rc = ::posix_spawn(&child, executable.c_str(), &fa, &attr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    posix_spawnattr_destroy(&attr);
    ::close(child_in);
    ::close(child_out);
    ::close(child_err);
    if (rc != 0) throw Error("cannot start " + executable + ": " + std::strerror(rc));
    pid = child;
    reaped = false;
    try {
      call("Browser.getVersion", json::object(), "", options.start_timeout);
    } catch (const Timeout&) {
      throw Timeout("the browser (" + executable + ") did not answer within " + std::to_string(options.start_timeout.count()) +
                    " ms of starting" + (err_tail.empty() ? "" : "; its output: " + clip(err_tail, 1200)));
    } catch (const Crashed&) {
      throw Error(gone("before it answered its first message"));
    }
  }
};

std::string find_executable(const std::string& executable) {
  if (!executable.empty()) {
    if (executable.find('/') != std::string::npos) return executable_file(executable) ? executable : "";
    return search_path(executable);
  }
  if (const char* env = std::getenv("SHADEBOOK_CHROMIUM"); env && *env) return find_executable(env);
  if (executable_file("/usr/lib/chromium/chromium-headless-shell")) return "/usr/lib/chromium/chromium-headless-shell";
  return search_path("chromium-headless-shell");
}

// --- Browser ------------------------------------------------------------------------------------

Browser::Browser(Options options) : impl_(std::make_shared<Impl>()) {
  impl_->options = std::move(options);
  impl_->launch();  // on a throw, ~Impl kills, reaps and removes the profile
}

Browser::~Browser() {
  try {
    close();
  } catch (...) {
  }
}

json Browser::call(const std::string& method, const json& params, std::optional<Duration> timeout) {
  return impl_->call(method, params, "", timeout.value_or(impl_->options.timeout));
}

std::string Browser::version() { return call("Browser.getVersion").value("product", ""); }

Page Browser::new_page(std::optional<Duration> timeout) {
  const Duration t = timeout.value_or(impl_->options.timeout);
  auto s = std::make_shared<Page::State>();
  s->browser = impl_;
  s->target_id = call("Target.createTarget", {{"url", "about:blank"}}, t).value("targetId", "");
  s->session_id = call("Target.attachToTarget", {{"targetId", s->target_id}, {"flatten", true}}, t).value("sessionId", "");
  impl_->sessions[s->session_id] = s;
  Page page(s);
  for (const char* domain : {"Page.enable", "Runtime.enable", "Network.enable", "Log.enable", "Inspector.enable"})
    page.call(domain, json::object(), t);
  return page;
}

void Browser::close() { impl_->shutdown(true); }
void Browser::kill() { impl_->reap(true); }

bool Browser::alive() {
  if (impl_->reaped) return false;
  int status = 0;
  if (::waitpid(impl_->pid, &status, WNOHANG) == impl_->pid) {
    impl_->reaped = true;
    impl_->exit_status = describe_status(status);
    impl_->reap(true);
    return false;
  }
  return true;
}

pid_t Browser::pid() const { return impl_->pid; }
const std::string& Browser::profile() const { return impl_->profile; }
const std::string& Browser::executable() const { return impl_->executable; }
std::string Browser::stderr_tail() const { return impl_->err_tail; }

// --- Page ---------------------------------------------------------------------------------------

Page::Page(std::shared_ptr<State> s) : state_(std::move(s)) {}
Page::Page(Page&&) noexcept = default;
Page& Page::operator=(Page&& other) noexcept {
  if (this != &other) {
    Page gone(std::move(*this));  // closes this page's tab
    state_ = std::move(other.state_);
  }
  return *this;
}

Page::~Page() {
  if (!state_) return;
  auto b = state_->browser.lock();
  if (!b || b->reaped || !state_->crashed.empty()) return;
  try {
    b->call("Target.closeTarget", {{"targetId", state_->target_id}}, "", Duration(2000));
  } catch (...) {
  }
  b->sessions.erase(state_->session_id);
}

namespace {

std::shared_ptr<Browser::Impl> owner(const std::shared_ptr<Page::State>& s) {
  if (!s) throw Error("a page that was moved from");
  auto b = s->browser.lock();
  if (!b) throw Crashed("the page's browser was destroyed");
  return b;
}

}  // namespace

json Page::call(const std::string& method, const json& params, std::optional<Duration> timeout) {
  auto b = owner(state_);
  if (!state_->crashed.empty()) throw Crashed(state_->crashed + " (before " + method + ")");
  return b->call(method, params, state_->session_id, timeout.value_or(b->options.timeout), state_.get());
}

std::vector<json> Page::take_events(const std::string& method) {
  auto b = owner(state_);
  b->drain();
  std::vector<json> out;
  for (auto it = state_->events.begin(); it != state_->events.end();) {
    if (it->value("method", "") == method) {
      out.push_back(std::move(*it));
      it = state_->events.erase(it);
    } else {
      ++it;
    }
  }
  return out;
}

std::uint64_t Page::load_mark() const { return state_ ? state_->loads : 0; }

void Page::wait_for_load(std::uint64_t mark, std::optional<Duration> timeout) {
  auto b = owner(state_);
  const Duration t = timeout.value_or(b->options.timeout);
  b->wait([&] { return state_->loads > mark; }, Clock::now() + t, "the page's load event", state_.get());
}

void Page::navigate(const std::string& url, std::optional<Duration> timeout) {
  auto b = owner(state_);
  const Duration t = timeout.value_or(b->options.timeout);
  const auto deadline = Clock::now() + t;
  const std::uint64_t mark = state_->loads;
  json r = call("Page.navigate", {{"url", url}}, t);
  if (r.contains("errorText") && !r["errorText"].get<std::string>().empty())
    throw PageError("cannot load " + url + ": " + r["errorText"].get<std::string>());
  if (!r.contains("loaderId")) return;  // a same-document navigation (#fragment): no load event
  b->wait([&] { return state_->loads > mark; }, deadline, "the load event of " + url, state_.get());
}

json Page::evaluate(const std::string& expression, std::optional<Duration> timeout) {
  json r = call("Runtime.evaluate", {{"expression", expression}, {"returnByValue", true}, {"awaitPromise", true}}, timeout);
  if (r.contains("exceptionDetails")) {
    const json& d = r["exceptionDetails"];
    std::string text = d.value("text", "exception");
    if (d.contains("exception") && d["exception"].contains("description"))
      text += ": " + d["exception"]["description"].get<std::string>();
    else if (d.contains("exception") && d["exception"].contains("value"))
      text += ": " + remote_text(d["exception"]);
    throw PageError("the script threw at line " + std::to_string(d.value("lineNumber", -1) + 1) + ": " + text);
  }
  const json& o = r.value("result", json::object());
  if (o.contains("value")) return o["value"];
  if (o.contains("unserializableValue")) return o["unserializableValue"];
  return nullptr;
}

void Page::click(const std::string& selector, bool wait_for_load, std::optional<Duration> timeout) {
  auto b = owner(state_);
  const Duration t = timeout.value_or(b->options.timeout);
  const auto deadline = Clock::now() + t;
  const json at = evaluate("(() => { const e = document.querySelector(" + json(selector).dump() +
                               "); if (!e) return null; e.scrollIntoView({block: 'center', inline: 'center'});"
                               " const r = e.getBoundingClientRect();"
                               " return {x: r.left + r.width / 2, y: r.top + r.height / 2, w: r.width, h: r.height}; })()",
                           t);
  if (at.is_null()) throw PageError("no element matches '" + selector + "'");
  if (at.value("w", 0.0) <= 0 || at.value("h", 0.0) <= 0) throw PageError("'" + selector + "' has no area to click");
  const double x = at.value("x", 0.0), y = at.value("y", 0.0);
  const std::uint64_t mark = state_->loads;
  call("Input.dispatchMouseEvent", {{"type", "mouseMoved"}, {"x", x}, {"y", y}}, t);
  for (const char* type : {"mousePressed", "mouseReleased"})
    call("Input.dispatchMouseEvent", {{"type", type}, {"x", x}, {"y", y}, {"button", "left"}, {"clickCount", 1}}, t);
  if (wait_for_load)
    b->wait([&] { return state_->loads > mark; }, deadline, "the page load of a click on '" + selector + "'", state_.get());
}

void Page::set_input_files(const std::string& selector, const std::vector<std::string>& paths,
                           std::optional<Duration> timeout) {
  if (!state_->dom) {
    call("DOM.enable", json::object(), timeout);
    state_->dom = true;
  }
  const json r = call("Runtime.evaluate", {{"expression", "document.querySelector(" + json(selector).dump() + ")"}}, timeout);
  const json& o = r.value("result", json::object());
  if (!o.contains("objectId") || o.value("subtype", "") == "null") throw PageError("no element matches '" + selector + "'");
  const std::string id = o["objectId"].get<std::string>();
  try {
    call("DOM.setFileInputFiles", {{"files", paths}, {"objectId", id}}, timeout);
  } catch (const ProtocolError& e) {
    call("Runtime.releaseObject", {{"objectId", id}}, timeout);
    throw PageError("cannot set the files of '" + selector + "': " + e.what());
  }
  call("Runtime.releaseObject", {{"objectId", id}}, timeout);
}

std::string Page::screenshot(bool full_page, std::optional<Duration> timeout) {
  json params{{"format", "png"}};
  if (full_page) {
    const json m = call("Page.getLayoutMetrics", json::object(), timeout);
    const json& size = m.contains("cssContentSize") ? m["cssContentSize"] : m.value("contentSize", json::object());
    params["captureBeyondViewport"] = true;
    params["clip"] = {{"x", 0}, {"y", 0}, {"width", size.value("width", 0.0)}, {"height", size.value("height", 0.0)}, {"scale", 1}};
  }
  const json r = call("Page.captureScreenshot", params, timeout);
  std::string png;
  if (!io::base64_decode(r.value("data", ""), png)) throw Error("Page.captureScreenshot: the image is not base64");
  return png;
}

void Page::set_viewport(int width, int height, std::optional<Duration> timeout) {
  call("Emulation.setDeviceMetricsOverride",
       {{"width", width}, {"height", height}, {"deviceScaleFactor", 1}, {"mobile", false}}, timeout);
}

const std::vector<ConsoleMessage>& Page::console() {
  owner(state_)->drain();
  return state_->console;
}

const std::vector<FailedRequest>& Page::failed_requests() {
  owner(state_)->drain();
  return state_->failed;
}

void Page::clear_logs() {
  owner(state_)->drain();
  state_->console.clear();
  state_->failed.clear();
}

const std::string& Page::target_id() const { return state_->target_id; }
const std::string& Page::session_id() const { return state_->session_id; }

}  // namespace shadebook::browser
