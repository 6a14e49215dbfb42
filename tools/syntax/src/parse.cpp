// Top-level declarations from the tokens: statements split at ';' and at the closing brace of a
// function body, classified by their shape, with their spans, doc comments and conditionals.
#include <algorithm>

#include "shadebook/syntax/syntax.hpp"

namespace shadebook::syntax {
namespace {

bool qualifier(std::string_view w) {
  return w == "const" || w == "in" || w == "out" || w == "inout" || w == "highp" || w == "mediump" || w == "lowp" ||
         w == "precise" || w == "uniform" || w == "buffer" || w == "shared" || w == "attribute" || w == "varying" ||
         w == "flat" || w == "smooth" || w == "noperspective" || w == "centroid" || w == "sample" || w == "patch" ||
         w == "invariant" || w == "coherent" || w == "volatile" || w == "restrict" || w == "readonly" ||
         w == "writeonly";
}

// The physical line where a token ends (comments may span lines).
std::uint32_t end_line(std::string_view s, const Token& t) {
  std::uint32_t l = t.line;
  for (std::size_t k = t.offset; k < t.offset + t.size; ++k)
    if (s[k] == '\n') ++l;
  return l;
}

class Parser {
 public:
  explicit Parser(std::string_view text) : s_(text) {
    u_.text = text;
    tokenize(text, u_.tokens);
  }

  Unit run() {
    const auto& toks = u_.tokens;
    header_comment_ = first_comment();
    std::size_t i = 0;
    while (i < toks.size()) {
      const Token& t = toks[i];
      if (t.kind == TokenKind::comment || t.in_directive) {
        ++i;
        continue;
      }
      if (t.kind == TokenKind::directive) {
        i = directive(i);
        continue;
      }
      i = statement(i);
    }
    if (!conds_.empty()) u_.balanced = false;
    find_guard();
    return std::move(u_);
  }

 private:
  std::string_view s_;
  Unit u_;
  std::size_t header_comment_ = static_cast<std::size_t>(-1);  // token index of the file's header
  struct Open {
    std::uint32_t open;    // decl index of the #if
    std::uint32_t branch;  // decl index of the current branch's directive
  };
  std::vector<Open> conds_;

  std::string_view text(const Token& t) const { return t.text(s_); }

  std::size_t first_comment() const {
    if (u_.tokens.empty() || u_.tokens[0].kind != TokenKind::comment) return static_cast<std::size_t>(-1);
    return 0;
  }

  std::vector<std::uint32_t> chain() const {
    std::vector<std::uint32_t> c;
    for (const auto& o : conds_) c.push_back(o.branch);
    return c;
  }

  // The token after the directive at `i` (its inner tokens skipped).
  std::size_t after_directive(std::size_t i) const {
    std::size_t k = i + 1;
    while (k < u_.tokens.size() && u_.tokens[k].in_directive) ++k;
    return k;
  }

  std::size_t directive(std::size_t i) {
    const Token& t = u_.tokens[i];
    Declaration d;
    DirectiveText dt = directive_text(s_, t);
    d.keyword = dt.keyword;
    d.first_token = static_cast<std::uint32_t>(i);
    d.end_token = static_cast<std::uint32_t>(after_directive(i));
    const std::string& k = d.keyword;
    auto first_word = [&]() {
      std::size_t a = 0;
      while (a < dt.rest.size() && (dt.rest[a] == ' ' || dt.rest[a] == '\t')) ++a;
      std::size_t b = a;
      while (b < dt.rest.size() && ident_char(dt.rest[b])) ++b;
      return dt.rest.substr(a, b - a);
    };
    const std::uint32_t index = static_cast<std::uint32_t>(u_.decls.size());
    if (k == "define" || k == "undef") {
      d.kind = DeclKind::macro;
      d.name = first_word();
      if (!d.name.empty()) d.names.push_back(d.name);
      d.conditions = chain();
    } else if (k == "if" || k == "ifdef" || k == "ifndef") {
      d.kind = DeclKind::conditional;
      if (k != "if") d.name = first_word();
      d.conditions = chain();
      d.group_open = index;
      conds_.push_back({index, index});
    } else if (k == "elif" || k == "else") {
      d.kind = DeclKind::conditional;
      if (!conds_.empty()) {
        d.group_open = conds_.back().open;
        conds_.back().branch = index;
        d.conditions = chain();
        d.conditions.pop_back();
      } else {
        u_.balanced = false;
      }
    } else if (k == "endif") {
      d.kind = DeclKind::conditional;
      if (!conds_.empty()) {
        d.group_open = conds_.back().open;
        conds_.pop_back();
        d.conditions = chain();
        for (std::size_t x = d.group_open; x < u_.decls.size(); ++x) {
          Declaration& g = u_.decls[x];
          if (g.kind == DeclKind::conditional && g.group_open == d.group_open && g.conditions.size() == conds_.size())
            g.group_close = index;
        }
        d.group_close = index;
      } else {
        u_.balanced = false;
      }
    } else {
      d.kind = DeclKind::directive;
      d.conditions = chain();
    }
    finish(d);
    u_.decls.push_back(std::move(d));
    return after_directive(i);
  }

