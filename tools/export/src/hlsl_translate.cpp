// The GLSL -> HLSL translator of `shadebook export --lang hlsl` (see shadebook/export/hlsl.hpp).
//
// Each piece of the selection is read with a typed parser: a declaration's tokens become a tree of
// nodes with byte spans, each node typed (parameters, locals, struct fields, globals, macros and
// built-in results), and the HLSL text is the piece's own text with only the nodes HLSL spells
// differently rewritten; everything between them (white space, comments, line breaks) is copied.
#include <algorithm>
#include <cstring>
#include <map>
#include <set>

#include "internal.hpp"
#include "shadebook/export/hlsl.hpp"

namespace shadebook::exporter {
namespace {

// --- types ----------------------------------------------------------------------------------------

enum class Base { float_, int_, uint_, bool_, double_ };

struct Ty {
  enum Kind { none, void_, scalar, vector, matrix, structure } kind = none;
  Base base = Base::float_;
  int n = 1;         // vector size; matrix columns
  int m = 1;         // matrix rows
  std::string name;  // struct
  std::vector<std::string> dims;  // array dimensions as written ("8", "SB_FF_MAX_LIGHTS"), outermost first
  bool ok() const { return kind != none; }
  bool array() const { return !dims.empty(); }
  bool numeric() const { return !array() && (kind == scalar || kind == vector || kind == matrix) && base != Base::bool_; }
  int components() const { return kind == scalar ? 1 : kind == vector ? n : kind == matrix ? n * m : 0; }
  bool operator==(const Ty& o) const {
    return kind == o.kind && base == o.base && n == o.n && m == o.m && name == o.name && dims == o.dims;
  }
  bool operator!=(const Ty& o) const { return !(*this == o); }
};

Ty scalar_ty(Base b) {
  Ty t;
  t.kind = Ty::scalar;
  t.base = b;
  return t;
}
Ty vec_ty(Base b, int n) {
  if (n == 1) return scalar_ty(b);
  Ty t;
  t.kind = Ty::vector;
  t.base = b;
  t.n = n;
  return t;
}
Ty mat_ty(int c, int r, Base b = Base::float_) {
  Ty t;
  t.kind = Ty::matrix;
  t.base = b;
  t.n = c;
  t.m = r;
  return t;
}
Ty elem(const Ty& t) {  // an array's element
  Ty e = t;
  if (!e.dims.empty()) e.dims.erase(e.dims.begin());
  return e;
}

// GLSL's built-in type names.
std::optional<Ty> glsl_type(std::string_view s) {
  if (s == "void") {
    Ty t;
    t.kind = Ty::void_;
    return t;
  }
  if (s == "float") return scalar_ty(Base::float_);
  if (s == "int") return scalar_ty(Base::int_);
  if (s == "uint") return scalar_ty(Base::uint_);
  if (s == "bool") return scalar_ty(Base::bool_);
  if (s == "double") return scalar_ty(Base::double_);
  auto digit = [](char c) { return c >= '2' && c <= '4'; };
  std::string_view v = s;
  Base b = Base::float_;
  if (!v.empty() && (v[0] == 'i' || v[0] == 'u' || v[0] == 'b' || v[0] == 'd') && v.size() > 1 && (v[1] == 'v' || v[1] == 'm')) {
    b = v[0] == 'i' ? Base::int_ : v[0] == 'u' ? Base::uint_ : v[0] == 'b' ? Base::bool_ : Base::double_;
    v.remove_prefix(1);
  }
  if (v.size() == 4 && v.substr(0, 3) == "vec" && digit(v[3])) return vec_ty(b, v[3] - '0');
  if ((b == Base::float_ || b == Base::double_) && v.substr(0, 3) == "mat") {
    if (v.size() == 4 && digit(v[3])) return mat_ty(v[3] - '0', v[3] - '0', b);
    if (v.size() == 6 && digit(v[3]) && v[4] == 'x' && digit(v[5])) return mat_ty(v[3] - '0', v[5] - '0', b);
  }
  return std::nullopt;
}

std::string base_name(Base b) {
  switch (b) {
    case Base::float_: return "float";
    case Base::int_: return "int";
    case Base::uint_: return "uint";
    case Base::bool_: return "bool";
    case Base::double_: return "double";
  }
  return "float";
}

// The HLSL spelling (arrays excluded): a GLSL matCxR is floatCxR, its columns HLSL's rows.
std::string hlsl_name(const Ty& t) {
  switch (t.kind) {
    case Ty::void_: return "void";
    case Ty::scalar: return base_name(t.base);
    case Ty::vector: return base_name(t.base) + std::to_string(t.n);
    case Ty::matrix: return base_name(t.base) + std::to_string(t.n) + "x" + std::to_string(t.m);
    case Ty::structure: return t.name;
    case Ty::none: break;
  }
  return "?";
}

std::string glsl_name(const Ty& t) {
  std::string s;
  switch (t.kind) {
    case Ty::void_: s = "void"; break;
    case Ty::scalar: s = base_name(t.base); break;
    case Ty::vector:
      s = std::string(t.base == Base::float_ ? "" : t.base == Base::int_ ? "i" : t.base == Base::uint_ ? "u"
                                                 : t.base == Base::bool_ ? "b" : "d") + "vec" + std::to_string(t.n);
      break;
    case Ty::matrix:
      s = std::string(t.base == Base::double_ ? "d" : "") + "mat" +
          (t.n == t.m ? std::to_string(t.n) : std::to_string(t.n) + "x" + std::to_string(t.m));
      break;
    case Ty::structure: s = t.name; break;
    case Ty::none: s = "?"; break;
  }
  for (const auto& d : t.dims) s += "[" + d + "]";
  return s;
}

Base promote(Base a, Base b) {
  if (a == Base::double_ || b == Base::double_) return Base::double_;
  if (a == Base::float_ || b == Base::float_) return Base::float_;
  if (a == Base::uint_ || b == Base::uint_) return Base::uint_;
  return a;
}

// --- lexemes --------------------------------------------------------------------------------------

struct Lex {
  enum Kind { ident, number, op, end } kind = end;
  std::string text;
  std::size_t b = 0, e = 0;  // bytes in the piece
};

// The code tokens of [begin, end) of `text`: comments and preprocessor lines skipped, punctuation
// joined into GLSL's operators.
std::vector<Lex> lex(std::string_view text, const std::vector<syntax::Token>& toks, std::size_t from_tok, std::size_t to_tok) {
  static const char* const ops3[] = {"<<=", ">>="};
  static const char* const ops2[] = {"++", "--", "<<", ">>", "<=", ">=", "==", "!=", "&&", "||", "^^",
                                     "+=", "-=", "*=", "/=", "%=", "&=", "|=", "^="};
  std::vector<Lex> out;
  for (std::size_t i = from_tok; i < to_tok && i < toks.size(); ++i) {
    const auto& t = toks[i];
    if (t.kind == syntax::TokenKind::comment || t.kind == syntax::TokenKind::directive || t.in_directive) continue;
    Lex l;
    l.b = t.offset;
    l.e = t.offset + t.size;
    l.text = std::string(t.text(text));
    if (t.kind == syntax::TokenKind::identifier) l.kind = Lex::ident;
    else if (t.kind == syntax::TokenKind::number) l.kind = Lex::number;
    else {
      l.kind = Lex::op;
      // Join with the punctuation that follows directly.
      auto next_is = [&](std::size_t k, char c) {
        return k < to_tok && k < toks.size() && toks[k].kind == syntax::TokenKind::punct && !toks[k].in_directive &&
               toks[k].offset == toks[k - 1].offset + toks[k - 1].size && toks[k].is(text, c);
      };
      bool joined = false;
      for (const char* o : ops3)
        if (!joined && l.text[0] == o[0] && next_is(i + 1, o[1]) && next_is(i + 2, o[2])) {
          l.text = o;
          l.e += 2;
          i += 2;
          joined = true;
        }
      for (const char* o : ops2)
        if (!joined && l.text[0] == o[0] && next_is(i + 1, o[1])) {
          l.text = o;
          l.e += 1;
          i += 1;
          joined = true;
        }
    }
    out.push_back(std::move(l));
  }
  Lex e;
  e.kind = Lex::end;
  e.b = e.e = out.empty() ? 0 : out.back().e;
  out.push_back(e);
  return out;
}

bool is_float_literal(std::string_view s) {
  if (s.size() > 1 && s[0] == '0' && (s[1] == 'x' || s[1] == 'X')) return false;
  return s.find_first_of(".eEfF") != std::string_view::npos;
}

// --- the tree -------------------------------------------------------------------------------------

struct Node {
  std::size_t b = 0, e = 0;   // bytes of the piece it spans
  std::vector<int> kids;      // in source order, spans inside [b, e)
  bool replace = false;       // emit `text` (with \x01<k> for kid k's emission) instead of the span
  std::string text;
  Ty ty;
  bool pure = true;           // no assignment, increment or call with out parameters inside
  bool lvalue = false;
  bool primary = false;       // needs no parentheses as an operand of a postfix operator
};

// A user function's signature.
struct FnSig {
  std::string name;
  Ty ret;
  std::vector<Ty> params;
  std::vector<std::string> dirs;  // "in", "out", "inout"
};

struct StructInfo {
  std::vector<std::pair<std::string, Ty>> fields;
};

// What every piece may refer to.
struct Globals {
  std::map<std::string, StructInfo> structs;
  std::multimap<std::string, FnSig> functions;
  std::map<std::string, Ty> variables;
  std::map<std::string, std::string> macros;     // object-like: name -> replacement text
  std::set<std::string> function_macros;
  std::map<std::string, Ty> macro_types;         // computed on use
  std::set<std::string> macro_busy;
};

// GLSL built-in variables and names that only mean something to GLSL.
bool glsl_only_name(std::string_view n) {
  return n.substr(0, 3) == "gl_" || n.substr(0, 3) == "GL_" || n == "__VERSION__" || n == "VULKAN" || n == "GL_ES" ||
         n == "__FILE__" || n == "__LINE__";
}

class Translator;

// One piece's parse: its nodes over its own text.
class PieceParser {
 public:
  PieceParser(Translator& tr, std::string_view text, std::vector<Lex> lx, const std::string& function)
      : tr_(tr), src_(text), lx_(std::move(lx)), function_(function) {}

  std::vector<Node> nodes;
  std::string error;   // the first problem, with error_at its byte
  std::size_t error_at = 0;

