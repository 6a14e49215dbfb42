// harness/src/page_host.cpp: the browser and page behind the webgl and webgpu engines.
#include "page_host.hpp"

#include <stdlib.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "shadebook/io/text.hpp"
#include "webgl_page.hpp"  // generated: kPageIo

namespace shadebook::harness {

std::string floats_base64(const float* data, std::size_t n) {
  return io::base64_encode(std::string_view(reinterpret_cast<const char*>(data), n * sizeof(float)));
}

std::string inputs_key(const Function& fn, const std::vector<float>& floats) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&](const void* p, std::size_t n) {
    for (const unsigned char* b = static_cast<const unsigned char*>(p); n--; ++b) h = (h ^ *b) * 1099511628211ull;
  };
  const std::string fkey = fn.file + "|" + fn.sig.key();
  mix(fkey.data(), fkey.size());
  mix(floats.data(), floats.size() * sizeof(float));
  char hex[24];
  std::snprintf(hex, sizeof hex, "sb-%016llx", static_cast<unsigned long long>(h));
  return hex;
}

PageHost::PageHost(std::string name, std::string_view script, browser::Options options, int timeout_s, Started started,
                   bool secure)
    : name_(std::move(name)), script_(script), options_(std::move(options)), timeout_s_(timeout_s), started_(std::move(started)),
      secure_(secure) {
  options_.timeout = std::chrono::seconds(timeout_s_);
  start();  // a browser that cannot start fails the whole configuration, with its reason
}

PageHost::~PageHost() {
  page_.reset();
  browser_.reset();
  std::error_code ec;
  if (!scratch_.empty()) std::filesystem::remove_all(scratch_, ec);
}

template <typename F>
void PageHost::with_page(const std::string& what, F&& f) {
  if (!browser_) start();
  try {
    f(*page_);
  } catch (const browser::PageError& e) {
    throw EngineError(name_ + ": " + what + ": " + e.what());
  } catch (const browser::Error& e) {
    const bool hung = dynamic_cast<const browser::Timeout*>(&e) != nullptr;
    page_.reset();
    browser_->kill();
    browser_.reset();
    throw EngineError(name_ + ": the browser " + (hung ? "did not answer" : "crashed") + " while " + what + " (" + e.what() +
                      "); it was killed, and the next kernel starts another");
  }
}

nlohmann::json PageHost::evaluate(const std::string& expression, const std::string& what) {
  nlohmann::json r;
  with_page(what, [&](browser::Page& p) { r = p.evaluate(expression, std::chrono::seconds(timeout_s_)); });
  return r;
}

void PageHost::send_inputs(const std::string& key, const std::vector<float>& floats, const std::string& what) {
  for (const auto& old : sent_files_) std::filesystem::remove(old);
  sent_files_.clear();
  const std::string path = scratch_ + "/" + key + ".bin";
  {
    std::ofstream f(path, std::ios::binary);
    f.write(reinterpret_cast<const char*>(floats.data()), static_cast<std::streamsize>(floats.size() * sizeof(float)));
    if (!f) throw EngineError(name_ + ": cannot write the inputs to " + path);
  }
  sent_files_.push_back(path);
  with_page(what, [&](browser::Page& p) { p.set_input_files("#sb-inputs", {path}, std::chrono::seconds(timeout_s_)); });
}

int PageHost::ready() {
  if (!browser_) start();
  return generation_;
}

void PageHost::start() {
  if (scratch_.empty()) {
    std::string t = (std::filesystem::temp_directory_path() / ("shadebook-" + name_ + "-XXXXXX")).string();
    if (!::mkdtemp(t.data())) throw EngineError(name_ + ": cannot create a folder for the inputs under " + t);
    scratch_ = t;
  }
  try {
    browser_ = std::make_unique<browser::Browser>(options_);
    product_ = browser_->version();
    page_.emplace(browser_->new_page());
    if (secure_) {
      const std::string doc = scratch_ + "/page.html";
      std::ofstream(doc) << "<!doctype html><meta charset=\"utf-8\"><title>shadebook " << name_ << "</title>\n";
      page_->navigate("file://" + doc);
    }
    page_->evaluate(std::string(kPageIo) + "\n" + script_ + "\n'ready'");
    if (started_) started_(*browser_, *page_);
  } catch (const std::exception& e) {
    page_.reset();
    browser_.reset();
    throw EngineError(name_ + ": cannot start the browser: " + e.what());
  }
  ++generation_;
}

}  // namespace shadebook::harness
