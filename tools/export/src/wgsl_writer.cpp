// The WGSL writer of the translator (translate.hpp): the library's GLSL as WGSL that reads as if a
// person wrote it (shadebook/export/wgsl.hpp lists what changes, docs/wgsl.md explains it).
#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <functional>

#include "shadebook/export/wgsl.hpp"
#include "translate.hpp"

namespace shadebook::exporter {
namespace translate {
namespace {

// WGSL's spelling of a GLSL type, arrays included ("" when WGSL has none: double).
std::string wgsl_name(const Ty& t) {
  std::string s;
  auto suffix = [](Base b) { return b == Base::float_ ? "f" : b == Base::int_ ? "i" : b == Base::uint_ ? "u" : ""; };
  switch (t.kind) {
    case Ty::void_: return "";
    case Ty::scalar:
      s = t.base == Base::float_ ? "f32" : t.base == Base::int_ ? "i32" : t.base == Base::uint_ ? "u32" : t.base == Base::bool_ ? "bool" : "";
      break;
    case Ty::vector:
      if (t.base == Base::double_) return "";
      s = t.base == Base::bool_ ? "vec" + std::to_string(t.n) + "<bool>" : "vec" + std::to_string(t.n) + suffix(t.base);
      break;
    case Ty::matrix:
      if (t.base != Base::float_) return "";
      s = "mat" + std::to_string(t.n) + "x" + std::to_string(t.m) + "f";
      break;
    case Ty::structure: s = t.name; break;
    case Ty::none: return "";
  }
  if (s.empty()) return "";
  for (auto it = t.dims.rbegin(); it != t.dims.rend(); ++it) s = "array<" + s + ", " + *it + ">";
  return s;
}

// The text of a line's indentation at byte `at` of `src`.
std::string indent_at(std::string_view src, std::size_t at) {
  std::size_t ls = at;
  while (ls > 0 && src[ls - 1] != '\n') --ls;
  std::size_t e = ls;
  while (e < src.size() && (src[e] == ' ' || src[e] == '\t')) ++e;
  return std::string(src.substr(ls, e - ls));
}

// The indentation of the statement at `at` when it begins its line; "\x04" when it shares the
// line with code before it (then what replaces it stays on that line).
std::string statement_indent(std::string_view src, std::size_t at) {
  const std::string ind = indent_at(src, at);
  std::size_t ls = at;
  while (ls > 0 && src[ls - 1] != '\n') --ls;
  return ls + ind.size() == at ? ind : "\x04";
}

// Built-ins whose result on an input outside their domain is not a value to compute and throw
// away (a constant one is a shader-creation error in WGSL): ?: with one of them is not a select.
bool domain_limited(std::string_view glsl) {
  static const char* const names[] = {"sqrt", "inversesqrt", "log", "log2", "pow", "acos", "asin", "acosh", "atanh", "ldexp"};
  for (const char* n : names)
    if (glsl == n) return true;
  return false;
}

// Both operands of a select are evaluated: only where that has no effect, costs no user function
// and computes nothing outside a built-in's domain.
bool safe(const Ast& a, int k) {
  const Node& n = a.at(k);
  if (!n.pure || n.calls) return false;
  if (n.kind == NodeKind::builtin && domain_limited(n.op)) return false;
  for (int c : n.kids)
    if (!safe(a, c)) return false;
  if (n.kind == NodeKind::declarator && n.ref >= 0) return safe(a, n.ref);
  return true;
}

int strip_parens(const Ast& a, int k) {
  while (a.at(k).kind == NodeKind::paren) k = a.at(k).kids[0];
  return k;
}

class WgslWriter : public Writer {
 public:
  explicit WgslWriter(const Defines& defines) {
    for (const auto& [n, v] : defines) macros_[n] = v;
  }
  std::string_view language() const override { return "WGSL"; }
  bool glsl_identity() const override { return false; }
  bool macro_needs_value() const override { return false; }
  bool skipping() const override {
    for (const auto& c : conds_)
      if (!c.active) return true;
    return false;
  }

  bool rewrite(Ast& a, int k) override {
    Node& n = a.at(k);
    switch (n.kind) {
      case NodeKind::qualifier: replace(n, ""); return true;
      case NodeKind::type: {
        const std::string w = wgsl_name(n.ty);
        if (w.empty() && n.ty.kind != Ty::void_) return fail("the GLSL type '" + n.op + "' has no WGSL form (WGSL has no 64-bit floats)", n.b);
        if (w != n.op) replace(n, w);
        return true;
      }
      case NodeKind::literal: return literal(n);
      case NodeKind::name: {
        // An out or inout parameter is a pointer: its value is *p (a field or index of it reads
        // through the pointer as WGSL allows).
        if (n.sym >= 0 && a.symbols[static_cast<std::size_t>(n.sym)].param && a.symbols[static_cast<std::size_t>(n.sym)].dir != "in")
          n.before = "*";
        return true;
      }
      case NodeKind::field:
      case NodeKind::index:
        if (a.at(n.kids[0]).kind == NodeKind::name) a.at(n.kids[0]).before.clear();
        if (n.kind == NodeKind::index) return true;
        return true;
      case NodeKind::swizzle: {
        if (a.at(n.kids[0]).kind == NodeKind::name) a.at(n.kids[0]).before.clear();
        const Ty& bt = a.at(n.kids[0]).ty;
        if (bt.kind == Ty::scalar) {
          if (n.op.size() != 1) return templ(n, wgsl_name(n.ty) + "(" + kid(0) + ")");
          return templ(n, kid(0));
        }
        if (std::string h = xyzw_swizzle(n.op); !h.empty()) replace(a.at(n.kids[1]), h);
        return true;
      }
      case NodeKind::length:
        if (n.op.empty()) return fail("'.length()' of an array without a size has no WGSL form here", n.name_e);
        return templ(n, n.op);
      case NodeKind::paren:
      case NodeKind::comma:
        if (n.kind == NodeKind::comma) return fail("the comma operator has no WGSL form: write two statements", n.b);
        return true;
      case NodeKind::assign: return assign(a, n);
      case NodeKind::unary:
        if (n.op == "++" || n.op == "--") {
          if (!n.stmt) return fail("'" + n.op + "' inside an expression has no WGSL form (WGSL's increment is a statement)", n.b);
          return templ(n, kid(0) + n.op);
        }
        return true;
      case NodeKind::postfix:
        if (!n.stmt) return fail("'" + n.op + "' inside an expression has no WGSL form (WGSL's increment is a statement)", n.b);
        return true;
      case NodeKind::ternary: return ternary(a, n);
      case NodeKind::binary: return binary(a, n);
      case NodeKind::constructor: return constructor(a, k);
      case NodeKind::builtin: return builtin(a, k);
      case NodeKind::call: return call(a, n);
      case NodeKind::param: return param(a, n);
      case NodeKind::declaration: return declaration(a, k);
      case NodeKind::member: return member(a, n);
      case NodeKind::function: return function(a, n);
      case NodeKind::structure:
        replace(a.at(n.kids.back()), "");  // the ';' after '}'
        return true;
      case NodeKind::if_: {
        braces(a, n, n.kids[1], n.kids[2]);
        if (n.kids.size() > 3 && a.at(n.kids[4]).kind != NodeKind::if_) braces(a, n, n.kids[3], n.kids[4]);
        return true;
      }
      case NodeKind::for_:
        braces(a, n, n.kids[n.kids.size() - 2], n.kids.back());
        return true;
      case NodeKind::while_:
        braces(a, n, n.kids[1], n.kids[2]);
        return true;
      case NodeKind::do_: return fail("do ... while has no WGSL form shadebook writes (write a for or while loop)", n.b);
      case NodeKind::switch_: return fail("switch has no WGSL form shadebook writes (WGSL's cases do not fall through; write an if)", n.b);
      case NodeKind::return_: return return_(a, n);
      case NodeKind::expression: {
        const Node& e = a.at(n.kids[0]);
        if (e.kind == NodeKind::assign && e.replace && e.text.rfind("if (", 0) == 0) return templ(n, kid(0));  // its ';'s are inside
        const bool statement = e.kind == NodeKind::assign || e.kind == NodeKind::unary || e.kind == NodeKind::postfix ||
                               e.kind == NodeKind::call;
        if (!statement) a.at(n.kids[0]).before = "_ = " + a.at(n.kids[0]).before;  // a value computed and dropped
        return true;
      }
      case NodeKind::macro: return macro(a, n);
      default: return true;
    }
  }