  bool failed() const { return !error.empty(); }
  const Lex& peek(std::size_t k = 0) const { return lx_[std::min(pos_ + k, lx_.size() - 1)]; }
  bool at(std::string_view s) const { return peek().kind != Lex::end && peek().text == s; }
  std::size_t pos() const { return pos_; }
  void set_pos(std::size_t p) { pos_ = p; }
  const Lex& take() {
    const Lex& l = peek();
    if (pos_ < lx_.size() - 1) ++pos_;
    return l;
  }
  bool expect(std::string_view s) {
    if (at(s)) {
      take();
      return true;
    }
    return fail("expected '" + std::string(s) + "' here, not '" + peek().text + "'", peek().b);
  }
  bool fail(const std::string& msg, std::size_t at) {
    if (error.empty()) {
      error = msg;
      error_at = at;
    }
    return false;
  }

  int leaf(std::size_t b, std::size_t e, std::string text, bool replace = true) {
    Node n;
    n.b = b;
    n.e = e;
    n.replace = replace;
    n.text = std::move(text);
    nodes.push_back(std::move(n));
    return static_cast<int>(nodes.size()) - 1;
  }

  struct Anchor {
    std::size_t orig, out, len;  // source bytes [orig, orig + len) went to out.. (len 0: a node's start)
  };
  std::string emit(int k) const;
  void emit_into(int k, std::string& out, std::vector<Anchor>* anchors) const;
  std::string span_text(std::size_t b, std::size_t e) const { return std::string(src_.substr(b, e - b)); }

  // Scopes of locals and parameters.
  std::vector<std::map<std::string, Ty>> scopes;
  const Ty* lookup_local(const std::string& n) const {
    for (auto it = scopes.rbegin(); it != scopes.rend(); ++it)
      if (auto f = it->find(n); f != it->end()) return &f->second;
    return nullptr;
  }

  // A type as written at the current position (qualifiers already taken): the node of its name,
  // with the HLSL spelling; -1 and an error when it is not a type.
  int type_name(Ty& out);
  bool is_type_start() const;
  std::string array_dims(std::vector<std::string>& dims);  // "[...]" suffixes as written

  // Expressions: node index, typed; -1 on error.
  int expression();     // with the comma operator
  int assignment();
  int conditional();
  int binary(int level);
  int unary();
  int postfix();
  int primary();
  int call(const Lex& name, std::size_t name_b, bool constructor_ty, const Ty& cty, std::vector<std::string> cdims);

  // Statements (into `kids`: the nodes at the top).
  bool statement(std::vector<int>& kids);
  bool block(std::vector<int>& kids);
  bool declaration(std::vector<int>& kids, bool allow_init = true);

  Translator& tr_;
  std::string_view src_;
  std::vector<Lex> lx_;
  std::size_t pos_ = 0;
  std::string function_;  // the function being read, for messages
  Ty return_ty_;
  std::vector<std::string> declared;  // user names declared here (parameters, locals, fields)
  bool init_context_ = false;         // the expression being read initialises a declaration
  std::vector<std::size_t> declared_at;

 private:
  int make(std::size_t b, std::size_t e, std::vector<int> kids, Ty ty) {
    Node n;
    n.b = b;
    n.e = e;
    n.kids = std::move(kids);
    n.ty = std::move(ty);
    for (int k : n.kids) n.pure = n.pure && nodes[static_cast<std::size_t>(k)].pure;
    nodes.push_back(std::move(n));
    return static_cast<int>(nodes.size()) - 1;
  }
  int templ(int node, std::string t) {
    nodes[static_cast<std::size_t>(node)].replace = true;
    nodes[static_cast<std::size_t>(node)].text = std::move(t);
    nodes[static_cast<std::size_t>(node)].primary = true;
    return node;
  }
  static std::string kid(int k) { return std::string("\x01") + static_cast<char>('0' + k); }
  Node& at_node(int k) { return nodes[static_cast<std::size_t>(k)]; }
  int builtin(const std::string& name, std::size_t b, std::size_t e, std::size_t name_e, std::vector<int> args);
  int constructor(const Ty& t, std::size_t b, std::size_t e, std::size_t name_e, std::vector<int> args);
  int user_call(const std::string& name, std::size_t b, std::size_t e, std::vector<int> args);
  int field(int base, const Lex& f);
  int binop(const std::string& op, int a, int b, std::size_t op_b);
  bool sm5() const;
};

class Translator {
 public:
  Translator(const Selection& s, std::string shader_model, std::vector<pp::Diagnostic>& errors)
      : s_(s), sm_(std::move(shader_model)), errors_(errors) {}

  std::string run(bool item_guards);
  Globals g;
  bool needs_sm6 = false;  // the text relies on shader model 6.0 (HLSL 2021's short-circuit)
  const std::string& shader_model() const { return sm_; }
  // The type of a macro used in an expression (its replacement read as one), or none.
  Ty macro_type(const std::string& name);

 private:
  const Selection& s_;
  std::string sm_;
  std::vector<pp::Diagnostic>& errors_;
  const Piece* piece_ = nullptr;

