// tests/harness/cache_check_test.cpp: check's and validate's results cache as a user meets it,
// through the program: what a change re-runs, that a run from the cache is the run without it,
// each part of the key, nothing stale, and a cache that cannot be used.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>

#include "shadebook/cache/cache.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct Outcome {
  int status = -1;
  std::string out;
};

// `pre` is shell text before the program ("NAME=value", "ulimit -f 1;").
Outcome shell(const std::string& cmd) {
  Outcome r;
  FILE* p = ::popen((cmd + " 2>&1").c_str(), "r");
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) r.out.append(buf, n);
  int st = ::pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Scratch {
  fs::path dir;
  Scratch() {
    std::string t = (fs::temp_directory_path() / "sb_cache_check_XXXXXX").string();
    dir = ::mkdtemp(t.data());
    fs::copy(fs::path(SHADEBOOK_SOURCE_DIR) / "glsl", dir / "glsl", fs::copy_options::recursive);
  }
  ~Scratch() { fs::remove_all(dir); }
  fs::path glsl() const { return dir / "glsl"; }
  fs::path cache() const { return dir / "cache"; }
};

// One configuration, one target and stage, few samples: the lighting family (attenuation.glsl and
// phong_model.glsl, which includes it, among its files).
const std::string kArgs = "--no-validate --backend egl --driver llvmpipe --targets gl330 --stages frag --samples 256 "
                          "--filter 'shadebook/lighting/*' --format json";

struct Check {
  Outcome run;
  json report;
  std::size_t cached = 0, ran = 0;
};

Check check(const Scratch& s, const std::string& extra = "", const std::string& pre = "",
            const std::string& exe = SHADEBOOK_EXE) {
  Check c;
  const fs::path out = s.dir / "report.json";
  fs::remove(out);
  c.run = shell(pre + " '" + exe + "' check " + kArgs + " --glsl '" + s.glsl().string() + "' -o '" + out.string() + "' " + extra);
  if (fs::exists(out)) c.report = json::parse(slurp(out));
  if (c.report.contains("timings") && c.report["timings"].contains("cache")) {
    c.cached = c.report["timings"]["cache"]["cached_functions"];
    c.ran = c.report["timings"]["cache"]["run_functions"];
  }
  return c;
}

std::string with_cache(const Scratch& s) { return "--cache '" + s.cache().string() + "'"; }

std::set<std::string> units(const json& report) {
  std::set<std::string> u;
  for (const auto& r : report["results"]) u.insert(r["file"].get<std::string>() + "|" + r["key"].get<std::string>());
  return u;
}

}  // namespace

// A change to one function re-runs the functions of its file and of the files that include it, no
// others; the report of that run is the report of a run without the cache, field for field; and the
// mistake planted is caught though every other cell came from the cache.
TEST(ResultsCache, AChangeRerunsItsFileAndItsIncludersAndTheReportIsTheFullRuns) {
  Scratch s;
  Check first = check(s, with_cache(s));
  ASSERT_EQ(first.run.status, 0) << first.run.out;
  const std::set<std::string> all = units(first.report);
  ASSERT_GT(all.size(), 10u);
  EXPECT_EQ(first.cached, 0u);
  EXPECT_EQ(first.ran, all.size());

  Check again = check(s, with_cache(s));
  ASSERT_EQ(again.run.status, 0) << again.run.out;
  EXPECT_EQ(again.cached, all.size());
  EXPECT_EQ(again.ran, 0u);
  EXPECT_EQ(again.report["results"], first.report["results"]);
  EXPECT_NE(again.run.out.find("from the results cache"), std::string::npos) << again.run.out;

  // A planted mistake in sb_attenuation.
  const fs::path f = s.glsl() / "shadebook/lighting/attenuation.glsl";
  std::string text = slurp(f);
  const std::string from = "return 1.0 / max(kc + (kl + kq * d) * d, SB_EPSILON);";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), "return 1.0 / max(kc + (kl + kq * d) * d + 0.01, SB_EPSILON);");
  std::ofstream(f, std::ios::binary) << text;
  std::size_t affected = 0;
  for (const auto& u : all)
    if (u.rfind("shadebook/lighting/attenuation.glsl|", 0) == 0 || u.rfind("shadebook/lighting/phong_model.glsl|", 0) == 0)
      ++affected;
  ASSERT_GT(affected, 4u);

  Check changed = check(s, with_cache(s));
  EXPECT_EQ(changed.run.status, 1) << "the planted mistake is caught: " << changed.run.out;
  EXPECT_EQ(changed.ran, affected);
  EXPECT_EQ(changed.cached, all.size() - affected);
  bool caught = false;
  for (const auto& r : changed.report["results"])
    if (r["key"] == "sb_attenuation(float,float,float,float)" && r["status"] == "fail") caught = true;
  EXPECT_TRUE(caught);

  Check full = check(s, "--no-cache");
  EXPECT_EQ(full.run.status, 1);
  EXPECT_FALSE(full.report["timings"].contains("cache"));
  EXPECT_EQ(changed.report["results"], full.report["results"]) << "a run from the cache is the run without it";
  EXPECT_EQ(changed.report["summary"], full.report["summary"]);
}

