// The export's translator: the front end that reads the library's GLSL into a typed tree, the
// driver that walks a selection's pieces, and the emission every writer shares (translate.hpp).
//
// Each piece of the selection is read with a typed parser: a declaration's tokens become a tree of
// nodes with byte spans, each node typed (parameters, locals, struct fields, globals, macros and
// built-in results); a writer then marks the nodes its language spells differently, and the text
// is the piece's own text with only those nodes rewritten; everything between them (white space,
// comments, line breaks) is copied.
#include "translate.hpp"

#include <algorithm>
#include <cstring>

namespace shadebook::exporter::translate {

// --- types ----------------------------------------------------------------------------------------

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
Ty mat_ty(int c, int r, Base b) {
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


// --- built-in functions ---------------------------------------------------------------------------

const Builtin* find_builtin(std::string_view n) {
  // GLSL's name, HLSL's, WGSL's ("" none), the result's type, the arguments.
  static const Builtin table[] = {
      {"radians", "radians", "radians", Rule::same, 1}, {"degrees", "degrees", "degrees", Rule::same, 1},
      {"sin", "sin", "sin", Rule::same, 1}, {"cos", "cos", "cos", Rule::same, 1}, {"tan", "tan", "tan", Rule::same, 1},
      {"asin", "asin", "asin", Rule::same, 1}, {"acos", "acos", "acos", Rule::same, 1},
      {"atan", "atan", "atan", Rule::same, -1}, {"sinh", "sinh", "sinh", Rule::same, 1},
      {"cosh", "cosh", "cosh", Rule::same, 1}, {"tanh", "tanh", "tanh", Rule::same, 1},
      {"asinh", "", "asinh", Rule::same, 1}, {"acosh", "", "acosh", Rule::same, 1}, {"atanh", "", "atanh", Rule::same, 1},
      {"pow", "pow", "pow", Rule::same, 2}, {"exp", "exp", "exp", Rule::same, 1}, {"log", "log", "log", Rule::same, 1},
      {"exp2", "exp2", "exp2", Rule::same, 1}, {"log2", "log2", "log2", Rule::same, 1},
      {"sqrt", "sqrt", "sqrt", Rule::same, 1}, {"inversesqrt", "rsqrt", "inverseSqrt", Rule::same, 1},
      {"abs", "abs", "abs", Rule::same, 1}, {"sign", "sign", "sign", Rule::same, 1},
      {"floor", "floor", "floor", Rule::same, 1}, {"trunc", "trunc", "trunc", Rule::same, 1},
      {"round", "round", "round", Rule::same, 1}, {"roundEven", "", "round", Rule::same, 1},
      {"ceil", "ceil", "ceil", Rule::same, 1}, {"fract", "frac", "fract", Rule::same, 1},
      {"mod", "mod", "mod", Rule::same, 2}, {"modf", "modf", "", Rule::same, 2}, {"min", "min", "min", Rule::same, 2},
      {"max", "max", "max", Rule::same, 2}, {"clamp", "clamp", "clamp", Rule::same, 3},
      {"mix", "lerp", "mix", Rule::same, 3}, {"step", "step", "step", Rule::same, 2},
      {"smoothstep", "smoothstep", "smoothstep", Rule::same, 3}, {"isnan", "isnan", "", Rule::bvec, 1},
      {"isinf", "isinf", "", Rule::bvec, 1}, {"floatBitsToInt", "asint", "bitcast", Rule::as_int, 1},
      {"floatBitsToUint", "asuint", "bitcast", Rule::as_uint, 1}, {"intBitsToFloat", "asfloat", "bitcast", Rule::as_float, 1},
      {"uintBitsToFloat", "asfloat", "bitcast", Rule::as_float, 1}, {"fma", "mad", "fma", Rule::same, 3},
      {"ldexp", "ldexp", "ldexp", Rule::same, 2}, {"frexp", "", "", Rule::same, 2},
      {"length", "length", "length", Rule::scalar, 1}, {"distance", "distance", "distance", Rule::scalar, 2},
      {"dot", "dot", "dot", Rule::scalar, 2}, {"cross", "cross", "cross", Rule::vec3, 2},
      {"normalize", "normalize", "normalize", Rule::same, 1}, {"faceforward", "faceforward", "faceForward", Rule::same, 3},
      {"reflect", "reflect", "reflect", Rule::same, 2}, {"refract", "refract", "refract", Rule::same, 3},
      {"matrixCompMult", "*", "", Rule::same, 2}, {"outerProduct", "", "", Rule::same, 2},
      {"transpose", "transpose", "transpose", Rule::transpose, 1}, {"determinant", "determinant", "determinant", Rule::scalar, 1},
      {"inverse", "", "", Rule::same, 1}, {"lessThan", "<", "<", Rule::bvec, 2}, {"lessThanEqual", "<=", "<=", Rule::bvec, 2},
      {"greaterThan", ">", ">", Rule::bvec, 2}, {"greaterThanEqual", ">=", ">=", Rule::bvec, 2},
      {"equal", "==", "==", Rule::bvec, 2}, {"notEqual", "!=", "!=", Rule::bvec, 2}, {"any", "any", "any", Rule::boolean, 1},
      {"all", "all", "all", Rule::boolean, 1}, {"not", "!", "!", Rule::bvec, 1}, {"dFdx", "ddx", "dpdx", Rule::same, 1},
      {"dFdy", "ddy", "dpdy", Rule::same, 1}, {"dFdxFine", "ddx_fine", "dpdxFine", Rule::same, 1},
      {"dFdyFine", "ddy_fine", "dpdyFine", Rule::same, 1}, {"dFdxCoarse", "ddx_coarse", "dpdxCoarse", Rule::same, 1},
      {"dFdyCoarse", "ddy_coarse", "dpdyCoarse", Rule::same, 1}, {"fwidth", "fwidth", "fwidth", Rule::same, 1},
      {"bitCount", "countbits", "countOneBits", Rule::same, 1}, {"findLSB", "firstbitlow", "firstTrailingBit", Rule::same, 1},
      {"findMSB", "firstbithigh", "firstLeadingBit", Rule::same, 1},
      {"bitfieldReverse", "reversebits", "reverseBits", Rule::same, 1},
  };
  for (const auto& b : table)
    if (n == b.glsl) return &b;
  return nullptr;
}

bool unsupported_builtin(std::string_view name) {
  auto starts = [&](std::string_view p) { return name.substr(0, p.size()) == p; };
  return starts("texture") || starts("image") || starts("atomic") || starts("pack") || starts("unpack") ||
         starts("bitfield") || starts("noise") || name.find("Barrier") != std::string_view::npos || name == "barrier" ||
         starts("interpolate") || starts("Emit") || starts("End") || name == "uaddCarry" || name == "usubBorrow" ||
         name == "umulExtended" || name == "imulExtended";
}

bool glsl_only_name(std::string_view n) {
  return n.substr(0, 3) == "gl_" || n.substr(0, 3) == "GL_" || n == "__VERSION__" || n == "VULKAN" || n == "GL_ES" ||
         n == "__FILE__" || n == "__LINE__";
}

// --- emission -------------------------------------------------------------------------------------

namespace {

struct Anchor {
  std::size_t orig, out, len;  // source bytes [orig, orig + len) went to out.. (len 0: a node's start)
};

void emit_into(const Ast& a, int k, std::string& out, std::vector<Anchor>* anchors) {
  const Node& n = a.at(k);
  if (anchors) anchors->push_back({n.b, out.size(), 0});
  out += n.before;
  struct After {
    const std::string& text;
    std::string& out;
    ~After() { out += text; }
  } after{n.after, out};
  if (n.replace) {
    for (std::size_t i = 0; i < n.text.size(); ++i) {
      if (n.text[i] == '\x01' && i + 1 < n.text.size()) {
        // A kid in another place than its source: no anchors inside it.
        emit_into(a, n.kids[static_cast<unsigned char>(n.text[i + 1]) - '0'], out, nullptr);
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
    out.append(a.src.substr(from, to - from));
  };
  for (int c : n.kids) {
    if (c < 0) continue;
    const Node& ch = a.at(c);
    copy(at, ch.b);
    emit_into(a, c, out, anchors);
    at = ch.e;
  }
  copy(at, n.e);
}

// Re-aligns what the piece's author aligned, where the translation changed widths:
//   a line that continues inside parentheses keeps its place relative to the innermost one open
//   (the arguments of "mat3(" stay under each other when it becomes "float3x3(");
//   a token after two or more spaces that stood in one column with like tokens on the lines next
//   to it (the columns of a matrix's rows, trailing comments) is padded to stand with them again.
std::string align(std::string_view src, std::string out, const std::vector<Anchor>& anchors) {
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

}  // namespace

std::string Translator::emit(const Ast& a, int k) {
  std::string out;
  emit_into(a, k, out, nullptr);
  return out;
}


// --- the parser -----------------------------------------------------------------------------------

namespace {

// One piece's parse: its nodes over its own text, typed, with nothing of any language but GLSL.
class Parser {
 public:
  Parser(Translator& tr, std::string_view text, std::vector<Lex> lx, const std::string& function)
      : tr_(tr), lx_(std::move(lx)), function_(function) {
    a.src = text;
  }

  Ast a;

  bool failed() const { return a.failed(); }
  const Lex& peek(std::size_t k = 0) const { return lx_[std::min(pos_ + k, lx_.size() - 1)]; }
  bool at(std::string_view s) const { return peek().kind != Lex::end && peek().text == s; }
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
  bool fail(const std::string& msg, std::size_t where) {
    if (a.error.empty()) {
      a.error = msg;
      a.error_at = where;
    }
    return false;
  }
  std::string lang() const { return std::string(tr_.writer().language()); }

  int leaf(std::size_t b, std::size_t e, NodeKind k = NodeKind::leaf, std::string op = "") {
    Node n;
    n.kind = k;
    n.b = b;
    n.e = e;
    n.op = std::move(op);
    a.nodes.push_back(std::move(n));
    return static_cast<int>(a.nodes.size()) - 1;
  }
  int make(NodeKind k, std::size_t b, std::size_t e, std::vector<int> kids, Ty ty) {
    Node n;
    n.kind = k;
    n.b = b;
    n.e = e;
    n.kids = std::move(kids);
    n.ty = std::move(ty);
    for (int c : n.kids) {
      n.pure = n.pure && a.at(c).pure;
      n.calls = n.calls || a.at(c).calls;
    }
    a.nodes.push_back(std::move(n));
    return static_cast<int>(a.nodes.size()) - 1;
  }
  Node& node(int k) { return a.at(k); }

  // Scopes of locals and parameters: name -> symbol.
  std::vector<std::map<std::string, int>> scopes;
  int lookup_local(const std::string& n) const {
    for (auto it = scopes.rbegin(); it != scopes.rend(); ++it)
      if (auto f = it->find(n); f != it->end()) return f->second;
    return -1;
  }
  int declare(const std::string& name, const Ty& t, std::size_t at_b, bool param = false, std::string dir = "in") {
    Symbol s;
    s.name = name;
    s.ty = t;
    s.param = param;
    s.dir = std::move(dir);
    s.at = at_b;
    a.symbols.push_back(s);
    const int id = static_cast<int>(a.symbols.size()) - 1;
    scopes.back()[name] = id;
    return id;
  }
  // The local an lvalue writes (a.x, a[i], (a)): its base name's symbol.
  void mark_written(int k) {
    const Node& n = node(k);
    if (n.kind == NodeKind::name) {
      if (n.sym >= 0) a.symbols[static_cast<std::size_t>(n.sym)].written = true;
      return;
    }
    if ((n.kind == NodeKind::field || n.kind == NodeKind::swizzle || n.kind == NodeKind::index || n.kind == NodeKind::paren) &&
        !n.kids.empty())
      mark_written(n.kids[0]);
  }

  int type_name(Ty& out);
  bool is_type_start() const;
  std::string array_dims(std::vector<std::string>& dims);

  int expression();
  int assignment();
  int conditional();
  int binary(int level);
  int binop(const std::string& op, int x, int y, std::size_t op_b);
  int unary();
  int postfix();
  int primary();
  int field(int base, const Lex& f);
  int call(const Lex& name, bool constructor_ty, const Ty& cty, std::vector<std::string> cdims);
  int user_call(const std::string& name, std::size_t b, std::size_t e, std::vector<int> args);
  int constructor(const Ty& t, std::size_t b, std::size_t e, std::size_t name_e, std::vector<int> args, std::vector<std::string> dims);
  int builtin(const std::string& name, std::size_t b, std::size_t e, std::size_t name_e, std::vector<int> args);

  int statement();
  int block();
  int declaration(bool global = false);
  int sub_statement();  // the body of if / for / while, in a scope of its own

  Translator& tr_;
  std::vector<Lex> lx_;
  std::size_t pos_ = 0;
  std::string function_;
  Ty return_ty_;
  bool init_context_ = false;  // the expression being read initialises a declaration
};

bool Parser::is_type_start() const {
  const Lex& l = peek();
  if (l.kind != Lex::ident) return false;
  if (glsl_type(l.text)) return true;
  return tr_.g.structs.count(l.text) > 0;
}

std::string Parser::array_dims(std::vector<std::string>& dims) {
  std::string written;
  while (at("[")) {
    take();
    std::string inner;
    while (!at("]") && peek().kind != Lex::end) inner += take().text;
    if (!expect("]")) return written;
    dims.push_back(inner);
    written += "[" + inner + "]";
  }
  return written;
}

int Parser::type_name(Ty& out) {
  const Lex& l = peek();
  if (l.kind != Lex::ident) return fail("expected a type, not '" + l.text + "'", l.b), -1;
  if (auto t = glsl_type(l.text)) {
    const Lex name = take();
    out = *t;
    int n = leaf(name.b, name.e, NodeKind::type, name.text);
    node(n).ty = out;
    return n;
  }
  if (tr_.g.structs.count(l.text)) {
    const Lex name = take();
    out = Ty{};
    out.kind = Ty::structure;
    out.name = name.text;
    int n = leaf(name.b, name.e, NodeKind::type, name.text);
    node(n).ty = out;
    return n;
  }
  if (l.text.rfind("sampler", 0) == 0 || l.text.rfind("image", 0) == 0 || l.text.find("sampler") != std::string::npos ||
      l.text == "atomic_uint")
    return fail("the GLSL type '" + l.text + "' has no " + lang() + " form here (" + lang() +
                "'s textures and samplers are objects of their own)", l.b), -1;
  return fail("'" + l.text + "' is not a type shadebook can translate to " + lang(), l.b), -1;
}

// --- expressions ----------------------------------------------------------------------------------

int Parser::expression() {
  int x = assignment();
  if (x < 0) return -1;
  while (at(",")) {
    take();
    int y = assignment();
    if (y < 0) return -1;
    x = make(NodeKind::comma, node(x).b, node(y).e, {x, y}, node(y).ty);
  }
  return x;
}

int Parser::assignment() {
  int lhs = conditional();
  if (lhs < 0) return -1;
  static const std::set<std::string> assign = {"=", "+=", "-=", "*=", "/=", "%=", "<<=", ">>=", "&=", "|=", "^="};
  if (peek().kind == Lex::op && assign.count(peek().text)) {
    const Lex op = take();
    int rhs = assignment();
    if (rhs < 0) return -1;
    if (!node(lhs).lvalue) return fail("'" + op.text + "' needs a variable on its left", op.b), -1;
    mark_written(lhs);
    int n = make(NodeKind::assign, node(lhs).b, node(rhs).e, {lhs, rhs}, node(lhs).ty);
    node(n).op = op.text;
    node(n).name_e = op.b;
    node(n).pure = false;
    return n;
  }
  return lhs;
}

int Parser::conditional() {
  int c = binary(0);
  if (c < 0) return -1;
  if (!at("?")) return c;
  const std::size_t q = take().b;
  int x = assignment();
  if (x < 0) return -1;
  if (!expect(":")) return -1;
  int y = assignment();
  if (y < 0) return -1;
  const Ty& ct = node(c).ty;
  if (ct.kind != Ty::scalar || ct.base != Base::bool_) return fail("the condition of '?:' is not a bool", q), -1;
  Ty t = node(x).ty;
  if (t.kind == Ty::scalar && node(y).ty.kind == Ty::scalar) t.base = promote(t.base, node(y).ty.base);
  int n = make(NodeKind::ternary, node(c).b, node(y).e, {c, x, y}, t);
  node(n).op = "?";
  node(n).name_e = q;
  return n;
}

// Binary levels, loosest first.
const std::vector<std::vector<std::string>>& levels() {
  static const std::vector<std::vector<std::string>> l = {
      {"||"}, {"^^"}, {"&&"}, {"|"}, {"^"}, {"&"}, {"==", "!="}, {"<", ">", "<=", ">="}, {"<<", ">>"}, {"+", "-"}, {"*", "/", "%"}};
  return l;
}

int Parser::binary(int level) {
  if (level >= static_cast<int>(levels().size())) return unary();
  int x = binary(level + 1);
  if (x < 0) return -1;
  for (;;) {
    const auto& ops = levels()[static_cast<std::size_t>(level)];
    if (peek().kind != Lex::op || std::find(ops.begin(), ops.end(), peek().text) == ops.end()) return x;
    const Lex op = take();
    int y = binary(level + 1);
    if (y < 0) return -1;
    x = binop(op.text, x, y, op.b);
    if (x < 0) return -1;
  }
}

int Parser::binop(const std::string& op, int x, int y, std::size_t op_b) {
  const Ty ta = node(x).ty, tb = node(y).ty;
  const std::size_t B = node(x).b, E = node(y).e;
  if (ta.array() || tb.array()) return fail("'" + op + "' of arrays has no " + lang() + " form", op_b), -1;
  Ty r;
  if (op == "&&" || op == "||" || op == "^^") {
    if (ta.kind != Ty::scalar || ta.base != Base::bool_ || tb.kind != Ty::scalar || tb.base != Base::bool_)
      return fail("'" + op + "' needs bool operands", op_b), -1;
    r = scalar_ty(Base::bool_);
  } else if (op == "==" || op == "!=" || op == "<" || op == ">" || op == "<=" || op == ">=") {
    r = scalar_ty(Base::bool_);
  } else if (op == "*" && (ta.kind == Ty::matrix || tb.kind == Ty::matrix) && ta.kind != Ty::scalar && tb.kind != Ty::scalar) {
    // The linear-algebra product.
    if (ta.kind == Ty::matrix && tb.kind == Ty::matrix) r = mat_ty(tb.n, ta.m, promote(ta.base, tb.base));
    else if (ta.kind == Ty::matrix) r = vec_ty(ta.base, ta.m);  // M * v: a column of M's rows
    else r = vec_ty(tb.base, tb.n);                              // v * M
  } else {
    if (ta.kind == Ty::scalar && tb.kind != Ty::scalar) r = tb;
    else if (tb.kind == Ty::scalar && ta.kind != Ty::scalar) r = ta;
    else r = ta;
    r.base = promote(ta.base, tb.base);
  }
  int n = make(NodeKind::binary, B, E, {x, y}, r);
  node(n).op = op;
  node(n).name_e = op_b;  // the operator's byte, for a writer's messages
  return n;
}

int Parser::unary() {
  if (peek().kind == Lex::op && (at("-") || at("+") || at("!") || at("~") || at("++") || at("--"))) {
    const Lex op = take();
    int x = unary();
    if (x < 0) return -1;
    int n = make(NodeKind::unary, op.b, node(x).e, {x}, node(x).ty);
    node(n).op = op.text;
    if (op.text == "!") node(n).ty = scalar_ty(Base::bool_);
    if (op.text == "++" || op.text == "--") {
      node(n).pure = false;
      mark_written(x);
    }
    return n;
  }
  return postfix();
}

int Parser::field(int base, const Lex& f) {
  const Ty t = node(base).ty;
  if (t.kind == Ty::structure && !t.array()) {
    auto it = tr_.g.structs.find(t.name);
    if (it != tr_.g.structs.end())
      for (const auto& [fname, ft] : it->second.fields)
        if (fname == f.text) {
          int leaf_f = leaf(f.b, f.e, NodeKind::leaf, f.text);
          int n = make(NodeKind::field, node(base).b, f.e, {base, leaf_f}, ft);
          node(n).op = f.text;
          node(n).lvalue = node(base).lvalue;
          node(n).primary = true;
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
    int leaf_f = leaf(f.b, f.e, NodeKind::leaf, s);
    int n = make(NodeKind::swizzle, node(base).b, f.e, {base, leaf_f}, vec_ty(t.base, static_cast<int>(s.size())));
    node(n).op = s;
    node(n).lvalue = node(base).lvalue;
    node(n).primary = true;
    return n;
  }
  return fail("'." + f.text + "' of a " + glsl_name(t) + " has no meaning here", f.b), -1;
}

int Parser::postfix() {
  int x = primary();
  if (x < 0) return -1;
  for (;;) {
    if (at("[")) {
      take();
      int i = expression();
      if (i < 0) return -1;
      const std::size_t e = peek().e;
      if (!expect("]")) return -1;
      const Ty t = node(x).ty;
      Ty r;
      if (t.array()) r = elem(t);
      else if (t.kind == Ty::vector) r = scalar_ty(t.base);
      else if (t.kind == Ty::matrix) r = vec_ty(t.base, t.m);  // column i
      else return fail("'[]' of a " + glsl_name(t), node(i).b), -1;
      bool lv = node(x).lvalue;
      x = make(NodeKind::index, node(x).b, e, {x, i}, r);
      node(x).lvalue = lv;
      node(x).primary = true;
    } else if (at(".")) {
      take();
      const Lex f = take();
      if (f.kind != Lex::ident) return fail("expected a field or swizzle after '.'", f.b), -1;
      if (f.text == "length" && at("(")) {
        take();
        const std::size_t e = peek().e;
        if (!expect(")")) return -1;
        const Ty t = node(x).ty;
        std::string v;
        if (t.array()) v = t.dims.front();
        else if (t.kind == Ty::vector) v = std::to_string(t.n);
        else if (t.kind == Ty::matrix) v = std::to_string(t.n);
        else return fail("'.length()' of a " + glsl_name(t), f.b), -1;
        int n = make(NodeKind::length, node(x).b, e, {}, scalar_ty(Base::int_));
        node(n).op = v;  // "" for an array without a size
        node(n).primary = true;
        node(n).name_e = f.b;
        x = n;
        continue;
      }
      x = field(x, f);
      if (x < 0) return -1;
    } else if (at("++") || at("--")) {
      const Lex op = take();
      mark_written(x);
      x = make(NodeKind::postfix, node(x).b, op.e, {x}, node(x).ty);
      node(x).op = op.text;
      node(x).pure = false;
    } else {
      return x;
    }
  }
}

int Parser::primary() {
  const Lex l = peek();
  if (l.kind == Lex::number) {
    take();
    const bool fl = is_float_literal(l.text);
    Ty t = scalar_ty(fl ? Base::float_ : (l.text.back() == 'u' || l.text.back() == 'U') ? Base::uint_ : Base::int_);
    if (fl && l.text.size() > 2 && (l.text.substr(l.text.size() - 2) == "lf" || l.text.substr(l.text.size() - 2) == "LF"))
      t.base = Base::double_;
    int n = leaf(l.b, l.e, NodeKind::literal, l.text);
    node(n).ty = t;
    node(n).primary = true;
    return n;
  }
  if (at("(")) {
    const std::size_t b = take().b;
    int x = expression();
    if (x < 0) return -1;
    const std::size_t e = peek().e;
    if (!expect(")")) return -1;
    int n = make(NodeKind::paren, b, e, {x}, node(x).ty);
    node(n).primary = true;
    node(n).lvalue = node(x).lvalue;
    return n;
  }
  if (l.kind != Lex::ident) return fail("expected an expression, not '" + l.text + "'", l.b), -1;
  take();
  if (l.text == "true" || l.text == "false") {
    int n = leaf(l.b, l.e, NodeKind::boolean, l.text);
    node(n).ty = scalar_ty(Base::bool_);
    node(n).primary = true;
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
    return call(l, true, *ct, dims);
  }
  if (at("(")) return call(l, false, Ty{}, {});
  if (glsl_only_name(l.text)) return fail("'" + l.text + "' is GLSL's own and has no " + lang() + " form", l.b), -1;
  // A variable: local, global or macro.
  Ty t;
  bool lv = false;
  int sym = -1;
  if ((sym = lookup_local(l.text)) >= 0) {
    t = a.symbols[static_cast<std::size_t>(sym)].ty;
    lv = true;
  } else if (auto g = tr_.g.variables.find(l.text); g != tr_.g.variables.end()) {
    t = g->second;
  } else if (tr_.g.macros.count(l.text)) {
    t = tr_.macro_type(l.text);
    if (!t.ok()) return fail("the macro " + l.text + " has no value an expression can use (its replacement is not one)", l.b), -1;
  } else if (tr_.g.function_macros.count(l.text)) {
    return fail("the function-like macro " + l.text + " has no " + lang() + " translation here", l.b), -1;
  } else {
    return fail("'" + l.text + "' is not declared where it is used", l.b), -1;
  }
  int n = leaf(l.b, l.e, NodeKind::name, l.text);
  node(n).ty = t;
  node(n).lvalue = lv;
  node(n).primary = true;
  node(n).sym = sym;
  return n;
}

int Parser::call(const Lex& name, bool is_ctor, const Ty& cty, std::vector<std::string> cdims) {
  const std::size_t name_b = name.b, name_e = name.e;
  if (!expect("(")) return -1;
  const bool init = init_context_;
  init_context_ = false;
  std::vector<int> args;
  if (at("void") && peek(1).text == ")") take();
  if (!at(")")) {
    for (;;) {
      int x = assignment();
      if (x < 0) return -1;
      args.push_back(x);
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
    int n = constructor(cty, name_b, e, name_e, std::move(args), std::move(cdims));
    if (n >= 0) node(n).in_init = init;
    return n;
  }
  if (tr_.g.functions.count(name.text)) return user_call(name.text, name_b, e, std::move(args));
  if (tr_.g.function_macros.count(name.text))
    return fail("the function-like macro " + name.text + " has no " + lang() + " translation here", name_b), -1;
  return builtin(name.text, name_b, e, name_e, std::move(args));
}

int Parser::user_call(const std::string& name, std::size_t b, std::size_t e, std::vector<int> args) {
  auto range = tr_.g.functions.equal_range(name);
  const FnSig* exact = nullptr;
  const FnSig* convertible = nullptr;
  for (auto it = range.first; it != range.second; ++it) {
    const FnSig& f = it->second;
    if (f.params.size() != args.size()) continue;
    bool ex = true, conv = true;
    for (std::size_t i = 0; i < args.size(); ++i) {
      const Ty& t = node(args[i]).ty;
      const Ty& p = f.params[i];
      if (t == p) continue;
      ex = false;
      Ty t2 = t;
      t2.base = p.base;
      if (!(t2 == p && t.base != Base::bool_ && p.base != Base::bool_ && f.dirs[i] == "in")) conv = false;
    }
    if (ex) exact = &f;
    else if (conv && !convertible) convertible = &f;
  }
  const FnSig* f = exact ? exact : convertible;
  if (!f) {
    std::string types;
    for (int x : args) types += (types.empty() ? "" : ",") + glsl_name(node(x).ty);
    return fail("no overload " + name + "(" + types + ") among the exported functions", b), -1;
  }
  int n = make(NodeKind::call, b, e, args, f->ret);
  node(n).op = name;
  node(n).name_e = b + name.size();
  node(n).fn = f;
  node(n).calls = true;
  for (std::size_t i = 0; i < args.size(); ++i)
    if (f->dirs[i] != "in") {
      node(n).pure = false;
      if (!node(args[i]).lvalue)
        return fail("argument " + std::to_string(i + 1) + " of " + name + " is " + f->dirs[i] + " and not a variable", node(args[i]).b), -1;
      mark_written(args[i]);
    }
  node(n).primary = true;
  return n;
}

int Parser::constructor(const Ty& t, std::size_t b, std::size_t e, std::size_t name_e, std::vector<int> args,
                        std::vector<std::string> dims) {
  int n = make(NodeKind::constructor, b, e, args, t);
  node(n).primary = true;
  node(n).op = std::string(a.src.substr(b, name_e - b));
  node(n).name_e = name_e;
  if (!dims.empty()) {
    Ty at = t;
    at.dims = dims;
    if (at.dims.front().empty()) at.dims.front() = std::to_string(args.size());
    node(n).ty = at;
    return n;
  }
  if (t.kind == Ty::structure) {
    auto it = tr_.g.structs.find(t.name);
    if (it == tr_.g.structs.end() || it->second.fields.size() != args.size())
      return fail(t.name + "(...) takes one argument per field", b), -1;
    return n;
  }
  if (args.empty()) return fail("a constructor without arguments", b), -1;
  int total = 0;
  for (int x : args) {
    if (node(x).ty.array() || node(x).ty.kind == Ty::structure || node(x).ty.kind == Ty::void_)
      return fail("a " + glsl_name(node(x).ty) + " as an argument of " + glsl_name(t) + "(...)", node(x).b), -1;
    total += node(x).ty.components();
  }
  const Ty a0 = node(args[0]).ty;
  if (t.kind == Ty::scalar) {
    if (args.size() != 1) return fail(glsl_name(t) + "(...) takes one argument", b), -1;
    return n;
  }
  if (t.kind == Ty::vector) {
    if (args.size() == 1 && (a0.kind == Ty::scalar || a0.kind == Ty::matrix || (a0.kind == Ty::vector && a0.n > t.n))) return n;
    if (total < t.n)
      return fail(glsl_name(t) + "(...) has " + std::to_string(total) + " components, not " + std::to_string(t.n), b), -1;
    if (total > t.n) {
      const int extra = total - t.n;
      const Ty last = node(args.back()).ty;
      if (last.kind != Ty::vector || last.n - extra < 1)
        return fail(glsl_name(t) + "(...) has arguments past its " + std::to_string(t.n) + " components", b), -1;
    }
    return n;
  }
  if (args.size() == 1 && (a0.kind == Ty::scalar || a0.kind == Ty::matrix)) return n;
  bool matrix_among = false;
  for (int x : args) matrix_among = matrix_among || node(x).ty.kind == Ty::matrix;
  if (!matrix_among && total != t.n * t.m)
    return fail(glsl_name(t) + "(...) has " + std::to_string(total) + " components, not " + std::to_string(t.n * t.m), b), -1;
  return n;
}

int Parser::builtin(const std::string& name, std::size_t b, std::size_t e, std::size_t name_e, std::vector<int> args) {
  const Builtin* bi = find_builtin(name);
  if (!bi) {
    if (unsupported_builtin(name))
      return fail("the GLSL built-in " + name + "() has no " + lang() + " form shadebook translates", b), -1;
    return fail("'" + name + "' is not a function the exported code declares, nor a GLSL built-in", b), -1;
  }
  if (bi->args >= 0 && static_cast<int>(args.size()) != bi->args)
    return fail(name + "() takes " + std::to_string(bi->args) + " arguments here", b), -1;
  if (args.empty()) return fail(name + "() takes arguments", b), -1;
  // The result type.
  Ty widest = node(args[0]).ty;
  for (int x : args) {
    const Ty& t = node(x).ty;
    if (t.components() > widest.components()) {
      Base keep = promote(widest.base, t.base);
      widest = t;
      widest.base = keep;
    } else {
      widest.base = promote(widest.base, t.base);
    }
  }
  const Ty& t0 = node(args[0]).ty;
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
  if (name == "mix" && node(args[2]).ty.base == Base::bool_) r = widest;
  if (name == "atan" && args.size() != 1 && args.size() != 2) return fail("atan() takes one or two arguments", b), -1;
  if (name == "modf") {
    if (!node(args[1]).lvalue) return fail("modf()'s second argument is out and not a variable", b), -1;
    mark_written(args[1]);
  }
  int n = make(NodeKind::builtin, b, e, args, r);
  node(n).op = name;
  node(n).builtin = bi;
  node(n).name_e = name_e;
  node(n).primary = true;
  if (name == "modf") node(n).pure = false;
  return n;
}

// --- statements -----------------------------------------------------------------------------------

int Parser::block() {
  const std::size_t b = peek().b;
  if (!expect("{")) return -1;
  scopes.emplace_back();
  std::vector<int> kids;
  while (!at("}")) {
    if (peek().kind == Lex::end) return fail("the body ends before its '}'", peek().b), -1;
    int s = statement();
    if (s < 0) return -1;
    kids.push_back(s);
  }
  const std::size_t e = take().e;
  scopes.pop_back();
  return make(NodeKind::block, b, e, kids, Ty{});
}

int Parser::sub_statement() {
  scopes.emplace_back();
  int s = statement();
  scopes.pop_back();
  return s;
}

int Parser::declaration(bool global) {
  // [const] [precision] type name [dims] [= init] {, name [dims] [= init]} ;
  const std::size_t b = peek().b;
  std::vector<int> kids;
  bool is_const = false;
  while (at("const") || at("highp") || at("mediump") || at("lowp") || at("precise")) {
    const Lex q = take();
    is_const = is_const || q.text == "const";
    kids.push_back(leaf(q.b, peek().b, NodeKind::qualifier, q.text));
  }
  Ty t;
  int tn = type_name(t);
  if (tn < 0) return -1;
  kids.push_back(tn);
  for (;;) {
    const Lex name = take();
    if (name.kind != Lex::ident) return fail("expected a name in the declaration, not '" + name.text + "'", name.b), -1;
    Ty vt = t;
    array_dims(vt.dims);
    if (failed()) return -1;
    a.declared.push_back(name.text);
    a.declared_at.push_back(name.b);
    int d = leaf(name.b, lx_[pos_ - 1].e, NodeKind::declarator, name.text);
    node(d).ty = vt;
    kids.push_back(d);
    if (at("=")) {
      take();
      const bool list = vt.array() || vt.kind == Ty::structure;
      init_context_ = list;
      int init = assignment();
      init_context_ = false;
      if (init < 0) return -1;
      kids.push_back(init);
      node(d).ref = init;  // its initializer, a kid of the declaration
    }
    if (!global) node(d).sym = declare(name.text, vt, name.b);
    if (at(",")) {
      const Lex c = take();
      kids.push_back(leaf(c.b, c.e, NodeKind::leaf, ","));
      continue;
    }
    const std::size_t e = peek().e;
    if (!expect(";")) return -1;
    int n = make(NodeKind::declaration, b, e, kids, t);
    node(n).op = global ? "global" : "";
    node(n).lvalue = !is_const;
    return n;
  }
}

int Parser::statement() {
  const Lex l = peek();
  if (at("{")) return block();
  if (at(";")) {
    take();
    return leaf(l.b, l.e, NodeKind::empty);
  }
  auto cparen = [&]() -> int {  // the ')' after a condition, a leaf a writer may respell
    const Lex p = peek();
    if (!expect(")")) return -1;
    return leaf(p.b, p.e, NodeKind::leaf, ")");
  };
  if (l.kind == Lex::ident) {
    if (l.text == "if") {
      take();
      if (!expect("(")) return -1;
      int c = expression();
      if (c < 0) return -1;
      int p = cparen();
      if (p < 0) return -1;
      int s = sub_statement();
      if (s < 0) return -1;
      std::vector<int> kids = {c, p, s};
      if (at("else")) {
        const Lex el = take();
        kids.push_back(leaf(el.b, el.e, NodeKind::leaf, "else"));
        int s2 = sub_statement();
        if (s2 < 0) return -1;
        kids.push_back(s2);
      }
      return make(NodeKind::if_, l.b, node(kids.back()).e, kids, Ty{});
    }
    if (l.text == "for") {
      take();
      if (!expect("(")) return -1;
      scopes.emplace_back();
      std::vector<int> kids;
      std::string parts;
      if (is_type_start() || at("const") || at("highp") || at("mediump") || at("lowp")) {
        int d = declaration();
        if (d < 0) return -1;
        kids.push_back(d);
        parts += 'i';
      } else if (!at(";")) {
        int i = expression();
        if (i < 0) return -1;
        node(i).stmt = true;
        kids.push_back(i);
        parts += 'i';
        if (!expect(";")) return -1;
      } else {
        take();
      }
      if (!at(";")) {
        int c = expression();
        if (c < 0) return -1;
        kids.push_back(c);
        parts += 'c';
      }
      if (!expect(";")) return -1;
      if (!at(")")) {
        int s = expression();
        if (s < 0) return -1;
        node(s).stmt = true;
        kids.push_back(s);
        parts += 's';
      }
      int p = cparen();
      if (p < 0) return -1;
      kids.push_back(p);
      int body = statement();
      scopes.pop_back();
      if (body < 0) return -1;
      kids.push_back(body);
      int n = make(NodeKind::for_, l.b, node(body).e, kids, Ty{});
      node(n).op = parts;
      return n;
    }
    if (l.text == "while") {
      take();
      if (!expect("(")) return -1;
      int c = expression();
      if (c < 0) return -1;
      int p = cparen();
      if (p < 0) return -1;
      int s = sub_statement();
      if (s < 0) return -1;
      return make(NodeKind::while_, l.b, node(s).e, {c, p, s}, Ty{});
    }
    if (l.text == "do") {
      take();
      int s = sub_statement();
      if (s < 0 || !expect("while") || !expect("(")) return -1;
      int c = expression();
      if (c < 0) return -1;
      if (!expect(")")) return -1;
      const std::size_t e = peek().e;
      if (!expect(";")) return -1;
      return make(NodeKind::do_, l.b, e, {s, c}, Ty{});
    }
    if (l.text == "switch") {
      take();
      if (!expect("(")) return -1;
      int c = expression();
      if (c < 0) return -1;
      std::vector<int> kids = {c};
      if (!expect(")") || !expect("{")) return -1;
      scopes.emplace_back();
      while (!at("}")) {
        if (peek().kind == Lex::end) return fail("the switch ends before its '}'", peek().b), -1;
        if (at("case")) {
          const Lex k = take();
          int v = conditional();
          if (v < 0) return -1;
          const std::size_t e = peek().e;
          if (!expect(":")) return -1;
          kids.push_back(make(NodeKind::case_, k.b, e, {v}, Ty{}));
        } else if (at("default")) {
          const Lex k = take();
          const std::size_t e = peek().e;
          if (!expect(":")) return -1;
          kids.push_back(leaf(k.b, e, NodeKind::case_, "default"));
        } else {
          int s = statement();
          if (s < 0) return -1;
          kids.push_back(s);
        }
      }
      const std::size_t e = take().e;
      scopes.pop_back();
      return make(NodeKind::switch_, l.b, e, kids, Ty{});
    }
    if (l.text == "return") {
      const Lex r = take();
      std::vector<int> kids;
      if (!at(";")) {
        int v = expression();
        if (v < 0) return -1;
        kids.push_back(v);
      } else if (return_ty_.kind != Ty::void_) {
        return fail("'return;' in a function that returns a value", r.b), -1;
      }
      const std::size_t e = peek().e;
      if (!expect(";")) return -1;
      int n = make(NodeKind::return_, r.b, e, kids, return_ty_);
      return n;
    }
    if (l.text == "break" || l.text == "continue" || l.text == "discard") {
      const Lex j = take();
      const std::size_t e = peek().e;
      if (!expect(";")) return -1;
      return leaf(j.b, e, NodeKind::jump, j.text);
    }
    if (is_type_start() || l.text == "const" || l.text == "highp" || l.text == "mediump" || l.text == "lowp" ||
        l.text == "precise") {
      // A declaration, unless it is a constructor call ("vec3(...).x;" is not one).
      if (!(glsl_type(l.text) && peek(1).text == "(")) return declaration();
    }
  }
  int x = expression();
  if (x < 0) return -1;
  node(x).stmt = true;
  const std::size_t e = peek().e;
  if (!expect(";")) return -1;
  return make(NodeKind::expression, node(x).b, e, {x}, Ty{});
}

}  // namespace

// --- the driver -----------------------------------------------------------------------------------

Translator::Translator(const Selection& s, Writer& w, std::vector<pp::Diagnostic>& errors) : s_(s), w_(w), errors_(errors) {
  w_.tr = this;
}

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
  Parser pp(*this, text, lex(text, toks, 0, toks.size()), name);
  pp.scopes.emplace_back();
  Ty t;
  if (pp.peek().kind != Lex::end) {
    int e = pp.expression();
    if (e >= 0 && pp.peek().kind == Lex::end) t = pp.a.at(e).ty;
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

namespace {

// The writer's pass over a tree: every node in the order it was read (children first).
bool write_nodes(Writer& w, Ast& a) {
  for (std::size_t k = 0; k < a.nodes.size(); ++k)
    if (!w.rewrite(a, static_cast<int>(k))) return false;
  return true;
}

// A piece's root over [0, size) with `kids`.
int add_root(Ast& a, NodeKind k, std::size_t size, std::vector<int> kids) {
  Node root;
  root.kind = k;
  root.b = 0;
  root.e = size;
  root.kids = std::move(kids);
  a.nodes.push_back(std::move(root));
  a.root = static_cast<int>(a.nodes.size()) - 1;
  return a.root;
}

// A function's parameter list and body into the parser's tree: the root, kind function.
void read_function(Parser& pp, std::size_t size, bool prototype) {
  std::vector<int> top;
  pp.scopes.emplace_back();
  // [precision] type name ( params ) { body } | ;
  while (pp.at("highp") || pp.at("mediump") || pp.at("lowp") || pp.at("precise")) {
    const Lex q = pp.take();
    if (q.text != "precise") top.push_back(pp.leaf(q.b, pp.peek().b, NodeKind::qualifier, q.text));
  }
  Ty ret;
  int rn = pp.type_name(ret);
  if (rn >= 0) top.push_back(rn);
  pp.return_ty_ = ret;
  if (!pp.failed()) {
    const Lex name = pp.take();
    top.push_back(pp.leaf(name.b, name.e, NodeKind::leaf, name.text));
    pp.expect("(");
    if (pp.at("void") && pp.peek(1).text == ")") pp.take();
    while (!pp.failed() && !pp.at(")")) {
      std::vector<int> kids;
      const std::size_t b = pp.peek().b;
      std::string dir = "in";
      while (pp.at("const") || pp.at("in") || pp.at("out") || pp.at("inout") || pp.at("highp") || pp.at("mediump") ||
             pp.at("lowp") || pp.at("precise")) {
        const Lex q = pp.take();
        if (q.text == "out" || q.text == "inout") dir = q.text;
        kids.push_back(pp.leaf(q.b, pp.peek().b, NodeKind::qualifier, q.text));
      }
      Ty t;
      int tn = pp.type_name(t);
      if (tn < 0) break;
      kids.push_back(tn);
      std::string pname;
      std::size_t at_b = pp.peek().b;
      if (pp.peek().kind == Lex::ident) {
        const Lex pn = pp.take();
        pname = pn.text;
        pp.array_dims(t.dims);
        pp.a.declared.push_back(pn.text);
        pp.a.declared_at.push_back(pn.b);
      } else {
        pp.array_dims(t.dims);
      }
      int n = pp.make(NodeKind::param, b, pp.lx_[pp.pos_ - 1].e, kids, t);
      pp.node(n).op = pname;
      if (!pname.empty()) pp.node(n).sym = pp.declare(pname, t, at_b, true, dir);
      top.push_back(n);
      if (pp.at(",")) pp.take();
      else break;
    }
    const Lex close = pp.peek();
    if (pp.expect(")")) top.push_back(pp.leaf(close.b, close.e, NodeKind::leaf, ")"));
    if (!pp.failed() && !prototype) {
      int body = pp.block();
      if (body >= 0) top.push_back(body);
    } else if (!pp.failed() && pp.at(";")) {
      const Lex semi = pp.take();
      top.push_back(pp.leaf(semi.b, semi.e, NodeKind::leaf, ";"));
    }
  }
  if (!pp.failed()) add_root(pp.a, NodeKind::function, size, top);
}

void read_structure(Parser& pp, std::size_t size) {
  std::vector<int> top;
  pp.scopes.emplace_back();
  pp.expect("struct");
  const Lex name = pp.take();
  top.push_back(pp.leaf(name.b, name.e, NodeKind::leaf, name.text));
  pp.expect("{");
  while (!pp.failed() && !pp.at("}")) {
    std::vector<int> kids;
    const std::size_t b = pp.peek().b;
    while (pp.at("highp") || pp.at("mediump") || pp.at("lowp")) {
      const Lex q = pp.take();
      kids.push_back(pp.leaf(q.b, pp.peek().b, NodeKind::qualifier, q.text));
    }
    Ty t;
    int tn = pp.type_name(t);
    if (tn < 0) break;
    kids.push_back(tn);
    for (;;) {
      const Lex n = pp.take();
      if (n.kind != Lex::ident) {
        pp.fail("expected a field name", n.b);
        break;
      }
      Ty ft = t;
      pp.array_dims(ft.dims);
      pp.a.declared.push_back(n.text);
      pp.a.declared_at.push_back(n.b);
      int d = pp.leaf(n.b, pp.lx_[pp.pos_ - 1].e, NodeKind::declarator, n.text);
      pp.node(d).ty = ft;
      kids.push_back(d);
      if (pp.at(",")) {
        const Lex c = pp.take();
        kids.push_back(pp.leaf(c.b, c.e, NodeKind::leaf, ","));
        continue;
      }
      const std::size_t e = pp.peek().e;
      if (pp.expect(";")) top.push_back(pp.make(NodeKind::member, b, e, kids, t));
      break;
    }
  }
  const Lex close = pp.peek();
  if (pp.expect("}")) top.push_back(pp.leaf(close.b, close.e, NodeKind::leaf, "}"));
  if (!pp.failed() && !pp.at(";"))
    pp.fail("a struct that declares variables too has no " + pp.lang() + " translation here", pp.peek().b);
  if (!pp.failed()) {
    const Lex semi = pp.take();
    top.push_back(pp.leaf(semi.b, semi.e, NodeKind::leaf, ";"));
    add_root(pp.a, NodeKind::structure, size, top);
  }
}

}  // namespace

std::optional<Ast> Translator::read(const Piece& p, const syntax::Unit& u, const syntax::Declaration& d) {
  const bool fn = d.kind == syntax::DeclKind::function || d.kind == syntax::DeclKind::prototype;
  const std::string what = fn ? d.name + (p.file ? " (" + p.file->name + ":" + std::to_string(p.file->unit().decls[p.decl].line) + ")" : "")
                           : d.kind == syntax::DeclKind::structure ? "struct " + d.name
                           : d.kind == syntax::DeclKind::macro     ? "#define " + d.name
                                                                   : d.name;
  if (fn) {
    Parser pp(*this, p.text, lex(u.text, u.tokens, d.first_token, d.end_token), what);
    read_function(pp, p.text.size(), d.kind == syntax::DeclKind::prototype);
    return std::move(pp.a);
  }
  if (d.kind == syntax::DeclKind::structure) {
    Parser pp(*this, p.text, lex(u.text, u.tokens, d.first_token, d.end_token), what);
    read_structure(pp, p.text.size());
    return std::move(pp.a);
  }
  if (d.kind == syntax::DeclKind::variable) {
    Parser pp(*this, p.text, lex(u.text, u.tokens, d.first_token, d.end_token), what);
    pp.scopes.emplace_back();
    int n = pp.declaration(true);
    if (n >= 0) add_root(pp.a, NodeKind::root, p.text.size(), {n});
    return std::move(pp.a);
  }
  if (d.kind == syntax::DeclKind::macro && d.keyword == "define" && !g.function_macros.count(d.name)) {
    // The replacement's tokens, after the name.
    std::uint32_t k = d.first_token + 1;
    while (k < u.tokens.size() && u.tokens[k].in_directive &&
           !(u.tokens[k].kind == syntax::TokenKind::identifier && u.tokens[k].text(u.text) == d.name))
      ++k;
    std::uint32_t end = k + 1;
    while (end < u.tokens.size() && u.tokens[end].in_directive) ++end;
    std::vector<syntax::Token> inner(u.tokens.begin() + k + 1, u.tokens.begin() + end);
    for (auto& t : inner) t.in_directive = false;
    std::vector<Lex> lx = lex(u.text, inner, 0, inner.size());
    Parser pp(*this, p.text, lx, what);
    if (lx.size() == 1) {  // an empty macro
      add_root(pp.a, NodeKind::macro, p.text.size(), {});
      return std::move(pp.a);
    }
    pp.scopes.emplace_back();
    int e = pp.expression();
    if ((e < 0 || pp.peek().kind != Lex::end) && (w_.glsl_identity() || !w_.macro_needs_value())) {
      Ast kept;
      kept.src = p.text;
      add_root(kept, NodeKind::macro, p.text.size(), {});
      return kept;
    }
    if (e < 0 || pp.peek().kind != Lex::end) {
      Ast bad;
      bad.src = p.text;
      bad.error = "its replacement ('" + g.macros[d.name] + "') is not an expression, and has no " +
                  std::string(w_.language()) + " translation here";
      bad.error_at = lx.front().b;
      return bad;
    }
    pp.a.at(e).stmt = true;
    add_root(pp.a, NodeKind::macro, p.text.size(), {e});
    pp.a.at(pp.a.root).op = d.name;
    return std::move(pp.a);
  }
  return std::nullopt;
}

void Translator::check_names(const Piece& p, const Ast& a, const std::string& what) {
  for (std::size_t i = 0; i < a.declared.size(); ++i) {
    const std::string& n = a.declared[i];
    auto r = s_.renames.find(n);
    const std::string now = r == s_.renames.end() ? n : r->second;
    if (std::string why = w_.reserved_why(now); !why.empty()) error(p, a.declared_at[i], what, why);
  }
}

std::string Translator::declaration(const Piece& p, const syntax::Unit& u, const syntax::Declaration& d) {
  if (auto t = w_.untyped(p, u, d, *this)) return *t;
  const bool fn = d.kind == syntax::DeclKind::function || d.kind == syntax::DeclKind::prototype;
  const std::string what = fn ? d.name + (p.file ? " (" + p.file->name + ":" + std::to_string(p.file->unit().decls[p.decl].line) + ")" : "")
                           : d.kind == syntax::DeclKind::structure ? "struct " + d.name
                           : d.kind == syntax::DeclKind::macro     ? "#define " + d.name
                                                                   : d.name;
  std::optional<Ast> a = read(p, u, d);
  if (!a) {
    if (w_.glsl_identity()) return p.text;
    error(p, u.tokens[d.first_token].offset, d.name, "this declaration has no " + std::string(w_.language()) + " translation");
    return "";
  }
  w_.error.clear();
  if (a->failed() || !write_nodes(w_, *a)) {
    const bool parse = a->failed();
    error(p, parse ? a->error_at : w_.error_at, what, parse ? a->error : w_.error);
    return "";
  }
  if (d.kind != syntax::DeclKind::macro) check_names(p, *a, what);
  std::vector<Anchor> anchors;
  std::string out;
  emit_into(*a, a->root, out, &anchors);
  if (fn || d.kind == syntax::DeclKind::structure) out = align(p.text, std::move(out), anchors);
  return w_.finish(p, d, *a, std::move(out));
}

std::string Translator::piece_text(const Piece& p) {
  if (p.kind == Piece::Kind::header) return w_.header(p);
  if (p.kind == Piece::Kind::conditional) {
    if (auto t = w_.conditional(p, *this)) return *t;
    if (w_.glsl_identity()) return p.text;
    for (const auto& t : syntax::tokenize(p.text))
      if (t.kind == syntax::TokenKind::identifier && glsl_only_name(t.text(p.text))) {
        error(p, t.offset, "", "the conditional '" + std::string(p.text.substr(0, p.text.find('\n'))) + "' tests '" +
                                   std::string(t.text(p.text)) + "', which only GLSL defines: it has no " +
                                   std::string(w_.language()) + " meaning");
        return "";
      }
    return p.text;
  }
  const syntax::Unit u = syntax::parse(p.text);
  // The declaration: the last top-level one in the piece (its doc comment comes before it).
  const syntax::Declaration* d = nullptr;
  for (const auto& x : u.decls) d = &x;
  if (!d) return p.text;
  if (w_.skipping()) return "";
  return declaration(p, u, *d);
}

std::string Translator::run(bool item_guards) {
  if (!collected_) collect();
  collected_ = true;
  std::string out;
  for (const auto& p : s_.pieces) {
    std::string t = piece_text(p);
    if (t.empty() && p.kind != Piece::Kind::header) continue;
    if (item_guards) t = guard_item(t, item_guard(s_, p));
    const bool ends_blank = out.size() >= 2 && out.compare(out.size() - 2, 2, "\n\n") == 0;
    if (p.blank_before && !out.empty() && !ends_blank) out += "\n";
    out += t;
  }
  return w_.finish_all(std::move(out));
}

std::optional<std::string> Writer::untyped(const Piece& p, const syntax::Unit& u, const syntax::Declaration& d,
                                           Translator& t) {
  switch (d.kind) {
    case syntax::DeclKind::precision:
    case syntax::DeclKind::directive:
    case syntax::DeclKind::block: return p.text;
    case syntax::DeclKind::macro:
      if (d.keyword != "define" || t.g.function_macros.count(d.name)) return p.text;
      return std::nullopt;
    case syntax::DeclKind::variable:
      // A global with a storage qualifier ("uniform vec3 u;") is GLSL's own.
      if (!glsl_type(u.tokens[d.first_token].text(u.text)) && !t.g.structs.count(std::string(u.tokens[d.first_token].text(u.text))) &&
          u.tokens[d.first_token].text(u.text) != "const" && u.tokens[d.first_token].text(u.text) != "highp" &&
          u.tokens[d.first_token].text(u.text) != "mediump" && u.tokens[d.first_token].text(u.text) != "lowp")
        return p.text;
      return std::nullopt;
    default: return std::nullopt;
  }
}

bool Writer::rename_callee(Ast& a, int k, const std::string& name) {
  if (name == a.at(k).op) return true;
  Node leaf;
  leaf.kind = NodeKind::leaf;
  leaf.b = a.at(k).b;
  leaf.e = a.at(k).name_e;
  leaf.replace = true;
  leaf.text = name;
  a.nodes.push_back(std::move(leaf));
  a.at(k).kids.insert(a.at(k).kids.begin(), static_cast<int>(a.nodes.size()) - 1);
  return true;
}

std::string Writer::whole_compare(const Ast& a, const Node& n) {
  const std::string& op = n.op;
  const Ty& ta = a.at(n.kids[0]).ty;
  if (ta.kind == Ty::vector) return std::string(op == "==" ? "all(" : "any(") + kid(0) + " " + op + " " + kid(1) + ")";
  if (ta.kind != Ty::matrix) return "";
  const std::string ka = K(a, n, 0), kb = K(a, n, 1);
  std::string t = "(";
  for (int r = 0; r < ta.n; ++r)
    t += std::string(r ? (op == "==" ? " && " : " || ") : "") + (op == "==" ? "all(" : "any(") + ka + "[" +
         std::to_string(r) + "] " + op + " " + kb + "[" + std::to_string(r) + "])";
  return t + ")";
}

std::string Writer::xyzw_swizzle(const std::string& letters) {
  static const char* stpq = "stpq";
  if (letters.find_first_not_of(stpq) != std::string::npos) return "";
  std::string h = letters;
  for (char& c : h) c = "xyzw"[std::strchr(stpq, c) - stpq];
  return h;
}

std::unique_ptr<Writer> make_glsl_writer() { return std::make_unique<Writer>(); }

}  // namespace shadebook::exporter::translate

namespace shadebook::exporter {

std::string glsl_round_trip(const Selection& s, std::vector<pp::Diagnostic>& errors) {
  auto w = translate::make_glsl_writer();
  translate::Translator t(s, *w, errors);
  return t.run(false);
}

}  // namespace shadebook::exporter
