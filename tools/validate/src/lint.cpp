// Lint: names a file declares that break some GLSL version or collide with an engine's names.
//
// The keyword and reserved-word lists are shadebook::syntax's (reserved_word: the GLSL
// specifications' "Keywords" sections), each word with the first desktop and ES version where it is
// a keyword or reserved; the tokens are shadebook::syntax's too.
#include <cctype>
#include <string>
#include <unordered_map>

#include "shadebook/library/library.hpp"
#include "shadebook/syntax/syntax.hpp"
#include "shadebook/validate/validate.hpp"

namespace shadebook::validate {
namespace {

std::string version_text(int v, bool es) {
  return std::string(es ? "ESSL " : "GLSL ") + std::to_string(v / 100) + "." + (v % 100 < 10 ? "0" : "") +
         std::to_string(v % 100);
}

// Statement words after which an identifier is used, not declared.
bool statement_word(std::string_view s) {
  return s == "return" || s == "else" || s == "case" || s == "do" || s == "goto" || s == "discard" ||
         s == "break" || s == "continue" || s == "in" || s == "out" || s == "inout" || s == "uniform" ||
         s == "const" || s == "attribute" || s == "varying" || s == "flat" || s == "smooth" || s == "struct" ||
         s == "highp" || s == "mediump" || s == "lowp" || s == "precision" || s == "layout" || s == "invariant";
}

struct Token {
  std::string_view text;
  int line;
  int column;
  bool ident;
};

}  // namespace

std::optional<std::vector<pp::Target>> claimed_targets(std::string_view text) {
  // The header comment's file-wide "targets:" line (shadebook::syntax reads the header).
  const syntax::Header h = syntax::header(text);
  const syntax::HeaderEntry* e = h.targets();
  if (e == nullptr) return std::nullopt;
  return library::parse_targets(e->value);
}

std::vector<pp::Diagnostic> lint(std::string_view text, const std::string& file, bool library) {
  // The tokens: identifiers, numbers and single punctuation characters, comments skipped;
  // preprocessor lines give "#define NAME" declarations.
  std::vector<Token> toks;
  struct Macro {
    std::string_view name;
    int line, column;
  };
  std::vector<Macro> macros;
  const std::vector<syntax::Token> st = syntax::tokenize(text);
  for (std::size_t i = 0; i < st.size(); ++i) {
    const syntax::Token& t = st[i];
    if (t.kind == syntax::TokenKind::comment) continue;
    if (t.kind == syntax::TokenKind::directive) {
      std::size_t k = i + 1;
      while (k < st.size() && st[k].kind == syntax::TokenKind::comment && st[k].in_directive) ++k;
      if (k + 1 < st.size() && st[k].in_directive && st[k].text(text) == "define" && st[k + 1].in_directive &&
          st[k + 1].kind == syntax::TokenKind::identifier)
        macros.push_back({st[k + 1].text(text), static_cast<int>(st[k + 1].line) + 1, static_cast<int>(st[k + 1].column)});
      continue;
    }
    if (t.in_directive) continue;
    toks.push_back({t.text(text), static_cast<int>(t.line) + 1, static_cast<int>(t.column),
                    t.kind == syntax::TokenKind::identifier});
  }

  std::vector<pp::Diagnostic> out;
  auto warn = [&](int ln, int cl, std::string msg) {
    out.push_back({pp::Severity::warning, file, ln, cl, std::move(msg), {}, {}});
  };
  auto check_name = [&](std::string_view view, int ln, int cl, bool is_public, bool is_macro) {
    const std::string name(view);
    if (auto w = syntax::reserved_word(name)) {
      std::string where;
      if (w->gl) where = version_text(w->gl, false) + (w->gl == 110 ? "" : " and later");
      if (w->es) where += (where.empty() ? "" : ", ") + version_text(w->es, true) + (w->es == 100 ? "" : " and later");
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
  // A library file's header contract, as every tool reads it (the library model).
  if (library)
    for (auto& d : shadebook::library::parse_library_file(text, file).diagnostics) out.push_back(std::move(d));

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
      const std::string_view nx = toks[k + 1].text;
      declared = nx == ";" || nx == "(" || nx == "," || nx == "=" || nx == "[" || nx == ")";
    } else if (k > 1 && toks[k - 1].text == "," && k + 1 < toks.size() && parens == 0) {
      // "float a, b;" : b after a comma outside a parameter list, when a declaration is in progress
      std::size_t b = k - 1;
      while (b > 0 && toks[b].text != ";" && toks[b].text != "{" && toks[b].text != "}" && toks[b].text != "=") --b;
      const std::string_view nx = toks[k + 1].text;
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
