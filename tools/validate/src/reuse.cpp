// Reuse of included bodies: a library file's translation unit with the function bodies of the files
// it includes replaced by prototypes, when those files are checked on their own in the same run.
//
// The scan works on the flattened text's tokens (shadebook::syntax), with the SourceMap telling
// which inclusion (source number) each line came from. It is deliberately small and conservative: whenever the
// text is not plain top-level GLSL it can follow, it keeps bodies in full.
#include <algorithm>
#include <bitset>
#include <cctype>
#include <string_view>
#include <climits>

#include "internal.hpp"
#include "shadebook/syntax/syntax.hpp"

namespace shadebook::validate {
namespace {

using syntax::ident_char;
using syntax::ident_start;
inline bool is_digit(char c) { return c >= '0' && c <= '9'; }

// The name under which #extension, #pragma and default precision statements are declared: they
// change how every body after them compiles, so any body foreign to them stays.
constexpr std::string_view kGlobal = "#global";

struct Tok {
  std::size_t at;    // offset in the text
  std::size_t size;
  int src;           // source number of its line (-1: generated)
  bool ident;
};

struct Body {
  std::size_t open_tok = 0;  // index of '{' in toks
  std::size_t close_tok = 0;
  int src = -1;
  std::string_view name;     // the function's name
  bool ok = true;            // no directive inside, one source, only include guards around it
  std::size_t sig_tok = 0;   // first token of the definition (return type, qualifiers)
  bool sig_ok = false;       // the signature is plain: one source, no directive inside it
};

}  // namespace

std::string reduce_included_bodies(const std::string& text, const pp::SourceMap& map,
                                   const std::vector<char>& reducible, const std::vector<int>& canon,
                                   const std::function<bool(int, int)>& foreign, ReduceStats* stats) {
  const std::string_view s = text;
  auto canon_of = [&](int src) { return src >= 0 && static_cast<std::size_t>(src) < canon.size() ? canon[static_cast<std::size_t>(src)] : -1 - src; };
  // Scratch space, kept per thread between units (no allocation per unit once warm).
  thread_local std::vector<Tok> toks;
  thread_local std::vector<std::pair<std::string_view, int>> decls;  // names declared (macros, top level), by source
  thread_local std::vector<Body> bodies;
  thread_local std::vector<std::pair<std::string_view, int>> macro_decls;  // #define and #undef only
  thread_local std::vector<std::string_view> dir_idents;  // identifiers in directive lines
  std::size_t stmt_tok = 0;       // first token of the current top-level statement
  std::size_t last_directive = 0; // toks.size() at the last directive
  thread_local std::vector<std::pair<std::size_t, std::size_t>> comments;  // [from, to) of every comment
  toks.clear();
  decls.clear();
  macro_decls.clear();
  dir_idents.clear();
  bodies.clear();
  comments.clear();
  auto declare = [&](std::string_view name, int src) {
    if (src < 1) return;  // the generated preamble (#version, -D, precision) is the same in every unit
    decls.emplace_back(name, src);
  };
  // conditional stack: true for an include guard (#ifndef N directly followed by #define N)
  std::vector<char> conds;
  int pending_guard = -1;                // index in conds of an #ifndef waiting for its #define
  std::string_view pending_guard_name;
  int depth = 0, parens = 0;
  int body_index = -1;                   // the function body being scanned, if any
  int prev_src = -2;
  auto fail = [&]() {
    if (stats) stats->ambiguous = true;
    return text;
  };
  auto src_of = [&](std::uint32_t line) { return line < map.lines.size() ? map.lines[line].source : -1; };
  // The tokens of the unit (shadebook::syntax): what is kept of them below is this scan's own.
  thread_local std::vector<syntax::Token> lexed;
  syntax::tokenize(s, lexed);
  std::uint32_t checked_line = static_cast<std::uint32_t>(-1);  // the last line whose source was compared with the body's
  for (std::size_t x = 0; x < lexed.size(); ++x) {
    const syntax::Token& t = lexed[x];
    if (t.in_directive) continue;  // read with their directive
    const int src = src_of(t.line);
    if (t.kind == syntax::TokenKind::directive) {
      // a directive, with its continuation lines
      std::string_view d = s.substr(t.offset + 1, t.size - 1);
      std::size_t p = d.find_first_not_of(" \t");
      std::string_view word, name;
      if (p != std::string_view::npos) {
        std::size_t q = p;
        while (q < d.size() && ident_char(d[q])) ++q;
        word = d.substr(p, q - p);
        std::size_t r = d.find_first_not_of(" \t", q);
        if (r != std::string_view::npos) {
          std::size_t e = r;
          while (e < d.size() && ident_char(d[e])) ++e;
          name = d.substr(r, e - r);
        }
      }
      if (d.find("/*") != std::string_view::npos) return fail();  // a comment that may run on
      last_directive = toks.size();
      for (std::size_t y = 0; y < d.size();) {
        if (ident_start(d[y])) {
          std::size_t e = y;
          while (e < d.size() && ident_char(d[e])) ++e;
          dir_idents.push_back(d.substr(y, e - y));
          y = e;
        } else if (is_digit(d[y])) {
          while (y < d.size() && ident_char(d[y])) ++y;
        } else {
          ++y;
        }
      }
      if (depth != 0 || parens != 0) {
        if (body_index >= 0) bodies[static_cast<std::size_t>(body_index)].ok = false;
        // a directive inside a struct or a declaration: fine, it stays as it is
      }
      if (word == "extension" || word == "pragma") {
        declare(kGlobal, src);  // affects how every body after it compiles
      } else if (word == "define" || word == "undef") {
        if (!name.empty()) declare(name, src), macro_decls.emplace_back(name, src);
        if (word == "define" && pending_guard >= 0 && name == pending_guard_name)
          conds[static_cast<std::size_t>(pending_guard)] = 1;
      } else if (word == "if" || word == "ifdef" || word == "ifndef") {
        if (depth != 0) return fail();
        conds.push_back(0);
        if (word == "ifndef" && !name.empty()) {
          pending_guard = static_cast<int>(conds.size()) - 1;
          pending_guard_name = name;
          continue;  // pending_guard survives only up to the next directive
        }
      } else if (word == "elif" || word == "else") {
        if (depth != 0) return fail();
        if (!conds.empty()) conds.back() = 0;
      } else if (word == "endif") {
        if (depth != 0) return fail();
        if (!conds.empty()) conds.pop_back();
      }
      pending_guard = -1;
      continue;
    }
    // A body whose lines come from another source than its own is not reduced.
    if (body_index >= 0) {
      const std::uint32_t last = t.kind == syntax::TokenKind::comment
                                     ? t.line + static_cast<std::uint32_t>(std::count(s.begin() + t.offset, s.begin() + t.offset + t.size, '\n'))
                                     : t.line;
      for (std::uint32_t l = std::max(t.line, checked_line + 1); l <= last && l != static_cast<std::uint32_t>(-1); ++l)
        if (src_of(l) != bodies[static_cast<std::size_t>(body_index)].src) bodies[static_cast<std::size_t>(body_index)].ok = false;
      checked_line = last;
    }
    if (t.kind == syntax::TokenKind::comment) {
      if (t.unterminated) return fail();
      const std::string_view c = t.text(s);
      if (c[1] == '/') {
        std::string_view body = c;
        while (!body.empty() && body.back() == '\r') body.remove_suffix(1);
        if (c.find('\n') != std::string_view::npos || (!body.empty() && body.back() == '\\'))
          return fail();  // a comment continued on the next line
      }
      comments.push_back({t.offset, t.offset + t.size});
      continue;
    }
    const std::size_t k = t.offset;
    const char ch = s[k];
    if (t.kind == syntax::TokenKind::punct && (ch == '"' || ch == '\'' || ch == '\\')) return fail();  // GLSL has no strings
    if (src != prev_src) {
      if (depth != 0 || parens != 0) return fail();
      prev_src = src;
    }
    if (t.kind == syntax::TokenKind::identifier) {
      toks.push_back({k, t.size, src, true});
      continue;
    }
    if (t.kind == syntax::TokenKind::number) {
      if (depth == 0) toks.push_back({k, t.size, src, false});
      continue;
    }
    // Inside braces only identifiers and braces are kept (the rest serves top-level scans only).
    if (depth != 0 && ch != '{' && ch != '}') {
      if (ch == '(') ++parens;
      else if (ch == ')' && --parens < 0) return fail();
      continue;
    }
    toks.push_back({k, 1, src, false});
    const std::size_t ti = toks.size() - 1;
    if (ch == ';' && depth == 0 && parens == 0) stmt_tok = toks.size();
    if (ch == '(') {
      ++parens;
    } else if (ch == ')') {
      if (--parens < 0) return fail();
    } else if (ch == '{') {
      if (depth == 0 && parens == 0 && ti > 0 && s[toks[ti - 1].at] == ')' && toks[ti - 1].size == 1) {
        // a function definition: find its name, the identifier before the matching '('
        int level = 0;
        std::size_t b = ti - 1;
        for (;; --b) {
          char c = s[toks[b].at];
          if (!toks[b].ident && toks[b].size == 1) {
            if (c == ')') ++level;
            else if (c == '(' && --level == 0) break;
          }
          if (b == 0) return fail();
        }
        Body body;
        body.open_tok = ti;
        body.src = src;
        body.sig_tok = stmt_tok;
        body.sig_ok = last_directive <= stmt_tok && stmt_tok < ti;
        for (std::size_t y = stmt_tok; y < ti && body.sig_ok; ++y)
          if (toks[y].src != src) body.sig_ok = false;
        if (b > 0 && toks[b - 1].ident) body.name = s.substr(toks[b - 1].at, toks[b - 1].size);
        else body.ok = false;
        for (char c : conds)
          if (!c) body.ok = false;
        bodies.push_back(body);
        body_index = static_cast<int>(bodies.size()) - 1;
        checked_line = t.line;
      }
      ++depth;
    } else if (ch == '}') {
      if (--depth < 0) return fail();
      if (depth == 0 && body_index >= 0) {
        bodies[static_cast<std::size_t>(body_index)].close_tok = ti;
        body_index = -1;
      }
      if (depth == 0) stmt_tok = toks.size();
    }
  }
  if (depth != 0 || parens != 0 || body_index >= 0) return fail();

  // Top-level declarations: at brace depth 0 and outside parentheses, an identifier followed by
  // ( ; = [ , { or after 'struct', before any '=' of its statement.
  {
    int d = 0, p = 0;
    bool initializer = false;
    for (std::size_t t = 0; t < toks.size(); ++t) {
      const Tok& tk = toks[t];
      char c = s[tk.at];
      if (!tk.ident) {
        if (tk.size != 1) continue;
        if (c == '{') ++d;
        else if (c == '}') d--;
        else if (c == '(') ++p;
        else if (c == ')') p--;
        else if (c == ';' && d == 0 && p == 0) initializer = false;
        else if (c == '=' && d == 0 && p == 0) initializer = true;
        if (c == '}' && d == 0) initializer = false;
        continue;
      }
      if (d != 0 || p != 0 || initializer) continue;
      if (s.substr(tk.at, tk.size) == "precision") declare(kGlobal, tk.src);  // a default precision statement
      bool decl = t > 0 && toks[t - 1].ident && s.substr(toks[t - 1].at, toks[t - 1].size) == "struct";
      if (!decl && t + 1 < toks.size() && !toks[t + 1].ident && toks[t + 1].size == 1) {
        char n = s[toks[t + 1].at];
        decl = n == '(' || n == ';' || n == '=' || n == '[' || n == ',' || n == '{';
      }
      if (decl) declare(s.substr(tk.at, tk.size), tk.src);
    }
  }

  std::sort(decls.begin(), decls.end());
  decls.erase(std::unique(decls.begin(), decls.end()), decls.end());
  std::sort(macro_decls.begin(), macro_decls.end());
  // A macro that more than one file defines or undefines has a value that depends on the order of
  // inclusion, which differs between a file's own unit and its includers': bodies using it stay.
  thread_local std::vector<std::string_view> order_dependent;
  order_dependent.clear();
  for (std::size_t x = 0; x < macro_decls.size();) {
    std::size_t y = x;
    bool several = false;
    for (; y < macro_decls.size() && macro_decls[y].first == macro_decls[x].first; ++y)
      if (canon_of(macro_decls[y].second) != canon_of(macro_decls[x].second)) several = true;
    if (several) order_dependent.push_back(macro_decls[x].first);
    x = y;
  }
  // a quick filter in front of the sorted list: most names in a body (locals, built-ins) are
  // declared nowhere at top level
  auto bucket = [](std::string_view n) {
    std::size_t h = n.size() * 131u + static_cast<unsigned char>(n.front()) * 31u + static_cast<unsigned char>(n.back()) +
                    static_cast<unsigned char>(n[n.size() / 2]) * 7919u;
    return h & 4095u;
  };
  std::bitset<4096> maybe;
  for (const auto& d : decls) maybe.set(bucket(d.first));

  // Which bodies go: a reducible source's, when no name in it is declared by a file foreign to it.
  // Dropped: the body (the '{' becomes ';') and every comment; newlines stay, so every line keeps
  // its number, and less text is left for glslang to scan.
  thread_local std::vector<std::pair<std::size_t, std::size_t>> drop;  // [from, to)
  thread_local std::vector<char> is_body;
  thread_local std::vector<std::size_t> order;
  struct Reduced {
    const Body* body;
    bool sig_clean;
  };
  thread_local std::vector<Reduced> reduced_bodies;
  thread_local std::vector<char> drop_whole;
  reduced_bodies.clear();
  drop_whole.clear();
  drop.clear();
  for (const Body& b : bodies) {
    if (!b.ok || b.src < 0 || static_cast<std::size_t>(b.src) >= reducible.size() || !reducible[static_cast<std::size_t>(b.src)]) {
      if (stats) ++stats->kept;
      continue;
    }
    bool clash = false;
    auto check = [&](std::string_view name) {
      if (name.empty() || !maybe.test(bucket(name))) return;
      auto it = std::lower_bound(decls.begin(), decls.end(), std::pair<std::string_view, int>(name, INT_MIN));
      for (; it != decls.end() && it->first == name; ++it)
        if (it->second != b.src && foreign(b.src, it->second)) clash = true;
      if (!order_dependent.empty() && std::binary_search(order_dependent.begin(), order_dependent.end(), name)) clash = true;
    };
    check(kGlobal);
    check(b.name);
    for (std::size_t t = b.open_tok + 1; t < b.close_tok && !clash; ++t)
      if (toks[t].ident) check(s.substr(toks[t].at, toks[t].size));
    if (clash) {
      if (stats) ++stats->kept;
      continue;
    }
    // The prototype itself may go too when nothing else in the unit names the function (below);
    // its signature must then mean the same here as in its own unit.
    bool sig_clean = b.sig_ok;
    if (sig_clean) {
      for (std::size_t t = b.sig_tok; t < b.open_tok && !clash; ++t)
        if (toks[t].ident) check(s.substr(toks[t].at, toks[t].size));
      sig_clean = !clash;
    }
    reduced_bodies.push_back({&b, sig_clean});
    if (stats) ++stats->reduced;
  }
  if (reduced_bodies.empty()) return text;

  // A reduced function whose name appears nowhere else in what is left of the unit (no call, no
  // other declaration, no macro, no directive) is not needed even as a prototype: nothing can look
  // it up or conflict with it. Count every remaining occurrence of the candidates' names.
  thread_local std::vector<std::pair<std::string_view, int>> cand;  // name, occurrences left
  cand.clear();
  for (const auto& rb : reduced_bodies)
    if (rb.sig_clean) cand.push_back({rb.body->name, 0});
  std::sort(cand.begin(), cand.end());
  cand.erase(std::unique(cand.begin(), cand.end()), cand.end());
  std::bitset<4096> cand_maybe;
  for (const auto& c : cand) cand_maybe.set(bucket(c.first));
  auto count = [&](std::string_view n) {
    if (n.empty() || !cand_maybe.test(bucket(n))) return;
    auto it = std::lower_bound(cand.begin(), cand.end(), std::pair<std::string_view, int>(n, INT_MIN));
    if (it != cand.end() && it->first == n) ++it->second;
  };
  if (!cand.empty()) {
    std::size_t next_body = 0;
    for (std::size_t t = 0; t < toks.size(); ++t) {
      while (next_body < reduced_bodies.size() && reduced_bodies[next_body].body->close_tok < t) ++next_body;
      if (next_body < reduced_bodies.size() && t > reduced_bodies[next_body].body->open_tok &&
          t < reduced_bodies[next_body].body->close_tok) {
        t = reduced_bodies[next_body].body->close_tok;  // a body that goes: its names do not count
        continue;
      }
      if (toks[t].ident) count(s.substr(toks[t].at, toks[t].size));
    }
    for (auto n : dir_idents) count(n);
  }
  // names whose every occurrence is the name of a droppable definition
  thread_local std::vector<std::pair<std::string_view, int>> sigs;
  sigs.clear();
  for (const auto& rb : reduced_bodies)
    if (rb.sig_clean) sigs.push_back({rb.body->name, 1});
  std::sort(sigs.begin(), sigs.end());
  for (const auto& rb : reduced_bodies) {
    const Body& b = *rb.body;
    bool whole = false;
    if (rb.sig_clean) {
      auto c = std::lower_bound(cand.begin(), cand.end(), std::pair<std::string_view, int>(b.name, INT_MIN));
      auto r = std::equal_range(sigs.begin(), sigs.end(), std::pair<std::string_view, int>(b.name, 1));
      whole = c != cand.end() && c->first == b.name && c->second == static_cast<int>(r.second - r.first);
    }
    if (whole) {
      drop.push_back({toks[b.sig_tok].at, toks[b.close_tok].at + 1});
      if (stats) ++stats->dropped;
    } else {
      drop.push_back({toks[b.open_tok].at, toks[b.close_tok].at + 1});
    }
    drop_whole.push_back(whole);
  }
  is_body.assign(drop.size(), 1);
  for (std::size_t x = 0; x < drop_whole.size(); ++x)
    if (drop_whole[x]) is_body[x] = 2;  // the whole definition goes: nothing left in its place
  for (const auto& c : comments) drop.push_back(c), is_body.push_back(0);
  order.resize(drop.size());
  for (std::size_t x = 0; x < order.size(); ++x) order[x] = x;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return drop[a].first < drop[b].first; });
  std::string out;
  out.reserve(s.size() / 2);
  std::size_t at = 0;
  for (std::size_t x : order) {
    auto [from, to] = drop[x];
    if (to <= at) continue;  // a comment inside a dropped body
    if (from < at) from = at;
    out.append(s.substr(at, from - at));
    if (is_body[x] != 2) out += is_body[x] ? ';' : ' ';
    for (std::size_t y = from; y < to; ++y)
      if (s[y] == '\n') out += '\n';
    at = to;
  }
  out.append(s.substr(at));
  return out;
}

