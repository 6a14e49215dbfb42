// harness/src/staging.cpp: packing inputs and unpacking results, for every engine.
#include "staging.hpp"

#include <cstring>

namespace shadebook::harness::staging {

void pack(const std::vector<float>& inputs, std::size_t base, std::size_t n, std::size_t in_floats, std::size_t stride,
          std::vector<float>& out, bool sample_major) {
  const float* src = inputs.data() + base * in_floats;
  float* dst = out.data();
  if (sample_major) {
    for (std::size_t s = 0; s < n; ++s, dst += stride) {
      std::memcpy(dst, src + s * in_floats, in_floats * sizeof(float));
      std::fill(dst + in_floats, dst + stride, 0.f);
    }
    std::fill(dst, out.data() + out.size(), 0.f);
    return;
  }
  const std::size_t chunks = out.size() / (stride * 4);
  for (std::size_t c = 0; c < chunks; ++c) {
    float* texel = out.data() + c * stride * 4;
    const std::size_t first = 4 * c, lanes = first < in_floats ? std::min<std::size_t>(4, in_floats - first) : 0;
    for (std::size_t s = 0; s < n; ++s, texel += 4) {
      const float* from = src + s * in_floats + first;
      for (std::size_t k = 0; k < 4; ++k) texel[k] = k < lanes ? from[k] : 0.f;
    }
    std::fill(texel, out.data() + (c + 1) * stride * 4, 0.f);
  }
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
