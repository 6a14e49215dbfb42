// A file's unit for one check: flattened by the preprocessor (a library file inside the
// generated wrapper that gives it #version, precision and an empty main), then compiled by
// shadebook::compile.
#include "internal.hpp"

namespace shadebook::validate {

void prepare_unit(pp::FileSystemHost& host, pp::Preprocessor& pre, const compile::Unit& in, Check& c,
                  std::vector<std::string>& deps, Prepared& out) {
  host.diagnostics.clear();
  pp::Result r;
  if (in.append_main) {
    // A library file: a generated translation unit includes it, so the preprocessor's --target
    // handling decides the #version and precision, as it does for users.
    std::size_t slash = in.path.find_last_of('/');
    std::string dir = slash == std::string::npos ? "." : in.path.substr(0, slash + 1);
    std::string base = slash == std::string::npos ? in.path : in.path.substr(slash + 1);
    r = pre.run_text("#include \"" + base + "\"\nvoid main() {}\n", std::string(compile::wrapper_name), dir);
  } else {
    r = pre.run(in.path);
  }
  for (auto& d : host.diagnostics) {
    compile::unwrap(d, in.path);
    c.diagnostics.push_back(std::move(d));
  }
  host.diagnostics.clear();
  for (std::size_t s = 1; s < r.map.sources.size(); ++s) deps.push_back(r.map.sources[s].canonical);
  out.ok = r.ok;
  out.text = std::move(r.text);
  out.map = std::move(r.map);
}

Check check_text(const std::string& text, pp::Target target, const std::string& name) {
  compile::initialize();
  pp::MemoryHost host;  // the text includes nothing
  pp::Options po;
  po.target = target;
  po.lines = pp::LineMode::none;
  pp::Preprocessor pre(host, po);
  Check c;
  c.target = std::string(pp::target_name(target));
  const pp::Result r = pre.run_text(text + "\nvoid main() {}\n", name, "/");
  for (const auto& d : host.diagnostics) c.diagnostics.push_back(d);
  if (!r.ok) return c;
  compile::Unit in;
  in.path = name;
  in.stage = Stage::lib;
  in.vulkan = target == pp::Target::vk450;
  compile::SourceCache sources;
  c.compiled = compile::compile_text(r.text, r.map, sources, in, c.diagnostics);
  c.passed = c.compiled;
  for (const auto& d : c.diagnostics)
    if (d.severity == pp::Severity::error) c.passed = false;
  return c;
}

}  // namespace shadebook::validate
