// shadebook/library/library.hpp: the one model of a GLSL library: what its files declare.
//
// A file's public functions (`TYPE <prefix>name(TYPE a, ...)`, overloads too) and structs are read
// from the GLSL itself (shadebook::syntax, the one GLSL reader); each function's contract from the
// header lines the library writes, one line per function per key (docs/contract.md is the format):
//    * targets:   gl110 gl120 gl330 gl450 es100 es300 vk450      (the file; or "targets: sb_f: ...")
//    * domain:    sb_f: d [0, 1000]; N unit; q unitquat; m rotation; T rigid; x any; light.kc [0, 1]
//    * edges:     sb_f: x = a; x = -b; d = 0
//    * ops:       sb_f: dot 2, normalize 1, pow(shininess) 1
//    * offdomain: sb_f: prose (what the function returns outside its domain)
//    * summary:   sb_f: one line saying what it computes (shadebook docs' index and pages)
// so adding a library function needs its GLSL, its reference and these lines, no harness code.
// The harness (budgets, inputs), export, docs and validate all read a library through this model.
//
//   shadebook::library::Library lib = shadebook::library::scan_library("glsl");
//   for (const auto& e : lib.errors()) std::fputs(e.c_str(), stderr);   // "file:line: error: ..."
//   for (const auto* fn : lib.functions()) std::puts(fn->sig.display().c_str());
#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "shadebook/preprocess/preprocess.hpp"

namespace shadebook::library {

// --- types ----------------------------------------------------------------------------------

enum class Scalar { float_, int_, bool_ };

struct Type {
  enum class Kind { scalar, vec, mat, structure } kind = Kind::scalar;
  Scalar scalar = Scalar::float_;
  int n = 1;          // vec size, or mat columns (= rows)
  std::string name;   // GLSL spelling: "float", "vec3", "mat4", "sb_Light"
};

std::optional<Type> parse_type(std::string_view name);  // built-in types; structs are looked up

struct Field {
  Type type;
  std::string name;
};

struct StructDef {
  std::string name;
  std::vector<Field> fields;
};

using StructTable = std::map<std::string, StructDef, std::less<>>;

// The number of floats a value of `t` flattens to (column-major for matrices, fields in order).
int flat_size(const Type& t, const StructTable& structs);

// One scalar, vector or matrix inside a parameter: "light.position" at floats [offset, offset+size).
struct Leaf {
  std::string path;
  Type type;  // never a structure
  int offset = 0;
  int size = 0;
};

// Every leaf of a value of type `t` named `path`, starting at `offset`.
void leaves(const Type& t, const std::string& path, int offset, const StructTable& structs,
            std::vector<Leaf>& out);

// --- signatures -----------------------------------------------------------------------------

enum class Dir { in, out, inout };

struct Param {
  Type type;
  std::string name;
  Dir dir = Dir::in;
};

struct Signature {
  Type ret;  // "void" is allowed when there are out parameters: kind scalar, name "void"
  std::string name;
  std::vector<Param> params;
  int line = 0;  // of the definition, 1-based

  std::string key() const;      // "sb_lerp(vec3,vec3,float)": the registry's key
  std::string display() const;  // "vec3 sb_lerp(vec3 a, vec3 b, float t)"
  bool returns_void() const { return ret.name == "void"; }
};

// --- contracts ------------------------------------------------------------------------------

struct Spec {
  enum class Kind { range, unit, unitquat, rotation, rigid, any } kind = Kind::any;
  double lo = 0, hi = 0;  // range
};

struct Edge {
  std::string param;  // leaf path
  enum class Kind { constant, param, negated } kind = Kind::constant;
  double value = 0;   // constant
  std::string other;  // param / negated
  std::string text;   // as written
};

struct Op {
  std::string name;  // "pow"
  std::string arg;   // "shininess" or "2.0" for pow(...), else ""
  int count = 1;
};

// What one operation of an `ops` line costs in the budget model (ORACLE.md's table): the
// operations the model knows, and nothing else, may appear in a contract.
struct OpCost {
  enum class Kind {
    rounded,   // `roundings` ULP, scaled with the result's magnitude too (add, dot, normalize, ...)
    exact,     // no rounding of its own (min, max, abs, floor, ...)
    trig,      // an absolute error on [-pi, pi], plus `roundings` ULP (sin, cos, tan)
    fixed,     // `roundings` ULP, not scaled (asin, acos, atan)
    log,       // `roundings` ULP outside [0.5, 2], an absolute error inside (log, log2)
    exponent,  // (3 + 2|x|) ULP, from its argument (exp, exp2, pow(arg))
  } kind = Kind::rounded;
  double roundings = 0;
};
std::optional<OpCost> op_cost(std::string_view name);
const std::vector<std::string_view>& op_names();  // every name op_cost knows, in ORACLE.md's order

struct Contract {
  std::vector<pp::Target> targets;
  std::map<std::string, Spec, std::less<>> domain;  // leaf or parameter path -> spec
  std::vector<Edge> edges;
  std::vector<Op> ops;
  std::string offdomain;
  std::string summary;  // one line, for every overload of the name
  std::vector<std::string> notes;  // what was defaulted
};

// The header keys a library file may write (docs/contract.md): the contract's and the prose ones
// (use, requires, ref, mirror, options, macros, corrects).
const std::vector<std::string_view>& header_keys();

// The targets a "targets:" value names ("gl330 gl450 es300"); words that name no target go to
// `unknown` when given, else are skipped.
std::vector<pp::Target> parse_targets(std::string_view value, std::vector<std::string>* unknown = nullptr);

struct Function {
  Signature sig;
  Contract contract;
  std::string file;  // root-relative ("shadebook/lighting/phong.glsl")
};

struct LibraryFile {
  std::string file;  // root-relative
  std::vector<pp::Target> targets;
  std::vector<StructDef> structs;
  std::vector<Function> functions;
  std::vector<pp::Diagnostic> diagnostics;  // what does not parse, each naming its line and what to write
  std::vector<std::string> errors;          // the same, formatted: "file:line: error: ..."
};

// How a library names its public functions: "sb_" for shadebook's own, a user's own prefix for
// theirs ("tm_": tm_filmic is public, tm_filmic_helper private).
struct Options {
  std::string prefix = "sb_";
};

// Whether `name` is a public function under `prefix`: the prefix, then lowerCamel
// ("sb_blinnPhong"); "sb_<family>_<helper>" is a private helper.
bool public_name(std::string_view name, std::string_view prefix = "sb_");

// Parses one file's text. Errors in the header grammar go to `errors`, never silently dropped.
LibraryFile parse_library_file(std::string_view text, const std::string& file, const Options& options = {});

struct Library {
  std::string root;
  std::vector<LibraryFile> files;
  StructTable structs;  // every struct of every file (a struct may be used by another file)
  std::vector<const Function*> functions() const;
  std::vector<std::string> errors() const;
};

// Every .glsl file under `root` (sorted), parsed. Bundle files (only #includes) have no functions.
Library scan_library(const std::string& root, const Options& options = {});

// Spec parsing, exposed for tests: "[0, 1000]", "unit", ...
std::optional<Spec> parse_spec(std::string_view s);

}  // namespace shadebook::library
