// The lexer: one pass over the bytes that finds comments, directives, identifiers, numbers and
// punctuation, and the logical lines the preprocessor reads. lines() and tokenize() are two sinks
// of the same scan, so a directive or a comment is recognised by one rule everywhere.
#include <algorithm>

#include "shadebook/syntax/syntax.hpp"

namespace shadebook::syntax {
namespace {

// Character classes by table (std::isalnum goes through the locale: measurable on every byte).
struct Classes {
  bool digit[256] = {};
  bool space[256] = {};
  constexpr Classes() {
    for (int c = 0; c < 256; ++c) {
      digit[c] = c >= '0' && c <= '9';
      space[c] = c == ' ' || c == '\t' || c == '\f' || c == '\v' || c == '\r';
    }
  }
};
constexpr Classes kClasses;
inline bool is_digit(char c) { return kClasses.digit[static_cast<unsigned char>(c)]; }
inline bool is_space(char c) { return kClasses.space[static_cast<unsigned char>(c)]; }

// Whether the physical line whose '\n' is at `nl` continues on the next one: its body (without
// "\r\n" or "\n") ends in a backslash.
inline bool continues(std::string_view s, std::size_t nl) {
  std::size_t e = nl;
  if (e > 0 && s[e - 1] == '\r') --e;
  return e > 0 && s[e - 1] == '\\';
}

// The scan. Sink receives:
//   token(kind, in_directive, unterminated, offset, size, line, column)
//   directive_end(token_offset, end_offset): the directive that began at token_offset ends at end_offset
//   logical(first_phys_line, starts_in_comment): a logical line begins
//   logical_end(in_comment): the logical line that began last ends (inside a block comment or not)
//   code(): something other than a comment on the current logical line
template <class Sink>
void scan(std::string_view s, Sink& sink) {
  const std::size_t n = s.size();
  std::size_t i = 0;
  std::uint32_t line = 0;
  std::size_t line_start = 0;
  bool code_seen = false;          // on this logical line, outside comments
  bool started_in_comment = false;  // this logical line began inside a block comment
  bool in_directive = false;
  bool eof_in_comment = false;  // the text ends inside a block comment
  std::size_t directive_at = 0;
  auto col = [&](std::size_t at) { return static_cast<std::uint32_t>(at - line_start + 1); };
  sink.logical(0, false);
  // Crosses the newline at `nl` (already known to be one): returns true when a logical line ended.
  auto newline = [&](std::size_t nl, bool in_comment) {
    const bool cont = continues(s, nl) && nl + 1 < n;
    ++line;
    line_start = nl + 1;
    if (cont) return false;
    if (in_directive) {
      sink.directive_end(directive_at, nl);
      in_directive = false;
    }
    sink.logical_end(in_comment);
    code_seen = false;
    started_in_comment = in_comment;
    sink.logical(line, in_comment);
    return true;
  };
  // A block comment from `from` (after its "/*" when `opened`, else at a line start inside it).
  auto block = [&](std::size_t from, std::size_t body) {
    std::size_t k = body;
    std::uint32_t first_line = line;
    std::uint32_t first_col = col(from);
    bool dir = in_directive;
    while (k < n) {
      if (s[k] == '*' && k + 1 < n && s[k + 1] == '/') {
        sink.token(TokenKind::comment, dir, false, from, k + 2 - from, first_line, first_col);
        return k + 2;
      }
      if (s[k] == '\n') {
        const bool was_directive = in_directive;
        if (newline(k, true) && was_directive) {
          // The directive ends here with the comment still open: the comment goes on as a token of
          // its own from the next line.
          sink.token(TokenKind::comment, true, false, from, k - from, first_line, first_col);
          from = k + 1;
          first_line = line;
          first_col = 1;
          dir = false;
        }
      }
      ++k;
    }
    sink.token(TokenKind::comment, dir, true, from, n - from, first_line, first_col);
    eof_in_comment = true;
    return n;
  };
  while (i < n) {
    const char c = s[i];
    if (c == '\n') {
      newline(i, false);
      ++i;
      continue;
    }
    if (is_space(c)) {
      ++i;
      continue;
    }
    if (c == '/' && i + 1 < n && s[i + 1] == '/') {
      // To the end of the logical line: a backslash at the end continues the comment too.
      std::size_t e = i;
      while (true) {
        std::size_t nl = s.find('\n', e);
        if (nl == std::string_view::npos) {
          e = n;
          break;
        }
        if (continues(s, nl) && nl + 1 < n) {
          e = nl + 1;
          continue;
        }
        e = nl;
        break;
      }
      // Count the continuation lines it crossed.
      const std::uint32_t first_line = line;
      const std::uint32_t first_col = col(i);
      for (std::size_t k = i; k < e; ++k)
        if (s[k] == '\n') {
          ++line;
          line_start = k + 1;
        }
      sink.token(TokenKind::comment, in_directive, false, i, e - i, first_line, first_col);
      i = e;
      continue;
    }
    if (c == '/' && i + 1 < n && s[i + 1] == '*') {
      i = block(i, i + 2);
      continue;
    }
    if (c == '#' && !code_seen && !started_in_comment && !in_directive) {
      in_directive = true;
      directive_at = i;
      code_seen = true;
      sink.code();
      sink.token(TokenKind::directive, false, false, i, 1, line, col(i));
      ++i;
      continue;
    }
    code_seen = true;
    sink.code();
    if (ident_start(c)) {
      std::size_t e = i + 1;
      while (e < n && ident_char(s[e])) ++e;
      sink.token(TokenKind::identifier, in_directive, false, i, e - i, line, col(i));
      i = e;
      continue;
    }
    if (is_digit(c) || (c == '.' && i + 1 < n && is_digit(s[i + 1]))) {
      std::size_t e = i + 1;
      while (e < n && (ident_char(s[e]) || s[e] == '.' || ((s[e] == '+' || s[e] == '-') && (s[e - 1] == 'e' || s[e - 1] == 'E'))))
        ++e;
      sink.token(TokenKind::number, in_directive, false, i, e - i, line, col(i));
      i = e;
      continue;
    }
    sink.token(TokenKind::punct, in_directive, false, i, 1, line, col(i));
    ++i;
  }
  if (in_directive) sink.directive_end(directive_at, n);
  sink.logical_end(eof_in_comment);
}

struct TokenSink {
  std::vector<Token>& out;
  std::size_t directive_index = 0;
  void token(TokenKind k, bool in_dir, bool unterminated, std::size_t offset, std::size_t size, std::uint32_t line,
             std::uint32_t column) {
    if (k == TokenKind::directive) directive_index = out.size();
    Token t;
    t.kind = k;
    t.in_directive = in_dir;
    t.unterminated = unterminated;
    t.offset = static_cast<std::uint32_t>(offset);
    t.size = static_cast<std::uint32_t>(size);
    t.line = line;
    t.column = column;
    out.push_back(t);
  }
  void directive_end(std::size_t at, std::size_t end) {
    Token& d = out[directive_index];
    if (d.offset == at) d.size = static_cast<std::uint32_t>(end - at);
  }
  void logical(std::uint32_t, bool) {}
  void logical_end(bool) {}
  void code() {}
};

// Removes comments from one logical line's text (continuations already joined): each closed
// comment becomes a space, a "//" comment or an unclosed "/*" ends the text.
std::string strip_comments(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size();) {
    if (s.compare(i, 2, "/*") == 0) {
      std::size_t end = s.find("*/", i + 2);
      if (end == std::string_view::npos) return out;
      out += ' ';
      i = end + 2;
    } else if (s.compare(i, 2, "//") == 0) {
      return out;
    } else {
      out += s[i++];
    }
  }
  return out;
}

}  // namespace

