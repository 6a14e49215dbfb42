// shadebook render: PNG pictures of the library's functions, rendered by OpenGL (Mesa llvmpipe)
// from the library's own GLSL, and an index.html that shows them with their formulas and the
// latest conformance matrix.
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "shadebook/harness/backend.hpp"
#include "shadebook/harness/render.hpp"
#include "shadebook/io/atomic_file.hpp"
#include "shadebook/io/file_set.hpp"

namespace shadebook::cli {
namespace {

struct Options {
  std::string dir = "render", matrix;
};

int run(Options opts) {
  const std::string& dir = opts.dir;
  std::string& matrix = opts.matrix;
  if (matrix.empty()) matrix = dir + "/conformance.md";
  // The matrix first (a text file under its limit; none there is said on the page), then the GPU,
  // then every file at once (io::write_file_set: all or nothing).
  std::string md;
  if (std::string why = io::read_file(matrix, md, io::limits::text); !why.empty() && why != std::strerror(ENOENT)) {
    std::fprintf(stderr, "shadebook render: error: cannot read the conformance matrix '%s': %s\n", matrix.c_str(), why.c_str());
    return 1;
  }
  // Mesa reads GALLIUM_DRIVER when the first screen is made: the pictures are llvmpipe's.
  ::setenv("GALLIUM_DRIVER", "llvmpipe", 1);
  std::vector<harness::render::Image> images;
  std::string where;
  try {
    harness::Opened o = harness::open_first({"egl", "osmesa"}, "llvmpipe", {harness::Api::gl_compat, 3, 3});
    where = std::string(o.backend->name()) + ", " + o.context->info().renderer;
    images = harness::render::render_all(*o.context);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "shadebook render: error: %s\n", e.what());
    return 1;
  }
  std::map<std::string, std::string> files;
  for (const auto& im : images) files[im.file] = harness::render::encode_png(im);
  const std::string missing = "No conformance matrix was found at " + matrix +
                              ": run 'shadebook check --format md -o " + matrix + "' and render again.";
  files["index.html"] = harness::render::index_html(images, md, missing);
  if (std::string err = io::write_file_set(dir, files, "shadebook render"); !err.empty()) {
    std::fprintf(stderr, "shadebook render: error: %s; nothing written\n", err.c_str());
    return 1;
  }
  for (const auto& im : images)
    std::printf("%s/%s  %dx%d  %s\n", dir.c_str(), im.file.c_str(), im.width, im.height, im.title.c_str());
  std::printf("%s/index.html  (%s; conformance matrix: %s)\n", dir.c_str(), where.c_str(), md.empty() ? "none" : matrix.c_str());
  return 0;
}

Runner define(Definition& d) {
  auto o = std::make_shared<Options>();
  d.usage("shadebook render [-o DIR] [--matrix FILE]");
  d.description(
      "Renders a picture of every library function through OpenGL on Mesa llvmpipe (EGL, else OSMesa),\n"
      "each from the library's own GLSL: lit spheres (Phong, Blinn-Phong, energy-normalised Blinn-Phong,\n"
      "the driver's fixed-function GL) and the difference of shadebook's fixed-function shader against\n"
      "the driver's pipeline; attenuation over distance and spot falloff over angle, and lit planes;\n"
      "interpolation curves; Catmull-Rom in 2D; bilinear interpolation; a heightfield's normals; Frenet\n"
      "and rotation-minimising frames. The plots carry axes, ticks, labels and a legend (DejaVu Sans,\n"
      "fonts-dejavu-core; $SHADEBOOK_FONT names another .ttf). Writes the PNGs and index.html into DIR,\n"
      "every file atomically. The images are deterministic.");
  d.output(o->dir, "the folder to write into (default: render; made if missing)", "-o", "DIR");
  d.text("--matrix", o->matrix, "FILE",
         "the Markdown of 'shadebook check --format md' to show in index.html\n"
         "(default: DIR/conformance.md; the page says so when there is none)",
         Complete::file);
  d.footer("exit status: 0 written, 1 a GL or file error, 2 usage errors");
  return [o] { return run(*o); };
}

Registration reg{"render", "PNG pictures of every function, rendered by GL, and index.html", define};

}  // namespace
}  // namespace shadebook::cli