  std::string reserved_why(std::string_view now) const override {
    if (!wgsl::reserved(now)) return "";
    return "'" + std::string(now) + "' is a keyword, reserved word or built-in function of WGSL and cannot name a variable there";
  }

  std::optional<std::string> untyped(const Piece& p, const syntax::Unit& u, const syntax::Declaration& d,
                                     Translator& t) override {
    const std::size_t at = u.tokens[d.first_token].offset;
    switch (d.kind) {
      case syntax::DeclKind::precision: return "";  // WGSL's f32 is 32-bit everywhere
      case syntax::DeclKind::directive:
        if (d.keyword == "extension" || d.keyword == "version" || d.keyword == "pragma") return "";
        t.error(p, at, "", "the directive '#" + d.keyword + "' has no WGSL form (WGSL has no preprocessor)");
        return "";
      case syntax::DeclKind::block:
        t.error(p, at, d.name.empty() ? "interface block" : d.name,
                "a GLSL interface block (uniform or buffer block) has no WGSL form in shadebook's export: WGSL's uniform "
                "and storage buffers are the shader's own bindings; declare one of these fields in your shader and call the "
                "functions with them");
        return "";
      case syntax::DeclKind::macro:
        if (d.keyword != "define") {
          macros_.erase(d.name);
          return "";
        }
        if (t.g.function_macros.count(d.name)) {
          t.error(p, at, "#define " + d.name,
                  "a function-like macro has no WGSL form (WGSL has no preprocessor): write it as a function");
          return "";
        }
        macros_[d.name] = t.g.macros.count(d.name) ? t.g.macros[d.name] : "";
        return std::nullopt;
      case syntax::DeclKind::variable: {
        const std::string w(u.tokens[d.first_token].text(u.text));
        static const std::set<std::string> storage = {"uniform", "in", "out", "inout", "buffer", "shared", "attribute",
                                                      "varying", "layout", "flat", "smooth", "noperspective", "centroid",
                                                      "invariant", "coherent", "volatile", "restrict", "readonly", "writeonly"};
        if (storage.count(w)) {
          t.error(p, at, d.name, "a GLSL '" + w + "' variable has no WGSL form in an exported library (WGSL's bindings "
                                 "and stage inputs are the shader's own)");
          return "";
        }
        return std::nullopt;
      }
      default: return std::nullopt;
    }
  }

  // WGSL has no preprocessor: the conditionals are decided here, with the -D definitions and the
  // macros the exported text defines before them; a test of what only GLSL defines is an error.
  std::optional<std::string> conditional(const Piece& p, Translator& t) override {
    const std::vector<syntax::Token> toks = syntax::tokenize(p.text);
    std::size_t di = 0;
    while (di < toks.size() && toks[di].kind != syntax::TokenKind::directive) ++di;
    if (di == toks.size()) return "";
    const syntax::DirectiveText dt = syntax::directive_text(p.text, toks[di]);
    const std::size_t at = toks[di].offset;
    auto eval = [&](bool& ok) -> bool {
      std::string why;
      long v = 0;
      if (dt.keyword == "ifdef" || dt.keyword == "ifndef") {
        std::string name = dt.rest;
        while (!name.empty() && (name.back() == ' ' || name.back() == '\t')) name.pop_back();
        while (!name.empty() && (name.front() == ' ' || name.front() == '\t')) name.erase(0, 1);
        const bool def = macros_.count(name) > 0;
        return dt.keyword == "ifdef" ? def : !def;
      }
      if (!evaluate(dt.rest, v, why)) {
        t.error(p, at, "", "the conditional '#" + dt.keyword + " " + dt.rest + "' " + why);
        ok = false;
        return false;
      }
      return v != 0;
    };
    bool ok = true;
    if (dt.keyword == "if" || dt.keyword == "ifdef" || dt.keyword == "ifndef") {
      const bool outer = !skipping();
      const bool v = outer ? eval(ok) : false;
      conds_.push_back({v, v});
    } else if (dt.keyword == "elif") {
      if (conds_.empty()) return "";
      Cond& c = conds_.back();
      conds_.pop_back();
      const bool outer = !skipping();
      bool v = false;
      if (outer && !c.taken) v = eval(ok);
      conds_.push_back({v, c.taken || v});
    } else if (dt.keyword == "else") {
      if (conds_.empty()) return "";
      Cond c = conds_.back();
      conds_.back() = {!c.taken, true};
    } else if (dt.keyword == "endif") {
      if (!conds_.empty()) conds_.pop_back();
    }
    return "";
  }

