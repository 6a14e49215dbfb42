// shadebook/export/engine.hpp: engines that compile an export themselves (three.js), and what
// `shadebook export --engine` needs to know of them.
//
// An engine writes its own text before the user's (three.js: `#version 300 es`, `#define`s,
// precision, uniforms, helper functions), defines names of its own (its prefix and its
// ShaderChunk's functions and macros), and resolves `#include <chunk>` itself. An export for it
// therefore has no #version or precision of its own (or exactly what the material needs), must
// not define a name the engine defines, and a `--from` shader is read as the engine will compile
// it: the engine's prefix before it and its chunks in place of its `#include <...>` lines.
//
// What each engine writes is data shipped with shadebook (tools/export/engines/NAME/, installed
// as share/shadebook/engines/NAME/), captured from the real engine and checked against it by the
// tests (tests/docs/threejs_test.cpp runs the pinned three.js in headless Chromium and compares);
// the chunks come from the engine's own package (`--three PATH`, or the `node_modules/three` found
// above the `--from` shader).
//
//   std::string err;
//   auto e = shadebook::exporter::open_engine({"three", "ShaderMaterial", "", data_dir}, &err);
//   e->target();                 // es300
//   e->names().count("PI");      // true: ShaderChunk common defines it
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "shadebook/preprocess/preprocess.hpp"

namespace shadebook::exporter {

class Engine {
 public:
  virtual ~Engine() = default;
  virtual std::string_view name() const = 0;  // "three"
  virtual std::string label() const = 0;      // "three.js": how messages name it
  // "three.js r187 ShaderMaterial (GLSL ES 3.00; three.js writes #version, precision and its prefix)"
  virtual std::string description() const = 0;
  virtual std::string material() const = 0;   // "ShaderMaterial"
  virtual pp::Target target() const = 0;      // the GLSL the engine compiles the material as
  // What an export for this material starts with: "" where the engine writes the precision, the
  // precision statements where the user's text must (RawShaderMaterial).
  virtual std::string block_start() const = 0;
  // What the engine writes before the user's text of `stage` ("vert" or "frag"), exactly.
  virtual const std::string& prefix(std::string_view stage) const = 0;
  virtual std::string prefix_name(std::string_view stage) const = 0;  // how diagnostics name it
  // Every name the engine defines itself (its prefixes and its chunks): name -> where.
  virtual const std::map<std::string, std::string>& names() const = 0;
  // `#include <NAME>` as the engine resolves it: the chunk's GLSL (nullopt: no such chunk, or no
  // package to read chunks from; chunk_error() says which).
  virtual std::optional<std::string> chunk(std::string_view name) const = 0;
  virtual std::string chunk_error(std::string_view name) const = 0;
  virtual std::string chunk_display(std::string_view name) const = 0;  // "node_modules/three/.../common.glsl.js"
  virtual std::string package() const = 0;  // the package folder chunks come from, "" when none
};

struct EngineOptions {
  std::string name;      // "three"
  std::string material;  // three: ShaderMaterial (default), ShaderMaterial.GLSL3, RawShaderMaterial, RawShaderMaterial.GLSL3
  std::string package;   // three: the three.js package folder (node_modules/three); "" none
  std::string data_dir;  // the shipped data (engine_data_dir)
};

// The engine, or nullptr with the reason in `error` (an unknown engine or material lists the known
// ones; a package that is not the engine's says what was expected).
std::unique_ptr<Engine> open_engine(const EngineOptions& o, std::string* error);
std::vector<std::string> engines();                          // {"three"}
std::vector<std::string> engine_materials(std::string_view engine);  // three's four
// <glsl>/../tools/export/engines (source tree) or <glsl>/../engines (installed); "" when none.
std::string engine_data_dir(const std::string& glsl_root);
// The three.js package above `start` (a file or folder): the first node_modules/three/package.json
// found walking up, as Node.js resolves `three`; "" when none.
std::string find_three_package(const std::string& start);

namespace three {
// The GLSL of a ShaderChunk module (`export default /* glsl */`...`;`), or nullopt.
std::optional<std::string> chunk_from_module(std::string_view js);
// The names a three.js package's ShaderChunk defines (macros, functions, structs, globals), each
// with the chunk that defines it ("ShaderChunk common"), and those of the shipped prefixes.
// What tools/export/engines/three/names.txt holds for the pinned release.
std::map<std::string, std::string> names_of(const std::string& package, const std::string& data_dir, std::string* error);
std::string names_file_text(const std::map<std::string, std::string>& names);
}  // namespace three

}  // namespace shadebook::exporter
