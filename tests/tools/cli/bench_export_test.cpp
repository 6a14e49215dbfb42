// shadebook bench export on a sample: every figure of its JSON report is there and positive, the
// HLSL ones (issue 13) included; no test asserts a speed (the machine is shared).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

using nlohmann::json;

namespace {

TEST(BenchExport, SampleReportHasEveryFigureHlslIncluded) {
  std::string out;
  std::FILE* p = ::popen("'" SHADEBOOK_EXE "' bench export --sample 2 --repeat 1 --format json 2>/dev/null", "r");
  ASSERT_NE(p, nullptr);
  char buf[65536];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
  const int st = ::pclose(p);
  ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << out;
  const json j = json::parse(out);
  auto positive = [](const json& side, const std::string& where) {
    for (const char* k : {"median_wall_ms", "median_cpu_ms"})
      EXPECT_TRUE(side.contains(k) && side[k].is_number() && side[k].get<double>() > 0) << where << " " << k << ": " << side.dump();
    EXPECT_EQ(side.value("failures", -1), 0) << where;
  };
  const json& h = j.at("hlsl");
  positive(h.at("per_function").at("hlsl"), "one function, HLSL");
  positive(h.at("per_function").at("glsl"), "one function, GLSL");
  positive(h.at("per_function").at("hlsl_cold"), "one function, HLSL, no index");
  positive(h.at("per_function").at("glsl_cold"), "one function, GLSL, no index");
  positive(h.at("whole_library").at("hlsl"), "the library, HLSL");
  positive(h.at("whole_library").at("glsl"), "the library, GLSL");
  for (const char* k : {"ratio_wall", "ratio_cpu", "median_per_function_ratio", "ratio_cold_wall"})
    EXPECT_GT(h["per_function"].value(k, 0.0), 0.0) << k;
  EXPECT_GT(h["whole_library"].value("ratio_wall", 0.0), 0.0);
  EXPECT_TRUE(j.at("targets").at("hlsl_function_under_3x_glsl").is_boolean());
}

}  // namespace
