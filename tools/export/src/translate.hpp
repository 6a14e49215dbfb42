// The export's translator from the library's GLSL to another language (not installed), split the
// way SPIRV-Cross splits Compiler / CompilerGLSL / CompilerHLSL:
//
//   the front end   reads each piece of a Selection (a declaration with its doc comment) with a
//                   typed recursive-descent parser built on shadebook::syntax's tokens, into a
//                   typed tree (Ast): every node has its byte span in the piece, its kind, its
//                   GLSL type and what it refers to (a local, a user function's overload, a
//                   built-in's row); comments, white space and macro uses stay where they are,
//                   between and inside the nodes, because the tree covers the piece's own text.
//   a Writer        decides, node by node, what its language spells differently (a template over
//                   the node's children, or nothing: the source bytes are copied). The GLSL writer
//                   changes nothing; HLSL and WGSL override the hooks they need: type names,
//                   built-in calls (one table, a column per language), operators, constructors,
//                   literals, qualifiers, declarations, statements, reserved words.
//
// The tree is meant for more than export: each node's span and kind say exactly which text of the
// library it stands for (a mutation tester replaces one node's text and keeps the rest).
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "internal.hpp"

namespace shadebook::exporter::translate {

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

Ty scalar_ty(Base b);
Ty vec_ty(Base b, int n);
Ty mat_ty(int c, int r, Base b = Base::float_);
Ty elem(const Ty& t);                          // an array's element
std::optional<Ty> glsl_type(std::string_view s);  // GLSL's built-in type names
std::string base_name(Base b);                 // "float", "int", ...
std::string glsl_name(const Ty& t);            // "vec3", "mat3x2", "sb_Light[4]"
Base promote(Base a, Base b);

// --- lexemes --------------------------------------------------------------------------------------

struct Lex {
  enum Kind { ident, number, op, end } kind = end;
  std::string text;
  std::size_t b = 0, e = 0;  // bytes in the piece
};

// The code tokens of tokens [from_tok, to_tok) of `text`: comments and preprocessor lines
// skipped, punctuation joined into GLSL's operators.
std::vector<Lex> lex(std::string_view text, const std::vector<syntax::Token>& toks, std::size_t from_tok, std::size_t to_tok);
bool is_float_literal(std::string_view s);

// --- built-in functions: one row each, a column per language --------------------------------------

enum class Rule { same, scalar, boolean, bvec, vec3, transpose, as_int, as_uint, as_float };

struct Builtin {
  const char* glsl;
  const char* hlsl;  // "": no HLSL form (an error)
  const char* wgsl;  // "": no WGSL form (an error)
  Rule rule;         // the result's type
  int args;          // -1: any
};
const Builtin* find_builtin(std::string_view glsl_name);
// A GLSL built-in family the translators have no row for (texture(), imageLoad(), barrier(), ...).
bool unsupported_builtin(std::string_view glsl_name);

// --- the tree -------------------------------------------------------------------------------------

enum class NodeKind : std::uint8_t {
  root,         // a whole piece
  type,         // a type as written (its name token)
  qualifier,    // a precision qualifier (highp, mediump, lowp) with the white space after it
  literal,      // a number (op: its text)
  boolean,      // true, false
  name,         // a variable, global or macro use (op: the name; sym: the local it is, -1 none)
  paren,        // ( e )
  comma,        // a, b
  assign,       // a OP b (op: "=", "+=", ...)
  ternary,      // c ? a : b
  binary,       // a OP b
  unary,        // OP a (op: "-", "+", "!", "~", "++", "--")
  postfix,      // a++ a-- (op)
  field,        // a.f of a struct (kids: base, a leaf for f)
  swizzle,      // v.xyz (kids: base, a leaf for the letters; op: the letters)
  index,        // a[i]
  length,       // a.length()
  call,         // a user function's call (fn: its overload)
  builtin,      // a GLSL built-in's call (builtin: its row; op: its name)
  constructor,  // T(...) of a built-in type or struct
  leaf,         // a token that a writer may respell (a field's name, a swizzle's letters)
  // Declarations and statements.
  param,        // one parameter: qualifiers, type, name, dims (sym)
  declaration,  // a local or global declaration statement (kids: qualifiers, the type, declarators)
  declarator,   // name [dims] [= init] in a declaration (sym; kids: the init, if any)
  function,     // a function's signature and body (kids: return type, params, the ')' leaf, body)
  structure,    // struct S { fields };
  member,       // one field declaration of a struct (kids: the type)
  block,        // { ... }
  if_,          // if (c) s [else s]: kids c, then, [else]
  for_,         // for (init; c; step) s: kids init, c, step (-1 when absent), body
  while_,       // while (c) s
  do_,          // do s while (c);
  switch_,      // switch (e) { ... }
  case_,        // case v: / default:
  return_,      // return [e];
  jump,         // break; continue; discard;
  expression,   // e;
  empty,        // ;
  macro,        // #define NAME expression (kids: the expression)
};

struct Node {
  NodeKind kind = NodeKind::leaf;
  std::size_t b = 0, e = 0;   // bytes of the piece it spans
  std::vector<int> kids;      // in source order, spans inside [b, e) (-1: an absent part of a for)
  bool replace = false;       // a writer's: emit `text` (with \x01<k> for kid k's emission) instead of the span
  std::string text;
  std::string op;             // see NodeKind
  Ty ty;
  bool pure = true;           // no assignment, increment or call with out parameters inside
  bool lvalue = false;
  bool primary = false;       // needs no parentheses as an operand of a postfix operator
  bool in_init = false;       // a constructor that is a declaration's whole initializer (array or struct)
  std::string before, after;  // a writer's: text around the node's emission
  bool calls = false;         // a user function's call inside
  bool stmt = false;          // an expression that is a whole statement (or a for's init or step)
  std::size_t name_e = 0;     // constructor, builtin: the end of its name; binary, assign, ternary: the operator's byte
  int sym = -1;               // name, declarator, param: the local symbol (Ast::symbols)
  int ref = -1;               // declarator: its initializer (a kid of the declaration), -1 none
  const Builtin* builtin = nullptr;
  const struct FnSig* fn = nullptr;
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

// What every piece may refer to: the selection's structs, functions, globals and macros.
struct Globals {
  std::map<std::string, StructInfo> structs;
  std::multimap<std::string, FnSig> functions;
  std::map<std::string, Ty> variables;
  std::map<std::string, std::string> macros;     // object-like: name -> replacement text
  std::set<std::string> function_macros;
  std::map<std::string, Ty> macro_types;         // computed on use
  std::set<std::string> macro_busy;
};

// A local variable or parameter of a function.
struct Symbol {
  std::string name;
  Ty ty;
  bool param = false;
  std::string dir = "in";  // a parameter's
  bool written = false;    // assigned, incremented or passed to an out parameter somewhere
  std::size_t at = 0;      // byte of its name
};

// GLSL built-in variables and names that only mean something to GLSL.
bool glsl_only_name(std::string_view n);

// One piece read: its nodes over its own text, the last one its root.
struct Ast {
  std::string_view src;
  std::vector<Node> nodes;
  std::vector<Symbol> symbols;
  std::vector<std::string> declared;      // user names declared here (parameters, locals, fields)
  std::vector<std::size_t> declared_at;
  int root = -1;
  std::string error;                      // the first problem, with error_at its byte
  std::size_t error_at = 0;
  bool failed() const { return !error.empty(); }
  Node& at(int k) { return nodes[static_cast<std::size_t>(k)]; }
  const Node& at(int k) const { return nodes[static_cast<std::size_t>(k)]; }
};

// --- writers --------------------------------------------------------------------------------------

class Translator;

// What a language spells differently. rewrite() is asked of every node, children before their
// parents (the order they were read in); it may set node.replace and node.text, or fail(). The
// defaults change nothing: the GLSL writer is this class itself.
class Writer {
 public:
  virtual ~Writer() = default;
  virtual std::string_view language() const { return "GLSL"; }
  // Each node: false (with the reason through fail) when the language has no form for it.
  virtual bool rewrite(Ast& a, int node) {
    (void)a;
    (void)node;
    return true;
  }
  // A whole piece's text after its nodes' emission (a function of matrices says how to multiply).
  virtual std::string finish(const Piece& p, const syntax::Declaration& d, const Ast& a, std::string text) {
    (void)p;
    (void)d;
    (void)a;
    return text;
  }
  // Pieces the language handles itself: a header (use: lines in its types), a conditional
  // (nullopt: through the front end), a macro or declaration kind without a tree.
  virtual std::string header(const Piece& p) { return p.text; }
  virtual std::optional<std::string> conditional(const Piece& p, Translator& t) {
    (void)p;
    (void)t;
    return std::nullopt;
  }
  // The default (GLSL's): what has no tree passes as written.
  virtual std::optional<std::string> untyped(const Piece& p, const syntax::Unit& u, const syntax::Declaration& d,
                                             Translator& t);
  // A name the piece declares that the language reserves ("" when it may).
  virtual std::string reserved_why(std::string_view name) const {
    (void)name;
    return "";
  }
  // Whether what has no tree (a storage-qualified global, a function-like macro, a directive)
  // passes as written: GLSL's own writer.
  virtual bool glsl_identity() const { return true; }
  // Whether a macro whose replacement is not an expression is an error where it is defined (HLSL
  // keeps macros); else it is left out, and a use of it is the error (WGSL has no preprocessor).
  virtual bool macro_needs_value() const { return true; }
  // Whether the declarations at this point are in a branch of a conditional the writer resolved
  // away (a language without a preprocessor).
  virtual bool skipping() const { return false; }
  // The whole text, after every piece.
  virtual std::string finish_all(std::string text) { return text; }

