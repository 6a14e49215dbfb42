// tests/harness/library_test.cpp: the library's conformance, one test per function x backend x
// driver x target x stage, so a failure names its configuration. Each configuration runs once per
// process (all its cells together, in a worker), so ctest runs this binary as one test.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "cells.hpp"
#include "known_failures.hpp"
#include "shadebook/harness/runner.hpp"

namespace shadebook::harness {
namespace {

const std::string kRoot = SHADEBOOK_SOURCE_DIR "/glsl";

using testing::Cell;

const Library& library() {
  static const Library lib = scan_library(kRoot);
  return lib;
}

// HLSL cells (every function's shadebook export --lang hlsl) where an engine runs HLSL kernels:
// egl/llvmpipe through GL_ARB_gl_spirv, vulkan/lavapipe as glslang writes the SPIR-V.
const std::vector<std::string> kHlslOn{"egl/llvmpipe", "vulkan/lavapipe"};

const RunOptions& options_for(const Cell& c) {
  static std::map<std::string, RunOptions> per_config;
  const std::string config = c.backend + "/" + c.driver;
  auto [it, fresh] = per_config.try_emplace(config);
  if (fresh) {
    it->second.glsl_root = kRoot;
    it->second.samples = testing::suite_samples(c.backend);
    if (std::find(kHlslOn.begin(), kHlslOn.end(), config) != kHlslOn.end()) it->second.langs = {"glsl", "hlsl"};
  }
  return it->second;
}

const std::vector<Result>& results_for(const Cell& c) { return testing::run_once(c, library(), options_for(c)); }

class Conformance : public ::testing::TestWithParam<Cell> {};

TEST_P(Conformance, MatchesItsReferenceWithinBudget) {
  const Cell& c = GetParam();
  const auto& results = results_for(c);
  const Result* r = testing::find_result(results, c);
  ASSERT_NE(r, nullptr) << "no result for " << c.key << " (" << results.size() << " results; first: "
                        << (results.empty() ? "none" : describe(results.front())) << ")";
  ASSERT_NE(r->status, Status::error) << describe(*r);  // a context, compile or reference problem
  EXPECT_GE(r->samples, testing::suite_samples(c.backend));
  EXPECT_TRUE(testing::renderer_is(c.driver, r->renderer)) << r->renderer;
  std::string known = testing::known_reason(*r);
  if (!known.empty()) {
    if (r->pass()) std::printf("fixed: %s %s/%s %s passes; remove it from harness/known_deviations.txt\n", c.key.c_str(),
                               c.backend.c_str(), c.driver.c_str(), r->target.c_str());
    else std::printf("known failure (%s):\n%s", known.c_str(), describe(*r).c_str());
    return;
  }
  EXPECT_TRUE(r->pass()) << describe(*r);
}

INSTANTIATE_TEST_SUITE_P(Stages, Conformance, ::testing::ValuesIn(testing::cells_of(library(), kHlslOn)),
                         [](const auto& i) { return testing::cell_name(i.param); });

TEST(LibraryCoverage, EveryPublicFunctionHasAReferenceAndAContract) {
  Library lib = scan_library(kRoot);
  ASSERT_FALSE(lib.functions().empty()) << "no library under " << kRoot;
  for (const auto& e : lib.errors()) ADD_FAILURE() << e;
  for (const Function* f : lib.functions()) {
    EXPECT_NE(Registry::library().find(f->sig.key()), nullptr)
        << f->file << ":" << f->sig.line << ": " << f->sig.key() << " has no line in harness/src/registry.cpp";
    EXPECT_FALSE(f->contract.targets.empty()) << f->file << ": " << f->sig.key() << " claims no target";
  }
}

}  // namespace
}  // namespace shadebook::harness
