// tests/tools/export/export_test.cpp: shadebook export, in-process (shadebook::export) and as users
// run it (the program): what it keeps, renaming, the banner, the options, every bad input the
// issue names (each a clear error with nothing written), and the proof over the whole library.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>

#include "../validate/support.hpp"
#include "shadebook/export/export.hpp"
#include "shadebook/harness/kernel.hpp"
#include "shadebook/compile/compile.hpp"
#include "shadebook/validate/validate.hpp"

namespace ex = shadebook::exporter;
namespace pp = shadebook::pp;
namespace sv = shadebook::validate;
namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

namespace {

const std::string kGlsl = SHADEBOOK_SOURCE_DIR "/glsl";
const std::string kData = SHADEBOOK_SOURCE_DIR "/tests/tools/export/data";

const ex::Library& library() {
  static std::unique_ptr<ex::Library> lib = [] {
    std::string err;
    auto l = ex::Library::open(kGlsl, &err);
    EXPECT_TRUE(l) << err;
    return l;
  }();
  return *lib;
}

const ex::LibraryFunction& function(const std::string& signature) {
  for (const auto& f : library().functions())
    if (f.signature == signature) return f;
  ADD_FAILURE() << "no " << signature;
  return library().functions().front();
}

// The banner with its wrapped lines joined: "//   key:       a b\n//              c" -> "a b c".
std::string unwrapped(const std::string& text) {
  std::string out = text;
  for (std::size_t at; (at = out.find("\n//              ")) != std::string::npos;) out.replace(at, 17, " ");
  return out;
}

// The identifiers of the code (comments left out).
std::set<std::string> code_identifiers(const std::string& text) {
  std::set<std::string> out;
  for (const auto& t : shadebook::syntax::tokenize(text))
    if (t.kind == shadebook::syntax::TokenKind::identifier) out.insert(std::string(t.text(text)));
  return out;
}

std::vector<std::string> defined_functions(const std::string& text) {
  std::vector<std::string> out;
  for (const auto& d : shadebook::syntax::parse(text).decls)
    if (d.kind == shadebook::syntax::DeclKind::function) out.push_back(d.signature());
  return out;
}

// --- what it keeps ------------------------------------------------------------------------------

TEST(Export, KeepsExactlyTheOverloadsGlslangResolves) {
  // sb_halfway calls sb_safeNormalize(vec3, vec3): the vec2 and vec4 overloads stay out, and so
  // does everything else of safe.glsl.
  ex::Export e = ex::export_function(library(), function("sb_halfway(vec3,vec3)"), pp::Target::gl330, std::nullopt);
  ASSERT_TRUE(e.ok);
  EXPECT_EQ(defined_functions(e.text), (std::vector<std::string>{"sb_safeNormalize(vec3,vec3)", "sb_halfway(vec3,vec3)"}));
  EXPECT_THAT(e.text, HasSubstr("#define SB_TINY 1.0e-18"));
  EXPECT_THAT(e.text, Not(HasSubstr("SB_PI")));
  EXPECT_THAT(e.text, Not(HasSubstr("#include")));
  EXPECT_THAT(e.text, Not(HasSubstr("#ifndef SB_COMMON_SAFE_GLSL")));  // guards go
  // Its doc comment and the header lines that concern it.
  EXPECT_THAT(e.text, HasSubstr("#ifndef SHADEBOOK_sb_halfway_vec3_vec3\n#define SHADEBOOK_sb_halfway_vec3_vec3\n"
                                "// (3.2.9): H = (L + V) / |L + V|.\nvec3 sb_halfway(vec3 L, vec3 V) {"));
  EXPECT_THAT(e.text, HasSubstr(" * use:      vec3 sb_halfway(vec3 L, vec3 V)\n"));
  EXPECT_THAT(e.text, HasSubstr(" * domain:   sb_halfway: L unit; V unit\n"));
  EXPECT_THAT(e.text, Not(HasSubstr("sb_blinnPhongNormalization")));
  EXPECT_THAT(e.text, Not(HasSubstr(" * use:      vec2 sb_safeNormalize")));
  EXPECT_THAT(e.text, HasSubstr(" * use:      vec3 sb_safeNormalize(vec3 v, vec3 fallback)\n"));
}

TEST(Export, KeepsStructsMacrosAndTheConditionalsAroundThem) {
  ex::Options o;
  o.roots = {"sb_ffSpotFactor"};
  ex::Export e = ex::run(library(), o);
  ASSERT_TRUE(e.ok) << (e.diagnostics.empty() ? "" : e.diagnostics[0].message);
  EXPECT_THAT(e.text, HasSubstr("struct sb_FFLight {"));
  EXPECT_THAT(e.text, Not(HasSubstr("struct sb_FFMaterial")));
  EXPECT_THAT(e.text, HasSubstr("float sb_fixedFunction_pow(float x, float y)"));  // the private helper it calls
  EXPECT_THAT(e.text, Not(HasSubstr("SB_FF_MAX_LIGHTS")));
  ex::Options all;
  all.roots = {"shadebook/lighting/fixed_function.glsl"};
  ex::Export f = ex::run(library(), all);
  ASSERT_TRUE(f.ok);
  // The options keep their #ifndef defaults; the uniform block keeps its #if.
  EXPECT_THAT(f.text, HasSubstr("#ifndef SB_FF_MAX_LIGHTS\n#define SB_FF_MAX_LIGHTS 8\n#endif\n"));
  EXPECT_THAT(f.text, HasSubstr("#ifdef VULKAN\n#define SB_FF_BLOCK_QUALIFIER layout(std140, set = 0, binding = SB_FF_BINDING) uniform\n#else\n"));
  for (pp::Target t : pp::all_targets) {
    sv::Check c = sv::check_text(f.text, t, "fixed_function export");
    EXPECT_TRUE(c.passed) << pp::target_name(t) << (c.diagnostics.empty() ? "" : ": " + c.diagnostics[0].message);
  }
}

TEST(Export, RenamesCodeAndTheCommentsThatNameIt) {
  ex::Options o;
  o.roots = {"sb_blinnPhong"};
  o.prefix = "my_";
  ex::Export e = ex::run(library(), o);
  ASSERT_TRUE(e.ok);
  for (const auto& id : code_identifiers(e.text)) EXPECT_TRUE(id.compare(0, 3, "sb_") != 0 && id.compare(0, 3, "SB_") != 0) << id;
  EXPECT_THAT(e.text, HasSubstr("float my_blinnPhong(vec3 N, vec3 L, vec3 V, float shininess) {"));
  EXPECT_THAT(e.text, HasSubstr("#define MY_TINY 1.0e-18"));
  EXPECT_THAT(e.text, HasSubstr("then my_blinnPhongHalfway."));                 // a doc comment
  EXPECT_THAT(e.text, HasSubstr(" * offdomain: my_safePow: x <= MY_TINY"));     // a header line
  EXPECT_THAT(unwrapped(e.text), HasSubstr("sb_ is 'my_' here, and SB_ 'MY_'"));
  // --prefix '' drops it.
  o.prefix = "";
  o.roots = {"sb_Light"};
  ex::Export d = ex::run(library(), o);
  ASSERT_TRUE(d.ok);
  EXPECT_THAT(d.text, HasSubstr("struct Light {"));
}

TEST(Export, TargetWritesVersionAndPrecisionAsIncludeDoes) {
  ex::Options o;
  o.roots = {"sb_lerp(float,float,float)"};
  o.target = pp::Target::es300;
  ex::Export e = ex::run(library(), o);
  ASSERT_TRUE(e.ok);
  EXPECT_EQ(e.text.rfind("#version 300 es\n", 0), 0u);
  EXPECT_THAT(e.text, HasSubstr("precision highp float;\nprecision highp int;\n"));
  EXPECT_LT(e.text.find("precision highp float"), e.text.find("\nfloat sb_lerp("));
  o.target.reset();
  ex::Export block = ex::run(library(), o);
  ASSERT_TRUE(block.ok);
  EXPECT_THAT(block.text, Not(HasSubstr("\n#version")));
  EXPECT_NE(block.text.rfind("#version", 0), 0u);
  EXPECT_THAT(unwrapped(block.text), HasSubstr("none: a block without #version, to paste into a shader"));
}

TEST(Export, TheBannerSaysWhereItCameFromAndWhatWasMeasured) {
  ex::Options o;
  o.roots = {"sb_halfway"};
  o.target = pp::Target::gl330;
  o.command = "shadebook export --target gl330 sb_halfway";
  o.proof = "-";
  o.banner_style = ex::Options::BannerStyle::full;
  ex::Export e = ex::run(library(), o);
  ASSERT_TRUE(e.ok);
  EXPECT_THAT(e.text, HasSubstr("// Exported by shadebook " + std::string(ex::version()) + " (commit " + std::string(ex::commit())));
  EXPECT_THAT(e.text, HasSubstr("//   command:   shadebook export --target gl330 sb_halfway\n"));
  EXPECT_THAT(e.text, HasSubstr("//   roots:     sb_halfway\n"));
  EXPECT_THAT(e.text, HasSubstr("//   functions: sb_safeNormalize(vec3,vec3), sb_halfway(vec3,vec3)\n"));
  EXPECT_THAT(e.text, HasSubstr("//   target:    gl330: GLSL 3.30"));
  EXPECT_THAT(e.text, HasSubstr("//   licence:   MIT License, Copyright (c) 2026 The shadebook authors"));
  EXPECT_THAT(unwrapped(e.text), HasSubstr("sb_halfway(vec3,vec3): not measured (no proof record)"));
}

// What the banner reads of a record (proof_for: its header and a few functions' lines, read
// without a JSON parser where they have proof_to_json's layout) is what the JSON parser reads of
// the whole: for every function of the shipped record, for a record whose key and cells need
// escapes or are not ASCII, for the same record laid out otherwise (pretty-printed), and for keys
// it lacks (left out, not an error); a file that is not a record is one.
TEST(Export, TheBannersReadingOfARecordIsTheJsonParsersReading) {
  auto same = [](const ex::ProofRecord& a, const ex::ProofRecord& b, const std::string& what) {
    EXPECT_EQ(a.shadebook, b.shadebook) << what;
    EXPECT_EQ(a.command, b.command) << what;
    EXPECT_EQ(a.seed, b.seed) << what;
    EXPECT_EQ(a.samples, b.samples) << what;
    EXPECT_EQ(a.prefix, b.prefix) << what;
    ASSERT_EQ(a.functions.size(), b.functions.size()) << what;
    for (std::size_t i = 0; i < a.functions.size(); ++i) {
      const auto &fa = a.functions[i], &fb = b.functions[i];
      EXPECT_EQ(fa.key, fb.key) << what;
      EXPECT_EQ(fa.hashes, fb.hashes) << what << " " << fa.key;
      ASSERT_EQ(fa.cells.size(), fb.cells.size()) << what << " " << fa.key;
      for (std::size_t c = 0; c < fa.cells.size(); ++c) {
        EXPECT_EQ(fa.cells[c].config, fb.cells[c].config);
        EXPECT_EQ(fa.cells[c].target, fb.cells[c].target);
        EXPECT_EQ(fa.cells[c].stage, fb.cells[c].stage);
        EXPECT_EQ(fa.cells[c].status, fb.cells[c].status);
        EXPECT_EQ(fa.cells[c].budget_ratio, fb.cells[c].budget_ratio);
        EXPECT_EQ(fa.cells[c].gl_version, fb.cells[c].gl_version) << what << " " << fa.key << " cell " << c;
      }
    }
  };
  auto parsed = [](const std::string& path) {
    std::string err;
    auto r = ex::proof_from_json(sbtest::slurp(path), &err);
    EXPECT_TRUE(r) << err;
    return r ? *r : ex::ProofRecord{};
  };
  auto keys_of = [](const ex::ProofRecord& r) {
    std::vector<std::string> k;
    for (const auto& f : r.functions) k.push_back(f.key);
    return k;
  };
  const std::string shipped = ex::shipped_proof(kGlsl);
  ASSERT_FALSE(shipped.empty());
  const ex::ProofRecord whole = parsed(shipped);
  ASSERT_GE(whole.functions.size(), 100u);
  std::string err;
  auto all = ex::proof_for(shipped, keys_of(whole), &err);
  ASSERT_TRUE(all) << err;
  same(*all, whole, "the shipped record");
  // Keys in another order, one it lacks.
  auto some = ex::proof_for(shipped, {whole.functions[7].key, "nowhere.glsl|sb_none()", whole.functions[2].key}, &err);
  ASSERT_TRUE(some) << err;
  ex::ProofRecord expected = whole;
  expected.functions = {whole.functions[7], whole.functions[2]};
  same(*some, expected, "two keys and one the record lacks");

  sbtest::Scratch s("proof_for");
  ex::ProofRecord odd = whole;
  odd.functions.resize(3);
  odd.command = "shadebook check --export --proof-out \"a record.json\"";
  odd.functions[1].key = "shadebook/\"odd\".glsl|sb_f(float)";
  odd.functions[2].cells[0].config = "egl/llvmpipe\u00e9";
  odd.functions[2].cells[0].gl_version = "";
  const std::string odd_path = (s.dir / "odd.json").string();
  std::ofstream(odd_path, std::ios::binary) << ex::proof_to_json(odd);
  auto odd_read = ex::proof_for(odd_path, keys_of(odd), &err);
  ASSERT_TRUE(odd_read) << err;
  same(*odd_read, parsed(odd_path), "escapes and UTF-8");
  EXPECT_EQ(odd_read->command, "shadebook check --export --proof-out \"a record.json\"");
  EXPECT_EQ(odd_read->functions[1].key, "shadebook/\"odd\".glsl|sb_f(float)");

  const std::string pretty = (s.dir / "pretty.json").string();
  std::ofstream(pretty, std::ios::binary) << nlohmann::json::parse(ex::proof_to_json(odd)).dump(2);
  auto pretty_read = ex::proof_for(pretty, keys_of(odd), &err);
  ASSERT_TRUE(pretty_read) << err;
  same(*pretty_read, parsed(odd_path), "pretty-printed");

  const std::string not_one = (s.dir / "not.json").string();
  std::ofstream(not_one) << "[1, 2]\n";
  err.clear();
  EXPECT_FALSE(ex::proof_for(not_one, {"a|b()"}, &err));
  EXPECT_THAT(err, HasSubstr("not a proof record"));
  EXPECT_FALSE(ex::proof_for((s.dir / "missing.json").string(), {"a|b()"}, &err));
  EXPECT_EQ(err, "No such file or directory");
}

// A record proves exactly the text it hashed: a record for another text proves nothing.
TEST(Export, TheProofHoldsOnlyForTheTextTheRecordHashed) {
  sbtest::Scratch s("export_proof");
  const ex::LibraryFunction& fn = function("sb_halfway(vec3,vec3)");
  ex::ProofRecord r;
  r.seed = 7;
  r.samples = 64;
  ex::ProofFunction pf;
  pf.key = "shadebook/lighting/blinn_phong.glsl|sb_halfway(vec3,vec3)";
  pf.hashes["gl330"] = ex::closure_hash(library(), fn, pp::Target::gl330);
  pf.cells.push_back({"egl/llvmpipe", "gl330", "frag", "pass", 0.25, "4.5 (Core Profile) Mesa 22.3.6"});
  pf.cells.push_back({"egl/softpipe", "gl330", "vert", "pass", 0.5, "3.3 (Core Profile) Mesa 22.3.6"});
  r.functions.push_back(pf);
  const std::string good = s.write("good.json", ex::proof_to_json(r));
  r.functions[0].hashes["gl330"] = "fnv1a64:0000000000000000";
  const std::string stale = s.write("stale.json", ex::proof_to_json(r));
  ex::Options o;
  o.roots = {"sb_halfway"};
  o.target = pp::Target::gl330;
  o.proof = good;
  o.banner_style = ex::Options::BannerStyle::full;
  ex::Export e = ex::run(library(), o);
  ASSERT_TRUE(e.ok);
  const std::string banner = unwrapped(e.text);
  EXPECT_THAT(banner, HasSubstr("sb_halfway(vec3,vec3): its export alone, before renaming, passed in 2 of 2 cells (gl330 x frag vert"));
  EXPECT_THAT(banner, HasSubstr("worst 0.50 of its error budget (egl/softpipe gl330 vert)"));
  EXPECT_THAT(banner, HasSubstr("seed 7, 64 random samples, Mesa 22.3.6"));
  EXPECT_THAT(banner, HasSubstr("sb_safeNormalize(vec3,vec3): not measured (not in the proof record)"));
  // The same record in another JSON layout (export reads the layout it writes by lines) says the same.
  o.proof = s.write("pret.json", nlohmann::json::parse(sbtest::slurp(good)).dump(2));  // as long a name as good.json
  EXPECT_EQ(std::regex_replace(ex::run(library(), o).text, std::regex("pret\\.json"), "good.json"), e.text);
  o.roots = {"sb_halfway(vec3,vec3)"};
  o.proof = good;
  EXPECT_THAT(unwrapped(ex::run(library(), o).text), HasSubstr("worst 0.50 of its error budget (egl/softpipe gl330 vert)"));
  o.roots = {"sb_halfway"};
  o.proof = stale;
  ex::Export st = ex::run(library(), o);
  EXPECT_THAT(unwrapped(st.text), HasSubstr("sb_halfway(vec3,vec3): not measured (the record proves another text"));
  // And --verify-proof says which.
  auto v = sbtest::shadebook("export --verify-proof '" + stale + "'", s.dir.string());
  EXPECT_EQ(v.rc, 1);
  EXPECT_THAT(v.err, HasSubstr("shadebook/lighting/blinn_phong.glsl|sb_halfway(vec3,vec3) gl330: the record proves fnv1a64:0000000000000000"));
  EXPECT_THAT(v.err, HasSubstr("tools/shadebook check --export --proof-out harness/export_proof.json"));
  EXPECT_EQ(sbtest::shadebook("export --proof '" + stale + "' --verify-proof", s.dir.string()).err, v.err);
}

// The build's index of glslang's answers gives glslang's own answers: every public function's
// export per target hashes the same as the index records it (its C lines), selected now through
// the index (its N and F lines), through the index with one Oracle for them all (as
// --verify-proof and check --export read it: units read before must not stand in for the next),
// and from glslang asked directly.
TEST(Export, TheIndexGivesWhatGlslangGives) {
  const char* before = std::getenv("SHADEBOOK_EXPORT_INDEX");
  const std::string saved = before ? before : "";
  ASSERT_TRUE(fs::exists(SHADEBOOK_EXPORT_INDEX_FILE)) << SHADEBOOK_EXPORT_INDEX_FILE;
  ::setenv("SHADEBOOK_EXPORT_INDEX", SHADEBOOK_EXPORT_INDEX_FILE, 1);
  ex::ProofRecord r;
  std::size_t pairs = 0;
  for (const auto& fn : library().functions()) {
    if (!fn.is_public) continue;
    ex::ProofFunction pf;
    pf.key = fn.file->name + "|" + fn.signature;
    const std::vector<pp::Target> all(std::begin(pp::all_targets), std::end(pp::all_targets));
    for (pp::Target t : fn.targets.empty() ? all : fn.targets) {
      const std::string recorded = ex::closure_hash(library(), fn, t);  // the index's C line
      pf.hashes[std::string(pp::target_name(t))] = recorded;
      EXPECT_FALSE(recorded.empty()) << pf.key << " " << pp::target_name(t);
      // The selection made now through the index (its N lines find the function's file, its
      // graphs the calls) gives the text the index's hash is of.
      ex::Options o;
      o.roots = {fn.signature};
      o.target = t;
      o.proof = "-";
      ex::Export e = ex::select(library(), o);
      EXPECT_TRUE(e.ok) << pf.key << " " << pp::target_name(t);
      EXPECT_EQ(ex::text_hash(e.selection.closure_text()), recorded) << pf.key << " " << pp::target_name(t);
      ++pairs;
    }
    r.functions.push_back(pf);
  }
  EXPECT_GE(pairs, 700u);
  EXPECT_EQ(ex::stale_proofs(library(), r), std::vector<std::string>{}) << "through the index, one Oracle";
  ::setenv("SHADEBOOK_EXPORT_INDEX", "none", 1);
  EXPECT_EQ(ex::stale_proofs(library(), r), std::vector<std::string>{}) << "glslang asked directly";
  if (before) ::setenv("SHADEBOOK_EXPORT_INDEX", saved.c_str(), 1);
  else ::unsetenv("SHADEBOOK_EXPORT_INDEX");
}

// The index's closure hashes are of the library it was made from: a copy with the same text uses
// them (its digest is the same), a copy where one doc comment, one file's name or glsl/README.md's
// corrections differ has another digest, and its closure hashes are glslang's answers for its own
// text (the edited function's export hash changes, as it must for the banner to call the old
// record stale).
TEST(Export, TheIndexClosuresHoldOnlyForTheLibraryTheyWereMadeFrom) {
  const char* before = std::getenv("SHADEBOOK_EXPORT_INDEX");
  const std::string saved = before ? before : "";
  ::setenv("SHADEBOOK_EXPORT_INDEX", SHADEBOOK_EXPORT_INDEX_FILE, 1);
  const fs::path tmp = fs::temp_directory_path() / ("sb_export_digest_" + std::to_string(::getpid()));
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  auto copy = [&](const std::string& name) {
    fs::copy(kGlsl, tmp / name, fs::copy_options::recursive);
    return (tmp / name).string();
  };
  auto open = [](const std::string& root) {
    std::string err;
    auto l = ex::Library::open(root, &err);
    EXPECT_TRUE(l) << err;
    return l;
  };
  auto fn_of = [](const ex::Library& lib, const std::string& sig) -> const ex::LibraryFunction& {
    for (const auto& f : lib.functions())
      if (f.signature == sig) return f;
    ADD_FAILURE() << sig;
    return lib.functions().front();
  };
  auto replace = [](const fs::path& file, const std::string& from, const std::string& to) {
    std::string text = sbtest::slurp(file);
    const std::size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    std::ofstream(file, std::ios::binary) << text;
  };
  const std::string sig = "sb_safeNormalize(vec3,vec3)";
  const std::string shipped = ex::closure_hash(library(), fn_of(library(), sig), pp::Target::gl330);
  ASSERT_FALSE(shipped.empty());

  auto same = open(copy("same"));
  EXPECT_EQ(same->digest(), library().digest());
  EXPECT_EQ(ex::closure_hash(*same, fn_of(*same, sig), pp::Target::gl330), shipped);

  const std::string edited = copy("edited");
  replace(edited + "/shadebook/common/safe.glsl", "\nvec3 sb_safeNormalize(vec3 v, vec3 fallback) {",
          "\n// A doc comment the index never saw.\nvec3 sb_safeNormalize(vec3 v, vec3 fallback) {");
  auto e = open(edited);
  EXPECT_NE(e->digest(), library().digest());
  const std::string through_index = ex::closure_hash(*e, fn_of(*e, sig), pp::Target::gl330);
  EXPECT_NE(through_index, shipped) << "the index's hash of the old text";
  ::setenv("SHADEBOOK_EXPORT_INDEX", "none", 1);
  EXPECT_EQ(ex::closure_hash(*e, fn_of(*e, sig), pp::Target::gl330), through_index);
  ::setenv("SHADEBOOK_EXPORT_INDEX", SHADEBOOK_EXPORT_INDEX_FILE, 1);

  const std::string readme = copy("readme");
  std::ofstream(readme + "/README.md", std::ios::app) << "\n";
  EXPECT_NE(open(readme)->digest(), library().digest());
  const std::string renamed = copy("renamed");
  fs::rename(renamed + "/shadebook/interpolation/lerp.glsl", renamed + "/shadebook/interpolation/lerp2.glsl");
  EXPECT_NE(open(renamed)->digest(), library().digest());

  fs::remove_all(tmp);
  if (before) ::setenv("SHADEBOOK_EXPORT_INDEX", saved.c_str(), 1);
  else ::unsetenv("SHADEBOOK_EXPORT_INDEX");
}

// --- the proof over the whole library -----------------------------------------------------------

// Every public function of the registry (the harness's scan of the library, not a list) exported
// alone, renamed with a prefix that is not sb_, compiles on its own with glslang for every target
// it claims, both as a paste-ready block and with its own #version; nothing in its code keeps an
// sb_ name, and the function is there under its new name.
TEST(Export, EveryPublicFunctionAloneRenamedCompilesForEveryTargetItClaims) {
  const shadebook::harness::Library reg = shadebook::harness::scan_library(kGlsl);
  ASSERT_GE(reg.functions().size(), 100u);
  std::size_t compiled = 0;
  for (const shadebook::harness::Function* f : reg.functions()) {
    const ex::LibraryFunction* lf = nullptr;
    for (const auto& x : library().functions())
      if (x.file->name == f->file && x.signature == f->sig.key()) lf = &x;
    ASSERT_NE(lf, nullptr) << f->sig.key();
    ASSERT_FALSE(f->contract.targets.empty()) << f->sig.key();
    for (pp::Target t : f->contract.targets) {
      ex::Export e = ex::export_function(library(), *lf, t, std::string("eng_"));
      ASSERT_TRUE(e.ok) << f->sig.key() << " " << pp::target_name(t) << ": " << (e.diagnostics.empty() ? "" : e.diagnostics[0].message);
      const auto ids = code_identifiers(e.text);
      EXPECT_TRUE(ids.count("eng_" + f->sig.name.substr(3))) << f->sig.key();
      for (const auto& id : ids) EXPECT_NE(id.compare(0, 3, "sb_"), 0) << f->sig.key() << ": " << id;
      sv::Check c = sv::check_text(e.text, t, f->sig.key() + " exported");
      EXPECT_TRUE(c.passed) << f->sig.key() << " for " << pp::target_name(t) << ":\n"
                            << (c.diagnostics.empty() ? "" : pp::format(c.diagnostics[0])) << e.text;
      // With its own #version and banner too (the oldest and the newest target it claims: what
      // differs between targets there is the preprocessor's #version and precision, tested on
      // their own in tests/tools/preprocess).
      if (t != f->contract.targets.front() && t != f->contract.targets.back()) {
        ++compiled;
        continue;
      }
      ex::Export whole = ex::export_function(library(), *lf, t, std::string("eng_"), true, true);
      ASSERT_TRUE(whole.ok);
      ASSERT_EQ(whole.text.rfind(std::string(pp::target_version_line(t)), 0), 0u) << whole.text.substr(0, 80);
      sv::Check w = sv::check_text(whole.text, t, f->sig.key() + " exported with #version");
      EXPECT_TRUE(w.passed) << f->sig.key() << " for " << pp::target_name(t) << " with #version:\n"
                            << (w.diagnostics.empty() ? "" : pp::format(w.diagnostics[0]));
      ++compiled;
    }
  }
  std::cout << "exported alone, renamed and compiled: " << reg.functions().size() << " functions, " << compiled
            << " function x target pairs\n";
}

// Two exports that share code (both reach sb_safeNormalize, sb_Light and SB_TINY) pasted into one
// shader compile for every target, as do two under different prefixes; without the per-item
// guards the same pair does not (the test can fail).
TEST(Export, TwoOverlappingExportsComposeForEveryTarget) {
  auto text = [](std::vector<std::string> roots, pp::Target t, const char* prefix, bool guards = true) {
    ex::Options o;
    o.roots = std::move(roots);
    o.target = t;
    o.version_line = false;
    o.proof = "-";
    o.item_guards = guards;
    if (prefix) o.prefix = std::string(prefix);
    ex::Export e = ex::run(library(), o);
    EXPECT_TRUE(e.ok) << (e.diagnostics.empty() ? "" : e.diagnostics[0].message);
    return e.text;
  };
  for (pp::Target t : pp::all_targets) {
    const std::string a = text({"sb_halfway", "sb_phongShade"}, t, nullptr);
    const std::string b = text({"sb_blinnPhong", "sb_blinnPhongShade", "sb_Light"}, t, nullptr);
    const std::string head = std::string(pp::target_version_line(t)) + "\n" + (pp::target_is_es(t) ? "precision highp float;\n" : "");
    sv::Check both = sv::check_text(head + a + b, t, "two exports");
    EXPECT_TRUE(both.passed) << pp::target_name(t) << ": " << (both.diagnostics.empty() ? "" : pp::format(both.diagnostics[0]));
    // One included by the other's user twice over, and in the other order.
    sv::Check again = sv::check_text(head + b + a + b, t, "b a b");
    EXPECT_TRUE(again.passed) << pp::target_name(t) << ": " << (again.diagnostics.empty() ? "" : pp::format(again.diagnostics[0]));
    // Different prefixes: both sets of names defined, neither hides the other.
    const std::string mine = text({"sb_blinnPhong"}, t, "my_"), theirs = text({"sb_blinnPhong"}, t, "eng_");
    sv::Check two = sv::check_text(head + mine + theirs + "float sb_test_use(vec3 n) { return my_blinnPhong(n, n, n, 2.0) + "
                                                          "eng_blinnPhong(n, n, n, 2.0); }\n",
                                   t, "two prefixes");
    EXPECT_TRUE(two.passed) << pp::target_name(t) << ": " << (two.diagnostics.empty() ? "" : pp::format(two.diagnostics[0]));
    // The same pair without the guards is a redefinition: what the guards are for.
    sv::Check bare = sv::check_text(head + text({"sb_halfway"}, t, nullptr, false) + text({"sb_blinnPhong"}, t, nullptr, false), t,
                                    "unguarded");
    EXPECT_FALSE(bare.passed) << pp::target_name(t);
  }
  // HLSL's exports compose the same way (glslang's HLSL front end, every function kept).
  auto hlsl = [](std::vector<std::string> roots) {
    ex::Options o;
    o.roots = std::move(roots);
    o.language = "hlsl";
    o.proof = "-";
    ex::Export e = ex::run(library(), o);
    EXPECT_TRUE(e.ok) << (e.diagnostics.empty() ? "" : e.diagnostics[0].message);
    return e.text;
  };
  const std::string ha = hlsl({"sb_halfway", "sb_phongShade"}), hb = hlsl({"sb_blinnPhong", "sb_blinnPhongShade"});
  EXPECT_THAT(ha, HasSubstr("#ifndef SHADEBOOK_sb_safeNormalize_vec3_vec3\n#define SHADEBOOK_sb_safeNormalize_vec3_vec3\n"));
  shadebook::compile::Spirv hs = shadebook::compile::spirv_from_hlsl(ha + hb + "float4 main() : SV_Target { return float4(0, 0, 0, 0); }\n", sv::Stage::frag,
                                     "two HLSL exports", true);
  EXPECT_TRUE(hs.diagnostics.empty()) << (hs.diagnostics.empty() ? "" : pp::format(hs.diagnostics[0]));
  EXPECT_FALSE(hs.words.empty());
  // The guard names are documented and stable: a function's, a struct's, a macro's.
  const std::string a = text({"sb_halfway", "sb_phongShade"}, pp::Target::gl330, "my_");
  EXPECT_THAT(a, HasSubstr("#ifndef SHADEBOOK_my_safeNormalize_vec3_vec3\n#define SHADEBOOK_my_safeNormalize_vec3_vec3\n"));
  EXPECT_THAT(a, HasSubstr("#ifndef SHADEBOOK_my_Light\n#define SHADEBOOK_my_Light\n"));
  EXPECT_THAT(a, HasSubstr("#ifndef MY_TINY\n// Floor for squared lengths"));
  EXPECT_THAT(a, HasSubstr("#ifndef SHADEBOOK_my_phongShade_my_Light_my_Material_vec4_vec3_vec3\n"));
  EXPECT_EQ(ex::guard_name("my_f", nullptr), "SHADEBOOK_my_f");
  const std::vector<std::string> none;
  EXPECT_EQ(ex::guard_name("my_f", &none), "SHADEBOOK_my_f_void");
}

// --- options as users give them -----------------------------------------------------------------

class ExportCli : public ::testing::Test {
 protected:
  // One folder per test: ctest runs the tests of a fixture in parallel.
  sbtest::Scratch s{std::string("export_cli_") + ::testing::UnitTest::GetInstance()->current_test_info()->name()};
  sbtest::Run run(const std::string& args) { return sbtest::shadebook("export " + args, s.dir.string()); }
};

TEST_F(ExportCli, WritesAtomicallyWithADepfileGuardAndCppHeader) {
  auto r = run("--guard MY_LIGHTING_GLSL --prefix my_ -o out.glsl -MD sb_lambert");
  ASSERT_EQ(r.rc, 0) << r.err;
  const std::string text = sbtest::slurp(s.path("out.glsl"));
  EXPECT_THAT(text, HasSubstr("#ifndef MY_LIGHTING_GLSL\n#define MY_LIGHTING_GLSL\n"));
  EXPECT_EQ(text.substr(text.size() - 7), "#endif\n");
  const std::string dep = sbtest::slurp(s.path("out.glsl.d"));
  EXPECT_EQ(dep.rfind("out.glsl:", 0), 0u) << dep;
  EXPECT_THAT(dep, HasSubstr("glsl/shadebook/lighting/lambert.glsl"));
  auto c = run("--emit cpp --symbol engine::shaders::lambert -o lambert.hpp -MF deps.d -MT lambert.hpp sb_lambert");
  ASSERT_EQ(c.rc, 0) << c.err;
  const std::string hpp = sbtest::slurp(s.path("lambert.hpp"));
  EXPECT_THAT(hpp, HasSubstr("// Generated by shadebook export sb_lambert; do not edit."));
  EXPECT_THAT(hpp, HasSubstr("namespace engine::shaders {"));
  EXPECT_THAT(hpp, HasSubstr("inline constexpr std::string_view lambert ="));
  EXPECT_EQ(sbtest::slurp(s.path("deps.d")).rfind("lambert.hpp:", 0), 0u);
  // Both spellings of an option's value, an empty one too.
  auto empty = run("--prefix= --emit=cpp --symbol=a::b sb_lambert");
  ASSERT_EQ(empty.rc, 0) << empty.err;
  EXPECT_THAT(empty.out, HasSubstr("float lambert("));
  auto eq = run("--target=gl330 --prefix=eng_ sb_lambert");
  ASSERT_EQ(eq.rc, 0) << eq.err;
  EXPECT_THAT(eq.out, HasSubstr("#version 330 core"));
  EXPECT_THAT(eq.out, HasSubstr("float eng_lambert("));
  // The banner quotes the command line as it was given.
  auto q = run("--prefix=my_ -MD -o quat.glsl 'sb_quat*'");
  ASSERT_EQ(q.rc, 0) << q.err;
  EXPECT_THAT(sbtest::slurp(s.path("quat.glsl")), HasSubstr("//   command:   shadebook export --prefix=my_ -MD -o quat.glsl 'sb_quat*'\n"));
}

TEST_F(ExportCli, UsageErrorsExitTwo) {
  for (const char* args : {"", "--target gl999 sb_lambert", "--emit cpp sb_lambert", "--bogus sb_lambert",
                           "--prefix 9x sb_lambert", "--prefix a-b sb_lambert", "--prefix gl_ sb_lambert", "--prefix GL_x sb_lambert",
                           "--guard 'not one' sb_lambert", "--lang msl sb_lambert", "--from x.frag sb_lambert"}) {
    auto r = run(args);
    EXPECT_EQ(r.rc, 2) << args << "\n" << r.err;
    EXPECT_THAT(r.err, HasSubstr("error")) << args;
  }
  EXPECT_THAT(run("--prefix 9x sb_lambert").err, HasSubstr("--prefix '9x' is not the start of an identifier"));
  EXPECT_THAT(run("--prefix gl_ sb_lambert").err, HasSubstr("starts with gl_"));
  EXPECT_THAT(run("--lang msl sb_lambert").err, HasSubstr("unknown language 'msl' (glsl, hlsl, wgsl)"));
}

// Every bad input the issue names: a clear error, exit 1, and nothing written (the output that
// was there before is still there).
TEST_F(ExportCli, BadInputIsAClearErrorAndNothingIsWritten) {
  s.write("out.glsl", "before\n");
  s.write("a_file", "x");
  s.write("locked.frag", "#version 330 core\nvoid main() {}\n");
  fs::create_directories(s.dir / "a_folder.frag");
  struct Case {
    std::string args;
    std::vector<std::string> says;
  };
  const std::string lib = "--glsl '" + kData + "/lib' ";
  const std::vector<Case> cases = {
      {"sb_blinPhong", {"no function, struct or macro 'sb_blinPhong' in the library; closest: sb_blinnPhong"}},
      {"'sb_quux*'", {"'sb_quux*' matches no function, struct or macro of the library"}},
      {"'sb_safeNormalize(vec3)'",
       {"no overload 'sb_safeNormalize(vec3)' in the library", "there is: sb_safeNormalize(vec2,vec2)",
        "there is: sb_safeNormalize(vec3,vec3)", "there is: sb_safeNormalize(vec4,vec4)"}},
      {lib + "--target es300 sb_only330",
       {"shadebook/test/limited.glsl:8: error: sb_only330 is not available for es300: its header claims gl330 gl450 vk450",
        "' * targets:  sb_only330: gl330 gl450 vk450'"}},
      {"--prefix '' sb_smoothstep",
       {"renaming sb_smoothstep to smoothstep collides with the built-in function smoothstep of GLSL 1.10 (gl110)"}},
      {lib + "--prefix '' --target gl450 sb_sample",
       {"renaming sb_sample to sample collides with 'sample', a keyword or reserved word of GLSL 4.50 (gl450)"}},
      {lib + "--prefix '' sb_TWO", {"renaming sb_TWO to TWO collides with SB_TWO, renamed to TWO too"}},
      {"--prefix '' --from '" + kData + "/shaders/mine.frag'",
       {"renaming sb_lambert to lambert collides with 'lambert' declared at"}},
      {"--from '" + kData + "/shaders/broken.frag'",
       {"shaders/broken.frag:5:", "'sb_phong' : no matching overloaded function found",
        "cannot export from", "it does not compile for gl330"}},
      {"--from '" + kData + "/shaders/nothing.frag'", {"uses nothing from the library", "nothing to export"}},
      {"--from missing.frag", {"missing.frag: error: no such file"}},
      {"--from a_folder.frag", {"a_folder.frag: error: is a folder, not a file"}},
      {"-o a_file/out.glsl sb_lambert", {"cannot write 'a_file/out.glsl': cannot create folder 'a_file': a file is in the way"}},
  };
  for (const auto& c : cases) {
    auto r = run(c.args + (c.args.find(" -o ") == std::string::npos && c.args.rfind("-o ", 0) != 0 ? " -o out.glsl" : ""));
    EXPECT_EQ(r.rc, 1) << c.args << "\n" << r.err;
    for (const auto& say : c.says) EXPECT_THAT(r.err, HasSubstr(say)) << c.args;
    EXPECT_EQ(sbtest::slurp(s.path("out.glsl")), "before\n") << c.args << ": the output changed";
    EXPECT_EQ(sbtest::slurp(s.path("a_file")), "x") << c.args;
    EXPECT_THAT(r.err, Not(HasSubstr("created folder"))) << c.args;
  }
  // An output folder that does not exist is made, and said, as every command does (issue 11); a
  // failed export makes none.
  auto bad = run("sb_blinPhong -o no/such/folder/out.glsl -MD");
  EXPECT_EQ(bad.rc, 1);
  EXPECT_FALSE(fs::exists(s.dir / "no"));
  auto made = run("sb_lambert -o new/dir/out.glsl -MD -MF deps/out.d");
  ASSERT_EQ(made.rc, 0) << made.err;
  EXPECT_THAT(sbtest::slurp(s.path("new/dir/out.glsl")), HasSubstr("float sb_lambert("));
  EXPECT_EQ(sbtest::slurp(s.path("deps/out.d")).rfind("new/dir/out.glsl:", 0), 0u);
  EXPECT_THAT(made.err, HasSubstr("shadebook export: created folder 'new/dir'\n"));
  EXPECT_THAT(made.err, HasSubstr("shadebook export: created folder 'deps'\n"));
  // An unreadable file, where the system can make one (root reads every file).
  if (::geteuid() != 0) {
    fs::permissions(s.dir / "locked.frag", fs::perms::none);
    auto r = run("--from locked.frag -o out.glsl");
    EXPECT_EQ(r.rc, 1);
    EXPECT_THAT(r.err, HasSubstr("locked.frag"));
    EXPECT_EQ(sbtest::slurp(s.path("out.glsl")), "before\n");
  } else {
    std::cout << "running as root: every file is readable, so the unreadable case is the folder one above\n";
  }
}

// --- engines, the banner a user keeps, names that would not compile ------------------------------

// --engine three's bad input (docs/engines.md's table): each a clear error, nothing written.
TEST_F(ExportCli, EngineBadInput) {
  const std::string three = SHADEBOOK_THREE_DIR;
  ASSERT_TRUE(fs::is_regular_file(three + "/package.json"))
      << "three.js is not installed at " << three << ": tools/shadebook test installs tools/npm's pinned packages";
  s.write("out.glsl", "before\n");
  s.write("not_three/package.json", "{\"name\": \"react\", \"version\": \"19.0.0\"}");
  fs::create_directories(s.dir / "empty");
  struct Case {
    std::string args;
    int rc;
    std::vector<std::string> says;
  };
  const std::vector<Case> cases = {
      {"--engine unity sb_lambert", 2, {"unknown engine 'unity' (three)"}},
      {"--engine three --material Phong sb_lambert", 2,
       {"unknown material 'Phong' (ShaderMaterial, ShaderMaterial.GLSL3, RawShaderMaterial, RawShaderMaterial.GLSL3)"}},
      {"--engine three --three not_three sb_lambert", 2, {"'not_three' is not a three.js package: its package.json does not name \"three\""}},
      {"--engine three --three empty sb_lambert", 2, {"'empty' is not a three.js package", "package.json"}},
      {"--engine three --target es300 sb_lambert", 2, {"--target is the engine's to decide"}},
      {"--engine three --lang hlsl sb_lambert", 2, {"--engine three takes GLSL"}},
      {"--material RawShaderMaterial sb_lambert", 2, {"--material is for --engine"}},
      {"--engine three --prefix '' sb_blinnPhong SB_PI", 1,
       {"renaming SB_PI to PI collides with three.js's own PI (ShaderChunk common)", "--prefix my_ gives MY_PI"}},
  };
  for (const auto& c : cases) {
    auto r = run(c.args + " -o out.glsl");
    EXPECT_EQ(r.rc, c.rc) << c.args << "\n" << r.err;
    for (const auto& w : c.says) EXPECT_THAT(r.err, HasSubstr(w)) << c.args;
    EXPECT_EQ(sbtest::slurp(s.path("out.glsl")), "before\n") << c.args;
  }
  // --from: a chunk three.js does not have, named at its line with the closest one; and a chunk
  // with no three.js package to read it from.
  s.write("lit.frag", "// lit.frag\n#include <comon>\n#include \"shadebook/lighting/lambert.glsl\"\nvoid main() {}\n");
  auto none = run("--engine three --from lit.frag -o out.glsl");
  EXPECT_EQ(none.rc, 1) << none.err;
  EXPECT_THAT(none.err, HasSubstr("lit.frag:2: error: #include <comon> is resolved by three.js from its ShaderChunk, and no three.js "
                                  "package was found to read it from: give --three PATH"));
  auto missing = run("--engine three --three '" + three + "' --from lit.frag -o out.glsl");
  EXPECT_EQ(missing.rc, 1) << missing.err;
  EXPECT_THAT(missing.err, HasSubstr("lit.frag:2: error: three.js r187 has no ShaderChunk 'comon'"));
  EXPECT_THAT(missing.err, HasSubstr("closest: common"));
  EXPECT_EQ(sbtest::slurp(s.path("out.glsl")), "before\n");
  // The same shader with the chunk spelled right exports, found through node_modules/ above it.
  fs::create_directories(s.dir / "node_modules");
  fs::create_symlink(three, s.dir / "node_modules/three");
  s.write("lit.frag", "// lit.frag\n#include <common>\n#include \"shadebook/lighting/lambert.glsl\"\nvarying vec3 vN;\n"
                      "void main() { gl_FragColor = vec4(saturate(sb_lambert(vN, vec3(0.0, 0.0, 1.0)))); }\n");
  auto ok = run("--engine three --from lit.frag -o out.glsl");
  EXPECT_EQ(ok.rc, 0) << ok.err;
  EXPECT_THAT(sbtest::slurp(s.path("out.glsl")), HasSubstr("float sb_lambert(vec3 N, vec3 L) {"));
  // A RawShaderMaterial's fragment shader without its own precision: three.js writes none, so it
  // does not compile there, nor here.
  s.write("raw.frag", "// raw.frag\n#include \"shadebook/lighting/lambert.glsl\"\nvarying vec3 vN;\n"
                      "void main() { gl_FragColor = vec4(sb_lambert(vN, vec3(0.0, 0.0, 1.0))); }\n");
  auto raw = run("--engine three --material RawShaderMaterial --from raw.frag -o out.glsl");
  EXPECT_EQ(raw.rc, 1) << raw.err;
  EXPECT_THAT(raw.err, HasSubstr("precision"));
  s.write("raw.frag", "// raw.frag\nprecision highp float;\n#include \"shadebook/lighting/lambert.glsl\"\nvarying vec3 vN;\n"
                      "void main() { gl_FragColor = vec4(sb_lambert(vN, vec3(0.0, 0.0, 1.0))); }\n");
  auto raw_ok = run("--engine three --material RawShaderMaterial --from raw.frag -o out.glsl");
  EXPECT_EQ(raw_ok.rc, 0) << raw_ok.err;
}

// The banner is the user's file: paths relative to where the output is, no doubled text, a known
// driver deviation said as one with its reason, HLSL's types in an HLSL banner, short by default
// with the whole proof a command away (--explain), and no argument able to end its comment.
TEST_F(ExportCli, TheBannerAUserKeeps) {
  s.write("shaders/lit.frag", "#version 330 core\n#include \"shadebook/lighting/lambert.glsl\"\nout vec4 c;\n"
                              "void main() { c = vec4(sb_lambert(vec3(0.0, 0.0, 1.0), vec3(0.0, 0.0, 1.0))); }\n");
  auto r = run("--from '" + s.path("shaders/lit.frag") + "' -o '" + s.path("out/part.glsl") + "'");
  ASSERT_EQ(r.rc, 0) << r.err;
  const std::string part = sbtest::slurp(s.path("out/part.glsl"));
  EXPECT_THAT(part, HasSubstr("//   command:   shadebook export --from ../shaders/lit.frag -o part.glsl\n"));
  EXPECT_THAT(part, Not(HasSubstr(s.dir.string())));
  // The full proof: every configuration once, Mesa's version without the Vulkan string's tail.
  auto full = run("--banner full 'sb_smoothstep(float,float,float)'");
  ASSERT_EQ(full.rc, 0) << full.err;
  const std::string f = unwrapped(full.out);
  EXPECT_THAT(f, Not(HasSubstr("))")));
  EXPECT_THAT(f, HasSubstr("Mesa 22.3.6"));
  EXPECT_THAT(f, HasSubstr("a known driver deviation on egl/llvmpipe es100 frag ("));
  EXPECT_THAT(f, HasSubstr("times its budget: llvmpipe es100 fp16 return), not a fault of this code"));
  // Short (the default): one line a function, the ratio, and the command for the rest.
  auto brief = run("'sb_smoothstep(float,float,float)' -o smooth.glsl");
  ASSERT_EQ(brief.rc, 0) << brief.err;
  const std::string b = unwrapped(sbtest::slurp(s.path("smooth.glsl")));
  EXPECT_THAT(b, HasSubstr("sb_smoothstep(float,float,float): worst "));
  EXPECT_THAT(b, HasSubstr("1 known driver deviation (not this code's)"));
  EXPECT_THAT(b, HasSubstr("every cell, driver and seed: shadebook export --explain smooth.glsl"));
  const std::string raw_b = sbtest::slurp(s.path("smooth.glsl")), raw_f = full.out;
  EXPECT_LT(std::count(raw_b.begin(), raw_b.begin() + static_cast<std::ptrdiff_t>(raw_b.find("\n\n")), '\n'),
            std::count(raw_f.begin(), raw_f.begin() + static_cast<std::ptrdiff_t>(raw_f.find("\n\n")), '\n'));
  // --explain prints the whole proof of the file, cell by cell, from its banner; it writes nothing.
  auto e = run("--explain smooth.glsl");
  ASSERT_EQ(e.rc, 0) << e.err;
  EXPECT_THAT(e.out, HasSubstr("egl/softpipe gl330 frag: passed, "));
  EXPECT_THAT(e.out, HasSubstr("egl/llvmpipe es100 frag: a known driver deviation"));
  EXPECT_EQ(e.out.find("float sb_smoothstep("), std::string::npos);
  // A banner whose command would write or run more than an export is refused, not run.
  s.write("evil.glsl", "// Exported by shadebook\n//   command:   shadebook export --write-index /tmp/x sb_lambert\n");
  auto evil = run("--explain evil.glsl");
  EXPECT_EQ(evil.rc, 1);
  EXPECT_THAT(evil.err, HasSubstr("holds --write-index, which --explain does not run"));
  s.write("loop.glsl", "// Exported by shadebook\n//   command:   shadebook export --explain loop.glsl\n");
  auto loop = run("--explain loop.glsl");
  EXPECT_EQ(loop.rc, 1);
  EXPECT_THAT(loop.err, HasSubstr("holds --explain"));
  s.write("plain.glsl", "float f() { return 1.0; }\n");
  auto bad = run("--explain plain.glsl");
  EXPECT_EQ(bad.rc, 1);
  EXPECT_THAT(bad.err, HasSubstr("plain.glsl: no shadebook export banner with its command"));
  // HLSL's banner in HLSL's types.
  auto h = run("--lang hlsl sb_halfway");
  ASSERT_EQ(h.rc, 0) << h.err;
  EXPECT_THAT(unwrapped(h.out), HasSubstr("functions: sb_safeNormalize(float3,float3), sb_halfway(float3,float3)"));
  // An argument with a line break is quoted so that it cannot end the comment; the text compiles.
  // (A missing -I folder is a warning, so the export goes on with the line break in its command.)
  auto nl = run("--from shaders/lit.frag -I \"$(printf 'no\\nsuch')\" -o nl.glsl");
  ASSERT_EQ(nl.rc, 0) << nl.err;
  const std::string t = std::string(pp::target_version_line(pp::Target::gl330)) + "\n" + sbtest::slurp(s.path("nl.glsl"));
  EXPECT_THAT(t, HasSubstr("-I $'no\\nsuch'"));
  EXPECT_EQ(t.find("\nsuch"), std::string::npos);
  sv::Check c = sv::check_text(t, pp::Target::gl330, "nl.glsl");
  EXPECT_TRUE(c.passed) << (c.diagnostics.empty() ? "" : pp::format(c.diagnostics[0]));
}

// Names a user gives that would make an export that does not compile: each refused (exit 2), and
// names that are fine are not.
TEST_F(ExportCli, NamesThatWouldNotCompileAreRefused) {
  struct Case {
    std::string args, says;
  };
  const std::vector<Case> cases = {
      {"--guard float sb_lambert", "--guard 'float' is a keyword or reserved word of"},
      {"--guard defined sb_lambert", "--guard 'defined' is the preprocessor's operator"},
      {"--guard N sb_lambert", "--guard 'N' is a name the exported code uses (shadebook/lighting/lambert.glsl:"},
      {"--guard SB_TINY sb_halfway", "--guard 'SB_TINY' is a name the exported code uses"},
      {"--guard sb_lambert sb_lambert", "--guard 'sb_lambert' is a name the exported code uses"},
      {"--guard SHADEBOOK_sb_lambert_vec3_vec3 sb_lambert", "are the guards of each exported function"},
      {"--emit cpp --symbol int sb_lambert", "--symbol 'int' is not a C++ name"},
      {"--emit cpp --symbol ns::class::x sb_lambert", "--symbol 'ns::class::x' is not a C++ name"},
      {"-D \"$(printf 'SB_X=1\\nfloat oops;')\" sb_lambert", "-D SB_X: the value holds a line break"},
      {"--prefix " + std::string(1100, 'p') + " sb_lambert", "glslang takes at most 1024"},
  };
  for (const auto& c : cases) {
    auto r = run(c.args);
    EXPECT_EQ(r.rc, 2) << c.args << "\n" << r.err;
    EXPECT_THAT(r.err, HasSubstr(c.says)) << c.args;
    EXPECT_TRUE(r.out.empty()) << c.args;
  }
  // "gl" is not "gl_": glblinnPhong is a name GLSL allows.
  auto gl = run("--target gl330 --prefix gl sb_lambert");
  ASSERT_EQ(gl.rc, 0) << gl.err;
  EXPECT_THAT(gl.out, HasSubstr("float gllambert("));
  EXPECT_TRUE(sv::check_text(gl.out, pp::Target::gl330, "gl.glsl").passed);
  // HLSL is checked against HLSL's names, not GLSL's built-ins: lambert is no HLSL intrinsic,
  // smoothstep is.
  auto hl = run("--lang hlsl --prefix '' sb_lambert");
  EXPECT_EQ(hl.rc, 0) << hl.err;
  auto hs = run("--lang hlsl --prefix '' sb_smoothstep");
  EXPECT_NE(hs.rc, 0);
  EXPECT_THAT(hs.err, HasSubstr("HLSL"));
  EXPECT_THAT(hs.err, Not(HasSubstr("GLSL 1.10")));
}

// --- --from: a real shader, its export, and the same SPIR-V -------------------------------------

// Flattens `path` (its includes from `dirs`) for SPIR-V and compiles it with glslang, optimiser off.
std::vector<std::uint32_t> spirv_of(const std::string& path, const std::vector<std::string>& dirs, std::string* flat) {
  pp::FileSystemHost host;
  pp::Options po;
  po.include_dirs = dirs;
  po.lines = pp::LineMode::none;
  pp::Preprocessor pre(host, po);
  pp::Result r = pre.run(path);
  EXPECT_TRUE(r.ok) << path;
  *flat = r.text;
  shadebook::compile::Spirv s = shadebook::compile::spirv_for_opengl(r.text, r.map, sv::Stage::frag, path);
  for (const auto& d : s.diagnostics) ADD_FAILURE() << pp::format(d);
  return s.words;
}

TEST_F(ExportCli, FromAShaderTheExportGivesTheSameSpirvAndIsMuchSmaller) {
  const std::string shader = kData + "/shaders/lit.frag";
  auto r = run("--from '" + shader + "' -o export.glsl");
  ASSERT_EQ(r.rc, 0) << r.err;
  // The user's shader with its #includes replaced by the export.
  std::string user = sbtest::slurp(shader);
  std::string replaced;
  bool first = true;
  std::istringstream lines(user);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("#include", 0) == 0) {
      if (first) replaced += "#include \"export.glsl\"\n";
      first = false;
      continue;
    }
    replaced += line + "\n";
  }
  const std::string copy = s.write("lit_exported.frag", replaced);
  std::string full_text, export_text;
  const auto full = spirv_of(shader, {kGlsl}, &full_text);
  const auto mine = spirv_of(copy, {s.dir.string()}, &export_text);
  ASSERT_FALSE(full.empty());
  EXPECT_EQ(full, mine) << "the user's shader with the export must compile to the same SPIR-V as with the includes";
  const std::size_t exported = sbtest::slurp(s.path("export.glsl")).size();
  std::cout << "lit.frag flattened with its includes: " << full_text.size() << " bytes; the export: " << exported
            << " bytes (" << (100 * exported / full_text.size()) << "%); SPIR-V " << full.size() * 4 << " bytes, identical\n";
  EXPECT_LT(exported * 3, full_text.size()) << "the export should be much smaller than the families it replaces";
}

