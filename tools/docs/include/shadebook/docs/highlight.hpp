// shadebook/docs/highlight.hpp: GLSL and C++ source as HTML with its tokens marked, for the
// reference pages (no script: the classes are coloured by the site's stylesheet).
//
// Classes: c comment, k keyword, t type, b built-in function, n number, s string, p preprocessor
// directive, m SB_ macro, f a name the caller links (its public functions), each a <span>.
#pragma once

#include <functional>
#include <string>
#include <string_view>

namespace shadebook::docs {

enum class Language { glsl, cpp };

// `link`, when given, returns the href for an identifier or an #include path ("" for none); a
// linked token becomes <a class="f" href="...">.
using Linker = std::function<std::string(std::string_view token)>;

std::string highlight(std::string_view code, Language lang, const Linker& link = {});

}  // namespace shadebook::docs