  // A statement from token i: to ';' at depth 0, or to the '}' closing a function body or a
  // struct/block body that a ';' does not follow in time (unbalanced text ends at the end).
  std::size_t statement(std::size_t i) {
    const auto& toks = u_.tokens;
    Declaration d;
    d.first_token = static_cast<std::uint32_t>(i);
    d.conditions = chain();
    int braces = 0, parens = 0;
    std::size_t last_code = i;      // the previous code token
    std::size_t body_open = 0;
    bool function = false;
    std::size_t k = i;
    for (; k < toks.size(); ++k) {
      const Token& t = toks[k];
      if (t.kind == TokenKind::comment || t.in_directive) continue;
      if (t.kind == TokenKind::directive) {
        if (braces > 0 || parens > 0) {
          d.has_directive = true;
          continue;
        }
        break;  // a directive ends a statement that never got its ';'
      }
      if (t.kind == TokenKind::punct) {
        const char c = s_[t.offset];
        if (c == '(') {
          ++parens;
        } else if (c == ')') {
          if (--parens < 0) parens = 0, u_.balanced = false;
        } else if (c == '{') {
          if (braces == 0 && parens == 0 && k > i && toks[last_code].is(s_, ')') && !has_word(i, k, "struct")) {
            function = true;
            body_open = k;
          }
          ++braces;
        } else if (c == '}') {
          if (--braces < 0) {
            braces = 0;
            u_.balanced = false;
          }
          if (braces == 0 && function) {
            d.body_open = static_cast<std::uint32_t>(body_open);
            d.body_close = static_cast<std::uint32_t>(k);
            last_code = k;
            ++k;
            break;
          }
        } else if (c == ';' && braces == 0 && parens == 0) {
          last_code = k;
          ++k;
          break;
        }
      }
      last_code = k;
    }
    if (k >= toks.size() && (braces != 0 || parens != 0)) u_.balanced = false;
    d.end_token = static_cast<std::uint32_t>(last_code + 1);
    classify(d, function);
    finish(d);
    u_.decls.push_back(std::move(d));
    return k;
  }

  bool has_word(std::size_t from, std::size_t to, std::string_view w) const {
    for (std::size_t x = from; x < to; ++x)
      if (u_.tokens[x].kind == TokenKind::identifier && !u_.tokens[x].in_directive && text(u_.tokens[x]) == w) return true;
    return false;
  }

  // The code tokens (no comments, no directives) of [from, to).
  std::vector<std::size_t> code(std::size_t from, std::size_t to) const {
    std::vector<std::size_t> out;
    for (std::size_t x = from; x < to; ++x) {
      const Token& t = u_.tokens[x];
      if (t.kind == TokenKind::comment || t.kind == TokenKind::directive || t.in_directive) continue;
      out.push_back(x);
    }
    return out;
  }

  std::string join(const std::vector<std::size_t>& c, std::size_t a, std::size_t b) const {
    std::string out;
    for (std::size_t x = a; x < b; ++x) out += text(u_.tokens[c[x]]);
    return out;
  }

  bool is_punct(const std::vector<std::size_t>& c, std::size_t x, char p) const {
    return x < c.size() && u_.tokens[c[x]].is(s_, p);
  }
  bool is_ident(const std::vector<std::size_t>& c, std::size_t x) const {
    return x < c.size() && u_.tokens[c[x]].kind == TokenKind::identifier;
  }
  std::string word(const std::vector<std::size_t>& c, std::size_t x) const {
    return x < c.size() ? std::string(text(u_.tokens[c[x]])) : std::string();
  }

  // Index in c of the token matching the bracket at `x` (c.size() when unmatched).
  std::size_t match(const std::vector<std::size_t>& c, std::size_t x) const {
    const char open = s_[u_.tokens[c[x]].offset];
    const char close = open == '(' ? ')' : open == '[' ? ']' : '}';
    int depth = 0;
    for (std::size_t y = x; y < c.size(); ++y) {
      if (is_punct(c, y, open)) ++depth;
      else if (is_punct(c, y, close) && --depth == 0) return y;
    }
    return c.size();
  }

