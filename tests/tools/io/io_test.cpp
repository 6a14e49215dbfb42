// tests/tools/io/io_test.cpp: shadebook::io, which include, validate, check and the benchmarks
// share: depfiles, JSON and HTML/XML text, folders, atomic outputs, whole reads of files and whole
// writes to a pipe.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "shadebook/io/atomic_file.hpp"
#include "shadebook/io/text.hpp"

namespace shadebook::io {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(Text, DepfileEscapesWhatMakeAndNinjaWouldSplitOn) {
  EXPECT_EQ(depfile("out/a b.h", {"x#1.glsl", "c:\\d", "$v.glsl"}),
            "out/a\\ b.h: \\\n  x\\#1.glsl \\\n  c:\\\\d \\\n  $$v.glsl\n");
}

TEST(Text, JsonQuoteEscapesQuotesBackslashesAndControls) {
  EXPECT_EQ(json_quote("a\"b\\c\n\t\x01"), "\"a\\\"b\\\\c\\n\\t\\u0001\"");
}

TEST(Text, MarkupEscapeIsSafeInHtmlAndXmlTextAndAttributes) {
  EXPECT_EQ(markup_escape("<a href=\"x\">Tom's & Jerry's</a>"),
            "&lt;a href=&quot;x&quot;&gt;Tom&apos;s &amp; Jerry&apos;s&lt;/a&gt;");
  EXPECT_EQ(markup_escape(std::string("tab\tnew\nline\x01\x1f\0", 15)), "tab\tnew\nline   ");  // XML 1.0 forbids the rest, NUL too
  EXPECT_EQ(markup_escape("sb_phong(vec3, vec3) é"), "sb_phong(vec3, vec3) é");             // UTF-8 untouched
}

TEST(Text, Base64RoundTripsEveryByteAndRejectsWhatIsNotBase64) {
  // RFC 4648's test vectors.
  const std::pair<const char*, const char*> vectors[] = {{"", ""}, {"f", "Zg=="}, {"fo", "Zm8="}, {"foo", "Zm9v"},
                                                         {"foob", "Zm9vYg=="}, {"fooba", "Zm9vYmE="}, {"foobar", "Zm9vYmFy"}};
  for (const auto& [plain, coded] : vectors) {
    EXPECT_EQ(base64_encode(plain), coded);
    std::string back;
    EXPECT_TRUE(base64_decode(coded, back));
    EXPECT_EQ(back, plain);
  }
  std::string all;
  for (int i = 0; i < 256; ++i) all += static_cast<char>(i);
  std::string back;
  EXPECT_TRUE(base64_decode(base64_encode(all + all + "x"), back));
  EXPECT_EQ(back, all + all + "x");
  for (const char* bad : {"Zg=", "Zm9v!A==", "Z===", "Zg==Zg==", "Zm 9v"}) EXPECT_FALSE(base64_decode(bad, back)) << bad;
}

TEST(Text, Fnv1a64IsTheStandardDigest) {
  // The published FNV-1a 64 test vectors.
  EXPECT_EQ(io::fnv1a64(""), "cbf29ce484222325");
  EXPECT_EQ(io::fnv1a64("a"), "af63dc4c8601ec8c");
  EXPECT_EQ(io::fnv1a64("foobar"), "85944171f73967e8");
}

TEST(Files, MakeDirsAndAtomicWriteSayWhatIsInTheWay) {
  const fs::path tmp = fs::temp_directory_path() / ("sb_io_" + std::to_string(::getpid()));
  fs::remove_all(tmp);
  EXPECT_EQ(make_dirs((tmp / "a/b").string()), "");
  EXPECT_TRUE(fs::is_directory(tmp / "a/b"));
  std::ofstream(tmp / "file") << "x";
  EXPECT_NE(make_dirs((tmp / "file/sub").string()).find("file"), std::string::npos);
  // A failed write leaves the previous output whole, and no temporary beside it.
  EXPECT_EQ(atomic_write((tmp / "out.txt").string(), "first"), "");
  EXPECT_NE(atomic_write((tmp / "missing/out.txt").string(), "second"), "");
  EXPECT_EQ(slurp(tmp / "out.txt"), "first");
  EXPECT_EQ(atomic_write((tmp / "out.txt").string(), "second"), "");
  EXPECT_EQ(slurp(tmp / "out.txt"), "second");
  int files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(tmp)) ++files;
  EXPECT_EQ(files, 3);  // a, file, out.txt
  fs::remove_all(tmp);
}

// read_file gives every byte of a file of any size (one read where fstat's size is right; to the
// end where it is not, as in /proc), replaces what the string held, and says why it cannot read.
TEST(Files, ReadFileReadsWholeFilesAndSaysWhyNot) {
  const fs::path tmp = fs::temp_directory_path() / ("sb_io_read_" + std::to_string(::getpid()));
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  for (std::size_t size : {std::size_t{0}, std::size_t{1}, std::size_t{65535}, std::size_t{65536}, std::size_t{200001}}) {
    std::string bytes(size, '\0');
    for (std::size_t i = 0; i < size; ++i) bytes[i] = static_cast<char>((i * 131 + 7) & 0xff);
    std::ofstream(tmp / "f", std::ios::binary) << bytes;
    std::string got = "what it held";
    EXPECT_EQ(read_file((tmp / "f").string(), got), "") << size;
    EXPECT_EQ(got, bytes) << size;
  }
  std::string status;
  EXPECT_EQ(read_file("/proc/self/status", status), "");  // fstat says 0 bytes
  EXPECT_NE(status.find("Pid:"), std::string::npos);
  std::string none = "what it held";
  EXPECT_EQ(read_file((tmp / "missing").string(), none), "No such file or directory");
  EXPECT_EQ(none, "");
  EXPECT_EQ(read_file(tmp.string(), none), "Is a directory");
  EXPECT_EQ(none, "");
  fs::remove_all(tmp);
}

