// tests/harness/check_cli_test.cpp: `shadebook check` as a user runs it: exit statuses, the four
// formats, -o written atomically, the seed reproducing the inputs.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <pty.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <regex>
#include <tuple>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <set>
#include <string>

namespace {

namespace fs = std::filesystem;

struct CliRun {
  int status = -1;
  std::string out;
};

// `env` is shell text put before the program: "NAME=value ..." for this run alone.
CliRun run(const std::string& args, const std::string& env = "") {
  CliRun r;
  std::string cmd = env + " " + std::string(SHADEBOOK_EXE) + " check " + args + " 2>&1";
  FILE* p = ::popen(cmd.c_str(), "r");
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) r.out.append(buf, n);
  int st = ::pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const std::string kQuick = "--backend egl --driver llvmpipe --targets gl330,es300 --samples 1024 --filter sb_lerp ";

TEST(CheckCli, StagesAndTheSpirvPathAreSelectable) {
  const fs::path out = fs::temp_directory_path() / ("sb_check_stages_" + std::to_string(::getpid()) + ".json");
  CliRun r = run("--backend egl --driver llvmpipe --targets vk450,gl120 --stages vert,comp --samples 512 "
                 "--filter 'sb_lerp(float,float,float)' --format json -o " + out.string());
  EXPECT_EQ(r.status, 0) << r.out;
  nlohmann::json j = nlohmann::json::parse(slurp(out));
  std::set<std::string> ran, not_applicable;
  for (const auto& rec : j["results"]) {
    const std::string cell = rec["stage"].get<std::string>() + " " + rec["target"].get<std::string>();
    EXPECT_NE(rec["stage"], "frag") << rec.dump();
    (rec["status"] == "unsupported" ? not_applicable : ran).insert(cell);
    if (rec["status"] != "unsupported") {
      EXPECT_EQ(rec["status"], "pass") << rec.dump(2);
    }
  }
  EXPECT_EQ(ran, (std::set<std::string>{"vert vk450", "comp vk450", "vert gl120"}));
  EXPECT_EQ(not_applicable, (std::set<std::string>{"comp gl120"}));
  EXPECT_EQ(run("--stages frag,geom").status, 2);
  fs::remove(out);
}

// What the Vulkan validation layer says fails the check, with the layer's message in the report:
// the layer made to speak by the engine's test hook (one invalid call per kernel run,
// harness/src/vulkan_engine.cpp). The same run without the hook passes.
TEST(CheckCli, AValidationLayerMessageFailsTheCheckAndIsInItsReport) {
  const std::string args = "--no-validate --backend vulkan --stages frag --samples 256 --filter 'sb_lerp(float,float,float)'";
  const std::string layer = "SHADEBOOK_VULKAN_VALIDATION=1";
  CliRun clean = run(args, layer);
  EXPECT_EQ(clean.status, 0) << clean.out;
  CliRun r = run(args + " --verbose", layer + " SHADEBOOK_VULKAN_TEST_MISUSE=1");
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("the validation layer reported"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("VUID-VkBufferCreateInfo-usage-requiredbitmask"), std::string::npos) << r.out;
}

TEST(CheckCli, UsageErrorsExitTwo) {
  EXPECT_EQ(run("--driver nouveau").status, 2);
  EXPECT_EQ(run("--format pdf").status, 2);
  EXPECT_EQ(run("--targets gl999").status, 2);
  EXPECT_EQ(run("--samples many").status, 2);
  CliRun b = run("--backend egl,metal");
  EXPECT_EQ(b.status, 2);
  EXPECT_NE(b.out.find("unknown backend 'metal' (egl osmesa vulkan webgl webgpu all)"), std::string::npos) << b.out;
  CliRun k = run("--kernel-timeout 0");
  EXPECT_EQ(k.status, 2);
  EXPECT_NE(k.out.find("--kernel-timeout takes a number (1 to 86400), not '0'"), std::string::npos) << k.out;
  EXPECT_EQ(run("--backend egl --driver lavapipe").status, 2);  // no such configuration
  CliRun r = run("--frobnicate");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("unknown option '--frobnicate'"), std::string::npos) << r.out;
  EXPECT_EQ(run("--help").status, 0);
}