  // "qualifiers type name [array]" from c[a, b): one parameter or one struct member.
  void declarator(const std::vector<std::size_t>& c, std::size_t a, std::size_t b, std::vector<std::string>& quals,
                  std::string& type, std::string& name, std::string& array) const {
    std::size_t x = a;
    while (x < b && is_ident(c, x) && qualifier(word(c, x)) && x + 1 < b) {
      quals.push_back(word(c, x));
      ++x;
    }
    if (x < b && is_ident(c, x) && word(c, x) == "layout" && is_punct(c, x + 1, '(')) {
      std::size_t e = match(c, x + 1);
      quals.push_back(join(c, x, std::min(b, e + 1)));
      x = e + 1;
      while (x < b && is_ident(c, x) && qualifier(word(c, x)) && x + 1 < b) quals.push_back(word(c, x++));
    }
    if (x < b) type = word(c, x++);
    if (x < b && is_punct(c, x, '[')) {  // "float[3] a"
      std::size_t e = std::min(b, match(c, x) + 1);
      type += join(c, x, e);
      x = e;
    }
    if (x < b && is_ident(c, x)) name = word(c, x++);
    if (x < b) array = join(c, x, b);
  }

  void classify(Declaration& d, bool function) {
    const std::vector<std::size_t> c = code(d.first_token, d.end_token);
    if (c.empty()) return;
    const std::string first = word(c, 0);
    // Where the statement's braces and top-level parentheses are.
    std::size_t brace = c.size(), paren = c.size(), assign = c.size();
    {
      int p = 0;
      for (std::size_t x = 0; x < c.size(); ++x) {
        if (is_punct(c, x, '{') && p == 0) {
          brace = x;
          break;
        }
        if (is_punct(c, x, '(')) {
          if (p == 0 && paren == c.size()) paren = x;
          ++p;
        } else if (is_punct(c, x, ')')) {
          --p;
        } else if (is_punct(c, x, '=') && p == 0 && assign == c.size()) {
          assign = x;
        }
      }
    }
    if (function && (paren == c.size() || paren < 1)) function = false;  // a body with no name before it
    if (function || (paren < c.size() && paren < assign && paren < brace && paren >= 2 && is_ident(c, paren - 1) &&
                     (is_ident(c, paren - 2) || is_punct(c, paren - 2, ']')) && word(c, paren - 1) != "layout" &&
                     is_punct(c, c.size() - 1, ';') && match(c, paren) + 2 == c.size())) {
      d.kind = function ? DeclKind::function : DeclKind::prototype;
      d.name = word(c, paren - 1);
      d.names.push_back(d.name);
      // Return type: the tokens before the name; the last one (with an array suffix) is the type.
      std::size_t t = paren - 1;
      std::size_t type_end = t;
      std::size_t type_begin = t == 0 ? 0 : t - 1;
      if (t > 0 && is_punct(c, type_begin, ']')) {
        while (type_begin > 0 && !is_punct(c, type_begin, '[')) --type_begin;
        if (type_begin > 0) --type_begin;
      }
      d.return_type = join(c, type_begin, type_end);
      for (std::size_t x = 0; x < type_begin; ++x) d.return_qualifiers.push_back(word(c, x));
      const std::size_t close = match(c, paren);
      // Parameters: split at top-level commas.
      std::size_t a = paren + 1;
      int depth = 0;
      std::vector<std::pair<std::size_t, std::size_t>> parts;
      for (std::size_t x = a; x < close; ++x) {
        if (is_punct(c, x, '(') || is_punct(c, x, '[')) ++depth;
        else if (is_punct(c, x, ')') || is_punct(c, x, ']')) --depth;
        else if (is_punct(c, x, ',') && depth == 0) {
          parts.push_back({a, x});
          a = x + 1;
        }
      }
      if (a < close) parts.push_back({a, close});
      if (!(parts.size() == 1 && parts[0].second - parts[0].first == 1 && word(c, parts[0].first) == "void")) {
        for (auto [pa, pb] : parts) {
          Param p;
          declarator(c, pa, pb, p.qualifiers, p.type, p.name, p.array);
          d.params.push_back(std::move(p));
        }
      }
      return;
    }
    if (first == "precision") {
      d.kind = DeclKind::precision;
      return;
    }
    if (brace < c.size() && has_word(d.first_token, c[brace], "struct")) {
      d.kind = DeclKind::structure;
      std::size_t sx = 0;
      while (sx < brace && word(c, sx) != "struct") ++sx;
      if (sx + 1 < brace && is_ident(c, sx + 1)) d.name = word(c, sx + 1);
      if (!d.name.empty()) d.names.push_back(d.name);
      const std::size_t close = match(c, brace);
      members(c, brace, close, d);
      declarators(c, close + 1, c.size(), d);
      return;
    }
    if (brace < c.size()) {
      d.kind = DeclKind::block;
      if (brace > 0 && is_ident(c, brace - 1)) d.name = word(c, brace - 1);
      const std::size_t close = match(c, brace);
      members(c, brace, close, d);
      for (const auto& f : d.fields) d.names.push_back(f.name);
      if (is_ident(c, close + 1)) {
        d.instance = word(c, close + 1);
        d.names.push_back(d.instance);
      }
      return;
    }
    if (first == "invariant" && c.size() <= 3) return;  // "invariant gl_Position;": other
    if (c.size() >= 3 && is_punct(c, c.size() - 1, ';')) {
      d.kind = DeclKind::variable;
      // After the type (qualifiers and a layout first), declarators up to ';'.
      std::size_t x = 0;
      while (x < c.size() && is_ident(c, x) && qualifier(word(c, x))) ++x;
      if (word(c, x) == "layout" && is_punct(c, x + 1, '(')) {
        x = match(c, x + 1) + 1;
        while (x < c.size() && is_ident(c, x) && qualifier(word(c, x))) ++x;
      }
      ++x;  // the type
      if (is_punct(c, x, '[')) x = match(c, x) + 1;
      declarators(c, x, c.size(), d);
      if (d.names.empty()) d.kind = DeclKind::other;
      else d.name = d.names.front();
    }
  }

