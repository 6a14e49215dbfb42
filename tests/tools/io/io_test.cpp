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
#include <functional>
#include <fstream>
#include <sstream>
#include <string>

#include "shadebook/io/atomic_file.hpp"
#include "shadebook/io/file_set.hpp"
#include "shadebook/io/json_input.hpp"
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
    EXPECT_EQ(read_file((tmp / "f").string(), got, limits::source), "") << size;
    EXPECT_EQ(got, bytes) << size;
  }
  std::string status;
  EXPECT_EQ(read_file("/proc/self/status", status, limits::source), "");  // fstat says 0 bytes
  EXPECT_NE(status.find("Pid:"), std::string::npos);
  std::string none = "what it held";
  EXPECT_EQ(read_file((tmp / "missing").string(), none, limits::source), "No such file or directory");
  EXPECT_EQ(none, "");
  EXPECT_EQ(read_file(tmp.string(), none, limits::source), "Is a directory");
  EXPECT_EQ(none, "");
  fs::remove_all(tmp);
}

// Every read has a limit: a regular file over it is refused before it is read, a stream (where
// the kind reads streams) when it gives more; a device or pipe where a file is meant is refused.
TEST(Files, ReadFileKeepsToItsLimitAndRefusesWhatIsNotAFile) {
  const fs::path tmp = fs::temp_directory_path() / ("sb_io_limit_" + std::to_string(::getpid()));
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  std::ofstream(tmp / "big", std::ios::binary) << std::string(3 * limits::MiB + 5, 'x');
  const Limit small{2 * limits::MiB, "a test file"};
  std::string got = "what it held";
  EXPECT_EQ(read_file((tmp / "big").string(), got, small), "it is 3 MiB, over the 2 MiB limit for a test file");
  EXPECT_EQ(got, "");
  EXPECT_EQ(read_file((tmp / "big").string(), got, Limit{3 * limits::MiB + 5, "a test file"}), "");
  EXPECT_EQ(got.size(), 3 * limits::MiB + 5);
  EXPECT_EQ(read_file("/dev/zero", got, small), "it is not a regular file (a character device)");
  EXPECT_EQ(read_file("/dev/zero", got, Limit{2 * limits::MiB, "a test file", true}),
            "it is more than 2 MiB, over the 2 MiB limit for a test file");
  EXPECT_EQ(got, "");
  EXPECT_EQ(read_file("/dev/null", got, Limit{2 * limits::MiB, "a test file", true}), "");
  ASSERT_EQ(::mkfifo((tmp / "fifo").c_str(), 0600), 0);
  EXPECT_EQ(read_file((tmp / "fifo").string(), got, small), "it is not a regular file (a pipe)");  // no writer: never blocks
  MappedFile m;
  EXPECT_EQ(m.open("/dev/zero", limits::index), "it is not a regular file (a character device)");
  EXPECT_EQ(m.open((tmp / "big").string(), small), "it is 3 MiB, over the 2 MiB limit for a test file");
  EXPECT_EQ(not_regular("/dev/zero"), "a character device");
  EXPECT_EQ(not_regular((tmp / "big").string()), "");
  EXPECT_EQ(not_regular((tmp / "missing").string()), "");
  fs::remove_all(tmp);
}

