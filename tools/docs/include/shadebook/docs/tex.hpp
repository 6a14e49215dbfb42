// shadebook/docs/tex.hpp: the TeX of the notes' equations as MathML, which browsers typeset
// themselves (MathML Core: Chromium 109 and later, Firefox), so the site needs no script for it.
//
// The subset is what the notes use: fractions, roots, sub- and superscripts (prescripts as in
// {}^A T_B), \left ... \right fences, pmatrix, cases and aligned environments, \text, \mathbb,
// \vec, Greek letters and the operators and relations of vector algebra.
#pragma once

#include <string>
#include <string_view>

namespace shadebook::docs {

struct MathResult {
  std::string mathml;  // <math display="block">...</math>, or empty on error
  std::string error;   // "unknown command \\foo at offset 12", or empty
};

// `display`: a block equation (display="block"), else inline.
MathResult tex_to_mathml(std::string_view tex, bool display = true);

}  // namespace shadebook::docs
