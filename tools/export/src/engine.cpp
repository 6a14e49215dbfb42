// Engines that compile an export themselves: three.js (shadebook/export/engine.hpp).
#include "shadebook/export/engine.hpp"

#include "internal.hpp"

#include <algorithm>
#include <filesystem>
#include <set>

#include <nlohmann/json.hpp>

#include "shadebook/io/atomic_file.hpp"
#include "shadebook/syntax/syntax.hpp"

namespace shadebook::exporter {
namespace fs = std::filesystem;

namespace {

// The release whose prefixes tools/export/engines/three/ holds (captured from it by the tests).
constexpr const char* kThreeRelease = "r187";
const char* const kThreeMaterials[] = {"ShaderMaterial", "ShaderMaterial.GLSL3", "RawShaderMaterial", "RawShaderMaterial.GLSL3"};
constexpr const char* kChunkFolder = "src/renderers/shaders/ShaderChunk";

std::string read_text(const std::string& path, std::string* error) {
  std::string data;
  if (std::string e = io::read_file(path, data, io::limits::source); !e.empty()) {
    if (error) *error = path + ": " + e;
    return "";
  }
  return data;
}

// The names a GLSL text declares at its top level: macros, functions, structs, blocks, and
// globals. A chunk that is a run of statements for main() (three's lights_fragment_begin, ...)
// reads as "globals" to a top-level reader; its locals are not three's names, so a variable counts
// only where the text is top-level declarations (`all_globals`: a prefix, a *_pars_* chunk,
// common) or it is an interface variable (uniform, attribute, varying, in, out).
void declared_names(std::string_view text, const std::string& where, bool all_globals, std::map<std::string, std::string>& out) {
  const syntax::Unit u = syntax::parse(text);
  for (const auto& d : u.decls) {
    bool take = false;
    switch (d.kind) {
      case syntax::DeclKind::macro:
        take = d.keyword == "define";
        break;
      case syntax::DeclKind::function:
      case syntax::DeclKind::prototype:
      case syntax::DeclKind::structure:
      case syntax::DeclKind::block:
        take = true;
        break;
      case syntax::DeclKind::variable: {
        take = all_globals;
        if (!take && d.first_token < u.tokens.size()) {
          const std::string_view first = u.tokens[d.first_token].text(text);
          take = first == "uniform" || first == "attribute" || first == "varying" || first == "in" || first == "out" || first == "layout";
        }
        break;
      }
      default:
        break;
    }
    if (!take) continue;
    if (!d.name.empty()) out.emplace(d.name, where);
    for (const auto& n : d.names)
      if (!n.empty()) out.emplace(n, where);
  }
}

// "0.187.0" -> "r187".
std::string revision_of(const std::string& version) {
  const std::size_t a = version.find('.'), b = version.find('.', a + 1);
  if (a == std::string::npos || b == std::string::npos) return version;
  return "r" + version.substr(a + 1, b - a - 1);
}

class Three : public Engine {
 public:
  std::string_view name() const override { return "three"; }
  std::string label() const override { return "three.js"; }
  std::string description() const override {
    const bool raw = material_.rfind("Raw", 0) == 0;
    return "three.js " + release_ + " " + material_ + " (" +
           (target_ == pp::Target::es300 ? "GLSL ES 3.00" : "GLSL ES 1.00") +
           (raw ? "; three.js writes its #defines before this text, no precision" : "; three.js writes #version, precision and its prefix") +
           ")";
  }
  std::string material() const override { return material_; }
  pp::Target target() const override { return target_; }
  std::string block_start() const override {
    // three.js writes no precision for a RawShaderMaterial, and a fragment shader of GLSL ES needs
    // one for float before its first use; a repeated precision statement is legal.
    return material_.rfind("Raw", 0) == 0 ? "precision highp float;\nprecision highp int;\n" : "";
  }
  const std::string& prefix(std::string_view stage) const override { return stage == "vert" ? vert_ : frag_; }
  std::string prefix_name(std::string_view stage) const override {
    return "three.js " + release_ + " " + material_ + " " + (stage == "vert" ? "vertex" : "fragment") + " prefix";
  }
  const std::map<std::string, std::string>& names() const override { return names_; }
  // Read once each: the preprocessor asks for a chunk when it resolves it and when it reads it.
  std::optional<std::string> chunk(std::string_view name) const override {
    if (package_.empty() || !syntax::is_identifier(name)) return std::nullopt;
    auto it = chunks_.find(name);
    if (it == chunks_.end()) {
      std::string err;
      const std::string js = read_text(package_ + "/" + kChunkFolder + "/" + std::string(name) + ".glsl.js", &err);
      it = chunks_.emplace(std::string(name), err.empty() ? three::chunk_from_module(js) : std::nullopt).first;
    }
    return it->second;
  }
  std::string chunk_error(std::string_view name) const override {
    if (package_.empty())
      return "#include <" + std::string(name) +
             "> is resolved by three.js from its ShaderChunk, and no three.js package was found to read it from: give "
             "--three PATH (the folder holding three's package.json, e.g. node_modules/three)";
    std::string closest;
    std::size_t best = 4;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(package_ + "/" + kChunkFolder, ec)) {
      std::string n = e.path().filename().string();
      if (n.size() < 8 || n.compare(n.size() - 8, 8, ".glsl.js") != 0) continue;
      n.resize(n.size() - 8);
      const std::size_t dist = edit_distance(n, name);
      if (dist < best) best = dist, closest = n;
    }
    return "three.js " + revision_ + " has no ShaderChunk '" + std::string(name) + "' (" + package_ + "/" + kChunkFolder + ")" +
           (closest.empty() ? std::string() : "; closest: " + closest);
  }
  std::string chunk_display(std::string_view name) const override {
    return package_ + "/" + kChunkFolder + "/" + std::string(name) + ".glsl.js";
  }
  std::string package() const override { return package_; }

