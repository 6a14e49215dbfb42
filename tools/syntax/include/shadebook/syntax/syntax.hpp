// shadebook/syntax/syntax.hpp: how shadebook reads GLSL text, in one place.
//
// Three layers, each built on the one before, none of them expanding macros or resolving
// #include (that is the preprocessor's job, which uses the first layer):
//
//   lines()     physical lines, and logical lines (joined by backslash-newline) with what the
//               preprocessor needs: is it a directive, its keyword and the rest with comments
//               removed, does it start or end inside a /* comment */, does it hold any code.
//   tokenize()  tokens with byte spans, lines and columns: identifiers, numbers (pp-numbers),
//               one-character punctuation, comments, and directives (one token spanning the
//               logical line, followed by the tokens inside it, flagged in_directive).
//   parse()     top-level declarations with exact byte spans and their doc comments: function
//               definitions and prototypes (return type, parameters, body), structs (fields),
//               globals and constants, precision statements, interface blocks, and preprocessor
//               lines (macros, conditionals, the rest), each with the conditionals around it.
//
// A line is a directive when it does not begin inside a comment and its first character after
// comments and white space is '#' (the rule of the C preprocessor, and shadebook's). GLSL has no
// strings; '"', '\'' and '\\' are punctuation tokens, as is every other byte that starts nothing.
//
// Identifier occurrences are the identifier tokens of a span (Unit::identifiers). What a name
// means (its type, which overload a call resolves to) is glslang's to say: see
// shadebook::validate::function_calls.
//
//   shadebook::syntax::Unit u = shadebook::syntax::parse(text);
//   for (const auto& d : u.decls)
//     if (d.kind == shadebook::syntax::DeclKind::function) std::puts(d.name.c_str());
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace shadebook::syntax {

// --- character classes ------------------------------------------------------------------------

// [A-Za-z_] and [A-Za-z0-9_], inline: every scanner of the tools asks them of every byte.
inline bool ident_start(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
inline bool ident_char(char c) { return ident_start(c) || (c >= '0' && c <= '9'); }
bool is_identifier(std::string_view s);

// --- lines ------------------------------------------------------------------------------------

struct PhysLine {
  std::size_t offset = 0;  // of its first byte
  std::size_t length = 0;  // without the line terminator
  std::size_t eol = 0;     // 0 (the last line, no terminator), 1 (\n) or 2 (\r\n)
};

struct LogicalLine {
  int first = 0;                   // index of its first physical line
  int count = 1;                   // physical lines joined by backslash-newline
  bool directive = false;          // a preprocessor line
  int column = 1;                  // of the directive's '#', 1-based
  std::string keyword;             // the directive's name ("include", "define", ...)
  std::string rest;                // directive text after the keyword: comments removed, lines joined
  bool opens_comment = false;      // it ends inside a /* comment */
  bool starts_in_comment = false;  // it begins inside a /* comment */
  bool has_code = false;           // something other than comments and white space
};

struct Lines {
  std::vector<PhysLine> phys;
  std::vector<LogicalLine> logical;
};

// The physical and logical lines of `text`. An empty text has one empty physical line.
Lines lines(std::string_view text);

// --- tokens -----------------------------------------------------------------------------------

enum class TokenKind : std::uint8_t {
  identifier,
  number,     // a pp-number: digits, '.', letters, and a sign after e/E ("1.0e-6", "0x1Fu", ".5")
  punct,      // one byte that starts nothing else (operators are sequences of these)
  comment,    // "// ..." to the end of its logical line, or "/* ... */"
  directive,  // '#' to the end of its logical line; the tokens inside it follow, in_directive set
};

struct Token {
  TokenKind kind = TokenKind::punct;
  bool in_directive = false;  // inside a directive line (not the directive token itself)
  bool unterminated = false;  // a /* comment */ the text ends inside
  std::uint32_t offset = 0;   // byte offset in the text
  std::uint32_t size = 0;     // bytes
  std::uint32_t line = 0;     // physical line of its first byte, 0-based
  std::uint32_t column = 0;   // 1-based byte column of its first byte
  std::string_view text(std::string_view source) const { return source.substr(offset, size); }
  bool is(std::string_view source, char c) const { return size == 1 && source[offset] == c; }
};

// Every token of `text`, in order, into `out` (cleared first; its capacity is reused).
// A block comment that a directive opens and does not close goes on as a comment token from the
// start of the next line.
void tokenize(std::string_view text, std::vector<Token>& out);
std::vector<Token> tokenize(std::string_view text);

// A directive token's keyword ("define") and the text after it, with comments removed and
// backslash-newlines joined, as the preprocessor reads them.
struct DirectiveText {
  std::string keyword;
  std::string rest;
};
DirectiveText directive_text(std::string_view text, const Token& directive);

// --- top-level declarations -------------------------------------------------------------------

enum class DeclKind : std::uint8_t {
  function,     // a definition: signature and body
  prototype,    // a function declared without a body
  structure,    // struct NAME { ... } [declarators];
  variable,     // globals and constants: "const float X = 1.0;", "uniform vec3 u;"
  block,        // an interface block: "layout(std140) uniform NAME { ... } [instance];"
  precision,    // "precision highp float;"
  macro,        // #define NAME ... or #undef NAME
  conditional,  // #if #ifdef #ifndef #elif #else #endif
  directive,    // any other preprocessor line: #version #extension #pragma #include #line #error
  other,        // a statement the reader does not classify ("invariant gl_Position;")
};
std::string_view decl_kind_name(DeclKind k);

struct Param {
  std::vector<std::string> qualifiers;  // in the order written: "const", "in", "out", "inout", precision
  std::string type;                     // "vec3", "sb_Light"
  std::string name;                     // "" for an unnamed parameter
  std::string array;                    // "[SB_FF_MAX_LIGHTS]" as written (spaces removed), or ""
};

struct Field {
  std::vector<std::string> qualifiers;  // precision
  std::string type;
  std::string name;
  std::string array;
};

struct Declaration {
  DeclKind kind = DeclKind::other;
  std::string name;                // function, struct, block or macro name; a variable's first; "" if none
  std::vector<std::string> names;  // every top-level name it declares (a block: its members and instance)
  std::string keyword;             // preprocessor lines: the directive's name
  // Bytes [begin, end): from its first token to the end of its last line when only white space or
  // a comment follows there (the newline included), else to the end of its last token; `begin`
  // moves back to the start of its line when only white space precedes it there.
  std::size_t begin = 0, end = 0;
  // Its doc comment: the comments on the lines directly above it (no blank line between, each on
  // a line of its own), from the start of the first one's line; doc_begin == doc_end when none.
  std::size_t doc_begin = 0, doc_end = 0;
  std::uint32_t first_token = 0, end_token = 0;  // tokens [first_token, end_token) (doc comment excluded)
  int line = 0;                    // 1-based line of its first token
  int last_line = 0;               // 1-based line of its last token
  // Functions and prototypes.
  std::vector<std::string> return_qualifiers;
  std::string return_type;
  std::vector<Param> params;       // empty for "()" and "(void)"
  std::uint32_t body_open = 0, body_close = 0;  // tokens of the body's braces (function)
  // Structures and blocks.
  std::vector<Field> fields;
  std::string instance;            // a block's instance name, or ""
  // The conditional directives it sits under, outermost first (indices into Unit::decls): for
  // each enclosing #if/#ifdef/#ifndef group, the directive of the branch it is in (#if, #elif or
  // #else). The file's include guard is not among them.
  std::vector<std::uint32_t> conditions;
  // Conditional directives: the index of the group's opening #if (itself for an #if), and of
  // the matching #endif (for every directive of the group; 0 when the group is not closed).
  std::uint32_t group_open = 0, group_close = 0;
  bool guard = false;              // the include guard's #ifndef, #define or #endif
  bool has_directive = false;      // a preprocessor line inside its braces or parentheses
  // The signature "sb_lerp(vec3,vec3,float)": parameter types only, array sizes kept.
  std::string signature() const;
};

struct Unit {
  std::string_view text;
  std::vector<Token> tokens;
  std::vector<Declaration> decls;  // in text order
  bool balanced = true;            // every brace and parenthesis closed, every #if ended
  // The include guard: "#ifndef X" directly followed by "#define X" with nothing after X, whose
  // #endif is the last thing in the file but comments. "" when the file has none.
  std::string guard;
  // The identifier tokens of [begin, end), code and directives (comments excluded).
  std::vector<std::string_view> identifiers(std::size_t begin, std::size_t end) const;
};

// Reads `text` (which must outlive the unit).
Unit parse(std::string_view text);

// --- the library's file header ----------------------------------------------------------------

// One "key: value" line of a header comment (" * domain:   sb_f: x [0, 1]"), with the lines that
// continue it (deeper indented, no key of their own).
struct HeaderEntry {
  std::string key;    // "domain"
  std::string value;  // after the colon and its spaces, continuations joined with a space
  int line = 0;       // 1-based, of the key line
  int last_line = 0;  // of its last continuation line
  std::size_t begin = 0, end = 0;  // bytes of its lines, the newline after the last one included
};

struct Header {
  std::size_t begin = 0, end = 0;  // the comment, when there is one (begin == end when not)
  std::string title;               // the first line's text after "/*": "shadebook/x.glsl: what it does."
  int title_line = 0;
  std::vector<HeaderEntry> entries;
  // The header's first "targets:" entry that applies to the file, or one naming `function`
  // ("targets: sb_f: gl330 gl450").
  const HeaderEntry* targets(std::string_view function = {}) const;
};

// The header of a file: its first comment, when nothing but white space comes before it.
Header header(std::string_view text, const std::vector<Token>& tokens);
Header header(std::string_view text);  // without tokenizing the rest of the file

// --- words GLSL reserves ----------------------------------------------------------------------

// A keyword or reserved word of some GLSL / ESSL version: the first desktop and ES version where
// it is one (0: never), from the specifications' "Keywords" sections (GLSL 1.10 §3.6 through
// 4.60 §3.6, ESSL 1.00 §3.7, 3.00 §3.8, 3.20 §3.8).
struct Reserved {
  int gl = 0;
  int es = 0;
};
std::optional<Reserved> reserved_word(std::string_view name);
// Whether `name` is a keyword or reserved in GLSL `version` (ES when `es`): the words above, and
// every name with "__" or a "gl_" / "GL_" prefix.
bool reserved_in(std::string_view name, int version, bool es);

}  // namespace shadebook::syntax
