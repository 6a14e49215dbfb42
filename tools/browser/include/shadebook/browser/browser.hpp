// shadebook/browser/browser.hpp: a headless Chromium driven over the DevTools protocol.
//
// shadebook::browser launches Debian's `chromium-headless-shell` in a fresh, temporary profile and
// speaks the Chrome DevTools Protocol (CDP) to it over `--remote-debugging-pipe`: the browser
// reads NUL-terminated JSON messages on its fd 3 and writes them on its fd 4; no port, no
// network. WebGL 1 and 2 run through ANGLE on SwiftShader (`--use-angle=swiftshader
// --enable-unsafe-swiftshader`), so pages that draw work on a machine without a GPU or display;
// with Options::webgpu, WebGPU runs too, through Dawn and Tint on SwiftShader's Vulkan.
// Background networking, component updates, sync and QUIC are off: the browser talks to no one.
//
// Every wait has a deadline (no fixed sleeps): a call that gets no answer in time throws Timeout,
// a browser that exits or crashes throws Crashed naming what was asked of it, and the browser's
// processes are always killed and reaped (kill + waitpid of its process group) when the Browser
// is destroyed, whatever path leads there (an exception, a timeout, a crash). The profile folder
// is removed afterwards.
//
//   shadebook::browser::Browser b;                             // throws Error when it cannot start
//   shadebook::browser::Page page = b.new_page();
//   page.navigate("file:///abs/path/site/index.html");         // waits for the load event
//   for (const auto& m : page.console()) ...                   // console.*, uncaught exceptions, log entries
//   for (const auto& f : page.failed_requests()) ...           // URLs that did not load (or HTTP >= 400)
//   nlohmann::json title = page.evaluate("document.title");    // a JS value, by value
//   page.click("nav a[href='lighting.html']", true);           // a real mouse click, then its page load
//   page.set_input_files("#upload", {"/abs/data.bin"});        // a file input's files, read by the page
//   std::string png = page.screenshot();                       // PNG bytes (Page.captureScreenshot)
//
// One Browser belongs to one thread at a time; a process may run several. Pages are tabs of their
// browser: a Page that outlives its Browser throws Crashed on every call.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace shadebook::browser {

using Clock = std::chrono::steady_clock;
using Duration = std::chrono::milliseconds;

// Anything that went wrong talking to the browser. what() says what was asked and why it failed.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
// No answer before the deadline. The browser is still running (a page may be stuck in a script):
// the caller may go on, close the page, or kill() the browser.
class Timeout : public Error {
 public:
  using Error::Error;
};
// The browser process exited (or was killed), or the page's renderer crashed.
class Crashed : public Error {
 public:
  using Error::Error;
};
// The protocol answered with an error ({"code": ..., "message": ...}), e.g. an unknown method.
class ProtocolError : public Error {
 public:
  using Error::Error;
};
// A script threw (Page::evaluate), or a page could not be loaded (Page::navigate).
class PageError : public Error {
 public:
  using Error::Error;
};

struct Options {
  // The browser program. Empty: $SHADEBOOK_CHROMIUM, else /usr/lib/chromium/chromium-headless-shell
  // (the binary itself, not the /usr/bin shell wrapper), else chromium-headless-shell on PATH.
  std::string executable;
  bool swiftshader_webgl = true;          // --use-angle=swiftshader --enable-unsafe-swiftshader
  // WebGPU through Dawn on SwiftShader's Vulkan (--enable-unsafe-webgpu --enable-features=Vulkan):
  // navigator.gpu.requestAdapter({forceFallbackAdapter: true}) then gives SwiftShader's adapter.
  bool webgpu = false;
  std::vector<std::string> extra_args;    // appended to the command line
  Duration start_timeout{30000};          // until the browser answers its first message
  Duration timeout{30000};                // the default deadline of every call and wait
  int width = 1280, height = 800;         // the window (and so the viewport) of new pages
};

// The program Options::executable resolves to, or "" when there is none (no exception).
std::string find_executable(const std::string& executable = "");

// One console message, uncaught exception or log entry of a page, in arrival order.
struct ConsoleMessage {
  std::string source;  // "console" (console.log and friends), "exception", or the Log domain's
                       // source: "network", "javascript", "security", "rendering", ...
  std::string level;   // "log", "info", "warning", "error", "debug", ...; exceptions are "error"
  std::string text;
  std::string url;     // where it came from, when the browser says
  int line = 0;        // 1-based; 0 when unknown
};