  std::string material_, release_ = kThreeRelease, revision_ = kThreeRelease, package_;
  pp::Target target_ = pp::Target::es300;
  std::string vert_, frag_;
  std::map<std::string, std::string> names_;
  mutable std::map<std::string, std::optional<std::string>, std::less<>> chunks_;  // chunk(): not thread-safe, as Library

};

// The package's version when `dir` is a three.js package, else "" with the reason.
std::string three_package_version(const std::string& dir, std::string* error) {
  std::string err;
  const std::string text = read_text(dir + "/package.json", &err);
  if (!err.empty()) {
    *error = "'" + dir + "' is not a three.js package: " + err + " (give the folder that holds three's package.json, e.g. node_modules/three)";
    return "";
  }
  nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (!j.is_object() || !j.contains("name") || j["name"] != "three") {
    *error = "'" + dir + "' is not a three.js package: its package.json does not name \"three\"";
    return "";
  }
  std::error_code ec;
  if (!fs::is_directory(dir + "/" + kChunkFolder, ec)) {
    *error = "'" + dir + "' is not a three.js package with its sources: no " + kChunkFolder + "/";
    return "";
  }
  return j.contains("version") && j["version"].is_string() ? j["version"].get<std::string>() : "unknown";
}

}  // namespace

std::vector<std::string> engines() { return {"three"}; }

std::vector<std::string> engine_materials(std::string_view engine) {
  if (engine != "three") return {};
  return {std::begin(kThreeMaterials), std::end(kThreeMaterials)};
}

std::string engine_data_dir(const std::string& glsl_root) {
  for (const char* rel : {"/../tools/export/engines", "/../engines"}) {
    std::error_code ec;
    if (fs::is_directory(glsl_root + rel + std::string("/three"), ec)) return fs::weakly_canonical(glsl_root + rel, ec).string();
  }
  return "";
}

std::string find_three_package(const std::string& start) {
  std::error_code ec;
  fs::path p = fs::absolute(start, ec);
  if (!fs::is_directory(p, ec)) p = p.parent_path();
  for (; !p.empty(); p = p.parent_path()) {
    if (fs::is_regular_file(p / "node_modules/three/package.json", ec)) return (p / "node_modules/three").string();
    if (p == p.root_path()) break;
  }
  return "";
}