std::vector<int> sources_after_own_code(const std::string& text, const pp::SourceMap& map, const std::string& own) {
  const std::string_view s = text;
  std::vector<char> seen(map.sources.size(), 0), is_own(map.sources.size(), 0);
  for (std::size_t x = 1; x < map.sources.size(); ++x) is_own[x] = map.sources[x].canonical == own;
  std::vector<int> out;
  bool in_comment = false, own_code = false;
  std::size_t i = 0, line_no = 0;
  while (i < s.size()) {
    std::size_t eol = s.find('\n', i);
    if (eol == std::string_view::npos) eol = s.size();
    const int src = line_no < map.lines.size() ? map.lines[line_no].source : -1;
    if (src >= 1 && static_cast<std::size_t>(src) < seen.size() && !seen[static_cast<std::size_t>(src)]) {
      seen[static_cast<std::size_t>(src)] = 1;
      if (own_code) out.push_back(src);
    }
    const bool own_line = src >= 1 && static_cast<std::size_t>(src) < is_own.size() && is_own[static_cast<std::size_t>(src)];
    if (own_code || !own_line) {  // only the file's own lines matter (a comment ends within its file)
      in_comment = false;
      i = eol < s.size() ? eol + 1 : s.size();
      ++line_no;
      continue;
    }
    std::size_t a = i;
    while (a < eol && (s[a] == ' ' || s[a] == '\t' || s[a] == '\r')) ++a;
    const bool directive = !in_comment && a < eol && s[a] == '#';
    bool code = false;
    for (std::size_t k = a; k < eol && !directive;) {
      if (in_comment) {
        std::size_t e = s.find("*/", k);
        if (e == std::string_view::npos || e >= eol) break;
        in_comment = false;
        k = e + 2;
      } else if (s[k] == '/' && k + 1 < eol && s[k + 1] == '/') {
        break;
      } else if (s[k] == '/' && k + 1 < eol && s[k + 1] == '*') {
        in_comment = true;
        k += 2;
      } else {
        if (s[k] != ' ' && s[k] != '\t' && s[k] != '\r') code = true;
        ++k;
      }
    }
    if (code) own_code = true;
    i = eol < s.size() ? eol + 1 : s.size();
    ++line_no;
  }
  return out;
}

}  // namespace shadebook::validate