// The one JSON reader: a field of the wrong type, out of range or too long is an error naming the
// field and what was expected; so is a number JSON cannot hold (1e999); nothing throws past it.
TEST(JsonInput, EveryViolationNamesTheFieldAndWhatWasExpected) {
  using json_input::Field;
  nlohmann::json j;
  EXPECT_EQ(json_input::parse("{\"a\": 1e999}", "f.json", j), "f.json:1:1: error: not JSON: number overflow parsing '1e999'");
  EXPECT_EQ(json_input::parse("{\"a\": [1,}", "f.json", j, "not a report").substr(0, 29), "f.json:1:10: error: not a rep");
  ASSERT_EQ(json_input::parse(R"({"n": 4294967295, "s": "x", "f": 1.5, "neg": -1, "o": {"k": [1, "two"]}, "b": true})", "f.json", j), "");
  auto err = [&](const std::function<void(const Field&)>& read) {
    return json_input::checked("f.json", [&] { read(Field(j, "")); });
  };
  EXPECT_EQ(err([](const Field& f) { f.at("n").whole(1, 100000); }),
            "f.json: error: n: expected a whole number from 1 to 100000, got the number 4294967295");
  EXPECT_EQ(err([](const Field& f) { f.at("s").number(0, 1e9); }),
            "f.json: error: s: expected a number from 0 to 1e+09, got the string \"x\"");
  EXPECT_EQ(err([](const Field& f) { f.at("f").whole(0, 9); }), "f.json: error: f: expected a whole number from 0 to 9, got the number 1.5");
  EXPECT_EQ(err([](const Field& f) { f.at("neg").whole(0, 9); }), "f.json: error: neg: expected a whole number from 0 to 9, got the number -1");
  EXPECT_EQ(err([](const Field& f) { f.at("o").at("k").each(9, [](const Field& x) { x.whole(0, 9); }); }),
            "f.json: error: o.k[1]: expected a whole number from 0 to 9, got the string \"two\"");
  EXPECT_EQ(err([](const Field& f) { f.at("o").at("k").each(1, [](const Field&) {}); }),
            "f.json: error: o.k: expected an array of at most 1, got an array of 2");
  EXPECT_EQ(err([](const Field& f) { f.at("missing"); }), "f.json: error: the file: the field \"missing\" is missing");
  EXPECT_EQ(err([](const Field& f) { f.at("b").string(); }), "f.json: error: b: expected a string, got true");
  EXPECT_EQ(err([](const Field& f) { f.at("s").at("x"); }), "f.json: error: s: expected an object, got the string \"x\"");
  EXPECT_EQ(err([](const Field& f) { f.at("s").string(0); }), "f.json: error: s: expected a string of at most 0 bytes, got the string \"x\"");
  EXPECT_EQ(err([](const Field& f) { EXPECT_EQ(f.number("absent", 2.5, 0, 9), 2.5); }), "");
  EXPECT_EQ(err([](const Field&) { throw std::bad_alloc(); }), "f.json: error: out of memory reading it");
  EXPECT_EQ(err([&](const Field&) { (void)j.at("s").get<int>(); }), "f.json: error: not as shadebook writes it: type must be number, but is string");
  // What a file could honestly hold: millions of tiny values, or nesting without end, are refused
  // before the document is built (it could not be unwound cleanly were memory to run out).
  std::string many = "[";
  for (int i = 0; i < 4000001; ++i) many += "0,";
  many += "0]";
  EXPECT_EQ(json_input::parse(many, "m.json", j), "m.json: error: not JSON: more than 4000000 values, more than any file of this kind holds");
  EXPECT_EQ(json_input::parse(std::string(200, '[') + std::string(200, ']'), "d.json", j), "d.json: error: not JSON: nested more than 128 deep");
  // read(): the file under its limit.
  const fs::path tmp = fs::temp_directory_path() / ("sb_io_json_" + std::to_string(::getpid()));
  fs::create_directories(tmp);
  std::ofstream(tmp / "big.json") << "[" << std::string(2 * limits::MiB, ' ') << "]";
  EXPECT_EQ(json_input::read((tmp / "big.json").string(), Limit{limits::MiB, "a test report"}, j),
            (tmp / "big.json").string() + ": error: cannot read: it is 2 MiB, over the 1 MiB limit for a test report");
  EXPECT_EQ(json_input::read("/dev/zero", limits::report, j), "/dev/zero: error: cannot read: it is not a regular file (a character device)");
  fs::remove_all(tmp);
}