  // The members of a struct or block body c(open, close).
  void members(const std::vector<std::size_t>& c, std::size_t open, std::size_t close, Declaration& d) const {
    std::size_t a = open + 1;
    for (std::size_t x = a; x < close; ++x) {
      if (!is_punct(c, x, ';')) continue;
      // "qualifiers type name [array] (, name [array])*"
      std::vector<std::string> quals;
      std::string type, name, array;
      std::size_t comma = a;
      int depth = 0;
      std::vector<std::pair<std::size_t, std::size_t>> names;
      std::size_t first_name = a;
      {
        std::size_t y = a;
        while (y < x && is_ident(c, y) && qualifier(word(c, y))) ++y;
        first_name = y + 1;  // after the type
        if (is_punct(c, first_name, '[')) first_name = match(c, first_name) + 1;
      }
      comma = first_name;
      for (std::size_t y = first_name; y < x; ++y) {
        if (is_punct(c, y, '[')) ++depth;
        else if (is_punct(c, y, ']')) --depth;
        else if (is_punct(c, y, ',') && depth == 0) {
          names.push_back({comma, y});
          comma = y + 1;
        }
      }
      names.push_back({comma, x});
      declarator(c, a, names.front().second, quals, type, name, array);
      Field f{quals, type, name, array};
      d.fields.push_back(f);
      for (std::size_t n = 1; n < names.size(); ++n) {
        Field g{quals, type, is_ident(c, names[n].first) ? word(c, names[n].first) : "",
                join(c, names[n].first + 1, names[n].second)};
        d.fields.push_back(g);
      }
      a = x + 1;
    }
  }

  // Names declared in c[a, b): identifiers followed by = ; , [ outside initialisers.
  void declarators(const std::vector<std::size_t>& c, std::size_t a, std::size_t b, Declaration& d) const {
    int depth = 0;
    bool init = false;
    for (std::size_t x = a; x < b; ++x) {
      if (is_punct(c, x, '(') || is_punct(c, x, '[') || is_punct(c, x, '{')) ++depth;
      else if (is_punct(c, x, ')') || is_punct(c, x, ']') || is_punct(c, x, '}')) --depth;
      else if (depth == 0 && is_punct(c, x, '=')) init = true;
      else if (depth == 0 && is_punct(c, x, ',')) init = false;
      else if (depth == 0 && !init && is_ident(c, x) &&
               (is_punct(c, x + 1, '=') || is_punct(c, x + 1, ';') || is_punct(c, x + 1, ',') || is_punct(c, x + 1, '[')))
        d.names.push_back(word(c, x));
    }
  }