bool is_identifier(std::string_view s) {
  if (s.empty() || !ident_start(s[0])) return false;
  return std::all_of(s.begin(), s.end(), [](char c) { return ident_char(c); });
}

void tokenize(std::string_view text, std::vector<Token>& out) {
  out.clear();
  out.reserve(text.size() / 4);
  TokenSink sink{out};
  scan(text, sink);
}

std::vector<Token> tokenize(std::string_view text) {
  std::vector<Token> out;
  tokenize(text, out);
  return out;
}

DirectiveText directive_text(std::string_view text, const Token& d) {
  // The logical line from '#' on, its backslash-newlines removed.
  std::string joined;
  std::string_view span = text.substr(d.offset, d.size);
  joined.reserve(span.size());
  for (std::size_t i = 0; i < span.size(); ++i) {
    if (span[i] == '\\') {
      std::size_t k = i + 1;
      if (k < span.size() && span[k] == '\r') ++k;
      if (k < span.size() && span[k] == '\n') {
        i = k;
        continue;
      }
    }
    joined += span[i];
  }
  std::string code = strip_comments(joined);
  std::size_t j = 1;  // after '#'
  while (j < code.size() && is_space(code[j])) ++j;
  std::size_t w = j;
  while (w < code.size() && ident_char(code[w])) ++w;
  return {code.substr(j, w - j), code.substr(w)};
}

