// shadebook bench check --quick: every figure of the report is there and positive, for every
// driver; no test asserts a speed (the machine is shared), only that each figure was measured.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "../validate/support.hpp"

using nlohmann::json;
using ::testing::HasSubstr;

namespace {

// The program run in a scratch folder of this test binary's own (sbtest::shadebook).
sbtest::Run shadebook(const std::string& args) {
  static const sbtest::Scratch scratch{"bench_check"};
  return sbtest::shadebook(args, scratch.dir.string());
}

// A number > 0 at j[key] (and a message naming where it is missing).
::testing::AssertionResult positive(const json& j, const std::string& key, const std::string& where) {
  if (!j.contains(key)) return ::testing::AssertionFailure() << where << ": no \"" << key << "\"";
  if (!j[key].is_number()) return ::testing::AssertionFailure() << where << ": \"" << key << "\" is " << j[key].dump();
  if (!(j[key].get<double>() > 0)) return ::testing::AssertionFailure() << where << ": \"" << key << "\" = " << j[key].dump();
  return ::testing::AssertionSuccess();
}

const json* stage(const json& driver, const std::string& s, const std::string& grid) {
  for (const auto& p : driver["passthrough"])
    if (p["stage"] == s && p["grid"] == grid) return &p;
  return nullptr;
}

TEST(BenchCheck, QuickReportHasEveryFigure) {
  const std::string costs = SHADEBOOK_BINARY_DIR "/test-scratch/bench-check-costs.json";
  std::filesystem::create_directories(SHADEBOOK_BINARY_DIR "/test-scratch");
  std::remove(costs.c_str());
  const sbtest::Run r = shadebook("bench check --quick --format json --costs-out '" + costs + "'");
  ASSERT_EQ(r.rc, 0) << r.out;
  const json j = json::parse(r.out, nullptr, false);
  ASSERT_FALSE(j.is_discarded()) << r.out;
  EXPECT_EQ(j["benchmark"], "check");
  EXPECT_TRUE(j["quick"].get<bool>());
  EXPECT_TRUE(j.contains("load_average_1min"));

  ASSERT_EQ(j["drivers"].size(), 6u);
  std::set<std::string> engines;
  for (const auto& d : j["drivers"]) {
    const std::string name = d.value("backend", "?") + "/" + d.value("driver", "?");
    ASSERT_FALSE(d.contains("fatal")) << name << ": " << d["fatal"];
    EXPECT_TRUE(d["errors"].empty()) << name << ": " << d["errors"].dump(1);
    if (d.value("engine", false)) {
      // Vulkan and WebGL: the engine's start, a session per target and stage, the pass-through
      // kernel in every stage, every library function's compile and first draw.
      engines.insert(name);
      EXPECT_TRUE(positive(d, "start_ms", name));
      const std::size_t ways = d["backend"] == "webgl" ? 4 : 3;
      ASSERT_EQ(d["sessions"].size(), ways) << name;
      for (const auto& x : d["sessions"]) EXPECT_TRUE(positive(x, "open_ms", name + " session"));
      ASSERT_EQ(d["passthrough"].size(), ways) << name;
      for (const auto& p : d["passthrough"])
        for (const char* k : {"samples", "samples_per_s", "execute_samples_per_s", "compile_ms", "first_draw_ms"})
          EXPECT_TRUE(positive(p, k, name + " pass-through " + p.value("target", "?") + " " + p.value("stage", "?")));
      EXPECT_EQ(d["compile"]["kernels"].get<int>(), 16) << name;  // --quick: the first sixteen functions
      EXPECT_TRUE(positive(d["compile"], "median_ms", name + " compile"));
      EXPECT_TRUE(positive(d["first_draw"], "median_ms", name + " first draw"));
      continue;
    }
    EXPECT_TRUE(positive(d, "first_context_ms", name));
    EXPECT_TRUE(positive(d, "context_median_ms", name));
    ASSERT_FALSE(d["contexts"].empty()) << name;
    for (const auto& c : d["contexts"]) EXPECT_TRUE(positive(c, "median_ms", name + " " + c.value("request", "?")));

    std::vector<std::pair<std::string, std::string>> stages{{"frag", "128x128"}};
    const bool egl = d["backend"] == "egl";
    if (egl) stages.insert(stages.end(), {{"frag", "1024x1024"}, {"vert", "128x128"}});
    if (egl && d["driver"] == "llvmpipe") stages.push_back({"comp", "128x128"});
    for (const auto& [s, grid] : stages) {
      const json* p = stage(d, s, grid);
      ASSERT_NE(p, nullptr) << name << ": no pass-through " << s << " " << grid;
      const std::string where = name + " pass-through " + s + " " + grid;
      for (const char* k : {"samples", "samples_per_s", "execute_samples_per_s", "compile_ms", "first_draw_ms", "run_s"})
        EXPECT_TRUE(positive(*p, k, where));
    }
    EXPECT_TRUE(positive(*stage(d, "frag", "128x128"), "one_draw_ms", name));
    EXPECT_TRUE(positive(*stage(d, "frag", "128x128"), "one_draw_and_one_sample_ms", name));
    if (!egl) continue;

    EXPECT_TRUE(positive(d["compile"], "kernels", name + " compile"));
    EXPECT_TRUE(positive(d["compile"], "median_ms", name + " compile"));
    EXPECT_TRUE(positive(d["first_draw"], "median_ms", name + " first draw"));
    EXPECT_TRUE(positive(d["check_inputs"], "functions", name + " check inputs"));
    ASSERT_GT(d["functions"].size(), 50u) << name;
    for (const auto& f : d["functions"]) {
      const std::string where = name + " " + f.value("function", "?");
      EXPECT_FALSE(f.contains("error")) << where << ": " << f["error"];
      for (const char* k : {"samples_per_s", "ns_per_sample", "cpu_ns_per_sample", "relative_to_passthrough", "compile_ms"})
        EXPECT_TRUE(positive(f, k, where));
    }
    ASSERT_EQ(d["lighting"].size(), 10u) << name;
    for (const auto& l : d["lighting"])
      for (const char* k : {"library_cpu_ns_per_sample", "notes_cpu_ns_per_sample", "ratio", "library_execute_ns_per_sample",
                            "notes_execute_ns_per_sample"})
        EXPECT_TRUE(positive(l, k, name + " " + l.value("library", "?")));

    // Blinn-Phong against Phong: the figures and a verdict, whichever it is.
    for (const char* which : {"library", "library_given_h", "notes", "notes_given_h"}) {
      ASSERT_TRUE(d["blinn_phong_vs_phong"].contains(which)) << name << ": " << which;
      const json& b = d["blinn_phong_vs_phong"][which];
      const std::string where = name + " blinn-phong vs phong " + which;
      for (const char* k : {"blinn_phong_cpu_ns_per_sample", "phong_cpu_ns_per_sample", "blinn_phong_over_phong"})
        EXPECT_TRUE(positive(b, k, where));
      ASSERT_TRUE(b["blinn_phong_cheaper"].is_boolean()) << where;
      EXPECT_TRUE((std::set<std::string>{"cheaper", "costlier", "within noise"}.count(b.value("verdict", "")))) << where;
      EXPECT_EQ(b["blinn_phong_cheaper"].get<bool>(), b["verdict"] == "cheaper") << where;
    }
  }

  EXPECT_EQ(engines, (std::set<std::string>{"vulkan/lavapipe", "webgl/swiftshader"}));

  // The check, run as a subprocess: its time, split between the harness and the driver.
  const json& c = j["check"];
  ASSERT_FALSE(c.contains("error")) << c["error"];
  EXPECT_EQ(c["status"], 0);
  EXPECT_FALSE(c["full"].get<bool>());
  for (const char* k : {"wall_s", "cpu_s", "validate_s", "prepare_s", "run_isolated_s", "harness_s", "driver_s", "harness_fraction",
                        "driver_fraction"})
    EXPECT_TRUE(positive(c, k, "check"));
  EXPECT_LT(c["harness_fraction"].get<double>() + c["driver_fraction"].get<double>(), 1.0 + 1e-9);
  for (const char* k : {"context_s", "compile_s", "execute_s", "generate_s", "upload_s", "readback_s", "compare_s", "wall_s"})
    EXPECT_TRUE(positive(c["worker_sums_s"], k, "check workers"));
  EXPECT_GE(c["workers"].size(), 4u);  // egl and osmesa, llvmpipe and softpipe (and vendor where there is one)

  for (const auto& w : c["workers"]) {
    const std::string cfg = w.value("config", "?");
    EXPECT_TRUE(positive(w, "cpu_s", "check worker " + cfg));
    // The GL engine times each program's first draw apart (llvmpipe compiles there); the Vulkan
    // and WebGL engines do not split their draws.
    if (cfg.rfind("egl/", 0) == 0 || cfg.rfind("osmesa/", 0) == 0) {
      EXPECT_TRUE(positive(w, "first_draw_s", "check worker " + cfg));
    }
  }

  // The same check cold first (Mesa's shader cache in an empty folder), then warm from its cache.
  const json& cold = j["check_cold"];
  ASSERT_FALSE(cold.contains("error")) << cold["error"];
  EXPECT_EQ(cold["status"], 0);
  EXPECT_EQ(cold["command"], c["command"]);
  EXPECT_THAT(cold.value("cache", ""), HasSubstr("cold"));
  EXPECT_THAT(c.value("cache", ""), HasSubstr("warm"));
  for (const char* k : {"wall_s", "cpu_s", "harness_s", "driver_s"}) EXPECT_TRUE(positive(cold, k, "cold check"));

  // check --lang glsl against --lang all (HLSL too): each language's cold first run and warm median.
  ASSERT_TRUE(c.contains("languages"));
  const json& l = c["languages"];
  for (const char* mode : {"cold", "warm"}) {
    for (const char* lang : {"glsl", "all"}) {
      const std::string where = std::string("check --lang ") + lang + ", " + mode;
      EXPECT_TRUE(positive(l[mode][lang], "wall_s", where));
      EXPECT_TRUE(positive(l[mode][lang], "cpu_s", where));
      EXPECT_EQ(l[mode][lang].value(mode == std::string("cold") ? "status" : "failures", -1), 0) << where;
    }
    EXPECT_TRUE(positive(l[mode], "ratio_wall", mode));
    EXPECT_TRUE(positive(l[mode], "ratio_cpu", mode));
  }
  EXPECT_GT(l["cells"].value("all", 0), l["cells"].value("glsl", 0)) << l.dump();  // the HLSL cells

  // The targets, each with its figure and whether it is met.
  std::set<std::string> names;
  for (const auto& t : j["targets"]) {
    names.insert(t["name"].get<std::string>());
    EXPECT_TRUE(t["met"].is_boolean()) << t;
    EXPECT_TRUE(positive(t, "value", t["name"].get<std::string>()));
  }
  EXPECT_TRUE(names.count("pass-through, llvmpipe, frag (check's 128x128 grid)"));
  for (const char* driver : {"llvmpipe", "softpipe"})
    for (const char* form : {"H per sample", "H given"})
      EXPECT_TRUE(names.count(std::string("Blinn-Phong (") + form + ") cheaper than Phong, " + driver)) << form << driver;
  EXPECT_TRUE(names.count("harness overhead, share of the check's wall time"));

  // The cost table check --shard deals by: every function timed on each EGL driver, positive figures.
  std::ifstream in(costs);
  ASSERT_TRUE(in) << costs;
  const json t = json::parse(in, nullptr, false);
  ASSERT_FALSE(t.is_discarded());
  EXPECT_EQ(t["format"], "shadebook check costs");
  for (const char* d : {"llvmpipe", "softpipe"}) {
    ASSERT_TRUE(t["drivers"].contains(d)) << d;
    EXPECT_GT(t["drivers"][d].size(), 50u) << d;
    for (const auto& [unit, cost] : t["drivers"][d].items()) {
      EXPECT_NE(unit.find(".glsl|sb_"), std::string::npos) << unit;
      EXPECT_TRUE(positive(cost, "compile_s", std::string(d) + " " + unit));
      EXPECT_TRUE(positive(cost, "sample_s", std::string(d) + " " + unit));
    }
  }
  // The engines, timed by kernel: one figure each for every function.
  for (const char* d : {"lavapipe", "swiftshader"}) {
    ASSERT_TRUE(t["defaults"].contains(d)) << d;
    EXPECT_TRUE(positive(t["defaults"][d], "compile_s", d));
    EXPECT_TRUE(positive(t["defaults"][d], "sample_s", d));
  }
  std::remove(costs.c_str());

  for (const char* mode : {"cold", "warm"})
    EXPECT_TRUE(names.count(std::string("check --lang all against --lang glsl, ") + mode + " (wall)")) << mode;
}

TEST(BenchCheck, IsInTheTableAndRejectsUnknownOptions) {
  EXPECT_THAT(shadebook("bench --help").out, HasSubstr("check"));
  EXPECT_THAT(shadebook("bench check --help").out, HasSubstr("--quick"));
  EXPECT_EQ(shadebook("bench check --bogus").rc, 2);
}

}  // namespace