std::unique_ptr<Engine> open_engine(const EngineOptions& o, std::string* error) {
  auto list = [](const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
    return s;
  };
  if (o.name != "three") {
    *error = "unknown engine '" + o.name + "' (supported: " + list(engines()) + ")";
    return nullptr;
  }
  auto e = std::make_unique<Three>();
  e->material_ = o.material.empty() ? "ShaderMaterial" : o.material;
  const auto mats = engine_materials("three");
  if (std::find(mats.begin(), mats.end(), e->material_) == mats.end()) {
    *error = "unknown three.js material '" + e->material_ + "' (supported: " + list(mats) + ")";
    return nullptr;
  }
  e->target_ = e->material_ == "RawShaderMaterial" ? pp::Target::es100 : pp::Target::es300;
  if (o.data_dir.empty()) {
    *error = "shadebook's data for three.js (engines/three/) is not beside the library";
    return nullptr;
  }
  const std::string dir = o.data_dir + "/three/";
  std::string err;
  e->vert_ = read_text(dir + e->material_ + ".vert", &err);
  if (err.empty()) e->frag_ = read_text(dir + e->material_ + ".frag", &err);
  if (!err.empty()) {
    *error = "shadebook's data for three.js is incomplete: " + err;
    return nullptr;
  }
  if (!o.package.empty()) {
    const std::string version = three_package_version(o.package, error);
    if (version.empty()) return nullptr;
    e->package_ = fs::weakly_canonical(o.package).string();
    e->revision_ = revision_of(version);
    e->names_ = three::names_of(e->package_, o.data_dir, &err);
    if (!err.empty()) {
      *error = err;
      return nullptr;
    }
  } else {
    // The shipped list, made from the pinned release by three::names_of (a test keeps it so).
    const std::string text = read_text(dir + "names.txt", &err);
    if (!err.empty()) {
      *error = "shadebook's data for three.js is incomplete: " + err;
      return nullptr;
    }
    std::size_t i = 0;
    while (i < text.size()) {
      std::size_t nl = text.find('\n', i);
      if (nl == std::string::npos) nl = text.size();
      const std::string line = text.substr(i, nl - i);
      i = nl + 1;
      if (line.empty() || line[0] == '#') continue;
      const std::size_t tab = line.find('\t');
      if (tab != std::string::npos) e->names_.emplace(line.substr(0, tab), line.substr(tab + 1));
    }
  }
  return e;
}

namespace three {

std::optional<std::string> chunk_from_module(std::string_view js) {
  const std::string_view open = "/* glsl */`";
  const std::size_t a = js.find(open);
  if (a == std::string_view::npos) return std::nullopt;
  const std::size_t b = js.find('`', a + open.size());
  if (b == std::string_view::npos) return std::nullopt;
  std::string_view body = js.substr(a + open.size(), b - a - open.size());
  // A template literal with substitutions or escapes is not plain GLSL; r187's chunks have none.
  if (body.find("${") != std::string_view::npos || body.find('\\') != std::string_view::npos) return std::nullopt;
  return std::string(body);
}

std::map<std::string, std::string> names_of(const std::string& package, const std::string& data_dir, std::string* error) {
  std::map<std::string, std::string> out;
  // The prefixes first: a name they define is there in every shader of its material.
  for (const char* m : kThreeMaterials)
    for (const char* st : {"vert", "frag"}) {
      std::string err;
      const std::string text = read_text(data_dir + "/three/" + m + "." + st, &err);
      if (!err.empty()) {
        *error = "shadebook's data for three.js is incomplete: " + err;
        return {};
      }
      declared_names(text, std::string(m) + " " + (std::string(st) == "vert" ? "vertex" : "fragment") + " prefix", true, out);
    }
  std::vector<std::string> files;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(package + "/" + kChunkFolder, ec)) {
    const std::string n = e.path().filename().string();
    if (n.size() > 8 && n.compare(n.size() - 8, 8, ".glsl.js") == 0) files.push_back(n);
  }
  if (ec || files.empty()) {
    *error = "cannot read three.js's ShaderChunk in '" + package + "/" + kChunkFolder + "'";
    return {};
  }
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    std::string err;
    const std::string js = read_text(package + "/" + kChunkFolder + "/" + f, &err);
    if (!err.empty()) continue;
    const std::string chunk = f.substr(0, f.size() - 8);
    if (auto glsl = chunk_from_module(js))
      declared_names(*glsl, "ShaderChunk " + chunk, chunk == "common" || chunk.find("_pars_") != std::string::npos, out);
  }
  return out;
}

std::string names_file_text(const std::map<std::string, std::string>& names) {
  std::string s =
      "# The names three.js " + std::string(kThreeRelease) +
      " defines itself: its prefixes (beside this file) and its ShaderChunk. shadebook export --engine three\n"
      "# refuses an export that would define one of them. Made from the pinned package by\n"
      "# shadebook::exporter::three::names_of; tests/docs/threejs_test.cpp keeps it equal. NAME<TAB>where\n";
  for (const auto& [n, w] : names) s += n + "\t" + w + "\n";
  return s;
}

}  // namespace three

}  // namespace shadebook::exporter