// A request of the page that did not complete (network error, blocked, cancelled) or was
// answered with an HTTP status of 400 or more.
struct FailedRequest {
  std::string url;
  std::string error;  // "net::ERR_FILE_NOT_FOUND", or "HTTP 404"
  int status = 0;     // HTTP status when there was a response
};

class Browser;

// A tab of a Browser: its own DevTools session with the Page, Runtime, Network and Log domains
// enabled from the start, so nothing the page does is missed.
class Page {
 public:
  Page(Page&&) noexcept;
  Page& operator=(Page&&) noexcept;
  ~Page();  // closes the tab (best effort; never throws)

  // Loads `url` and waits for its load event. Throws PageError when the browser cannot load it
  // (net::ERR_FILE_NOT_FOUND ...), Timeout when the load does not finish in time.
  void navigate(const std::string& url, std::optional<Duration> timeout = {});
  // Evaluates a JS expression and returns its value (JSON; undefined becomes null). A promise is
  // awaited. Throws PageError with the exception's text, line and stack when the script throws.
  nlohmann::json evaluate(const std::string& expression, std::optional<Duration> timeout = {});
  // Clicks the centre of the first element matching a CSS selector with real mouse events
  // (scrolled into view first). Throws PageError when nothing matches or it has no area. With
  // `wait_for_load`, waits for the page load the click starts (a link to another document).
  void click(const std::string& selector, bool wait_for_load = false, std::optional<Duration> timeout = {});
  // Waits for the next load event after `mark` (load_mark() taken before the action).
  std::uint64_t load_mark() const;
  void wait_for_load(std::uint64_t mark, std::optional<Duration> timeout = {});
  // Sets the files of the first <input type=file> matching `selector` (DOM.setFileInputFiles),
  // as a user choosing them would: the page reads them with File / Blob, in binary, without the
  // protocol carrying their bytes (the fast way to hand a page megabytes). Throws PageError when
  // nothing matches.
  void set_input_files(const std::string& selector, const std::vector<std::string>& paths,
                       std::optional<Duration> timeout = {});
  // A PNG of the viewport, or of the whole page; the bytes, decoded.
  std::string screenshot(bool full_page = false, std::optional<Duration> timeout = {});
  // The viewport's size in CSS pixels (Emulation.setDeviceMetricsOverride).
  void set_viewport(int width, int height, std::optional<Duration> timeout = {});

  // What the page has said and failed to load since it was opened (or since clear_logs()); these
  // read whatever the browser has sent meanwhile, without waiting.
  const std::vector<ConsoleMessage>& console();
  const std::vector<FailedRequest>& failed_requests();
  void clear_logs();

  // Any CDP method in this page's session ("DOM.getDocument", ...): its result object.
  nlohmann::json call(const std::string& method, const nlohmann::json& params = nlohmann::json::object(),
                      std::optional<Duration> timeout = {});
  // Events of this page's session with that method received so far and not yet taken.
  std::vector<nlohmann::json> take_events(const std::string& method);

  const std::string& target_id() const;
  const std::string& session_id() const;

  struct State;  // implementation detail
  explicit Page(std::shared_ptr<State> s);

 private:
  std::shared_ptr<State> state_;
};

class Browser {
 public:
  // Launches the browser and waits (Options::start_timeout) until it answers. Throws Error with
  // the reason (no such program, it exited at once, with the end of its stderr).
  explicit Browser(Options options = {});
  ~Browser();  // close(): never throws
  Browser(const Browser&) = delete;
  Browser& operator=(const Browser&) = delete;

  // A new tab at about:blank.
  Page new_page(std::optional<Duration> timeout = {});
  // Any CDP method of the browser session ("Browser.getVersion", "Target.getTargets", ...).
  nlohmann::json call(const std::string& method, const nlohmann::json& params = nlohmann::json::object(),
                      std::optional<Duration> timeout = {});
  // "HeadlessChrome/150.0.7871.100" (Browser.getVersion's product).
  std::string version();

  // Asks the browser to quit (Browser.close), waits a short deadline for it, then kills and
  // reaps every process of its group and removes the profile. Idempotent.
  void close();
  // Kills at once (SIGKILL to the process group) and reaps. Idempotent.
  void kill();
  // Whether the browser process is still running (reaps it when it is not).
  bool alive();
  pid_t pid() const;                    // the browser's process id (its process group's too)
  const std::string& profile() const;   // the temporary --user-data-dir
  const std::string& executable() const;
  // The last few KiB the browser wrote to stderr (for error messages).
  std::string stderr_tail() const;

  struct Impl;  // implementation detail

 private:
  std::shared_ptr<Impl> impl_;  // pages hold it weakly: a page of a destroyed browser does nothing
};

}  // namespace shadebook::browser
