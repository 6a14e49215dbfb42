// harness/src/gl_engine.cpp: the egl and osmesa engines: a Backend's contexts and the Executor.
#include <memory>

#include "engines.hpp"
#include "shadebook/harness/executor.hpp"
#include "shadebook/harness/hlsl_kernel.hpp"
#include "shadebook/harness/runner.hpp"

namespace shadebook::harness {
namespace {

class GlSession : public Session {
 public:
  GlSession(std::unique_ptr<Context> ctx, const EngineOptions& o, pp::Target t, Stage s)
      : ctx_(std::move(ctx)), ex_(*ctx_, o.glsl_root, o.grid), target_(t), stage_(s) {
    ex_.set_sources(o.sources);
    info_.platform = ctx_->info().platform;
    info_.renderer = ctx_->info().renderer;
    info_.version = ctx_->info().version;
  }
  void compile(const Function& fn, const StructTable& structs) override { ex_.compile(fn, structs, target_, stage_); }
  std::vector<float> run(const Function& fn, const StructTable& structs, const std::vector<float>& inputs,
                         std::size_t count) override {
    return ex_.run(fn, structs, target_, stage_, inputs, count);
  }
  // Several functions per kernel, as many as this context allows (Executor::run_all).
  std::vector<Outcome> run_all(const std::vector<Job>& jobs, const StructTable& structs, const Starting& starting) override {
    return ex_.run_all(jobs, structs, target_, stage_, starting);
  }
  using Session::run;
  std::vector<float> run(const Function& fn, const StructTable& structs, const Kernel& k, const std::vector<float>& inputs,
                         std::size_t count) override {
    if (k.language != "hlsl") return Session::run(fn, structs, k, inputs, count);
    return ex_.run_hlsl(fn, structs, HlslSource{k.text, k.function, k.variant}, stage_, inputs, count);
  }
  const Timings& timings() const override { return ex_.timings(); }
  void reset_timings() override { ex_.reset_timings(); }

 private:
  std::unique_ptr<Context> ctx_;  // before ex_: the executor's GL objects go first
  Executor ex_;
  pp::Target target_;
  Stage stage_;
};

class GlEngine : public Engine {
 public:
  GlEngine(const Config& c, const EngineOptions& o) : options_(o) {
    config_ = c;
    backend_ = open_backend(c.backend, c.driver);
  }
  std::unique_ptr<Session> open(pp::Target t, Stage s, std::string& why) override {
    // One context at a time (backend.hpp): the caller drops the previous session first.
    auto ctx = backend_->create(request_for(t, s));
    // What this context cannot do (compute, GL_ARB_gl_spirv) is unsupported, not an error.
    why = context_unsupported(ctx->info(), t, s);
    if (!why.empty()) return nullptr;
    return std::make_unique<GlSession>(std::move(ctx), options_, t, s);
  }
  // HLSL through GL_ARB_gl_spirv in vk450's GL 4.5 context (the executor's run_hlsl).
  using Engine::open;
  std::unique_ptr<Session> open(const std::string& language, Stage s, std::string& why) override {
    if (language != "hlsl") return Engine::open(language, s, why);
    why = hlsl_stage_unsupported(s);
    if (why.empty()) why = unsupported_reason(config_, pp::Target::vk450, s);
    return why.empty() ? open(pp::Target::vk450, s, why) : nullptr;
  }

 private:
  EngineOptions options_;
  std::unique_ptr<Backend> backend_;
};

}  // namespace

std::unique_ptr<Engine> open_gl_engine(const Config& c, const EngineOptions& o) {
  return std::make_unique<GlEngine>(c, o);
}

}  // namespace shadebook::harness
