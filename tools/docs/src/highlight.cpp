// tools/docs/src/highlight.cpp: a small tokeniser for the C family, enough to colour GLSL and
// the C++ of the CPU mirrors: comments, strings, numbers, directives, words.
#include "shadebook/docs/highlight.hpp"

#include <cctype>
#include <set>

#include "shadebook/io/text.hpp"

namespace shadebook::docs {
namespace {

const std::set<std::string, std::less<>>& keywords(Language l) {
  static const std::set<std::string, std::less<>> glsl{
      "attribute", "break",   "buffer",  "case",    "centroid", "coherent", "const",     "continue", "default",
      "discard",   "do",      "else",    "flat",    "for",      "highp",    "if",        "in",       "inout",
      "invariant", "layout",  "lowp",    "mediump", "noperspective", "out", "precise",   "precision", "readonly",
      "restrict",  "return",  "shared",  "smooth",  "struct",   "subroutine", "switch",  "true",     "false",
      "uniform",   "varying", "volatile", "while",  "writeonly", "patch",   "sample"};
  static const std::set<std::string, std::less<>> cpp{
      "auto",     "break",   "case",      "class",    "concept", "const",    "constexpr", "continue", "decltype",
      "default",  "delete",  "do",        "else",     "enum",    "explicit", "false",     "for",      "friend",
      "if",       "inline",  "namespace", "new",      "noexcept", "nullptr", "operator",  "private",  "protected",
      "public",   "requires", "return",   "sizeof",   "static",  "static_assert", "static_cast", "struct", "switch",
      "template", "this",    "true",      "typename", "using",   "virtual",  "while"};
  return l == Language::glsl ? glsl : cpp;
}

bool is_type(std::string_view w, Language l) {
  static const std::set<std::string, std::less<>> common{"void", "bool", "int", "float", "double", "unsigned", "char", "long", "short"};
  if (common.count(w)) return true;
  if (l == Language::cpp) return w == "T" || w == "size_t" || w == "floating_point";
  if (w == "uint") return true;
  for (std::string_view p : {"vec", "ivec", "uvec", "bvec", "dvec", "mat", "dmat"})
    if (w.size() > p.size() && w.substr(0, p.size()) == p && std::isdigit(static_cast<unsigned char>(w[p.size()]))) return true;
  return w.substr(0, 7) == "sampler" || w.substr(0, 5) == "image";
}

bool is_builtin(std::string_view w, Language l) {
  static const std::set<std::string, std::less<>> b{
      "radians", "degrees", "sin",   "cos",     "tan",       "asin",      "acos",    "atan",        "pow",
      "exp",     "log",     "exp2",  "log2",    "sqrt",      "inversesqrt", "abs",   "sign",        "floor",
      "ceil",    "fract",   "mod",   "min",     "max",       "clamp",     "mix",     "step",        "smoothstep",
      "length",  "distance", "dot",  "cross",   "normalize", "reflect",   "refract", "faceforward", "transpose",
      "determinant", "inverse", "texture", "texture2D", "texelFetch", "round", "trunc", "fma", "isnan", "isinf"};
  if (l == Language::glsl) return b.count(w) > 0;
  return w == "glm" || w == "std";
}

bool word_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

std::string span(const char* cls, std::string_view text) {
  if (text.empty()) return {};  // no empty elements
  return std::string("<span class=\"") + cls + "\">" + io::markup_escape(text) + "</span>";
}

}  // namespace

std::string highlight(std::string_view s, Language lang, const Linker& link) {
  std::string out;
  std::size_t i = 0;
  bool line_start = true;
  auto linked = [&](std::string_view token) -> std::string {
    if (!link) return {};
    return link(token);
  };
  while (i < s.size()) {
    const char c = s[i];
    if (c == '\n') {
      out += '\n';
      ++i;
      line_start = true;
      continue;
    }
    if (c == ' ' || c == '\t') {
      out += c;
      ++i;
      continue;
    }
    if (line_start && c == '#') {
      // A directive to the end of its line (continuations included); an #include's path may link.
      std::size_t e = i;
      while (e < s.size() && !(s[e] == '\n' && (e == 0 || s[e - 1] != '\\'))) ++e;
      std::string_view d = s.substr(i, e - i);
      const std::size_t q = d.find('"'), q2 = q == std::string_view::npos ? q : d.find('"', q + 1);
      std::string href;
      if (d.find("include") != std::string_view::npos && q2 != std::string_view::npos) href = linked(d.substr(q + 1, q2 - q - 1));
      if (!href.empty()) {
        out += span("p", d.substr(0, q));
        out += "<a class=\"f\" href=\"" + io::markup_escape(href) + "\">" + io::markup_escape(d.substr(q, q2 - q + 1)) + "</a>";
        out += span("p", d.substr(q2 + 1));
      } else {
        out += span("p", d);
      }
      i = e;
      continue;
    }
    line_start = false;
    if (c == '/' && i + 1 < s.size() && (s[i + 1] == '/' || s[i + 1] == '*')) {
      std::size_t e;
      if (s[i + 1] == '/') {
        e = s.find('\n', i);
        if (e == std::string_view::npos) e = s.size();
      } else {
        e = s.find("*/", i + 2);
        e = e == std::string_view::npos ? s.size() : e + 2;
      }
      // One span per line, so that a comment never spans a line break in the HTML.
      std::string_view body = s.substr(i, e - i);
      std::size_t a = 0;
      while (a <= body.size()) {
        std::size_t nl = body.find('\n', a);
        std::string_view part = body.substr(a, nl == std::string_view::npos ? std::string_view::npos : nl - a);
        if (!part.empty()) out += span("c", part);
        if (nl == std::string_view::npos) break;
        out += '\n';
        a = nl + 1;
      }
      i = e;
      continue;
    }
    if (c == '"' || (c == '\'' && lang == Language::cpp)) {
      std::size_t e = i + 1;
      while (e < s.size() && s[e] != c && s[e] != '\n') e += s[e] == '\\' ? 2 : 1;
      e = std::min(e + 1, s.size());
      out += span("s", s.substr(i, e - i));
      i = e;
      continue;
    }
    if (std::isdigit(static_cast<unsigned char>(c)) || (c == '.' && i + 1 < s.size() && std::isdigit(static_cast<unsigned char>(s[i + 1])))) {
      std::size_t e = i;
      while (e < s.size() && (word_char(s[e]) || s[e] == '.' ||
                              ((s[e] == '+' || s[e] == '-') && (s[e - 1] == 'e' || s[e - 1] == 'E'))))
        ++e;
      out += span("n", s.substr(i, e - i));
      i = e;
      continue;
    }
    if (word_char(c)) {
      std::size_t e = i;
      while (e < s.size() && word_char(s[e])) ++e;
      std::string_view w = s.substr(i, e - i);
      std::string href = linked(w);
      if (!href.empty()) out += "<a class=\"f\" href=\"" + io::markup_escape(href) + "\">" + io::markup_escape(w) + "</a>";
      else if (keywords(lang).count(w)) out += span("k", w);
      else if (is_type(w, lang)) out += span("t", w);
      else if (is_builtin(w, lang)) out += span("b", w);
      else if (w.size() > 3 && w.substr(0, 3) == "SB_") out += span("m", w);
      else out += io::markup_escape(w);
      i = e;
      continue;
    }
    out += io::markup_escape(s.substr(i, 1));
    ++i;
  }
  return out;
}

}  // namespace shadebook::docs