  std::string error;  // the first problem of the piece being written, with error_at its byte
  std::size_t error_at = 0;
  bool fail(const std::string& msg, std::size_t at) {
    if (error.empty()) {
      error = msg;
      error_at = at;
    }
    return false;
  }
  // The \x01<k> reference of kid k in a template.
  static std::string kid(int k) { return std::string("\x01") + static_cast<char>('0' + k); }
  Translator* tr = nullptr;

 protected:
  // Helpers of the writers' hooks.
  static void replace(Node& n, std::string text) {
    n.replace = true;
    n.text = std::move(text);
  }
  static bool templ(Node& n, std::string t) {  // a template that needs no parentheses around it
    replace(n, std::move(t));
    n.primary = true;
    return true;
  }
  // Kid i's reference, parenthesised when it is not a primary expression.
  static std::string K(const Ast& a, const Node& n, std::size_t i) {
    return a.at(n.kids[i]).primary ? kid(static_cast<int>(i)) : "(" + kid(static_cast<int>(i)) + ")";
  }
  // Another name over the callee of a call or constructor (the arguments as written).
  static bool rename_callee(Ast& a, int k, const std::string& name);
  // GLSL's whole-value == and != of vectors and matrices, as per-component comparisons reduced
  // with all() / any() (a matrix column by column); "" for anything else.
  static std::string whole_compare(const Ast& a, const Node& n);
  // .stpq as .xyzw (HLSL and WGSL have xyzw and rgba only); "" when already so.
  static std::string xyzw_swizzle(const std::string& letters);
};

// Reads every piece of a selection and writes it through one writer.
class Translator {
 public:
  Translator(const Selection& s, Writer& w, std::vector<pp::Diagnostic>& errors);

