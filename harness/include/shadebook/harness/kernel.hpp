// shadebook/harness/kernel.hpp: the parser side of the harness: what a library file declares.
//
// A file's public functions (`TYPE sb_name(TYPE a, ...)`, overloads too) and structs are read from
// the GLSL itself; each function's contract from the header lines the library writes, one line
// per function per key:
//    * targets:   gl110 gl120 gl330 gl450 es100 es300 vk450      (the file; or "targets: sb_f: ...")
//    * domain:    sb_f: d [0, 1000]; N unit; q unitquat; m rotation; T rigid; x any; light.kc [0, 1]
//    * edges:     sb_f: x = a; x = -b; d = 0
//    * ops:       sb_f: dot 2, normalize 1, pow(shininess) 1
//    * offdomain: sb_f: prose (what the function returns outside its domain)
//    * summary:   sb_f: one line saying what it computes (shadebook docs' index and pages)
// so adding a library function needs its GLSL, its reference and these lines, no harness code.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "shadebook/preprocess/preprocess.hpp"

namespace shadebook::harness {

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

struct Contract {
  std::vector<pp::Target> targets;
  std::map<std::string, Spec, std::less<>> domain;  // leaf or parameter path -> spec
  std::vector<Edge> edges;
  std::vector<Op> ops;
  std::string offdomain;
  std::string summary;  // one line, for every overload of the name
  std::vector<std::string> notes;  // what was defaulted ("no ops line: budget from 1 rounding")
};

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
  std::vector<std::string> errors;  // "file:line: error: ..." for lines that do not parse
};

// Parses one file's text. Errors in the header grammar go to `errors`, never silently dropped.
LibraryFile parse_library_file(std::string_view text, const std::string& file);

struct Library {
  std::string root;
  std::vector<LibraryFile> files;
  StructTable structs;  // every struct of every file (a struct may be used by another file)
  std::vector<const Function*> functions() const;
  std::vector<std::string> errors() const;
};

// Every .glsl file under `root` (sorted), parsed. Bundle files (only #includes) have no functions.
Library scan_library(const std::string& root);

// Spec parsing, exposed for tests: "[0, 1000]", "unit", ...
std::optional<Spec> parse_spec(std::string_view s);

}  // namespace shadebook::harness
