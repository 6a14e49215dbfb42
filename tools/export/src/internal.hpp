// Pieces of the export core shared between its source files (not installed).
#pragma once

#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "shadebook/export/export.hpp"
#include "shadebook/io/atomic_file.hpp"
#include "shadebook/io/text.hpp"
#include "shadebook/compile/compile.hpp"
#include "shadebook/library/library.hpp"
#include "shadebook_build_info.hpp"

namespace shadebook::exporter {

using io::edit_distance;
using library::parse_targets;  // the targets named in a header value
using library::public_name;    // sb_lowerCamel
std::string display_of(const syntax::Declaration& d);         // "vec3 sb_f(vec3 a, out float b)"

using Defines = std::vector<std::pair<std::string, std::string>>;

// A declaration of the library: file and index into its declarations.
struct DeclRef {
  const LibraryFile* file = nullptr;
  std::size_t decl = 0;
  bool operator<(const DeclRef& o) const { return file != o.file ? file < o.file : decl < o.decl; }
  bool operator==(const DeclRef& o) const { return file == o.file && decl == o.decl; }
  const syntax::Declaration& get() const { return file->unit().decls[decl]; }
};

// glslang's call graph of one unit, each function tied to its declaration: in the library (file
// set) or in the user's own files (file null; user_file/user_line say where).
struct UnitGraph {
  bool compiled = false;
  std::vector<pp::Diagnostic> diagnostics;
  struct Fn {
    DeclRef decl;          // file null: not a library function
    std::string mangled;
    std::string name;
    std::string user_file;  // display name of its file, for a user's function
    int user_line = 0;
    std::vector<std::string> calls;  // mangled
  };
  std::vector<Fn> functions;
  std::vector<std::string> global_calls;
};

// A flattened unit and where each of its lines came from.
struct Flat {
  bool ok = false;
  std::string text;
  mutable std::string hash;  // fnv1a64 of text, once asked for
  pp::SourceMap map;
  std::vector<std::string> dependencies;
  std::vector<pp::Diagnostic> diagnostics;
};

// The preprocessor's host for library units: the library's files from the texts the Library
// read (no second read from disk), anything else from the file system.
class LibraryHost : public pp::Host {
 public:
  explicit LibraryHost(const Library& lib) : lib_(lib) {}
  pp::Resolved resolve(const std::string& path) override;
  pp::ReadResult read(const std::string& canonical) override;
  std::string display(const std::string& canonical) override { return fs_.display(canonical); }
  void report(const pp::Diagnostic& d) override { diagnostics.push_back(d); }
  std::vector<pp::Diagnostic> diagnostics;

 private:
  const Library& lib_;
  pp::FileSystemHost fs_;
};

// glslang's answers about the library: the index's when it has them for exactly this text, else
// glslang's own (and remembered for the rest of the process). One Oracle serves a whole export
// (its selection and every proof's): each file is read, flattened and looked up once.
class Oracle {
 public:
  explicit Oracle(const Library& lib);
  // The unit that #includes `file` (the library's folder the include root), without a target:
  // the order of the export, and with the target's name the key of its call graph.
  const Flat& flat(const LibraryFile& file, const Defines& defines);
  // The same unit for a target (#version and precision written): what glslang compiles.
  Flat flatten_for(const LibraryFile& file, pp::Target t, const Defines& defines);
  // The call graph of that unit for `t`.
  const UnitGraph& file_graph(const LibraryFile& file, pp::Target t, const Defines& defines);
  // The call graph of any flattened unit (a user's shader); `stage` as the compiler names it.
  UnitGraph graph_of(const Flat& flat, pp::Target t, compile::Stage stage, const std::string& name) const;
  const std::vector<std::string>& builtins(pp::Target t);
  // Where the index was read from ("" when none was used).
  const std::string& index_path() const { return index_path_; }
  // Flattens text that #includes library files (several roots' files): the export's order.
  Flat flatten_text(const std::string& text);