  std::string header(const Piece& p) override {
    // The file's header lines, for a WGSL reader: use: lines as WGSL signatures, requires: says
    // WGSL, targets: (GLSL's versions) left out.
    const syntax::Header h = syntax::header(p.text);
    if (h.begin == h.end) return p.text;
    std::string out;
    std::size_t first_nl = p.text.find('\n');
    out += p.text.substr(0, first_nl + 1);
    std::size_t at = first_nl + 1;
    for (const auto& e : h.entries) {
      if (e.begin < at) continue;
      out += p.text.substr(at, e.begin - at);
      std::string lines = p.text.substr(e.begin, e.end - e.begin);
      at = e.end;
      if (e.key == "targets") continue;
      if (e.key == "requires") {
        out += lines.substr(0, lines.find("requires:")) + "requires: WGSL (shadebook export's translation of the GLSL)\n";
        continue;
      }
      if (e.key == "use") {
        out += use_line(lines);
        continue;
      }
      out += lines;
    }
    out += p.text.substr(at);
    return out;
  }

 private:
  struct Cond {
    bool active, taken;
  };
  std::vector<Cond> conds_;
  std::map<std::string, std::string> macros_;  // defined where the text is: name -> replacement
  std::set<int> renamed_in_;

  // "float sb_f(vec3 a, out float b)" -> "fn sb_f(a: vec3f, b: ptr<function, f32>) -> f32", each
  // prototype of a use: line; what is not one stays as written.
  static std::string use_line(const std::string& lines) {
    const std::vector<syntax::Token> toks = syntax::tokenize(lines);
    std::string out;
    std::size_t pos = 0;
    auto ident = [&](std::size_t i) { return i < toks.size() && toks[i].kind == syntax::TokenKind::identifier; };
    auto text = [&](std::size_t i) { return std::string(toks[i].text(lines)); };
    auto is = [&](std::size_t i, char c) { return i < toks.size() && toks[i].is(lines, c); };
    auto type_of = [](const std::string& s) -> std::string {
      if (auto t = glsl_type(s)) return t->kind == Ty::void_ ? "void" : wgsl_name(*t);
      return s;  // a struct
    };
    for (std::size_t i = 0; i + 2 < toks.size(); ++i) {
      if (!ident(i) || !ident(i + 1) || !is(i + 2, '(')) continue;
      const std::string ret = text(i), name = text(i + 1);
      if (!glsl_type(ret) && ret.rfind("sb_", 0) != 0) continue;
      std::size_t j = i + 3;
      std::vector<std::string> params;
      bool ok = true;
      while (j < toks.size() && !is(j, ')')) {
        std::string dir;
        std::vector<std::string> words;
        while (j < toks.size() && !is(j, ',') && !is(j, ')')) {
          if (ident(j)) words.push_back(text(j));
          else if (is(j, '[')) {
            ok = false;
          }
          ++j;
        }
        if (is(j, ',')) ++j;
        std::string type, pname;
        for (const auto& w : words) {
          if (w == "in" || w == "const" || w == "highp" || w == "mediump" || w == "lowp") continue;
          if (w == "out" || w == "inout") dir = w;
          else if (type.empty()) type = w;
          else pname = w;
        }
        if (type.empty() || pname.empty()) ok = false;
        std::string t = type_of(type);
        params.push_back(pname + ": " + (dir.empty() ? t : "ptr<function, " + t + ">"));
      }
      if (!ok || j >= toks.size()) continue;
      std::string sig = "fn " + name + "(";
      for (std::size_t k = 0; k < params.size(); ++k) sig += (k ? ", " : "") + params[k];
      sig += ")";
      if (ret != "void") sig += " -> " + type_of(ret);
      out += lines.substr(pos, toks[i].offset - pos) + sig;
      pos = toks[j].offset + 1;
      i = j;
    }
    return out + lines.substr(pos);
  }

  // A #if expression: integers, defined, ! ~ - + * / % + - << >> < > <= >= == != & ^ | && ||, ( ).
  bool evaluate(const std::string& text, long& v, std::string& why) {
    std::vector<Lex> lx;
    {
      const std::vector<syntax::Token> toks = syntax::tokenize(text);
      lx = lex(text, toks, 0, toks.size());
    }
    std::size_t i = 0;
    int depth = 0;
    std::function<bool(int, long&, bool)> expr;
    std::function<bool(long&, bool)> unary = [&](long& r, bool live) -> bool {
      const Lex& l = lx[i];
      if (l.kind == Lex::op && (l.text == "!" || l.text == "-" || l.text == "+" || l.text == "~")) {
        ++i;
        if (!unary(r, live)) return false;
        r = l.text == "!" ? !r : l.text == "-" ? -r : l.text == "~" ? ~r : r;
        return true;
      }
      if (l.kind == Lex::op && l.text == "(") {
        ++i;
        if (!expr(0, r, live)) return false;
        if (lx[i].text != ")") return why = "has an unclosed '('", false;
        ++i;
        return true;
      }
      if (l.kind == Lex::number) {
        ++i;
        char* end = nullptr;
        r = std::strtol(l.text.c_str(), &end, 0);
        if (end && (*end == 'u' || *end == 'U')) ++end;
        if (!end || *end) return why = "has '" + l.text + "', not an integer", false;
        return true;
      }
      if (l.kind == Lex::ident && l.text == "defined") {
        ++i;
        bool paren = lx[i].text == "(";
        if (paren) ++i;
        if (lx[i].kind != Lex::ident) return why = "has 'defined' without a name", false;
        const std::string name = lx[i++].text;
        if (paren) {
          if (lx[i].text != ")") return why = "has an unclosed 'defined('", false;
          ++i;
        }
        r = macros_.count(name) ? 1 : 0;
        return true;
      }
      if (l.kind == Lex::ident) {
        ++i;
        if (glsl_only_name(l.text)) {
          if (!live) return r = 0, true;
          return why = "tests '" + l.text + "', which only GLSL defines: it has no WGSL meaning", false;
        }
        auto it = macros_.find(l.text);
        if (it == macros_.end()) return r = 0, true;  // as the C preprocessor: an undefined name is 0
        if (++depth > 32) return why = "expands " + l.text + " without end", false;
        std::string inner_why;
        const bool ok = evaluate(it->second, r, inner_why);
        --depth;
        if (!ok) return why = "uses " + l.text + ", whose value " + inner_why, false;
        return true;
      }
      return why = "has '" + l.text + "' where a value belongs", false;
    };
    static const std::vector<std::vector<std::string>> levels = {{"||"}, {"&&"}, {"|"}, {"^"}, {"&"}, {"==", "!="},
                                                                 {"<", ">", "<=", ">="}, {"<<", ">>"}, {"+", "-"}, {"*", "/", "%"}};
    expr = [&](int level, long& r, bool live) -> bool {
      if (level >= static_cast<int>(levels.size())) return unary(r, live);
      if (!expr(level + 1, r, live)) return false;
      for (;;) {
        const Lex& l = lx[i];
        const auto& ops = levels[static_cast<std::size_t>(level)];
        if (l.kind != Lex::op || std::find(ops.begin(), ops.end(), l.text) == ops.end()) return true;
        const std::string op = l.text;
        ++i;
        long y = 0;
        // && and || decide without their right operand as the preprocessor does.
        const bool right_live = live && !(op == "&&" && !r) && !(op == "||" && r);
        if (!expr(level + 1, y, right_live)) return false;
        if ((op == "/" || op == "%") && y == 0) {
          if (right_live) return why = "divides by zero", false;
          y = 1;
        }
        r = op == "||" ? (r || y) : op == "&&" ? (r && y) : op == "|" ? (r | y) : op == "^" ? (r ^ y) : op == "&" ? (r & y)
            : op == "==" ? r == y : op == "!=" ? r != y : op == "<" ? r < y : op == ">" ? r > y : op == "<=" ? r <= y
            : op == ">=" ? r >= y : op == "<<" ? (r << y) : op == ">>" ? (r >> y) : op == "+" ? r + y : op == "-" ? r - y
            : op == "*" ? r * y : op == "/" ? r / y : r % y;
      }
    };
    if (lx.size() == 1) return why = "is empty", false;
    if (!expr(0, v, true)) return false;
    if (lx[i].kind != Lex::end) return why = "has '" + lx[i].text + "' after its expression", false;
    return true;
  }

