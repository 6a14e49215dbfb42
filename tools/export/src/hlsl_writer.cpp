// The HLSL writer of the translator (translate.hpp): what HLSL spells differently from the GLSL
// the front end read, node by node (shadebook/export/hlsl.hpp lists it).
#include <cstring>

#include "shadebook/export/hlsl.hpp"
#include "translate.hpp"

namespace shadebook::exporter {
namespace translate {
namespace {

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

// A GLSL type's zero and one, spelt for HLSL.
std::string zero_of(Base b) { return b == Base::bool_ ? "false" : b == Base::float_ ? "0.0f" : b == Base::double_ ? "0.0L" : b == Base::uint_ ? "0u" : "0"; }
std::string one_of(Base b) { return b == Base::bool_ ? "true" : b == Base::float_ ? "1.0f" : b == Base::double_ ? "1.0L" : b == Base::uint_ ? "1u" : "1"; }

const char* const kMatrixNote =
    "// HLSL: a matrix here is GLSL's with each GLSL column an HLSL row (m[i] is column i in both), so\n"
    "// GLSL's m * v is mul(v, m) in HLSL, v * m is mul(m, v), and m * n is mul(n, m).\n";

bool has_matrix(const FnSig& f) {
  if (f.ret.kind == Ty::matrix) return true;
  for (const auto& p : f.params)
    if (p.kind == Ty::matrix) return true;
  return false;
}

class HlslWriter : public Writer {
 public:
  explicit HlslWriter(std::string model) : sm_(std::move(model)) {}
  std::string_view language() const override { return "HLSL"; }
  bool glsl_identity() const override { return false; }

  bool rewrite(Ast& a, int k) override {
    Node& n = a.at(k);
    switch (n.kind) {
      case NodeKind::qualifier:
        if (n.op == "highp" || n.op == "mediump" || n.op == "lowp") replace(n, "");  // HLSL has no precisions
        return true;
      case NodeKind::type:
        if (hlsl_name(n.ty) != n.op) replace(n, hlsl_name(n.ty));
        return true;
      case NodeKind::literal: return literal(n);
      case NodeKind::assign: return assign(a, n);
      case NodeKind::ternary:
        if (!a.at(n.kids[1]).pure || !a.at(n.kids[2]).pure) {
          if (sm5())
            return fail("an operand of '?:' has a side effect: HLSL before 2021 (shader model 5.0) evaluates both; write an if", n.name_e);
          needs_sm6_ = true;
        }
        return true;
      case NodeKind::binary: return binary(a, n);
      case NodeKind::swizzle:
        if (std::string h = xyzw_swizzle(n.op); !h.empty()) replace(a.at(n.kids[1]), h);
        return true;
      case NodeKind::length:
        if (n.op.empty()) return fail("'.length()' of an array without a size has no HLSL form", n.name_e);
        templ(n, n.op);
        return true;
      case NodeKind::constructor: return constructor(a, n);
      case NodeKind::builtin: return builtin(a, n);
      case NodeKind::declaration:
        // A GLSL global is the invocation's own; in HLSL a global without `static` is a uniform.
        if (n.op == "global") n.before = "static ";
        return true;
      default: return true;
    }
  }

  std::string finish(const Piece& p, const syntax::Declaration& d, const Ast& a, std::string out) override {
    // A function of matrices says how an HLSL caller multiplies them: above its signature.
    if (d.kind != syntax::DeclKind::function) return out;
    if (auto f = signature_of(d, tr->g); f && has_matrix(*f)) {
      // The emission keeps the doc comment's bytes: the signature's line starts at the same offset.
      std::size_t line_start = a.at(a.at(a.root).kids.front()).b;
      while (line_start > 0 && p.text[line_start - 1] != '\n') --line_start;
      out.insert(line_start, kMatrixNote);
    }
    return out;
  }

  std::string finish_all(std::string out) override {
    const std::string need = needs_sm6_ ? "6.0" : "5.0";
    for (std::size_t at; (at = out.find('\x02')) != std::string::npos;) out.replace(at, 1, need);
    return out;
  }

  std::string reserved_why(std::string_view now) const override {
    if (!hlsl::reserved(now)) return "";
    return "'" + std::string(now) + "' is a keyword, reserved word or intrinsic of HLSL and cannot name a variable there";
  }

