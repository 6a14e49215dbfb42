// tests/tools/browser/browser_test.cpp: shadebook::browser against Debian's chromium-headless-shell:
// pages from file://, console messages, failed requests, clicks, screenshots, WebGL on SwiftShader,
// and every way a browser can go wrong (a hung script, a killed browser, a crashed renderer, a
// program that is missing, exits or never answers) ending in an exception and a reaped process.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "shadebook/browser/browser.hpp"

namespace shadebook::browser {
namespace {

namespace fs = std::filesystem;
using std::chrono::milliseconds;

// A folder of its own under the temporary directory, removed at the end.
struct Scratch {
  fs::path dir;
  Scratch() {
    std::string t = (fs::temp_directory_path() / "sb_browser_test_XXXXXX").string();
    dir = ::mkdtemp(t.data()) ? t : "";
  }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(dir / name, std::ios::binary) << text;
    return "file://" + (dir / name).string();
  }
};

bool process_gone(pid_t pid) { return ::kill(pid, 0) != 0 && errno == ESRCH; }

TEST(Browser, StartsAnswersAndLeavesNoProcessOrProfileBehind) {
  pid_t pid;
  std::string profile;
  {
    Browser b;
    pid = b.pid();
    profile = b.profile();
    EXPECT_GT(pid, 0);
    EXPECT_TRUE(fs::is_directory(profile));
    EXPECT_NE(b.version().find("Chrome"), std::string::npos);
    EXPECT_TRUE(b.alive());
  }
  EXPECT_TRUE(process_gone(pid)) << "the browser process " << pid << " was not reaped";
  EXPECT_FALSE(fs::exists(profile)) << profile;
}

TEST(Browser, RunsWebGL1AndWebGL2ThroughANGLEOnSwiftShader) {
  Browser b;
  Page p = b.new_page();
  const auto info = p.evaluate(R"((() => {
    const out = {};
    for (const v of ['webgl', 'webgl2']) {
      const gl = document.createElement('canvas').getContext(v);
      const dbg = gl && gl.getExtension('WEBGL_debug_renderer_info');
      out[v] = gl ? gl.getParameter(dbg ? dbg.UNMASKED_RENDERER_WEBGL : gl.RENDERER) : null;
    }
    return out;
  })())");
  ASSERT_TRUE(info["webgl"].is_string()) << info.dump();
  ASSERT_TRUE(info["webgl2"].is_string()) << info.dump();
  EXPECT_NE(info["webgl"].get<std::string>().find("SwiftShader"), std::string::npos) << info.dump();
  EXPECT_NE(info["webgl2"].get<std::string>().find("SwiftShader"), std::string::npos) << info.dump();
}

TEST(Page, LoadsAFilePageAndReportsItsConsoleExceptionsAndFailedRequests) {
  Scratch s;
  s.write("app.js", "console.warn('from a script', 1 + 1);\nthrow new Error('boom in app.js');\n");
  const std::string url = s.write("index.html", R"(<!doctype html><title>t</title>
<script>console.log('hello', 42); console.error('bad thing');</script>
<img src="missing.png"><script src="app.js"></script><script src="nowhere.js"></script>)");
  Browser b;
  Page p = b.new_page();
  p.navigate(url);
  EXPECT_EQ(p.evaluate("document.title"), "t");
  // The load event has fired, so every subresource has been tried; the events are in.
  bool hello = false, error = false, warn = false, boom = false;
  for (const auto& m : p.console()) {
    if (m.source == "console" && m.level == "log" && m.text == "hello 42") hello = true;
    if (m.source == "console" && m.level == "error" && m.text == "bad thing") error = true;
    if (m.source == "console" && m.level == "warning" && m.text == "from a script 2" && m.url.find("app.js") != std::string::npos &&
        m.line == 1)
      warn = true;
    if (m.source == "exception" && m.text.find("boom in app.js") != std::string::npos && m.line == 2) boom = true;
  }
  EXPECT_TRUE(hello && error && warn && boom) << [&] {
    std::string all;
    for (const auto& m : p.console()) all += m.source + " " + m.level + " " + m.text + " " + m.url + ":" + std::to_string(m.line) + "\n";
    return all;
  }();
  std::set<std::string> failed;
  for (const auto& f : p.failed_requests()) {
    EXPECT_EQ(f.error, "net::ERR_FILE_NOT_FOUND") << f.url;
    failed.insert(fs::path(f.url.substr(7)).filename().string());
  }
  EXPECT_EQ(failed, (std::set<std::string>{"missing.png", "nowhere.js"}));
  p.clear_logs();
  EXPECT_TRUE(p.console().empty());
  EXPECT_TRUE(p.failed_requests().empty());
}

