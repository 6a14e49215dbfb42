// tests/harness/library_test.cpp: the library's conformance, one test per function x backend x
// driver x target x stage, so a failure names its configuration. Each configuration runs once per
// process (all its cells together, in a worker), so ctest runs this binary as one test.
#include <gtest/gtest.h>

#include <map>

#include "known_failures.hpp"
#include "shadebook/harness/runner.hpp"

namespace shadebook::harness {
namespace {

const std::string kRoot = SHADEBOOK_SOURCE_DIR "/glsl";

struct Cell {
  std::string key, file, backend, driver;
  pp::Target target;
  Stage stage;
};

std::string sanitize(const std::string& s) {
  std::string o;
  for (char c : s) o += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return o;
}

std::vector<Cell> cells() {
  std::vector<Cell> out;
  Library lib = scan_library(kRoot);
  for (const Function* f : lib.functions())
    for (const auto& b : backend_names())
      for (std::string d : {"llvmpipe", "softpipe"})
        for (auto t : f->contract.targets)
          for (Stage s : RunOptions{}.stages)  // the default: every stage
            if (unsupported_reason({b, d}, t, s).empty()) out.push_back({f->sig.key(), f->file, b, d, t, s});
  return out;
}

const std::vector<Result>& results_for(const std::string& backend, const std::string& driver) {
  static std::map<std::string, std::vector<Result>> cache;
  static const Library lib = scan_library(kRoot);
  auto& slot = cache[backend + "/" + driver];
  if (slot.empty()) {
    RunOptions o;
    o.glsl_root = kRoot;
    slot = run_isolated({{backend, driver}}, lib, o);
  }
  return slot;
}

class Conformance : public ::testing::TestWithParam<Cell> {};

TEST_P(Conformance, MatchesItsReferenceWithinBudget) {
  const Cell& c = GetParam();
  const auto& results = results_for(c.backend, c.driver);
  const Result* r = nullptr;
  for (const auto& x : results)
    if (x.key == c.key && x.file == c.file && x.target == pp::target_name(c.target) && x.stage == stage_name(c.stage))
      r = &x;
  ASSERT_NE(r, nullptr) << "no result for " << c.key << " (" << results.size() << " results; first: "
                        << (results.empty() ? "none" : describe(results.front())) << ")";
  ASSERT_NE(r->status, Status::error) << describe(*r);  // a context, compile or reference problem
  EXPECT_GE(r->samples, 16384u);
  std::string known = testing::known_reason(*r);
  if (!known.empty()) {
    if (r->pass()) std::printf("fixed: %s %s/%s %s passes; remove it from harness/known_deviations.txt\n", c.key.c_str(),
                               c.backend.c_str(), c.driver.c_str(), r->target.c_str());
    else std::printf("known failure (%s):\n%s", known.c_str(), describe(*r).c_str());
    return;
  }
  EXPECT_TRUE(r->pass()) << describe(*r);
}

INSTANTIATE_TEST_SUITE_P(Stages, Conformance, ::testing::ValuesIn(cells()), [](const auto& i) {
  const Cell& c = i.param;
  return sanitize(c.key) + "_" + c.backend + "_" + c.driver + "_" + std::string(pp::target_name(c.target)) + "_" +
         std::string(stage_name(c.stage));
});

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