Lines lines(std::string_view t) {
  Lines out;
  // Physical lines: one per '\n', and a last one without; an empty text has one empty line.
  for (std::size_t i = 0; i < t.size() || (i == t.size() && out.phys.empty());) {
    PhysLine pl;
    pl.offset = i;
    std::size_t nl = t.find('\n', i);
    if (nl == std::string_view::npos) {
      pl.length = t.size() - i;
      pl.eol = 0;
      i = t.size() + 1;
    } else {
      pl.length = nl - i;
      pl.eol = 1;
      if (pl.length > 0 && t[nl - 1] == '\r') --pl.length, pl.eol = 2;
      i = nl + 1;
    }
    if (pl.length == 0 && pl.eol == 0 && pl.offset == t.size() && !out.phys.empty()) break;
    out.phys.push_back(pl);
    if (i > t.size()) break;
  }

  // Logical lines, from the scan.
  struct LineSink {
    std::string_view text;
    Lines& out;
    void token(TokenKind k, bool, bool, std::size_t offset, std::size_t, std::uint32_t, std::uint32_t column) {
      if (k == TokenKind::directive) {
        LogicalLine& ll = out.logical.back();
        ll.directive = true;
        ll.column = static_cast<int>(column);
        directive_at = offset;
      }
    }
    std::size_t directive_at = 0;
    void directive_end(std::size_t at, std::size_t end) {
      Token d;
      d.offset = static_cast<std::uint32_t>(at);
      d.size = static_cast<std::uint32_t>(end - at);
      DirectiveText dt = directive_text(text, d);
      LogicalLine& ll = out.logical.back();
      ll.keyword = std::move(dt.keyword);
      ll.rest = std::move(dt.rest);
    }
    bool open = false;  // a logical line is being read (none after a final newline)
    void logical(std::uint32_t first, bool in_comment) {
      open = first < out.phys.size();
      if (!open) return;
      LogicalLine ll;
      ll.first = static_cast<int>(first);
      ll.starts_in_comment = in_comment;
      out.logical.push_back(std::move(ll));
    }
    void logical_end(bool in_comment) {
      if (open) out.logical.back().opens_comment = in_comment;
      open = false;
    }
    void code() {
      if (open) out.logical.back().has_code = true;
    }
  } sink{t, out};
  scan(t, sink);
  // Line counts: each logical line runs to the next one's first line.
  for (std::size_t k = 0; k < out.logical.size(); ++k) {
    const int next = k + 1 < out.logical.size() ? out.logical[k + 1].first : static_cast<int>(out.phys.size());
    out.logical[k].count = std::max(1, next - out.logical[k].first);
  }
  return out;
}

}  // namespace shadebook::syntax