  std::optional<std::string> untyped(const Piece& p, const syntax::Unit& u, const syntax::Declaration& d,
                                     Translator& t) override {
    const std::size_t at = u.tokens[d.first_token].offset;
    switch (d.kind) {
      case syntax::DeclKind::precision: return "";  // HLSL has no precisions: float is 32-bit
      case syntax::DeclKind::directive:
        if (d.keyword == "extension" || d.keyword == "version" || d.keyword == "pragma") return "";
        return p.text;
      case syntax::DeclKind::block:
        t.error(p, at, d.name.empty() ? "interface block" : d.name,
                "a GLSL interface block (uniform or buffer block) has no HLSL form in shadebook's export: HLSL's cbuffer "
                "packs and binds differently; declare one of these fields in your shader and call the functions with them");
        return "";
      case syntax::DeclKind::macro:
        if (d.keyword != "define") return p.text;  // #undef
        if (t.g.function_macros.count(d.name)) {
          t.error(p, at, "#define " + d.name, "a function-like macro has no HLSL translation here");
          return "";
        }
        return std::nullopt;
      case syntax::DeclKind::variable: {
        static const std::set<std::string> storage = {"uniform", "in", "out", "inout", "buffer", "shared", "attribute",
                                                      "varying", "layout", "flat", "smooth", "noperspective", "centroid",
                                                      "invariant", "coherent", "volatile", "restrict", "readonly", "writeonly"};
        const std::string w(u.tokens[d.first_token].text(u.text));
        if (storage.count(w)) {
          t.error(p, at, d.name, "a GLSL '" + w + "' variable has no HLSL form in an exported library (HLSL's "
                                 "resources and stage inputs are the shader's own)");
          return "";
        }
        return std::nullopt;
      }
      default: return std::nullopt;
    }
  }