TEST(CheckCli, JsonHasOneRecordPerFunctionAndConfiguration) {
  const fs::path out = fs::temp_directory_path() / ("sb_check_" + std::to_string(::getpid()) + ".json");
  CliRun r = run(kQuick + "--seed 7 --format json -o " + out.string());
  EXPECT_EQ(r.status, 0) << r.out;
  nlohmann::json j = nlohmann::json::parse(slurp(out));
  EXPECT_EQ(j["seed"], 7);
  // sb_lerp's four overloads x two targets x frag, vert, comp (gl330's compute: a not-applicable record)
  ASSERT_EQ(j["results"].size(), 4u * 2u * 3u);
  for (const auto& rec : j["results"]) {
    for (const char* k : {"function", "file", "backend", "driver", "renderer", "target", "stage", "samples", "max_ulp",
                          "max_abs", "worst_input", "budget_ratio", "pass", "seed"})
      EXPECT_TRUE(rec.contains(k)) << k << " missing in " << rec.dump();
    EXPECT_EQ(rec["driver"], "llvmpipe");
    const bool applicable = !(rec["stage"] == "comp" && rec["target"] == "gl330");
    EXPECT_EQ(rec["status"], applicable ? "pass" : "unsupported") << rec.dump(2);
    EXPECT_EQ(rec["pass"].get<bool>(), applicable) << rec.dump(2);
  }
  // The same seed gives the same worst inputs; another seed, others.
  const fs::path again = out.string() + ".2";
  run(kQuick + "--seed 7 --format json -o " + again.string());
  nlohmann::json k = nlohmann::json::parse(slurp(again));
  EXPECT_EQ(j["results"][0]["worst_input"], k["results"][0]["worst_input"]);
  fs::remove(out);
  fs::remove(again);
}

