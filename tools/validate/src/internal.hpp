// Pieces of the validator shared between its source files (not installed).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "shadebook/preprocess/preprocess.hpp"
#include "shadebook/validate/validate.hpp"

namespace shadebook::validate {

// The lines of the user's files, read on demand, to find a column for a compiler message.
class SourceCache {
 public:
  const std::string* line(const std::string& file, int line);

 private:
  std::map<std::string, std::vector<std::string>> files_;
};

struct UnitInput {
  std::string path;
  Stage stage = Stage::frag;
  bool vulkan = false;
  bool append_main = false;  // a library file: the generated translation unit gets an empty main
  bool spirv_all_functions = false;
};

// Preprocess `in.path` with `pre` (whose host is `host`), compile it with glslang, and for
// Vulkan generate SPIR-V and validate it. Fills c.compiled and c.diagnostics; `deps` gets the
// canonical path of every file the unit read.
void compile_unit(pp::FileSystemHost& host, pp::Preprocessor& pre, SourceCache& sources, const UnitInput& in,
                  Check& c, std::vector<std::string>& deps);

}  // namespace shadebook::validate
