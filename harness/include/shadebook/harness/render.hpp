// shadebook/harness/render.hpp: pictures of the library's functions, rendered by GL from the
// library's own GLSL (flattened by the preprocessor), for `shadebook render` and README.md.
//
// Every image is drawn by a shader that includes the library file it shows; the fixed-function
// panel and the difference image also draw through the driver's own fixed-function pipeline. The
// renderer needs one current compatibility context of OpenGL 3.3 or later (llvmpipe gives 4.5).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "shadebook/harness/backend.hpp"

namespace shadebook::harness::render {

struct Image {
  std::string file;       // "lighting_spheres.png"
  std::string title;      // "Phong, Blinn-Phong, normalised Blinn-Phong, fixed-function GL"
  std::string functions;  // "sb_phongShade, sb_blinnPhongShade, ..."
  std::string formula;    // the notes' formula, HTML
  std::string note;       // measured facts ("max |shadebook - driver| = ...")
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