// --- shadebook bench export ---------------------------------------------------------------------

// Every figure of `shadebook bench export` is measured (a reduced run: two functions, --from once),
// side by side with include and glslang's floor, with the load printed; never a timed assertion.
TEST_F(ExportCli, BenchReportsEveryFigureSideBySide) {
  auto r = sbtest::shadebook("bench export --sample 2 --repeat 1 --format json", s.dir.string());
  ASSERT_EQ(r.rc, 0) << r.err << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out, nullptr, false);
  ASSERT_FALSE(j.is_discarded()) << r.out;
  EXPECT_EQ(j["benchmark"], "export");
  EXPECT_EQ(j["functions"], 2);
  EXPECT_TRUE(j["load_average_1min"].contains("start") && j["load_average_1min"].contains("end"));
  for (const auto& [group, sides] : std::vector<std::pair<std::string, std::vector<std::string>>>{
           {"per_function", {"export", "include", "export_cold"}},
           {"from_whole_library", {"export", "include", "export_cold", "glslang_floor"}}}) {
    for (const auto& side : sides) {
      const auto& x = j[group][side];
      EXPECT_GT(x["median_wall_ms"].get<double>(), 0) << group << " " << side;
      EXPECT_GT(x["median_cpu_ms"].get<double>(), 0) << group << " " << side;
      EXPECT_GT(x["first_run_wall_ms"].get<double>(), 0) << group << " " << side;
      EXPECT_EQ(x["failures"], 0) << group << " " << side;
    }
    EXPECT_GT(j[group]["ratio_wall"].get<double>(), 0) << group;
  }
  EXPECT_TRUE(j["targets"]["function_under_2x_include"].is_boolean());
  EXPECT_TRUE(j["targets"]["from_under_3x_include"].is_boolean());
  // HLSL (issue 13): each function's HLSL export beside its GLSL export, with the index and without,
  // and the whole library in both languages.
  for (const auto& [group, sides] : std::vector<std::pair<std::string, std::vector<std::string>>>{
           {"per_function", {"hlsl", "glsl", "hlsl_cold", "glsl_cold"}}, {"whole_library", {"hlsl", "glsl"}}}) {
    for (const auto& side : sides) {
      const auto& x = j["hlsl"][group][side];
      EXPECT_GT(x["median_wall_ms"].get<double>(), 0) << "hlsl " << group << " " << side;
      EXPECT_GT(x["median_cpu_ms"].get<double>(), 0) << "hlsl " << group << " " << side;
      EXPECT_EQ(x["failures"], 0) << "hlsl " << group << " " << side;
    }
    EXPECT_GT(j["hlsl"][group]["ratio_wall"].get<double>(), 0) << "hlsl " << group;
  }
  EXPECT_GT(j["hlsl"]["per_function"]["ratio_cold_wall"].get<double>(), 0);
  EXPECT_TRUE(j["targets"]["hlsl_function_under_3x_glsl"].is_boolean());
  // WGSL: each function's WGSL export beside its GLSL export, in the same run.
  for (const auto& side : {"wgsl", "glsl"}) {
    const auto& x = j["wgsl"]["per_function"][side];
    EXPECT_GT(x["median_wall_ms"].get<double>(), 0) << "wgsl " << side;
    EXPECT_EQ(x["failures"], 0) << "wgsl " << side;
  }
  EXPECT_GT(j["wgsl"]["per_function"]["ratio_wall"].get<double>(), 0);
  EXPECT_TRUE(j["targets"]["wgsl_function_under_1_5x_glsl"].is_boolean());
  auto text = sbtest::shadebook("bench export --sample 1 --repeat 1", s.dir.string());
  ASSERT_EQ(text.rc, 0) << text.err;
  EXPECT_THAT(text.out, HasSubstr("load average"));
  EXPECT_THAT(text.out, HasSubstr("floor: glslang on a shader that is only main()"));
  EXPECT_THAT(text.out, HasSubstr("first run"));
  EXPECT_THAT(text.out, HasSubstr("shadebook export --lang hlsl SIGNATURE"));
  EXPECT_THAT(text.out, HasSubstr("shadebook export --lang wgsl SIGNATURE"));
}

}  // namespace
