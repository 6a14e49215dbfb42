// tests/harness/toy_test.cpp: the whole harness (parser, generator, executor, oracle, runner) on
// the toy library in tests/harness/data/toy, parameterised over function x backend x driver x
// target x stage; and the cases that must fail: a wrong reference, a kernel that does not compile.
#include <gtest/gtest.h>

#include <map>
#include <tuple>

#include "cells.hpp"
#include "shadebook/harness/engine.hpp"
#include "shadebook/harness/executor.hpp"
#include "shadebook/harness/runner.hpp"
#include "toy_registry.hpp"
#include "worker.hpp"

namespace shadebook::harness {
namespace {

using testing::toy_registry;
using testing::toy_root;

using testing::Cell;

const Library& toy_library() {
  static const Library lib = scan_library(toy_root());
  return lib;
}

// One run per configuration, shared by every cell of it in this process.
const std::vector<Result>& results_for(const Cell& c) {
  static const Registry reg = toy_registry();
  static std::map<std::string, RunOptions> per_backend;
  auto [it, fresh] = per_backend.try_emplace(c.backend);
  if (fresh) {
    it->second.glsl_root = toy_root();
    it->second.registry = &reg;
    it->second.samples = testing::suite_samples(c.backend);
  }
  return testing::run_once(c, toy_library(), it->second);
}

class Toy : public ::testing::TestWithParam<Cell> {};

TEST_P(Toy, MatchesItsReferenceWithinBudget) {
  const Cell& c = GetParam();
  const auto& results = results_for(c);
  const Result* r = testing::find_result(results, c);
  std::string all;
  for (const auto& x : results) all += describe(x);
  ASSERT_NE(r, nullptr) << "no result for " << c.key << "; the run gave:\n" << all;
  EXPECT_TRUE(r->pass()) << describe(*r);
  EXPECT_GE(r->samples, testing::suite_samples(c.backend));
  EXPECT_GT(r->in_domain, testing::suite_samples(c.backend));
  EXPECT_TRUE(testing::renderer_is(c.driver, r->renderer)) << r->renderer;
}

INSTANTIATE_TEST_SUITE_P(Stages, Toy, ::testing::ValuesIn(testing::cells_of(toy_library())),
                         [](const auto& i) { return testing::cell_name(i.param); });

TEST(ToyMustFail, AWrongReferenceFailsThatFunctionOnly) {
  // A reference with a dropped term: the GPU is right, the oracle must still notice the mismatch.
  Registry reg = toy_registry();
  reg.bind("sb_toyRotate", +[](glm::dmat3 m, glm::dvec3 v) { return glm::transpose(m) * v; });
  Library lib = scan_library(toy_root());
  RunOptions o;
  o.glsl_root = toy_root();
  o.registry = &reg;
  o.targets = {pp::Target::gl330};
  o.samples = 4096;
  auto results = run_isolated({{"egl", "llvmpipe"}}, lib, o);
  ASSERT_FALSE(results.empty());
  for (const auto& r : results) {
    if (r.status == Status::unsupported) continue;  // gl330 has no compute stage
    if (r.name == "sb_toyRotate") {
      EXPECT_EQ(r.status, Status::fail) << describe(r);
      EXPECT_GT(r.budget_ratio, 1000.0) << describe(r);
      EXPECT_NE(describe(r).find("m = (0x"), std::string::npos) << describe(r);  // the worst input, in %a
    } else {
      EXPECT_TRUE(r.pass()) << describe(r);
    }
  }
}

TEST(ToyMustFail, AKernelThatDoesNotCompileNamesTheLibraryLine) {
  // Whichever way the kernel reaches the driver (GLSL in every stage, or SPIR-V that glslang
  // compiled for vk450), the error names the library file and line.
  const std::string root = SHADEBOOK_SOURCE_DIR "/tests/harness/data/broken";
  const std::pair<pp::Target, Stage> ways[] = {{pp::Target::gl330, Stage::frag}, {pp::Target::gl120, Stage::vert},
                                               {pp::Target::vk450, Stage::frag}, {pp::Target::vk450, Stage::comp}};
  for (auto [target, stage] : ways) {
    SCOPED_TRACE(std::string(pp::target_name(target)) + " " + std::string(stage_name(stage)));
    auto r = testing::in_child("llvmpipe", [&, target = target, stage = stage] {
      Library lib = scan_library(root);
      auto b = open_backend("egl", "llvmpipe");
      auto ctx = b->create(request_for(target, stage));
      Executor ex(*ctx, root);
      std::vector<float> in(4, 0.f);
      ex.run(*lib.functions().at(0), lib.structs, target, stage, in, 1);
      return std::string("compiled");
    });
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.output.find("shadebook/broken.glsl:6:"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("error"), std::string::npos) << r.output;
    if (target == pp::Target::vk450) {
      EXPECT_NE(r.output.find("SPIR-V"), std::string::npos) << r.output;
    }
  }
}

TEST(ToyMustFail, AKernelThatDoesNotCompileNamesTheLibraryLineOnEveryEngine) {
  // The other engines compile the same kernels their own way (glslang for the Vulkan client;
  // ANGLE in the browser): their errors name the library's file and line too.
  const std::string root = SHADEBOOK_SOURCE_DIR "/tests/harness/data/broken";
  const std::tuple<Config, pp::Target, Stage, const char*> ways[] = {
      {{"vulkan", "lavapipe"}, pp::Target::vk450, Stage::comp, "Vulkan client"},
      {{"vulkan", "lavapipe"}, pp::Target::vk450, Stage::frag, "Vulkan client"},
      {{"vulkan", "lavapipe"}, pp::Target::vk450, Stage::vert, "Vulkan client"},
      {{"webgl", "swiftshader"}, pp::Target::es100, Stage::frag, "ANGLE"},
      {{"webgl", "swiftshader"}, pp::Target::es100, Stage::vert, "ANGLE"},
      {{"webgl", "swiftshader"}, pp::Target::es300, Stage::frag, "ANGLE"},
      {{"webgl", "swiftshader"}, pp::Target::es300, Stage::vert, "ANGLE"}};
  for (const auto& [config, target, stage, says] : ways) {
    SCOPED_TRACE(config.name() + " " + std::string(pp::target_name(target)) + " " + std::string(stage_name(stage)));
    auto r = testing::in_child(config.driver, [&, config = config, target = target, stage = stage] {
      Library lib = scan_library(root);
      EngineOptions eo;
      eo.glsl_root = root;
      auto engine = open_engine(config, eo);
      std::string why;
      auto session = engine->open(target, stage, why);
      if (!session) return "not applicable: " + why;
      std::vector<float> in(4, 0.f);
      session->run(*lib.functions().at(0), lib.structs, in, 1);
      return std::string("compiled");
    });
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.output.find("shadebook/broken.glsl:6:"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("error"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(says), std::string::npos) << r.output;
  }
}

TEST(ToyMustFail, AFunctionWithoutReferenceIsAnError) {
  Registry empty;
  Library lib = scan_library(toy_root());
  RunOptions o;
  o.glsl_root = toy_root();
  o.registry = &empty;
  o.targets = {pp::Target::gl330};
  o.filters = {"sb_toyLight"};
  o.stages = {Stage::frag};
  auto results = run_isolated({{"egl", "llvmpipe"}}, lib, o);
  ASSERT_EQ(results.size(), 1u);
  EXPECT_EQ(results[0].status, Status::error);
  EXPECT_NE(results[0].message.find("no CPU reference bound to sb_toyLight(vec3,vec3,float)"), std::string::npos)
      << results[0].message;
}

}  // namespace
}  // namespace shadebook::harness
