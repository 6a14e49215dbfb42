// shadebook/harness/render.hpp: pictures of the library's functions, rendered by GL from the
// library's own GLSL (flattened by the preprocessor), for `shadebook render` and README.md.
//
// Every image is drawn by a shader that includes the library file it shows; the fixed-function
// panel and the difference image also draw through the driver's own fixed-function pipeline. The
// renderer needs one current compatibility context of OpenGL 3.3 or later (llvmpipe gives 4.5).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "shadebook/harness/backend.hpp"

namespace shadebook::harness::render {

// ---- the pictures, as data: what `shadebook render` draws and `shadebook docs` shows ----------

// An axis of a plot: its label with the unit, the range shown, and the step between ticks (ticks
// at the multiples of `step` inside [lo, hi]). The PNG plots here and the SVG plots of `shadebook
// docs` draw their axes from the same description.
struct Axis {
  std::string label;  // "distance d (scene units)"
  double lo = 0, hi = 1;
  double step = 0.5;
  std::vector<double> ticks() const;
  std::string format(double v) const;  // a tick's label, with the decimals `step` needs
};

// One curve: its legend text, its colour (0..1 sRGB) and, in a plot picture, the GLSL function of
// x (`float NAME(float x)`, defined in Picture::glsl) the shader draws.
struct Series {
  std::string label;
  std::array<float, 3> colour{0, 0, 0};
  std::string glsl;
};

struct Plot {
  Axis x, y;
  std::vector<Series> series;
  std::vector<std::array<double, 2>> points;  // marked data points (control values), black dots
  std::string points_label;                   // their legend entry
};

enum class Kind {
  shader,         // a fragment shader (Picture::glsl) drawn over the whole image
  plot,           // curves of Plot::series drawn by the GPU; axes, ticks and legend added here
  spheres,        // the shader's three panels and the driver's fixed-function sphere beside them
  ff_difference,  // shadebook's fixed-function shader against the driver's pipeline, and their difference
};

struct Picture {
  std::string file;      // "attenuation_curves.png"
  std::string title;     // one line
  std::string alt;       // the image's alternative text: what it shows, for a reader who cannot see it
  std::string caption;   // which functions, colours and parameters (HTML)
  std::string formula;   // the notes' formulas it draws (HTML)
  std::vector<std::string> shows;  // the public functions it draws ("sb_attenuation")
  std::string includes;  // the library files the shader includes ("#include ..." lines)
  Kind kind = Kind::shader;
  std::string glsl;      // shader: the fragment shader after the includes; plot: the series' functions
  Plot plot;             // kind plot
  int width = 0, height = 0;
};

// Every picture of the gallery, in the order `render` writes them.
const std::vector<Picture>& pictures();

struct Image {
  std::string file;       // "lighting_spheres.png"
  std::string title;      // "Phong, Blinn-Phong, normalised Blinn-Phong, fixed-function GL"
  std::string alt;        // alternative text
  std::string functions;  // the caption: "sb_phongShade, sb_blinnPhongShade, ..." (HTML)
  std::string formula;    // the notes' formula, HTML
  std::string note;       // measured facts ("max |shadebook - driver| = ...")
  std::vector<std::string> shows;  // the public functions it draws
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // top row first
};

// Renders every picture. Throws GlError (compile log mapped to the library's files) on failure.
std::vector<Image> render_all(const Context& context);

// PNG bytes of an image (deterministic: the same pixels give the same bytes).
std::string encode_png(const Image& image);

// index.html: every image with its functions, formula and notes, then the conformance matrix
// (`matrix_md`, the Markdown of `shadebook check --format md`), or `matrix_missing` when none.
std::string index_html(const std::vector<Image>& images, const std::string& matrix_md,
                       const std::string& matrix_missing);

// Where on the Blinn-Phong sphere the highlight must be (pixel, top row first), and a pixel far
// outside the spot cone with the value it must have: the renderer's own known answers for tests.
struct KnownPixels {
  int highlight_x = 0, highlight_y = 0;    // in lighting_spheres.png, the Blinn-Phong panel
  int dark_x = 0, dark_y = 0;              // in attenuation_planes.png, the spot panel
  std::uint8_t dark_value[3] = {0, 0, 0};  // the scene's ambient alone
};
KnownPixels known_pixels();

}  // namespace shadebook::harness::render