  void collect();
  std::string piece_hlsl(const Piece& p);
  std::string header(const Piece& p);
  std::string declaration(const Piece& p, const syntax::Unit& u, const syntax::Declaration& d);
  std::string function(const Piece& p, const syntax::Unit& u, const syntax::Declaration& d, bool prototype);
  std::string structure(const Piece& p, const syntax::Unit& u, const syntax::Declaration& d);
  std::string variable(const Piece& p, const syntax::Unit& u, const syntax::Declaration& d);
  std::string macro(const Piece& p, const syntax::Unit& u, const syntax::Declaration& d);
  void error(const Piece& p, std::size_t at, const std::string& what, const std::string& msg);
  void check_names(const Piece& p, const PieceParser& pp, const std::string& what);
};

// --- emission -------------------------------------------------------------------------------------

std::string PieceParser::emit(int k) const {
  std::string out;
  emit_into(k, out, nullptr);
  return out;
}

void PieceParser::emit_into(int k, std::string& out, std::vector<Anchor>* anchors) const {
  const Node& n = nodes[static_cast<std::size_t>(k)];
  if (anchors) anchors->push_back({n.b, out.size(), 0});
  if (n.replace) {
    for (std::size_t i = 0; i < n.text.size(); ++i) {
      if (n.text[i] == '\x01' && i + 1 < n.text.size()) {
        // A kid in another place than its source: no anchors inside it.
        emit_into(n.kids[static_cast<unsigned char>(n.text[i + 1]) - '0'], out, nullptr);
        ++i;
      } else {
        out += n.text[i];
      }
    }
    return;
  }
  std::size_t at = n.b;
  auto copy = [&](std::size_t from, std::size_t to) {
    if (anchors && to > from) anchors->push_back({from, out.size(), to - from});
    out.append(src_.substr(from, to - from));
  };
  for (int c : n.kids) {
    const Node& ch = nodes[static_cast<std::size_t>(c)];
    copy(at, ch.b);
    emit_into(c, out, anchors);
    at = ch.e;
  }
  copy(at, n.e);
}

// Re-aligns what the piece's author aligned, where the translation changed widths:
//   a line that continues inside parentheses keeps its place relative to the innermost one open
//   (the arguments of "mat3(" stay under each other when it becomes "float3x3(");
//   a token after two or more spaces that stood in one column with like tokens on the lines next
//   to it (the columns of a matrix's rows, trailing comments) is padded to stand with them again.
std::string align(std::string_view src, std::string out, const std::vector<PieceParser::Anchor>& anchors) {
  auto starts = [](std::string_view t) {
    std::vector<std::size_t> v{0};
    for (std::size_t i = 0; i < t.size(); ++i)
      if (t[i] == '\n') v.push_back(i + 1);
    return v;
  };
  const std::vector<std::size_t> ls = starts(src), lo = starts(out);
  if (ls.size() != lo.size()) return out;
  auto map = [&](std::size_t a) -> std::size_t {  // where a source byte went, or npos
    for (auto it = anchors.rbegin(); it != anchors.rend(); ++it) {
      if (it->len == 0 && it->orig == a) return it->out;
      if (it->len > 0 && a >= it->orig && a < it->orig + it->len) return it->out + (a - it->orig);
    }
    return std::string::npos;
  };
  auto line_of = [](const std::vector<std::size_t>& v, std::size_t off) {
    return static_cast<std::size_t>(std::upper_bound(v.begin(), v.end(), off) - v.begin()) - 1;
  };
  struct Tok {
    std::size_t col;
    char cls;             // 'w' word or number, 'c' comment, else the punctuation
    bool flexible;        // after a run of spaces
    std::size_t out_col;  // npos: unknown
  };
  std::vector<std::vector<Tok>> lines(ls.size());
  std::vector<long> indent_delta(ls.size(), 0);
  std::vector<bool> moved_ok(ls.size(), true);
  const std::vector<syntax::Token> toks = syntax::tokenize(src);
  std::vector<std::size_t> open;  // offsets of the open parentheses
  std::size_t tok_i = 0;
  for (std::size_t li = 0; li < ls.size(); ++li) {
    const std::size_t end = li + 1 < ls.size() ? ls[li + 1] : src.size();
    if (!open.empty()) {
      // A continuation line: as far from its innermost parenthesis as it was.
      const std::size_t po = open.back();
      const std::size_t pl = line_of(ls, po);
      const std::size_t ph = map(po);
      if (ph != std::string::npos && line_of(lo, ph) == pl && pl < li)
        indent_delta[li] = static_cast<long>(ph - lo[pl]) - static_cast<long>(po - ls[pl]);
      else
        moved_ok[li] = false;
    }
    for (; tok_i < toks.size() && toks[tok_i].offset < end; ++tok_i) {
      const auto& t = toks[tok_i];
      if (t.offset < ls[li]) continue;  // a comment from an earlier line
      const std::size_t col = t.offset - ls[li];
      const bool after_run = col >= 2 && src[t.offset - 1] == ' ' && src[t.offset - 2] == ' ' &&
                             src.substr(ls[li], col).find_first_not_of(' ') != std::string_view::npos;
      const char cls = t.kind == syntax::TokenKind::comment ? 'c'
                       : t.kind == syntax::TokenKind::punct ? src[t.offset]
                                                            : 'w';
      std::size_t o = map(t.offset);
      std::size_t oc = std::string::npos;
      if (o != std::string::npos && line_of(lo, o) == li) oc = o - lo[li];
      lines[li].push_back({col, cls, after_run, oc});
      if (t.kind == syntax::TokenKind::punct && !t.in_directive) {
        const char c = src[t.offset];
        if (c == '(' || c == '[') open.push_back(t.offset);
        if ((c == ')' || c == ']') && !open.empty()) open.pop_back();
      }
    }
  }
  std::vector<std::string> text;
  for (std::size_t li = 0; li < lo.size(); ++li)
    text.push_back(out.substr(lo[li], (li + 1 < lo.size() ? lo[li + 1] : out.size()) - lo[li]));
  for (std::size_t li = 0; li < text.size(); ++li) {
    const long d = indent_delta[li];
    if (d == 0 || !moved_ok[li]) continue;
    const std::size_t lead = text[li].find_first_not_of(' ');
    if (lead == std::string::npos || text[li][lead] == '\n') continue;
    if (d > 0) text[li].insert(0, static_cast<std::size_t>(d), ' ');
    else text[li].erase(0, std::min<std::size_t>(lead, static_cast<std::size_t>(-d)));
    const long applied = d > 0 ? d : -static_cast<long>(std::min<std::size_t>(lead, static_cast<std::size_t>(-d)));
    for (auto& t : lines[li])
      if (t.out_col != std::string::npos) t.out_col = static_cast<std::size_t>(static_cast<long>(t.out_col) + applied);
  }
  auto find = [&](std::size_t li, std::size_t c) -> Tok* {
    for (auto& t : lines[li])
      if (t.col == c) return &t;
    return nullptr;
  };
  std::set<std::size_t> cols;
  for (const auto& l : lines)
    for (const auto& t : l)
      if (t.flexible) cols.insert(t.col);
  for (std::size_t c : cols) {
    for (std::size_t li = 0; li < lines.size();) {
      // A chain of lines whose tokens at column c are alike, one of each pair after a run.
      std::size_t lj = li + 1;
      Tok* first = find(li, c);
      if (first)
        while (lj < lines.size()) {
          Tok* a = find(lj - 1, c);
          Tok* b = find(lj, c);
          if (!b || a->cls != b->cls || !(a->flexible || b->flexible)) break;
          ++lj;
        }
      if (first && lj - li >= 2) {
        bool known = true;
        std::size_t target = 0;
        for (std::size_t k = li; k < lj; ++k) {
          Tok* t = find(k, c);
          if (t->out_col == std::string::npos) known = false;
          else target = std::max(target, t->out_col);
        }
        for (std::size_t k = li; known && k < lj; ++k) {
          Tok* t = find(k, c);
          // A trailing comment may always move; code only where the author put a run of spaces.
          if ((!t->flexible && t->cls != 'c') || t->out_col >= target) continue;
          const std::size_t d = target - t->out_col, at = t->out_col;
          text[k].insert(at, d, ' ');
          for (auto& u : lines[k])
            if (u.out_col != std::string::npos && u.out_col >= at) u.out_col += d;
        }
      }
      li = lj;
    }
  }
  std::string joined;
  for (const auto& l : text) joined += l;
  return joined;
}

bool PieceParser::sm5() const { return tr_.shader_model() == "5.0"; }

// --- types as written -----------------------------------------------------------------------------

bool PieceParser::is_type_start() const {
  const Lex& l = peek();
  if (l.kind != Lex::ident) return false;
  if (glsl_type(l.text)) return true;
  return tr_.g.structs.count(l.text) > 0;
}

std::string PieceParser::array_dims(std::vector<std::string>& dims) {
  std::string written;
  while (at("[")) {
    const std::size_t b = take().b;
    std::string inner;
    while (!at("]") && peek().kind != Lex::end) inner += take().text;
    if (!expect("]")) return written;
    dims.push_back(inner);
    written += "[" + inner + "]";
    (void)b;
  }
  return written;
}

int PieceParser::type_name(Ty& out) {
  const Lex& l = peek();
  if (l.kind != Lex::ident) return fail("expected a type, not '" + l.text + "'", l.b), -1;
  if (auto t = glsl_type(l.text)) {
    take();
    out = *t;
    if (l.text == "double" || t->base == Base::double_) {
      // double is the same word in HLSL; its vectors and matrices are doubleN and doubleNxM.
    }
    return leaf(l.b, l.e, hlsl_name(out), hlsl_name(out) != l.text);
  }
  if (tr_.g.structs.count(l.text)) {
    take();
    out = Ty{};
    out.kind = Ty::structure;
    out.name = l.text;
    return leaf(l.b, l.e, l.text, false);
  }
  if (l.text.rfind("sampler", 0) == 0 || l.text.rfind("image", 0) == 0 || l.text.find("sampler") != std::string::npos ||
      l.text == "atomic_uint")
    return fail("the GLSL type '" + l.text + "' has no HLSL form here (HLSL's textures and samplers are objects of their own)", l.b), -1;
  return fail("'" + l.text + "' is not a type shadebook can translate to HLSL", l.b), -1;
}

// --- expressions ----------------------------------------------------------------------------------

int PieceParser::expression() {
  int a = assignment();
  if (a < 0) return -1;
  while (at(",")) {
    take();
    int b = assignment();
    if (b < 0) return -1;
    int n = make(at_node(a).b, at_node(b).e, {a, b}, at_node(b).ty);
    a = n;
  }
  return a;
}

int PieceParser::assignment() {
  const std::size_t start = pos_;
  int lhs = conditional();
  if (lhs < 0) return -1;
  static const std::set<std::string> assign = {"=", "+=", "-=", "*=", "/=", "%=", "<<=", ">>=", "&=", "|=", "^="};
  if (peek().kind == Lex::op && assign.count(peek().text)) {
    const Lex op = take();
    int rhs = assignment();
    if (rhs < 0) return -1;
    const Ty lt = at_node(lhs).ty, rt = at_node(rhs).ty;
    if (!at_node(lhs).lvalue) return fail("'" + op.text + "' needs a variable on its left", op.b), -1;
    int n = make(at_node(lhs).b, at_node(rhs).e, {lhs, rhs}, lt);
    at_node(n).pure = false;
    (void)start;
    if (op.text == "*=" && (lt.kind == Ty::matrix || rt.kind == Ty::matrix)) {
      // m *= n is m = m * n; v *= m is v = v * m: the product in HLSL's order.
      if (!at_node(lhs).pure) return fail("'*=' of a matrix with a side effect on its left has no HLSL form here", op.b), -1;
      if (lt.kind == Ty::matrix && rt.kind == Ty::matrix) return templ(n, kid(0) + " = mul(" + kid(1) + ", " + kid(0) + ")");
      if (lt.kind == Ty::vector && rt.kind == Ty::matrix) return templ(n, kid(0) + " = mul(" + kid(1) + ", " + kid(0) + ")");
      // a matrix times a scalar stays component-wise
    }
    return n;
  }
  return lhs;
}

int PieceParser::conditional() {
  int c = binary(0);
  if (c < 0) return -1;
  if (!at("?")) return c;
  const std::size_t q = take().b;
  int a = assignment();
  if (a < 0) return -1;
  if (!expect(":")) return -1;
  int b = assignment();
  if (b < 0) return -1;
  const Ty& ct = at_node(c).ty;
  if (ct.kind != Ty::scalar || ct.base != Base::bool_) return fail("the condition of '?:' is not a bool", q), -1;
  if (!at_node(a).pure || !at_node(b).pure) {
    if (sm5())
      return fail("an operand of '?:' has a side effect: HLSL before 2021 (shader model 5.0) evaluates both; write an if", q), -1;
    tr_.needs_sm6 = true;
  }
  Ty t = at_node(a).ty;
  if (t.kind == Ty::scalar && at_node(b).ty.kind == Ty::scalar) t.base = promote(t.base, at_node(b).ty.base);
  return make(at_node(c).b, at_node(b).e, {c, a, b}, t);
}

// Binary levels, loosest first.
const std::vector<std::vector<std::string>>& levels() {
  static const std::vector<std::vector<std::string>> l = {
      {"||"}, {"^^"}, {"&&"}, {"|"}, {"^"}, {"&"}, {"==", "!="}, {"<", ">", "<=", ">="}, {"<<", ">>"}, {"+", "-"}, {"*", "/", "%"}};
  return l;
}

int PieceParser::binary(int level) {
  if (level >= static_cast<int>(levels().size())) return unary();
  int a = binary(level + 1);
  if (a < 0) return -1;
  for (;;) {
    const auto& ops = levels()[static_cast<std::size_t>(level)];
    if (peek().kind != Lex::op || std::find(ops.begin(), ops.end(), peek().text) == ops.end()) return a;
    const Lex op = take();
    int b = binary(level + 1);
    if (b < 0) return -1;
    a = binop(op.text, a, b, op.b);
    if (a < 0) return -1;
  }
}

int PieceParser::binop(const std::string& op, int a, int b, std::size_t op_b) {
  const Ty ta = at_node(a).ty, tb = at_node(b).ty;
  const std::size_t B = at_node(a).b, E = at_node(b).e;
  if (ta.array() || tb.array()) return fail("'" + op + "' of arrays has no HLSL form", op_b), -1;
  if (op == "&&" || op == "||" || op == "^^") {
    if (ta.kind != Ty::scalar || ta.base != Base::bool_ || tb.kind != Ty::scalar || tb.base != Base::bool_)
      return fail("'" + op + "' needs bool operands", op_b), -1;
    if (op != "^^" && !at_node(b).pure) {
      if (sm5())
        return fail("the right operand of '" + op + "' has a side effect: HLSL before 2021 (shader model 5.0) evaluates it "
                    "whatever the left one is; write an if", op_b), -1;
      tr_.needs_sm6 = true;
    }
    int n = make(B, E, {a, b}, scalar_ty(Base::bool_));
    if (op == "^^") templ(n, "(" + kid(0) + " != " + kid(1) + ")");  // HLSL has no ^^
    return n;
  }
  if (op == "==" || op == "!=") {
    if (ta.kind == Ty::structure || tb.kind == Ty::structure)
      return fail("'" + op + "' of structs has no HLSL form (HLSL compares no structs); compare the fields", op_b), -1;
    int n = make(B, E, {a, b}, scalar_ty(Base::bool_));
    // GLSL compares whole vectors and matrices; HLSL's == is per component.
    if (ta.kind == Ty::vector) templ(n, std::string(op == "==" ? "all(" : "any(") + kid(0) + " " + op + " " + kid(1) + ")");
    if (ta.kind == Ty::matrix) {
      // Row by row (all() and any() of a matrix are not in every compiler).
      if (!at_node(a).pure || !at_node(b).pure)
        return fail("'" + op + "' of matrices with a side effect has no HLSL form here", op_b), -1;
      const std::string ka = at_node(a).primary ? kid(0) : "(" + kid(0) + ")";
      const std::string kb = at_node(b).primary ? kid(1) : "(" + kid(1) + ")";
      std::string t = "(";
      for (int r = 0; r < ta.n; ++r)
        t += std::string(r ? (op == "==" ? " && " : " || ") : "") + (op == "==" ? "all(" : "any(") + ka + "[" +
             std::to_string(r) + "] " + op + " " + kb + "[" + std::to_string(r) + "])";
      templ(n, t + ")");
    }
    return n;
  }
  if (op == "<" || op == ">" || op == "<=" || op == ">=") return make(B, E, {a, b}, scalar_ty(Base::bool_));
  // Arithmetic and bitwise.
  if (op == "*" && (ta.kind == Ty::matrix || tb.kind == Ty::matrix) && ta.kind != Ty::scalar && tb.kind != Ty::scalar) {
    // The linear-algebra product, in HLSL's order for matrices whose rows are GLSL's columns.
    Ty r;
    if (ta.kind == Ty::matrix && tb.kind == Ty::matrix) r = mat_ty(tb.n, ta.m, promote(ta.base, tb.base));
    else if (ta.kind == Ty::matrix) r = vec_ty(ta.base, ta.m);  // M * v: a column of M's rows
    else r = vec_ty(tb.base, tb.n);                              // v * M
    int n = make(B, E, {a, b}, r);
    return templ(n, "mul(" + kid(1) + ", " + kid(0) + ")");
  }
  Ty r;
  if (ta.kind == Ty::scalar && tb.kind != Ty::scalar) r = tb;
  else if (tb.kind == Ty::scalar && ta.kind != Ty::scalar) r = ta;
  else r = ta;
  r.base = promote(ta.base, tb.base);
  return make(B, E, {a, b}, r);
}

int PieceParser::unary() {
  if (peek().kind == Lex::op && (at("-") || at("+") || at("!") || at("~") || at("++") || at("--"))) {
    const Lex op = take();
    int a = unary();
    if (a < 0) return -1;
    int n = make(op.b, at_node(a).e, {a}, at_node(a).ty);
    if (op.text == "!") at_node(n).ty = scalar_ty(Base::bool_);
    if (op.text == "++" || op.text == "--") at_node(n).pure = false;
    return n;
  }
  return postfix();
}

int PieceParser::field(int base, const Lex& f) {
  const Ty t = at_node(base).ty;
  if (t.kind == Ty::structure && !t.array()) {
    auto it = tr_.g.structs.find(t.name);
    if (it != tr_.g.structs.end())
      for (const auto& [fname, ft] : it->second.fields)
        if (fname == f.text) {
          int leaf_f = leaf(f.b, f.e, f.text, false);
          int n = make(at_node(base).b, f.e, {base, leaf_f}, ft);
          at_node(n).lvalue = at_node(base).lvalue;
          at_node(n).primary = true;
          return n;
        }
    return fail("'" + t.name + "' has no field '" + f.text + "'", f.b), -1;
  }
  if ((t.kind == Ty::vector || t.kind == Ty::scalar) && !t.array()) {
    static const char* sets[] = {"xyzw", "rgba", "stpq"};
    const std::string& s = f.text;
    int set = -1;
    for (int k = 0; k < 3 && set < 0; ++k)
      if (s.find_first_not_of(sets[k]) == std::string::npos) set = k;
    if (set < 0 || s.size() > 4) return fail("'." + s + "' is not a swizzle of a " + glsl_name(t), f.b), -1;
    for (char c : s)
      if (static_cast<int>(std::strchr(sets[set], c) - sets[set]) >= t.n && !(t.kind == Ty::scalar && c == sets[set][0]))
        return fail("'." + s + "' reaches past the " + std::to_string(t.n) + " components of a " + glsl_name(t), f.b), -1;
    std::string h = s;
    if (set == 2)  // .stpq: HLSL has xyzw and rgba only
      for (char& c : h) c = "xyzw"[std::strchr(sets[2], c) - sets[2]];
    int leaf_f = leaf(f.b, f.e, h, h != s);
    int n = make(at_node(base).b, f.e, {base, leaf_f}, vec_ty(t.base, static_cast<int>(s.size())));
    at_node(n).lvalue = at_node(base).lvalue;
    at_node(n).primary = true;
    return n;
  }
  return fail("'." + f.text + "' of a " + glsl_name(t) + " has no meaning here", f.b), -1;
}

int PieceParser::postfix() {
  int a = primary();
  if (a < 0) return -1;
  for (;;) {
    if (at("[")) {
      take();
      int i = expression();
      if (i < 0) return -1;
      const std::size_t e = peek().e;
      if (!expect("]")) return -1;
      const Ty t = at_node(a).ty;
      Ty r;
      if (t.array()) r = elem(t);
      else if (t.kind == Ty::vector) r = scalar_ty(t.base);
      else if (t.kind == Ty::matrix) r = vec_ty(t.base, t.m);  // GLSL's column i is HLSL's row i
      else return fail("'[]' of a " + glsl_name(t), at_node(i).b), -1;
      bool lv = at_node(a).lvalue;
      a = make(at_node(a).b, e, {a, i}, r);
      at_node(a).lvalue = lv;
      at_node(a).primary = true;
    } else if (at(".")) {
      take();
      const Lex f = take();
      if (f.kind != Lex::ident) return fail("expected a field or swizzle after '.'", f.b), -1;
      if (f.text == "length" && at("(")) {
        take();
        const std::size_t e = peek().e;
        if (!expect(")")) return -1;
        const Ty t = at_node(a).ty;
        std::string v;
        if (t.array()) v = t.dims.front();
        else if (t.kind == Ty::vector) v = std::to_string(t.n);
        else if (t.kind == Ty::matrix) v = std::to_string(t.n);
        else return fail("'.length()' of a " + glsl_name(t), f.b), -1;
        if (v.empty()) return fail("'.length()' of an array without a size has no HLSL form", f.b), -1;
        int n = make(at_node(a).b, e, {}, scalar_ty(Base::int_));
        at_node(n).replace = true;
        at_node(n).text = v;
        at_node(n).primary = true;
        a = n;
        continue;
      }
      a = field(a, f);
      if (a < 0) return -1;
    } else if (at("++") || at("--")) {
      const Lex op = take();
      a = make(at_node(a).b, op.e, {a}, at_node(a).ty);
      at_node(a).pure = false;
    } else {
      return a;
    }
  }
}

int PieceParser::primary() {
  const Lex l = peek();
  if (l.kind == Lex::number) {
    take();
    const bool fl = is_float_literal(l.text);
    Ty t = scalar_ty(fl ? Base::float_ : (l.text.back() == 'u' || l.text.back() == 'U') ? Base::uint_ : Base::int_);
    std::string h = l.text;
    if (fl) {
      if (h.size() > 2 && (h.substr(h.size() - 2) == "lf" || h.substr(h.size() - 2) == "LF")) {
        h = h.substr(0, h.size() - 2) + "L";
        t.base = Base::double_;
      } else if (h.back() != 'f' && h.back() != 'F') {
        h += "f";  // HLSL folds an unsuffixed literal in double; GLSL's is a float
      }
    }
    int n = leaf(l.b, l.e, h, h != l.text);
    at_node(n).ty = t;
    at_node(n).primary = true;
    return n;
  }
  if (at("(")) {
    const std::size_t b = take().b;
    int a = expression();
    if (a < 0) return -1;
    const std::size_t e = peek().e;
    if (!expect(")")) return -1;
    int n = make(b, e, {a}, at_node(a).ty);
    at_node(n).primary = true;
    at_node(n).lvalue = at_node(a).lvalue;
    return n;
  }
  if (l.kind != Lex::ident) return fail("expected an expression, not '" + l.text + "'", l.b), -1;
  take();
  if (l.text == "true" || l.text == "false") {
    int n = leaf(l.b, l.e, l.text, false);
    at_node(n).ty = scalar_ty(Base::bool_);
    at_node(n).primary = true;
    return n;
  }
  // A constructor: a type, possibly an array type, then '('.
  std::optional<Ty> ct = glsl_type(l.text);
  if (!ct && tr_.g.structs.count(l.text)) {
    Ty st;
    st.kind = Ty::structure;
    st.name = l.text;
    ct = st;
  }
  if (ct) {
    std::vector<std::string> dims;
    if (at("[")) array_dims(dims);
    if (!at("(")) return fail("a type name '" + l.text + "' where a value was expected", l.b), -1;
    return call(l, l.b, true, *ct, dims);
  }
  if (at("(")) return call(l, l.b, false, Ty{}, {});
  if (glsl_only_name(l.text)) return fail("'" + l.text + "' is GLSL's own and has no HLSL form", l.b), -1;
  // A variable: local, global or macro.
  Ty t;
  bool lv = false;
  if (const Ty* lt = lookup_local(l.text)) {
    t = *lt;
    lv = true;
  } else if (auto g = tr_.g.variables.find(l.text); g != tr_.g.variables.end()) {
    t = g->second;
  } else if (tr_.g.macros.count(l.text)) {
    t = tr_.macro_type(l.text);
    if (!t.ok()) return fail("the macro " + l.text + " has no value an expression can use (its replacement is not one)", l.b), -1;
  } else if (tr_.g.function_macros.count(l.text)) {
    return fail("the function-like macro " + l.text + " has no HLSL translation here", l.b), -1;
  } else {
    return fail("'" + l.text + "' is not declared where it is used", l.b), -1;
  }
  int n = leaf(l.b, l.e, l.text, false);
  at_node(n).ty = t;
  at_node(n).lvalue = lv;
  at_node(n).primary = true;
  return n;
}

int PieceParser::call(const Lex& name, std::size_t name_b, bool is_ctor, const Ty& cty, std::vector<std::string> cdims) {
  const std::size_t name_e = name.e;
  if (!expect("(")) return -1;
  std::vector<int> args;
  if (at("void") && peek(1).text == ")") take();
  if (!at(")")) {
    for (;;) {
      int a = assignment();
      if (a < 0) return -1;
      args.push_back(a);
      if (at(",")) {
        take();
        continue;
      }
      break;
    }
  }
  const std::size_t e = peek().e;
  if (!expect(")")) return -1;
  if (is_ctor) {
    if (!cdims.empty()) {
      Ty t = cty;
      t.dims = cdims;
      if (t.dims.front().empty()) t.dims.front() = std::to_string(args.size());
      return fail("the array constructor " + glsl_name(t) + "(...) has no HLSL form here (an initializer list { ... } "
                  "is HLSL's, in a declaration)", name_b), -1;
    }
    return constructor(cty, name_b, e, name_e, std::move(args));
  }
  if (tr_.g.functions.count(name.text)) return user_call(name.text, name_b, e, std::move(args));
  return builtin(name.text, name_b, e, name_e, std::move(args));
}

int PieceParser::user_call(const std::string& name, std::size_t b, std::size_t e, std::vector<int> args) {
  auto range = tr_.g.functions.equal_range(name);
  const FnSig* exact = nullptr;
  const FnSig* convertible = nullptr;
  for (auto it = range.first; it != range.second; ++it) {
    const FnSig& f = it->second;
    if (f.params.size() != args.size()) continue;
    bool ex = true, conv = true;
    for (std::size_t i = 0; i < args.size(); ++i) {
      const Ty& a = at_node(args[i]).ty;
      const Ty& p = f.params[i];
      if (a == p) continue;
      ex = false;
      Ty a2 = a;
      a2.base = p.base;
      if (!(a2 == p && a.base != Base::bool_ && p.base != Base::bool_ && f.dirs[i] == "in")) conv = false;
    }
    if (ex) exact = &f;
    else if (conv && !convertible) convertible = &f;
  }
  const FnSig* f = exact ? exact : convertible;
  if (!f) {
    std::string types;
    for (int a : args) types += (types.empty() ? "" : ",") + glsl_name(at_node(a).ty);
    return fail("no overload " + name + "(" + types + ") among the exported functions", b), -1;
  }
  int n = make(b, e, args, f->ret);
  for (std::size_t i = 0; i < args.size(); ++i)
    if (f->dirs[i] != "in") {
      at_node(n).pure = false;
      if (!at_node(args[i]).lvalue) return fail("argument " + std::to_string(i + 1) + " of " + name + " is " + f->dirs[i] + " and not a variable", at_node(args[i]).b), -1;
    }
  at_node(n).primary = true;
  return n;
}

// A GLSL type's zero and one, spelt for HLSL.
std::string zero_of(Base b) { return b == Base::bool_ ? "false" : b == Base::float_ ? "0.0f" : b == Base::double_ ? "0.0L" : b == Base::uint_ ? "0u" : "0"; }
std::string one_of(Base b) { return b == Base::bool_ ? "true" : b == Base::float_ ? "1.0f" : b == Base::double_ ? "1.0L" : b == Base::uint_ ? "1u" : "1"; }

int PieceParser::constructor(const Ty& t, std::size_t b, std::size_t e, std::size_t name_e, std::vector<int> args) {
  const bool init = init_context_;
  init_context_ = false;
  const std::string hn = hlsl_name(t);
  int n = make(b, e, args, t);
  at_node(n).primary = true;
  // K(i): argument i's emission, parenthesised when it is not a primary expression.
  auto K = [&](std::size_t i) { return at_node(args[i]).primary ? kid(static_cast<int>(i)) : "(" + kid(static_cast<int>(i)) + ")"; };
  auto list = [&] {
    std::string s;
    for (std::size_t i = 0; i < args.size(); ++i) s += (i ? ", " : "") + kid(static_cast<int>(i));
    return s;
  };
  if (t.kind == Ty::structure) {
    // HLSL has no constructors of structs: an initializer list, which a declaration takes.
    if (!init)
      return fail("the struct constructor " + t.name + "(...) has no HLSL form outside a declaration's initializer "
                  "(HLSL initialises a struct with { ... } there only)", b), -1;
    auto it = tr_.g.structs.find(t.name);
    if (it == tr_.g.structs.end() || it->second.fields.size() != args.size())
      return fail(t.name + "(...) takes one argument per field", b), -1;
    return templ(n, "{" + list() + "}");
  }
  // Default form: the HLSL type name over the name's span, the arguments as written.
  auto renamed_name = [&] {
    int nl = leaf(b, name_e, hn, hn != span_text(b, name_e));
    at_node(n).kids.insert(at_node(n).kids.begin(), nl);
    return n;
  };
  if (args.empty()) return fail("a constructor without arguments", b), -1;
  int total = 0;
  for (int a : args) {
    if (at_node(a).ty.array() || at_node(a).ty.kind == Ty::structure || at_node(a).ty.kind == Ty::void_)
      return fail("a " + glsl_name(at_node(a).ty) + " as an argument of " + glsl_name(t) + "(...)", at_node(a).b), -1;
    total += at_node(a).ty.components();
  }
  const Ty a0 = at_node(args[0]).ty;
  const std::string xyzw = "xyzw";
  if (t.kind == Ty::scalar) {
    if (args.size() != 1) return fail(glsl_name(t) + "(...) takes one argument", b), -1;
    if (a0.kind == Ty::vector) return templ(n, hn + "(" + K(0) + ".x)");  // float(v): its first component
    if (a0.kind == Ty::matrix) return templ(n, hn + "(" + K(0) + "[0].x)");
    return renamed_name();
  }
  if (t.kind == Ty::vector) {
    if (args.size() == 1 && a0.kind == Ty::scalar) {
      // A splat. HLSL's constructors take every component; a cast splats any expression.
      const Node& an = at_node(args[0]);
      if (an.primary && an.pure && an.kids.empty()) {
        std::string s = hn + "(";
        for (int i = 0; i < t.n; ++i) s += (i ? ", " : "") + kid(0);
        return templ(n, s + ")");
      }
      return templ(n, "(" + hn + ")" + K(0));
    }
    if (args.size() == 1 && a0.kind == Ty::vector && a0.n > t.n) {
      // Truncation: the first components.
      const std::string sw = xyzw.substr(0, static_cast<std::size_t>(t.n));
      if (a0.base == t.base) return templ(n, K(0) + "." + sw);
      return templ(n, hn + "(" + K(0) + "." + sw + ")");
    }
    if (args.size() == 1 && a0.kind == Ty::matrix)
      return fail(glsl_name(t) + "(" + glsl_name(a0) + ") has no HLSL form here", b), -1;
    if (total < t.n)
      return fail(glsl_name(t) + "(...) has " + std::to_string(total) + " components, not " + std::to_string(t.n), b), -1;
    if (total > t.n) {
      // GLSL drops the last argument's extra components; HLSL wants exactly n.
      const int extra = total - t.n;
      const Ty last = at_node(args.back()).ty;
      if (last.kind != Ty::vector || last.n - extra < 1)
        return fail(glsl_name(t) + "(...) has arguments past its " + std::to_string(t.n) + " components", b), -1;
      std::string s = hn + "(";
      for (std::size_t i = 0; i < args.size(); ++i)
        s += (i ? ", " : "") + (i + 1 < args.size() ? kid(static_cast<int>(i))
                                                    : K(i) + "." + xyzw.substr(0, static_cast<std::size_t>(last.n - extra)));
      return templ(n, s + ")");
    }
    return renamed_name();
  }
  // Matrices (t.n columns of t.m rows in GLSL: HLSL's t.n rows of t.m).
  if (args.size() == 1 && a0.kind == Ty::scalar) {
    // The diagonal, written out: HLSL's (floatNxM)s would fill every element.
    if (!at_node(args[0]).pure) return fail(glsl_name(t) + "(s) with a side effect in s has no HLSL form here", b), -1;
    std::string s = hn + "(";
    for (int c = 0; c < t.n; ++c)
      for (int r = 0; r < t.m; ++r) s += std::string(c || r ? ", " : "") + (c == r ? K(0) : zero_of(t.base));
    return templ(n, s + ")");
  }
  if (args.size() == 1 && a0.kind == Ty::matrix) {
    if (a0.n == t.n && a0.m == t.m) return renamed_name();
    if (a0.n >= t.n && a0.m >= t.m) return templ(n, "(" + hn + ")" + K(0));  // the upper-left part, as GLSL takes it
    if (!at_node(args[0]).pure)
      return fail(glsl_name(t) + "(" + glsl_name(a0) + ") with a side effect has no HLSL form here", b), -1;
    // A larger matrix: the argument where it has elements, the identity's elsewhere.
    std::string s = hn + "(";
    for (int c = 0; c < t.n; ++c) {
      std::string col = base_name(t.base) + std::to_string(t.m) + "(";
      for (int r = 0; r < t.m; ++r) {
        col += r ? ", " : "";
        if (c < a0.n && r < a0.m) col += K(0) + "[" + std::to_string(c) + "]." + xyzw[static_cast<std::size_t>(r)];
        else col += c == r ? one_of(t.base) : zero_of(t.base);
      }
      s += (c ? ", " : "") + col + ")";
    }
    return templ(n, s + ")");
  }
  for (int a : args)
    if (at_node(a).ty.kind == Ty::matrix)
      return fail("a matrix among several arguments of " + glsl_name(t) + "(...) has no HLSL form here", at_node(a).b), -1;
  if (total != t.n * t.m)
    return fail(glsl_name(t) + "(...) has " + std::to_string(total) + " components, not " + std::to_string(t.n * t.m), b), -1;
  return renamed_name();  // GLSL's columns in order are HLSL's rows in order
}

// --- built-in functions ---------------------------------------------------------------------------

enum class Rule { same, scalar, boolean, bvec, vec3, transpose, as_int, as_uint, as_float };

struct Builtin {
  const char* glsl;
  const char* hlsl;  // "" : no HLSL form (an error)
  Rule rule;
  int args;          // -1: any
};

const Builtin* find_builtin(std::string_view n) {
  static const Builtin table[] = {
      {"radians", "radians", Rule::same, 1}, {"degrees", "degrees", Rule::same, 1}, {"sin", "sin", Rule::same, 1},
      {"cos", "cos", Rule::same, 1}, {"tan", "tan", Rule::same, 1}, {"asin", "asin", Rule::same, 1},
      {"acos", "acos", Rule::same, 1}, {"atan", "atan", Rule::same, -1}, {"sinh", "sinh", Rule::same, 1},
      {"cosh", "cosh", Rule::same, 1}, {"tanh", "tanh", Rule::same, 1}, {"asinh", "", Rule::same, 1},
      {"acosh", "", Rule::same, 1}, {"atanh", "", Rule::same, 1}, {"pow", "pow", Rule::same, 2},
      {"exp", "exp", Rule::same, 1}, {"log", "log", Rule::same, 1}, {"exp2", "exp2", Rule::same, 1},
      {"log2", "log2", Rule::same, 1}, {"sqrt", "sqrt", Rule::same, 1}, {"inversesqrt", "rsqrt", Rule::same, 1},
      {"abs", "abs", Rule::same, 1}, {"sign", "sign", Rule::same, 1}, {"floor", "floor", Rule::same, 1},
      {"trunc", "trunc", Rule::same, 1}, {"round", "round", Rule::same, 1}, {"roundEven", "", Rule::same, 1},
      {"ceil", "ceil", Rule::same, 1}, {"fract", "frac", Rule::same, 1}, {"mod", "mod", Rule::same, 2},
      {"modf", "modf", Rule::same, 2}, {"min", "min", Rule::same, 2}, {"max", "max", Rule::same, 2},
      {"clamp", "clamp", Rule::same, 3}, {"mix", "lerp", Rule::same, 3}, {"step", "step", Rule::same, 2},
      {"smoothstep", "smoothstep", Rule::same, 3}, {"isnan", "isnan", Rule::bvec, 1}, {"isinf", "isinf", Rule::bvec, 1},
      {"floatBitsToInt", "asint", Rule::as_int, 1}, {"floatBitsToUint", "asuint", Rule::as_uint, 1},
      {"intBitsToFloat", "asfloat", Rule::as_float, 1}, {"uintBitsToFloat", "asfloat", Rule::as_float, 1},
      {"fma", "mad", Rule::same, 3}, {"ldexp", "ldexp", Rule::same, 2}, {"frexp", "", Rule::same, 2},
      {"length", "length", Rule::scalar, 1}, {"distance", "distance", Rule::scalar, 2}, {"dot", "dot", Rule::scalar, 2},
      {"cross", "cross", Rule::vec3, 2}, {"normalize", "normalize", Rule::same, 1},
      {"faceforward", "faceforward", Rule::same, 3}, {"reflect", "reflect", Rule::same, 2},
      {"refract", "refract", Rule::same, 3}, {"matrixCompMult", "*", Rule::same, 2}, {"outerProduct", "", Rule::same, 2},
      {"transpose", "transpose", Rule::transpose, 1}, {"determinant", "determinant", Rule::scalar, 1},
      {"inverse", "", Rule::same, 1}, {"lessThan", "<", Rule::bvec, 2}, {"lessThanEqual", "<=", Rule::bvec, 2},
      {"greaterThan", ">", Rule::bvec, 2}, {"greaterThanEqual", ">=", Rule::bvec, 2}, {"equal", "==", Rule::bvec, 2},
      {"notEqual", "!=", Rule::bvec, 2}, {"any", "any", Rule::boolean, 1}, {"all", "all", Rule::boolean, 1},
      {"not", "!", Rule::bvec, 1}, {"dFdx", "ddx", Rule::same, 1}, {"dFdy", "ddy", Rule::same, 1},
      {"dFdxFine", "ddx_fine", Rule::same, 1}, {"dFdyFine", "ddy_fine", Rule::same, 1},
      {"dFdxCoarse", "ddx_coarse", Rule::same, 1}, {"dFdyCoarse", "ddy_coarse", Rule::same, 1},
      {"fwidth", "fwidth", Rule::same, 1}, {"bitCount", "countbits", Rule::same, 1},
      {"findLSB", "firstbitlow", Rule::same, 1}, {"findMSB", "firstbithigh", Rule::same, 1},
      {"bitfieldReverse", "reversebits", Rule::same, 1},
  };
  for (const auto& b : table)
    if (n == b.glsl) return &b;
  return nullptr;
}

int PieceParser::builtin(const std::string& name, std::size_t b, std::size_t e, std::size_t name_e, std::vector<int> args) {
  const Builtin* bi = find_builtin(name);
  if (!bi) {
    if (name.rfind("texture", 0) == 0 || name.rfind("image", 0) == 0 || name.rfind("atomic", 0) == 0 ||
        name.rfind("pack", 0) == 0 || name.rfind("unpack", 0) == 0 || name.rfind("bitfield", 0) == 0 ||
        name.rfind("noise", 0) == 0 || name.find("Barrier") != std::string::npos || name == "barrier" ||
        name.rfind("interpolate", 0) == 0 || name.rfind("Emit", 0) == 0 || name.rfind("End", 0) == 0 ||
        name == "uaddCarry" || name == "usubBorrow" || name == "umulExtended" || name == "imulExtended")
      return fail("the GLSL built-in " + name + "() has no HLSL form shadebook translates", b), -1;
    return fail("'" + name + "' is not a function the exported code declares, nor a GLSL built-in", b), -1;
  }
  if (bi->args >= 0 && static_cast<int>(args.size()) != bi->args)
    return fail(name + "() takes " + std::to_string(bi->args) + " arguments here", b), -1;
  if (std::string(bi->hlsl).empty()) {
    std::string why = name == "roundEven" ? " (HLSL's round does not say how it rounds halves)"
                      : name == "inverse" || name == "outerProduct" ? " (HLSL has no such intrinsic)"
                      : name == "frexp" ? " (HLSL's frexp gives a float exponent)"
                                        : " (HLSL has no such intrinsic)";
    return fail("the GLSL built-in " + name + "() has no HLSL form" + why, b), -1;
  }
  // The result type.
  Ty widest = at_node(args[0]).ty;
  for (int a : args) {
    const Ty& t = at_node(a).ty;
    if (t.components() > widest.components()) {
      Base keep = promote(widest.base, t.base);
      widest = t;
      widest.base = keep;
    } else {
      widest.base = promote(widest.base, t.base);
    }
  }
  const Ty& t0 = at_node(args[0]).ty;
  Ty r;
  switch (bi->rule) {
    case Rule::same: r = widest; break;
    case Rule::scalar: r = scalar_ty(t0.base); break;
    case Rule::boolean: r = scalar_ty(Base::bool_); break;
    case Rule::bvec: r = vec_ty(Base::bool_, t0.kind == Ty::vector ? t0.n : 1); break;
    case Rule::vec3: r = vec_ty(t0.base, 3); break;
    case Rule::transpose: r = mat_ty(t0.m, t0.n, t0.base); break;
    case Rule::as_int: r = t0; r.base = Base::int_; break;
    case Rule::as_uint: r = t0; r.base = Base::uint_; break;
    case Rule::as_float: r = t0; r.base = Base::float_; break;
  }
  if (name == "mix" && at_node(args[2]).ty.base == Base::bool_) {
    // mix(x, y, b) selects: y where b is true.
    if (!sm5())
      return fail("mix() with a bool selector needs HLSL 2021's select() under shader model 6.0, which glslang's HLSL "
                  "front end does not compile, so shadebook cannot prove it", b), -1;
    int n = make(b, e, args, widest);
    return templ(n, "(" + kid(2) + " ? " + kid(1) + " : " + kid(0) + ")");
  }
  int n = make(b, e, args, r);
  at_node(n).primary = true;
  auto K = [&](int i) {
    return at_node(args[static_cast<std::size_t>(i)]).primary ? kid(i) : "(" + kid(i) + ")";
  };
  const std::string h = bi->hlsl;
  if (name == "atan" && args.size() == 2) {
    int nl = leaf(b, name_e, "atan2", true);
    at_node(n).kids.insert(at_node(n).kids.begin(), nl);
    return n;
  }
  if (name == "atan" && args.size() != 1) return fail("atan() takes one or two arguments", b), -1;
  if (name == "mod") {
    // GLSL's mod is x - y * floor(x / y); HLSL's fmod truncates (another sign for negative x / y).
    for (int a : args)
      if (!at_node(a).pure) return fail("mod() of an expression with a side effect has no HLSL form here", b), -1;
    return templ(n, "(" + K(0) + " - " + K(1) + " * floor(" + K(0) + " / " + K(1) + "))");
  }
  if (name == "modf") {
    if (!at_node(args[1]).lvalue) return fail("modf()'s second argument is out and not a variable", b), -1;
    at_node(n).pure = false;
  }
  if (h == "<" || h == "<=" || h == ">" || h == ">=" || h == "==" || h == "!=" || h == "*")
    return templ(n, "(" + K(0) + " " + h + " " + K(1) + ")");
  if (h == "!") return templ(n, "(!" + K(0) + ")");
  if (h != name) {
    int nl = leaf(b, name_e, h, true);
    at_node(n).kids.insert(at_node(n).kids.begin(), nl);
  }
  return n;
}

// --- statements -----------------------------------------------------------------------------------

bool PieceParser::block(std::vector<int>& kids) {
  if (!expect("{")) return false;
  scopes.emplace_back();
  while (!at("}")) {
    if (peek().kind == Lex::end) return fail("the body ends before its '}'", peek().b);
    if (!statement(kids)) return false;
  }
  take();
  scopes.pop_back();
  return true;
}

bool PieceParser::declaration(std::vector<int>& kids, bool allow_init) {
  // [const] [precision] type name [dims] [= init] {, name [dims] [= init]} ;
  while (at("const") || at("highp") || at("mediump") || at("lowp") || at("precise")) {
    const Lex q = take();
    if (q.text != "const" && q.text != "precise") kids.push_back(leaf(q.b, peek().b, ""));  // HLSL has no precisions
  }
  Ty t;
  int tn = type_name(t);
  if (tn < 0) return false;
  kids.push_back(tn);
  for (;;) {
    const Lex name = take();
    if (name.kind != Lex::ident) return fail("expected a name in the declaration, not '" + name.text + "'", name.b);
    Ty vt = t;
    array_dims(vt.dims);
    if (failed()) return false;
    declared.push_back(name.text);
    declared_at.push_back(name.b);
    if (at("=")) {
      if (!allow_init) return fail("an initializer here", peek().b);
      take();
      const bool list = vt.array() || vt.kind == Ty::structure;
      init_context_ = list;
      int init = assignment();
      init_context_ = false;
      if (init < 0) return false;
      kids.push_back(init);
    }
    scopes.back()[name.text] = vt;
    if (at(",")) {
      take();
      continue;
    }
    return expect(";");
  }
}

bool PieceParser::statement(std::vector<int>& kids) {
  const Lex& l = peek();
  if (at("{")) return block(kids);
  if (at(";")) {
    take();
    return true;
  }
  if (l.kind == Lex::ident) {
    if (l.text == "if") {
      take();
      if (!expect("(")) return false;
      int c = expression();
      if (c < 0) return false;
      kids.push_back(c);
      if (!expect(")")) return false;
      scopes.emplace_back();
      bool ok = statement(kids);
      scopes.pop_back();
      if (!ok) return false;
      if (at("else")) {
        take();
        scopes.emplace_back();
        ok = statement(kids);
        scopes.pop_back();
      }
      return ok;
    }
    if (l.text == "for") {
      take();
      if (!expect("(")) return false;
      scopes.emplace_back();
      if (is_type_start() || at("const") || at("highp") || at("mediump") || at("lowp")) {
        if (!declaration(kids)) return false;
      } else if (!at(";")) {
        int i = expression();
        if (i < 0) return false;
        kids.push_back(i);
        if (!expect(";")) return false;
      } else {
        take();
      }
      if (!at(";")) {
        int c = expression();
        if (c < 0) return false;
        kids.push_back(c);
      }
      if (!expect(";")) return false;
      if (!at(")")) {
        int s = expression();
        if (s < 0) return false;
        kids.push_back(s);
      }
      if (!expect(")")) return false;
      bool ok = statement(kids);
      scopes.pop_back();
      return ok;
    }
    if (l.text == "while") {
      take();
      if (!expect("(")) return false;
      int c = expression();
      if (c < 0) return false;
      kids.push_back(c);
      if (!expect(")")) return false;
      scopes.emplace_back();
      bool ok = statement(kids);
      scopes.pop_back();
      return ok;
    }
    if (l.text == "do") {
      take();
      scopes.emplace_back();
      bool ok = statement(kids);
      scopes.pop_back();
      if (!ok || !expect("while") || !expect("(")) return false;
      int c = expression();
      if (c < 0) return false;
      kids.push_back(c);
      return expect(")") && expect(";");
    }
    if (l.text == "switch") {
      take();
      if (!expect("(")) return false;
      int c = expression();
      if (c < 0) return false;
      kids.push_back(c);
      if (!expect(")") || !expect("{")) return false;
      scopes.emplace_back();
      while (!at("}")) {
        if (peek().kind == Lex::end) return fail("the switch ends before its '}'", peek().b);
        if (at("case")) {
          take();
          int v = conditional();
          if (v < 0) return false;
          kids.push_back(v);
          if (!expect(":")) return false;
        } else if (at("default")) {
          take();
          if (!expect(":")) return false;
        } else if (!statement(kids)) {
          return false;
        }
      }
      take();
      scopes.pop_back();
      return true;
    }
    if (l.text == "return") {
      const Lex r = take();
      if (!at(";")) {
        int v = expression();
        if (v < 0) return false;
        kids.push_back(v);
      } else if (return_ty_.kind != Ty::void_) {
        return fail("'return;' in a function that returns a value", r.b);
      }
      return expect(";");
    }
    if (l.text == "break" || l.text == "continue" || l.text == "discard") {
      take();
      return expect(";");
    }
    if (is_type_start() || l.text == "const" || l.text == "highp" || l.text == "mediump" || l.text == "lowp" ||
        l.text == "precise") {
      // A declaration, unless it is a constructor call ("vec3(...).x;" is not one).
      if (!(glsl_type(l.text) && peek(1).text == "(")) return declaration(kids);
    }
  }
  int e = expression();
  if (e < 0) return false;
  kids.push_back(e);
  return expect(";");
}

// --- the translator -------------------------------------------------------------------------------

// The line (1-based) and column of byte `at` of a piece, in its library file.
std::pair<int, int> where(const Piece& p, std::size_t at) {
  if (!p.file) return {0, 0};
  // The piece's text starts at the beginning of a line of the file: find that line.
  const std::string& ft = p.file->text;
  std::size_t start = 0;
  if (p.kind != Piece::Kind::header && p.decl < p.file->unit().decls.size()) {
    const auto& d = p.file->unit().decls[p.decl];
    start = d.doc_begin != d.doc_end ? d.doc_begin : d.begin;
    while (start > 0 && ft[start - 1] != '\n') --start;
  } else {
    start = p.file->header().begin;
  }
  int line = 1 + static_cast<int>(std::count(ft.begin(), ft.begin() + static_cast<std::ptrdiff_t>(start), '\n'));
  int col = 1;
  for (std::size_t k = 0; k < at && k < p.text.size(); ++k) {
    if (p.text[k] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return {line, col};
}

void Translator::error(const Piece& p, std::size_t at, const std::string& what, const std::string& msg) {
  auto [line, col] = where(p, at);
  pp::Diagnostic d;
  d.severity = pp::Severity::error;
  d.file = p.file ? p.file->name : "";
  d.line = line;
  d.column = col;
  d.message = (what.empty() ? "" : what + ": ") + msg;
  errors_.push_back(std::move(d));
}

Ty Translator::macro_type(const std::string& name) {
  if (auto it = g.macro_types.find(name); it != g.macro_types.end()) return it->second;
  auto it = g.macros.find(name);
  if (it == g.macros.end() || g.macro_busy.count(name)) return Ty{};
  g.macro_busy.insert(name);
  const std::string text = it->second;
  const std::vector<syntax::Token> toks = syntax::tokenize(text);
  PieceParser pp(*this, text, lex(text, toks, 0, toks.size()), name);
  pp.scopes.emplace_back();
  Ty t;
  if (pp.peek().kind != Lex::end) {
    int e = pp.expression();
    if (e >= 0 && pp.peek().kind == Lex::end) t = pp.nodes[static_cast<std::size_t>(e)].ty;
  }
  g.macro_busy.erase(name);
  g.macro_types[name] = t;
  return t;
}

// The parameters and return type of a function or prototype, read from its declaration.
std::optional<FnSig> signature_of(const syntax::Declaration& d, const Globals& g) {
  FnSig f;
  f.name = d.name;
  auto type = [&](const std::string& n) -> std::optional<Ty> {
    if (auto t = glsl_type(n)) return t;
    if (g.structs.count(n)) {
      Ty s;
      s.kind = Ty::structure;
      s.name = n;
      return s;
    }
    return std::nullopt;
  };
  auto r = type(d.return_type);
  if (!r) return std::nullopt;
  f.ret = *r;
  for (const auto& p : d.params) {
    auto t = type(p.type);
    if (!t) return std::nullopt;
    if (!p.array.empty()) {
      std::string a = p.array;
      std::size_t i = 0;
      while ((i = a.find('[')) != std::string::npos) {
        std::size_t j = a.find(']', i);
        t->dims.push_back(a.substr(i + 1, j - i - 1));
        a = a.substr(j + 1);
      }
    }
    f.params.push_back(*t);
    std::string dir = "in";
    for (const auto& q : p.qualifiers)
      if (q == "out" || q == "inout") dir = q;
    f.dirs.push_back(dir);
  }
  return f;
}

void Translator::collect() {
  // Structs first (signatures use them), in text order.
  for (const auto& p : s_.pieces) {
    if (p.kind != Piece::Kind::declaration || !p.file) continue;
    const auto& d = p.file->unit().decls[p.decl];
    if (d.kind == syntax::DeclKind::structure) {
      StructInfo si;
      g.structs[d.name] = si;  // known as a type while its fields are read
      for (const auto& f : d.fields) {
        Ty t;
        if (auto bt = glsl_type(f.type)) t = *bt;
        else if (g.structs.count(f.type)) {
          t.kind = Ty::structure;
          t.name = f.type;
        }
        if (!f.array.empty()) t.dims.push_back(f.array.substr(1, f.array.size() - 2));
        si.fields.push_back({f.name, t});
      }
      g.structs[d.name] = si;
    } else if (d.kind == syntax::DeclKind::macro && d.keyword == "define") {
      syntax::DirectiveText dt = syntax::directive_text(p.file->text, p.file->unit().tokens[d.first_token]);
      std::string rest = dt.rest;
      while (!rest.empty() && (rest.front() == ' ' || rest.front() == '\t')) rest.erase(0, 1);
      std::size_t k = 0;
      while (k < rest.size() && syntax::ident_char(rest[k])) ++k;
      if (k < rest.size() && rest[k] == '(') {
        g.function_macros.insert(d.name);
      } else {
        std::string value = rest.substr(k);
        while (!value.empty() && (value.front() == ' ' || value.front() == '\t')) value.erase(0, 1);
        g.macros[d.name] = value;
      }
    }
  }
  for (const auto& p : s_.pieces) {
    if (p.kind != Piece::Kind::declaration || !p.file) continue;
    const auto& d = p.file->unit().decls[p.decl];
    if (d.kind == syntax::DeclKind::function || d.kind == syntax::DeclKind::prototype) {
      if (auto f = signature_of(d, g)) {
        bool dup = false;
        auto range = g.functions.equal_range(d.name);
        for (auto it = range.first; it != range.second; ++it) dup = dup || it->second.params == f->params;
        if (!dup) g.functions.emplace(d.name, *f);
      }
    } else if (d.kind == syntax::DeclKind::variable) {
      // Its type: the first type word.
      for (std::uint32_t k = d.first_token; k < d.end_token; ++k) {
        const auto& t = p.file->unit().tokens[k];
        if (t.kind != syntax::TokenKind::identifier) continue;
        const std::string w(t.text(p.file->text));
        std::optional<Ty> ty = glsl_type(w);
        if (!ty && g.structs.count(w)) {
          Ty s;
          s.kind = Ty::structure;
          s.name = w;
          ty = s;
        }
        if (ty) {
          for (const auto& n : d.names) g.variables[n] = *ty;
          break;
        }
      }
    }
  }
}

const char* const kMatrixNote =
    "// HLSL: a matrix here is GLSL's with each GLSL column an HLSL row (m[i] is column i in both), so\n"
    "// GLSL's m * v is mul(v, m) in HLSL, v * m is mul(m, v), and m * n is mul(n, m).\n";

bool has_matrix(const FnSig& f) {
  if (f.ret.kind == Ty::matrix) return true;
  for (const auto& p : f.params)
    if (p.kind == Ty::matrix) return true;
  return false;
}

std::string Translator::function(const Piece& p, const syntax::Unit& u, const syntax::Declaration& d, bool prototype) {
  const std::string what = d.name + (p.file ? " (" + p.file->name + ":" + std::to_string(p.file->unit().decls[p.decl].line) + ")" : "");
  PieceParser pp(*this, p.text, lex(u.text, u.tokens, d.first_token, d.end_token), what);
  std::vector<int> top;
  pp.scopes.emplace_back();
  // [precision] type name ( params ) { body } | ;
  while (pp.at("highp") || pp.at("mediump") || pp.at("lowp") || pp.at("precise")) {
    const Lex q = pp.take();
    if (q.text != "precise") top.push_back(pp.leaf(q.b, pp.peek().b, ""));
  }
  Ty ret;
  int rn = pp.type_name(ret);
  if (rn >= 0) top.push_back(rn);
  pp.return_ty_ = ret;
  if (!pp.failed()) {
    const Lex name = pp.take();
    (void)name;
    pp.expect("(");
    if (pp.at("void") && pp.peek(1).text == ")") pp.take();
    while (!pp.failed() && !pp.at(")")) {
      while (pp.at("const") || pp.at("in") || pp.at("out") || pp.at("inout") || pp.at("highp") || pp.at("mediump") ||
             pp.at("lowp") || pp.at("precise")) {
        const Lex q = pp.take();
        if (q.text == "highp" || q.text == "mediump" || q.text == "lowp") top.push_back(pp.leaf(q.b, pp.peek().b, ""));
      }
      Ty t;
      int tn = pp.type_name(t);
      if (tn < 0) break;
      top.push_back(tn);
      if (pp.peek().kind == Lex::ident) {
        const Lex pn = pp.take();
        pp.array_dims(t.dims);
        pp.declared.push_back(pn.text);
        pp.declared_at.push_back(pn.b);
        pp.scopes.back()[pn.text] = t;
      } else {
        pp.array_dims(t.dims);
      }
      if (pp.at(",")) pp.take();
      else break;
    }
    pp.expect(")");
    if (!pp.failed() && !prototype) pp.block(top);
  }
  if (pp.failed()) {
    error(p, pp.error_at, what, pp.error);
    return "";
  }
  check_names(p, pp, what);
  Node root;
  root.b = 0;
  root.e = p.text.size();
  root.kids = top;
  pp.nodes.push_back(root);
  std::vector<PieceParser::Anchor> anchors;
  std::string out;
  pp.emit_into(static_cast<int>(pp.nodes.size()) - 1, out, &anchors);
  out = align(p.text, std::move(out), anchors);
  // A function of matrices says how an HLSL caller multiplies them: above its signature.
  if (auto f = signature_of(d, g); f && has_matrix(*f) && !prototype) {
    std::size_t sig = u.tokens[d.first_token].offset;
    // The emission keeps the doc comment's bytes: the signature's line starts at the same offset.
    std::size_t line_start = sig;
    while (line_start > 0 && p.text[line_start - 1] != '\n') --line_start;
    out.insert(line_start, kMatrixNote);
  }
  return out;
}

std::string Translator::structure(const Piece& p, const syntax::Unit& u, const syntax::Declaration& d) {
  const std::string what = d.name;
  PieceParser pp(*this, p.text, lex(u.text, u.tokens, d.first_token, d.end_token), what);
  std::vector<int> top;
  pp.scopes.emplace_back();
  pp.expect("struct");
  pp.take();  // its name
  pp.expect("{");
  while (!pp.failed() && !pp.at("}")) {
    std::vector<int> kids;
    while (pp.at("highp") || pp.at("mediump") || pp.at("lowp")) {
      const Lex q = pp.take();
      top.push_back(pp.leaf(q.b, pp.peek().b, ""));
    }
    Ty t;
    int tn = pp.type_name(t);
    if (tn < 0) break;
    top.push_back(tn);
    for (;;) {
      const Lex n = pp.take();
      if (n.kind != Lex::ident) {
        pp.fail("expected a field name", n.b);
        break;
      }
      std::vector<std::string> dims;
      pp.array_dims(dims);
      pp.declared.push_back(n.text);
      pp.declared_at.push_back(n.b);
      if (pp.at(",")) {
        pp.take();
        continue;
      }
      pp.expect(";");
      break;
    }
  }
  pp.expect("}");
  if (!pp.failed() && !pp.at(";")) pp.fail("a struct that declares variables too has no HLSL translation here", pp.peek().b);
  if (pp.failed()) {
    error(p, pp.error_at, "struct " + what, pp.error);
    return "";
  }
  check_names(p, pp, "struct " + what);
  Node root;
  root.e = p.text.size();
  root.kids = top;
  pp.nodes.push_back(root);
  std::vector<PieceParser::Anchor> anchors;
  std::string out;
  pp.emit_into(static_cast<int>(pp.nodes.size()) - 1, out, &anchors);
  return align(p.text, std::move(out), anchors);
}

std::string Translator::variable(const Piece& p, const syntax::Unit& u, const syntax::Declaration& d) {
  const std::string what = d.name;
  PieceParser pp(*this, p.text, lex(u.text, u.tokens, d.first_token, d.end_token), what);
  pp.scopes.emplace_back();
  std::vector<int> top;
  static const std::set<std::string> storage = {"uniform", "in", "out", "inout", "buffer", "shared", "attribute",
                                                "varying", "layout", "flat", "smooth", "noperspective", "centroid",
                                                "invariant", "coherent", "volatile", "restrict", "readonly", "writeonly"};
  if (storage.count(pp.peek().text)) {
    error(p, pp.peek().b, what, "a GLSL '" + pp.peek().text + "' variable has no HLSL form in an exported library (HLSL's "
                                "resources and stage inputs are the shader's own)");
    return "";
  }
  // A GLSL global is the invocation's own; in HLSL a global without `static` is a uniform.
  top.push_back(pp.leaf(pp.peek().b, pp.peek().b, "static "));
  pp.declaration(top);
  if (pp.failed()) {
    error(p, pp.error_at, what, pp.error);
    return "";
  }
  check_names(p, pp, what);
  Node root;
  root.e = p.text.size();
  root.kids = top;
  pp.nodes.push_back(root);
  return pp.emit(static_cast<int>(pp.nodes.size()) - 1);
}

std::string Translator::macro(const Piece& p, const syntax::Unit& u, const syntax::Declaration& d) {
  if (d.keyword != "define") return p.text;  // #undef
  if (g.function_macros.count(d.name)) {
    error(p, u.tokens[d.first_token].offset, "#define " + d.name, "a function-like macro has no HLSL translation here");
    return "";
  }
  // The replacement's tokens, after the name.
  const std::uint32_t dir = d.first_token;
  std::uint32_t k = dir + 1;
  while (k < u.tokens.size() && u.tokens[k].in_directive &&
         !(u.tokens[k].kind == syntax::TokenKind::identifier && u.tokens[k].text(u.text) == d.name))
    ++k;
  std::uint32_t end = k + 1;
  while (end < u.tokens.size() && u.tokens[end].in_directive) ++end;
  std::vector<Lex> lx;
  {
    std::vector<syntax::Token> inner(u.tokens.begin() + k + 1, u.tokens.begin() + end);
    for (auto& t : inner) t.in_directive = false;
    lx = lex(u.text, inner, 0, inner.size());
  }
  if (lx.size() == 1) return p.text;  // an empty macro
  PieceParser pp(*this, p.text, lx, "#define " + d.name);
  pp.scopes.emplace_back();
  int e = pp.expression();
  if (e < 0 || pp.peek().kind != Lex::end) {
    std::string first = lx.front().text;
    error(p, lx.front().b, "#define " + d.name,
          "its replacement ('" + g.macros[d.name] + "') is not an expression, and has no HLSL translation here");
    (void)first;
    return "";
  }
  Node root;
  root.e = p.text.size();
  root.kids = {e};
  pp.nodes.push_back(root);
  return pp.emit(static_cast<int>(pp.nodes.size()) - 1);
}

void Translator::check_names(const Piece& p, const PieceParser& pp, const std::string& what) {
  for (std::size_t i = 0; i < pp.declared.size(); ++i) {
    const std::string& n = pp.declared[i];
    auto r = s_.renames.find(n);
    const std::string now = r == s_.renames.end() ? n : r->second;
    if (hlsl::reserved(now))
      error(p, pp.declared_at[i], what, "'" + now + "' is a keyword, reserved word or intrinsic of HLSL and cannot name a "
                                    "variable there");
  }
}

std::string Translator::header(const Piece& p) {
  // The file's header lines, for an HLSL reader: use: lines in HLSL's types, requires: says HLSL,
  // targets: (GLSL's versions) left out.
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
      std::size_t colon = lines.find("requires:");
      std::string lead = lines.substr(0, colon);
      // The model the text needs: 5.0 unless it relies on 6.0's short-circuit (known once every
      // piece is translated: run() fills it in).
      out += lead + "requires: HLSL, shader model \x02 and later (shadebook export's translation of the GLSL)\n";
      continue;
    }
    if (e.key == "use") {
      // The prototype's types in HLSL's spelling.
      std::string t;
      std::size_t pos = 0;
      for (const auto& tok : syntax::tokenize(lines)) {
        if (tok.kind != syntax::TokenKind::identifier) continue;
        auto ty = glsl_type(tok.text(lines));
        if (!ty) continue;
        t += lines.substr(pos, tok.offset - pos) + hlsl_name(*ty);
        pos = tok.offset + tok.size;
      }
      out += t + lines.substr(pos);
      continue;
    }
    out += lines;
  }
  out += p.text.substr(at);
  return out;
}

std::string Translator::declaration(const Piece& p, const syntax::Unit& u, const syntax::Declaration& d) {
  switch (d.kind) {
    case syntax::DeclKind::function: return function(p, u, d, false);
    case syntax::DeclKind::prototype: return function(p, u, d, true);
    case syntax::DeclKind::structure: return structure(p, u, d);
    case syntax::DeclKind::variable: return variable(p, u, d);
    case syntax::DeclKind::macro: return macro(p, u, d);
    case syntax::DeclKind::precision: return "";  // HLSL has no precisions: float is 32-bit
    case syntax::DeclKind::directive:
      if (d.keyword == "extension" || d.keyword == "version" || d.keyword == "pragma") return "";
      return p.text;
    case syntax::DeclKind::block:
      error(p, u.tokens[d.first_token].offset, d.name.empty() ? "interface block" : d.name,
            "a GLSL interface block (uniform or buffer block) has no HLSL form in shadebook's export: HLSL's cbuffer "
            "packs and binds differently; declare one of these fields in your shader and call the functions with them");
      return "";
    case syntax::DeclKind::conditional:
    case syntax::DeclKind::other: break;
  }
  error(p, u.tokens[d.first_token].offset, d.name, "this declaration has no HLSL translation");
  return "";
}

std::string Translator::piece_hlsl(const Piece& p) {
  piece_ = &p;
  if (p.kind == Piece::Kind::header) return header(p);
  const syntax::Unit u = syntax::parse(p.text);
  if (p.kind == Piece::Kind::conditional) {
    for (const auto& t : u.tokens)
      if (t.kind == syntax::TokenKind::identifier && glsl_only_name(t.text(p.text))) {
        error(p, t.offset, "", "the conditional '" + std::string(p.text.substr(0, p.text.find('\n'))) + "' tests '" +
                                   std::string(t.text(p.text)) + "', which only GLSL defines: it has no HLSL meaning");
        return "";
      }
    return p.text;
  }
  // The declaration: the last top-level one in the piece (its doc comment comes before it).
  const syntax::Declaration* d = nullptr;
  for (const auto& x : u.decls) d = &x;
  if (!d) return p.text;
  return declaration(p, u, *d);
}

std::string Translator::run(bool item_guards) {
  collect();
  std::string out;
  for (const auto& p : s_.pieces) {
    std::string t = piece_hlsl(p);
    if (t.empty() && p.kind != Piece::Kind::header) continue;
    if (item_guards) t = guard_item(t, item_guard(s_, p));
    const bool ends_blank = out.size() >= 2 && out.compare(out.size() - 2, 2, "\n\n") == 0;
    if (p.blank_before && !out.empty() && !ends_blank) out += "\n";
    out += t;
  }
  const std::string need = needs_sm6 ? "6.0" : "5.0";
  for (std::size_t at; (at = out.find('\x02')) != std::string::npos;) out.replace(at, 1, need);
  return out;
}

}  // namespace

std::string hlsl_type_name(std::string_view glsl_type_name) {
  const std::optional<Ty> t = glsl_type(glsl_type_name);
  return t ? hlsl_name(*t) : std::string(glsl_type_name);
}

std::string hlsl_translate(const Selection& s, const std::string& shader_model, std::vector<pp::Diagnostic>& errors,
                           bool item_guards) {
  Translator t(s, shader_model, errors);
  return t.run(item_guards);
}

}  // namespace shadebook::exporter
