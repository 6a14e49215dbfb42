// shadebook/export/export.hpp: engine-ready text from the library: only what the roots reach,
// under the engine's names, with a banner that says what was measured.
//
// An export has two halves with a seam between them:
//
//   select()   (language-neutral) resolves the roots (names, globs, signatures, files, or the
//              calls of a user's shader), asks glslang which overload every call resolves to, keeps
//              exactly the functions reachable from the roots and the structs, macros, globals and
//              conditionals they use, in the order of the library's own flattened text (which every
//              compiler accepts), with each function's doc comment and its file's header lines that
//              concern it. The result, a Selection, holds that text before renaming, the renames,
//              and the facts the banner states (proof from a record of `shadebook check --export`).
//   Backend    renders a Selection in one language. GLSL ships here (backend("glsl")); another
//              language (HLSL) adds a Backend of its own and registers it with add_backend().
//
// Typical use:
//   std::string err;
//   auto lib = shadebook::exporter::Library::open(shadebook::pp::library_glsl_dir(), &err);
//   shadebook::exporter::Options o;
//   o.roots = {"sb_blinnPhong"};
//   o.target = shadebook::pp::Target::es300;
//   o.prefix = "my_";
//   shadebook::exporter::Export e = shadebook::exporter::run(*lib, o);
//   if (e.ok) std::fputs(e.text.c_str(), stdout);
//   else for (const auto& d : e.diagnostics) std::fputs(shadebook::pp::format(d).c_str(), stderr);
//
// For one function's copy-ready text (shadebook docs, shadebook check --export):
//   export_function(*lib, fn, target, prefix)
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "shadebook/preprocess/preprocess.hpp"
#include "shadebook/syntax/syntax.hpp"

namespace shadebook::exporter {

class Engine;  // shadebook/export/engine.hpp

// --- the library --------------------------------------------------------------------------------

struct LibraryFunction;

// One file of the library; its declarations are read on first use (an export reads few files).
class LibraryFile {
 public:
  std::string name;       // root-relative: "shadebook/lighting/phong.glsl"
  std::string path;       // root + "/" + name
  std::string canonical;  // its real path (the preprocessor's identity of the file)
  std::string text;
  const syntax::Unit& unit() const;      // its declarations (views into text)
  const syntax::Header& header() const;  // its header comment
  const std::vector<LibraryFunction>& functions() const;  // its function definitions, in order

 private:
  void parse() const;
  mutable bool parsed_ = false;
  mutable syntax::Unit unit_;
  mutable syntax::Header header_;
  mutable std::vector<LibraryFunction> functions_;
};

struct LibraryFunction {
  const LibraryFile* file = nullptr;
  std::size_t decl = 0;              // index into file->unit().decls
  std::string name;                  // "sb_blinnPhong"
  std::string signature;             // "sb_blinnPhong(vec3,vec3,vec3,float)"
  std::string display;               // "float sb_blinnPhong(vec3 N, vec3 L, vec3 V, float shininess)"
  bool is_public = false;            // sb_lowerCamel; sb_<family>_<helper> are private helpers
  std::vector<pp::Target> targets;   // what its file's header claims for it
  const syntax::HeaderEntry* targets_line = nullptr;  // the header line that says so, if any
  const syntax::Declaration& declaration() const { return file->unit().decls[decl]; }
};

// Not thread-safe: one thread uses a Library at a time (files are parsed as they are needed).
class Library {
 public:
  // Every .glsl file under `glsl_root` (the library's glsl/ or a copy of it), read.
  // nullptr, with the reason in `error`, when the folder cannot be read.
  static std::unique_ptr<Library> open(const std::string& glsl_root, std::string* error);

  const std::string& root() const { return root_; }
  const std::vector<std::unique_ptr<LibraryFile>>& files() const { return files_; }
  // Every function definition of every file, in file order (reads every file).
  const std::vector<LibraryFunction>& functions() const;
  // The functions named `name`, reading only the files whose text holds the name.
  std::vector<const LibraryFunction*> functions_named(std::string_view name) const;
  const LibraryFile* file(std::string_view name_or_canonical) const;
  const LibraryFunction* function(const LibraryFile* file, std::size_t decl) const;
  // The corrections to the notes (glsl/README.md) that name a function: "§3.2, (3.2.6), the
  // reflection vector (correction 10 in glsl/README.md)".
  std::vector<std::string> corrections(const std::string& function) const;
  // A digest of everything an export of the library is made from: every file's name and text and
  // glsl/README.md (its corrections). Only for this build's own records (libstdc++'s std::hash,
  // which is fast; export_index.txt is made by the same program that reads it), never persisted
  // beyond them.
  const std::string& digest() const;

