// shadebook/docs/sources.hpp: what the reference pages are made of, besides the library itself
// (harness::scan_library): the corrections to the notes and each function's notes section, read
// from glsl/README.md (their one source); the notes' numbered equations and section titles; and
// the measured precision of `shadebook check --format json` reports.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "shadebook/harness/oracle.hpp"

namespace shadebook::docs {

// ---- glsl/README.md --------------------------------------------------------------------------

// One numbered entry of "## Corrections to the notes".
struct Correction {
  int number = 0;
  int line = 0;                        // of its first line in glsl/README.md
  std::string heading;                 // the **bold** lead, Markdown ("§2.4, (2.4.1), smoothstep with `a >= b`.")
  std::string text;                    // the rest, Markdown, one paragraph
  std::vector<std::string> names;      // the sb_ names it mentions, in order, each once
  std::vector<std::string> equations;  // the equation numbers its heading cites ("2.4.1")
};

// A row of the function tables ("## The functions"): the notes' section column of one signature.
struct NotesColumn {
  std::string text;                    // as written: "3.2 (3.2.5), (3.2.6)"
  std::vector<std::string> sections;   // "3.2"
  std::vector<std::string> equations;  // "3.2.5", "3.2.6"; ranges (2.1.2)–(2.1.5) expanded
  bool added = false;                  // "(added)": not in the notes
  int line = 0;
};

struct LibraryReadme {
  std::string path;
  std::vector<Correction> corrections;
  std::string checked;  // the paragraph after the list: "Checked and right as printed: ..." (Markdown)
  std::map<std::string, NotesColumn> notes;  // by signature key, "sb_lerp(float,float,float)"
};

// Parses glsl/README.md; errors ("glsl/README.md:120: error: ...") for a section it cannot find
// or an entry it cannot read.
LibraryReadme parse_library_readme(std::string_view text, const std::string& path, std::vector<std::string>& errors);

// Whether a correction concerns the function `name` whose notes column is `notes` (null: none):
// the correction names it, or its heading cites an equation the function's row cites.
bool concerns(const Correction& c, const std::string& name, const NotesColumn* notes);

// Markdown of one paragraph (code spans, **strong**, *emphasis*, links) as HTML; links whose
// target is not an absolute http(s) URL keep their text only (they point into the repository).
std::string markdown_inline(std::string_view md);

// ---- the notes -------------------------------------------------------------------------------

struct Notes {
  std::string path;
  std::map<std::string, std::string> equations;  // "2.4.1" -> its TeX, without the number
  std::map<std::string, std::string> sections;   // "2.4" -> "Smooth Step" (from the contents)
};

// The display equations $$ ... \quad (N.N.N) $$ and the contents' section titles.
Notes parse_notes(std::string_view text, const std::string& path);

// ---- check reports ---------------------------------------------------------------------------

struct Report {
  std::string path;   // as given
  std::string tool;   // "shadebook check"
  std::uint64_t seed = 0;
  std::size_t samples = 0;  // random samples per function asked for
  std::vector<harness::Result> results;
};

// Reads a `shadebook check --format json` report. On failure returns false with `error` as
// "PATH:LINE:COL: error: ..." or "PATH: error: ...".
bool read_report(const std::string& path, Report& out, std::string& error);
// The same from text (for tests).
bool parse_report(std::string_view text, const std::string& path, Report& out, std::string& error);

}  // namespace shadebook::docs
