// One fuzz input -> an in-memory tree -> the preprocessor. Shared by the libFuzzer target and the
// regression test that replays saved inputs in every build.
//
// Input format: files separated by lines "@@@ NAME"; the first file (no header needed) is
// /src/main.frag. Names go under /src or, with a leading '<', under /lib. Anything is accepted.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "shadebook/preprocess/preprocess.hpp"

namespace shadebook::fuzz {

inline void fuzz_one(const std::uint8_t* data, std::size_t size) {
  std::string_view in(reinterpret_cast<const char*>(data), size);
  pp::MemoryHost host;
  host.add("/lib/.keep", "");
  std::string name = "/src/main.frag";
  std::size_t i = 0;
  while (true) {
    std::size_t sep = in.find("\n@@@ ", i);
    std::string_view body = in.substr(i, sep == std::string_view::npos ? std::string_view::npos : sep - i);
    host.add(name, std::string(body));
    if (sep == std::string_view::npos) break;
    std::size_t nl = in.find('\n', sep + 5);
    std::string_view n = in.substr(sep + 5, nl == std::string_view::npos ? std::string_view::npos : nl - sep - 5);
    if (!n.empty() && n[0] == '<') name = "/lib/" + std::string(n.substr(1));
    else name = "/src/" + std::string(n);
    if (nl == std::string_view::npos) break;
    i = nl + 1;
  }
  host.link("/src/up", "/");
  for (auto lines : {pp::LineMode::numeric, pp::LineMode::google, pp::LineMode::none}) {
    pp::Options o;
    o.include_dirs = {"/lib"};
    o.lines = lines;
    o.max_output = 1 << 20;
    o.target = size % 2 ? std::optional<pp::Target>(pp::Target::es100) : std::nullopt;
    pp::Preprocessor p(host, o);
    pp::Result r = p.run("/src/main.frag");
    if (r.ok) {
      // Every output line maps somewhere valid, and the map parses its own messages.
      for (std::size_t k = 0; k < r.map.lines.size(); ++k) (void)r.map.map_output_line(static_cast<int>(k + 1));
      (void)r.map.map_log("ERROR: 1:1: x\n0:2(3): error: y\n2(4) : error C1: z\n" + r.text.substr(0, 256));
      (void)r.map.to_json();
      if (r.text.size() > o.max_output + 4096) __builtin_trap();
    }
  }
}

}  // namespace shadebook::fuzz