// Each part of the key, changed, re-runs every function it covers: the seed, the stages (the
// harness's wrappers), a driver's environment, the program itself (another build or version of
// shadebook: here the same program with one byte more).
TEST(ResultsCache, EveryPartOfTheKeyReruns) {
  Scratch s;
  Check first = check(s, with_cache(s));
  ASSERT_EQ(first.run.status, 0) << first.run.out;
  const std::size_t all = units(first.report).size();
  EXPECT_EQ(check(s, with_cache(s)).cached, all);

  EXPECT_EQ(check(s, with_cache(s) + " --seed 7").ran, all) << "the seed";
  EXPECT_EQ(check(s, with_cache(s) + " --samples 300").ran, all) << "the samples";
  EXPECT_EQ(check(s, with_cache(s), "LP_NATIVE_VECTOR_WIDTH=128").ran, all) << "a driver's environment";
  Check stages = check(s, with_cache(s) + " --stages frag,vert");
  EXPECT_EQ(stages.ran, all) << "the stages";
  const fs::path other = s.dir / "shadebook-other";
  fs::copy_file(SHADEBOOK_EXE, other);
  std::ofstream(other, std::ios::binary | std::ios::app) << '\n';
  fs::permissions(other, fs::perms::owner_all);
  Check program = check(s, with_cache(s), "", other.string());
  EXPECT_EQ(program.run.status, 0) << program.run.out;
  EXPECT_EQ(program.ran, all) << "another program";
  EXPECT_EQ(program.report["results"], first.report["results"]);
  // And the first key still finds its entries.
  EXPECT_EQ(check(s, with_cache(s)).cached, all);
  // The same library at another path (another checkout, another CI workspace) is the same key.
  Scratch moved;
  Check elsewhere = check(moved, with_cache(s));
  EXPECT_EQ(elsewhere.cached, all);
  EXPECT_EQ(elsewhere.report["results"], first.report["results"]);
}

// Entries damaged on disk (a disk's fault: a job killed mid-write leaves none, since entries are
// renamed into place) are found, removed and run again; the report is unchanged.
TEST(ResultsCache, DamagedEntriesAreRunAgain) {
  Scratch s;
  Check first = check(s, with_cache(s));
  ASSERT_EQ(first.run.status, 0) << first.run.out;
  std::size_t n = 0;
  for (const auto& e : fs::recursive_directory_iterator(s.cache() / "v1/check"))
    if (e.is_regular_file() && ++n % 2 == 0) fs::resize_file(e.path(), fs::file_size(e.path()) / 2);
  ASSERT_GT(n, 2u);
  Check after = check(s, with_cache(s));
  EXPECT_EQ(after.run.status, 0) << after.run.out;
  EXPECT_EQ(after.ran, n / 2);
  EXPECT_EQ(after.report["results"], first.report["results"]);
  Outcome stats = shell("'" + std::string(SHADEBOOK_EXE) + "' cache stats " + with_cache(s));
  EXPECT_NE(stats.out.find("damaged  " + std::to_string(n / 2)), std::string::npos) << stats.out;
  // cache clear empties it: the next run runs everything.
  EXPECT_EQ(shell("'" + std::string(SHADEBOOK_EXE) + "' cache clear " + with_cache(s)).status, 0);
  EXPECT_EQ(shadebook::cache::Store(shadebook::cache::Options{s.cache().string()}).stats().entries, 0u);
  EXPECT_EQ(check(s, with_cache(s)).ran, n);
}