  bool literal(Node& n) {
    const std::string& s = n.op;
    if (n.ty.base == Base::double_) return fail("the double literal " + s + " has no WGSL form (WGSL has no 64-bit floats)", n.b);
    if (!is_float_literal(s) && s.size() > 1 && s[0] == '0' && s[1] != 'x' && s[1] != 'X' && s != "0u" && s != "0U")
      return fail("the octal literal " + s + " has no WGSL form (write it in decimal or hex)", n.b);
    if (is_float_literal(s) && (s.back() == 'F')) replace(n, s.substr(0, s.size() - 1) + "f");
    return true;
  }

  // Makes kid `k` of the type `to` where GLSL converts it implicitly (WGSL never does): a literal
  // is written as one of that type, anything else through WGSL's conversion.
  void convert(Ast& a, int k, const Ty& to) {
    Node& n = a.at(k);
    if (!n.ty.numeric() || !to.numeric() || n.ty.base == to.base) return;
    if (n.kind == NodeKind::literal && !n.replace && to.base == Base::float_ && n.ty.kind == Ty::scalar) {
      std::string s = n.op;
      if (s.back() == 'u' || s.back() == 'U') s.pop_back();
      if (s.size() < 2 || (s[1] != 'x' && s[1] != 'X')) {
        replace(n, s + ".0");
        n.ty.base = Base::float_;
        return;
      }
    }
    if (n.kind == NodeKind::literal && !n.replace && to.base == Base::uint_ && n.ty.base == Base::int_ && n.op[0] != '-') {
      replace(n, n.op + "u");
      n.ty.base = Base::uint_;
      return;
    }
    Ty t = n.ty;
    t.base = to.base;
    n.before = wgsl_name(t) + "(" + n.before;
    n.after += ")";
    n.ty.base = to.base;
  }
  // Splats a scalar kid to the vector `to` (WGSL's built-ins take one type for all).
  void splat(Ast& a, int k, const Ty& to) {
    Node& n = a.at(k);
    if (n.ty.kind != Ty::scalar || to.kind != Ty::vector) return;
    convert(a, k, to);
    n.before = wgsl_name(to) + "(" + n.before;
    n.after += ")";
  }

  bool assign(Ast& a, Node& n) {
    if (!n.stmt) return fail("an assignment inside an expression has no WGSL form (WGSL's assignment is a statement)", n.name_e);
    const Node& lhs = a.at(n.kids[0]);
    if (lhs.kind == NodeKind::swizzle && lhs.op.size() > 1) {
      // WGSL assigns no swizzle of several components: v.xyz = e is v = vec4f(e, v.w) (the
      // swizzle's first or last components, in order; anything else is an error).
      const Node& base = a.at(lhs.kids[0]);
      const std::string letters = xyzw_swizzle(lhs.op).empty() ? lhs.op : xyzw_swizzle(lhs.op);
      std::string idx;
      for (char c : letters) idx += static_cast<char>('0' + (std::strchr("xyzw", c) ? std::strchr("xyzw", c) - "xyzw" : std::strchr("rgba", c) - "rgba"));
      const int size = base.ty.n, k = static_cast<int>(idx.size());
      const std::string all = "0123";
      const bool head = idx == all.substr(0, static_cast<std::size_t>(k)), tail = idx == all.substr(static_cast<std::size_t>(size - k), static_cast<std::size_t>(k));
      if (!base.pure || (!head && !tail) || base.ty.kind != Ty::vector)
        return fail("an assignment to the swizzle ." + lhs.op + " has no WGSL form here (WGSL assigns whole vectors or one "
                    "component)", n.b);
      if (n.op != "=") {
        if (a.at(n.kids[1]).ty.kind == Ty::scalar) convert(a, n.kids[1], lhs.ty);
      } else {
        convert(a, n.kids[1], lhs.ty);
      }
      const std::string v = Translator::emit(a, lhs.kids[0]);
      const std::string value = n.op == "=" ? kid(1) : v + "." + lhs.op + " " + n.op.substr(0, n.op.size() - 1) + " (" + kid(1) + ")";
      const std::string rest = head ? std::string("xyzw").substr(static_cast<std::size_t>(k), static_cast<std::size_t>(size - k))
                                    : std::string("xyzw").substr(0, static_cast<std::size_t>(size - k));
      const std::string ctor = wgsl_name(base.ty) + "(" + (head ? value + ", " + v + "." + rest : v + "." + rest + ", " + value) + ")";
      return templ(n, v + " = " + ctor);
    }
    if (n.op == "=" || lhs.ty.kind == Ty::scalar || a.at(n.kids[1]).ty.kind == Ty::scalar) convert(a, n.kids[1], lhs.ty);
    // The unsafe ?: of "x = c ? a : b;" as an if.
    const int r = strip_parens(a, n.kids[1]);
    if (n.op == "=" && a.at(r).kind == NodeKind::ternary && !select_ok(a, r)) {
      const std::string target = Translator::emit(a, n.kids[0]);
      const std::string ind = statement_indent(a.src, n.b);
      replace(n, branches(a, r, ind, [&](int e) { return target + " = " + Translator::emit(a, e); }));
    }
    return true;
  }

