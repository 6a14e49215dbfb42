// tools/docs/src/plots.cpp: the functions of one scalar variable, run through the harness on the
// GPU at docs time and drawn as SVG over their CPU references.
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "shadebook/docs/docs.hpp"
#include "shadebook/harness/executor.hpp"
#include "shadebook/harness/generator.hpp"
#include "shadebook/harness/registry.hpp"
#include "shadebook/io/text.hpp"

namespace shadebook::docs {
namespace {

using Rgb = std::array<float, 3>;
constexpr Rgb kRed{0.85f, 0.1f, 0.1f}, kBlue{0.2f, 0.35f, 0.9f}, kGreen{0.1f, 0.65f, 0.25f};
constexpr Rgb kOrange{0.95f, 0.55f, 0.1f}, kPurple{0.55f, 0.05f, 0.3f}, kGrey{0.45f, 0.45f, 0.45f};

float f(double v) { return static_cast<float>(v); }
double rad(double degrees) { return degrees * M_PI / 180.0; }

std::vector<FunctionPlot> make_plots() {
  using A = harness::render::Axis;
  std::vector<FunctionPlot> v;
  auto unit_y = A{"value", -0.05, 1.05, 0.2};
  v.push_back({"smoothstep", "sb_smoothstep over x",
               "sb_smoothstep over x from -0.5 to 1.5: with a = 0, b = 1 an S-shaped cubic from 0 at x = 0 to 1 at x = 1; "
               "with reversed edges a = 0.6, b = 0.2 a step from 0 to 1 at x = 0.6",
               {"sb_smoothstep"}, A{"x", -0.5, 1.5, 0.25}, unit_y,
               {{"sb_smoothstep(float,float,float)", "a = 0, b = 1", kRed, [](double x) { return std::vector<float>{0, 1, f(x)}; }},
                {"sb_smoothstep(float,float,float)", "a = 0.6, b = 0.2: a > b, a step at a", kBlue,
                 [](double x) { return std::vector<float>{0.6f, 0.2f, f(x)}; }}}});
  v.push_back({"smootherstep", "sb_smootherstep over x",
               "sb_smootherstep over x from -0.5 to 1.5: with a = 0, b = 1 a flatter S-curve than smoothstep's from 0 to 1; "
               "with reversed edges a step at x = 0.6",
               {"sb_smootherstep"}, A{"x", -0.5, 1.5, 0.25}, unit_y,
               {{"sb_smootherstep(float,float,float)", "a = 0, b = 1", kOrange, [](double x) { return std::vector<float>{0, 1, f(x)}; }},
                {"sb_smoothstep(float,float,float)", "sb_smoothstep, a = 0, b = 1, to compare", kGrey,
                 [](double x) { return std::vector<float>{0, 1, f(x)}; }},
                {"sb_smootherstep(float,float,float)", "a = 0.6, b = 0.2: a > b, a step at a", kBlue,
                 [](double x) { return std::vector<float>{0.6f, 0.2f, f(x)}; }}}});
  v.push_back({"lerp", "sb_lerp over t",
               "sb_lerp from a = 0.2 to b = 0.8 over t from -0.25 to 1.25: a straight line through 0.2 at t = 0 and 0.8 at t = 1, "
               "extrapolated beyond",
               {"sb_lerp"}, A{"t", -0.25, 1.25, 0.25}, A{"value", 0, 1, 0.2},
               {{"sb_lerp(float,float,float)", "a = 0.2, b = 0.8", kRed, [](double t) { return std::vector<float>{0.2f, 0.8f, f(t)}; }}}});
  v.push_back({"cosine", "sb_cosineInterp over t",
               "sb_cosineInterp from 0.2 to 0.8 over t from 0 to 1, flat at both ends, beside the straight sb_lerp",
               {"sb_cosineInterp"}, A{"t", 0, 1, 0.1}, A{"value", 0, 1, 0.2},
               {{"sb_cosineInterp(float,float,float)", "a = 0.2, b = 0.8", kBlue, [](double t) { return std::vector<float>{0.2f, 0.8f, f(t)}; }},
                {"sb_lerp(float,float,float)", "sb_lerp, to compare", kGrey, [](double t) { return std::vector<float>{0.2f, 0.8f, f(t)}; }}}});
  v.push_back({"catmull_rom", "sb_catmullRom over t",
               "sb_catmullRom through p0 = 0.2, p1 = 0.8, p2 = 0.35, p3 = 0.9 over t from 0 to 1: from 0.8 at t = 0 down to 0.35 at t = 1",
               {"sb_catmullRom"}, A{"t", 0, 1, 0.1}, A{"value", 0, 1, 0.2},
               {{"sb_catmullRom(float,float,float,float,float)", "p0..p3 = 0.2, 0.8, 0.35, 0.9", kRed,
                 [](double t) { return std::vector<float>{0.2f, 0.8f, 0.35f, 0.9f, f(t)}; }}}});
  v.push_back({"catmull_rom_tangent", "sb_catmullRomTangent over t",
               "sb_catmullRomTangent of the same segment over t from 0 to 1: slightly positive at both ends, about -0.7 in the middle",
               {"sb_catmullRomTangent"}, A{"t", 0, 1, 0.1}, A{"dp/dt", -0.8, 0.2, 0.2},
               {{"sb_catmullRomTangent(float,float,float,float,float)", "p0..p3 = 0.2, 0.8, 0.35, 0.9", kRed,
                 [](double t) { return std::vector<float>{0.2f, 0.8f, 0.35f, 0.9f, f(t)}; }}}});
  v.push_back({"attenuation", "sb_attenuation over distance",
               "sb_attenuation over distance 0 to 10 for three sets of coefficients: all start at 1, the strongest quadratic term "
               "falls fastest, constant attenuation alone stays at 1",
               {"sb_attenuation"}, A{"distance d (scene units)", 0, 10, 1}, A{"attenuation", 0, 1.05, 0.2},
               {{"sb_attenuation(float,float,float,float)", "kc = 1, kl = 0.22, kq = 0.2", kRed,
                 [](double d) { return std::vector<float>{f(d), 1, 0.22f, 0.2f}; }},
                {"sb_attenuation(float,float,float,float)", "kc = 1, kl = 0.045, kq = 0.0075", kPurple,
                 [](double d) { return std::vector<float>{f(d), 1, 0.045f, 0.0075f}; }},
                {"sb_attenuation(float,float,float,float)", "kc = 1, kl = 0, kq = 0", kBlue,
                 [](double d) { return std::vector<float>{f(d), 1, 0, 0}; }}}});
  v.push_back({"windowed_falloff", "sb_windowedFalloff over distance",
               "sb_windowedFalloff over distance 0 to 10 for radius 8 and radius 4: falling from 1 and reaching exactly 0 at the radius",
               {"sb_windowedFalloff"}, A{"distance d (scene units)", 0, 10, 1}, A{"falloff", 0, 1.05, 0.2},
               {{"sb_windowedFalloff(float,float)", "radius 8", kOrange, [](double d) { return std::vector<float>{f(d), 8}; }},
                {"sb_windowedFalloff(float,float)", "radius 4", kRed, [](double d) { return std::vector<float>{f(d), 4}; }}}});
  // L at `degrees` from the spot's axis (the spot points down -z; L from the surface to the light).
  auto spot = [](double degrees, std::vector<float> tail) {
    std::vector<float> in{f(-std::sin(rad(degrees))), 0, f(std::cos(rad(degrees))), 0, 0, -1};
    in.insert(in.end(), tail.begin(), tail.end());
    return in;
  };
  v.push_back({"spot_factor", "sb_spotFactor over the angle from the spot's axis",
               "sb_spotFactor over the angle from the spot's axis, 0 to 90 degrees: exponents 2 and 10 fall smoothly from 1; "
               "with a 40 degree cutoff the factor drops to 0 at 40 degrees",
               {"sb_spotFactor"}, A{"angle between \u2212L and the spot direction R (degrees)", 0, 90, 15}, A{"spot factor", 0, 1.05, 0.2},
               {{"sb_spotFactor(vec3,vec3,float,float)", "exponent 10, cutoff 40\u00b0", kBlue,
                 [spot](double a) { return spot(a, {10, f(std::cos(rad(40)))}); }},
                {"sb_spotFactor(vec3,vec3,float)", "exponent 10", kRed, [spot](double a) { return spot(a, {10}); }},
                {"sb_spotFactor(vec3,vec3,float)", "exponent 2", kGreen, [spot](double a) { return spot(a, {2}); }}}});
  v.push_back({"lambert", "sb_lambert over the angle between N and L",
               "sb_lambert over the angle between the normal and the light, 0 to 180 degrees: the cosine from 1 to 0 at 90 degrees, "
               "then 0 behind the surface",
               {"sb_lambert"}, A{"angle between N and L (degrees)", 0, 180, 30}, A{"diffuse factor", 0, 1.05, 0.2},
               {{"sb_lambert(vec3,vec3)", "N = (0, 0, 1)", kRed, [](double a) {
                  return std::vector<float>{0, 0, 1, f(std::sin(rad(a))), 0, f(std::cos(rad(a)))};
                }}}});
  v.push_back({"blinn_phong_normalization", "sb_blinnPhongNormalization over the shininess",
               "sb_blinnPhongNormalization over shininess 0 to 128: about 0.32 (1/pi) at 0, rising almost linearly to about 5.3",
               {"sb_blinnPhongNormalization"}, A{"shininess s", 0, 128, 16}, A{"normalisation factor", 0, 6, 1},
               {{"sb_blinnPhongNormalization(float)", "(s + 2)(s + 4) / (8\u03c0 (2^(\u2212s/2) + s))", kRed,
                 [](double s) { return std::vector<float>{f(s)}; }}}});
  v.push_back({"ff_spot_cos_cutoff", "sb_ffSpotCosCutoff over the cutoff angle",
               "sb_ffSpotCosCutoff over the cutoff from 0 to 90 degrees: the cosine, from 1 down to 0",
               {"sb_ffSpotCosCutoff"}, A{"spot cutoff (degrees)", 0, 90, 15}, A{"cos(cutoff)", 0, 1.05, 0.2},
               {{"sb_ffSpotCosCutoff(float)", "cos(cutoff)", kRed, [](double a) { return std::vector<float>{f(a)}; }}}});
  return v;
}

const harness::Function* find_key(const harness::Library& lib, const std::string& key) {
  for (const harness::Function* fn : lib.functions())
    if (fn->sig.key() == key) return fn;
  return nullptr;
}

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", v);
  std::string s = b;
  return s == "-0.00" ? "0.00" : s;
}

std::string colour(const Rgb& c) {
  char b[16];
  std::snprintf(b, sizeof b, "#%02x%02x%02x", static_cast<int>(std::lround(c[0] * 255)), static_cast<int>(std::lround(c[1] * 255)),
                static_cast<int>(std::lround(c[2] * 255)));
  return b;
}

}  // namespace

