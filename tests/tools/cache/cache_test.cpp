// tests of tools/cache: the results cache's store (keys, entries, damage, concurrency, trimming,
// and a folder that cannot be used).
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "shadebook/cache/cache.hpp"

namespace fs = std::filesystem;
using namespace shadebook::cache;

namespace {

struct Scratch {
  fs::path dir;
  Scratch() {
    std::string t = (fs::temp_directory_path() / "sb_cache_XXXXXX").string();
    dir = ::mkdtemp(t.data());
  }
  ~Scratch() { fs::remove_all(dir); }
};

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

std::vector<fs::path> entry_files(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file() && e.path().filename() != "stats" && e.path().filename() != "lock") out.push_back(e.path());
  return out;
}

Key key(std::string_view kernel, std::string_view seed = "1") {
  Key k("check");
  k.add("kernel", kernel).add("seed", seed);
  return k;
}

}  // namespace

TEST(CacheKey, EveryPartAndItsBoundaryCounts) {
  EXPECT_EQ(key("a").digest(), key("a").digest());
  EXPECT_NE(key("a").digest(), key("b").digest());
  EXPECT_NE(key("a", "1").digest(), key("a", "2").digest());
  // Parts are length-prefixed: moving a character across a boundary is another key.
  Key x("check"), y("check");
  x.add("a", "bc").add("d", "e");
  y.add("a", "b").add("cd", "e");
  EXPECT_NE(x.digest(), y.digest());
  // The kind is part of the key.
  Key v("validate");
  v.add("kernel", "a").add("seed", "1");
  EXPECT_NE(v.digest(), key("a").digest());
  EXPECT_EQ(key("a").digest().size(), 32u);
  EXPECT_EQ(key("a").describe(), "kernel " + digest("a") + "\nseed " + digest("1") + "\n");
}

TEST(CacheStore, StoresAndFindsAndCounts) {
  Scratch s;
  Store st(Options{(s.dir / "c").string()});
  ASSERT_TRUE(st.on()) << st.problem();
  EXPECT_FALSE(st.get(key("k")));
  st.put(key("k"), "payload\nwith lines\0and nul");
  auto got = st.get(key("k"));
  ASSERT_TRUE(got);
  EXPECT_EQ(*got, "payload\nwith lines");
  st.put(key("k"), std::string("bin\0ary", 7));
  EXPECT_EQ(*st.get(key("k")), std::string("bin\0ary", 7));
  EXPECT_FALSE(st.get(key("other")));
  const Counts c = st.counts();
  EXPECT_EQ(c.hits, 2u);
  EXPECT_EQ(c.misses, 2u);
  EXPECT_EQ(c.stored, 2u);
  EXPECT_EQ(st.finish(), "");
  // Totals add up over runs.
  Store again(Options{(s.dir / "c").string()});
  EXPECT_TRUE(again.get(key("k")));
  EXPECT_EQ(again.finish(), "");
  const Stats t = again.stats();
  EXPECT_EQ(t.entries, 1u);
  EXPECT_EQ(t.total.hits, 3u);
  EXPECT_EQ(t.total.misses, 2u);
  EXPECT_GT(t.bytes, 0u);
  ASSERT_EQ(again.entries("check").size(), 1u);
  EXPECT_EQ(again.entries("check")[0].digest, key("k").digest());
  EXPECT_EQ(again.clear(), "");
  EXPECT_EQ(again.stats().entries, 0u);
  EXPECT_EQ(again.stats().total.hits, 0u);
  EXPECT_FALSE(again.get(key("k")));
}

TEST(CacheStore, ADamagedEntryIsAMissAndIsRemoved) {
  Scratch s;
  Store st(Options{s.dir.string()});
  const std::string payload(5000, 'x');
  for (int cut : {0, 1, 40, 100, 4999}) {
    st.put(key("k"), payload);
    auto files = entry_files(s.dir);
    ASSERT_EQ(files.size(), 1u);
    fs::resize_file(files[0], fs::file_size(files[0]) - static_cast<std::uintmax_t>(cut) - 1);  // truncated mid-write
    EXPECT_FALSE(st.get(key("k"))) << cut;
    EXPECT_TRUE(entry_files(s.dir).empty()) << "the damaged entry is removed";
  }
  // One byte changed, the length kept.
  st.put(key("k"), payload);
  auto f = entry_files(s.dir)[0];
  std::string t = slurp(f);
  t[t.size() - 10] = 'y';
  std::ofstream(f, std::ios::binary) << t;
  EXPECT_FALSE(st.get(key("k")));
  EXPECT_EQ(st.counts().damaged, 6u);
  // An entry moved under another key's name is not that key's.
  st.put(key("a"), "A");
  auto fa = entry_files(s.dir)[0];
  const std::string b = key("b").digest();
  fs::create_directories(s.dir / "v1/check" / b.substr(0, 2));
  fs::copy_file(fa, s.dir / "v1/check" / b.substr(0, 2) / b.substr(2));
  EXPECT_FALSE(st.get(key("b")));
  EXPECT_EQ(*st.get(key("a")), "A");
}

TEST(CacheEntry, TextRoundTripsAndRejectsEveryOtherText) {
  const std::string d = key("k").digest();
  const std::string t = entry_text("check", d, "body");
  EXPECT_EQ(*entry_payload(t, "check", d), "body");
  EXPECT_FALSE(entry_payload(t, "validate", d));
  EXPECT_FALSE(entry_payload(t, "check", key("j").digest()));
  EXPECT_FALSE(entry_payload(t + "x", "check", d));
  EXPECT_FALSE(entry_payload("", "check", d));
  EXPECT_FALSE(entry_payload("shadebook-cache-entry 2" + t.substr(23), "check", d));  // another format
}