  bool select_ok(const Ast& a, int k) const { return safe(a, a.at(k).kids[1]) && safe(a, a.at(k).kids[2]); }

  // "if (c) {\n<ind>    S(a);\n<ind>} else {\n<ind>    S(b);\n<ind>}" for the ?: at k, a nested
  // unsafe ?: in a branch an if of its own. S gives a branch's statement without its ';'.
  template <class S>
  std::string branches(const Ast& a, int k, const std::string& ind, S stmt) {
    const Node& t = a.at(k);
    if (ind == "\x04") {  // a statement that shares its line: the if on that line too
      auto branch = [&](int e) {
        const int inner = strip_parens(a, e);
        if (a.at(inner).kind == NodeKind::ternary && !select_ok(a, inner)) return branches(a, inner, ind, stmt);
        return stmt(inner) + ";";
      };
      return "if (" + Translator::emit(a, t.kids[0]) + ") { " + branch(t.kids[1]) + " } else { " + branch(t.kids[2]) + " }";
    }
    auto branch = [&](int e) {
      const int inner = strip_parens(a, e);
      if (a.at(inner).kind == NodeKind::ternary && !select_ok(a, inner)) return ind + "    " + branches(a, inner, ind + "    ", stmt);
      return ind + "    " + stmt(inner) + ";";
    };
    return "if (" + Translator::emit(a, t.kids[0]) + ") {\n" + branch(t.kids[1]) + "\n" + ind + "} else {\n" +
           branch(t.kids[2]) + "\n" + ind + "}";
  }

  bool ternary(Ast& a, Node& n) {
    const Ty t = n.ty;
    convert(a, n.kids[1], t);
    convert(a, n.kids[2], t);
    // select(f, t, cond) evaluates both: only where both are safe. An unsafe one is written as an
    // if by its statement (return, a declaration's initializer, an assignment), or is an error.
    if (select_ok(a, static_cast<int>(&n - a.nodes.data()))) {
      // An argument needs no parentheses of its own: "c ? (d ? x : y) : z" -> select(z, select(y, x, d), c).
      for (int i : {0, 1, 2})
        if (a.at(n.kids[static_cast<std::size_t>(i)]).kind == NodeKind::paren && !a.at(n.kids[static_cast<std::size_t>(i)]).replace)
          templ(a.at(n.kids[static_cast<std::size_t>(i)]), kid(0));
      return templ(n, "select(" + kid(2) + ", " + kid(1) + ", " + kid(0) + ")");
    }
    n.op = "?unsafe";
    return true;
  }

  // An unsafe ?: left inside an expression (its statement did not take it): an error.
  bool unsafe_inside(const Ast& a, int k, std::size_t& at) const {
    const Node& n = a.at(k);
    if (n.replace && n.text.find('\x01') == std::string::npos) return false;
    if (n.kind == NodeKind::ternary && n.op == "?unsafe") {
      at = n.name_e;
      return true;
    }
    for (int c : n.kids)
      if (unsafe_inside(a, c, at)) return true;
    return false;
  }
  bool no_unsafe(const Ast& a, int k) {
    std::size_t at = 0;
    if (unsafe_inside(a, k, at))
      return fail("this '?:' has an operand with a call or a built-in outside its domain, which WGSL's select() would "
                  "evaluate whatever the condition: shadebook writes it as an if only as a whole return value, initializer "
                  "or assigned value; write an if",
                  at);
    return true;
  }

  bool binary(Ast& a, Node& n) {
    const std::string& op = n.op;
    const Ty ta = a.at(n.kids[0]).ty, tb = a.at(n.kids[1]).ty;
    if (op == "^^") return templ(n, "(" + kid(0) + " != " + kid(1) + ")");  // WGSL has no ^^
    if (op == "&&" || op == "||") return true;
    if (op == "<<" || op == ">>") {
      Ty u = tb;
      u.base = Base::uint_;
      convert(a, n.kids[1], u);  // WGSL shifts by a u32
      return true;
    }
    if (ta.numeric() && tb.numeric() && ta.base != tb.base) {
      const Base b = promote(ta.base, tb.base);
      Ty x = ta, y = tb;
      x.base = y.base = b;
      convert(a, n.kids[0], x);
      convert(a, n.kids[1], y);
    }
    if (op == "==" || op == "!=") {
      if (ta.kind == Ty::structure || tb.kind == Ty::structure)
        return fail("'" + op + "' of structs has no WGSL form (WGSL compares no structs); compare the fields", n.name_e);
      if (ta.kind == Ty::matrix && (!a.at(n.kids[0]).pure || !a.at(n.kids[1]).pure))
        return fail("'" + op + "' of matrices with a side effect has no WGSL form here", n.name_e);
      if (std::string t = whole_compare(a, n); !t.empty()) templ(n, t);
      return true;
    }
    if (op == "/" && ta.kind == Ty::matrix) return fail("a matrix divided by a scalar has no WGSL form (multiply by its inverse)", n.name_e);
    if ((op == "+" || op == "-") && ((ta.kind == Ty::matrix) != (tb.kind == Ty::matrix)))
      return fail("'" + op + "' of a matrix and a scalar has no WGSL form", n.name_e);
    return true;
  }

