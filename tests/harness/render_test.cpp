// Tests of shadebook render (harness/src/render.cpp): the pictures are deterministic, come out of
// the GPU with the pixels the scene implies (the highlight where N is nearest H, darkness outside
// the spot's cone), and index.html shows every one of them.
#include "shadebook/harness/render.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "worker.hpp"

namespace {

namespace h = shadebook::harness;
namespace r = shadebook::harness::render;

std::vector<r::Image> render_once() {
  h::Opened o = h::open_first({"egl", "osmesa"}, "llvmpipe", {h::Api::gl_compat, 3, 3});
  return r::render_all(*o.context);
}

const r::Image* find(const std::vector<r::Image>& v, const std::string& file) {
  for (const auto& im : v)
    if (im.file == file) return &im;
  return nullptr;
}

// Runs in a child (GALLIUM_DRIVER=llvmpipe before the first context); returns "" or the failures.
std::string check_pictures() {
  std::ostringstream fail;
  const std::vector<r::Image> a = render_once();
  const std::vector<r::Image> b = render_once();
  const std::size_t count = r::pictures().size();
  if (a.size() != b.size() || a.size() != count) fail << "expected " << count << " pictures twice, got " << a.size() << " and " << b.size() << "\n";
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    if (a[i].rgba != b[i].rgba) fail << a[i].file << ": two renders differ\n";
    if (r::encode_png(a[i]) != r::encode_png(b[i])) fail << a[i].file << ": two PNG encodings differ\n";
    if (a[i].rgba.size() != static_cast<std::size_t>(a[i].width * a[i].height * 4)) fail << a[i].file << ": wrong size\n";
    const std::string png = r::encode_png(a[i]);
    if (png.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0) fail << a[i].file << ": not a PNG\n";
  }
  const r::KnownPixels k = r::known_pixels();
  // The highlight: the centroid of the saturated green pixels of the Blinn-Phong panel (green is
  // 0.2 of the diffuse colour: only the specular lobe saturates it).
  if (const r::Image* s = find(a, "lighting_spheres.png")) {
    double sx = 0, sy = 0;
    int n = 0;
    for (int y = 0; y < s->height; ++y)
      for (int x = 192; x < 384; ++x)
        if (s->rgba[static_cast<std::size_t>((y * s->width + x) * 4 + 1)] >= 250) sx += x, sy += y, ++n;
    if (n == 0) fail << "no highlight on the Blinn-Phong sphere\n";
    else if (std::hypot(sx / n - k.highlight_x, sy / n - k.highlight_y) > 3)
      fail << "Blinn-Phong highlight at (" << sx / n << ", " << sy / n << "), expected (" << k.highlight_x << ", "
           << k.highlight_y << ")\n";
    const std::size_t corner = 0;  // outside every sphere: black
    if (s->rgba[corner] != 0 || s->rgba[corner + 1] != 0 || s->rgba[corner + 2] != 0) fail << "sphere background not black\n";
  } else {
    fail << "no lighting_spheres.png\n";
  }
  // Outside the spot's cone only the scene's ambient is left; inside, under the spot, it is bright.
  if (const r::Image* p = find(a, "attenuation_planes.png")) {
    for (int c = 0; c < 3; ++c) {
      int v = p->rgba[static_cast<std::size_t>((k.dark_y * p->width + k.dark_x) * 4 + c)];
      if (std::abs(v - k.dark_value[c]) > 1) fail << "outside the spot cone: channel " << c << " = " << v << ", expected " << int(k.dark_value[c]) << "\n";
      int centre = p->rgba[static_cast<std::size_t>((96 * p->width + 192 + 96) * 4 + c)];
      if (centre < 200) fail << "under the spot: channel " << c << " = " << centre << "\n";
    }
  } else {
    fail << "no attenuation_planes.png\n";
  }
  // shadebook's fixed-function shader against the driver: black where they agree.
  if (const r::Image* d = find(a, "fixed_function_difference.png")) {
    int worst = 0;
    for (int y = 0; y < d->height; ++y)
      for (int x = 384; x < 576; ++x)
        for (int c = 0; c < 3; ++c) worst = std::max(worst, int(d->rgba[static_cast<std::size_t>((y * d->width + x) * 4 + c)]));
    if (worst > 16) fail << "the difference image is not black: " << worst << " (" << d->note << ")\n";
  } else {
    fail << "no fixed_function_difference.png\n";
  }
  // The plots carry axes, tick labels, axis labels and a legend: dark ink under the plot area (the
  // x axis's labels) and left of it (the y axis's), and each series' colour beside its legend text.
  for (const r::Picture& p : r::pictures()) {
    const r::Image* im = find(a, p.file);
    if (im == nullptr || p.kind != r::Kind::plot) continue;
    auto px = [&](int x, int y) { return &im->rgba[static_cast<std::size_t>((y * im->width + x) * 4)]; };
    auto dark = [&](int x, int y) { const std::uint8_t* q = px(x, y); return q[0] < 120 && q[1] < 120 && q[2] < 120; };
    int below = 0, left = 0;
    for (int y = im->height - 40; y < im->height; ++y)
      for (int x = 0; x < im->width; ++x) below += dark(x, y);
    for (int y = 0; y < im->height; ++y)
      for (int x = 0; x < 40; ++x) left += dark(x, y);
    if (below < 200 || left < 100) fail << p.file << ": no axis labels (" << below << " dark pixels below, " << left << " left)\n";
    for (const r::Series& s : p.plot.series) {
      bool seen = false;
      for (int y = 0; y < im->height && !seen; ++y)
        for (int x = im->width * 2 / 3; x < im->width && !seen; ++x) {
          const std::uint8_t* q = px(x, y);
          seen = std::abs(q[0] - std::lround(s.colour[0] * 255)) <= 1 && std::abs(q[1] - std::lround(s.colour[1] * 255)) <= 1 &&
                 std::abs(q[2] - std::lround(s.colour[2] * 255)) <= 1;
        }
      if (!seen) fail << p.file << ": no legend entry in the colour of '" << s.label << "'\n";
    }
    if (p.plot.x.label.empty() || p.plot.y.label.empty() || p.plot.x.ticks().size() < 3 || p.plot.y.ticks().size() < 3)
      fail << p.file << ": an axis without a label or ticks\n";
  }
  for (const r::Picture& p : r::pictures())
    if (p.alt.empty() || p.shows.empty()) fail << p.file << ": no alternative text or no function it shows\n";
  const std::string html = r::index_html(a, "", "No conformance matrix here.");
  for (const auto& im : a)
    if (html.find("src=\"" + im.file + "\"") == std::string::npos) fail << "index.html does not show " << im.file << "\n";
  if (html.find("No conformance matrix here.") == std::string::npos) fail << "index.html does not say the matrix is missing\n";
  if (r::index_html(a, "| f | x |", "").find("| f | x |") == std::string::npos) fail << "index.html drops the matrix\n";
  return fail.str();
}

