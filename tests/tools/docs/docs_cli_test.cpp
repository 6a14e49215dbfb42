// tests/tools/docs/docs_cli_test.cpp: `shadebook docs` as a user runs it, GPU included: the same
// inputs give the same bytes, the plotted GPU results agree with their references, every bad
// input is an error that names it with nothing written, usage errors exit 2. The second run's
// site stays in the build folder (SHADEBOOK_DOCS_SITE) for the tidy and browser tests.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;
const fs::path kSource = SHADEBOOK_SOURCE_DIR;
const fs::path kSite = SHADEBOOK_DOCS_SITE;

struct CliRun {
  int status = -1;
  std::string out, err;
};

// Runs the program with `args` (a shell command line tail); stdout and stderr apart.
CliRun shadebook(const std::string& args) {
  const fs::path err = fs::temp_directory_path() / ("sb_docs_cli_err_" + std::to_string(::getpid()));
  CliRun r;
  const std::string cmd = std::string("'") + SHADEBOOK_EXE + "' " + args + " 2>'" + err.string() + "'";
  FILE* p = ::popen(cmd.c_str(), "r");
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) r.out.append(buf, n);
  const int st = ::pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  std::ifstream in(err);
  std::ostringstream ss;
  ss << in.rdbuf();
  r.err = ss.str();
  fs::remove(err);
  return r;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::map<std::string, std::string> tree(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) files[fs::relative(e.path(), dir).generic_string()] = slurp(e.path());
  return files;
}