  // The selection's pieces in the writer's language, before renaming.
  std::string run(bool item_guards);
  // One piece alone (after collect()): "" when it writes nothing or failed (errors said why).
  std::string piece_text(const Piece& p);
  // The typed tree of one piece's declaration (nullopt when it has none).
  std::optional<Ast> read(const Piece& p, const syntax::Unit& u, const syntax::Declaration& d);

  Globals g;
  const Selection& selection() const { return s_; }
  Writer& writer() { return w_; }
  // The type of a macro used in an expression (its replacement read as one), or none.
  Ty macro_type(const std::string& name);
  void error(const Piece& p, std::size_t at, const std::string& what, const std::string& msg);
  // The text of node `k` of `a` with the writer's templates applied.
  static std::string emit(const Ast& a, int k);
  void collect();

 private:
  const Selection& s_;
  Writer& w_;
  std::vector<pp::Diagnostic>& errors_;
  bool collected_ = false;
  std::string declaration(const Piece& p, const syntax::Unit& u, const syntax::Declaration& d);
  void check_names(const Piece& p, const Ast& a, const std::string& what);
};

// The parameters and return type of a function or prototype, read from its declaration.
std::optional<FnSig> signature_of(const syntax::Declaration& d, const Globals& g);
// The line (1-based) and column of byte `at` of a piece, in its library file.
std::pair<int, int> where(const Piece& p, std::size_t at);
// The writer of one language ("glsl": the identity, "hlsl" for a shader model, "wgsl" with the
// -D definitions its conditionals are decided with).
std::unique_ptr<Writer> make_glsl_writer();
std::unique_ptr<Writer> make_hlsl_writer(const std::string& shader_model);
std::unique_ptr<Writer> make_wgsl_writer(const Defines& defines);


}  // namespace shadebook::exporter::translate
