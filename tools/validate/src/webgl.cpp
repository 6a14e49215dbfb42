// The webgl1 and webgl2 targets: the same flattened units the glslang checks get, compiled by
// ANGLE in a headless Chromium (shadebook::browser), so a web project's CI learns what only a
// browser would have told it. ANGLE's info log has glslang's shape ("ERROR: S:L: 'token' : ..."),
// so the same take_log maps it to the user's file, line and column with the include chain.
#include <chrono>
#include <memory>
#include <optional>

#include "internal.hpp"
#include "shadebook/browser/browser.hpp"

namespace shadebook::validate {

std::string_view web_target_name(WebTarget t) { return t == WebTarget::webgl1 ? "webgl1" : "webgl2"; }

std::optional<WebTarget> parse_web_target(std::string_view s) {
  if (s == "webgl1") return WebTarget::webgl1;
  if (s == "webgl2") return WebTarget::webgl2;
  return std::nullopt;
}

pp::Target web_target_base(WebTarget t) { return t == WebTarget::webgl1 ? pp::Target::es100 : pp::Target::es300; }

namespace {

using nlohmann::json;

// Compiles a batch of units in the page: one WebGL 1 and one WebGL 2 context, kept across batches,
// with every extension the browser offers enabled (as a page that asked for them would have).
constexpr const char* kCompile = R"js(
((units) => {
  const ctx = globalThis.sbValidate || (globalThis.sbValidate = {});
  const get = (v) => {
    if (!ctx[v]) {
      const gl = document.createElement('canvas').getContext(v === 2 ? 'webgl2' : 'webgl');
      if (!gl) throw new Error('the browser makes no WebGL ' + v + ' context');
      for (const e of gl.getSupportedExtensions()) gl.getExtension(e);
      ctx[v] = gl;
    }
    return ctx[v];
  };
  return units.map((u) => {
    const gl = get(u.version);
    const s = gl.createShader(u.vertex ? gl.VERTEX_SHADER : gl.FRAGMENT_SHADER);
    gl.shaderSource(s, u.text);
    gl.compileShader(s);
    const ok = gl.getShaderParameter(s, gl.COMPILE_STATUS) === true;
    const log = gl.getShaderInfoLog(s) || '';
    gl.deleteShader(s);
    if (gl.isContextLost()) throw new Error('the WebGL ' + u.version + ' context was lost');
    return {ok, log};
  });
}))js";

constexpr std::size_t kBatchBytes = 4u << 20;  // of shader text per round trip

void fail(Check& c, const std::string& path, const std::string& message) {
  c.compiled = false;
  c.diagnostics.push_back({pp::Severity::error, path, 0, 0, message, {}, {}});
}

}  // namespace

void compile_webgl(std::vector<WebUnit>& units, compile::SourceCache& sources, int timeout_s) {
  std::vector<WebUnit*> todo;
  for (auto& u : units) {
    const Stage s = u.in.stage;
    if (s == Stage::comp || s == Stage::geom || s == Stage::tesc || s == Stage::tese) {
      fail(*u.check, u.in.path, std::string("WebGL has no ") + std::string(stage_name(s)) + " shaders (" +
                                    std::string(web_target_name(u.target)) + ")");
      continue;
    }
    todo.push_back(&u);
  }
  if (todo.empty()) return;
  std::unique_ptr<browser::Browser> b;
  std::optional<browser::Page> page;
  std::string broken;  // why the browser cannot compile (the rest of the units fail with it)
  try {
    browser::Options bo;
    bo.timeout = std::chrono::seconds(timeout_s);
    b = std::make_unique<browser::Browser>(bo);
    page.emplace(b->new_page());
  } catch (const browser::Error& e) {
    broken = std::string("cannot compile for WebGL: ") + e.what();
  }
  std::size_t next = 0;
  while (next < todo.size()) {
    std::size_t end = next, bytes = 0;
    json batch = json::array();
    while (end < todo.size() && (end == next || bytes + todo[end]->text->size() < kBatchBytes)) {
      const WebUnit& u = *todo[end];
      bytes += u.text->size();
      batch.push_back({{"version", u.target == WebTarget::webgl1 ? 1 : 2}, {"vertex", u.in.stage == Stage::vert}, {"text", *u.text}});
      ++end;
    }
    const auto t0 = std::chrono::steady_clock::now();
    json results;
    if (broken.empty()) {
      try {
        results = page->evaluate(std::string(kCompile) + "(" + batch.dump(-1, ' ', false, json::error_handler_t::replace) + ")");
      } catch (const browser::Error& e) {
        broken = std::string("the browser failed compiling for WebGL: ") + e.what();
        page.reset();
        b->kill();  // a crashed or hung browser: the rest of the units fail with its reason
      }
    }
    const double each = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() /
                        static_cast<double>(end - next);
    for (std::size_t i = next; i < end; ++i) {
      WebUnit& u = *todo[i];
      u.check->seconds += each;
      if (!broken.empty() || !results.is_array() || results.size() != end - next) {
        fail(*u.check, u.in.path, broken.empty() ? "the browser sent back no WebGL compile results" : broken);
        continue;
      }
      const json& r = results[i - next];
      const std::string log = r.value("log", "");
      compile::take_log(log.c_str(), *u.map, u.in, sources, u.check->diagnostics);
      u.check->compiled = r.value("ok", false);
      if (!u.check->compiled && u.check->diagnostics.empty())
        fail(*u.check, u.in.path, "ANGLE rejected it for " + std::string(web_target_name(u.target)) + " (no log)");
    }
    next = end;
  }
}

}  // namespace shadebook::validate