TEST(Page, AMissingPageIsAPageErrorNamingIt) {
  Browser b;
  Page p = b.new_page();
  try {
    p.navigate("file:///nonexistent-shadebook-folder/index.html");
    FAIL() << "a missing file loaded";
  } catch (const PageError& e) {
    EXPECT_NE(std::string(e.what()).find("ERR_FILE_NOT_FOUND"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("index.html"), std::string::npos) << e.what();
  }
}

TEST(Page, ClicksRunHandlersAndFollowLinks) {
  Scratch s;
  s.write("second.html", "<!doctype html><title>second</title><p>there</p>");
  const std::string url = s.write("index.html", R"(<!doctype html><title>first</title>
<button id="b" onclick="document.title = 'clicked ' + event.isTrusted">press</button>
<div style="height: 3000px"></div><a id="far" href="second.html">a link below the fold</a>
<span id="empty"></span>)");
  Browser b;
  Page p = b.new_page();
  p.navigate(url);
  p.click("#b");
  EXPECT_EQ(p.evaluate("document.title"), "clicked true");  // a real (trusted) mouse event
  p.click("#far", true);                                    // scrolled into view, then its load
  EXPECT_EQ(p.evaluate("document.title"), "second");
  EXPECT_THROW(p.click("#nothing-like-this"), PageError);
  p.navigate(url);
  EXPECT_THROW(p.click("#empty"), PageError);  // no area
}

TEST(Page, ScreenshotsAreThePngOfTheViewportOrTheWholePage) {
  Scratch s;
  const std::string url =
      s.write("red.html", "<!doctype html><style>body{margin:0;background:#f00}</style><div style='height:900px'></div>");
  Browser b;
  Page p = b.new_page();
  p.set_viewport(320, 200);
  p.navigate(url);
  auto size = [](const std::string& png) {
    EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
    EXPECT_EQ(png.substr(12, 4), "IHDR");
    auto be32 = [&](std::size_t at) {
      return static_cast<unsigned char>(png[at]) << 24 | static_cast<unsigned char>(png[at + 1]) << 16 |
             static_cast<unsigned char>(png[at + 2]) << 8 | static_cast<unsigned char>(png[at + 3]);
    };
    return std::pair<int, int>(be32(16), be32(20));
  };
  EXPECT_EQ(size(p.screenshot()), std::make_pair(320, 200));
  // The whole page: every row of it, as wide as its content (the viewport less its scroll bar).
  const int content_width = p.evaluate("document.documentElement.scrollWidth").get<int>();
  EXPECT_LE(content_width, 320);
  EXPECT_EQ(size(p.screenshot(true)), std::make_pair(content_width, 900));
}

TEST(Page, ScriptsReturnValuesAwaitPromisesAndThrowWithTheirText) {
  Browser b;
  Page p = b.new_page();
  EXPECT_EQ(p.evaluate("[1, 'a', {x: 2.5}]"), nlohmann::json::parse(R"([1, "a", {"x": 2.5}])"));
  EXPECT_EQ(p.evaluate("new Promise(r => setTimeout(() => r(7), 5))"), 7);
  EXPECT_TRUE(p.evaluate("undefined").is_null());
  try {
    p.evaluate("\n(() => { throw new TypeError('not like this'); })()");
    FAIL();
  } catch (const PageError& e) {
    EXPECT_NE(std::string(e.what()).find("TypeError: not like this"), std::string::npos) << e.what();
  }
  EXPECT_THROW(p.call("No.suchMethod"), ProtocolError);
  EXPECT_EQ(p.evaluate("6 * 7"), 42);  // the page goes on after both
}

TEST(Page, AFileInputHandsThePageAFilesBytes) {
  Scratch s;
  std::string bytes;
  for (int i = 0; i < 3 << 20; ++i) bytes += static_cast<char>((i * 7 + i / 256) & 255);  // 3 MiB, every byte value
  const fs::path data = s.dir / "data.bin";
  std::ofstream(data, std::ios::binary) << bytes;
  Browser b;
  Page p = b.new_page();
  p.evaluate("document.body.innerHTML = '<input type=file id=f>'");
  p.set_input_files("#f", {data.string()});
  const auto got = p.evaluate(R"(document.getElementById('f').files[0].arrayBuffer().then((b) => {
    const u = new Uint8Array(b);
    let sum = 0;
    for (let i = 0; i < u.length; ++i) sum = (sum * 31 + u[i]) % 1000000007;
    return [u.length, sum];
  }))");
  long long sum = 0;
  for (unsigned char c : bytes) sum = (sum * 31 + c) % 1000000007;
  EXPECT_EQ(got, nlohmann::json::array({static_cast<long long>(bytes.size()), sum}));
  EXPECT_THROW(p.set_input_files("#nothing", {data.string()}), PageError);
}