  std::string header(const Piece& p) override {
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
        // piece is translated: finish_all() fills it in).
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

 private:
  std::string sm_;
  bool needs_sm6_ = false;  // the text relies on shader model 6.0 (HLSL 2021's short-circuit)
  bool sm5() const { return sm_ == "5.0"; }

  bool literal(Node& n) {
    std::string h = n.op;
    if (is_float_literal(h)) {
      if (h.size() > 2 && (h.substr(h.size() - 2) == "lf" || h.substr(h.size() - 2) == "LF")) h = h.substr(0, h.size() - 2) + "L";
      else if (h.back() != 'f' && h.back() != 'F') h += "f";  // HLSL folds an unsuffixed literal in double; GLSL's is a float
    }
    if (h != n.op) replace(n, h);
    return true;
  }

  bool assign(Ast& a, Node& n) {
    const Ty lt = a.at(n.kids[0]).ty, rt = a.at(n.kids[1]).ty;
    if (n.op == "*=" && (lt.kind == Ty::matrix || rt.kind == Ty::matrix)) {
      // m *= n is m = m * n; v *= m is v = v * m: the product in HLSL's order.
      if (!a.at(n.kids[0]).pure) return fail("'*=' of a matrix with a side effect on its left has no HLSL form here", n.name_e);
      if (lt.kind == Ty::matrix && rt.kind == Ty::matrix) return templ(n, kid(0) + " = mul(" + kid(1) + ", " + kid(0) + ")");
      if (lt.kind == Ty::vector && rt.kind == Ty::matrix) return templ(n, kid(0) + " = mul(" + kid(1) + ", " + kid(0) + ")");
      // a matrix times a scalar stays component-wise
    }
    return true;
  }

  bool binary(Ast& a, Node& n) {
    const std::string& op = n.op;
    const Node &x = a.at(n.kids[0]), &y = a.at(n.kids[1]);
    const Ty ta = x.ty, tb = y.ty;
    if (op == "&&" || op == "||" || op == "^^") {
      if (op != "^^" && !y.pure) {
        if (sm5())
          return fail("the right operand of '" + op + "' has a side effect: HLSL before 2021 (shader model 5.0) evaluates it "
                      "whatever the left one is; write an if", n.name_e);
        needs_sm6_ = true;
      }
      if (op == "^^") templ(n, "(" + kid(0) + " != " + kid(1) + ")");  // HLSL has no ^^
      return true;
    }
    if (op == "==" || op == "!=") {
      if (ta.kind == Ty::structure || tb.kind == Ty::structure)
        return fail("'" + op + "' of structs has no HLSL form (HLSL compares no structs); compare the fields", n.name_e);
      // GLSL compares whole vectors and matrices; HLSL's == is per component.
      if (ta.kind == Ty::matrix && (!x.pure || !y.pure))
        return fail("'" + op + "' of matrices with a side effect has no HLSL form here", n.name_e);
      if (std::string t = whole_compare(a, n); !t.empty()) templ(n, t);
      return true;
    }
    if (op == "*" && (ta.kind == Ty::matrix || tb.kind == Ty::matrix) && ta.kind != Ty::scalar && tb.kind != Ty::scalar)
      return templ(n, "mul(" + kid(1) + ", " + kid(0) + ")");  // HLSL's order for matrices whose rows are GLSL's columns
    return true;
  }

  bool constructor(Ast& a, Node& n) {
    const int self = static_cast<int>(&n - a.nodes.data());
    const Ty t = n.ty;
    if (t.array())
      return fail("the array constructor " + glsl_name(t) + "(...) has no HLSL form here (an initializer list { ... } "
                  "is HLSL's, in a declaration)", n.b);
    const std::string hn = hlsl_name(t);
    auto list = [&] {
      std::string s;
      for (std::size_t i = 0; i < n.kids.size(); ++i) s += (i ? ", " : "") + kid(static_cast<int>(i));
      return s;
    };
    if (t.kind == Ty::structure) {
      // HLSL has no constructors of structs: an initializer list, which a declaration takes.
      if (!n.in_init)
        return fail("the struct constructor " + t.name + "(...) has no HLSL form outside a declaration's initializer "
                    "(HLSL initialises a struct with { ... } there only)", n.b);
      return templ(n, "{" + list() + "}");
    }
    const std::size_t count = n.kids.size();
    const Ty a0 = a.at(n.kids[0]).ty;
    const std::string xyzw = "xyzw";
    int total = 0;
    for (int x : n.kids) total += a.at(x).ty.components();
    if (t.kind == Ty::scalar) {
      if (a0.kind == Ty::vector) return templ(n, hn + "(" + K(a, n, 0) + ".x)");  // float(v): its first component
      if (a0.kind == Ty::matrix) return templ(n, hn + "(" + K(a, n, 0) + "[0].x)");
      return rename_callee(a, self, hn);
    }
    if (t.kind == Ty::vector) {
      if (count == 1 && a0.kind == Ty::scalar) {
        // A splat. HLSL's constructors take every component; a cast splats any expression.
        const Node& an = a.at(n.kids[0]);
        if (an.primary && an.pure && an.kids.empty()) {
          std::string s = hn + "(";
          for (int i = 0; i < t.n; ++i) s += (i ? ", " : "") + kid(0);
          return templ(n, s + ")");
        }
        return templ(n, "(" + hn + ")" + K(a, n, 0));
      }
      if (count == 1 && a0.kind == Ty::vector && a0.n > t.n) {
        // Truncation: the first components.
        const std::string sw = xyzw.substr(0, static_cast<std::size_t>(t.n));
        if (a0.base == t.base) return templ(n, K(a, n, 0) + "." + sw);
        return templ(n, hn + "(" + K(a, n, 0) + "." + sw + ")");
      }
      if (count == 1 && a0.kind == Ty::matrix) return fail(glsl_name(t) + "(" + glsl_name(a0) + ") has no HLSL form here", n.b);
      if (total > t.n) {
        // GLSL drops the last argument's extra components; HLSL wants exactly n.
        const int extra = total - t.n;
        const Ty last = a.at(n.kids.back()).ty;
        std::string s = hn + "(";
        for (std::size_t i = 0; i < count; ++i)
          s += (i ? ", " : "") + (i + 1 < count ? kid(static_cast<int>(i))
                                                : K(a, n, i) + "." + xyzw.substr(0, static_cast<std::size_t>(last.n - extra)));
        return templ(n, s + ")");
      }
      return rename_callee(a, self, hn);
    }
    // Matrices (t.n columns of t.m rows in GLSL: HLSL's t.n rows of t.m).
    if (count == 1 && a0.kind == Ty::scalar) {
      // The diagonal, written out: HLSL's (floatNxM)s would fill every element.
      if (!a.at(n.kids[0]).pure) return fail(glsl_name(t) + "(s) with a side effect in s has no HLSL form here", n.b);
      std::string s = hn + "(";
      for (int c = 0; c < t.n; ++c)
        for (int r = 0; r < t.m; ++r) s += std::string(c || r ? ", " : "") + (c == r ? K(a, n, 0) : zero_of(t.base));
      return templ(n, s + ")");
    }
    if (count == 1 && a0.kind == Ty::matrix) {
      if (a0.n == t.n && a0.m == t.m) return rename_callee(a, self, hn);
      if (a0.n >= t.n && a0.m >= t.m) return templ(n, "(" + hn + ")" + K(a, n, 0));  // the upper-left part, as GLSL takes it
      if (!a.at(n.kids[0]).pure) return fail(glsl_name(t) + "(" + glsl_name(a0) + ") with a side effect has no HLSL form here", n.b);
      // A larger matrix: the argument where it has elements, the identity's elsewhere.
      std::string s = hn + "(";
      for (int c = 0; c < t.n; ++c) {
        std::string col = base_name(t.base) + std::to_string(t.m) + "(";
        for (int r = 0; r < t.m; ++r) {
          col += r ? ", " : "";
          if (c < a0.n && r < a0.m) col += K(a, n, 0) + "[" + std::to_string(c) + "]." + xyzw[static_cast<std::size_t>(r)];
          else col += c == r ? one_of(t.base) : zero_of(t.base);
        }
        s += (c ? ", " : "") + col + ")";
      }
      return templ(n, s + ")");
    }
    for (int x : n.kids)
      if (a.at(x).ty.kind == Ty::matrix)
        return fail("a matrix among several arguments of " + glsl_name(t) + "(...) has no HLSL form here", a.at(x).b);
    return rename_callee(a, self, hn);  // GLSL's columns in order are HLSL's rows in order
  }

  bool builtin(Ast& a, Node& n) {
    const Builtin* bi = n.builtin;
    const std::string& name = n.op;
    const int self = static_cast<int>(&n - a.nodes.data());
    if (std::string(bi->hlsl).empty()) {
      std::string why = name == "roundEven" ? " (HLSL's round does not say how it rounds halves)"
                        : name == "frexp"   ? " (HLSL's frexp gives a float exponent)"
                                            : " (HLSL has no such intrinsic)";
      return fail("the GLSL built-in " + name + "() has no HLSL form" + why, n.b);
    }
    if (name == "mix" && a.at(n.kids[2]).ty.base == Base::bool_) {
      // mix(x, y, b) selects: y where b is true.
      if (!sm5())
        return fail("mix() with a bool selector needs HLSL 2021's select() under shader model 6.0, which glslang's HLSL "
                    "front end does not compile, so shadebook cannot prove it", n.b);
      return templ(n, "(" + kid(2) + " ? " + kid(1) + " : " + kid(0) + ")");
    }
    const std::string h = bi->hlsl;
    if (name == "atan" && n.kids.size() == 2) return rename_callee(a, self, "atan2");
    if (name == "mod") {
      // GLSL's mod is x - y * floor(x / y); HLSL's fmod truncates (another sign for negative x / y).
      for (int x : n.kids)
        if (!a.at(x).pure) return fail("mod() of an expression with a side effect has no HLSL form here", n.b);
      return templ(n, "(" + K(a, n, 0) + " - " + K(a, n, 1) + " * floor(" + K(a, n, 0) + " / " + K(a, n, 1) + "))");
    }
    if (h == "<" || h == "<=" || h == ">" || h == ">=" || h == "==" || h == "!=" || h == "*")
      return templ(n, "(" + K(a, n, 0) + " " + h + " " + K(a, n, 1) + ")");
    if (h == "!") return templ(n, "(!" + K(a, n, 0) + ")");
    if (h != name) return rename_callee(a, self, h);
    return true;
  }
};

}  // namespace

std::unique_ptr<Writer> make_hlsl_writer(const std::string& shader_model) { return std::make_unique<HlslWriter>(shader_model); }

}  // namespace translate

std::string hlsl_type_name(std::string_view glsl_type_name) {
  const std::optional<translate::Ty> t = translate::glsl_type(glsl_type_name);
  return t ? translate::hlsl_name(*t) : std::string(glsl_type_name);
}

std::string hlsl_translate(const Selection& s, const std::string& shader_model, std::vector<pp::Diagnostic>& errors,
                           bool item_guards) {
  auto w = translate::make_hlsl_writer(shader_model);
  translate::Translator t(s, *w, errors);
  return t.run(item_guards);
}

}  // namespace shadebook::exporter