  bool constructor(Ast& a, int self) {
    Node& n = a.at(self);
    const Ty t = n.ty;
    const std::string wn = wgsl_name(t);
    if (wn.empty()) return fail("the GLSL type " + glsl_name(t) + " has no WGSL form (WGSL has no 64-bit floats)", n.b);
    if (t.array()) return rename_callee(a, self, wn);
    if (t.kind == Ty::structure) return true;
    const std::size_t count = n.kids.size();
    const Ty a0 = a.at(n.kids[0]).ty;
    const std::string xyzw = "xyzw";
    if (t.kind == Ty::scalar) {
      if (a0.kind == Ty::vector) return templ(n, wn + "(" + K(a, n, 0) + ".x)");  // float(v): its first component
      if (a0.kind == Ty::matrix) return templ(n, wn + "(" + K(a, n, 0) + "[0].x)");
      return rename_callee(a, self, wn);
    }
    if (t.kind == Ty::vector) {
      if (count == 1 && a0.kind == Ty::scalar) {
        Ty s = t;
        s.kind = Ty::scalar;
        convert(a, n.kids[0], s);
        return rename_callee(a, self, wn);  // WGSL's vecN(s) splats
      }
      if (count == 1 && a0.kind == Ty::vector && a0.n > t.n) {
        const std::string sw = xyzw.substr(0, static_cast<std::size_t>(t.n));
        if (a0.base == t.base) return templ(n, K(a, n, 0) + "." + sw);
        return templ(n, wn + "(" + K(a, n, 0) + "." + sw + ")");
      }
      if (count == 1 && a0.kind == Ty::matrix) return fail(glsl_name(t) + "(" + glsl_name(a0) + ") has no WGSL form here", n.b);
      int total = 0;
      for (int x : n.kids) total += a.at(x).ty.components();
      for (std::size_t i = 0; i < count && count > 1; ++i) convert(a, n.kids[i], t);
      if (total > t.n) {
        // GLSL drops the last argument's extra components; WGSL wants exactly n.
        const int extra = total - t.n;
        const Ty last = a.at(n.kids.back()).ty;
        a.at(n.kids.back()).after += "." + xyzw.substr(0, static_cast<std::size_t>(last.n - extra));
        if (!a.at(n.kids.back()).primary) {
          a.at(n.kids.back()).before = "(" + a.at(n.kids.back()).before;
          a.at(n.kids.back()).after = ")" + a.at(n.kids.back()).after;
        }
      }
      return rename_callee(a, self, wn);
    }
    // Matrices: WGSL's matCxRf takes its columns or every element, nothing else.
    if (count == 1 && a0.kind == Ty::scalar) {
      if (!a.at(n.kids[0]).pure) return fail(glsl_name(t) + "(s) with a side effect in s has no WGSL form here", n.b);
      convert(a, n.kids[0], scalar_ty(Base::float_));
      std::string s = wn + "(";
      for (int c = 0; c < t.n; ++c)
        for (int r = 0; r < t.m; ++r) s += std::string(c || r ? ", " : "") + (c == r ? K(a, n, 0) : "0.0");
      return templ(n, s + ")");
    }
    if (count == 1 && a0.kind == Ty::matrix) {
      if (a0.n == t.n && a0.m == t.m) return rename_callee(a, self, wn);
      if (!a.at(n.kids[0]).pure) return fail(glsl_name(t) + "(" + glsl_name(a0) + ") with a side effect has no WGSL form here", n.b);
      // Column by column: the argument where it has elements, the identity's elsewhere.
      std::string s = wn + "(";
      for (int c = 0; c < t.n; ++c) {
        std::string col;
        if (c < a0.n && a0.m >= t.m) {
          col = K(a, n, 0) + "[" + std::to_string(c) + "]" + (a0.m > t.m ? "." + xyzw.substr(0, static_cast<std::size_t>(t.m)) : "");
        } else {
          col = "vec" + std::to_string(t.m) + "f(";
          for (int r = 0; r < t.m; ++r) {
            col += r ? ", " : "";
            if (c < a0.n && r < a0.m) col += K(a, n, 0) + "[" + std::to_string(c) + "]." + xyzw[static_cast<std::size_t>(r)];
            else col += c == r ? "1.0" : "0.0";
          }
          col += ")";
        }
        s += (c ? ", " : "") + col;
      }
      return templ(n, s + ")");
    }
    bool scalars = true, columns = true;
    for (int x : n.kids) {
      const Ty& at = a.at(x).ty;
      if (at.kind == Ty::matrix) return fail("a matrix among several arguments of " + glsl_name(t) + "(...) has no WGSL form here", a.at(x).b);
      scalars = scalars && at.kind == Ty::scalar;
      columns = columns && at.kind == Ty::vector && at.n == t.m;
    }
    if (!scalars && !columns)
      return fail(glsl_name(t) + "(...) of vectors and scalars mixed has no WGSL form (WGSL takes whole columns or every element)", n.b);
    for (int x : n.kids) convert(a, x, scalar_ty(Base::float_));
    return rename_callee(a, self, wn);
  }

  bool builtin(Ast& a, int self) {
    Node& n = a.at(self);
    const Builtin* bi = n.builtin;
    const std::string& name = n.op;
    if (std::string(bi->wgsl).empty()) {
      const std::string why = name == "isnan" || name == "isinf"
                                  ? " (WGSL's floating point may assume there is no NaN or infinity, so no test of one means anything)"
                              : name == "modf" || name == "frexp" ? " (WGSL's returns a struct, GLSL's writes an out parameter)"
                                                                  : " (WGSL has no such built-in)";
      return fail("the GLSL built-in " + name + "() has no WGSL form" + why, n.b);
    }
    const Ty r = n.ty;
    if (name == "mix" && a.at(n.kids[2]).ty.base == Base::bool_) return templ(n, "select(" + kid(0) + ", " + kid(1) + ", " + kid(2) + ")");
    // Every argument of the result's base type, and a scalar where the others are vectors splat.
    if (bi->rule == Rule::same) {
      for (std::size_t i = 0; i < n.kids.size(); ++i) {
        const bool scalar_ok = (name == "mix" || name == "refract") && i == 2;
        if (name == "ldexp" && i == 1) continue;
        Ty want = r;
        if (scalar_ok || a.at(n.kids[i]).ty.kind != Ty::scalar) want.kind = a.at(n.kids[i]).ty.kind, want.n = a.at(n.kids[i]).ty.n;
        convert(a, n.kids[i], want);
        if (!scalar_ok && name != "mod") splat(a, n.kids[i], r);
      }
    } else if (bi->rule == Rule::scalar || bi->rule == Rule::vec3 || bi->rule == Rule::bvec) {
      if (n.kids.size() == 2) {
        const Ty ta = a.at(n.kids[0]).ty, tb = a.at(n.kids[1]).ty;
        if (ta.numeric() && tb.numeric() && ta.base != tb.base) {
          Ty x = ta, y = tb;
          x.base = y.base = promote(ta.base, tb.base);
          convert(a, n.kids[0], x);
          convert(a, n.kids[1], y);
        }
      }
    }
    if (name == "atan" && n.kids.size() == 2) return rename_callee(a, self, "atan2");
    if (name == "mod") {
      // GLSL's mod is x - y * floor(x / y); WGSL's % truncates (another sign for negative x / y).
      for (int x : n.kids)
        if (!a.at(x).pure) return fail("mod() of an expression with a side effect has no WGSL form here", n.b);
      return templ(n, "(" + K(a, n, 0) + " - " + K(a, n, 1) + " * floor(" + K(a, n, 0) + " / " + K(a, n, 1) + "))");
    }
    const std::string w = bi->wgsl;
    if (w == "bitcast") return templ(n, "bitcast<" + wgsl_name(r) + ">(" + kid(0) + ")");
    if (w == "<" || w == "<=" || w == ">" || w == ">=" || w == "==" || w == "!=")
      return templ(n, "(" + K(a, n, 0) + " " + w + " " + K(a, n, 1) + ")");
    if (w == "!") return templ(n, "(!" + K(a, n, 0) + ")");
    return rename_callee(a, self, w);
  }