  // Spans, lines and the doc comment.
  void finish(Declaration& d) {
    const auto& toks = u_.tokens;
    const Token& first = toks[d.first_token];
    std::size_t last_index = d.end_token - 1;
    const Token& last = toks[last_index];
    d.line = static_cast<int>(first.line) + 1;
    std::uint32_t last_line = end_line(s_, last);
    std::size_t end = last.offset + last.size;
    // A comment after it on its last line belongs to it.
    std::size_t next = d.end_token;
    while (next < toks.size() && toks[next].in_directive) ++next;
    if (next < toks.size() && toks[next].kind == TokenKind::comment && toks[next].line == last_line &&
        !toks[next].in_directive) {
      end = toks[next].offset + toks[next].size;
      last_line = end_line(s_, toks[next]);
    }
    d.last_line = static_cast<int>(last_line) + 1;
    std::size_t e = end;
    while (e < s_.size() && (s_[e] == ' ' || s_[e] == '\t' || s_[e] == '\r')) ++e;
    if (e >= s_.size()) d.end = s_.size();
    else if (s_[e] == '\n') d.end = e + 1;
    else d.end = end;
    std::size_t b = first.offset;
    while (b > 0 && (s_[b - 1] == ' ' || s_[b - 1] == '\t')) --b;
    d.begin = (b == 0 || s_[b - 1] == '\n') ? b : first.offset;
    d.doc_begin = d.doc_end = d.begin;
    // The doc comment: comments each on lines of their own, directly above.
    std::uint32_t want = first.line;  // the line the next comment up must end just above
    std::size_t x = d.first_token;
    std::size_t doc_first = static_cast<std::size_t>(-1);
    while (x > 0) {
      const Token& t = toks[x - 1];
      if (t.kind != TokenKind::comment || t.in_directive || x - 1 == header_comment_) break;
      if (end_line(s_, t) + 1 != want) break;
      // Alone on its line: the token before it is on an earlier line.
      if (x >= 2) {
        const Token& before = toks[x - 2];
        if (end_line(s_, before) == t.line) break;
      }
      doc_first = x - 1;
      want = t.line;
      --x;
    }
    if (doc_first != static_cast<std::size_t>(-1)) {
      std::size_t db = toks[doc_first].offset;
      while (db > 0 && s_[db - 1] != '\n') --db;
      d.doc_begin = db;
      d.doc_end = d.begin;
    }
  }

  // The include guard: a top-level #ifndef X directly followed by #define X with nothing after X,
  // whose #endif is the last declaration of the file.
  void find_guard() {
    auto& decls = u_.decls;
    for (std::size_t x = 0; x + 1 < decls.size(); ++x) {
      Declaration& open = decls[x];
      if (open.kind != DeclKind::conditional || open.keyword != "ifndef" || !open.conditions.empty() || open.name.empty())
        continue;
      Declaration& def = decls[x + 1];
      if (def.kind != DeclKind::macro || def.keyword != "define" || def.name != open.name) continue;
      const Token& dt = u_.tokens[def.first_token];
      DirectiveText txt = directive_text(s_, dt);
      std::string rest = txt.rest;
      rest.erase(0, rest.find_first_not_of(" \t"));
      rest.erase(rest.find_last_not_of(" \t\r") + 1);
      if (rest != open.name) continue;
      if (open.group_close == 0 || open.group_close + 1 != decls.size()) continue;
      u_.guard = open.name;
      open.guard = def.guard = decls[open.group_close].guard = true;
      // Everything inside is not under a conditional that counts.
      const std::uint32_t self = static_cast<std::uint32_t>(x);
      for (auto& d : decls)
        if (!d.conditions.empty() && d.conditions.front() == self) d.conditions.erase(d.conditions.begin());
      def.conditions.clear();
      return;
    }
  }
};

}  // namespace

std::string_view decl_kind_name(DeclKind k) {
  switch (k) {
    case DeclKind::function: return "function";
    case DeclKind::prototype: return "prototype";
    case DeclKind::structure: return "struct";
    case DeclKind::variable: return "variable";
    case DeclKind::block: return "block";
    case DeclKind::precision: return "precision";
    case DeclKind::macro: return "macro";
    case DeclKind::conditional: return "conditional";
    case DeclKind::directive: return "directive";
    case DeclKind::other: return "other";
  }
  return "?";
}

std::string Declaration::signature() const {
  std::string k = name + "(";
  for (std::size_t i = 0; i < params.size(); ++i) {
    if (i) k += ",";
    k += params[i].type + params[i].array;
  }
  return k + ")";
}

std::vector<std::string_view> Unit::identifiers(std::size_t begin, std::size_t end) const {
  std::vector<std::string_view> out;
  auto it = std::lower_bound(tokens.begin(), tokens.end(), begin,
                             [](const Token& t, std::size_t at) { return t.offset < at; });
  for (; it != tokens.end() && it->offset < end; ++it)
    if (it->kind == TokenKind::identifier) out.push_back(it->text(text));
  return out;
}

Unit parse(std::string_view text) { return Parser(text).run(); }

}  // namespace shadebook::syntax
