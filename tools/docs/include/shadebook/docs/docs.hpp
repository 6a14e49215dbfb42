// shadebook/docs/docs.hpp: the reference site of `shadebook docs`: an index with a search box,
// a page per family file, the corrections to the notes, plots and pictures, all static files
// that work from file:// (no server, no network, no third-party script).
//
// The generator is a function of its inputs: the same library, glsl/README.md, notes, reports,
// rendered pictures and GPU samples give the same bytes.
#pragma once

#include <array>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "shadebook/docs/sources.hpp"
#include "shadebook/harness/backend.hpp"
#include "shadebook/harness/kernel.hpp"
#include "shadebook/harness/render.hpp"

namespace shadebook::docs {

// ---- plots of the functions of one scalar variable ---------------------------------------------

// One curve: a library overload with one input varied and the others fixed.
struct Curve {
  std::string key;                                      // "sb_smoothstep(float,float,float)"
  std::string label;                                    // the legend: "a = 0, b = 1"
  std::array<float, 3> colour{0, 0, 0};
  std::function<std::vector<float>(double x)> inputs;   // every input at x, flattened as the harness lays them out
};

struct FunctionPlot {
  std::string id;                  // plots/ID.svg
  std::string title;
  std::string alt;                 // what the plot shows, for a reader who cannot see it
  std::vector<std::string> shown_for;  // the public names whose sections show it
  harness::render::Axis x, y;
  std::vector<Curve> curves;
};

// Every function plot: smoothstep, smootherstep, lerp, cosine, Catmull-Rom and its tangent,
// attenuation and windowed falloff over distance, spot falloff and Lambert over angle, ...
const std::vector<FunctionPlot>& function_plots();

struct SampledCurve {
  std::vector<std::array<double, 2>> cpu;  // the reference in double, densely
  std::vector<std::array<double, 2>> gpu;  // the GPU's results at evenly spaced x
  double max_diff = 0;                     // the largest |GPU - reference| at the GPU's samples
};
struct SampledPlot {
  const FunctionPlot* plot = nullptr;
  std::vector<SampledCurve> curves;
};
struct GpuSamples {
  std::string renderer;        // "llvmpipe (LLVM 15.0.6, 256 bits)"
  std::string target = "gl330";
  std::string stage = "frag";
  int gpu_points = 0;
  std::vector<SampledPlot> plots;
};

// Runs every curve through the harness's Executor (the kernel `shadebook check` runs: GLSL 3.30,
// fragment stage) on `context`, and evaluates the CPU references. Throws on GL errors.
GpuSamples sample_plots(harness::Context& context, const harness::Library& lib, int gpu_points = 41,
                        int cpu_points = 401);

// The plot as a standalone SVG document: axes, ticks, labels, legend; GPU samples over the CPU
// reference.
std::string plot_svg(const SampledPlot& p, const GpuSamples& s);

// ---- the site --------------------------------------------------------------------------------

// The copy-ready text of one function (every overload of `name`) for one target: what `shadebook
// export` writes. Returns false with `error` set when it cannot.
using Exporter = std::function<bool(const std::string& name, pp::Target target, std::string& text, std::string& error)>;

struct SiteInputs {
  const harness::Library* library = nullptr;
  std::string glsl_root;       // the library's folder (its files' text is read from there)
  std::string project_root;    // where the headers' mirror: paths resolve
  LibraryReadme readme;
  std::optional<Notes> notes;
  std::vector<Report> reports;
  std::vector<harness::render::Image> images;  // the gallery, rendered (render::render_all)
  GpuSamples samples;
  Exporter exporter;           // empty: no copy-ready section
};

struct Site {
  std::map<std::string, std::string> files;  // path inside the site -> bytes
  std::vector<std::string> warnings;         // "file:line: warning: ..." (nothing is dropped silently)
};

Site build_site(const SiteInputs& in);

// Writes every file of the site under `dir` (created with the folders above it if missing), all or
// nothing (io::write_file_set: every path checked first, then a staging folder renamed into
// place); returns "" or why nothing was written.
std::string write_site(const std::string& dir, const Site& site);

}  // namespace shadebook::docs
