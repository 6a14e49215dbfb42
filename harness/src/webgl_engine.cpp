// harness/src/webgl_engine.cpp: the webgl engine: Chromium's WebGL (ANGLE on SwiftShader) in a
// headless browser (shadebook::browser), driven over the DevTools protocol.
//
// es100 kernels run through WebGL 1 (OES_texture_float, WEBGL_color_buffer_float and
// WEBGL_draw_buffers: the generator's webgl dialect writes four render targets per pass), es300
// kernels through WebGL 2 (EXT_color_buffer_float; the vertex stage by transform feedback), in the
// fragment and vertex stages: the same generated kernels as every other engine, flattened by the
// same preprocessor, compiled by ANGLE in the page (its log mapped to the library's file and line).
// The page (webgl_page.js) only uploads, draws and reads back: the input texels are packed here
// (staging.hpp) and sent as base64 of their float32 bytes, and the results come back the same
// way, bit for bit.
//
// One browser per engine (a worker process: page_host.hpp, shared with the webgpu engine), one
// page, one WebGL context per session. A browser that crashes or does not answer within the kernel
// timeout is killed and reaped, the function it was running becomes an error naming it, and the
// next kernel starts a fresh browser.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <set>

#include "engines.hpp"
#include "shadebook/browser/browser.hpp"
#include "shadebook/harness/flatten.hpp"
#include "shadebook/harness/gl.hpp"
#include "shadebook/io/text.hpp"
#include "page_host.hpp"
#include "staging.hpp"
#include "webgl_page.hpp"  // generated: kWebglPage, the text of webgl_page.js

namespace shadebook::harness {
namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;

class WebglEngine : public Engine {
 public:
  WebglEngine(const Config& c, const EngineOptions& o) : options_(o), host_(make_host(c, o)) { config_ = c; }
  std::unique_ptr<Session> open(pp::Target t, Stage s, std::string& why) override;
  using Engine::open;

  // The page's calls (page_host.hpp): a script that throws is an EngineError; a browser that
  // crashes or hangs is killed, and the next call starts another.
  json evaluate(const std::string& expression, const std::string& what) { return host_.evaluate(expression, what); }
  void send_inputs(const std::string& key, const std::vector<float>& texels, const std::string& what) {
    host_.send_inputs(key, texels, what);
  }
  int ready() { return host_.ready(); }
  const std::string& product() const { return host_.product(); }
  const EngineOptions& options() const { return options_; }
  pid_t browser_pid() const { return host_.browser_pid(); }

 private:
  static PageHost make_host(const Config& c, const EngineOptions& o) {
    if (c.driver != "swiftshader") throw EngineError("webgl: unknown driver '" + c.driver + "' (swiftshader)");
    return PageHost("webgl", kWebglPage, browser::Options{}, o.kernel_timeout_s);
  }
  EngineOptions options_;
  PageHost host_;
};

class WebglSession : public Session {
 public:
  WebglSession(WebglEngine& e, pp::Target t, Stage s)
      : e_(e), target_(t), stage_(s), version_(t == pp::Target::es300 ? 2 : 1), grid_(e.options().grid),
        flattener_(e.options().glsl_root) {
    ensure_context();
  }
  void compile(const Function& fn, const StructTable& structs) override {
    ensure_context();
    const int n = passes(layout_of(fn.sig, structs), target_, stage_, Dialect::webgl);
    for (int pass = 0; pass < n; ++pass) program(fn, structs, pass);
  }
  std::vector<float> run(const Function& fn, const StructTable& structs, const std::vector<float>& inputs,
                         std::size_t count) override;
  const Timings& timings() const override { return timings_; }
  void reset_timings() override { timings_ = {}; }

