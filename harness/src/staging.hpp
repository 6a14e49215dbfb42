// harness/src/staging.hpp: how a function's samples lie in what every engine moves (not installed).
//
// The layout is the generator's (generator.hpp): chunk c (four floats) of the sample at (x, y) of
// a grid is texel (x, y * in_chunks + c) of the input texture (its rows interleaved: a sample's
// chunks on adjacent rows, so a quad's fetches share a driver's texture tile), or element
// s * in_chunks + c of an input buffer; results come back per render-target chunk (row-major
// texels) or per sample from a buffer. The GL executor, the Vulkan engine and the WebGL page all
// stage through these.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

#include "shadebook/harness/generator.hpp"

namespace shadebook::harness::staging {

// A function's sizes in what the engines move: floats, vec4 chunks, samples per draw.
struct Sizes {
  Sizes(const Layout& l, const Grid& g)
      : in_floats(static_cast<std::size_t>(l.in_floats)),
        out_floats(static_cast<std::size_t>(l.out_floats)),
        in_chunks(static_cast<std::size_t>(std::max(1, l.in_chunks()))),
        out_chunks(static_cast<std::size_t>(l.out_chunks())),
        per_draw(static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.height)) {}
  std::size_t in_floats, out_floats, in_chunks, out_chunks, per_draw;
};

// The input texture's texel (row-major, width `width`) that holds chunk c of the draw's sample s:
// (s % width, (s / width) * chunks + c). The texture is width x (height * chunks); a draw of n
// samples fills its first rows_for(n) * chunks rows.
inline std::size_t texel_of(std::size_t s, std::size_t c, std::size_t chunks, std::size_t width) {
  return ((s / width) * chunks + c) * width + s % width;
}

// n samples of `src` (in_floats each) into chunks [first, first + their chunks) of each sample's
// `chunks`: the lanes that hold inputs only (the caller zeroes `out` first; a batch of several
// functions places each one's samples in its own span of chunks). place_texels: into the input
// texture's texels (texel_of, the grid `width` wide); place_elements: sample s's chunks at
// elements s * chunks .. (a storage buffer's layout).
void place_texels(const float* src, std::size_t n, std::size_t in_floats, std::size_t first, std::size_t chunks,
                  std::size_t width, float* out);
void place_elements(const float* src, std::size_t n, std::size_t in_floats, std::size_t first, std::size_t chunks,
                    float* out);

// One function's samples [base, base + n) of `inputs`, `chunks` a sample, into all of `out`
// (zeros in the unused lanes, chunks and samples): the texture's texels, or a buffer's elements.
void pack_texture(const std::vector<float>& inputs, std::size_t base, std::size_t n, std::size_t in_floats,
                  std::size_t chunks, const Grid& g, std::vector<float>& out);
void pack_elements(const std::vector<float>& inputs, std::size_t base, std::size_t n, std::size_t in_floats,
                   std::size_t chunks, std::vector<float>& out);

// One output chunk read back from a render target (`texels`: row-major RGBA, sample s at texel
// s) into samples [base, base + n) of `out` (out_floats each): chunk c's four floats, those of
// them that are outputs.
void unpack_chunk(const float* texels, std::size_t chunk, std::size_t base, std::size_t n, std::size_t out_floats,
                  std::vector<float>& out);

// n samples of results from a buffer of out_chunks vec4s each (storage buffer, transform
// feedback) into samples [base, base + n) of `out`.
void unpack_elements(const float* elements, std::size_t base, std::size_t n, std::size_t out_chunks,
                     std::size_t out_floats, std::vector<float>& out);

// The vertex stage through a varying: one point per sample of the grid, on its pixel. Four floats
// per point: its pixel's centre in clip space (x, y), then in pixels (the texel it fetches).
std::vector<float> point_vertices(const Grid& g);

// The triangle that covers the viewport (the fragment stage): three clip-space (x, y).
inline constexpr float kTriangle[6] = {-1.f, -1.f, 3.f, -1.f, -1.f, 3.f};

// The rows of the grid samples [0, n) fill: a short last batch draws and reads only these.
inline std::size_t rows_for(std::size_t n, const Grid& g) {
  const auto w = static_cast<std::size_t>(g.width);
  return (n + w - 1) / w;
}

}  // namespace shadebook::harness::staging