TEST(Render, AxesTickAtTheStepsMultiples) {
  r::Axis x{"x", -0.05, 1.05, 0.2};
  const std::vector<double> t = x.ticks();
  ASSERT_EQ(t.size(), 6u);
  EXPECT_DOUBLE_EQ(t.front(), 0.0);
  EXPECT_NEAR(t.back(), 1.0, 1e-12);
  EXPECT_EQ(x.format(t[1]), "0.2");
  EXPECT_EQ(x.format(-1e-17), "0.0");  // never "-0.0"
  EXPECT_EQ((r::Axis{"d", 0, 90, 15}).format(45), "45");
  EXPECT_EQ((r::Axis{"d", 0, 1, 0.25}).format(0.5), "0.50");
}

TEST(Render, DeterministicAndRight) {
  auto res = h::testing::in_child("llvmpipe", [] { return check_pictures(); });
  ASSERT_TRUE(res.ok) << res.output;
  EXPECT_EQ(res.output, "");
}

// The README's own command on a fresh clone: `shadebook render -o out/` makes the folder and says so.
TEST(Render, TheReadmesCommandMakesItsOutputFolder) {
  char tmpl[4096];
  std::snprintf(tmpl, sizeof tmpl, "%s/shadebook-render-XXXXXX", std::getenv("TMPDIR") ? std::getenv("TMPDIR") : "/tmp");
  ASSERT_NE(::mkdtemp(tmpl), nullptr);
  const std::string dir = tmpl;
  const std::string cmd = "cd '" + dir + "' && '" SHADEBOOK_EXE "' render -o out/ >stdout.txt 2>stderr.txt";
  const int st = std::system(cmd.c_str());
  auto slurp = [&](const std::string& f) {
    std::ifstream in(dir + "/" + f, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  };
  EXPECT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << slurp("stderr.txt");
  EXPECT_NE(slurp("stderr.txt").find("shadebook render: created folder 'out/'"), std::string::npos) << slurp("stderr.txt");
  EXPECT_NE(slurp("out/index.html").find("<img"), std::string::npos);
  EXPECT_NE(slurp("out/lighting_spheres.png").rfind("\x89PNG", 0), std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
