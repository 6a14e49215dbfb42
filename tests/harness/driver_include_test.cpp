// The preprocessor cross-checked by the driver's own #include (issue 6): every library function,
// compiled once from shadebook's flattened text and once through GL_ARB_shading_language_include
// (glNamedStringARB + glCompileShaderIncludeARB, the driver resolving the includes), gives
// bit-identical results on the same inputs and driver. And the drivers' own info logs: a shader
// with a mistake three includes deep, flattened in every --lines mode, compiled by llvmpipe and
// softpipe, and the log each really prints mapped back to the file and line the user wrote.
#include <gtest/gtest.h>

#include <cstring>

#include "shadebook/harness/backend.hpp"
#include "shadebook/harness/executor.hpp"
#include "shadebook/harness/gl.hpp"
#include "shadebook/harness/generator.hpp"
#include "shadebook/harness/kernel.hpp"
#include "shadebook/harness/oracle.hpp"
#include "shadebook/harness/runner.hpp"
#include "worker.hpp"

namespace h = shadebook::harness;
namespace pp = shadebook::pp;

namespace {

std::string cross_check(const std::string& driver, pp::Target target) {
  const std::string root = pp::library_glsl_dir();
  h::Library lib = h::scan_library(root);
  auto backend = h::open_backend("egl", driver);
  auto ctx = backend->create(h::request_for(target));
  if (!ctx->gl().CompileShaderIncludeARB) return "no GL_ARB_shading_language_include on " + driver;
  h::Executor flat(*ctx, root), native(*ctx, root);
  native.set_includes(h::Executor::Includes::driver);
  std::string problems;
  int checked = 0;
  for (const h::Function* fn : lib.functions()) {
    const h::Layout l = h::layout_of(fn->sig, lib.structs);
    const h::Inputs in = h::make_inputs(*fn, l, 256, 20261212);
    std::vector<float> a, b;
    try {
      a = flat.run(*fn, lib.structs, target, h::Stage::frag, in.values, in.count);
      b = native.run(*fn, lib.structs, target, h::Stage::frag, in.values, in.count);
    } catch (const std::exception& e) {
      problems += fn->sig.display() + ": " + e.what() + "\n";
      continue;
    }
    ++checked;
    if (a.size() != b.size() || std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) != 0)
      problems += fn->sig.display() + ": the driver-included kernel gives other bits than the flattened one\n";
  }
  if (checked < 90) problems += "only " + std::to_string(checked) + " functions checked\n";
  return problems.empty() ? "identical" : problems;
}

TEST(DriverIncludes, EveryFunctionGivesTheSameBitsAsTheFlattenedTextOnLlvmpipe) {
  auto r = h::testing::in_child("llvmpipe", [] { return cross_check("llvmpipe", pp::Target::gl450); });
  ASSERT_TRUE(r.ok) << r.output;
  EXPECT_EQ(r.output, "identical");
}

TEST(DriverIncludes, EveryFunctionGivesTheSameBitsAsTheFlattenedTextOnSoftpipe) {
  auto r = h::testing::in_child("softpipe", [] { return cross_check("softpipe", pp::Target::gl330); });
  ASSERT_TRUE(r.ok) << r.output;
  EXPECT_EQ(r.output, "identical");
}

// --- the drivers' info logs -----------------------------------------------------------------

// main.frag includes a.glsl, which includes b.glsl, which includes c.glsl, whose line 3 names
// an undeclared identifier at column 16 (as tests/tools/preprocess's Chain, there with
// hand-written logs).
struct Chain {
  pp::MemoryHost host;
  Chain() {
    host.add("/src/main.frag", "#version 330\n#include \"a.glsl\"\nout vec4 color;\nvoid main() { color = vec4(broken); }\n");
    host.add("/src/a.glsl", "// a\n#include \"b.glsl\"\n");
    host.add("/src/b.glsl", "// b\n\n#include \"c.glsl\"\n");
    host.add("/src/c.glsl", "// c\nfloat ok;\nfloat broken = undefined_thing;\n");
  }
};

const char* mode_name(pp::LineMode m) {
  return m == pp::LineMode::numeric ? "numeric" : m == pp::LineMode::google ? "google" : "none";
}

