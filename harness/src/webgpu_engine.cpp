// harness/src/webgpu_engine.cpp: the webgpu engine: Chromium's WebGPU (Dawn and Tint on
// SwiftShader's Vulkan) in a headless browser (shadebook::browser), driven over the DevTools
// protocol: the WGSL cells of `shadebook check --lang wgsl`.
//
// Each function's WGSL export runs in its WGSL kernel (wgsl_kernel.hpp) in the compute and
// fragment stages, over the same inputs, references and budgets as its GLSL cells; the page
// (webgpu_page.js) compiles (Tint's messages come back from getCompilationInfo, validation errors
// from error scopes), dispatches or draws and reads the storage buffer back, bit for bit.
//
// The browser runs with --enable-unsafe-webgpu --enable-features=Vulkan beside WebGL's SwiftShader
// flags, and the page asks for the fallback adapter (SwiftShader). A browser that is missing, too
// old, or has no WebGPU fails the engine with what to install or which flag is missing: every cell
// of the configuration is then an error row with that reason, and the other configurations run. A
// kernel that does not finish within the kernel timeout, or a lost device, is an error naming the
// function; the browser is killed (a hung device is never asked to destroy() itself: the GPU
// process seizes up) and the next kernel starts another (page_host.hpp).
#include <chrono>
#include <cstring>
#include <memory>
#include <set>

#include "engines.hpp"
#include "page_host.hpp"
#include "shadebook/browser/browser.hpp"
#include "shadebook/harness/gl.hpp"
#include "shadebook/harness/wgsl_kernel.hpp"
#include "shadebook/io/text.hpp"
#include "staging.hpp"
#include "webgl_page.hpp"  // generated: kWebgpuPage, the text of webgpu_page.js

namespace shadebook::harness {

namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;

// GPUAdapter.info, which the engine reads, is in Chromium 127 and later; this engine was measured
// on Chromium 156.
constexpr int kOldestChromium = 127;

class WebgpuEngine : public Engine {
 public:
  WebgpuEngine(const Config& c, const EngineOptions& o) : options_(o), host_(make_host(c, o, info_)) { config_ = c; }
  std::unique_ptr<Session> open(pp::Target, Stage, std::string& why) override {
    why = "WebGPU runs WGSL only: its cells are check --lang wgsl's";
    return nullptr;
  }
  std::unique_ptr<Session> open(const std::string& language, Stage s, std::string& why) override;

  json evaluate(const std::string& expression, const std::string& what) { return host_.evaluate(expression, what); }
  void send_inputs(const std::string& key, const std::vector<float>& floats, const std::string& what) {
    host_.send_inputs(key, floats, what);
  }
  int ready() { return host_.ready(); }
  const std::string& product() const { return host_.product(); }
  const json& adapter() const { return info_; }
  const EngineOptions& options() const { return options_; }

 private:
  static PageHost make_host(const Config& c, const EngineOptions& o, json& info) {
    if (c.driver != "swiftshader") throw EngineError("webgpu: unknown driver '" + c.driver + "' (swiftshader)");
    if (browser::find_executable().empty())
      throw EngineError("webgpu: no browser: install Debian's chromium-headless-shell (apt-get install "
                        "chromium-headless-shell), or set SHADEBOOK_CHROMIUM to a Chromium program");
    browser::Options bo;
    bo.webgpu = true;
    // Every browser this engine starts (again after a kill) must run WebGPU on SwiftShader.
    return PageHost("webgpu", kWebgpuPage, bo, o.kernel_timeout_s, [&info](browser::Browser& b, browser::Page& p) {
      const std::string product = b.version();
      if (std::string why = webgpu_browser_unsupported(product); !why.empty()) throw EngineError(why);
      info = p.evaluate("sbGpu.open()");
    }, true);
  }
  EngineOptions options_;
  json info_;  // the adapter (before host_: the start hook writes it)
  PageHost host_;
};

class WebgpuSession : public Session {
 public:
  WebgpuSession(WebgpuEngine& e, Stage s) : e_(e), stage_(s) { ensure_device(); }
  void compile(const Function& fn, const StructTable&) override {
    throw EngineError("the webgpu engine runs WGSL kernels only (" + fn.sig.display() + ")");
  }
  std::vector<float> run(const Function& fn, const StructTable&, const std::vector<float>&, std::size_t) override {
    throw EngineError("the webgpu engine runs WGSL kernels only (" + fn.sig.display() + ")");
  }
  std::vector<float> run(const Function& fn, const StructTable& structs, const Kernel& k, const std::vector<float>& inputs,
                         std::size_t count) override;
  const Timings& timings() const override { return timings_; }
  void reset_timings() override { timings_ = {}; }

