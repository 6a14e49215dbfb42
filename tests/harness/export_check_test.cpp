// tests/harness/export_check_test.cpp: `shadebook check --export` runs each function as its export
// (alone, tree-shaken, renamed) through the same harness, and its results are the unexported
// run's, cell for cell: on a subset cheap enough for CI (the whole library's comparison is run by
// hand and reported in docs/export.md), with structs to rename, every stage and both drivers.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

int check(const std::string& args) {
  int st = std::system((std::string(SHADEBOOK_EXE) + " check " + args + " 2>/dev/null").c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

TEST(CheckExport, TheExportedFormsGiveTheUnexportedResultsCellForCell) {
  const fs::path dir = fs::temp_directory_path() / ("sb_check_export_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string subset =
      "--backend egl --samples 2048 --no-validate --filter 'shadebook/lighting/blinn_phong.glsl' "
      "--filter sb_ffAddLight --filter sb_quatSlerp --filter 'sb_bilinear(vec2,vec2,vec2,vec3,vec3,vec3,vec3)' --format json ";
  ASSERT_EQ(check(subset + "-o " + (dir / "plain.json").string()), 0);
  ASSERT_EQ(check(subset + "--export --export-prefix eng_ --proof-out " + (dir / "proof.json").string() + " -o " +
                  (dir / "export.json").string()),
            0);
  const nlohmann::json plain = nlohmann::json::parse(slurp(dir / "plain.json"));
  const nlohmann::json exported = nlohmann::json::parse(slurp(dir / "export.json"));
  ASSERT_EQ(plain["results"].size(), exported["results"].size());
  std::size_t ran = 0;
  std::map<std::string, int> stages;
  for (std::size_t i = 0; i < plain["results"].size(); ++i) {
    const auto& a = plain["results"][i];
    const auto& b = exported["results"][i];
    EXPECT_EQ(a, b) << "the export's cell differs:\n" << a.dump(1) << "\n" << b.dump(1);
    if (a["status"] != "unsupported") {
      ++ran;
      ++stages[a["stage"].get<std::string>()];
    }
  }
  EXPECT_GT(ran, 200u);
  EXPECT_GT(stages["frag"], 0);
  EXPECT_GT(stages["vert"], 0);
  EXPECT_GT(stages["comp"], 0);
  bool noted = false;
  for (const auto& n : exported["notes"])
    noted |= n.get<std::string>().find("ran as its shadebook export") != std::string::npos;
  EXPECT_TRUE(noted) << exported["notes"].dump();
  // The record it wrote covers every function that ran, with a hash per target.
  const nlohmann::json proof = nlohmann::json::parse(slurp(dir / "proof.json"));
  EXPECT_EQ(proof["prefix"], "eng_");
  EXPECT_GE(proof["functions"].size(), 8u);
  for (const auto& f : proof["functions"]) {
    EXPECT_EQ(f["hashes"].size(), 7u) << f["key"];
    EXPECT_FALSE(f["cells"].empty()) << f["key"];
  }
  fs::remove_all(dir);
}

}  // namespace
