// The library's file header ("/* shadebook/x.glsl: what.\n * key: value\n ... */") and the words
// GLSL reserves.
#include <unordered_map>

#include "shadebook/syntax/reserved_table.hpp"
#include "shadebook/syntax/syntax.hpp"

namespace shadebook::syntax {
namespace {

struct Raw {
  std::size_t begin, end;  // the line in the text, its newline included
  std::string_view body;   // without the comment markers at its start ("/*", "*", "//")
  int indent = 0;          // columns of white space between the marker and the body
  int line = 0;
};

std::string_view rtrim(std::string_view v) {
  while (!v.empty() && (v.back() == ' ' || v.back() == '\t' || v.back() == '\r')) v.remove_suffix(1);
  if (v.size() >= 2 && v.substr(v.size() - 2) == "*/") {
    v.remove_suffix(2);
    while (!v.empty() && (v.back() == ' ' || v.back() == '\t')) v.remove_suffix(1);
  }
  return v;
}

// "key:" at the start of `body`: a lower-case word and a colon followed by white space or nothing.
std::size_t key_length(std::string_view body) {
  std::size_t k = 0;
  while (k < body.size() && ((body[k] >= 'a' && body[k] <= 'z') || (k > 0 && body[k] == '_'))) ++k;
  if (k == 0 || k >= body.size() || body[k] != ':') return 0;
  if (k + 1 < body.size() && body[k + 1] != ' ' && body[k + 1] != '\t') return 0;
  return k;
}

}  // namespace

const HeaderEntry* Header::targets(std::string_view function) const {
  const HeaderEntry* file = nullptr;
  for (const auto& e : entries) {
    if (e.key != "targets") continue;
    std::string_view v = e.value;
    std::size_t colon = v.find(':');
    const bool named = colon != std::string_view::npos && is_identifier(v.substr(0, colon));
    if (named) {
      if (!function.empty() && v.substr(0, colon) == function) return &e;
    } else if (!file) {
      file = &e;
    }
  }
  return file;
}

Header header(std::string_view text, const std::vector<Token>& tokens) {
  Header h;
  if (tokens.empty() || tokens[0].kind != TokenKind::comment) return h;
  const Token& c = tokens[0];
  h.begin = c.offset;
  h.end = c.offset + c.size;
  // Its lines.
  std::vector<Raw> raws;
  std::size_t i = c.offset;
  while (i > 0 && text[i - 1] != '\n') --i;  // from the start of its first line
  int line = static_cast<int>(c.line) + 1;
  while (i < h.end) {
    std::size_t nl = text.find('\n', i);
    std::size_t stop = nl == std::string_view::npos ? text.size() : nl;
    Raw r;
    r.begin = i;
    r.end = nl == std::string_view::npos ? text.size() : nl + 1;
    r.line = line++;
    std::string_view l = text.substr(i, std::min(stop, h.end) - i);
    std::size_t k = 0;
    while (k < l.size() && (l[k] == ' ' || l[k] == '\t')) ++k;
    if (l.substr(k, 2) == "/*") {
      k += 2;
      while (k < l.size() && l[k] == '*') ++k;
    } else if (l.substr(k, 2) == "//") {
      k += 2;
    } else if (k < l.size() && l[k] == '*' && l.substr(k, 2) != "*/") {
      ++k;
    }
    std::size_t b = k;
    while (b < l.size() && (l[b] == ' ' || l[b] == '\t')) ++b;
    r.indent = static_cast<int>(b - k);
    r.body = rtrim(l.substr(b));
    raws.push_back(r);
    i = r.end;
  }
  bool first = true;
  int key_indent = -1;
  for (const Raw& r : raws) {
    const std::size_t k = key_length(r.body);
    if (k > 0) {
      HeaderEntry e;
      e.key = std::string(r.body.substr(0, k));
      std::string_view v = r.body.substr(k + 1);
      while (!v.empty() && (v.front() == ' ' || v.front() == '\t')) v.remove_prefix(1);
      e.value = std::string(v);
      e.line = e.last_line = r.line;
      e.begin = r.begin;
      e.end = r.end;
      h.entries.push_back(std::move(e));
      key_indent = r.indent;
    } else if (first && !r.body.empty()) {
      h.title = std::string(r.body);
      h.title_line = r.line;
      key_indent = -1;
    } else if (!h.entries.empty() && key_indent >= 0 && !r.body.empty() && r.indent > key_indent) {
      HeaderEntry& e = h.entries.back();
      e.value += " ";
      e.value += r.body;
      e.last_line = r.line;
      e.end = r.end;
    } else {
      key_indent = -1;  // prose or a blank line: no continuation past it
    }
    if (!r.body.empty()) first = false;
  }
  return h;
}

Header header(std::string_view text) {
  // Only as much text as its first comment can span, tokenized: the lexer's rule for comments.
  std::size_t i = 0;
  while (i < text.size() && (text[i] == ' ' || text[i] == '\t' || text[i] == '\r' || text[i] == '\n' ||
                             text[i] == '\f' || text[i] == '\v'))
    ++i;
  std::size_t end;
  if (text.substr(i, 2) == "/*") end = text.find("*/", i + 2);
  else if (text.substr(i, 2) == "//") end = text.find('\n', i);
  else return {};
  end = end == std::string_view::npos ? text.size() : std::min(text.size(), end + 2);
  return header(text, tokenize(text.substr(0, end)));
}

namespace {

// Words that the GLSL / ESSL specs make keywords or reserve and that a shader author could
// plausibly pick as a name (the basic types and statements follow in keyword() below).
const std::unordered_map<std::string_view, Reserved>& words() {
  static const std::unordered_map<std::string_view, Reserved> w = {
      // reserved since GLSL 1.10 / ESSL 1.00
      {"asm", {110, 100}}, {"class", {110, 100}}, {"union", {110, 100}}, {"enum", {110, 100}},
      {"typedef", {110, 100}}, {"template", {110, 100}}, {"this", {110, 100}}, {"packed", {110, 100}},
      {"goto", {110, 100}}, {"switch", {110, 100}}, {"default", {110, 100}}, {"case", {110, 100}}, {"inline", {110, 100}},
      {"noinline", {110, 100}}, {"volatile", {110, 100}}, {"public", {110, 100}}, {"static", {110, 100}},
      {"extern", {110, 100}}, {"external", {110, 100}}, {"interface", {110, 100}}, {"long", {110, 100}},
      {"short", {110, 100}}, {"double", {110, 100}}, {"half", {110, 100}}, {"fixed", {110, 100}},
      {"unsigned", {110, 100}}, {"input", {110, 100}}, {"output", {110, 100}}, {"sizeof", {110, 100}},
      {"cast", {110, 100}}, {"namespace", {110, 100}}, {"using", {110, 100}}, {"attribute", {110, 100}},
      {"varying", {110, 100}}, {"superp", {130, 100}}, {"flat", {130, 100}},
      // 1.20
      {"centroid", {120, 300}}, {"invariant", {120, 100}}, {"precision", {120, 100}}, {"lowp", {120, 100}},
      {"mediump", {120, 100}}, {"highp", {120, 100}},
      // 1.30
      {"uint", {130, 300}}, {"smooth", {130, 300}}, {"noperspective", {130, 300}},
      {"layout", {130, 300}}, {"row_major", {130, 300}},
      // reserved by glslang from 1.10 / ES 1.00 (the specs list them from 1.30)
      {"common", {110, 100}}, {"partition", {110, 100}}, {"active", {110, 100}}, {"filter", {110, 100}},
      // 1.40 / 1.50
      {"sample", {400, 300}}, {"patch", {400, 300}}, {"subroutine", {400, 300}}, {"precise", {400, 310}},
      // 4.20 / 4.30
      {"coherent", {420, 300}}, {"restrict", {420, 300}}, {"readonly", {420, 300}}, {"writeonly", {420, 300}},
      {"atomic_uint", {420, 300}}, {"resource", {420, 300}}, {"buffer", {430, 310}}, {"shared", {140, 300}},
      // types reserved long before they became real
      {"image1D", {130, 300}}, {"image2D", {130, 300}}, {"image3D", {130, 300}}, {"imageCube", {130, 300}},
      {"imageBuffer", {130, 300}}, {"samplerBuffer", {130, 300}}, {"sampler2DRect", {110, 100}},
      {"hvec2", {110, 100}}, {"hvec3", {110, 100}}, {"hvec4", {110, 100}}, {"fvec2", {110, 100}},
      {"fvec3", {110, 100}}, {"fvec4", {110, 100}}, {"dvec2", {110, 100}}, {"dvec3", {110, 100}},
      {"dvec4", {110, 100}},
  };
  return w;
}

bool digit_in(char c, char lo, char hi) { return c >= lo && c <= hi; }

// The keywords of every version (statements, storage, the basic types and their families).
bool keyword(std::string_view n) {
  static const std::unordered_map<std::string_view, int> core = {
      {"attribute", 0}, {"const", 0},   {"uniform", 0},  {"varying", 0}, {"break", 0},    {"continue", 0},
      {"do", 0},        {"for", 0},     {"while", 0},    {"if", 0},      {"else", 0},     {"in", 0},
      {"out", 0},       {"inout", 0},   {"float", 0},    {"int", 0},     {"void", 0},     {"bool", 0},
      {"true", 0},      {"false", 0},   {"discard", 0},  {"return", 0},  {"struct", 0},   {"double", 0}};
  if (core.count(n)) return true;
  // vecN ivecN uvecN bvecN dvecN, matN matNxM dmatN dmatNxM
  auto vec = [&](std::string_view v) {
    if (!v.empty() && (v[0] == 'i' || v[0] == 'u' || v[0] == 'b' || v[0] == 'd')) v.remove_prefix(1);
    return v.size() == 4 && v.substr(0, 3) == "vec" && digit_in(v[3], '2', '4');
  };
  auto mat = [&](std::string_view m) {
    if (!m.empty() && m[0] == 'd') m.remove_prefix(1);
    if (m.size() < 4 || m.substr(0, 3) != "mat" || !digit_in(m[3], '2', '4')) return false;
    return m.size() == 4 || (m.size() == 6 && m[4] == 'x' && digit_in(m[5], '2', '4'));
  };
  if (vec(n) || mat(n)) return true;
  // The opaque types: [iu]sampler..., [iu]image..., [iu]texture..., subpassInput...
  // (The i / u prefix is stripped only as a prefix: "image2D" is of the image family itself.)
  auto opaque = [&](std::string_view o) {
    for (std::string_view family : {"sampler", "image", "texture", "subpassInput"})
      if (o.size() > family.size() && o.substr(0, family.size()) == family &&
          (digit_in(o[family.size()], '0', '9') || digit_in(o[family.size()], 'A', 'Z')))
        return true;
    return false;
  };
  return opaque(n) || (n.size() > 1 && (n[0] == 'i' || n[0] == 'u') && opaque(n.substr(1)));
}

}  // namespace

std::optional<Reserved> reserved_word(std::string_view name) {
  auto it = words().find(name);
  if (it == words().end()) return std::nullopt;
  return it->second;
}

std::vector<std::string_view> reserved_words() {
  std::vector<std::string_view> out;
  for (const auto& [w, r] : words()) out.push_back(w);
  return out;
}

bool reserved_in(std::string_view name, int version, bool es) {
  if (name.find("__") != std::string_view::npos) return true;
  if (name.substr(0, 3) == "gl_" || name.substr(0, 3) == "GL_") return true;
  // The table first: it knows when a word of a keyword family (samplerBuffer, uint) starts.
  if (auto r = reserved_word(name)) {
    const int first = es ? r->es : r->gl;
    return first != 0 && version >= first;
  }
  return keyword(name);
}

}  // namespace shadebook::syntax