TEST(Browser, AHungScriptTimesOutAndTheBrowserIsStillKilledAndReaped) {
  Browser b;
  const pid_t pid = b.pid();
  Page p = b.new_page();
  EXPECT_THROW(p.evaluate("for (;;) {}", milliseconds(1500)), Timeout);
  EXPECT_TRUE(b.alive());  // a stuck page is not a dead browser
  b.kill();
  EXPECT_FALSE(b.alive());
  EXPECT_TRUE(process_gone(pid));
  EXPECT_THROW(p.evaluate("1"), Crashed);
}

TEST(Browser, AKilledBrowserIsCrashedWithHowItEndedNotAHang) {
  Browser b;
  const std::string profile = b.profile();
  Page p = b.new_page();
  ASSERT_EQ(::kill(b.pid(), SIGKILL), 0);
  try {
    p.evaluate("1 + 1");
    FAIL() << "a killed browser answered";
  } catch (const Crashed& e) {
    EXPECT_NE(std::string(e.what()).find("killed by signal 9"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("Runtime.evaluate"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(b.alive());
  EXPECT_FALSE(fs::exists(profile));
  EXPECT_THROW(b.new_page(), Crashed);
}

TEST(Page, ACrashedRendererIsCrashedAndTheBrowserGoesOn) {
  Browser b;
  Page p = b.new_page();
  EXPECT_THROW(p.call("Page.crash", nlohmann::json::object(), milliseconds(20000)), Crashed);
  EXPECT_THROW(p.evaluate("1"), Crashed);
  Page q = b.new_page();
  EXPECT_EQ(q.evaluate("1 + 2"), 3);
}

TEST(Browser, AProgramThatIsMissingExitsOrNeverAnswersIsAnErrorAndIsReaped) {
  Scratch s;
  try {
    Options o;
    o.executable = "/nonexistent/chromium";
    Browser b(o);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/chromium"), std::string::npos) << e.what();
  }
  const fs::path quits = s.dir / "quits.sh", mute = s.dir / "mute.sh", pidfile = s.dir / "pid";
  std::ofstream(quits) << "#!/bin/sh\necho 'cannot open display' >&2\nexit 3\n";
  std::ofstream(mute) << "#!/bin/sh\necho $$ > '" << pidfile.string() << "'\nexec sleep 60\n";
  fs::permissions(quits, fs::perms::owner_all);
  fs::permissions(mute, fs::perms::owner_all);
  try {
    Options o;
    o.executable = quits.string();
    Browser b(o);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("exit status 3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("cannot open display"), std::string::npos) << e.what();
  }
  try {
    Options o;
    o.executable = mute.string();
    o.start_timeout = milliseconds(1000);
    Browser b(o);
    FAIL();
  } catch (const Timeout& e) {
    EXPECT_NE(std::string(e.what()).find("did not answer"), std::string::npos) << e.what();
  }
  std::ifstream in(pidfile);
  pid_t pid = 0;
  ASSERT_TRUE(in >> pid);
  EXPECT_TRUE(process_gone(pid)) << "the program that never answered (pid " << pid << ") is still running";
}

}  // namespace
}  // namespace shadebook::browser
