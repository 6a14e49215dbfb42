// The preprocessor cross-checked by the driver's own #include (issue 6): every library function,
// compiled once from shadebook's flattened text and once through GL_ARB_shading_language_include
// (glNamedStringARB + glCompileShaderIncludeARB, the driver resolving the includes), gives
// bit-identical results on the same inputs and driver.
#include <gtest/gtest.h>

#include <cstring>

#include "shadebook/harness/executor.hpp"
#include "shadebook/harness/generator.hpp"
#include "shadebook/harness/kernel.hpp"
#include "shadebook/harness/oracle.hpp"
#include "shadebook/harness/runner.hpp"
#include "worker.hpp"

namespace h = shadebook::harness;
namespace pp = shadebook::pp;

namespace {

std::string cross_check(const std::string& driver, pp::Target target) {
  const std::string root = pp::library_glsl_dir();
  h::Library lib = h::scan_library(root);
  auto backend = h::open_backend("egl", driver);
  auto ctx = backend->create(h::request_for(target));
  if (!ctx->gl().CompileShaderIncludeARB) return "no GL_ARB_shading_language_include on " + driver;
  h::Executor flat(*ctx, root), native(*ctx, root);
  native.set_includes(h::Executor::Includes::driver);
  std::string problems;
  int checked = 0;
  for (const h::Function* fn : lib.functions()) {
    const h::Layout l = h::layout_of(fn->sig, lib.structs);
    const h::Inputs in = h::make_inputs(*fn, l, 256, 20261212);
    std::vector<float> a, b;
    try {
      a = flat.run(*fn, lib.structs, target, h::Stage::frag, in.values, in.count);
      b = native.run(*fn, lib.structs, target, h::Stage::frag, in.values, in.count);
    } catch (const std::exception& e) {
      problems += fn->sig.display() + ": " + e.what() + "\n";
      continue;
    }
    ++checked;
    if (a.size() != b.size() || std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) != 0)
      problems += fn->sig.display() + ": the driver-included kernel gives other bits than the flattened one\n";
  }
  if (checked < 90) problems += "only " + std::to_string(checked) + " functions checked\n";
  return problems.empty() ? "identical" : problems;
}

TEST(DriverIncludes, EveryFunctionGivesTheSameBitsAsTheFlattenedTextOnLlvmpipe) {
  auto r = h::testing::in_child("llvmpipe", [] { return cross_check("llvmpipe", pp::Target::gl450); });
  ASSERT_TRUE(r.ok) << r.output;
  EXPECT_EQ(r.output, "identical");
}

TEST(DriverIncludes, EveryFunctionGivesTheSameBitsAsTheFlattenedTextOnSoftpipe) {
  auto r = h::testing::in_child("softpipe", [] { return cross_check("softpipe", pp::Target::gl330); });
  ASSERT_TRUE(r.ok) << r.output;
  EXPECT_EQ(r.output, "identical");
}

}  // namespace
