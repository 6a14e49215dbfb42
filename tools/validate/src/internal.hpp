// Pieces of the validator shared between its source files (not installed).
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "shadebook/compile/unit.hpp"
#include "shadebook/preprocess/preprocess.hpp"
#include "shadebook/validate/validate.hpp"

namespace shadebook::validate {

// A flattened translation unit, before glslang sees it.
struct Prepared {
  bool ok = false;
  std::string text;
  pp::SourceMap map;
};

// Preprocess `in.path` with `pre` (whose host is `host`): the preprocessor's diagnostics go to
// c.diagnostics, the canonical path of every file read to `deps`.
void prepare_unit(pp::FileSystemHost& host, pp::Preprocessor& pre, const compile::Unit& in, Check& c,
                  std::vector<std::string>& deps, Prepared& out);

// A prepared unit compiled by ANGLE (webgl.cpp): one of a run's WebGL checks.
struct WebUnit {
  const std::string* text = nullptr;
  const pp::SourceMap* map = nullptr;
  compile::Unit in;
  WebTarget target = WebTarget::webgl1;
  Check* check = nullptr;
};
// Compiles every unit in one headless browser (WebGL 1 and 2 contexts with every extension it
// offers enabled), filling each check; a browser that cannot start, crashes or hangs is an error
// on each check it leaves undone.
void compile_webgl(std::vector<WebUnit>& units, compile::SourceCache& sources, int timeout_s);

struct ReduceStats {
  int reduced = 0;         // bodies replaced by prototypes
  int kept = 0;            // bodies kept
  int dropped = 0;         // of the reduced, those whose prototype went too (named nowhere else)
  bool ambiguous = false;  // the scanner gave up on the unit: everything kept
};

// The unit's text with the top-level function bodies of the sources marked in `reducible`
// (indexed by source number) replaced by ';' and blank space, so the function becomes a prototype
// and every line keeps its number. A body stays when it holds a directive, sits inside a
// conditional other than an include guard, or uses a name (macro or top-level declaration) that
// a source foreign to it declares: foreign(body_source, declaring_source), or a macro that more
// than one file defines, or follows a #extension, #pragma or precision statement of a foreign
// source. A reduced function whose name occurs nowhere else in what is left of the unit (no call,
// declaration, macro or directive names it) and whose signature no foreign name touches loses its
// prototype too. When anything about the text is unclear (unbalanced braces in a source, a
// conditional inside braces) nothing changes.
// `canon` gives each source number's file identity (sources of one file share it).
std::string reduce_included_bodies(const std::string& text, const pp::SourceMap& map, const std::vector<char>& reducible,
                                   const std::vector<int>& canon, const std::function<bool(int, int)>& foreign,
                                   ReduceStats* stats);

// The sources (numbers) that first appear after the first line of code of the file `own`
// (canonical): their declarations are not visible to that file's bodies in its own unit.
std::vector<int> sources_after_own_code(const std::string& text, const pp::SourceMap& map, const std::string& own);

}  // namespace shadebook::validate
