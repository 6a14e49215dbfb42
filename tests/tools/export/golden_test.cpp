// tests/tools/export/golden_test.cpp: every family file's export in every language, checked in
// (SPIRV-Cross's layout: the inputs are glsl/, the references tests/tools/export/reference/LANG/,
// one file per library file), so that a change to a writer or the selection shows as a diff, file
// by file, and the translator can be split or rewritten with its output held to the byte.
// SHADEBOOK_UPDATE_REFERENCE=1 rewrites them (then read the diff: it is the change's effect).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "../validate/support.hpp"
#include "shadebook/export/export.hpp"

namespace ex = shadebook::exporter;
namespace fs = std::filesystem;

namespace {

const std::string kGlsl = SHADEBOOK_SOURCE_DIR "/glsl";
const std::string kReference = SHADEBOOK_SOURCE_DIR "/tests/tools/export/reference";

struct Language {
  const char* name;
  const char* extension;
};
constexpr Language kLanguages[] = {{"glsl", ".glsl"}, {"hlsl", ".hlsl"}, {"wgsl", ".wgsl"}};

TEST(ExportGolden, EveryFamilyFileInEveryLanguageIsItsReference) {
  std::string err;
  auto lib = ex::Library::open(kGlsl, &err);
  ASSERT_TRUE(lib) << err;
  const bool update = std::getenv("SHADEBOOK_UPDATE_REFERENCE") != nullptr;
  std::size_t compared = 0;
  for (const auto& f : lib->files()) {
    // A bundle file (shadebook/lighting.glsl) only includes the family files.
    bool family = false;
    for (const auto& d : f->unit().decls)
      family = family || (!d.guard && d.kind != shadebook::syntax::DeclKind::directive && d.kind != shadebook::syntax::DeclKind::conditional);
    if (!family) continue;
    for (const Language& l : kLanguages) {
      ex::Options o;
      o.roots = {f->name};
      o.language = l.name;
      o.banner = false;
      ex::Export e = ex::run(*lib, o);
      // A file the language cannot take (fixed_function.glsl's #ifdef VULKAN in HLSL, its uniform
      // block in HLSL and WGSL): its
      // reference is the error, NAME.EXT.error.
      std::string text = e.text, suffix;
      if (!e.ok) {
        text.clear();
        for (const auto& d : e.diagnostics) text += shadebook::pp::format(d);
        suffix = ".error";
      }
      const fs::path ref = fs::path(kReference) / l.name / (f->name.substr(0, f->name.size() - 5) + l.extension + suffix);
      if (update) {
        fs::create_directories(ref.parent_path());
        std::ofstream(ref, std::ios::binary) << text;
      }
      EXPECT_EQ(sbtest::slurp(ref.string()), text)
          << "the " << l.name << " export of " << f->name << " is no longer " << ref
          << "; if the change is meant, rerun with SHADEBOOK_UPDATE_REFERENCE=1 and review the diff";
      ++compared;
    }
  }
  EXPECT_EQ(compared, 3u * 25u);  // the 25 family files of glsl/shadebook/
  // No reference without its library file (a file removed or renamed leaves none behind).
  for (const Language& l : kLanguages)
    for (const auto& r : fs::recursive_directory_iterator(fs::path(kReference) / l.name)) {
      if (!r.is_regular_file()) continue;
      const std::string rel = fs::relative(r.path(), fs::path(kReference) / l.name).string();
      std::string stem = rel;
      if (stem.size() > 6 && stem.compare(stem.size() - 6, 6, ".error") == 0) stem.resize(stem.size() - 6);
      const std::string glsl = stem.substr(0, stem.size() - std::string(l.extension).size()) + ".glsl";
      EXPECT_TRUE(lib->file(glsl)) << r.path() << " has no library file " << glsl;
    }
}

// The translator's front end keeps every byte: its GLSL writer, which changes nothing, gives back
// exactly the text the GLSL export is made of, for every family file.
TEST(ExportGolden, TheTranslatorsGlslWriterIsTheIdentity) {
  std::string err;
  auto lib = ex::Library::open(kGlsl, &err);
  ASSERT_TRUE(lib) << err;
  std::size_t compared = 0;
  for (const auto& f : lib->files()) {
    ex::Options o;
    o.roots = {f->name};
    o.banner = false;
    ex::Export e = ex::select(*lib, o);
    ASSERT_TRUE(e.ok) << f->name;
    std::vector<shadebook::pp::Diagnostic> errors;
    const std::string text = ex::glsl_round_trip(e.selection, errors);
    std::string messages;
    for (const auto& d : errors) messages += shadebook::pp::format(d);
    EXPECT_TRUE(errors.empty()) << f->name << ": " << messages;
    const std::string want = e.selection.closure_text();
    std::size_t at = 0;
    while (at < text.size() && at < want.size() && text[at] == want[at]) ++at;
    EXPECT_TRUE(text == want) << f->name << ": the GLSL writer's text differs from byte " << at << ": '"
                              << text.substr(at, 80) << "' instead of '" << want.substr(at, 80) << "'";
    ++compared;
  }
  EXPECT_EQ(compared, 31u);
}

}  // namespace