// For each --lines mode: the raw log the driver printed, and that log mapped through the
// flatten's SourceMap. One line per mode: "<mode>\n<raw>\n--\n<mapped>\n==\n".
std::string real_logs(const std::string& driver) {
  auto backend = h::open_backend("egl", driver);
  auto ctx = backend->create(h::request_for(pp::Target::gl330));
  std::string out;
  for (auto mode : {pp::LineMode::numeric, pp::LineMode::google, pp::LineMode::none}) {
    Chain c;
    pp::Options o;
    o.target = pp::Target::gl330;
    o.lines = mode;
    pp::Preprocessor pre(c.host, o);
    auto r = pre.run("/src/main.frag");
    if (!r.ok) return std::string("the flatten failed in ") + mode_name(mode);
    std::string raw;
    try {
      h::compile_shader(ctx->gl(), GL_FRAGMENT_SHADER, r.text, nullptr, "the chain");
      raw = "(it compiled)";
    } catch (const h::CompileError& e) {
      raw = e.what();
      raw.erase(0, raw.find('\n') + 1);  // "the chain does not compile:\n"
    }
    out += std::string(mode_name(mode)) + "\n" + raw + "\n--\n" + r.map.map_log(raw) + "==\n";
  }
  return out;
}

// The section of real_logs' output for `mode`: {raw, mapped}.
std::pair<std::string, std::string> section(const std::string& all, const char* mode) {
  const std::string head = std::string(mode) + "\n";
  auto at = all.find(head);
  if (at == std::string::npos) return {"(no " + std::string(mode) + " section)", ""};
  at += head.size();
  const auto sep = all.find("\n--\n", at), end = all.find("==\n", sep);
  return {all.substr(at, sep - at), all.substr(sep + 4, end - sep - 4)};
}

void expect_mapped_logs(const std::string& driver) {
  auto r = h::testing::in_child(driver, [&driver] { return real_logs(driver); });
  ASSERT_TRUE(r.ok) << r.output;
  const std::string chain =
      "note: included from /src/b.glsl:3\nnote: included from /src/a.glsl:2\nnote: included from /src/main.frag:2\n";
  // --lines none (what the harness uses): Mesa counts the flattened text's lines, which the map
  // turns back into c.glsl's line 3, column 16, and its chain.
  auto [none_raw, none_mapped] = section(r.output, "none");
  EXPECT_NE(none_raw.find("error:"), std::string::npos) << driver << " printed no error:\n" << none_raw;
  EXPECT_NE(none_mapped.find("/src/c.glsl:3:16: error:"), std::string::npos) << driver << ", raw:\n" << none_raw << "\nmapped:\n" << none_mapped;
  EXPECT_NE(none_mapped.find("undefined_thing"), std::string::npos) << none_mapped;
  EXPECT_NE(none_mapped.find(chain), std::string::npos) << driver << ", raw:\n" << none_raw << "\nmapped:\n" << none_mapped;
  // --lines numeric: Mesa honours "#line N S" for the line (c.glsl's 3) but prints source 0
  // whatever S says (docs/include.md), so the message cannot say which file: the map names none
  // ("<output>", no user file and no chain) rather than a wrong one.
  auto [num_raw, num_mapped] = section(r.output, "numeric");
  EXPECT_NE(num_raw.find("0:3(16): error: `undefined_thing' undeclared"), std::string::npos) << driver << ":\n" << num_raw;
  EXPECT_NE(num_mapped.find("<output>:3:16: error: `undefined_thing' undeclared"), std::string::npos) << driver << ":\n" << num_mapped;
  EXPECT_EQ(num_mapped.find("/src/"), std::string::npos) << driver << ": a file named from source 0:\n" << num_mapped;
  // --lines google: "#line N \"file\"" needs GL_GOOGLE_cpp_style_line_directive, which Mesa does
  // not have: the compile fails on that #extension line (line 2, which the preprocessor wrote),
  // before the mistake.
  auto [google_raw, google_mapped] = section(r.output, "google");
  EXPECT_NE(google_raw.find("extension `GL_GOOGLE_cpp_style_line_directive' unsupported"), std::string::npos) << driver << ":\n" << google_raw;
  EXPECT_NE(google_mapped.find("<output>:2:12: error: extension `GL_GOOGLE_cpp_style_line_directive' unsupported"), std::string::npos)
      << driver << ":\n" << google_mapped;
  std::printf("%s's real info logs, by --lines mode:\n%s", driver.c_str(), r.output.c_str());
}

TEST(DriverLogs, LlvmpipesRealInfoLogsMapBackInEveryLineMode) { expect_mapped_logs("llvmpipe"); }
TEST(DriverLogs, SoftpipesRealInfoLogsMapBackInEveryLineMode) { expect_mapped_logs("softpipe"); }

}  // namespace