  bool call(Ast& a, Node& n) {
    const int self = static_cast<int>(&n - a.nodes.data());
    // GLSL converts an in argument to its parameter's type; an out one is passed as a pointer.
    for (std::size_t i = 0; i < n.kids.size(); ++i) {
      if (n.fn->dirs[i] == "in") {
        convert(a, n.kids[i], n.fn->params[i]);
        continue;
      }
      Node& arg = a.at(n.kids[i]);
      if (arg.kind == NodeKind::swizzle)
        return fail("argument " + std::to_string(i + 1) + " of " + n.op + " is " + n.fn->dirs[i] + " and a swizzle, which WGSL "
                    "cannot point to; pass a variable", arg.b);
      if (arg.kind == NodeKind::name && arg.before == "*") arg.before.clear();  // already a pointer
      else arg.before = "&" + arg.before;
    }
    // The overload's own name (WGSL has no overloading).
    const FnSig& f = *n.fn;
    return rename_callee(a, self, wgsl_function_name(tr->selection(), f.name, glsl_name(f.ret), f.params.size()));
  }

  bool param(Ast& a, Node& n) {
    if (n.op.empty()) return fail("an unnamed parameter has no WGSL form (WGSL names every parameter)", n.b);
    const Symbol& s = a.symbols[static_cast<std::size_t>(n.sym)];
    const std::string t = wgsl_name(n.ty);
    if (t.empty()) return fail("the parameter " + n.op + "'s type " + glsl_name(n.ty) + " has no WGSL form", n.b);
    if (s.dir != "in") return templ(n, n.op + ": ptr<function, " + t + ">");
    // WGSL's parameters are values: a written one is copied into a local of its name.
    if (s.written) {
      renamed_in_.insert(n.sym);
      return templ(n, n.op + "_in: " + t);
    }
    return templ(n, n.op + ": " + t);
  }

  bool member(Ast& a, Node& n) {
    // "vec3 a, b;" -> "a: vec3f,\n    b: vec3f,"
    std::string s;
    const std::string ind = indent_at(a.src, n.b);
    for (int k : n.kids) {
      const Node& d = a.at(k);
      if (d.kind != NodeKind::declarator) continue;
      const std::string t = wgsl_name(d.ty);
      if (t.empty()) return fail("the field " + d.op + "'s type " + glsl_name(d.ty) + " has no WGSL form", d.b);
      s += (s.empty() ? "" : "\n" + ind) + d.op + ": " + t + ",";
    }
    replace(n, s);
    return true;
  }

  bool function(Ast& a, Node& n) {
    // [precision] type name ( params ) body -> fn name(params) -> type body; a prototype: nothing.
    int ret = -1, close = -1, body = -1;
    for (int k : n.kids) {
      const Node& c = a.at(k);
      if (c.kind == NodeKind::type && ret < 0) ret = k;
      if (c.kind == NodeKind::leaf && c.op == ")") close = k;
      if (c.kind == NodeKind::block) body = k;
      if (c.kind == NodeKind::leaf && c.op == ";") {
        replace(n, "");  // WGSL declares in any order: no prototypes
        return true;
      }
    }
    if (ret < 0 || close < 0) return true;
    const Ty rt = a.at(ret).ty;
    replace(a.at(ret), "fn");
    // Its name: the overload's own (WGSL has no overloading).
    std::size_t params = 0;
    int name = -1;
    for (std::size_t i = 0; i < n.kids.size(); ++i) {
      if (a.at(n.kids[i]).kind == NodeKind::param) ++params;
      if (n.kids[i] == ret && i + 1 < n.kids.size()) name = n.kids[i + 1];
    }
    if (name >= 0) {
      const std::string w = wgsl_function_name(tr->selection(), a.at(name).op, glsl_name(rt), params);
      if (w != a.at(name).op) replace(a.at(name), w);
    }
    replace(a.at(close), rt.kind == Ty::void_ ? ")" : ") -> " + wgsl_name(rt));
    if (body >= 0 && !renamed_in_.empty()) {
      // The copies of the written in parameters, first in the body.
      Node& b = a.at(body);
      std::string copies;
      for (int sym : renamed_in_) {
        const std::string& nm = a.symbols[static_cast<std::size_t>(sym)].name;
        copies += "var " + nm + " = " + nm + "_in;";
      }
      if (!b.kids.empty()) {
        Node& first = a.at(b.kids.front());
        const bool own_line = a.src.substr(b.b, first.b - b.b).find('\n') != std::string::npos;
        first.before = copies + (own_line ? "\n" + indent_at(a.src, first.b) : " ") + first.before;
      }
    }
    renamed_in_.clear();
    return no_unsafe(a, static_cast<int>(&n - a.nodes.data()));
  }

