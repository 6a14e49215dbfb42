// Uses the embedded shaders and flattens one more (flatten.frag) through the installed
// preprocessor, from the installed library's folder (shadebook_GLSL_DIR of the package), and
// fails unless the flatten succeeded, holds the library file's text, and read it from that folder.
// It prints the folder and the file it read: tests/install/consumer_test.cmake checks that both
// are inside the install prefix.
#include <cstdio>
#include <string>
#include <string_view>

#include "shadebook/preprocess/preprocess.hpp"
#include "shaders/lit.frag.hpp"
#include "sky_library.hpp"  // shadebook_export(... EMIT cpp)
#include "shaders/sky.frag.hpp"

int main() {
  int status = 0;
  auto fail = [&status](const char* what) {
    std::fprintf(stderr, "consumer: %s\n", what);
    status = 1;
  };
  shadebook::pp::FileSystemHost host;
  host.print_to = stderr;
  shadebook::pp::Options o;
  o.include_dirs = {CONSUMER_GLSL_DIR};
  o.target = shadebook::pp::Target::gl330;
  shadebook::pp::Preprocessor pre(host, o);
  auto r = pre.run(CONSUMER_ROOT_SHADER);
  if (!r.ok || r.errors != 0) fail("the flatten failed");
  if (r.text.find("#define SB_PI ") == std::string::npos) fail("the flattened text has no SB_PI: not constants.glsl's text");
  if (r.text.find("color = vec4(SB_PI);") == std::string::npos) fail("the flattened text lost the shader's own body");
  if (r.text.find("#include") != std::string::npos) fail("the flattened text still has an #include");
  std::string constants;
  const std::string_view tail = "/shadebook/common/constants.glsl";
  for (const auto& d : r.dependencies)
    if (d.size() > tail.size() && std::string_view(d).substr(d.size() - tail.size()) == tail) constants = d;
  if (constants.empty()) fail("constants.glsl is not among the files the flatten read");
  std::printf("flattened %zu bytes from %zu files; library %s; read %s\n", r.text.size(), r.dependencies.size(), CONSUMER_GLSL_DIR,
              constants.c_str());
  std::printf("lit %zu bytes, sky %zu bytes, has_main %d\n", consumer::shaders::lit_frag.size(),
              consumer::shaders::sky_frag.size(), consumer::shaders::lit_frag.find("void main") != std::string_view::npos);
  std::printf("sky library %zu bytes, has TWO_PI %d\n", consumer::sky_library.size(),
              consumer::sky_library.find("#define TWO_PI") != std::string_view::npos);
  if (consumer::shaders::lit_frag.find("sb_consumerTint") == std::string_view::npos) fail("lit.frag is not embedded whole");
  return status;
}
