// tests/harness/report_test.cpp: the reports over made-up results, on the CPU alone: every
// configuration side by side (GL, Vulkan and WebGL next to one another) in text, Markdown and HTML.
#include "shadebook/harness/report.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <regex>
#include <string>
#include <vector>

namespace shadebook::harness {
namespace {

Result cell(const std::string& config, const std::string& function, const std::string& target,
            const std::string& stage, Status status, double ratio) {
  Result r;
  r.backend = config.substr(0, config.find('/'));
  r.driver = config.substr(config.find('/') + 1);
  r.function = function;
  r.name = function.substr(0, function.find('('));
  r.key = r.name + "(float)";
  r.file = "shadebook/t.glsl";
  r.target = target;
  r.stage = stage;
  r.status = status;
  r.budget_ratio = ratio;
  r.renderer = r.driver;
  if (status == Status::unsupported) r.message = "no compute stage";
  if (status == Status::error) r.message = "the browser crashed";
  return r;
}

// Three stacks: sb_a passes everywhere; sb_b fails on WebGL alone (0.2 on GL, 0.3 on Vulkan).
std::vector<Result> three_stacks() {
  std::vector<Result> v;
  for (const char* f : {"float sb_a(float x)", "float sb_b(float x)"}) {
    const bool b = std::string(f).find("sb_b") != std::string::npos;
    v.push_back(cell("egl/llvmpipe", f, "gl330", "frag", Status::pass, b ? 0.2 : 0.1));
    v.push_back(cell("egl/llvmpipe", f, "es300", "frag", Status::pass, 0.05));
    v.push_back(cell("vulkan/lavapipe", f, "vk450", "comp", Status::pass, b ? 0.3 : 0.1));
    v.push_back(cell("vulkan/lavapipe", f, "vk450", "frag", Status::pass, 0.25));
    v.push_back(cell("webgl/swiftshader", f, "es300", "frag", b ? Status::fail : Status::pass, b ? 7.5 : 0.1));
    v.push_back(cell("webgl/swiftshader", f, "es300", "comp", Status::unsupported, 0));
  }
  return v;
}

// The row of `function` in the text report's side-by-side table: its cells, left to right.
std::vector<std::string> text_row(const std::string& report, const std::string& function) {
  std::smatch m;
  EXPECT_TRUE(std::regex_search(report, m, std::regex("\n  " + function + "  +(.*)\n"))) << report;
  std::vector<std::string> cells;
  std::string rest = m.size() > 1 ? m[1].str() : "";
  std::regex word("(FAIL |known )?[^ ]+");
  for (auto it = std::sregex_iterator(rest.begin(), rest.end(), word); it != std::sregex_iterator(); ++it)
    cells.push_back(it->str());
  return cells;
}

TEST(CheckReports, TheTextReportPutsEveryConfigurationSideBySide) {
  RunInfo info;
  info.seed = 1;
  info.samples = 64;
  const std::vector<Result> results = three_stacks();
  const std::string brief = report_text(results, info);
  EXPECT_EQ(brief.rfind("shadebook check: FAILED", 0), 0u) << brief;
  // Without --verbose: only the function that does not pass everywhere, beside every configuration.
  EXPECT_NE(brief.find("the 1 function not passing everywhere, every configuration side by side"), std::string::npos)
      << brief;
  EXPECT_TRUE(std::regex_search(brief, std::regex("\n  function +egl/llvmpipe +vulkan/lavapipe +webgl/swiftshader\n")))
      << brief;
  EXPECT_EQ(text_row(brief, "float sb_b\\(float x\\)"), (std::vector<std::string>{"0.20", "0.30", "FAIL 7.50"}));
  EXPECT_EQ(brief.find("\n  float sb_a(float x)  "), std::string::npos) << brief;
  EXPECT_NE(brief.find("and every configuration side by side): --verbose"), std::string::npos) << brief;
  // With it: every function; a cell is the worst of its targets and stages (n/a ones left out).
  const std::string verbose = report_text(results, info, true);
  EXPECT_NE(verbose.find("every configuration side by side (per function"), std::string::npos) << verbose;
  EXPECT_EQ(text_row(verbose, "float sb_a\\(float x\\)"), (std::vector<std::string>{"0.10", "0.25", "0.10"}));
  // A known deviation reads as such, and an error wins over a pass.
  std::vector<Result> known = results;
  for (auto& r : known)
    if (r.status == Status::fail) r.known = "listed";
  known.push_back(cell("vulkan/lavapipe", "float sb_b(float x)", "vk450", "vert", Status::error, 0));
  EXPECT_EQ(text_row(report_text(known, info), "float sb_b\\(float x\\)"),
            (std::vector<std::string>{"0.20", "ERROR", "known 7.50"}));
  // One configuration: no side-by-side table.
  std::vector<Result> one;
  std::copy_if(results.begin(), results.end(), std::back_inserter(one), [](const Result& r) { return r.backend == "egl"; });
  EXPECT_EQ(report_text(one, info, true).find("side by side"), std::string::npos);
}

TEST(CheckReports, MarkdownAndHtmlPutEveryConfigurationSideBySide) {
  RunInfo info;
  const std::vector<Result> results = three_stacks();
  const std::string md = report_markdown(results, info);
  EXPECT_NE(md.find("| function | egl/llvmpipe | vulkan/lavapipe | webgl/swiftshader |\n"), std::string::npos) << md;
  EXPECT_NE(md.find("| `float sb_b(float x)` | 0.20 | 0.30 | **FAIL 7.50** |\n"), std::string::npos) << md;
  EXPECT_NE(md.find("| `float sb_a(float x)` | 0.10 | 0.25 | 0.10 |\n"), std::string::npos) << md;
  const std::string html = report_html(results, info);
  EXPECT_NE(html.find("<h2>Every configuration side by side</h2>"), std::string::npos);
  EXPECT_NE(html.find("<th>egl/llvmpipe</th><th>vulkan/lavapipe</th><th>webgl/swiftshader</th>"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"r fail\">FAIL 7.50</td>"), std::string::npos) << html;
}

}  // namespace
}  // namespace shadebook::harness