// Every output is checked before any work: not an input (by device and inode, through links),
// not a folder, not read-only, no file in the way; a write onto a link goes through it and a
// file replaced keeps its mode.
TEST(Files, OutputsAreCheckedBeforeAnyWorkAndWrittenThroughLinks) {
  const fs::path tmp = fs::temp_directory_path() / ("sb_io_out_" + std::to_string(::getpid()));
  fs::remove_all(tmp);
  fs::create_directories(tmp / "dir");
  const std::string in = (tmp / "in.glsl").string(), link = (tmp / "link.glsl").string();
  std::ofstream(in) << "input";
  fs::create_symlink(in, link);
  EXPECT_EQ(check_output(in, {in}), "cannot write '" + in + "': it is an input of this run; nothing written");
  EXPECT_EQ(check_output(link, {in}), "cannot write '" + link + "': it is the input '" + in + "' (the same file); nothing written");
  EXPECT_EQ(check_output(in, {link}), "cannot write '" + in + "': it is the input '" + link + "' (the same file); nothing written");
  EXPECT_EQ(check_output((tmp / "dir").string(), {}), "cannot write '" + (tmp / "dir").string() + "': it is a folder");
  EXPECT_EQ(check_output((tmp / "new/").string(), {}), "cannot write '" + (tmp / "new/").string() + "': it names a folder; give the file's name");
  EXPECT_EQ(check_output((tmp / "in.glsl/x").string(), {}), "cannot write '" + (tmp / "in.glsl/x").string() + "': cannot create folder '" + in + "': a file is in the way");
  EXPECT_EQ(check_output((tmp / "in.glsl/a/b/x").string(), {}),
            "cannot write '" + (tmp / "in.glsl/a/b/x").string() + "': cannot create folder '" + in + "': a file is in the way");
  EXPECT_EQ(check_output(in, {}, true), "cannot write '" + in + "': it is a file, not a folder");
  EXPECT_EQ(check_output((tmp / "dir").string(), {}, true), "");
  EXPECT_EQ(check_output((tmp / "a/b/c.txt").string(), {in}), "");
  EXPECT_EQ(check_output("-", {"-"}), "");
  EXPECT_EQ(check_output("/dev/null", {"/dev/null"}), "");
  // Through the link: the link stays, the file it names gets the data.
  EXPECT_EQ(atomic_write(link, "through"), "");
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(slurp(in), "through");
  // A file replaced keeps its mode; one without write permission is refused and kept.
  fs::permissions(in, fs::perms(0640));
  EXPECT_EQ(atomic_write(in, "again"), "");
  EXPECT_EQ(fs::status(in).permissions() & fs::perms::all, fs::perms(0640));
  fs::permissions(in, fs::perms(0444));
  EXPECT_EQ(check_output(in, {}), "cannot write '" + in + "': it is read-only (make it writable or remove it first)");
  EXPECT_EQ(atomic_write(in, "lost"), "cannot write '" + in + "': it is read-only (make it writable or remove it first)");
  EXPECT_EQ(slurp(in), "again");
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
  EXPECT_EQ(m.open((tmp / "big").string(), limits::index), "");
  EXPECT_EQ(m.text(), bytes);
  MappedFile moved = std::move(m);
  EXPECT_EQ(m.text(), "");
  EXPECT_EQ(moved.text(), bytes);
  EXPECT_EQ(moved.open((tmp / "empty").string(), limits::index), "");
  EXPECT_EQ(moved.text(), "");
  EXPECT_EQ(moved.open((tmp / "missing").string(), limits::index), "No such file or directory");
  EXPECT_EQ(moved.text(), "");
  EXPECT_EQ(moved.open(tmp.string(), limits::index), "Is a directory");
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

// A set of files is written all or nothing, into a folder made when missing ("out/" is "out"),
// through a staging folder that is never left behind; files already there that the set does
// not name are kept.
TEST(Files, AFileSetIsWrittenAllOrNothing) {
  const fs::path tmp = fs::temp_directory_path() / ("sb_io_set_" + std::to_string(::getpid()));
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  const std::string out = (tmp / "site").string() + "/";
  std::string said = stderr_of(tmp / "err.txt", [&] { EXPECT_EQ(write_file_set(out, {{"a.html", "a"}, {"p/b.svg", "b"}}, "who"), ""); });
  EXPECT_EQ(said, "who: created folder '" + out + "'\n");
  EXPECT_EQ(slurp(tmp / "site/p/b.svg"), "b");
  std::ofstream(tmp / "site/mine.txt") << "kept";
  std::ofstream(tmp / "site/q") << "a file where a folder goes";
  const std::string e = write_file_set(out, {{"a.html", "a2"}, {"new.html", "n"}, {"q/c.svg", "c"}}, "who");
  EXPECT_NE(e.find("cannot create folder '" + out + "/q': a file is in the way"), std::string::npos) << e;
  EXPECT_EQ(slurp(tmp / "site/a.html"), "a");
  EXPECT_FALSE(fs::exists(tmp / "site/new.html"));
  EXPECT_EQ(write_file_set(out, {{"a.html", "a3"}}, "who"), "");
  EXPECT_EQ(slurp(tmp / "site/a.html"), "a3");
  EXPECT_EQ(slurp(tmp / "site/mine.txt"), "kept");
  for (const auto& f : fs::directory_iterator(tmp)) EXPECT_EQ(f.path().filename().string().find(".staging"), std::string::npos);
  fs::remove_all(tmp);
}

}  // namespace
}  // namespace shadebook::io
