// shadebook/io/text.hpp: small formats the tools write: depfiles, JSON strings, HTML/XML text,
// folders on the way.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace shadebook::io {

// A Make/Ninja depfile: "target: dep \\\n  dep ...", with spaces, '#' and '\\' escaped and '$' doubled.
std::string depfile(const std::string& target, const std::vector<std::string>& dependencies);

// `s` as a JSON string literal, quotes included (control characters as \uXXXX).
std::string json_quote(std::string_view s);

// `s` as text or an attribute value in HTML and XML: & < > " ' as entities, and the control
// characters XML 1.0 forbids (all below 0x20 but tab, newline, carriage return) as spaces.
std::string markup_escape(std::string_view s);

// Creates `dir` and the folders above it that do not exist; returns "" or why not
// ("cannot create folder 'out/x': a file is in the way"). `created`, when given, is set to whether
// any folder was made.
std::string make_dirs(const std::string& dir, bool* created = nullptr);

}  // namespace shadebook::io