// MappedFile shows a file's bytes as they are (empty files too), lets go of what it held when it
// opens another or is moved from, and says why it cannot map.
TEST(Files, MappedFileShowsTheWholeFileAndSaysWhyNot) {
  const fs::path tmp = fs::temp_directory_path() / ("sb_io_map_" + std::to_string(::getpid()));
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  std::string bytes(100000, '\0');
  for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<char>((i * 31 + 3) & 0xff);
  std::ofstream(tmp / "big", std::ios::binary) << bytes;
  std::ofstream(tmp / "empty", std::ios::binary);
  MappedFile m;
  EXPECT_EQ(m.text(), "");
  EXPECT_EQ(m.open((tmp / "big").string()), "");
  EXPECT_EQ(m.text(), bytes);
  MappedFile moved = std::move(m);
  EXPECT_EQ(m.text(), "");
  EXPECT_EQ(moved.text(), bytes);
  EXPECT_EQ(moved.open((tmp / "empty").string()), "");
  EXPECT_EQ(moved.text(), "");
  EXPECT_EQ(moved.open((tmp / "missing").string()), "No such file or directory");
  EXPECT_EQ(moved.text(), "");
  EXPECT_EQ(moved.open(tmp.string()), "Is a directory");
  fs::remove_all(tmp);
}

// What `body` writes on stderr (fd 2 sent to a file meanwhile).
template <class F>
std::string stderr_of(const fs::path& file, F&& body) {
  std::fflush(stderr);
  const int saved = ::dup(2);
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  ::dup2(fd, 2);
  ::close(fd);
  body();
  std::fflush(stderr);
  ::dup2(saved, 2);
  ::close(saved);
  return slurp(file);
}

// Every command's outputs (include, validate, check, render, bench check, completion) go through
// these: the missing folders are made, and said once on stderr; nothing else is made.
TEST(Files, OutputsInNewFoldersMakeThemAndSaySo) {
  const fs::path tmp = fs::temp_directory_path() / ("sb_io_out_" + std::to_string(::getpid()));
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  const fs::path log = tmp / "stderr.txt";
  std::string err;
  std::string said = stderr_of(log, [&] { err = write_output((tmp / "a/b/report.json").string(), "{}", "shadebook test"); });
  EXPECT_EQ(err, "");
  EXPECT_EQ(slurp(tmp / "a/b/report.json"), "{}");
  EXPECT_EQ(said, "shadebook test: created folder '" + (tmp / "a/b").string() + "'\n");
  said = stderr_of(log, [&] { err = write_output((tmp / "a/b/report.json").string(), "{ }", "shadebook test"); });
  EXPECT_EQ(err, "");
  EXPECT_EQ(said, "");  // nothing made, nothing said
  said = stderr_of(log, [&] { err = make_output_dir((tmp / "render/").string(), "shadebook render"); });
  EXPECT_EQ(err, "");
  EXPECT_TRUE(fs::is_directory(tmp / "render"));
  EXPECT_EQ(said, "shadebook render: created folder '" + (tmp / "render/").string() + "'\n");
  std::ofstream(tmp / "file") << "x";
  said = stderr_of(log, [&] { err = write_output((tmp / "file/sub/x.txt").string(), "x", "shadebook test"); });
  EXPECT_EQ(err, "cannot write '" + (tmp / "file/sub/x.txt").string() + "': cannot create folder '" + (tmp / "file").string() +
                     "': a file is in the way");
  EXPECT_EQ(said, "");
  EXPECT_EQ(parent_folder("out/x.glsl"), "out");
  EXPECT_EQ(parent_folder("x.glsl"), ".");
  EXPECT_EQ(parent_folder("/x.glsl"), "/");
  fs::remove_all(tmp);
}

TEST(Files, WriteAllDeliversEverythingThroughAPipeAndReportsAClosedOne) {
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  const std::string big(200000, 'x');  // more than a pipe holds: several short writes
  pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fds[0]);
    ::_exit(write_all(fds[1], big) ? 0 : 1);
  }
  ::close(fds[1]);
  std::string got;
  char buf[65536];
  for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) > 0;) got.append(buf, static_cast<std::size_t>(n));
  ::close(fds[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  EXPECT_EQ(status, 0);
  EXPECT_EQ(got, big);
  // No reader: the write fails (EPIPE, with SIGPIPE ignored) and says so.
  ASSERT_EQ(::pipe(fds), 0);
  ::close(fds[0]);
  auto old = ::signal(SIGPIPE, SIG_IGN);
  EXPECT_FALSE(write_all(fds[1], "lost"));
  ::signal(SIGPIPE, old);
  ::close(fds[1]);
}

}  // namespace
}  // namespace shadebook::io