  // let for a value never written again, var for the rest: "float x = e, y;" -> "let x: f32 = e; var y: f32;".
  bool declaration(Ast& a, int self) {
    Node& n = a.at(self);
    const bool global = n.op == "global";
    bool is_const = false;
    for (int k : n.kids)
      if (a.at(k).kind == NodeKind::qualifier && a.at(k).op == "const") is_const = true;
    int type = -1;
    for (int k : n.kids)
      if (a.at(k).kind == NodeKind::type) type = k;
    std::vector<int> decls;
    for (int k : n.kids)
      if (a.at(k).kind == NodeKind::declarator) decls.push_back(k);
    auto keyword = [&](const Node& d) -> std::string {
      if (global) return is_const ? "const" : "var<private>";
      if (d.ref < 0 || a.symbols[static_cast<std::size_t>(d.sym)].written) return "var";
      return "let";
    };
    for (std::size_t i = 0; i < decls.size(); ++i) {
      Node& d = a.at(decls[i]);
      const std::string t = wgsl_name(d.ty);
      if (t.empty()) return fail("the type " + glsl_name(d.ty) + " of " + d.op + " has no WGSL form", d.b);
      if (global && d.ref >= 0 && a.at(d.ref).calls)
        return fail("a global initialised by a function call has no WGSL form (WGSL initialises module-scope values with "
                    "constant expressions)", a.at(d.ref).b);
      if (d.ref >= 0) {
        convert(a, d.ref, d.ty);
        const int r = strip_parens(a, d.ref);
        if (!global && a.at(r).kind == NodeKind::ternary && !select_ok(a, r)) {
          // "T x = c ? a : b;" -> "var x: T;\nif (c) { x = a; } else { x = b; }"
          if (decls.size() > 1) return fail("a '?:' that needs an if in a declaration of several names has no WGSL form here", a.at(r).name_e);
          const std::string ind = statement_indent(a.src, n.b);
          replace(n, "var " + d.op + ": " + t + ";" + (ind == "\x04" ? " " : "\n" + ind) +
                         branches(a, r, ind, [&](int e) { return d.op + " = " + Translator::emit(a, e); }));
          return true;
        }
      }
      if (!global && d.ref >= 0 && decls.size() == 1 && a.at(d.ref).pure) {
        // An unsafe ?: inside the initializer: its value first, in a variable of its own set by an
        // if ("var ks_branch: f32;\nif (c) { ks_branch = a; } else { ks_branch = b; }").
        std::size_t at = 0;
        if (unsafe_inside(a, d.ref, at)) {
          int q = -1;
          for (std::size_t k = 0; k < a.nodes.size() && q < 0; ++k)
            if (a.nodes[k].kind == NodeKind::ternary && a.nodes[k].op == "?unsafe" && a.nodes[k].name_e == at) q = static_cast<int>(k);
          const std::string tmp = d.op + "_branch";
          const std::string ind = statement_indent(a.src, n.b);
          const std::string sep = ind == "\x04" ? " " : "\n" + ind;
          const std::string tt = wgsl_name(a.at(q).ty);
          a.at(self).before = "var " + tmp + ": " + tt + ";" + sep +
                              branches(a, q, ind, [&](int e) { return tmp + " = " + Translator::emit(a, e); }) + sep;
          replace(a.at(q), tmp);
          a.at(q).op = "?";
          a.at(q).primary = true;
        }
      }
      if (d.ref >= 0 && !no_unsafe(a, d.ref)) return false;
      replace(d, d.op + ": " + t);
      if (i == 0) {
        replace(a.at(type), keyword(d));
      } else {
        // the ',' before it
        for (std::size_t k = 0; k + 1 < n.kids.size(); ++k)
          if (n.kids[k + 1] == decls[i]) replace(a.at(n.kids[k]), "; " + keyword(d));
      }
    }
    return true;
  }

  bool return_(Ast& a, Node& n) {
    if (n.kids.empty()) return true;
    convert(a, n.kids[0], n.ty);
    const int r = strip_parens(a, n.kids[0]);
    if (a.at(r).kind == NodeKind::ternary && !select_ok(a, r)) {
      // "return c ? a : b;" -> "if (c) { return a; } else { return b; }"
      const std::string ind = statement_indent(a.src, n.b);
      replace(n, branches(a, r, ind, [&](int e) { return "return " + Translator::emit(a, e); }));
    }
    return true;
  }

  // WGSL's if, for and while take a block: a lone statement gets braces, on its own lines when
  // it was on a line of its own.
  void braces(Ast& a, const Node& owner, int before, int body) {
    Node& b = a.at(body);
    if (b.kind == NodeKind::block) return;
    Node& lead = a.at(before);
    const bool own_line = a.src.substr(lead.e, b.b - lead.e).find('\n') != std::string::npos;
    replace(lead, lead.op + " {");
    b.after += own_line ? "\n" + indent_at(a.src, owner.b) + "}" : " }";
  }

  bool macro(Ast& a, Node& n) {
    // "#define NAME value" -> "const NAME: T = value;", the doc comment and a trailing comment kept.
    if (n.kids.empty()) {
      replace(n, "");
      return true;
    }
    const Node& e = a.at(n.kids[0]);
    const std::string t = wgsl_name(e.ty);
    if (t.empty() || e.ty.kind == Ty::structure)
      return fail("its value's type " + glsl_name(e.ty) + " has no WGSL constant", e.b);
    if (e.calls) return fail("its value calls a function, which a WGSL constant cannot", e.b);
    const std::vector<syntax::Token> toks = syntax::tokenize(a.src);
    std::size_t hash = 0;
    for (const auto& tk : toks)
      if (tk.kind == syntax::TokenKind::directive) {
        hash = tk.offset;
        break;
      }
    std::string rest(a.src.substr(e.e));
    std::size_t ws = 0;
    while (ws < rest.size() && (rest[ws] == ' ' || rest[ws] == '\t')) ++ws;
    const std::string trailing = rest.substr(ws);
    const bool comment = trailing.rfind("//", 0) == 0 || trailing.rfind("/*", 0) == 0;
    replace(n, std::string(a.src.substr(0, hash)) + "const " + n.op + ": " + t + " = " + kid(0) + ";" +
                   (comment ? rest : (trailing.empty() ? "" : "\n")));
    return no_unsafe(a, static_cast<int>(&n - a.nodes.data()));
  }
};

}  // namespace

std::unique_ptr<Writer> make_wgsl_writer(const Defines& defines) { return std::make_unique<WgslWriter>(defines); }

}  // namespace translate

std::string wgsl_type_name(std::string_view glsl_type_name) {
  const std::optional<translate::Ty> t = translate::glsl_type(glsl_type_name);
  if (!t) return std::string(glsl_type_name);
  const std::string w = translate::wgsl_name(*t);
  return w.empty() ? std::string(glsl_type_name) : w;
}

std::string wgsl_translate(const Selection& s, const Defines& defines, std::vector<pp::Diagnostic>& errors) {
  auto w = translate::make_wgsl_writer(defines);
  translate::Translator t(s, *w, errors);
  return t.run(false);
}

}  // namespace shadebook::exporter
