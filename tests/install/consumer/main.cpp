// Uses the embedded shaders and flattens one more through the installed preprocessor.
#include <cstdio>
#include <string_view>

#include "shadebook/preprocess/preprocess.hpp"
#include "shaders/lit.frag.hpp"
#include "sky_library.hpp"  // shadebook_export(... EMIT cpp)
#include "shaders/sky.frag.hpp"

int main() {
  shadebook::pp::MemoryHost host;
  host.add("root/main.frag", "#include \"shadebook/common/constants.glsl\"\nvoid main() {}\n");
  shadebook::pp::Options o;
  o.include_dirs = {shadebook::pp::library_glsl_dir()};
  o.target = shadebook::pp::Target::gl330;
  shadebook::pp::Preprocessor pre(host, o);
  auto r = pre.run("root/main.frag");
  std::printf("lit %zu bytes, sky %zu bytes, has_main %d\n", consumer::shaders::lit_frag.size(),
              consumer::shaders::sky_frag.size(), consumer::shaders::lit_frag.find("void main") != std::string_view::npos);
  std::printf("sky library %zu bytes, has TWO_PI %d\n", consumer::sky_library.size(),
              consumer::sky_library.find("#define TWO_PI") != std::string_view::npos);
  return consumer::shaders::lit_frag.find("sb_consumerTint") != std::string_view::npos ? 0 : 1;
}
