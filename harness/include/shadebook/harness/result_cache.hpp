// shadebook/harness/result_cache.hpp: what check's results cache keys a function's cells in one
// configuration with (docs/cache.md), and how those cells are stored.
//
// A function's cells in a configuration (every target and stage it runs there, in every language)
// are one entry: they are made by one worker from one set of inputs, and a change to any input of
// one of them is a change to the function's kernels. The key covers:
//   program   the running shadebook program's own bytes: the kernel generator, the budget model
//             and comparison, the CPU references compiled in, shadebook's version;
//   engine    the configuration, the environment its drivers read (GALLIUM_*, LP_*, MESA_*,
//             VK_*, ..., LD_LIBRARY_PATH) and the identity (path, size, modification time) of
//             every file of its drivers (Mesa's libraries and DRI driver, LLVM, the Vulkan loader
//             and ICDs, the browser and its SwiftShader);
//   function  its signature and contract as the harness read them, the structs it uses;
//   kernels   per target it runs: the library file as the preprocessor flattens it for that
//             target (every file it includes: what its HLSL export is made from too), or its
//             export text (check --export), and the generator's wrapper for each stage;
//   file      the bytes of the function's file: its header contract (domains, edges, ops: the
//             inputs made and the budgets);
//   options   seed, samples, targets, stages, languages, shader models, the grid;
//   references  the CPU references' identity: the program's (they are compiled in), or the one a
//             run with references of its own names (RunOptions::reference_identity).
// The inputs and references are not made to make the key (they cost more than the run they would
// save): they are a function of the program, the contract, the seed and the sample count.
// Cells with an error (a worker that crashed, a timeout, a browser that went away) are never
// stored: they are not a function of the inputs alone.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "shadebook/cache/cache.hpp"
#include "shadebook/harness/runner.hpp"

namespace shadebook::harness {

// The text a configuration's engine identity is made of ("config egl/llvmpipe\nenv
// GALLIUM_DRIVER=...\nfile /usr/lib/.../swrast_dri.so 12345 1700000000.123\n..."), sorted.
std::string engine_identity(const Config& c);

// Makes the keys of a run's functions: flattens each library file once per target.
class CellKeys {
 public:
  CellKeys(const Library& lib, const RunOptions& o);
  ~CellKeys();
  CellKeys(const CellKeys&) = delete;
  CellKeys& operator=(const CellKeys&) = delete;
  // The key of `fn`'s cells in configuration `c`, whose engine identity digest is `engine`.
  cache::Key key(const std::string& engine, const Config& c, const Function& fn);

 private:
  struct Impl;
  Impl* impl_;
};

// A function's cells as an entry's payload, and back (nullopt when the payload is not one).
std::string cells_payload(const std::vector<Result>& cells);
std::optional<std::vector<Result>> cells_from_payload(std::string_view payload);

// The order run_config makes a configuration's cells in: GLSL by target, stage, function; then
// each other language by stage, target (the shader model), function. Functions in library order
// (`order`: file|key -> its index).
bool cell_before(const Result& a, const Result& b, const std::map<std::string, std::size_t>& order,
                 const std::vector<Stage>& stages);

}  // namespace shadebook::harness
