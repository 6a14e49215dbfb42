// tests/tools/cli/shard_test.cpp: check --shard K/N, validate --shard K/N and report merge
// (tools/cli/shard.cpp, check_shard.cpp, validate_shard.cpp, cmd_report.cpp): the shares are
// deterministic and balanced by cost, three shards merged give exactly the unsharded report (every
// format; the seconds aside), and every bad input is an error that names it.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <nlohmann/json.hpp>
#include <numeric>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "../../../tools/cli/shard.hpp"
#include "../validate/support.hpp"

using nlohmann::json;
using ::testing::HasSubstr;
namespace shard = shadebook::cli::shard;

namespace {

// --- the share ----------------------------------------------------------------------------------

TEST(ShardSpec, ParsesKOfN) {
  std::string err;
  auto s = shard::parse("2/3", err);
  ASSERT_TRUE(s) << err;
  EXPECT_EQ(s->index, 2u);
  EXPECT_EQ(s->count, 3u);
  EXPECT_TRUE(shard::parse("1/1", err));
  struct Bad {
    const char* text;
    const char* says;
  };
  for (const Bad& b : std::vector<Bad>{{"0/3", "K must be a whole number from 1 to 3, not '0'"},
                                       {"4/3", "K must be a whole number from 1 to 3, not '4'"},
                                       {"1/0", "N must be a whole number from 1 to 100000, not '0'"},
                                       {"3", "is not K/N"},
                                       {"1/3/4", "is not K/N"},
                                       {"a/3", "not 'a'"},
                                       {"-1/3", "not '-1'"},
                                       {"1/", "not ''"},
                                       {" 1/3", "not ' 1'"}}) {
    err.clear();
    EXPECT_FALSE(shard::parse(b.text, err)) << b.text;
    EXPECT_THAT(err, HasSubstr(b.says)) << b.text;
  }
}

TEST(Partition, DeterministicBalancedByCostNotCount) {
  // One unit costs as much as the other nine together: it is a shard of its own.
  std::vector<double> costs{1, 1, 1, 9, 1, 1, 1, 1, 1, 1};
  auto owner = shard::partition(costs, 2);
  EXPECT_EQ(owner, shard::partition(costs, 2));
  EXPECT_EQ(std::count(owner.begin(), owner.end(), owner[3]), 1);
  // Many units of mixed cost: every shard gets some, and the largest share is within the largest
  // unit of the mean (what longest-processing-time-first guarantees).
  std::vector<double> mixed;
  for (int i = 0; i < 200; ++i) mixed.push_back(0.01 + (i * 7919 % 101) / 10.0);
  for (unsigned n : {1u, 2u, 3u, 7u, 50u}) {
    auto o = shard::partition(mixed, n);
    std::vector<double> load(n, 0);
    for (std::size_t u = 0; u < o.size(); ++u) {
      ASSERT_LT(o[u], n);
      load[o[u]] += mixed[u];
    }
    const double mean = std::accumulate(load.begin(), load.end(), 0.0) / n;
    EXPECT_LE(*std::max_element(load.begin(), load.end()), mean + *std::max_element(mixed.begin(), mixed.end())) << n;
    for (double l : load) EXPECT_GT(l, 0) << n;
  }
  // Units that cost nothing are dealt out too: no shard is left empty.
  auto zeros = shard::partition(std::vector<double>(5, 0.0), 5);
  std::sort(zeros.begin(), zeros.end());
  EXPECT_EQ(zeros, (std::vector<unsigned>{0, 1, 2, 3, 4}));
}

// --- validate -------------------------------------------------------------------------------------

struct ValidateShards : ::testing::Test {
  sbtest::Scratch s{std::string("shard_") + ::testing::UnitTest::GetInstance()->current_test_info()->name()};
  sbtest::Run run(const std::string& args) { return sbtest::shadebook(args, s.dir.string()); }
  void SetUp() override {
    const std::string head = "/* %s\n * targets:  gl110 gl330 es300 */\n";
    auto lib = [&](const std::string& name, const std::string& body) {
      std::string h = head;
      h.replace(h.find("%s"), 2, name);
      s.write("glsl/shadebook/" + name, h + body);
    };
    // uses.glsl calls sb_base without including it (not self-contained: it fails alone and passes
    // inside a.glsl, which comes first in the run and, with three shards, in another shard).
    lib("a.glsl", "#include \"base.glsl\"\n#include \"uses.glsl\"\nfloat sb_a(float x) { return sb_uses(x); }\n");
    lib("base.glsl", "#ifndef SB_BASE\n#define SB_BASE\nfloat sb_base(float x) { return x; }\n#endif\n");
    lib("bad.glsl", "float sb_bad(float x) { return vec2(x); }\n");
    for (int i = 0; i < 6; ++i)
      lib("f" + std::to_string(i) + ".glsl", "#include \"base.glsl\"\nfloat sb_f" + std::to_string(i) + "(float x) { return sb_base(x) * " +
                                               std::to_string(i) + ".0; }\n");
    lib("uses.glsl", "#ifndef SB_USES\n#define SB_USES\nfloat sb_uses(float x) { return sb_base(x); }\n#endif\n");
    s.write("shader.frag", "#version 330 core\nout vec4 o;\nvoid main() { o = vec4(1.0); }\n");
  }
  // The three shards' JSON reports of `args`, then merged in `format`.
  sbtest::Run sharded(const std::string& args, const std::string& format) {
    std::string files;
    for (int k = 1; k <= 3; ++k) {
      auto r = run("validate " + args + " --shard " + std::to_string(k) + "/3 --format json -o v" + std::to_string(k) + ".json");
      EXPECT_LE(r.rc, 1) << r.err;
      files += " v" + std::to_string(k) + ".json";
    }
    return run("report merge --format " + format + files);
  }
};

// Times and seconds differ from run to run; nothing else may.
std::string without_times(std::string x) {
  x = std::regex_replace(x, std::regex("\"seconds\": [0-9.e+-]+"), "\"seconds\": 0");
  x = std::regex_replace(x, std::regex("time=\"[0-9.e+-]+\""), "time=\"0\"");
  return x;
}

TEST_F(ValidateShards, ThreeShardsMergedAreTheUnshardedRun) {
  const std::string args = "glsl shader.frag no/such.glsl";
  for (const char* format : {"json", "junit", "sarif", "text"}) {
    auto whole = run(std::string("validate --format ") + format + " " + args);
    EXPECT_EQ(whole.rc, 1) << whole.err;  // bad.glsl and the missing path
    auto merged = sharded(args, format);
    EXPECT_EQ(merged.rc, whole.rc) << format << ": " << merged.err;
    EXPECT_EQ(without_times(merged.out), without_times(whole.out)) << format;
    EXPECT_EQ(merged.err, whole.err) << format;  // text: the findings on stderr, the summary on stdout
  }
  // The case that needs every shard: uses.glsl is not self-contained because a.glsl, in another
  // shard, includes it after base.glsl.
  auto merged = sharded(args, "json");
  EXPECT_THAT(merged.out, HasSubstr("not self-contained: fails on its own for gl110 but compiles when glsl/shadebook/a.glsl includes it first"));
  auto matrix = run("validate --matrix " + args);
  auto merged_matrix = sharded("--matrix " + args, "md");
  EXPECT_EQ(merged_matrix.out, matrix.out);
  // --werror turns it into an error in the merged report as in the unsharded one.
  auto werror = run("validate --werror --format json " + args);
  EXPECT_EQ(without_times(sharded("--werror " + args, "json").out), without_times(werror.out));
}

TEST_F(ValidateShards, SharesAreDeterministicAndBalancedByCost) {
  // One file as large as all the others together: one shard has it alone.
  std::string big = "/* big.glsl\n * targets:  gl110 gl330 es300 */\n";
  for (int i = 0; i < 400; ++i) big += "float sb_big" + std::to_string(i) + "(float x) { return x * " + std::to_string(i) + ".0; }\n";
  s.write("glsl/shadebook/big.glsl", big);
  std::vector<std::vector<std::string>> shares;
  for (int k = 1; k <= 2; ++k) {
    auto r = run("validate --format json --shard " + std::to_string(k) + "/2 glsl");
    ASSERT_LE(r.rc, 1) << r.err;
    const json j = json::parse(r.out);
    ASSERT_TRUE(j.contains("shard")) << r.out;
    std::vector<std::string> mine;
    for (const auto& f : j["files"]) mine.push_back(f["path"]);
    shares.push_back(mine);
    EXPECT_EQ(run("validate --format json --shard " + std::to_string(k) + "/2 glsl").out.substr(0, 20), r.out.substr(0, 20));
  }
  const auto& with_big = std::find(shares[0].begin(), shares[0].end(), "glsl/shadebook/big.glsl") != shares[0].end() ? shares[0] : shares[1];
  EXPECT_EQ(with_big, (std::vector<std::string>{"glsl/shadebook/big.glsl"}));
  EXPECT_EQ(shares[0].size() + shares[1].size(), 11u);
  // The same shares again (no clock, no order of starting).
  for (int k = 1; k <= 2; ++k) {
    const json j = json::parse(run("validate --format json --shard " + std::to_string(k) + "/2 glsl").out);
    std::vector<std::string> mine;
    for (const auto& f : j["files"]) mine.push_back(f["path"]);
    EXPECT_EQ(mine, shares[static_cast<std::size_t>(k - 1)]);
  }
  // Measured costs from an earlier report (--costs) are used instead of the estimates.
  ASSERT_LE(run("validate --format json -o whole.json glsl").rc, 1);
  auto r = run("validate --format json --shard 1/2 --costs whole.json glsl");
  ASSERT_LE(r.rc, 1) << r.err;
  EXPECT_THAT(json::parse(r.out)["shard"]["cost"]["source"].get<std::string>(), HasSubstr("seconds measured in whole.json"));
}

TEST_F(ValidateShards, BadShardOptions) {
  for (const char* spec : {"0/3", "4/3", "3", "a/3", "1/0", "1/3/4"}) {
    auto r = run(std::string("validate --shard ") + spec + " glsl");
    EXPECT_EQ(r.rc, 2) << spec;
    EXPECT_THAT(r.err, HasSubstr(std::string("--shard '") + spec + "'")) << spec << ": " << r.err;
  }
  auto many = run("validate --shard 1/50 glsl");
  EXPECT_EQ(many.rc, 2);
  EXPECT_THAT(many.err, HasSubstr("only 10 files to share out among 50 shards"));
  s.write("text.json", "{\"tool\": \"shadebook validate\"}");
  auto costs = run("validate --shard 1/2 --costs nothere.json glsl");
  EXPECT_EQ(costs.rc, 2);
  EXPECT_THAT(costs.err, HasSubstr("nothere.json: error: cannot read"));
}

TEST_F(ValidateShards, BadMergeInputsAreErrorsNamingTheFile) {
  for (int k = 1; k <= 3; ++k)
    ASSERT_LE(run("validate --format json --shard " + std::to_string(k) + "/3 -o v" + std::to_string(k) + ".json glsl").rc, 1);
  ASSERT_LE(run("validate --format json --shard 2/3 --targets gl330 -o other2.json glsl").rc, 1);
  ASSERT_LE(run("validate --format json --shard 2/2 -o half2.json glsl").rc, 1);
  ASSERT_LE(run("validate --format json -o whole.json glsl").rc, 1);
  s.write("broken.json", "{\n  \"tool\": \"shadebook validate\",\n  \"files\": [\n}\n");
  s.write("list.json", "[1, 2, 3]\n");
  s.write("notes.txt", "shadebook\n");
  struct Case {
    std::string files, says;
  };
  for (const Case& c : std::vector<Case>{
           {"v1.json v2.json broken.json", "broken.json:4:1: error: not a JSON report: syntax error"},
           {"v1.json notes.txt v3.json", "notes.txt:1:1: error: not a JSON report"},
           {"v1.json list.json", "list.json: error: not a shadebook JSON report"},
           {"v1.json v2.json nothere.json", "nothere.json: error: cannot read: No such file or directory"},
           {"v1.json whole.json", "whole.json: error: not a shard's report (no \"shard\" object)"},
           {"v1.json other2.json v3.json", "other2.json: error: not a shard of the same run as v1.json: \"target_list\""},
           {"v1.json half2.json", "half2.json: error: shard 2/2 of a run split 2 ways, but v1.json is shard 1/3"},
           {"v1.json v2.json v2.json v3.json", "v2.json: error: shard 2/3 again (v2.json is shard 2/3)"},
           {"v1.json v3.json", "error: shard 2/3 missing; given: v1.json (1/3), v3.json (3/3)"},
           {"v2.json", "error: shards 1/3, 3/3 missing"},
       }) {
    auto r = run("report merge -o merged.json " + c.files);
    EXPECT_EQ(r.rc, 2) << c.files;
    EXPECT_THAT(r.err, HasSubstr(c.says)) << c.files;
    EXPECT_FALSE(std::filesystem::exists(s.path("merged.json"))) << c.files;  // nothing written
  }
  // A format validate's reports do not have.
  auto html = run("report merge --format html v1.json v2.json v3.json");
  EXPECT_EQ(html.rc, 2);
  EXPECT_THAT(html.err, HasSubstr("--format html: the shards are shadebook validate's, whose reports are text, json, junit, sarif or md"));
  EXPECT_EQ(run("report merge").rc, 2);
  EXPECT_EQ(run("report merge --format pdf v1.json").rc, 2);
  EXPECT_EQ(run("report frobnicate").rc, 2);
}

// --- check ----------------------------------------------------------------------------------------

struct CheckShards : ::testing::Test {
  sbtest::Scratch s{std::string("shard_") + ::testing::UnitTest::GetInstance()->current_test_info()->name()};
  sbtest::Run run(const std::string& args) { return sbtest::shadebook(args, s.dir.string()); }
};

// A small check: two files' functions, few samples, EGL's two drivers, three targets (softpipe
// cannot run gl450: rows that are not applicable), every stage.
const std::string kSmallCheck =
    "check --no-validate --backend egl --samples 64 --targets gl330,gl450,es300 --filter shadebook/interpolation/cosine.glsl "
    "--filter shadebook/lighting/lambert.glsl";

std::string without_seconds(std::string x) {
  x = std::regex_replace(x, std::regex("\"seconds\": [0-9.e+-]+,"), "\"seconds\": 0,");
  x = std::regex_replace(x, std::regex(", [0-9]+\\.[0-9] s\\)"), ")");  // "(seed 1592635404, 64 ..., 12.3 s)"
  return x;
}

TEST_F(CheckShards, ThreeShardsMergedAreTheUnshardedRun) {
  auto whole = run(kSmallCheck + " --format json -o whole.json");
  ASSERT_EQ(whole.rc, 0) << whole.err;
  for (int k = 1; k <= 3; ++k) {
    auto r = run(kSmallCheck + " --shard " + std::to_string(k) + "/3 --format json -o c" + std::to_string(k) + ".json");
    ASSERT_EQ(r.rc, 0) << r.err;
  }
  json w = json::parse(sbtest::slurp(s.path("whole.json")));
  // The shares: all five functions, none twice, each shard some.
  std::size_t shared = 0;
  for (int k = 1; k <= 3; ++k) {
    json c = json::parse(sbtest::slurp(s.path("c" + std::to_string(k) + ".json")));
    EXPECT_GT(c["shard"]["assigned"].size(), 0u);
    shared += c["shard"]["assigned"].size();
    EXPECT_EQ(c["shard"]["run"]["units"].size(), 5u);
  }
  EXPECT_EQ(shared, 5u);
  auto merged = run("report merge --format json c2.json c3.json c1.json");  // in any order
  ASSERT_EQ(merged.rc, 0) << merged.err;
  json m = json::parse(merged.out);
  for (json* j : {&w, &m}) {
    j->erase("seconds");
    j->erase("timings");
  }
  EXPECT_EQ(m.dump(1), w.dump(1));
  // The other formats are written by the same writer from the same results and run facts (all in
  // the JSON compared above); the text report, as CI jobs print it, end to end:
  auto text = run("report merge c1.json c2.json c3.json");
  ASSERT_EQ(text.rc, 0) << text.err;
  auto u = run(kSmallCheck);
  ASSERT_EQ(u.rc, 0) << u.err;
  EXPECT_EQ(without_seconds(text.out), without_seconds(u.out));
  for (const char* format : {"md", "html"}) {
    auto a = run(std::string("report merge --format ") + format + " -o m." + format + " c1.json c2.json c3.json");
    EXPECT_EQ(a.rc, 0) << format << ": " << a.err;
    EXPECT_THAT(sbtest::slurp(s.path(std::string("m.") + format)), HasSubstr("sb_lambert")) << format;
  }
  // The merged report says nothing of shards: no "shard" object, no shard note.
  EXPECT_FALSE(m.contains("shard"));
  EXPECT_EQ(merged.out.find("shadebook report merge joins"), std::string::npos);
}

// The README's CI recipe runs the shards with `|| true`: the merge is what turns the job red. A
// copy of the library with one mistake planted in sb_lambert (its N . L sign, as
// tests/harness/planted_test.cpp plants mistakes), checked in three shards: the shard that has
// sb_lambert fails, the others pass, and the merge exits 1 in every format check writes, naming
// the function. (JUnit and SARIF are validate's formats, not check's: merging check shards into
// them is a usage error, exit 2, in MergingCheckAndValidateShardsIsAnError; validate's failing
// merge in text, json, junit and sarif is ValidateShards.ThreeShardsMergedAreTheUnshardedRun.)
TEST_F(CheckShards, AFailingFunctionFailsTheMergeInEveryFormat) {
  namespace fs = std::filesystem;
  fs::copy(SHADEBOOK_SOURCE_DIR "/glsl", s.path("glsl"), fs::copy_options::recursive);
  fs::create_directories(s.path("harness"));  // beside glsl/, where check finds the known deviations
  fs::copy(SHADEBOOK_SOURCE_DIR "/harness/known_deviations.txt", s.path("harness/known_deviations.txt"));
  const std::string lambert = s.path("glsl/shadebook/lighting/lambert.glsl");
  std::string text = sbtest::slurp(lambert);
  const std::string from = "return max(dot(N, L), 0.0);";
  const auto at = text.find(from);
  ASSERT_NE(at, std::string::npos) << "the text to plant the mistake in is gone from lambert.glsl";
  text.replace(at, from.size(), "return max(dot(N, -L), 0.0);");
  s.write("glsl/shadebook/lighting/lambert.glsl", text);
  const std::string planted = kSmallCheck + " --glsl glsl";
  int failing_shards = 0;
  for (int k = 1; k <= 3; ++k) {
    auto r = run(planted + " --shard " + std::to_string(k) + "/3 --format json -o c" + std::to_string(k) + ".json");
    ASSERT_LE(r.rc, 1) << r.err;
    failing_shards += r.rc;
  }
  EXPECT_EQ(failing_shards, 1) << "sb_lambert is in one shard, and only its shard fails";
  for (const char* format : {"text", "json", "md", "html"}) {
    auto m = run(std::string("report merge --format ") + format + " c3.json c1.json c2.json");
    EXPECT_EQ(m.rc, 1) << format << ": the merged check failed, so the merge must exit 1\n" << m.err;
    EXPECT_THAT(m.out, HasSubstr("sb_lambert")) << format;
    // Written to a file (-o), as the recipe's HTML step does: the same exit status.
    auto o = run(std::string("report merge --format ") + format + " -o merged." + format + " c1.json c2.json c3.json");
    EXPECT_EQ(o.rc, 1) << format << " -o: " << o.err;
    EXPECT_THAT(sbtest::slurp(s.path(std::string("merged.") + format)), HasSubstr("sb_lambert")) << format;
  }
  // The merged JSON says which cells failed: sb_lambert's, and only those.
  const json m = json::parse(run("report merge --format json c1.json c2.json c3.json").out);
  std::size_t failed = 0;
  for (const auto& r : m["results"]) {
    if (r["status"] != "pass" && r["status"] != "unsupported") {
      ++failed;
      EXPECT_EQ(r["name"], "sb_lambert") << r.dump();
    }
  }
  EXPECT_GT(failed, 0u);
}

TEST_F(CheckShards, BadShardOptionsAndCostTables) {
  for (const char* spec : {"0/2", "3/2", "2", "x/2"}) {
    auto r = run(kSmallCheck + " --shard " + spec);
    EXPECT_EQ(r.rc, 2) << spec;
    EXPECT_THAT(r.err, HasSubstr(std::string("--shard '") + spec + "'")) << spec << ": " << r.err;
  }
  auto many = run(kSmallCheck + " --shard 1/9");
  EXPECT_EQ(many.rc, 2);
  EXPECT_THAT(many.err, HasSubstr("only 5 functions to share out among 9 shards"));
  s.write("bad.json", "{\"tool\": \"shadebook bench check\", \"format\": \"something else\"}");
  auto bad = run(kSmallCheck + " --shard 1/2 --costs bad.json");
  EXPECT_EQ(bad.rc, 2);
  EXPECT_THAT(bad.err, HasSubstr("bad.json: error: not a cost table of shadebook check"));
  s.write("broken.json", "{\"tool\": ");
  auto broken = run(kSmallCheck + " --shard 1/2 --costs broken.json");
  EXPECT_EQ(broken.rc, 2);
  EXPECT_THAT(broken.err, HasSubstr("broken.json:1:10: error: not a JSON report"));
}

TEST_F(CheckShards, TheCostTableDecidesTheShares) {
  // sb_lambert costs as much as the rest together in this table: it is a shard of its own.
  json t{{"tool", "shadebook bench check"}, {"format", "shadebook check costs"}, {"version", 1}, {"drivers", json::object()}};
  for (const char* d : {"llvmpipe", "softpipe"}) {
    t["drivers"][d]["shadebook/lighting/lambert.glsl|sb_lambert(vec3,vec3)"] = {{"compile_s", 10.0}, {"sample_s", 0.0}};
    for (const char* k : {"sb_cosineInterp(float,float,float)", "sb_cosineInterp(vec2,vec2,float)", "sb_cosineInterp(vec3,vec3,float)",
                          "sb_cosineInterp(vec4,vec4,float)"})
      t["drivers"][d][std::string("shadebook/interpolation/cosine.glsl|") + k] = {{"compile_s", 0.1}, {"sample_s", 0.0}};
  }
  s.write("costs.json", t.dump());
  std::vector<std::size_t> sizes;
  for (int k = 1; k <= 2; ++k) {
    auto r = run(kSmallCheck + " --stages frag --targets gl330 --shard " + std::to_string(k) + "/2 --costs costs.json --format json");
    ASSERT_EQ(r.rc, 0) << r.err;
    json j = json::parse(r.out);
    EXPECT_THAT(j["shard"]["cost"]["source"].get<std::string>(), HasSubstr("costs.json"));
    sizes.push_back(j["shard"]["assigned"].size());
    std::set<std::string> fns;
    for (const auto& x : j["results"]) fns.insert(x["name"]);
    if (fns.count("sb_lambert")) {
      EXPECT_EQ(fns.size(), 1u);
    }
  }
  std::sort(sizes.begin(), sizes.end());
  EXPECT_EQ(sizes, (std::vector<std::size_t>{1, 4}));
}

TEST_F(CheckShards, MergingCheckAndValidateShardsIsAnError) {
  s.write("glsl/shadebook/x.glsl", std::string(sbtest::kCleanLib));
  // The same functions under other names: an overload lives in one file of a library.
  std::string tidy = sbtest::kCleanLib;
  for (std::size_t p; (p = tidy.find("sb_clean")) != std::string::npos;) tidy.replace(p, 8, "sb_tidy");
  for (std::size_t p; (p = tidy.find("CLEAN")) != std::string::npos;) tidy.replace(p, 5, "TIDY");
  s.write("glsl/shadebook/y.glsl", tidy);
  ASSERT_EQ(run("validate --format json --shard 1/2 -o v1.json glsl").rc, 0);
  ASSERT_EQ(run(kSmallCheck + " --stages frag --targets gl330 --shard 2/2 --format json -o c2.json").rc, 0);
  auto r = run("report merge v1.json c2.json");
  EXPECT_EQ(r.rc, 2);
  EXPECT_THAT(r.err, HasSubstr("c2.json: error: a report of shadebook check, but v1.json is one of shadebook validate"));
  ASSERT_EQ(run(kSmallCheck + " --stages frag --targets gl330 --shard 1/2 --format json -o c1.json").rc, 0);
  auto junit = run("report merge --format junit c1.json c2.json");
  EXPECT_EQ(junit.rc, 2);
  EXPECT_THAT(junit.err, HasSubstr("--format junit: the shards are shadebook check's, whose reports are text, json, md or html"));
  std::string fewer = kSmallCheck;
  fewer.replace(fewer.find("--samples 64"), 12, "--samples 32");
  auto other = run(fewer + " --stages frag --targets gl330 --shard 2/2 --format json -o o2.json");
  ASSERT_EQ(other.rc, 0) << other.err;
  auto mismatch = run("report merge c1.json o2.json");
  EXPECT_EQ(mismatch.rc, 2);
  EXPECT_THAT(mismatch.err, HasSubstr("o2.json: error: not a shard of the same run as c1.json: \"samples\" is 32 here and 64 there"));
}

// A merged report equals the unsharded run or is refused: a shard whose results were emptied, cut
// short, given a cell of another shard's share, a cell twice or a configuration the run does not
// have, and every malformed field the JSON reader checks (issue 23), is exit 2 naming the file, and
// nothing is written.
TEST_F(CheckShards, ShardsCutShortEditedOrMalformedAreRefused) {
  const std::string small = kSmallCheck + " --stages frag,vert --targets gl330";
  for (int k = 1; k <= 3; ++k)
    ASSERT_EQ(run(small + " --shard " + std::to_string(k) + "/3 --format json -o c" + std::to_string(k) + ".json").rc, 0);
  ASSERT_EQ(run("report merge -o merged.json c1.json c2.json c3.json").rc, 0);  // the real shards merge
  std::filesystem::remove(s.path("merged.json"));
  const json c1 = json::parse(sbtest::slurp(s.path("c1.json"))), c2 = json::parse(sbtest::slurp(s.path("c2.json")));
  ASSERT_GT(c1["results"].size(), 1u);
  struct Case {
    std::string name, says;
    std::function<void(json&)> edit;
  };
  const std::vector<Case> cases{
      {"emptied", "results for", [](json& j) { j["results"] = json::array(); }},
      {"shortened", "the report is cut short or edited", [](json& j) { j["results"].erase(j["results"].end() - 1); }},
      {"another share's cell", "is not in this shard's share", [&](json& j) { j["results"].push_back(c2["results"][0]); }},
      {"a cell twice", "again", [](json& j) { j["results"].push_back(j["results"][0]); }},
      {"an unknown configuration", "is not a configuration of this run",
       [](json& j) { j["results"][0]["driver"] = "swiftshader"; }},
      {"seconds 1e999", "c1.json:1:", [](json&) {}},
      {"seconds a string", "seconds: expected a number from 0 to 1e+09, got the string \"fast\"",
       [](json& j) { j["seconds"] = "fast"; }},
      {"a key that is a number", "results[0].key: expected a string, got the number 7", [](json& j) { j["results"][0]["key"] = 7; }},
      {"samples a string", "results[0].samples: expected a whole number", [](json& j) { j["results"][0]["samples"] = "many"; }},
      {"count 4294967295", "shard.count: expected a whole number from 1 to 100000, got the number 4294967295",
       [](json& j) { j["shard"]["count"] = 4294967295u; }},
      {"count 1e9", "shard.count: expected a whole number from 1 to 100000, got the number 1e+09",
       [](json& j) { j["shard"]["count"] = 1e9; }},
      {"a unit that is a number", "shard.run.units[0]: expected a string", [](json& j) { j["shard"]["run"]["units"][0] = 3; }},
      {"results an object", "no \"results\"", [](json& j) { j["results"] = json::object(); }},
  };
  for (const Case& c : cases) {
    json j = c1;
    c.edit(j);
    std::string text = j.dump(1);
    if (c.name == "seconds 1e999") text = std::regex_replace(text, std::regex("\"seconds\": [0-9.e+-]+"), "\"seconds\": 1e999");
    s.write("c1.json", text);
    auto r = run("report merge -o merged.json c1.json c2.json c3.json");
    EXPECT_EQ(r.rc, 2) << c.name << ": " << r.err;
    EXPECT_THAT(r.err, HasSubstr(c.says)) << c.name;
    EXPECT_THAT(r.err, HasSubstr("c1.json")) << c.name;
    EXPECT_FALSE(std::filesystem::exists(s.path("merged.json"))) << c.name;
  }
}

}  // namespace
