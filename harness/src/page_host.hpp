// harness/src/page_host.hpp: the browser and page behind the webgl and webgpu engines (not
// installed).
//
// One headless Chromium (shadebook::browser) per engine, one page holding the engine's page script
// (page_io.js, then the engine's own). Every call into the page has the kernel timeout: a script
// that throws is an EngineError with its message (the page goes on); a browser that crashes or does
// not answer is killed and reaped (never asked to clean up: a hung GPU device is left to die with
// its process), the call is an EngineError naming what it was doing, and the next call starts a
// fresh browser (generation() tells the sessions that their page state is gone).
#pragma once

#include <sys/types.h>

#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "shadebook/browser/browser.hpp"
#include "shadebook/harness/engine.hpp"

namespace shadebook::harness {

class PageHost {
 public:
  // `name`: the engine's, at the head of its errors ("webgl"); `script`: the page's (page_io.js is
  // evaluated before it); `options`: the browser's (the deadlines are set from `timeout_s`).
  // `started`, when given, runs on the page of every new browser, after the script (the engine's
  // own checks of what it needs); an exception it throws fails the start.
  // `secure`: the page is a file:// document (a secure context, which WebGPU needs) rather than
  // about:blank.
  using Started = std::function<void(browser::Browser&, browser::Page&)>;
  PageHost(std::string name, std::string_view script, browser::Options options, int timeout_s, Started started = {},
           bool secure = false);
  ~PageHost();

  // Evaluates `expression` in the page within the timeout; errors as above, naming `what`.
  nlohmann::json evaluate(const std::string& expression, const std::string& what);
  // Hands the page floats as the file `<key>.bin` on its file input (page_io.js's texelsOf reads it).
  void send_inputs(const std::string& key, const std::vector<float>& floats, const std::string& what);
  // Starts a browser when the last one was killed; the generation of the one running now.
  int ready();
  const std::string& product() const { return product_; }  // "HeadlessChrome/156.0.8078.159"
  pid_t browser_pid() const { return browser_ ? browser_->pid() : -1; }

 private:
  template <typename F>
  void with_page(const std::string& what, F&& f);
  void start();

  std::string name_;
  std::string script_;
  browser::Options options_;
  int timeout_s_;
  Started started_;
  bool secure_;
  std::unique_ptr<browser::Browser> browser_;
  std::optional<browser::Page> page_;
  std::string product_;
  int generation_ = 0;
  std::string scratch_;                 // the input files handed to the page
  std::vector<std::string> sent_files_;
};

// The floats' bytes in base64 (what a page's JSON carries).
std::string floats_base64(const float* data, std::size_t n);
// The name a page keeps a function's input floats under ("sb-" and 16 hex digits): FNV-1a over
// the function's file and signature and the floats' bytes, so that the same inputs are sent once.
std::string inputs_key(const Function& fn, const std::vector<float>& floats);

}  // namespace shadebook::harness