  // The hash of `fn`'s export alone for `t` (closure_hash) as the index records it, when the index
  // was made from exactly this library (its digest) by this build: "" where the function has no
  // export for `t`; nullopt when the index cannot say.
  std::optional<std::string> recorded_closure(const LibraryFunction& fn, pp::Target t);
  // Library::functions_named, from the index's record of which files define each name when it
  // was made from exactly this library (then only those files are parsed).
  std::vector<const LibraryFunction*> functions_named(std::string_view name);

  // Serialises what the index records for the library (every file, every target it claims, and
  // every public function's closure hash per target), from glslang's answers, never the index's.
  std::string index_text();

 private:
  const Library& lib_;
  LibraryHost host_;
  std::map<std::string, std::unique_ptr<pp::Preprocessor>> preprocessors_;  // by target ("" none) and defines
  std::map<std::string, Flat> flats_;                                       // by file and defines
  std::deque<UnitGraph> store_;                                             // every graph, once
  std::map<std::string, const UnitGraph*> graphs_;                          // by key (targets share)
  std::map<pp::Target, std::vector<std::string>> builtins_;
  io::MappedFile index_;                                 // the index file, mapped on first use
  std::string index_path_;
  bool index_loaded_ = false;
  // Where the index's lines of this library (C, N) begin: the newline before them; 0 when the
  // index has none of this library, -1 not yet known.
  long library_section_ = -1;
  bool library_known();
  // The fields of the line "<tag>\t<name>\t..." of that section (none: empty).
  std::vector<std::string_view> library_fields(char tag, std::string_view name);
  std::string_view index();
  // The graph the index records for `key`, its U line's other keys given the same one; nullptr
  // when the index has none (or a line it cannot read).
  const UnitGraph* from_index(const std::string& key);
  pp::Preprocessor& preprocessor(std::optional<pp::Target> t, const Defines& defines);
  static std::string key_of(const Flat& flat, pp::Target t);
  // Maps glslang's functions to declarations through the unit's SourceMap.
  void attach(const Flat& flat, const compile::CallGraph& cg, UnitGraph& g) const;
};

using io::fnv1a64;  // the digests of units and exports (shadebook::io: 16 hex digits)

// Renames every identifier of `text` that `renames` has, in code and in comments.
std::string apply_renames(const std::string& text, const std::map<std::string, std::string>& renames);

// HLSL (hlsl_backend.cpp, hlsl_writer.cpp over translate.hpp): the back end, and the selection's pieces as HLSL
// before renaming (problems, each naming the function and the construct, into `errors`).
std::unique_ptr<Backend> make_hlsl_backend();
std::string hlsl_translate(const Selection& s, const std::string& shader_model, std::vector<pp::Diagnostic>& errors,
                           bool item_guards = true);
// A GLSL type's HLSL spelling, the translator's own ("vec3" -> "float3"; a struct's name as it is).
std::string hlsl_type_name(std::string_view glsl_type_name);
// WGSL (wgsl_backend.cpp, wgsl_writer.cpp): the back end, the selection's pieces as WGSL before
// renaming (the conditionals decided with `defines`), a GLSL type's WGSL spelling ("vec3" ->
// "vec3f"), and the WGSL name of one overload of a library function, prefix applied
// (shadebook/export/wgsl.hpp: overload_name).
std::unique_ptr<Backend> make_wgsl_backend();
std::string wgsl_translate(const Selection& s, const Defines& defines, std::vector<pp::Diagnostic>& errors);
std::string wgsl_type_name(std::string_view glsl_type_name);
std::string wgsl_function_name(const Selection& s, const std::string& name, const std::string& return_type, std::size_t params);
// Options::item_guards, for every back end: the guard that opens around a piece ("" none), and a
// piece's text in its language under it (its doc comment inside, right above the declaration).
std::string item_guard(const Selection& s, const Piece& p);
std::string guard_item(const std::string& text, const std::string& open);

// The selection without the banner's proofs (those are computed from selections of their own).
Export select_only(const Library& lib, const Options& o, Oracle& oracle);
// The banner's proof of every exported public function, from the record Options::proof names.
void read_proofs(const Library& lib, const Options& o, Selection& s, Oracle& oracle);
// closure_hash with an oracle already at hand.
std::string closure_hash(const Library& lib, const LibraryFunction& fn, pp::Target target, Oracle& oracle);

}  // namespace shadebook::exporter