// A cache that cannot be used is said once, and the check runs without it: a file where the
// folder should be, a disk that fills (a file size limit), a read-only folder (for a user).
TEST(ResultsCache, ACacheThatCannotBeUsedIsSaidOnceAndTheCheckRuns) {
  Scratch s;
  Check plain = check(s, "--no-cache");
  ASSERT_EQ(plain.run.status, 0) << plain.run.out;
  std::ofstream(s.cache()) << "not a folder";
  Check file = check(s, with_cache(s));
  EXPECT_EQ(file.run.status, 0) << file.run.out;
  EXPECT_EQ(file.report["results"], plain.report["results"]);
  EXPECT_NE(file.run.out.find("it is a file, not a folder; it runs without the cache"), std::string::npos) << file.run.out;
  fs::remove(s.cache());

  // A full disk: entries cannot grow past 512 bytes (SIGXFSZ ignored, as a full disk sends none); the
  // report goes to a pipe, which the limit does not bound.
  const fs::path err = s.dir / "full.err";
  const fs::path status = s.dir / "full.status";
  Outcome full = shell("{ (trap '' XFSZ; ulimit -f 1; exec '" + std::string(SHADEBOOK_EXE) + "' check " + kArgs + " --glsl '" +
                       s.glsl().string() + "' " + with_cache(s) + " -o - 2>'" + err.string() + "'); echo $? >&3; } 3>'" +
                       status.string() + "' | cat > '" + (s.dir / "full.json").string() + "'");
  EXPECT_EQ(slurp(status), "0\n") << full.out << slurp(err);
  const std::string said_text = slurp(err);
  std::size_t said = 0;
  for (std::size_t at = 0; (at = said_text.find("the run goes on without it", at)) != std::string::npos; ++at) ++said;
  EXPECT_EQ(said, 1u) << said_text;
  EXPECT_EQ(json::parse(slurp(s.dir / "full.json"))["results"], plain.report["results"]);

  if (::geteuid() != 0) {
    fs::remove_all(s.cache());
    fs::create_directories(s.cache());
    fs::permissions(s.cache(), fs::perms::owner_read | fs::perms::owner_exec);
    Check ro = check(s, with_cache(s));
    EXPECT_EQ(ro.run.status, 0) << ro.run.out;
    EXPECT_NE(ro.run.out.find("Permission denied"), std::string::npos) << ro.run.out;
    fs::permissions(s.cache(), fs::perms::owner_all);
  }
  EXPECT_EQ(shell("'" + std::string(SHADEBOOK_EXE) + "' check --cache x --no-cache").status, 2);
  EXPECT_EQ(shell("'" + std::string(SHADEBOOK_EXE) + "' check --no-cache --cache-verify 3").status, 2);
}

// Two checks at once on one cache: both run whole, and what they stored is whole.
TEST(ResultsCache, TwoJobsAtOnceShareOneCache) {
  Scratch s;
  const std::string cmd = "'" + std::string(SHADEBOOK_EXE) + "' check " + kArgs + " --glsl '" + s.glsl().string() + "' " +
                          with_cache(s) + " -o ";
  Outcome both = shell("(" + cmd + "'" + (s.dir / "a.json").string() + "' & " + cmd + "'" + (s.dir / "b.json").string() +
                   "' & wait)");
  json a = json::parse(slurp(s.dir / "a.json")), b = json::parse(slurp(s.dir / "b.json"));
  EXPECT_EQ(a["results"], b["results"]);
  Check after = check(s, with_cache(s));
  EXPECT_EQ(after.ran, 0u);
  EXPECT_EQ(after.report["results"], a["results"]);
  Outcome stats = shell("'" + std::string(SHADEBOOK_EXE) + "' cache stats " + with_cache(s));
  EXPECT_NE(stats.out.find("damaged  0"), std::string::npos) << stats.out;
}

