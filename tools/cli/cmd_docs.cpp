// shadebook docs: the reference site a person browses before copying (tools/docs): an index with
// a search box, a page per family file, the corrections to the notes, plots of the functions of
// one variable (their GPU results over their CPU references) and the gallery, the measured
// precision of the check reports given. Static files that work from file://.
#include <cstdio>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "shadebook/docs/docs.hpp"
#include "shadebook/export/export.hpp"
#include "shadebook/harness/backend.hpp"
#include "shadebook/harness/render.hpp"
#include "shadebook/io/atomic_file.hpp"
#include "shadebook/preprocess/preprocess.hpp"

namespace shadebook::cli {
namespace {

constexpr const char* kAbout = R"(Writes the reference site of the library into DIR: index.html (every area, family and public
function with its summary, and a search box that works offline), a page per family file
(signatures, contract, the notes' formula and section, the corrections to the notes that concern
it, its GLSL source and its CPU mirror, plots and pictures, the measured precision of the given
check reports), corrections.html, the pictures of 'shadebook render' and SVG plots of the
functions of one variable: their results on the GPU, run through the harness on Mesa llvmpipe
(EGL, else OSMesa) now, over their CPU references. Every file is written atomically, DIR and the
folders above it are created if missing, and the same inputs give the same bytes.)";

constexpr const char* kFooter = R"(Open DIR/index.html in a browser; nothing is fetched from a network.
exit status: 0 written, 1 an input that cannot be read, a GL or file error, 2 usage errors)";

std::string slurp(const std::string& path, std::string& error) {
  std::string text;
  if (std::string why = io::read_file(path, text, io::limits::text); !why.empty())
    error = path + ": error: cannot read it: " + (why == std::strerror(EISDIR) ? std::string("it is a folder") : why);
  return text;
}

struct Options {
  std::string out, notes_path, glsl;
  std::vector<std::string> results;
};

