// Lint: names a file declares that break some GLSL version or collide with an engine's names.
//
// The keyword and reserved-word lists are those of the GLSL specifications' "Keywords" sections
// (GLSL 1.10 §3.6 through 4.60 §3.6) and of ESSL 1.00 §3.7, 3.00 §3.8 and 3.20 §3.8. Each word
// carries the first desktop and ES version where it is a keyword or reserved (0: never).
#include <cctype>
#include <string>
#include <unordered_map>

#include "shadebook/validate/validate.hpp"

namespace shadebook::validate {
namespace {

struct Word {
  int gl;  // first GLSL version where it is a keyword or reserved, 0 if none
  int es;  // first ESSL version, 0 if none
};

// Words that the GLSL / ESSL specs make keywords or reserve and that a shader author could
// plausibly pick as a name (types like vec3 are left to the compiler: nobody names a variable so).
const std::unordered_map<std::string, Word>& words() {
  static const std::unordered_map<std::string, Word> w = {
      // reserved since GLSL 1.10 / ESSL 1.00
      {"asm", {110, 100}}, {"class", {110, 100}}, {"union", {110, 100}}, {"enum", {110, 100}},
      {"typedef", {110, 100}}, {"template", {110, 100}}, {"this", {110, 100}}, {"packed", {110, 100}},
      {"goto", {110, 100}}, {"switch", {110, 100}}, {"default", {110, 100}}, {"inline", {110, 100}},
      {"noinline", {110, 100}}, {"volatile", {110, 100}}, {"public", {110, 100}}, {"static", {110, 100}},
      {"extern", {110, 100}}, {"external", {110, 100}}, {"interface", {110, 100}}, {"long", {110, 100}},
      {"short", {110, 100}}, {"double", {110, 100}}, {"half", {110, 100}}, {"fixed", {110, 100}},
      {"unsigned", {110, 100}}, {"input", {110, 100}}, {"output", {110, 100}}, {"sizeof", {110, 100}},
      {"cast", {110, 100}}, {"namespace", {110, 100}}, {"using", {110, 100}}, {"attribute", {110, 300}},
      {"varying", {110, 300}}, {"superp", {130, 100}}, {"flat", {130, 100}},
      // 1.20
      {"centroid", {120, 300}}, {"invariant", {120, 100}}, {"precision", {120, 100}}, {"lowp", {120, 100}},
      {"mediump", {120, 100}}, {"highp", {120, 100}},
      // 1.30
      {"case", {130, 300}}, {"uint", {130, 300}}, {"smooth", {130, 300}}, {"noperspective", {130, 300}},
      {"layout", {130, 300}}, {"common", {130, 300}}, {"partition", {130, 300}}, {"active", {130, 300}},
      {"filter", {130, 300}}, {"row_major", {130, 300}},
      // 1.40 / 1.50
      {"sample", {400, 300}}, {"patch", {400, 300}}, {"subroutine", {400, 300}}, {"precise", {400, 320}},
      // 4.20 / 4.30
      {"coherent", {420, 300}}, {"restrict", {420, 300}}, {"readonly", {420, 300}}, {"writeonly", {420, 300}},
      {"atomic_uint", {420, 300}}, {"resource", {420, 300}}, {"buffer", {430, 310}}, {"shared", {430, 310}},
      // types reserved long before they became real
      {"image1D", {130, 300}}, {"image2D", {130, 300}}, {"image3D", {130, 300}}, {"imageCube", {130, 300}},
      {"imageBuffer", {130, 300}}, {"samplerBuffer", {130, 300}}, {"sampler2DRect", {110, 100}},
      {"hvec2", {110, 100}}, {"hvec3", {110, 100}}, {"hvec4", {110, 100}}, {"fvec2", {110, 100}},
      {"fvec3", {110, 100}}, {"fvec4", {110, 100}}, {"dvec2", {110, 100}}, {"dvec3", {110, 100}},
      {"dvec4", {110, 100}},
  };
  return w;
}

std::string version_text(int v, bool es) {
  return std::string(es ? "ESSL " : "GLSL ") + std::to_string(v / 100) + "." + (v % 100 < 10 ? "0" : "") +
         std::to_string(v % 100);
}

// Statement words after which an identifier is used, not declared.
bool statement_word(const std::string& s) {
  return s == "return" || s == "else" || s == "case" || s == "do" || s == "goto" || s == "discard" ||
         s == "break" || s == "continue" || s == "in" || s == "out" || s == "inout" || s == "uniform" ||
         s == "const" || s == "attribute" || s == "varying" || s == "flat" || s == "smooth" || s == "struct" ||
         s == "highp" || s == "mediump" || s == "lowp" || s == "precision" || s == "layout" || s == "invariant";
}

struct Token {
  std::string text;
  int line;
  int column;
  bool ident;
};

bool ident_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool ident_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

}  // namespace

std::optional<std::vector<pp::Target>> claimed_targets(std::string_view text) {
  // Only the header comment: the first 60 lines.
  std::size_t i = 0;
  for (int n = 0; n < 60 && i < text.size(); ++n) {
    std::size_t nl = text.find('\n', i);
    std::string_view line = text.substr(i, nl == std::string_view::npos ? std::string_view::npos : nl - i);
    i = nl == std::string_view::npos ? text.size() : nl + 1;
    std::size_t k = line.find("targets:");
    if (k == std::string_view::npos) continue;
    std::string_view before = line.substr(0, k);
    if (before.find_first_not_of(" \t*/") != std::string_view::npos) continue;
    std::vector<pp::Target> out;
    std::string_view rest = line.substr(k + 8);
    std::size_t p = 0;
    while (p < rest.size()) {
      while (p < rest.size() && !std::isalnum(static_cast<unsigned char>(rest[p]))) ++p;
      std::size_t q = p;
      while (q < rest.size() && std::isalnum(static_cast<unsigned char>(rest[q]))) ++q;
      if (q > p)
        if (auto t = pp::parse_target(rest.substr(p, q - p))) out.push_back(*t);
      p = q;
    }
    return out;
  }
  return std::nullopt;
}

std::vector<pp::Diagnostic> lint(std::string_view text, const std::string& file, bool library) {
  // Tokenise: identifiers and single punctuation characters; comments skipped; preprocessor
  // lines give "#define NAME" declarations.
  std::vector<Token> toks;
  struct Macro {
    std::string name;
    int line, column;
  };
  std::vector<Macro> macros;
  int line = 1, col = 1;
  bool line_start = true;
  std::size_t i = 0;
  auto advance = [&](std::size_t n) {
    for (std::size_t k = 0; k < n && i < text.size(); ++k, ++i) {
      if (text[i] == '\n') {
        ++line;
        col = 1;
        line_start = true;
      } else {
        ++col;
      }
    }
  };
  while (i < text.size()) {
    char ch = text[i];
    if (ch == '/' && i + 1 < text.size() && text[i + 1] == '/') {
      while (i < text.size() && text[i] != '\n') advance(1);
    } else if (ch == '/' && i + 1 < text.size() && text[i + 1] == '*') {
      advance(2);
      while (i < text.size() && !(text[i] == '*' && i + 1 < text.size() && text[i + 1] == '/')) advance(1);
      advance(2);
    } else if (ch == '#' && line_start) {
      // a directive: note #define NAME, skip the rest of the (continued) line
      std::size_t e = i;
      while (e < text.size() && !(text[e] == '\n' && (e == 0 || text[e - 1] != '\\'))) ++e;
      std::string_view d = text.substr(i + 1, e - i - 1);
      std::size_t a = d.find_first_not_of(" \t");
      if (a != std::string_view::npos && d.compare(a, 6, "define") == 0) {
        std::size_t b = d.find_first_not_of(" \t", a + 6);
        if (b != std::string_view::npos && b > a + 6) {
          std::size_t c = b;
          while (c < d.size() && ident_char(d[c])) ++c;
          macros.push_back({std::string(d.substr(b, c - b)), line, col + 1 + static_cast<int>(b)});
        }
      }
      advance(e - i);
    } else if (ch == '\n' || ch == ' ' || ch == '\t' || ch == '\r') {
      bool was = line_start;
      advance(1);
      if (ch != '\n') line_start = was;
    } else if (ident_start(ch)) {
      std::size_t e = i;
      while (e < text.size() && ident_char(text[e])) ++e;
      toks.push_back({std::string(text.substr(i, e - i)), line, col, true});
      line_start = false;
      advance(e - i);
    } else if (std::isdigit(static_cast<unsigned char>(ch))) {
      std::size_t e = i;
      while (e < text.size() && (ident_char(text[e]) || text[e] == '.')) ++e;
      toks.push_back({std::string(text.substr(i, e - i)), line, col, false});
      line_start = false;
      advance(e - i);
    } else {
      toks.push_back({std::string(1, ch), line, col, false});
      line_start = false;
      advance(1);
    }
  }

  std::vector<pp::Diagnostic> out;
  auto warn = [&](int ln, int cl, std::string msg) {
    out.push_back({pp::Severity::warning, file, ln, cl, std::move(msg), {}, {}});
  };
  auto check_name = [&](const std::string& name, int ln, int cl, bool is_public, bool is_macro) {
    auto it = words().find(name);
    if (it != words().end()) {
      std::string where;
      if (it->second.gl) where = version_text(it->second.gl, false) + (it->second.gl == 110 ? "" : " and later");
      if (it->second.es)
        where += (where.empty() ? "" : ", ") + version_text(it->second.es, true) + (it->second.es == 100 ? "" : " and later");
      warn(ln, cl, "'" + name + "' is a keyword or reserved word in " + where + "; rename it [keyword]");
    }
    if (name.find("__") != std::string::npos)
      warn(ln, cl, "'" + name + "' contains '__', which GLSL reserves [reserved-name]");
    if (name.compare(0, 3, "gl_") == 0 || name.compare(0, 3, "GL_") == 0)
      warn(ln, cl, "'" + name + "' starts with '" + name.substr(0, 3) + "', which GLSL reserves [reserved-name]");
    if (library && is_public) {
      bool ok = is_macro ? name.compare(0, 3, "SB_") == 0 : (name.compare(0, 3, "sb_") == 0 || name.compare(0, 3, "SB_") == 0);
      if (!ok)
        warn(ln, cl, "public " + std::string(is_macro ? "macro" : "name") + " '" + name + "' lacks the " +
                         (is_macro ? "SB_" : "sb_") + " prefix; it would collide with an engine's names [prefix]");
    }
  };
  for (const auto& m : macros) check_name(m.name, m.line, m.column, true, true);

  // Declarations: an identifier after a type-like identifier and before ; ( , = [ ) or {.
  int braces = 0, parens = 0;
  bool after_struct = false;
  for (std::size_t k = 0; k < toks.size(); ++k) {
    const Token& t = toks[k];
    if (!t.ident) {
      if (t.text == "{") ++braces;
      else if (t.text == "}") braces = braces > 0 ? braces - 1 : 0;
      else if (t.text == "(") ++parens;
      else if (t.text == ")") parens = parens > 0 ? parens - 1 : 0;
      continue;
    }
    if (t.text == "struct") {
      after_struct = true;
      continue;
    }
    bool declared = false;
    if (after_struct) {
      declared = true;  // struct NAME
    } else if (k > 0 && toks[k - 1].ident && !statement_word(toks[k - 1].text) && k + 1 < toks.size()) {
      const std::string& nx = toks[k + 1].text;
      declared = nx == ";" || nx == "(" || nx == "," || nx == "=" || nx == "[" || nx == ")";
    } else if (k > 1 && toks[k - 1].text == "," && k + 1 < toks.size() && parens == 0) {
      // "float a, b;" : b after a comma outside a parameter list, when a declaration is in progress
      std::size_t b = k - 1;
      while (b > 0 && toks[b].text != ";" && toks[b].text != "{" && toks[b].text != "}" && toks[b].text != "=") --b;
      const std::string& nx = toks[k + 1].text;
      declared = toks[b].text != "=" && (nx == ";" || nx == "," || nx == "=" || nx == "[");
    }
    after_struct = false;
    if (!declared) continue;
    const bool is_public = braces == 0 && parens == 0;
    check_name(t.text, t.line, t.column, is_public, false);
  }
  return out;
}

}  // namespace shadebook::validate