 private:
  // The WebGL context of this session in the engine's current browser (a fresh one after a crash).
  void ensure_context() {
    if (e_.ready() == generation_) return;
    const json spec{{"version", version_},
                    {"width", grid_.width},
                    {"height", grid_.height},
                    {"triangle", floats_base64(staging::kTriangle, 6)},
                    {"points", [&] {
                       const auto p = staging::point_vertices(grid_);
                       return floats_base64(p.data(), p.size());
                     }()}};
    const std::string what = "opening a WebGL " + std::to_string(version_) + " context";
    const json info = e_.evaluate("sbHarness.open(" + spec.dump() + ")", what);
    generation_ = e_.ready();
    compiled_.clear();
    info_.platform = e_.product() + ", WebGL " + std::to_string(version_);
    info_.renderer = info.value("renderer", "");
    info_.version = info.value("version", "");
  }
  std::string key(const Function& fn, int pass) const { return fn.file + "|" + fn.sig.key() + "|" + std::to_string(pass); }
  void program(const Function& fn, const StructTable& structs, int pass);

  WebglEngine& e_;
  pp::Target target_;
  Stage stage_;
  int version_;
  Grid grid_;
  Flattener flattener_;
  Timings timings_;
  int generation_ = 0;           // the engine's browser this session's context lives in
  std::set<std::string> compiled_;  // the programs that page has
};

void WebglSession::program(const Function& fn, const StructTable& structs, int pass) {
  const std::string k = key(fn, pass);
  if (compiled_.count(k)) return;
  const auto t0 = Clock::now();
  const KernelText text = generate(fn, structs, target_, stage_, grid_, pass, Dialect::webgl,
                                   find_kernel_source(e_.options().sources, fn, target_));
  const FlatKernel flat = flattener_.flatten(fn, text, target_, stage_, pass);
  const auto t1 = Clock::now();
  timings_.generate += std::chrono::duration<double>(t1 - t0).count();
  const bool vert = stage_ == Stage::vert;
  const json spec{{"key", k},
                  {"vertex", vert ? flat.text : text.other},
                  {"fragment", vert ? text.other : flat.text},
                  {"attributes", text.attributes},
                  {"captured", text.captured}};
  const std::string what = std::string(stage_name(stage_)) + " kernel of " + fn.sig.display() + " for " +
                           std::string(pp::target_name(target_)) + " (WebGL " + std::to_string(version_) + ")";
  const json r = e_.evaluate("sbHarness.program(" + spec.dump(-1, ' ', false, json::error_handler_t::replace) + ")",
                             "compiling the " + what);
  if (!r.value("ok", false)) {
    const std::string shader = r.value("shader", "");
    const std::string log = r.value("log", "");
    // The library's kernel is the stage under test; the other shader is the harness's own.
    const bool kernel = shader == (vert ? "vertex" : "fragment");
    throw CompileError(what + (shader == "link" ? " does not link" : kernel ? " does not compile" : ": the harness's " + shader +
                                                                                                      " shader does not compile") +
                       " (ANGLE):\n" + (kernel || shader == "link" ? flat.map.map_log(log) : log));
  }
  timings_.compile += std::chrono::duration<double>(Clock::now() - t1).count();
  ++timings_.programs;
  compiled_.insert(k);
}

std::vector<float> WebglSession::run(const Function& fn, const StructTable& structs, const std::vector<float>& inputs,
                                     std::size_t count) {
  ensure_context();
  const Layout l = layout_of(fn.sig, structs);
  const staging::Sizes z(l, grid_);
  const int npass = passes(l, target_, stage_, Dialect::webgl);
  const bool feedback = stage_ == Stage::vert && vertex_capture(target_) == VertexCapture::transform_feedback;
  for (int pass = 0; pass < npass; ++pass) program(fn, structs, pass);
  timings_.samples += count;
  auto t0 = Clock::now();
  auto lap = [&](double& into) {
    const auto now = Clock::now();
    into += std::chrono::duration<double>(now - t0).count();
    t0 = now;
  };
  // Every batch's texels, only the rows each fills: the texture's first rows * in_chunks rows.
  std::vector<float> packed(z.per_draw * z.in_chunks * 4), send;
  json batches = json::array(), pass_list = json::array(), programs = json::array();
  const std::size_t W = static_cast<std::size_t>(grid_.width);
  for (std::size_t base = 0; base < count; base += z.per_draw) {
    const std::size_t n = std::min(z.per_draw, count - base), rows = staging::rows_for(n, grid_);
    staging::pack_texture(inputs, base, n, z.in_floats, z.in_chunks, grid_, packed);
    send.insert(send.end(), packed.begin(), packed.begin() + static_cast<std::ptrdiff_t>(rows * z.in_chunks * W * 4));
    batches.push_back({{"n", n}, {"rows", rows}});
  }
  for (int pass = 0; pass < npass; ++pass) {
    programs.push_back(key(fn, pass));
    const int m = max_outputs(target_, stage_, Dialect::webgl);
    pass_list.push_back({{"first", pass * m}, {"chunks", std::min<int>(m, l.out_chunks() - pass * m)}});
  }
  // The page keeps each function's texels (every session runs the same inputs): they are named
  // by their contents, and sent only when the page asks for them.
  const std::string hex = inputs_key(fn, send);
  const json spec{{"inputs", hex},
                  {"programs", programs},
                  {"passes", pass_list},
                  {"capture", feedback ? "feedback" : "targets"},
                  {"points", stage_ == Stage::vert},
                  {"in_chunks", z.in_chunks},
                  {"out_chunks", z.out_chunks},
                  {"out_floats", z.out_floats},
                  {"batches", batches}};
  const std::string expression = "sbHarness.run(" + spec.dump() + ")";
  const std::string what = "running the " + std::string(stage_name(stage_)) + " kernel of " + fn.sig.display() + " for " +
                           std::string(pp::target_name(target_));
  lap(timings_.upload);
  auto sent = Clock::now();
  json r = e_.evaluate(expression, what);
  if (r.is_object() && r.value("need_inputs", false)) {
    e_.send_inputs(hex, send, "handing the page the inputs of " + fn.sig.display());
    sent = Clock::now();
    timings_.upload += std::chrono::duration<double>(sent - t0).count();
    r = e_.evaluate(expression, what);
  }
  const double round_trip = std::chrono::duration<double>(Clock::now() - sent).count();
  std::string bytes;
  if (!r.is_object() || !r.contains("data") || !r["data"].is_string() || !io::base64_decode(r["data"].get<std::string>(), bytes) ||
      bytes.size() != count * z.out_floats * sizeof(float))
    throw EngineError("webgl: the page sent back no (or not " + std::to_string(count * z.out_floats) + ") float32 results for " +
                      fn.sig.display());
  // The page's own split of the round trip; what it does not account for is the protocol's
  // transfer and parsing, half each way.
  const json& ms = r.value("ms", json::object());
  auto page = [&](const char* k) { return ms.value(k, 0.0) / 1e3; };
  const double transfer = std::max(0.0, round_trip - page("decode") - page("upload") - page("draw") - page("read") - page("encode"));
  timings_.upload += page("decode") + page("upload") + transfer / 2;
  timings_.execute += page("draw") + page("read");  // reading back waits for the draws
  timings_.readback += page("encode") + transfer / 2;
  t0 = Clock::now();
  // The page compacted them already: each sample's output floats, in sample order.
  std::vector<float> out(count * z.out_floats);
  std::memcpy(out.data(), bytes.data(), bytes.size());
  lap(timings_.readback);
  return out;
}

std::unique_ptr<Session> WebglEngine::open(pp::Target t, Stage s, std::string& why) {
  if (t != pp::Target::es100 && t != pp::Target::es300) {
    why = "WebGL runs GLSL ES: es100 (WebGL 1) and es300 (WebGL 2) only";
    return nullptr;
  }
  if (s == Stage::comp) {
    why = "WebGL has no compute stage";
    return nullptr;
  }
  return std::make_unique<WebglSession>(*this, t, s);
}

}  // namespace

std::unique_ptr<Engine> open_webgl_engine(const Config& c, const EngineOptions& o) {
  return std::make_unique<WebglEngine>(c, o);
}

}  // namespace shadebook::harness
