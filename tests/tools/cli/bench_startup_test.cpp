// shadebook bench include and bench validate report start-up apart, beside both floors (/bin/true
// and the minimal C++ program built beside shadebook): every row measured, the floor found, the
// ratio given. No test asserts a speed (the machine is shared), only that each figure is there.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "../validate/support.hpp"

using nlohmann::json;
using ::testing::HasSubstr;

namespace {

// The program run in a scratch folder of this test binary's own (sbtest::shadebook).
sbtest::Run shadebook(const std::string& args) {
  static const sbtest::Scratch scratch{"bench_startup"};
  return sbtest::shadebook(args, scratch.dir.string());
}

// The start-up object of a bench report: the two floors first, then `commands` rows, each measured.
void expect_startup(const json& up, std::size_t commands) {
  ASSERT_TRUE(up.is_object()) << up;
  EXPECT_GT(up["rounds"].get<int>(), 0);
  EXPECT_TRUE(up.contains("load_average_1min"));
  ASSERT_EQ(up["rows"].size(), 2 + commands) << up.dump(1);
  EXPECT_EQ(up["rows"][0]["what"], "/bin/true");
  EXPECT_THAT(up["rows"][1]["what"].get<std::string>(), HasSubstr("minimal C++ program"));
  for (const auto& r : up["rows"]) {
    const std::string what = r.value("what", "?");
    EXPECT_GT(r["cpu_ms"].get<double>(), 0) << what;
    EXPECT_GT(r["wall_ms"].get<double>(), 0) << what;
    EXPECT_EQ(r["failures"], 0) << what;
    ASSERT_TRUE(r.contains("cpu_over_cxx_floor")) << what;  // the floor was found beside the program
    EXPECT_GT(r["cpu_over_cxx_floor"].get<double>(), 0) << what;
  }
}

TEST(BenchStartup, IncludeReportsStartupBesideBothFloors) {
  const sbtest::Run r = shadebook("bench include --files 12 --sample 2 --repeat 1 --startup-rounds 3 --format json");
  ASSERT_EQ(r.rc, 0) << r.out;
  const json j = json::parse(r.out, nullptr, false);
  ASSERT_FALSE(j.is_discarded()) << r.out;
  expect_startup(j["startup"], 1);
  EXPECT_GT(j["startup_over_cxx_floor"].get<double>(), 0);
  EXPECT_TRUE(j["targets"]["startup_within_1_25x_cxx_floor"].is_boolean());
}

TEST(BenchStartup, OptionsAreInTheHelp) {
  EXPECT_THAT(shadebook("bench include --help").out, HasSubstr("--startup-rounds"));
  EXPECT_THAT(shadebook("bench validate --help").out, HasSubstr("--startup-rounds"));
  EXPECT_EQ(shadebook("bench include --startup-rounds 0").rc, 2);
}

}  // namespace
