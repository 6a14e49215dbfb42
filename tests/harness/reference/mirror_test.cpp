// Every GLSL file of glsl/ has its CPU mirror in harness/reference/ (same relative path, .hpp),
// every sb_ function and struct has a reference of the same name without sb_, and every public
// function has the header lines the GPU harness reads (use, domain covering every parameter,
// ops), an include guard named after its path, and no reserved name.
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "shadebook/ref.hpp"  // all references compile together (no clashing overloads)

namespace fs = std::filesystem;

namespace {

const fs::path kSource = SHADEBOOK_SOURCE_DIR;

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string stripComments(const std::string& text) {
  return std::regex_replace(std::regex_replace(text, std::regex(R"(/\*[\s\S]*?\*/)"), " "),
                            std::regex(R"(//[^\n]*)"), "");
}

// Text at brace depth 0 only: function bodies and struct bodies become "{}".
std::string topLevel(const std::string& code) {
  std::string out;
  int depth = 0;
  for (char c : code) {
    if (c == '{') {
      if (depth++ == 0) out += c;
    } else if (c == '}') {
      if (--depth == 0) out += c;
    } else if (depth == 0) {
      out += c;
    }
  }
  return out;
}

struct Function {
  std::string name;
  std::vector<std::pair<std::string, std::string>> params;  // type, name
};

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, sep)) {
    out.push_back(item);
  }
  return out;
}

// Every match of pattern in s, each as its groups (0: the whole match).
std::vector<std::vector<std::string>> findAll(const std::string& s, const std::string& pattern) {
  std::regex re(pattern);
  std::vector<std::vector<std::string>> out;
  for (std::sregex_iterator it(s.begin(), s.end(), re), end; it != end; ++it) {
    std::vector<std::string> groups;
    for (const auto& g : *it) groups.push_back(g.str());
    out.push_back(groups);
  }
  return out;
}