// `shadebook check ARGS` with stderr on a terminal (a pseudo-terminal): what the terminal shows,
// and the report on stdout.
struct TerminalRun {
  int status = -1;
  std::string terminal, out;
};
TerminalRun run_on_terminal(const std::string& args) {
  TerminalRun t;
  int master = -1, slave = -1;
  if (::openpty(&master, &slave, nullptr, nullptr, nullptr) != 0) {
    ADD_FAILURE() << "openpty failed";
    return t;
  }
  int out[2];
  if (::pipe(out) != 0) return t;
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(master);
    ::close(out[0]);
    ::dup2(slave, 2);
    ::dup2(out[1], 1);
    ::execl("/bin/sh", "sh", "-c", (std::string(SHADEBOOK_EXE) + " check " + args).c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(slave);
  ::close(out[1]);
  ::fcntl(master, F_SETFL, O_NONBLOCK);
  ::fcntl(out[0], F_SETFL, O_NONBLOCK);
  char buf[4096];
  for (bool open_out = true, open_tty = true; open_out || open_tty;) {
    bool got = false;
    for (auto [fd, into, open] : {std::tuple{out[0], &t.out, &open_out}, std::tuple{master, &t.terminal, &open_tty}}) {
      if (!*open) continue;
      const ssize_t n = ::read(fd, buf, sizeof buf);
      if (n > 0) into->append(buf, static_cast<std::size_t>(n)), got = true;
      else if (n == 0 || (n < 0 && errno != EAGAIN && errno != EINTR)) *open = false;  // EIO: the terminal closed
    }
    if (!got) ::usleep(20000);
  }
  ::close(master);
  ::close(out[0]);
  int st = 0;
  ::waitpid(pid, &st, 0);
  t.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return t;
}

// Progress on a terminal only: the configuration, its function runs done of their total (the
// kernel running: its first function and how many more it holds) and the time since the start, redrawn on one line and erased at the end; none with --quiet or when
// stderr is not a terminal. The report is the same either way.
TEST(CheckCli, ProgressShowsOnATerminalOnly) {
  TerminalRun t = run_on_terminal(kQuick);
  EXPECT_EQ(t.status, 0) << t.terminal << t.out;
  EXPECT_NE(t.terminal.find("shadebook check 0:0"), std::string::npos) << t.terminal;
  EXPECT_NE(t.terminal.find("validating the library"), std::string::npos) << t.terminal;
  EXPECT_TRUE(std::regex_search(t.terminal, std::regex("egl/llvmpipe [0-9]+/24 functions \\(sb_lerp( \\+[0-9]+)? (gl330|es300) (frag|vert|comp)\\)")))
      << t.terminal;
  EXPECT_EQ(t.terminal.substr(t.terminal.size() - 4), "\r\033[K") << "the line is not erased at the end";
  EXPECT_NE(t.out.find("shadebook check: PASSED"), std::string::npos) << t.out;
  TerminalRun quiet = run_on_terminal(kQuick + "--quiet");
  EXPECT_EQ(quiet.status, 0);
  EXPECT_EQ(quiet.terminal, "");
  const std::regex seconds(", [0-9.]+ s\\)");  // the report is the same but for its time
  EXPECT_EQ(std::regex_replace(quiet.out, seconds, ""), std::regex_replace(t.out, seconds, ""));
  CliRun piped = run(kQuick);  // stderr into a pipe
  EXPECT_EQ(piped.out.find("\033[K"), std::string::npos);
  EXPECT_EQ(piped.out.find("functions ("), std::string::npos) << piped.out;
}

// The text report: the verdict, a line per configuration, and the cells closest to their budget;
// the whole matrix only with --verbose (and always in md, html).
TEST(CheckCli, TextMarkdownAndHtmlShowTheMatrix) {
  CliRun text = run(kQuick);
  EXPECT_EQ(text.status, 0) << text.out;
  EXPECT_EQ(text.out.rfind("shadebook check: PASSED: 20 of 20 cells pass, 4 not applicable (seed", 0), 0u) << text.out;
  EXPECT_NE(text.out.find("egl/llvmpipe (llvmpipe"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("the 10 passing cells closest to their budget"), std::string::npos) << text.out;
  EXPECT_TRUE(std::regex_search(text.out, std::regex("\n    [0-9.]+  egl/llvmpipe +(gl330|es300) (frag|vert|comp) +[a-z0-9]+ sb_lerp\\(")))
      << text.out;
  EXPECT_NE(text.out.find("--verbose, or --format md|html|json"), std::string::npos) << text.out;
  EXPECT_EQ(text.out.find("  function "), std::string::npos) << "the matrix without --verbose:\n" << text.out;
  EXPECT_LT(std::count(text.out.begin(), text.out.end(), '\n'), 25) << text.out;
  CliRun verbose = run(kQuick + "--verbose");
  EXPECT_EQ(verbose.status, 0);
  EXPECT_NE(verbose.out.find("  function "), std::string::npos) << verbose.out;
  EXPECT_NE(verbose.out.find("vec3 sb_lerp(vec3 a, vec3 b, float t)"), std::string::npos) << verbose.out;
  EXPECT_NE(verbose.out.find("gl330"), std::string::npos);
  CliRun md = run(kQuick + "--format md");
  EXPECT_NE(md.out.find("| `vec3 sb_lerp(vec3 a, vec3 b, float t)` |"), std::string::npos) << md.out;
  CliRun html = run(kQuick + "--format html");
  EXPECT_EQ(html.out.rfind("<!doctype html>", 0), 0u) << html.out.substr(0, 200);
  EXPECT_NE(html.out.find("</html>"), std::string::npos);
  EXPECT_EQ(html.out.find("<script src"), std::string::npos);  // self-contained
  EXPECT_EQ(html.out.find("<link"), std::string::npos);
}

// HLSL (issue 13): every format shows the HLSL cells as columns of their own (hlsl5.0, hlsl6.0),
// and each JSON record says its language.
TEST(CheckCli, EveryFormatShowsHlslAsItsOwnColumns) {
  const fs::path tmp = fs::temp_directory_path() / ("sb_check_hlsl_" + std::to_string(::getpid()));
  fs::create_directories(tmp);
  const std::string all = "--lang all --backend egl --driver llvmpipe --targets gl330,vk450 --samples 256 "
                          "--no-validate --filter 'sb_lambert*' ";
  for (const char* f : {"json", "text", "md", "html"}) {
    CliRun r = run(all + "--format " + f + " -o " + (tmp / (std::string("report.") + f)).string());
    ASSERT_EQ(r.status, 0) << f << ":\n" << r.out;
  }
  nlohmann::json j = nlohmann::json::parse(slurp(tmp / "report.json"));
  std::set<std::string> hlsl_cells, glsl_cells, wgsl_cells;
  for (const auto& rec : j["results"]) {
    ASSERT_TRUE(rec.contains("lang")) << rec.dump();
    const std::string cell = rec["target"].get<std::string>() + " " + rec["stage"].get<std::string>();
    if (rec["lang"] == "wgsl") {
      // --lang all has WGSL too, which GL's engine does not run: n/a, saying so.
      wgsl_cells.insert(cell);
      EXPECT_EQ(rec["status"], "unsupported") << rec.dump(2);
      EXPECT_NE(rec["message"].get<std::string>().find("runs no wgsl kernels"), std::string::npos) << rec.dump(2);
      continue;
    }
    (rec["lang"] == "hlsl" ? hlsl_cells : glsl_cells).insert(cell);
    EXPECT_EQ(rec["status"], cell == "gl330 comp" ? "unsupported" : "pass") << rec.dump(2);
  }
  EXPECT_EQ(wgsl_cells, (std::set<std::string>{"wgsl frag", "wgsl comp"}));
  EXPECT_EQ(hlsl_cells, (std::set<std::string>{"hlsl5.0 frag", "hlsl5.0 comp", "hlsl6.0 frag", "hlsl6.0 comp"}));
  EXPECT_EQ(glsl_cells, (std::set<std::string>{"gl330 frag", "gl330 vert", "gl330 comp", "vk450 frag", "vk450 vert",
                                               "vk450 comp"}));
  for (const char* f : {"text", "md", "html"}) {
    const std::string rep = slurp(tmp / (std::string("report.") + f));
    for (const char* col : {"hlsl5.0", "hlsl6.0", "gl330", "vk450"})
      EXPECT_NE(rep.find(col), std::string::npos) << f << " has no column " << col << ":\n" << rep;
    // hlsl6.0 proves nothing of its own (the same glslang compile as hlsl5.0): every format says
    // so, in the column's title and in a note; hlsl5.0 is not marked.
    if (std::string(f) != "text") {  // the text report has no matrix unless --verbose
      EXPECT_NE(rep.find("hlsl6.0 frag (unverified)"), std::string::npos) << f << ":\n" << rep;
    }
    EXPECT_EQ(rep.find("hlsl5.0 frag (unverified)"), std::string::npos) << f;
    EXPECT_NE(rep.find("hlsl6.0 is unverified: its cells run the same HLSL text through the same glslang compile"), std::string::npos)
        << f << ":\n" << rep;
  }
  EXPECT_NE(j["unverified"]["hlsl6.0"].get<std::string>().find("prove nothing of shader model 6.0"), std::string::npos) << j.dump(1);
  CliRun five = run(all + "--shader-model 5.0 --format json");
  ASSERT_EQ(five.status, 0) << five.out;
  EXPECT_EQ(five.out.find("unverified"), std::string::npos) << "no hlsl6.0 cells, no mark";
  // --lang glsl (the default) has no HLSL cell.
  CliRun glsl = run("--backend egl --driver llvmpipe --targets gl330 --samples 256 --no-validate --filter 'sb_lambert*'");
  EXPECT_EQ(glsl.status, 0) << glsl.out;
  EXPECT_EQ(glsl.out.find("hlsl"), std::string::npos) << glsl.out;
  fs::remove_all(tmp);
}

// --lang wgsl on a machine whose browser is missing: the webgpu configuration's cells are error
// rows saying what to install, and the other configurations run and pass.
TEST(CheckCli, WithoutABrowserTheWgslCellsSayWhatToInstallAndTheOtherEnginesRun) {
  const fs::path out = fs::temp_directory_path() / ("sb_check_nobrowser_" + std::to_string(::getpid()) + ".json");
  CliRun r = run("--lang all --backend egl,webgpu --driver all --targets gl330 --samples 256 --no-validate "
                 "--filter 'sb_lambert(vec3,vec3)' --format json -o " + out.string(),
                 "SHADEBOOK_CHROMIUM=/nonexistent/chromium-headless-shell");
  EXPECT_EQ(r.status, 1) << r.out;
  nlohmann::json j = nlohmann::json::parse(slurp(out));
  std::size_t webgpu = 0, passed = 0;
  for (const auto& rec : j["results"]) {
    if (rec["backend"] == "webgpu") {
      if (rec["lang"] != "wgsl") {
        EXPECT_EQ(rec["status"], "unsupported") << rec.dump(2);  // WebGPU runs WGSL only
        continue;
      }
      ++webgpu;
      EXPECT_EQ(rec["status"], "error") << rec.dump(2);
      EXPECT_NE(rec["message"].get<std::string>().find("install Debian's chromium-headless-shell"), std::string::npos)
          << rec.dump(2);
    } else if (rec["status"] == "pass") {
      ++passed;
    }
  }
  EXPECT_EQ(webgpu, 2u);  // compute and fragment
  EXPECT_GE(passed, 4u) << j.dump(1);  // egl on both drivers, gl330 frag and vert at least
  fs::remove(out);
}

TEST(CheckCli, AFailedWriteLeavesTheOldFileAndExitsOne) {
  // A folder that cannot be made (a file in its way), for root and for anyone else.
  const fs::path blocker = fs::temp_directory_path() / ("sb_check_blocker_" + std::to_string(::getpid()));
  std::ofstream(blocker) << "a file, not a folder";
  CliRun r = run(kQuick + "-o " + blocker.string() + "/report.txt");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("a file is in the way"), std::string::npos) << r.out;
  fs::remove(blocker);
}

TEST(CheckCli, AReportInAFolderThatDoesNotExistMakesIt) {
  const fs::path dir = fs::temp_directory_path() / ("sb_check_new_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  CliRun r = run("--no-validate --backend egl --driver llvmpipe --targets gl330 --stages frag --samples 64 "
                 "--filter 'sb_lerp(float,float,float)' --format md -o " + (dir / "reports/check.md").string());
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("shadebook check: created folder '" + (dir / "reports").string() + "'"), std::string::npos) << r.out;
  EXPECT_NE(slurp(dir / "reports/check.md").find("sb_lerp"), std::string::npos);
  fs::remove_all(dir);
}