int run(const Options& opts) {
  const std::string& out = opts.out;
  const std::string& notes_path = opts.notes_path;
  const std::vector<std::string>& results = opts.results;
  std::string glsl = opts.glsl;
  if (glsl.empty()) glsl = pp::library_glsl_dir();
  if (glsl.empty()) {
    std::fprintf(stderr, "shadebook docs: error: cannot find the library's glsl/ folder: pass --glsl DIR\n");
    return 1;
  }
  std::error_code ec;
  if (std::filesystem::exists(out, ec) && !std::filesystem::is_directory(out, ec)) {
    std::fprintf(stderr, "shadebook docs: error: cannot write the site into '%s': it is a file, not a folder\n", out.c_str());
    return 1;
  }

  // Every input first: a bad one is an error before any GPU work, and nothing is written.
  int status = 0;
  docs::SiteInputs in;
  harness::Library lib = harness::scan_library(glsl);
  for (const auto& e : lib.errors()) std::fprintf(stderr, "%s\n", e.c_str()), status = 1;
  if (lib.files.empty()) std::fprintf(stderr, "shadebook docs: error: no .glsl files under '%s'\n", glsl.c_str()), status = 1;
  in.library = &lib;
  in.glsl_root = glsl;
  in.project_root = std::filesystem::path(glsl).parent_path().string();
  if (in.project_root.empty()) in.project_root = ".";
  std::string err;
  const std::string readme_path = glsl + "/README.md";
  const std::string readme = slurp(readme_path, err);
  if (!err.empty()) {
    std::fprintf(stderr, "%s (the corrections to the notes are read from it)\n", err.c_str());
    status = 1;
  } else {
    std::vector<std::string> errors;
    in.readme = docs::parse_library_readme(readme, "glsl/README.md", errors);
    for (const auto& e : errors) std::fprintf(stderr, "%s\n", e.c_str()), status = 1;
  }
  if (!notes_path.empty()) {
    err.clear();
    const std::string text = slurp(notes_path, err);
    if (!err.empty()) {
      std::fprintf(stderr, "%s\n", err.c_str());
      status = 1;
    } else {
      in.notes = docs::parse_notes(text, notes_path);
      if (in.notes->equations.empty()) {
        std::fprintf(stderr, "%s: error: no numbered equations ($$ ... \\quad (N.N.N) $$): not the notes\n", notes_path.c_str());
        status = 1;
      }
    }
  }
  for (const auto& path : results) {
    docs::Report r;
    std::string e;
    if (!docs::read_report(path, r, e)) {
      std::fprintf(stderr, "%s\n", e.c_str());
      status = 1;
      continue;
    }
    in.reports.push_back(std::move(r));
  }
  // The copy-ready blocks: each function's `shadebook export --target T NAME`, byte for byte what
  // that command prints (the same library, the same banner, the proof record shipped beside it).
  std::unique_ptr<exporter::Library> xlib = exporter::Library::open(glsl, &err);
  if (!xlib) std::fprintf(stderr, "shadebook docs: error: %s\n", err.c_str()), status = 1;
  if (status != 0) {
    std::fprintf(stderr, "shadebook docs: error: nothing written\n");
    return status;
  }
  in.exporter = [&xlib](const std::string& name, pp::Target t, std::string& text, std::string& error) {
    exporter::Options o;
    o.roots = {name};
    o.target = t;
    o.command = "shadebook export --target " + std::string(pp::target_name(t)) + " " + name;
    const exporter::Export e = exporter::run(*xlib, o);
    if (!e.ok) {
      for (const auto& d : e.diagnostics) error += (error.empty() ? "" : "; ") + d.message;
      return false;
    }
    text = e.text;
    return true;
  };

  // The GPU's part: the gallery, and the plotted functions through the harness, on llvmpipe.
  ::setenv("GALLIUM_DRIVER", "llvmpipe", 1);  // read when Mesa makes its first screen
  try {
    harness::Opened o = harness::open_first({"egl", "osmesa"}, "llvmpipe", {harness::Api::gl_compat, 3, 3});
    in.images = harness::render::render_all(*o.context);
    in.samples = docs::sample_plots(*o.context, lib);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "shadebook docs: error: %s\nshadebook docs: error: nothing written\n", e.what());
    return 1;
  }
  const docs::Site site = docs::build_site(in);
  for (const auto& w : site.warnings) std::fprintf(stderr, "%s\n", w.c_str());
  if (std::string e = docs::write_site(out, site); !e.empty()) {
    std::fprintf(stderr, "shadebook docs: error: %s; nothing written\n", e.c_str());
    return 1;
  }
  std::size_t pages = 0;
  for (const auto& [path, bytes] : site.files) pages += path.size() > 5 && path.compare(path.size() - 5, 5, ".html") == 0;
  std::printf("%s/index.html: %zu pages, %zu functions, %zu plots, %zu pictures, %zu check reports (GPU: %s)\n", out.c_str(), pages,
              lib.functions().size(), in.samples.plots.size(), in.images.size(), in.reports.size(), in.samples.renderer.c_str());
  return 0;
}

Runner define(Definition& d) {
  auto o = std::make_shared<Options>();
  d.usage("shadebook docs -o DIR [--results check.json ...] [--notes FILE] [--glsl DIR]");
  d.description(kAbout);
  d.output(o->out, "the folder to write the site into (created, with the folders above it, if missing)", "-o,--output", "DIR")
      ->required();
  d.texts("--results", o->results, "FILE",
          "a 'shadebook check --format json' report whose precision the pages show (repeatable)", Complete::file);
  d.text("--notes", o->notes_path, "FILE",
         "the notes' text: their TeX equations are typeset on the pages\n(without it the pages cite them by number)",
         Complete::file);
  d.text("--glsl", o->glsl, "DIR", "the library (default: the installed or source tree's glsl/)", Complete::dir);
  d.footer(kFooter);
  return [o] { return run(*o); };
}

Registration reg{"docs", "the reference site: every function's page, plots, search, measured precision", define};

}  // namespace
}  // namespace shadebook::cli