const std::vector<FunctionPlot>& function_plots() {
  static const std::vector<FunctionPlot> table = make_plots();
  return table;
}

GpuSamples sample_plots(harness::Context& context, const harness::Library& lib, int gpu_points, int cpu_points) {
  GpuSamples out;
  out.renderer = context.info().renderer;
  out.gpu_points = gpu_points;
  harness::Executor ex(context, lib.root);
  const harness::Registry& reg = harness::Registry::library();
  for (const FunctionPlot& p : function_plots()) {
    SampledPlot sp;
    sp.plot = &p;
    for (const Curve& c : p.curves) {
      const harness::Function* fn = find_key(lib, c.key);
      if (fn == nullptr) throw std::runtime_error("docs: the plot '" + p.id + "' draws " + c.key + ", which the library does not have");
      const harness::Registry::Entry* e = reg.find(c.key);
      if (e == nullptr) throw std::runtime_error("docs: " + c.key + " has no CPU reference");
      const harness::Layout l = harness::layout_of(fn->sig, lib.structs);
      const harness::Reference ref = e->make(fn->sig);
      auto inputs_at = [&](double x) {
        std::vector<float> in = c.inputs(x);
        if (static_cast<int>(in.size()) != l.in_floats)
          throw std::runtime_error("docs: the plot '" + p.id + "' gives " + std::to_string(in.size()) + " inputs to " + c.key +
                                   ", which takes " + std::to_string(l.in_floats));
        return in;
      };
      auto reference = [&](const std::vector<float>& in) {
        std::vector<double> din(in.begin(), in.end()), dout(static_cast<std::size_t>(l.out_floats));
        ref(din.data(), dout.data());
        return dout[0];
      };
      SampledCurve sc;
      auto x_at = [&](int k, int n) { return p.x.lo + (p.x.hi - p.x.lo) * k / (n - 1); };
      for (int k = 0; k < cpu_points; ++k) sc.cpu.push_back({x_at(k, cpu_points), reference(inputs_at(x_at(k, cpu_points)))});
      std::vector<float> flat;
      for (int k = 0; k < gpu_points; ++k) {
        std::vector<float> in = inputs_at(x_at(k, gpu_points));
        flat.insert(flat.end(), in.begin(), in.end());
      }
      const std::vector<float> gpu = ex.run(*fn, lib.structs, pp::Target::gl330, harness::Stage::frag, flat,
                                            static_cast<std::size_t>(gpu_points));
      for (int k = 0; k < gpu_points; ++k) {
        const double g = gpu[static_cast<std::size_t>(k * l.out_floats)];
        const std::vector<float> in(flat.begin() + k * l.in_floats, flat.begin() + (k + 1) * l.in_floats);
        sc.gpu.push_back({x_at(k, gpu_points), g});
        sc.max_diff = std::max(sc.max_diff, std::abs(g - reference(in)));
      }
      sp.curves.push_back(std::move(sc));
    }
    out.plots.push_back(std::move(sp));
  }
  return out;
}