// cache verify runs stored results again: they agree; an entry whose cells were changed (a key
// that missed an input would look so) is named and fails it.
TEST(ResultsCache, VerifyRunsStoredResultsAgainAndNamesADifference) {
  Scratch s;
  ASSERT_EQ(check(s, with_cache(s)).run.status, 0);
  const std::string verify = "'" + std::string(SHADEBOOK_EXE) + "' cache verify " + with_cache(s) + " -n 1000 -- " + kArgs +
                             " --glsl '" + s.glsl().string() + "' -o /dev/null";
  Outcome ok = shell(verify);
  EXPECT_EQ(ok.status, 0) << ok.out;
  EXPECT_NE(ok.out.find(", 0 differ"), std::string::npos) << ok.out;

  // One entry's first cell made to say another budget ratio, its digests made right again.
  fs::path entry;
  for (const auto& e : fs::recursive_directory_iterator(s.cache() / "v1/check"))
    if (e.is_regular_file()) entry = e.path();
  const std::string text = slurp(entry);
  const std::string digest = entry.parent_path().filename().string() + entry.filename().string();
  auto payload = shadebook::cache::entry_payload(text, "check", digest);
  ASSERT_TRUE(payload);
  json cells = json::from_cbor(*payload);
  cells["cells"][0]["budget_ratio"] = 0.123456;
  const auto bytes = json::to_cbor(cells);
  std::ofstream(entry, std::ios::binary) << shadebook::cache::entry_text("check", digest, std::string(bytes.begin(), bytes.end()));
  Outcome bad = shell(verify);
  EXPECT_EQ(bad.status, 1) << bad.out;
  EXPECT_NE(bad.out.find(cells["cells"][0]["key"].get<std::string>()), std::string::npos) << bad.out;
  EXPECT_NE(bad.out.find("the key misses an input"), std::string::npos) << bad.out;
}

// validate: the same report from the cache; a changed file recompiles its checks and those of the
// files that include it, no others.
TEST(ResultsCache, ValidateReusesUnchangedChecks) {
  Scratch s;
  // -I: the copy's own files are what its #includes name (not the library beside the program).
  const std::string cmd = "'" + std::string(SHADEBOOK_EXE) + "' validate --targets all --format json " + with_cache(s) + " -I '" +
                          s.glsl().string() + "' '" + s.glsl().string() + "' -o '" + (s.dir / "v.json").string() + "'";
  auto strip = [](json j) {
    for (auto& f : j["files"])
      for (auto& c : f["checks"]) c.erase("seconds");
    return j;
  };
  auto totals = [&] {
    shadebook::cache::Store st(shadebook::cache::Options{s.cache().string()});
    return st.stats().total;
  };
  ASSERT_EQ(shell(cmd).status, 0);
  json first = strip(json::parse(slurp(s.dir / "v.json")));
  const auto t1 = totals();
  EXPECT_EQ(t1.hits, 0u);
  ASSERT_EQ(shell(cmd).status, 0);
  EXPECT_EQ(strip(json::parse(slurp(s.dir / "v.json"))), first);
  const auto t2 = totals();
  EXPECT_EQ(t2.hits, t1.misses) << "every check from the cache";
  EXPECT_EQ(t2.misses, t1.misses);

  const fs::path f = s.glsl() / "shadebook/lighting/attenuation.glsl";
  std::string text = slurp(f);
  const std::string from = "(kl + kq * d) * d";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), "(kl + kq * d) * d + 0.0");
  std::ofstream(f, std::ios::binary) << text;
  ASSERT_EQ(shell(cmd).status, 0);
  const auto t3 = totals();
  // attenuation.glsl, and the three that include it (phong_model.glsl, the bundles lighting.glsl
  // and shadebook.glsl): seven GL targets and the two WebGL ones (every file is checked for each
  // with --targets all), for each of the four. (A change that leaves what an includer compiles as
  // it was, such as a comment at the end of the file, recompiles the file alone.)
  EXPECT_EQ(t3.misses - t2.misses, 4u * 9u);
}