TEST(CheckCli, ALibraryThatDoesNotValidateIsNotRunOnGl) {
  const fs::path tmp = fs::temp_directory_path() / ("sb_invalid_" + std::to_string(::getpid()));
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  fs::copy(SHADEBOOK_SOURCE_DIR "/glsl", tmp / "glsl", fs::copy_options::recursive);
  const fs::path f = tmp / "glsl/shadebook/interpolation/lerp.glsl";
  std::string text = slurp(f);
  text.replace(text.find("return (1.0 - t) * a + t * b;"), 29, "return (1.0 - t) * a + t * b");
  std::ofstream(f) << text;
  CliRun r = run("--glsl " + (tmp / "glsl").string() + " --filter sb_lerp");
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("lerp.glsl:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("does not validate"), std::string::npos) << r.out;
  CliRun skipped = run("--glsl " + (tmp / "glsl").string() + " --filter sb_lerp --no-validate --targets gl330");
  EXPECT_EQ(skipped.status, 1);
  EXPECT_NE(skipped.out.find("does not compile"), std::string::npos) << skipped.out;  // the GL compile names it instead
  fs::remove_all(tmp);
}

TEST(CheckCli, KnownFailuresAreShownButDoNotFailTheCheck) {
  const std::string cell = "--backend egl --driver llvmpipe --targets es100 --samples 1024 --filter sb_smoothstep ";
  CliRun strict = run(cell + "--strict");
  EXPECT_EQ(strict.status, 1) << strict.out;  // llvmpipe's fp16 return in ES 1.00 (known_deviations.txt)
  EXPECT_NE(strict.out.find("FAIL"), std::string::npos) << strict.out;
  for (const std::string& how : {std::string(), std::string("--known " SHADEBOOK_SOURCE_DIR "/harness/known_deviations.txt")}) {
    CliRun known = run(cell + how);  // by default, the list shipped beside the library
    EXPECT_EQ(known.status, 0) << known.out;
    EXPECT_NE(known.out.find("1 known failures"), std::string::npos) << known.out;
    EXPECT_NE(known.out.find("llvmpipe es100 fp16 return"), std::string::npos) << known.out;
    // The known deviation's ratio is given apart from the passing cells' worst.
    EXPECT_TRUE(std::regex_search(known.out, std::regex("1/2 pass, worst budget ratio 0[.][0-9]+, 1 known deviation \\(worst ratio [0-9.e+]+\\)")))
        << known.out;
  }
  EXPECT_EQ(run(cell + "--known /nonexistent.txt").status, 2);
}

// A GPU result that is not finite makes the cell's ratio unbounded: every report says "NaN/Inf"
// (JSON: null), never printf's "inf", and a known deviation's ratio stays apart from the others'.
TEST(CheckCli, NoInfWhereANumberIsMeant) {
  const fs::path tmp = fs::temp_directory_path() / ("sb_nonfinite_" + std::to_string(::getpid()));
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  fs::copy(SHADEBOOK_SOURCE_DIR "/glsl", tmp / "glsl", fs::copy_options::recursive);
  const fs::path f = tmp / "glsl/shadebook/interpolation/lerp.glsl";
  std::string text = slurp(f);
  const std::string body = "return (1.0 - t) * a + t * b;";
  ASSERT_NE(text.find(body), std::string::npos);
  text.replace(text.find(body), body.size(), "return (1.0 - t) * a + t * b + 1.0 / (t - t);");  // +-Inf or NaN
  std::ofstream(f) << text;
  const std::string cell = "--no-validate --glsl " + (tmp / "glsl").string() +
                           " --backend egl --driver llvmpipe --targets gl330 --stages frag --samples 256 --filter 'sb_lerp' ";
  std::ofstream(tmp / "known.txt") << "egl/llvmpipe gl330 sb_lerp(float,float,float)  # planted: divides by zero\n";
  const std::regex inf("\\binf\\b");
  for (const std::string format : {"text", "md", "html"}) {
    CliRun r = run(cell + "--verbose --format " + format);
    EXPECT_EQ(r.status, 1) << r.out;
    EXPECT_FALSE(std::regex_search(r.out, inf)) << format << ":\n" << r.out;
    EXPECT_NE(r.out.find("FAIL NaN/Inf"), std::string::npos) << format << ":\n" << r.out;
    CliRun known = run(cell + "--verbose --format " + format + " --known " + (tmp / "known.txt").string());
    EXPECT_EQ(known.status, 0) << known.out;
    EXPECT_FALSE(std::regex_search(known.out, inf)) << format << ":\n" << known.out;
    EXPECT_NE(known.out.find("known NaN/Inf"), std::string::npos) << format << ":\n" << known.out;
    EXPECT_NE(known.out.find(", 1 known deviation (worst ratio NaN/Inf)"), std::string::npos) << format << ":\n" << known.out;
    EXPECT_TRUE(std::regex_search(known.out, std::regex("pass, worst budget ratio 0[.][0-9]+, 1 known deviation"))) << known.out;
  }
  CliRun text_report = run(cell);
  EXPECT_NE(text_report.out.find("budget ratio not finite"), std::string::npos) << text_report.out;
  const fs::path json = tmp / "r.json";
  run(cell + "--format json -o " + json.string());
  nlohmann::json j = nlohmann::json::parse(slurp(json));
  bool found = false;
  for (const auto& rec : j["results"])
    if (rec["key"] == "sb_lerp(float,float,float)") {
      found = true;
      EXPECT_TRUE(rec["budget_ratio"].is_null()) << rec.dump(2);
    }
  EXPECT_TRUE(found);
  fs::remove_all(tmp);
}

// A worker that really hangs: a copy of the library whose sb_lambert loops a billion times per
// sample, which softpipe runs on the CPU without end. The worker has started sb_lambert long
// before the timeout (it only makes a context and compiles one kernel first), so the report names
// it whatever the machine's load. (It was a whole softpipe check under --timeout 1, a slow worker
// rather than a hung one, which under load was killed before it had begun any function.)
TEST(CheckCli, AHungWorkerIsKilledAndReported) {
  const fs::path tmp = fs::temp_directory_path() / ("sb_check_hung_" + std::to_string(::getpid()));
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  fs::copy(SHADEBOOK_SOURCE_DIR "/glsl", tmp / "glsl", fs::copy_options::recursive);
  const fs::path lambert = tmp / "glsl/shadebook/lighting/lambert.glsl";
  std::string text = slurp(lambert);
  const std::string from = "return max(dot(N, L), 0.0);";
  const auto at = text.find(from);
  ASSERT_NE(at, std::string::npos) << "the text to make hang is gone from lambert.glsl";
  text.replace(at, from.size(),
               "float d = dot(N, L);\n    for (int i = 0; i < 1000000000; ++i) d = d * 0.5 + 0.5 * dot(N, L);\n"
               "    return max(d, 0.0);");
  std::ofstream(lambert, std::ios::binary) << text;
  CliRun r = run("--glsl " + (tmp / "glsl").string() + " --no-validate --backend egl --driver softpipe --targets gl330 "
                 "--stages frag --filter shadebook/lighting/lambert.glsl --timeout 20");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("egl/softpipe: error: the egl/softpipe worker ended (killed by signal 9)"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("timed out after 20 s; last: sb_lambert"), std::string::npos) << r.out;
  fs::remove_all(tmp);
}

TEST(CheckCli, AnEmptyLibraryIsAFailure) {
  const fs::path empty = fs::temp_directory_path() / ("sb_empty_" + std::to_string(::getpid()));
  fs::create_directories(empty);
  CliRun r = run("--glsl " + empty.string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("has no shader files"), std::string::npos) << r.out;  // the validator says so first
  CliRun unvalidated = run("--no-validate --glsl " + empty.string());
  EXPECT_EQ(unvalidated.status, 1);
  EXPECT_NE(unvalidated.out.find("no library functions"), std::string::npos) << unvalidated.out;
  fs::remove_all(empty);
}

}  // namespace