TEST(CacheStore, AFolderThatCannotBeUsedTurnsTheCacheOffAndSaysWhy) {
  Scratch s;
  std::ofstream(s.dir / "file") << "x";
  Store a(Options{(s.dir / "file").string()});
  EXPECT_FALSE(a.on());
  EXPECT_NE(a.problem().find("it is a file, not a folder"), std::string::npos) << a.problem();
  EXPECT_NE(a.problem().find((s.dir / "file").string()), std::string::npos);
  EXPECT_FALSE(a.get(key("k")));
  a.put(key("k"), "x");  // nothing, no throw
  Store b(Options{(s.dir / "file/below").string()});
  EXPECT_FALSE(b.on());
  EXPECT_FALSE(b.problem().empty());
  Store none(Options{""});
  EXPECT_FALSE(none.on());
  if (::geteuid() != 0) {  // root may write anywhere
    fs::create_directories(s.dir / "ro");
    ::chmod((s.dir / "ro").c_str(), 0500);
    Store c(Options{(s.dir / "ro").string()});
    EXPECT_FALSE(c.on());
    EXPECT_NE(c.problem().find("Permission denied"), std::string::npos) << c.problem();
    ::chmod((s.dir / "ro").c_str(), 0700);
  }
}

TEST(CacheStore, AFullDiskTurnsTheCacheOffOnceAndLeavesNoPartialEntry) {
  Scratch s;
  // A child whose files may not grow past 4 KiB: its writes fail as on a full disk (EFBIG).
  pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    std::signal(SIGXFSZ, SIG_IGN);
    rlimit r{4096, 4096};
    ::setrlimit(RLIMIT_FSIZE, &r);
    Store st(Options{s.dir.string()});
    if (!st.on()) ::_exit(10);
    st.put(key("small"), "x");
    if (!st.on()) ::_exit(11);
    st.put(key("big"), std::string(100000, 'y'));
    if (st.on()) ::_exit(12);
    if (st.problem().find("the run goes on without it") == std::string::npos) ::_exit(13);
    if (st.get(key("big"))) ::_exit(14);
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  for (const auto& f : entry_files(s.dir)) EXPECT_LT(fs::file_size(f), 4096u) << f;  // no half of "big" anywhere
  Store after(Options{s.dir.string()});
  EXPECT_TRUE(after.get(key("small")));
  EXPECT_FALSE(after.get(key("big")));
}

TEST(CacheStore, TwoJobsWritingTheSameEntryNeverShowAPartOfOne) {
  Scratch s;
  const std::string a(30000, 'a'), b(70000, 'b');
  std::vector<pid_t> kids;
  for (const std::string* p : {&a, &b}) {
    pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      Store st(Options{s.dir.string()});
      for (int i = 0; i < 300; ++i) st.put(key("same"), *p);
      ::_exit(st.on() ? 0 : 1);
    }
    kids.push_back(pid);
  }
  Store reader(Options{s.dir.string()});
  int seen = 0;
  for (int i = 0; i < 2000; ++i) {
    if (auto got = reader.get(key("same"))) {
      ASSERT_TRUE(*got == a || *got == b) << "a reader saw " << got->size() << " bytes";
      ++seen;
    }
  }
  for (pid_t k : kids) {
    int status = 0;
    ::waitpid(k, &status, 0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  }
  EXPECT_EQ(reader.counts().damaged, 0u);
  auto last = reader.get(key("same"));
  ASSERT_TRUE(last);
  EXPECT_TRUE(*last == a || *last == b);
  EXPECT_GT(seen, 0);
}

TEST(CacheStore, TrimRemovesTheLeastRecentlyUsedFirst) {
  Scratch s;
  {
    Store st(Options{s.dir.string(), 10'000});
    for (int i = 0; i < 10; ++i) {
      st.put(key("k" + std::to_string(i)), std::string(1500, 'z'));
      // Modification times a second apart, oldest first: k0 is the least recently used...
      const std::string d = key("k" + std::to_string(i)).digest();
      timespec ts[2] = {{1000 + i, 0}, {1000 + i, 0}};
      ::utimensat(AT_FDCWD, (s.dir / "v1/check" / d.substr(0, 2) / d.substr(2)).c_str(), ts, 0);
    }
    // ...until it is used.
    EXPECT_TRUE(st.get(key("k0")));
    EXPECT_EQ(st.finish(), "");
  }
  Store st(Options{s.dir.string(), 10'000});
  EXPECT_LE(st.stats().bytes, 9000u);
  EXPECT_TRUE(st.get(key("k0"))) << "used last, kept";
  EXPECT_TRUE(st.get(key("k9")));
  EXPECT_FALSE(st.get(key("k1"))) << "least recently used, removed";
  EXPECT_FALSE(st.get(key("k2")));
}

TEST(CacheDefaultDir, FollowsXdgThenHome) {
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  const std::string saved = xdg ? xdg : "";
  ::setenv("XDG_CACHE_HOME", "/x/cache", 1);
  EXPECT_EQ(default_dir(), "/x/cache/shadebook");
  ::setenv("XDG_CACHE_HOME", "relative", 1);  // the spec: a relative path is ignored
  const char* home = std::getenv("HOME");
  if (home && *home) {
    EXPECT_EQ(default_dir(), std::string(home) + "/.cache/shadebook");
  }
  if (xdg) ::setenv("XDG_CACHE_HOME", saved.c_str(), 1);
  else ::unsetenv("XDG_CACHE_HOME");
}
