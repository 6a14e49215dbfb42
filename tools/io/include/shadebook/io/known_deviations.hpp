// shadebook/io/known_deviations.hpp: the list of known driver deviations (harness/known_deviations.txt,
// installed as share/shadebook/known_deviations.txt), read by `shadebook check` (those cells are
// known, not failures) and by `shadebook export` (its banner says why a cell of the proof is known).
//
// One line per cell pattern: "CONFIG TARGET[/STAGE] FUNCTION-KEY  # why", each field a glob
// (fnmatch); CONFIG is backend/driver, TARGET alone matches every stage of the target.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace shadebook::io {

struct KnownDeviation {
  std::string config, target, key, why;
};

// The patterns of `text`; lines that do not parse go to `errors` ("line 3: expected ...").
std::vector<KnownDeviation> parse_known_deviations(const std::string& text, std::vector<std::string>* errors = nullptr);

// The reason the cell (config "egl/llvmpipe", target "es100", stage "frag", key
// "sb_smoothstep(float,float,float)") is allowed to fail, or "".
std::string known_reason(const std::vector<KnownDeviation>& list, std::string_view config, std::string_view target,
                         std::string_view stage, std::string_view key);

// The list shipped beside a library folder: <glsl>/../harness/known_deviations.txt (source tree)
// or <glsl>/../known_deviations.txt (installed); "" when there is none.
std::string shipped_known_deviations(const std::string& glsl_root);

}  // namespace shadebook::io
