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

// Base64 (RFC 4648, with padding): bytes through text channels (the DevTools protocol's images,
// float32 arrays sent to and from a browser page). decode accepts no other characters than the
// alphabet and padding and returns false on anything else.
std::string base64_encode(std::string_view bytes);
bool base64_decode(std::string_view text, std::string& bytes);

// FNV-1a, 64 bits, as 16 lowercase hex digits: a digest of a text that stays the same on every
// machine and build (a run's inputs in a shard's report; not for security).
std::string fnv1a64(std::string_view text);

// Creates `dir` and the folders above it that do not exist; returns "" or why not
// ("cannot create folder 'out/x': a file is in the way"). `created`, when given, is set to whether
// any folder was made.
std::string make_dirs(const std::string& dir, bool* created = nullptr);

}  // namespace shadebook::io