 private:
  void ensure_device() {
    if (e_.ready() == generation_) return;
    const json info = e_.evaluate("sbGpu.open()", "opening the WebGPU device");
    generation_ = e_.ready();
    compiled_.clear();
    info_.platform = e_.product() + ", WebGPU";
    info_.renderer = info.value("vendor", "") + " / " + info.value("architecture", "") +
                     (info.value("description", "").empty() ? "" : " (" + info.value("description", "") + ")");
    info_.version = "WGSL (Dawn, Tint)";
  }
  std::string program(const Function& fn, const StructTable& structs, const Kernel& k);

  WebgpuEngine& e_;
  Stage stage_;
  Timings timings_;
  int generation_ = 0;
  std::set<std::string> compiled_;
};

// Tint's message at `line` (of the kernel) as the file and line it is about: the export's own
// lines (line 1 of the kernel is the wrapper's comment), or the harness's wrapper after it.
std::string where(const KernelText& kernel, const Kernel& k, int line, int column) {
  const int export_end = wgsl_export_lines(kernel);
  if (line >= 2 && line <= export_end)
    return "<shadebook export --lang wgsl of " + k.function + ">:" + std::to_string(line - 1) + ":" + std::to_string(column);
  return "<the harness's WGSL kernel>:" + std::to_string(line) + ":" + std::to_string(column);
}

std::string line_of(const std::string& text, int line) {
  std::size_t at = 0;
  for (int i = 1; i < line && at != std::string::npos; ++i) {
    at = text.find('\n', at);
    if (at != std::string::npos) ++at;
  }
  if (at == std::string::npos || at >= text.size()) return "";
  return text.substr(at, text.find('\n', at) - at);
}

std::string WebgpuSession::program(const Function& fn, const StructTable& structs, const Kernel& k) {
  const auto t0 = Clock::now();
  const KernelText text = generate_wgsl(fn, structs, k.text, k.function, stage_);
  const std::string key = fn.file + "|" + fn.sig.key() + "|" + std::string(stage_name(stage_)) + "|" +
                          std::to_string(std::hash<std::string>{}(text.wrapper));
  const auto t1 = Clock::now();
  timings_.generate += std::chrono::duration<double>(t1 - t0).count();
  if (compiled_.count(key)) return key;
  const std::string what = std::string(stage_name(stage_)) + " WGSL kernel of " + fn.sig.display();
  const json spec{{"key", key}, {"code", text.wrapper}, {"stage", std::string(stage_name(stage_))}};
  const json r = e_.evaluate("sbGpu.program(" + spec.dump(-1, ' ', false, json::error_handler_t::replace) + ")",
                             "compiling the " + what);
  if (!r.value("ok", false)) {
    std::string log;
    for (const auto& m : r.value("messages", json::array())) {
      const int line = m.value("line", 0), column = m.value("column", 0);
      log += where(text, k, line, column) + ": " + m.value("type", "error") + ": " + m.value("text", "") + "\n";
      if (const std::string l = line_of(text.wrapper, line); !l.empty()) log += "    " + l + "\n";
    }
    if (const std::string f = r.value("failure", ""); !f.empty()) log += "WebGPU validation: " + f + "\n";
    throw CompileError("the " + what + " does not compile (Tint, WebGPU):\n" + log);
  }
  timings_.compile += std::chrono::duration<double>(Clock::now() - t1).count();
  ++timings_.programs;
  compiled_.insert(key);
  return key;
}

std::vector<float> WebgpuSession::run(const Function& fn, const StructTable& structs, const Kernel& k,
                                      const std::vector<float>& inputs, std::size_t count) {
  if (k.language != "wgsl") return Session::run(fn, structs, k, inputs, count);
  ensure_device();
  const Layout l = layout_of(fn.sig, structs);
  const staging::Sizes z(l, e_.options().grid);
  const std::string prog = program(fn, structs, k);
  timings_.samples += count;
  auto t0 = Clock::now();
  std::vector<float> packed(count * z.in_chunks * 4);
  staging::pack_elements(inputs, 0, count, z.in_floats, z.in_chunks, packed);
  const std::string key = inputs_key(fn, packed);
  const json spec{{"inputs", key},
                  {"program", prog},
                  {"stage", std::string(stage_name(stage_))},
                  {"count", count},
                  {"width", e_.options().grid.width},
                  {"group", kComputeGroup},
                  {"out_chunks", z.out_chunks}};
  const std::string expression = "sbGpu.run(" + spec.dump() + ")";
  const std::string what = "running the " + std::string(stage_name(stage_)) + " WGSL kernel of " + fn.sig.display();
  timings_.upload += std::chrono::duration<double>(Clock::now() - t0).count();
  json r = e_.evaluate(expression, what);
  if (r.is_object() && r.value("need_inputs", false)) {
    t0 = Clock::now();
    e_.send_inputs(key, packed, "handing the page the inputs of " + fn.sig.display());
    timings_.upload += std::chrono::duration<double>(Clock::now() - t0).count();
    r = e_.evaluate(expression, what);
  }
  std::string bytes;
  const std::size_t floats = count * z.out_chunks * 4;
  if (!r.is_object() || !r.contains("data") || !r["data"].is_string() || !io::base64_decode(r["data"].get<std::string>(), bytes) ||
      bytes.size() != floats * sizeof(float))
    throw EngineError("webgpu: the page sent back no (or not " + std::to_string(floats) + ") float32 results for " +
                      fn.sig.display());
  const json& ms = r.value("ms", json::object());
  auto page = [&](const char* k2) { return ms.value(k2, 0.0) / 1e3; };
  timings_.execute += page("draw");
  timings_.readback += page("read") + page("encode");
  if (const auto& u = r.value("uncaptured", json::array()); !u.empty())
    throw EngineError("webgpu: " + what + ": WebGPU error: " + u[0].get<std::string>());
  std::vector<float> elements(floats), out(count * z.out_floats);
  std::memcpy(elements.data(), bytes.data(), bytes.size());
  staging::unpack_elements(elements.data(), 0, count, z.out_chunks, z.out_floats, out);
  return out;
}

std::unique_ptr<Session> WebgpuEngine::open(const std::string& language, Stage s, std::string& why) {
  if (language != "wgsl") return Engine::open(language, s, why);
  why = wgsl_stage_unsupported(s);
  if (!why.empty()) return nullptr;
  return std::make_unique<WebgpuSession>(*this, s);
}

}  // namespace

std::string webgpu_browser_unsupported(const std::string& product) {
  const auto slash = product.find('/');
  const int major = slash == std::string::npos ? 0 : std::atoi(product.c_str() + slash + 1);
  if (major >= kOldestChromium) return "";
  return "webgpu: " + (product.empty() ? std::string("the browser") : product) + " is older than Chromium " +
         std::to_string(kOldestChromium) + ", the first whose WebGPU this engine reads (GPUAdapter.info): install a newer "
         "chromium-headless-shell (Debian's, or SHADEBOOK_CHROMIUM)";
}

std::unique_ptr<Engine> open_webgpu_engine(const Config& c, const EngineOptions& o) {
  return std::make_unique<WebgpuEngine>(c, o);
}

}  // namespace shadebook::harness