 private:
  const std::string& readme() const;  // glsl/README.md ("" when there is none), read once
  std::string root_;
  std::vector<std::unique_ptr<LibraryFile>> files_;
  std::map<std::string, const LibraryFile*, std::less<>> by_name_;  // root-relative and canonical names
  mutable std::vector<LibraryFunction> functions_;
  mutable bool all_ = false;
  mutable bool corrections_read_ = false, readme_read_ = false;
  mutable std::string readme_, digest_;
  mutable std::map<std::string, std::vector<std::string>> corrections_;
  mutable std::map<std::string, std::vector<const LibraryFunction*>, std::less<>> named_;  // functions_named's answers
};

// --- options ------------------------------------------------------------------------------------

struct Options {
  // Public function names ("sb_blinnPhong"; struct and macro names too), globs ("sb_quat*"),
  // signatures ("sb_safeNormalize(vec3,vec3)"), or library files ("shadebook/lighting/phong.glsl";
  // a bundle file stands for the files it includes).
  std::vector<std::string> roots;
  // A user's shader: its export is what it uses (every call as glslang resolves it, and every
  // library struct, macro or global it names). Its #includes resolve as `include` resolves them.
  std::string from;
  std::string from_shown;  // how the banner names `from` ("" as given): relative to the output's folder
  std::string stage;  // its stage: vert frag comp geom tesc tese ("" from its extension; frag if none)
  std::vector<std::string> include_dirs;  // for `from`, before the library's folder
  std::vector<std::pair<std::string, std::string>> defines;  // -D: written first, and used to compile
  // The GLSL the text is for: its #version (with version_line) and default precision, which
  // functions are available, which names are reserved. nullopt: every target the roots claim, and
  // the output is a block without #version, for an existing shader.
  std::optional<pp::Target> target;
  bool version_line = true;      // with a target: write #version (and ES precision) as include does
  // The engine's prefix: "sb_" becomes prefix and "SB_" its upper case, in code and in the
  // comments that name exported things ("my_" gives my_blinnPhong, my_Light, MY_PI; "" drops it).
  std::optional<std::string> prefix;
  std::string guard;             // wrap the code in #ifndef GUARD / #define GUARD / #endif
  // Each function, struct, macro and global under its own #ifndef (guard_name), so that two
  // exports that share code can go into one shader, or one include the other.
  bool item_guards = true;
  // The engine that compiles the text itself (shadebook/export/engine.hpp): "" none, or "three".
  // It decides the GLSL (no --target), what the text starts with (no #version, precision only
  // where the material needs it); a name it defines is an error; --from reads the shader as it
  // compiles it (its prefix before, its chunks for #include <...>).
  std::string engine;
  std::string material;          // the engine's material ("" its default: three's ShaderMaterial)
  std::string engine_package;    // three: the package (--three PATH); "" the one above --from, or none
  std::string language = "glsl";  // the Backend that renders it
  std::string shader_model;       // HLSL: "5.0" (the default when empty) or "6.0" (shadebook/export/hlsl.hpp)
  // The proof record (shadebook check --export --proof-out); "" for the one shipped beside the
  // library, "-" for none (every proof "not measured").
  std::string proof;
  bool banner = true;
  // short: a line per function with its worst ratio and where the full proof is (--explain);
  // full: every configuration, seed, sample count and driver version in the banner itself.
  // cells: full, and under each function a line per cell of its proof (shadebook export --explain).
  enum class BannerStyle { brief, full, cells };
  BannerStyle banner_style = BannerStyle::brief;
  std::string command;           // the command line, for the banner ("shadebook export ...")
  std::string explain;           // the output's name, for the banner's pointer to --explain ("" none)
};

// --- selection (language-neutral) ---------------------------------------------------------------

// One piece of the text, in order.
struct Piece {
  enum class Kind {
    header,       // the lines of a file's header comment that concern what is exported from it
    declaration,  // a declaration with its doc comment, exactly as the library has it
    conditional,  // a conditional directive line around declarations (#if, #else, #endif, ...)
  };
  Kind kind = Kind::declaration;
  const LibraryFile* file = nullptr;
  std::size_t decl = 0;   // declaration and conditional: index into file->unit().decls
  std::string text;       // what is written, before renaming, newline-terminated
  bool blank_before = false;  // a blank line goes before it
};

// What the banner's proof says about one exported public function.
struct Proof {
  std::string function;           // "sb_halfway(vec3,vec3)"
  bool measured = false;
  std::string summary;            // "passed in 54 of 54 cells (...); worst 0.42 of its error budget"
  std::vector<std::string> cells; // every cell: "egl/llvmpipe es300 frag: pass, 0.42 of its budget"
  std::string brief;              // "0.42 of its budget at worst, 54 of 54 cells; 1 known driver deviation"
  std::string why_not;            // when not measured: "the record proves another text"
};

struct Selection {
  std::vector<std::string> roots;                   // as given ("--from lit.frag" for a shader)
  std::vector<const LibraryFunction*> functions;    // every exported function, in text order
  std::vector<const LibraryFunction*> root_functions;
  std::vector<Piece> pieces;
  std::map<std::string, std::string> renames;       // every exported name that changes -> its new name
  std::vector<pp::Target> targets;                  // the target, or every target the roots claim
  std::vector<std::string> dependencies;            // canonical path of every file read
  std::vector<Proof> proofs;                        // one per exported public function
  std::shared_ptr<const Engine> engine;             // Options::engine, opened
  std::string proof_record;                         // the record as the banner names it, "" when none
  std::string proof_record_file;                    // its path
  const Library* library = nullptr;                 // what it was selected from
  std::string closure_text() const;                 // the pieces' text, before renaming
};

// --- results ------------------------------------------------------------------------------------

struct Export {
  bool ok = false;
  bool usage_error = false;                  // the options themselves are wrong (exit 2)
  std::string text;                          // the rendered text (empty when !ok)
  Selection selection;
  std::vector<pp::Diagnostic> diagnostics;   // errors, mapped to the file the user wrote
};

// The whole export: select, then the backend's render.
Export run(const Library& lib, const Options& o);
// The selection alone (`text` is empty): what `run` renders.
Export select(const Library& lib, const Options& o);

// One function exported alone for `target`: renamed with `prefix`, a paste-ready block (no
// #version) when !version_line, the banner left out when !banner.
Export export_function(const Library& lib, const LibraryFunction& fn, pp::Target target,
                       const std::optional<std::string>& prefix, bool version_line = false, bool banner = false);

// One function exported alone in `language` ("glsl": a block for every target it claims, no
// #version; "hlsl": for `shader_model`, "" its default), renamed with `prefix`, the banner left out
// when !banner: what shadebook docs shows and shadebook check --lang hlsl runs.
Export export_function(const Library& lib, const LibraryFunction& fn, std::string_view language,
                       const std::string& shader_model = "", const std::optional<std::string>& prefix = std::nullopt,
                       bool banner = false);

// The selection's pieces read by the translator's front end into its typed tree and written back
// by its GLSL writer, which changes nothing: Selection::closure_text() byte for byte when the tree
// keeps every byte of the library (what the HLSL and WGSL writers start from).
std::string glsl_round_trip(const Selection& s, std::vector<pp::Diagnostic>& errors);

// The hash the proof record keeps for a function and target: of exactly the text of its export
// alone, before renaming, without banner, #version or guard ("fnv1a64:0123456789abcdef").
std::string closure_hash(const Library& lib, const LibraryFunction& fn, pp::Target target);
std::string text_hash(std::string_view text);

// --- back ends ----------------------------------------------------------------------------------

class Backend {
 public:
  virtual ~Backend() = default;
  virtual std::string_view language() const = 0;  // "glsl"
  // The text for an engine: the pieces in the language, renamed, with the banner. Problems that
  // make it impossible (a construct the language has no form for) go to `errors`, naming the
  // function and the construct; the result is then ignored.
  virtual std::string render(const Selection& s, const Options& o, std::vector<pp::Diagnostic>& errors) const = 0;
};
const Backend* backend(std::string_view language);   // nullptr when there is none by that name
void add_backend(std::unique_ptr<Backend> b);         // a language of its own (HLSL)
std::vector<std::string> languages();                 // those there are, sorted

// The banner's lines (each "// ..."), for back ends: version and commit, the command, the roots,
// every exported function (renamed), the target, the licence, the proof. `type_name` spells a
// GLSL type in the back end's language (HLSL's float3 for vec3); none: as GLSL spells it.
// `names` gives a function's exported name by its signature where the language names overloads
// apart (WGSL: "sb_lerp(vec3,vec3,float)" -> "sb_lerp3"); none: the renamed name.
std::vector<std::string> banner_lines(const Selection& s, const Options& o,
                                      std::string (*type_name)(std::string_view glsl_type) = nullptr,
                                      const std::map<std::string, std::string>* names = nullptr);

// The guard macro of one exported declaration (Options::item_guards), stable across versions:
// "SHADEBOOK_" + its name as exported + for a function its parameter types, each "_" + type with
// every other character than letters, digits and '_' written '_':
// SHADEBOOK_my_safeNormalize_vec3_vec3, SHADEBOOK_my_Light; a macro is its own guard (MY_PI).
std::string guard_name(const std::string& exported_name, const std::vector<std::string>* param_types);


// --- the index of glslang's answers -------------------------------------------------------------

// glslang's call graph of each library file's unit and its built-in functions per target, as
// `shadebook export --write-index` records them: every entry is keyed by a hash of the flattened
// text it was computed from, so an entry that no longer matches the library is never used (export
// asks glslang instead). Exports look for it beside the program (build tree) or in
// <prefix>/share/shadebook/ (installed); $SHADEBOOK_EXPORT_INDEX names another file, or "none".
std::string write_index(const Library& lib, const std::string& path);  // "" or why not

// --- the proof record ---------------------------------------------------------------------------

// One cell of `shadebook check --export` for the record.
struct ProofCell {
  std::string config;       // "egl/llvmpipe"
  std::string target;       // "es300"
  std::string stage;        // "frag"
  std::string status;       // "pass", "fail", "known", "error", "unsupported"
  double budget_ratio = 0;
  std::string gl_version;   // "4.5 (Core Profile) Mesa 22.3.6"
};
struct ProofFunction {
  std::string key;          // "shadebook/common/safe.glsl|sb_safeNormalize(vec3,vec3)"
  std::map<std::string, std::string> hashes;  // target -> closure_hash for it
  std::vector<ProofCell> cells;
};
struct ProofRecord {
  std::string shadebook;    // version and commit that wrote it
  std::string command;
  std::uint64_t seed = 0;
  std::size_t samples = 0;
  std::string prefix;       // the prefix the exported forms ran under
  std::vector<ProofFunction> functions;
};
std::string proof_to_json(const ProofRecord& r);
std::optional<ProofRecord> proof_from_json(const std::string& text, std::string* error);
// What a banner reads of the record at `path`: its header and those of the functions `keys` names
// that it holds (in the keys' order), as proof_from_json reads them, without parsing the rest
// where the record has proof_to_json's layout. nullopt, with `error`, when it cannot be read or
// is not a record.
std::optional<ProofRecord> proof_for(const std::string& path, const std::vector<std::string>& keys, std::string* error);
// The record shipped beside the library: <glsl>/../harness/export_proof.json (source tree) or
// <glsl>/../export_proof.json (installed); "" when there is none.
std::string shipped_proof(const std::string& glsl_root);
// Every public function x claimed target whose current export is not the text the record proves
// ("shadebook/x.glsl|sb_f(float) gl330: the record proves fnv1a64:..., the export is now fnv1a64:...").
std::vector<std::string> stale_proofs(const Library& lib, const ProofRecord& r);

// shadebook's version and the commit it was built from ("0.1.0", "2c8675dc89cb" or "unknown").
std::string_view version();
std::string_view commit();

}  // namespace shadebook::exporter