std::string plot_svg(const SampledPlot& sp, const GpuSamples& s) {
  const FunctionPlot& p = *sp.plot;
  const double W = 760, H = 320, left = 64, bottom = 52, top = 14, right = 300;
  const double x0 = left, x1 = W - right, y0 = H - bottom, y1 = top;
  auto X = [&](double v) { return x0 + (v - p.x.lo) / (p.x.hi - p.x.lo) * (x1 - x0); };
  auto Y = [&](double v) { return y0 - (v - p.y.lo) / (p.y.hi - p.y.lo) * (y0 - y1); };
  auto esc = [](const std::string& t) { return io::markup_escape(t); };
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H << "\" viewBox=\"0 0 " << W << " " << H
    << "\" role=\"img\" aria-labelledby=\"title desc\" font-family=\"DejaVu Sans, Verdana, sans-serif\">\n"
    << "<title id=\"title\">" << esc(p.title) << "</title>\n<desc id=\"desc\">" << esc(p.alt) << "</desc>\n"
    << "<rect width=\"" << W << "\" height=\"" << H << "\" fill=\"#ffffff\"/>\n"
    << "<defs><clipPath id=\"area\"><rect x=\"" << num(x0) << "\" y=\"" << num(y1) << "\" width=\"" << num(x1 - x0) << "\" height=\""
    << num(y0 - y1) << "\"/></clipPath></defs>\n";
  // Grid and ticks.
  o << "<g stroke=\"#e4e4e4\" stroke-width=\"1\">\n";
  for (double v : p.x.ticks()) o << "<line x1=\"" << num(X(v)) << "\" y1=\"" << num(y0) << "\" x2=\"" << num(X(v)) << "\" y2=\"" << num(y1) << "\"/>\n";
  for (double v : p.y.ticks()) o << "<line x1=\"" << num(x0) << "\" y1=\"" << num(Y(v)) << "\" x2=\"" << num(x1) << "\" y2=\"" << num(Y(v)) << "\"/>\n";
  o << "</g>\n<g stroke=\"#333333\" stroke-width=\"1\">\n"
    << "<line x1=\"" << num(x0) << "\" y1=\"" << num(y0) << "\" x2=\"" << num(x1) << "\" y2=\"" << num(y0) << "\"/>\n"
    << "<line x1=\"" << num(x0) << "\" y1=\"" << num(y0) << "\" x2=\"" << num(x0) << "\" y2=\"" << num(y1) << "\"/>\n";
  for (double v : p.x.ticks()) o << "<line x1=\"" << num(X(v)) << "\" y1=\"" << num(y0) << "\" x2=\"" << num(X(v)) << "\" y2=\"" << num(y0 + 5) << "\"/>\n";
  for (double v : p.y.ticks()) o << "<line x1=\"" << num(x0 - 5) << "\" y1=\"" << num(Y(v)) << "\" x2=\"" << num(x0) << "\" y2=\"" << num(Y(v)) << "\"/>\n";
  o << "</g>\n<g font-size=\"11\" fill=\"#333333\">\n";
  for (double v : p.x.ticks())
    o << "<text x=\"" << num(X(v)) << "\" y=\"" << num(y0 + 18) << "\" text-anchor=\"middle\">" << esc(p.x.format(v)) << "</text>\n";
  for (double v : p.y.ticks())
    o << "<text x=\"" << num(x0 - 8) << "\" y=\"" << num(Y(v) + 4) << "\" text-anchor=\"end\">" << esc(p.y.format(v)) << "</text>\n";
  o << "</g>\n<g font-size=\"12\" fill=\"#333333\">\n"
    << "<text x=\"" << num((x0 + x1) / 2) << "\" y=\"" << num(H - 12) << "\" text-anchor=\"middle\">" << esc(p.x.label) << "</text>\n"
    << "<text transform=\"translate(18 " << num((y0 + y1) / 2) << ") rotate(-90)\" text-anchor=\"middle\">" << esc(p.y.label) << "</text>\n"
    << "</g>\n";
  // The curves: the reference as a line, the GPU's samples as rings on it.
  o << "<g clip-path=\"url(#area)\" fill=\"none\" stroke-width=\"1.6\">\n";
  for (std::size_t i = 0; i < sp.curves.size(); ++i) {
    o << "<polyline stroke=\"" << colour(p.curves[i].colour) << "\" points=\"";
    for (std::size_t k = 0; k < sp.curves[i].cpu.size(); ++k)
      o << (k ? " " : "") << num(X(sp.curves[i].cpu[k][0])) << "," << num(Y(sp.curves[i].cpu[k][1]));
    o << "\"/>\n";
  }
  for (std::size_t i = 0; i < sp.curves.size(); ++i) {
    o << "<g stroke=\"" << colour(p.curves[i].colour) << "\" stroke-width=\"1.2\">";
    for (const auto& g : sp.curves[i].gpu) o << "<circle cx=\"" << num(X(g[0])) << "\" cy=\"" << num(Y(g[1])) << "\" r=\"3\"/>";
    o << "</g>\n";
  }
  o << "</g>\n";
  // The legend.
  o << "<g font-size=\"12\" fill=\"#333333\">\n";
  double ly = y1 + 10;
  const double lx = x1 + 18;
  for (std::size_t i = 0; i < p.curves.size(); ++i) {
    const std::string c = colour(p.curves[i].colour);
    o << "<line x1=\"" << num(lx) << "\" y1=\"" << num(ly) << "\" x2=\"" << num(lx + 26) << "\" y2=\"" << num(ly) << "\" stroke=\"" << c
      << "\" stroke-width=\"1.6\"/><circle cx=\"" << num(lx + 13) << "\" cy=\"" << num(ly) << "\" r=\"3\" fill=\"none\" stroke=\"" << c
      << "\"/><text x=\"" << num(lx + 34) << "\" y=\"" << num(ly + 4) << "\">" << esc(p.curves[i].label) << "</text>\n";
    ly += 20;
  }
  ly += 6;
  o << "<line x1=\"" << num(lx) << "\" y1=\"" << num(ly) << "\" x2=\"" << num(lx + 26) << "\" y2=\"" << num(ly)
    << "\" stroke=\"#333333\" stroke-width=\"1.6\"/><text x=\"" << num(lx + 34) << "\" y=\"" << num(ly + 4)
    << "\">CPU reference (double)</text>\n";
  ly += 20;
  o << "<circle cx=\"" << num(lx + 13) << "\" cy=\"" << num(ly) << "\" r=\"3\" fill=\"none\" stroke=\"#333333\"/><text x=\""
    << num(lx + 34) << "\" y=\"" << num(ly + 4) << "\">GPU (" << esc(s.target) << ", " << esc(s.stage) << " stage)</text>\n";
  o << "</g>\n</svg>\n";
  return o.str();
}

}  // namespace shadebook::docs
