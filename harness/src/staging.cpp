// harness/src/staging.cpp: packing inputs and unpacking results, for every engine.
#include "staging.hpp"

#include <cstring>

namespace shadebook::harness::staging {

void place_texels(const float* src, std::size_t n, std::size_t in_floats, std::size_t first, std::size_t chunks,
                  std::size_t width, float* out) {
  for (std::size_t s = 0; s < n; ++s, src += in_floats)
    for (std::size_t c = 0, f = 0; f < in_floats; ++c, f += 4)
      std::memcpy(out + texel_of(s, first + c, chunks, width) * 4, src + f,
                  std::min<std::size_t>(4, in_floats - f) * sizeof(float));
}

void place_elements(const float* src, std::size_t n, std::size_t in_floats, std::size_t first, std::size_t chunks,
                    float* out) {
  for (std::size_t s = 0; s < n; ++s, src += in_floats)
    std::memcpy(out + (s * chunks + first) * 4, src, in_floats * sizeof(float));
}

void pack_texture(const std::vector<float>& inputs, std::size_t base, std::size_t n, std::size_t in_floats,
                  std::size_t chunks, const Grid& g, std::vector<float>& out) {
  std::fill(out.begin(), out.end(), 0.f);
  place_texels(inputs.data() + base * in_floats, n, in_floats, 0, chunks, static_cast<std::size_t>(g.width), out.data());
}

void pack_elements(const std::vector<float>& inputs, std::size_t base, std::size_t n, std::size_t in_floats,
                   std::size_t chunks, std::vector<float>& out) {
  std::fill(out.begin(), out.end(), 0.f);
  place_elements(inputs.data() + base * in_floats, n, in_floats, 0, chunks, out.data());
}

void unpack_chunk(const float* texels, std::size_t chunk, std::size_t base, std::size_t n, std::size_t out_floats,
                  std::vector<float>& out) {
  const std::size_t first = chunk * 4;
  if (first >= out_floats) return;
  const std::size_t lanes = std::min<std::size_t>(4, out_floats - first);
  float* dst = out.data() + base * out_floats + first;
  for (std::size_t s = 0; s < n; ++s, dst += out_floats) std::memcpy(dst, texels + s * 4, lanes * sizeof(float));
}

void unpack_elements(const float* elements, std::size_t base, std::size_t n, std::size_t out_chunks,
                     std::size_t out_floats, std::vector<float>& out) {
  for (std::size_t s = 0; s < n; ++s)
    std::memcpy(out.data() + (base + s) * out_floats, elements + s * out_chunks * 4, out_floats * sizeof(float));
}

std::vector<float> point_vertices(const Grid& g) {
  const auto W = static_cast<std::size_t>(g.width), H = static_cast<std::size_t>(g.height);
  std::vector<float> v(W * H * 4);
  for (std::size_t s = 0; s < W * H; ++s) {
    const auto x = static_cast<float>(s % W) + 0.5f;
    const auto y = static_cast<float>(s / W) + 0.5f;
    float* p = &v[s * 4];
    p[0] = 2.f * x / static_cast<float>(g.width) - 1.f;
    p[1] = 2.f * y / static_cast<float>(g.height) - 1.f;
    p[2] = x;
    p[3] = y;
  }
  return v;
}

}  // namespace shadebook::harness::staging