std::string trim(const std::string& s) {
  auto b = s.find_first_not_of(" \t\n");
  auto e = s.find_last_not_of(" \t\n");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

// The checks for one file; rel is its path under glsl/ ("shadebook/lighting/lambert.glsl"),
// mirrorText the text of its mirror ("" when there is none). Returns the findings.
std::vector<std::string> checkFile(const std::string& rel, const std::string& text, const std::string& mirrorText,
                                   bool mirrorExists) {
  std::vector<std::string> bad;
  std::string mirrorRel = "harness/reference/" + rel.substr(0, rel.size() - 5) + ".hpp";
  if (!mirrorExists) {
    bad.push_back(rel + ": no mirror " + mirrorRel);
  }
  std::smatch m;
  std::string header = std::regex_search(text, m, std::regex(R"(^/\*[\s\S]*?\*/)")) ? m.str() : "";
  if (header.empty()) {
    bad.push_back(rel + ": no header block");
  }
  for (const char* key : {"requires:", "targets:", "ref:", "mirror:"}) {
    if (header.find(std::string(" * ") + key) == std::string::npos) {
      bad.push_back(rel + ": header has no " + key + " line");
    }
  }
  if (header.find(" * mirror:   " + mirrorRel) == std::string::npos) {
    bad.push_back(rel + ": header's mirror line is not " + mirrorRel);
  }
  // include guard SB_<PATH>_GLSL
  std::string stem = rel.substr(0, rel.size() - 5);  // without .glsl
  std::string guard = stem == "shadebook" ? stem : stem.substr(std::string("shadebook/").size());
  for (char& c : guard) {
    c = c == '/' ? '_' : static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  }
  guard = "SB_" + guard + "_GLSL";
  if (text.find("#ifndef " + guard + "\n#define " + guard + "\n") == std::string::npos) {
    bad.push_back(rel + ": no include guard " + guard);
  }
  std::string code = stripComments(text);
  std::string codeNoDirectives = std::regex_replace(code, std::regex(R"(#[^\n]*)"), "");
  // reserved names
  static const std::set<std::string> reserved = {
      "sample", "smooth", "flat", "centroid", "noperspective", "input", "output", "filter", "common", "active",
      "partition", "resource", "patch", "buffer", "shared", "subroutine", "precise", "invariant", "coherent",
      "volatile", "restrict", "readonly", "writeonly", "layout", "attribute", "varying", "uniform", "half", "fixed",
      "long", "short", "double", "unsigned", "superp", "namespace", "using", "class", "union", "enum", "typedef",
      "template", "this", "packed", "goto", "inline", "noinline", "public", "static", "extern", "external",
      "interface", "cast", "sizeof", "asm", "texture", "lowp", "mediump", "highp", "precision", "uint", "switch",
      "case", "default", "discard", "hvec2", "hvec3", "hvec4", "fvec2", "fvec3", "fvec4", "dvec2", "dvec3", "dvec4"};
  for (const auto& g : findAll(codeNoDirectives, R"(\b[A-Za-z_]\w*\b)")) {
    const std::string& id = g[0];
    if (reserved.count(id) || id.rfind("gl_", 0) == 0 || id.rfind("GL_", 0) == 0 || id.find("__") != std::string::npos) {
      bad.push_back(rel + ": reserved name " + id);
    }
  }
  // structs and their fields
  std::map<std::string, std::vector<std::string>> structs;
  for (const auto& g : findAll(code, R"(struct\s+(sb_\w+)\s*\{([^}]*)\})")) {
    const std::string& name = g[1];
    for (const std::string& decl : split(g[2], ';')) {
      auto words = split(trim(decl), ' ');
      if (words.size() >= 2) structs[name].push_back(words.back());
    }
    if (!std::regex_search(mirrorText, std::regex("struct\\s+" + name.substr(3) + "\\b"))) {
      bad.push_back(rel + ": struct " + name + " has no reference struct " + name.substr(3));
    }
  }
  // functions at top level
  std::string top = topLevel(codeNoDirectives);
  std::vector<Function> functions;
  for (const auto& g : findAll(top, R"((\w+)\s+(sb_\w+)\s*\(([^)]*)\)\s*\{)")) {
    Function f;
    f.name = g[2];
    for (const std::string& p : split(g[3], ',')) {
      auto words = split(trim(p), ' ');
      if (words.size() >= 2) f.params.emplace_back(words[words.size() - 2], words.back());
    }
    functions.push_back(f);
  }
  for (const Function& f : functions) {
    std::string refName = f.name.substr(3);
    if (!std::regex_search(mirrorText, std::regex("\\b" + refName + "\\s*\\("))) {
      bad.push_back(rel + ": " + f.name + " has no reference " + refName + " in " + mirrorRel);
    }
    if (refName.find('_') != std::string::npos) {
      continue;  // private helper sb_<family>_<helper>: mirrored, but not in the header
    }
    if (header.find(" " + f.name + "(") == std::string::npos) {
      bad.push_back(rel + ": " + f.name + " has no use: line");
    }
    if (!std::regex_search(header, std::regex(R"(\* ops:\s+)" + f.name + ":"))) {
      bad.push_back(rel + ": " + f.name + " has no ops: line");
    }
    if (!std::regex_search(header, std::regex(R"(\* summary:\s+)" + f.name + R"(:\s*\S)"))) {
      bad.push_back(rel + ": " + f.name + " has no summary: line");  // the index of shadebook docs
    }
    std::set<std::string> covered;
    for (const auto& g : findAll(header, R"(\* domain:\s+)" + f.name + R"(:([^\n]*))")) {
      for (const std::string& entry : split(g[1], ';')) {
        auto words = split(trim(entry), ' ');
        if (!words.empty()) covered.insert(words[0]);
      }
    }
    for (const auto& [type, name] : f.params) {
      if (structs.count(type)) {
        for (const std::string& field : structs[type]) {
          if (!covered.count(name + "." + field)) {
            bad.push_back(rel + ": " + f.name + ": no domain for " + name + "." + field);
          }
        }
      } else if (!covered.count(name)) {
        bad.push_back(rel + ": " + f.name + ": no domain for " + name);
      }
    }
  }
  return bad;
}

std::vector<fs::path> glslFiles() {
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(kSource / "glsl")) {
    if (e.is_regular_file() && e.path().extension() == ".glsl") {
      files.push_back(e.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

const char* kGoodFile = R"(/* shadebook/lighting/x.glsl: an example.
 * use:      float sb_x(float a, sb_S s)
 * requires: GLSL 1.10 / ES 1.00 and later
 * targets:  gl110
 * ref:      none
 * mirror:   harness/reference/shadebook/lighting/x.hpp
 * summary:  sb_x: an example function
 * domain:   sb_x: a [0, 1]; s.f [0, 1]
 * ops:      sb_x: add 1
 */
#ifndef SB_LIGHTING_X_GLSL
#define SB_LIGHTING_X_GLSL
struct sb_S { float f; };
float sb_x_helper(float a) { return a; }
float sb_x(float a, sb_S s) { if (a > 0.0) { return a; } return sb_x_helper(a) + s.f; }
#endif
)";
const char* kGoodMirror = "template <typename T> struct S {}; T x_helper(T a); T x(T a, S<T> s);";

}  // namespace

TEST(Mirror, TheCheckAcceptsACompleteFile) {
  auto bad = checkFile("shadebook/lighting/x.glsl", kGoodFile, kGoodMirror, true);
  EXPECT_TRUE(bad.empty()) << ::testing::PrintToString(bad);
}

TEST(Mirror, TheCheckRejectsWhatIsMissing) {
  std::string f = kGoodFile;
  EXPECT_FALSE(checkFile("shadebook/lighting/x.glsl", f, "", false).empty());             // no mirror
  EXPECT_FALSE(checkFile("shadebook/lighting/x.glsl", f, "struct S; x(", true).empty());  // helper not mirrored
  auto without = [&](const std::string& a, const std::string& b = "") {
    std::string t = f;
    t.replace(t.find(a), a.size(), b);
    return checkFile("shadebook/lighting/x.glsl", t, kGoodMirror, true);
  };
  EXPECT_FALSE(without("; s.f [0, 1]").empty());                           // a struct field without a domain
  EXPECT_FALSE(without(" * ops:      sb_x: add 1\n").empty());             // no ops
  EXPECT_FALSE(without(" * summary:  sb_x: an example function\n").empty());  // no summary
  EXPECT_FALSE(without(" * use:      float sb_x(float a, sb_S s)\n").empty());  // no use
  EXPECT_FALSE(without("#ifndef SB_LIGHTING_X_GLSL", "#ifndef X_GLSL").empty());  // guard
  EXPECT_FALSE(without("float sb_x_helper(float a) { return a; }",
                       "float sb_x_helper(float sample) { return sample; }").empty());  // keyword
  EXPECT_FALSE(without("return a; }", "return a__b; }").empty());         // double underscore
}

TEST(Mirror, EveryGlslFileHasAMirrorAndEveryFunctionAReference) {
  auto files = glslFiles();
  ASSERT_GE(files.size(), 30u);
  std::vector<std::string> bad;
  int functions = 0;
  for (const fs::path& p : files) {
    std::string rel = fs::relative(p, kSource / "glsl").generic_string();
    fs::path mirror = kSource / "harness/reference" / fs::path(rel).replace_extension(".hpp");
    std::string text = slurp(p);
    auto found = checkFile(rel, text, fs::exists(mirror) ? slurp(mirror) : "", fs::exists(mirror));
    bad.insert(bad.end(), found.begin(), found.end());
    std::string top = topLevel(stripComments(text));
    functions += static_cast<int>(findAll(top, R"(\w+\s+sb_\w+\s*\([^)]*\)\s*\{)").size());
  }
  EXPECT_TRUE(bad.empty()) << ::testing::PrintToString(bad);
  EXPECT_GE(functions, 100);
}

// Every reference header is reached from shadebook/ref.hpp.
TEST(Mirror, RefHppIncludesEveryReference) {
  std::string all = slurp(kSource / "harness/reference/shadebook.hpp");
  for (const auto& e : fs::recursive_directory_iterator(kSource / "harness/reference/shadebook")) {
    if (e.path().extension() != ".hpp" || e.path().filename() == "ref.hpp") continue;
    std::string rel = fs::relative(e.path(), kSource / "harness/reference").generic_string();
    std::string area = fs::path(rel).parent_path().generic_string();  // shadebook/<area> or shadebook
    if (area == "shadebook") {
      EXPECT_NE(all.find("#include \"" + rel + "\""), std::string::npos) << rel;
    } else {
      std::string bundle = slurp(kSource / "harness/reference" / (area + ".hpp"));
      EXPECT_NE(bundle.find("#include \"" + rel + "\""), std::string::npos) << rel;
    }
  }
}