struct Scratch {
  fs::path dir;
  Scratch() {
    std::string t = (fs::temp_directory_path() / "sb_docs_cli_XXXXXX").string();
    dir = ::mkdtemp(t.data()) ? t : "";
  }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

TEST(DocsCli, TheSameInputsGiveTheSameBytes) {
  Scratch s;
  // A real check report to show: a few functions on llvmpipe, two targets.
  const fs::path report = s.dir / "check.json";
  CliRun check = shadebook("check --backend egl --driver llvmpipe --targets gl330,es300 --stages frag,vert --samples 256 "
                        "--filter 'sb_smoothstep' --filter 'sb_lerp' --filter 'sb_spotFactor' --format json -o " + q(report));
  ASSERT_EQ(check.status, 0) << check.out << check.err;
  const std::string notes = q(kSource / "tests/tools/docs/data/notes.txt");
  CliRun a = shadebook("docs -o " + q(s.dir / "a" / "nested" / "site") + " --results " + q(report) + " --notes " + notes);
  ASSERT_EQ(a.status, 0) << a.err;
  EXPECT_NE(a.out.find("index.html:"), std::string::npos) << a.out;
  EXPECT_NE(a.out.find("1 check reports"), std::string::npos) << a.out;
  // The folder made, said once; the only warnings: the test notes lack equations glsl/README.md cites.
  EXPECT_NE(a.err.find("shadebook docs: created folder '" + (s.dir / "a" / "nested" / "site").string() + "'"),
            std::string::npos) << a.err;
  std::istringstream lines(a.err);
  for (std::string l; std::getline(lines, l);)
    if (l.find("shadebook docs: created folder") == std::string::npos) {
      EXPECT_NE(l.find("is not an equation of the notes"), std::string::npos) << l;
    }
  fs::remove_all(kSite);
  CliRun b = shadebook("docs --output=" + q(kSite) + " --results=" + q(report) + " --notes " + notes);
  ASSERT_EQ(b.status, 0) << b.err;
  const auto ta = tree(s.dir / "a" / "nested" / "site"), tb = tree(kSite);
  ASSERT_EQ(ta.size(), tb.size());
  for (const auto& [path, bytes] : ta) {
    ASSERT_TRUE(tb.count(path)) << path;
    EXPECT_TRUE(tb.at(path) == bytes) << path << " differs between two runs";
  }
  // What the run put there: a page per family, the pictures, the plots, the measured cells.
  EXPECT_TRUE(ta.count("index.html") && ta.count("corrections.html") && ta.count("notes.html"));
  EXPECT_TRUE(ta.count("interpolation/smoothstep.html") && ta.count("lighting/fixed_function.html"));
  EXPECT_TRUE(ta.count("images/attenuation_curves.png") && ta.count("plots/spot_factor.svg"));
  EXPECT_EQ(ta.at("images/attenuation_curves.png").substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  const std::string& page = ta.at("interpolation/smoothstep.html");
  EXPECT_NE(page.find("<th scope=\"col\">egl/llvmpipe</th>"), std::string::npos);
  EXPECT_NE(page.find("<td class=\"pass\">"), std::string::npos);
  EXPECT_NE(page.find("Seed 1592635404, "), std::string::npos);
  EXPECT_NE(page.find("src=\"../plots/smoothstep.svg\""), std::string::npos);
  EXPECT_NE(page.find("src=\"../images/interpolation_curves.png\""), std::string::npos);
  EXPECT_NE(page.find("not measured: no report covers this target"), std::string::npos);  // gl110 and the others
}

// The rings on each plot are the GPU's results: they agree with the CPU reference, as the
// caption's largest |GPU - CPU| says, and the SVG draws one ring per sample.
TEST(DocsCli, ThePlotsGpuSamplesAgreeWithTheirReferences) {
  ASSERT_TRUE(fs::exists(kSite / "index.html")) << "run DocsCli.TheSameInputsGiveTheSameBytes first";
  std::size_t captions = 0;
  const std::regex diff(R"(Largest \|GPU &minus; CPU\| at those samples: ([^<]*)\.</figcaption>)");
  for (const auto& [path, bytes] : tree(kSite)) {
    if (path.find(".html") == std::string::npos) continue;
    for (auto it = std::sregex_iterator(bytes.begin(), bytes.end(), diff); it != std::sregex_iterator(); ++it) {
      ++captions;
      const std::string list = (*it)[1];
      const std::regex value(R"( ([0-9.e+-]+)(?:;|$))");
      std::size_t n = 0;
      for (auto v = std::sregex_iterator(list.begin(), list.end(), value); v != std::sregex_iterator(); ++v, ++n)
        EXPECT_LT(std::stod((*v)[1]), 1e-4) << path << ": " << list;
      EXPECT_GE(n, 1u) << path << ": " << list;
    }
  }
  EXPECT_GE(captions, 12u);
  const std::string svg = slurp(kSite / "plots/smoothstep.svg");
  std::size_t rings = 0;
  for (std::size_t at = 0; (at = svg.find("<circle cx=", at)) != std::string::npos; ++at) ++rings;
  EXPECT_EQ(rings, 2u * 41u + 2u + 1u);  // two curves of 41 samples, their legend entries, the legend's key
  EXPECT_NE(svg.find("<title id=\"title\">sb_smoothstep over x</title>"), std::string::npos);
}

TEST(DocsCli, UsageErrorsExitTwo) {
  CliRun r = shadebook("docs");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--output is required"), std::string::npos) << r.err;
  r = shadebook("docs -o x --frobnicate");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--frobnicate"), std::string::npos) << r.err;
  EXPECT_EQ(shadebook("docs -o x --results").status, 2);
  r = shadebook("docs --help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("--results"), std::string::npos);
  EXPECT_NE(r.out.find("exit status"), std::string::npos);
}

// Every bad input is an error naming it, exit 1, and nothing is written (not even the folder).
TEST(DocsCli, BadInputsAreErrorsAndWriteNothing) {
  Scratch s;
  const fs::path out = s.dir / "site";
  auto fails = [&](const std::string& args, const std::string& message) {
    CliRun r = shadebook("docs -o " + q(out) + " " + args);
    EXPECT_EQ(r.status, 1) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << args << "\n" << r.err;
    EXPECT_FALSE(fs::exists(out)) << args;
  };
  fails("--results " + q(s.dir / "missing.json"), s.dir.string() + "/missing.json: error: cannot read it: No such file or directory");
  std::ofstream(s.dir / "bad.json") << "{\"tool\": \"shadebook check\",\n \"results\": [}\n";
  fails("--results " + q(s.dir / "bad.json"), s.dir.string() + "/bad.json:2:");
  std::ofstream(s.dir / "other.json") << "{\"results\": []}\n";
  fails("--results " + q(s.dir / "other.json"), "not a check report");
  fails("--notes " + q(s.dir / "nonotes.txt"), "nonotes.txt: error: cannot read it");
  std::ofstream(s.dir / "prose.txt") << "no equations here\n";
  fails("--notes " + q(s.dir / "prose.txt"), "prose.txt: error: no numbered equations");
  fails("--glsl " + q(s.dir / "nolibrary"), "no .glsl files under");
  std::ofstream(s.dir / "afile") << "x";
  CliRun r = shadebook("docs -o " + q(s.dir / "afile"));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("it is a file, not a folder"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(s.dir / "afile"), "x");
}

}  // namespace
