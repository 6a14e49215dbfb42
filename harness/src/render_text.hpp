// harness/src/render_text.hpp: axes, ticks, labels and legends drawn into the PNG plots of
// `shadebook render` (the curves themselves come from the GPU).
//
// Text is rasterised by stb_truetype (Debian's libstb-dev) from DejaVu Sans (fonts-dejavu-core):
// anti-aliased, and deterministic, since the same font file and the same code give the same
// coverage bytes. $SHADEBOOK_FONT names another TrueType file.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace shadebook::harness::render {

using Rgb = std::array<float, 3>;  // 0..1 sRGB

// An RGBA8 picture, top row first, to draw on.
struct Canvas {
  int w = 0, h = 0;
  std::vector<std::uint8_t>* px = nullptr;
  // Fills [x0, x1) x [y0, y1) (pixels, top row 0) with `c` at opacity `a`.
  void fill(int x0, int y0, int x1, int y1, Rgb c, float a = 1) const;
  void blend(int x, int y, Rgb c, float a) const;
};

class Font {
 public:
  // Loads $SHADEBOOK_FONT or DejaVu Sans; throws std::runtime_error naming the files tried and the
  // Debian package that provides it.
  static const Font& get();
  ~Font();
  // The advance width of `text` in pixels at size `px` (the em height).
  double width(std::string_view utf8, double px) const;
  // Draws `text` with its baseline at y, starting at x (align 0), centred on x (0.5) or ending at
  // x (1). vertical: turned 90 degrees counter-clockwise, reading upwards, x the baseline.
  void draw(const Canvas& c, std::string_view utf8, double x, double y, double px, Rgb colour, double align = 0,
            bool vertical = false) const;

 private:
  Font();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace shadebook::harness::render
