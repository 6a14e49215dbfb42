// tools/docs/src/code.hpp: top-level declarations of a GLSL or C++ file, with the comment lines
// directly above each, so that a page can show one function's source and its mirror's.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace shadebook::docs {

struct Chunk {
  int first_line = 0;  // 1-based, its leading comment included
  int head_line = 0;   // the line where the declaration itself starts
  int last_line = 0;
  std::string head;    // the text before its body's '{' (or its ';')
  std::string text;    // the whole chunk, leading comment included
};

// The declarations at brace depth `depth` (0 for GLSL, 1 inside the mirrors' namespace),
// skipping preprocessor lines; comments and strings do not count as braces.
std::vector<Chunk> top_level(std::string_view text, int depth);

// The chunks whose head declares the function `name` ("T name(" / "vec3 sb_x(").
std::vector<const Chunk*> declaring(const std::vector<Chunk>& chunks, std::string_view name);

// The chunk whose head declares struct `name`, or null.
const Chunk* struct_chunk(const std::vector<Chunk>& chunks, std::string_view name);

}  // namespace shadebook::docs
