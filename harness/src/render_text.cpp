// harness/src/render_text.cpp: text and rectangles on the CPU side of the PNG plots.
#include "render_text.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#define STB_TRUETYPE_IMPLEMENTATION
#define STBTT_STATIC
#include <stb/stb_truetype.h>

namespace shadebook::harness::render {

void Canvas::blend(int x, int y, Rgb c, float a) const {
  if (x < 0 || y < 0 || x >= w || y >= h || a <= 0) return;
  a = std::min(a, 1.0f);
  std::uint8_t* p = &(*px)[static_cast<std::size_t>((y * w + x) * 4)];
  for (int i = 0; i < 3; ++i) {
    const float v = p[i] / 255.0f * (1 - a) + c[static_cast<std::size_t>(i)] * a;
    p[i] = static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
  }
  p[3] = 255;
}

void Canvas::fill(int x0, int y0, int x1, int y1, Rgb c, float a) const {
  for (int y = std::max(0, y0); y < std::min(h, y1); ++y)
    for (int x = std::max(0, x0); x < std::min(w, x1); ++x) blend(x, y, c, a);
}

namespace {

// The code points of a UTF-8 string (an invalid byte reads as U+FFFD).
std::vector<int> codepoints(std::string_view s) {
  std::vector<int> out;
  for (std::size_t i = 0; i < s.size();) {
    const auto b = static_cast<unsigned char>(s[i]);
    int n = b < 0x80 ? 0 : (b >> 5) == 6 ? 1 : (b >> 4) == 14 ? 2 : (b >> 3) == 30 ? 3 : -1;
    if (n < 0 || i + static_cast<std::size_t>(n) >= s.size()) {
      out.push_back(0xFFFD);
      ++i;
      continue;
    }
    int cp = n == 0 ? b : b & (0x3F >> n);
    for (int k = 1; k <= n; ++k) cp = (cp << 6) | (static_cast<unsigned char>(s[i + static_cast<std::size_t>(k)]) & 0x3F);
    out.push_back(cp);
    i += static_cast<std::size_t>(n) + 1;
  }
  return out;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

struct Font::Impl {
  std::string data;
  stbtt_fontinfo info{};
};

Font::Font() : impl_(std::make_unique<Impl>()) {
  std::vector<std::string> tried;
  if (const char* env = std::getenv("SHADEBOOK_FONT"); env != nullptr && *env != '\0') tried.push_back(env);
  tried.push_back("/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf");
  for (const auto& path : tried) {
    impl_->data = slurp(path);
    if (impl_->data.empty()) continue;
    const auto* bytes = reinterpret_cast<const unsigned char*>(impl_->data.data());
    if (stbtt_InitFont(&impl_->info, bytes, stbtt_GetFontOffsetForIndex(bytes, 0)) != 0) return;
  }
  std::string list;
  for (const auto& p : tried) list += (list.empty() ? "" : ", ") + p;
  throw std::runtime_error("render: no TrueType font for the plots' labels (tried " + list +
                           "): install Debian's fonts-dejavu-core, or set SHADEBOOK_FONT to a .ttf file");
}

Font::~Font() = default;

const Font& Font::get() {
  static const Font font;
  return font;
}

double Font::width(std::string_view utf8, double px) const {
  const float scale = stbtt_ScaleForPixelHeight(&impl_->info, static_cast<float>(px));
  double x = 0;
  const std::vector<int> cps = codepoints(utf8);
  for (std::size_t i = 0; i < cps.size(); ++i) {
    int advance = 0, lsb = 0;
    stbtt_GetCodepointHMetrics(&impl_->info, cps[i], &advance, &lsb);
    x += static_cast<double>(advance) * scale;
    if (i + 1 < cps.size()) x += static_cast<double>(scale) * stbtt_GetCodepointKernAdvance(&impl_->info, cps[i], cps[i + 1]);
  }
  return x;
}

void Font::draw(const Canvas& c, std::string_view utf8, double x, double y, double px, Rgb colour, double align,
                bool vertical) const {
  const stbtt_fontinfo* f = &impl_->info;
  const float scale = stbtt_ScaleForPixelHeight(f, static_cast<float>(px));
  int ascent = 0, descent = 0, gap = 0;
  stbtt_GetFontVMetrics(f, &ascent, &descent, &gap);
  const int asc = static_cast<int>(std::ceil(static_cast<double>(ascent) * scale)), desc = static_cast<int>(std::ceil(-static_cast<double>(descent) * scale));
  const double total = width(utf8, px);
  const int tw = static_cast<int>(std::ceil(total)) + 2, th = asc + desc + 1;
  // Coverage of the whole line, its baseline at row asc; then composited (turned, if vertical).
  std::vector<float> cover(static_cast<std::size_t>(tw * th), 0.0f);
  const std::vector<int> cps = codepoints(utf8);
  double pen = 0;
  for (std::size_t i = 0; i < cps.size(); ++i) {
    const float shift = static_cast<float>(pen - std::floor(pen));
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    stbtt_GetCodepointBitmapBoxSubpixel(f, cps[i], scale, scale, shift, 0, &x0, &y0, &x1, &y1);
    const int gw = x1 - x0, gh = y1 - y0;
    if (gw > 0 && gh > 0) {
      std::vector<unsigned char> g(static_cast<std::size_t>(gw * gh));
      stbtt_MakeCodepointBitmapSubpixel(f, g.data(), gw, gh, gw, scale, scale, shift, 0, cps[i]);
      for (int gy = 0; gy < gh; ++gy)
        for (int gx = 0; gx < gw; ++gx) {
          const int tx = static_cast<int>(std::floor(pen)) + x0 + gx, ty = asc + y0 + gy;
          if (tx < 0 || ty < 0 || tx >= tw || ty >= th) continue;
          float& v = cover[static_cast<std::size_t>(ty * tw + tx)];
          v = std::min(1.0f, v + g[static_cast<std::size_t>(gy * gw + gx)] / 255.0f);
        }
    }
    int advance = 0, lsb = 0;
    stbtt_GetCodepointHMetrics(f, cps[i], &advance, &lsb);
    pen += static_cast<double>(advance) * scale;
    if (i + 1 < cps.size()) pen += static_cast<double>(scale) * stbtt_GetCodepointKernAdvance(f, cps[i], cps[i + 1]);
  }
  const int ox = static_cast<int>(std::lround(vertical ? x : x - align * total));
  const int oy = static_cast<int>(std::lround(vertical ? y + align * total : y));
  for (int v = 0; v < th; ++v)
    for (int u = 0; u < tw; ++u) {
      const float a = cover[static_cast<std::size_t>(v * tw + u)];
      if (a <= 0) continue;
      if (vertical) c.blend(ox + (v - asc), oy - u, colour, a);
      else c.blend(ox + u, oy + (v - asc), colour, a);
    }
}

}  // namespace shadebook::harness::render
