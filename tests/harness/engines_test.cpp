// tests/harness/engines_test.cpp: the engines beyond Mesa's GL (engine.hpp): Vulkan on lavapipe,
// and WebGL and WebGPU in a headless Chromium. Values cross each engine bit for bit in every stage it runs;
// the Vulkan engine runs under the validation layer and names the VkResult of what fails; a
// browser that crashes or hangs becomes an error naming the kernel it was running, is reaped, and
// the next kernel runs in a fresh one.
#include <dirent.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <cfloat>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "shadebook/harness/engine.hpp"
#include "shadebook/harness/gl.hpp"
#include "shadebook/harness/kernel.hpp"
#include "worker.hpp"

namespace shadebook::harness {
namespace {

namespace fs = std::filesystem;

// A one-function library: a vec4 passed through unchanged, for every target the engines take.
struct PassLibrary {
  fs::path root;
  Library lib;
  PassLibrary() {
    std::string t = (fs::temp_directory_path() / "sb_engines_test_XXXXXX").string();
    root = ::mkdtemp(t.data()) ? t : "";
    fs::create_directories(root / "shadebook/test");
    std::ofstream(root / "shadebook/test/pass.glsl")
        << "/* shadebook/test/pass.glsl: a vec4 unchanged, for the engines' transfer test.\n"
           " * targets:  es100 es300 vk450\n"
           " * domain:   sb_testPass: x any\n"
           " * domain:   sb_testPass3: a any; b any; c any\n"
           " * ops:      sb_testPass: add 0\n"
           " * ops:      sb_testPass3: add 0 */\n"
           "vec4 sb_testPass(vec4 x) { return x; }\n"
           "void sb_testPass3(vec4 a, vec4 b, vec4 c, out vec4 x, out vec4 y, out vec4 z) { x = a; y = b; z = c; }\n";
    lib = scan_library(root.string());
  }
  ~PassLibrary() {
    std::error_code ec;
    fs::remove_all(root, ec);
  }
  // sb_testPass (one input chunk) or sb_testPass3 (three: each sample's chunks on adjacent rows
  // of the input texture, staging.hpp).
  const Function& fn(std::size_t i = 0) const { return *lib.functions().at(i); }
};

// Two draws' worth (16384 + 7 samples) of values that must survive every hop bit for bit:
// signed zeros, the largest and smallest normal floats, thirds, powers of two, random normals.
std::vector<float> awkward_values(std::size_t samples) {
  std::vector<float> v;
  const float fixed[] = {0.f, -0.f, FLT_MAX, -FLT_MAX, FLT_MIN, -FLT_MIN, 1.f / 3.f, -2.f / 3.f, 1e30f, -1e-30f, 0.5f, 3.f};
  for (float f : fixed) v.push_back(f);
  std::mt19937 rng(7);
  std::uniform_int_distribution<std::uint32_t> bits;
  while (v.size() < samples * 4) {
    std::uint32_t b = bits(rng);
    float f;
    std::memcpy(&f, &b, 4);
    if (std::isfinite(f) && std::fpclassify(f) == FP_NORMAL) v.push_back(f);
  }
  return v;
}

std::string first_difference(const std::vector<float>& a, const std::vector<float>& b) {
  if (a.size() != b.size()) return "sizes " + std::to_string(a.size()) + " and " + std::to_string(b.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::memcmp(&a[i], &b[i], 4) != 0) {
      char buf[128];
      std::snprintf(buf, sizeof buf, "float %zu: sent %a, got %a", i, static_cast<double>(a[i]), static_cast<double>(b[i]));
      return buf;
    }
  return "";
}

struct Way {
  Config config;
  pp::Target target;
  Stage stage;
};

TEST(Engines, EveryValueCrossesEveryEngineAndStageBitForBit) {
  PassLibrary p;
  ASSERT_EQ(p.lib.functions().size(), 2u);
  const std::size_t n = 16384 + 7;
  const std::vector<float> in = awkward_values(n), in3 = awkward_values(3 * n);
  const Way ways[] = {{{"vulkan", "lavapipe"}, pp::Target::vk450, Stage::comp}, {{"vulkan", "lavapipe"}, pp::Target::vk450, Stage::frag},
                      {{"vulkan", "lavapipe"}, pp::Target::vk450, Stage::vert}, {{"webgl", "swiftshader"}, pp::Target::es100, Stage::frag},
                      {{"webgl", "swiftshader"}, pp::Target::es100, Stage::vert}, {{"webgl", "swiftshader"}, pp::Target::es300, Stage::frag},
                      {{"webgl", "swiftshader"}, pp::Target::es300, Stage::vert}};
  for (const auto& w : ways) {
    SCOPED_TRACE(w.config.name() + " " + std::string(pp::target_name(w.target)) + " " + std::string(stage_name(w.stage)));
    EngineOptions eo;
    eo.glsl_root = p.root.string();
    auto engine = open_engine(w.config, eo);
    std::string why;
    auto session = engine->open(w.target, w.stage, why);
    ASSERT_TRUE(session) << why;
    EXPECT_EQ(first_difference(in, session->run(p.fn(0), p.lib.structs, in, n)), "");
    EXPECT_EQ(first_difference(in3, session->run(p.fn(1), p.lib.structs, in3, n)), "") << "three chunks a sample";
    EXPECT_GT(session->timings().samples, 0u);
    EXPECT_GT(session->timings().programs, 0);
  }
}

TEST(Engines, WhatAnEngineCannotRunIsNotApplicableWithItsReason) {
  PassLibrary p;
  EngineOptions eo;
  eo.glsl_root = p.root.string();
  std::string why;
  auto vk = open_engine({"vulkan", "lavapipe"}, eo);
  EXPECT_EQ(vk->open(pp::Target::es300, Stage::frag, why), nullptr);
  EXPECT_NE(why.find("vk450"), std::string::npos) << why;
  auto web = open_engine({"webgl", "swiftshader"}, eo);
  EXPECT_EQ(web->open(pp::Target::es300, Stage::comp, why), nullptr);
  EXPECT_NE(why.find("no compute"), std::string::npos) << why;
  EXPECT_EQ(web->open(pp::Target::vk450, Stage::frag, why), nullptr);
  EXPECT_NE(why.find("es100"), std::string::npos) << why;
  EXPECT_NE(unsupported_reason({"webgl", "swiftshader"}, pp::Target::gl330, Stage::frag), "");
  EXPECT_NE(unsupported_reason({"vulkan", "lavapipe"}, pp::Target::es100, Stage::vert), "");
  EXPECT_EQ(unsupported_reason({"vulkan", "lavapipe"}, pp::Target::vk450, Stage::vert), "");
}

TEST(Vulkan, TheTestsRunUnderTheValidationLayer) {
  ::setenv("SHADEBOOK_VULKAN_VALIDATION", "1", 1);
  PassLibrary p;
  EngineOptions eo;
  eo.glsl_root = p.root.string();
  auto engine = open_engine({"vulkan", "lavapipe"}, eo);
  std::string why;
  auto session = engine->open(pp::Target::vk450, Stage::frag, why);
  ASSERT_TRUE(session) << why;
  EXPECT_NE(session->info().platform.find("VK_LAYER_KHRONOS_validation"), std::string::npos) << session->info().platform;
  EXPECT_EQ(session->info().renderer.rfind("llvmpipe", 0), 0u) << session->info().renderer;
  EXPECT_NE(session->info().version.find("Vulkan 1."), std::string::npos) << session->info().version;
  const std::vector<float> in = awkward_values(64);
  EXPECT_EQ(first_difference(in, session->run(p.fn(), p.lib.structs, in, 64)), "");  // and it said nothing
}

// "Any message the validation layer sends fails the run": the layer made to speak by a real
// invalid call (the engine's test hook SHADEBOOK_VULKAN_TEST_MISUSE: a buffer with no usage bits,
// which lavapipe accepts), and the run fails with the layer's own message. Without the layer the
// same call passes: what fails the run is the layer, not the driver. Each engine is made in a
// child process, which gets the environment set for it alone.
TEST(Vulkan, AMessageOfTheValidationLayerFailsTheRun) {
  PassLibrary p;
  auto kernel_run = [&p](const char* validation) {
    return testing::in_child("llvmpipe", [&p, validation] {
      ::setenv("SHADEBOOK_VULKAN_VALIDATION", validation, 1);
      ::setenv("SHADEBOOK_VULKAN_TEST_MISUSE", "1", 1);
      EngineOptions eo;
      eo.glsl_root = p.root.string();
      auto engine = open_engine({"vulkan", "lavapipe"}, eo);
      std::string why;
      auto session = engine->open(pp::Target::vk450, Stage::frag, why);
      if (!session) return "no session: " + why;
      const std::vector<float> in = awkward_values(64);
      return "ran: " + first_difference(in, session->run(p.fn(), p.lib.structs, in, 64));
    });
  };
  auto layered = kernel_run("1");
  EXPECT_FALSE(layered.ok) << layered.output;
  EXPECT_NE(layered.output.find("vulkan: the validation layer reported, running the frag kernel of vec4 sb_testPass(vec4 x):"),
            std::string::npos)
      << layered.output;
  EXPECT_NE(layered.output.find("Validation Error: [ VUID-VkBufferCreateInfo-usage-requiredbitmask ]"), std::string::npos) << layered.output;
  auto bare = kernel_run("0");
  EXPECT_TRUE(bare.ok) << bare.output;
  EXPECT_EQ(bare.output, "ran: ") << "without the layer the invalid call goes unnoticed and the values are right";
}

TEST(Vulkan, AMachineWithoutItsDriverGetsTheVkResultNamed) {
  auto r = testing::in_child("llvmpipe", [] {
    ::setenv("VK_ICD_FILENAMES", "/nonexistent/shadebook_no_icd.json", 1);
    open_engine({"vulkan", "lavapipe"}, EngineOptions{});
    return std::string("opened");
  });
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.output.find("vkCreateInstance"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("VK_ERROR_INCOMPATIBLE_DRIVER"), std::string::npos) << r.output;
}

// The browsers this process started (its children whose program is Chromium's).
std::vector<pid_t> browser_children() {
  std::vector<pid_t> out;
  DIR* d = ::opendir("/proc");
  if (!d) return out;
  while (dirent* e = ::readdir(d)) {
    const pid_t pid = static_cast<pid_t>(std::atoi(e->d_name));
    if (pid <= 0) continue;
    std::ifstream stat(std::string("/proc/") + e->d_name + "/stat");
    std::string line;
    std::getline(stat, line);
    const auto close = line.rfind(')');
    if (close == std::string::npos) continue;
    std::istringstream rest(line.substr(close + 2));
    char state;
    pid_t ppid;
    rest >> state >> ppid;
    if (ppid == ::getpid() && line.find("(chromium-headle") != std::string::npos && state != 'Z') out.push_back(pid);
  }
  ::closedir(d);
  return out;
}

TEST(WebGL, ACrashedBrowserIsAnErrorNamingTheKernelAndTheNextKernelRunsInAFreshOne) {
  PassLibrary p;
  EngineOptions eo;
  eo.glsl_root = p.root.string();
  const std::vector<float> in = awkward_values(100);
  {
    auto engine = open_engine({"webgl", "swiftshader"}, eo);
    std::string why;
    auto session = engine->open(pp::Target::es300, Stage::frag, why);
    ASSERT_TRUE(session) << why;
    EXPECT_EQ(first_difference(in, session->run(p.fn(), p.lib.structs, in, 100)), "");
    const auto browsers = browser_children();
    ASSERT_EQ(browsers.size(), 1u);
    ASSERT_EQ(::kill(browsers[0], SIGKILL), 0);
    try {
      session->run(p.fn(), p.lib.structs, in, 100);
      FAIL() << "a killed browser ran the kernel";
    } catch (const EngineError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("crashed"), std::string::npos) << m;
      EXPECT_NE(m.find("vec4 sb_testPass(vec4 x)"), std::string::npos) << m;
      EXPECT_NE(m.find("es300"), std::string::npos) << m;
      EXPECT_NE(m.find("killed by signal 9"), std::string::npos) << m;
    }
    EXPECT_TRUE(browser_children().empty()) << "the crashed browser was not reaped";
    EXPECT_EQ(first_difference(in, session->run(p.fn(), p.lib.structs, in, 100)), "");  // a fresh browser
    EXPECT_EQ(browser_children().size(), 1u);
  }
  EXPECT_TRUE(browser_children().empty()) << "the engine left its browser running";
}

TEST(WebGL, AHungBrowserTimesOutIntoAnErrorAndIsReaped) {
  PassLibrary p;
  EngineOptions eo;
  eo.glsl_root = p.root.string();
  eo.kernel_timeout_s = 2;
  const std::vector<float> in = awkward_values(100);
  auto engine = open_engine({"webgl", "swiftshader"}, eo);
  std::string why;
  auto session = engine->open(pp::Target::es100, Stage::vert, why);
  ASSERT_TRUE(session) << why;
  const auto browsers = browser_children();
  ASSERT_EQ(browsers.size(), 1u);
  ASSERT_EQ(::kill(browsers[0], SIGSTOP), 0);  // it stops answering, as a hung browser would
  try {
    session->run(p.fn(), p.lib.structs, in, 100);
    FAIL() << "a stopped browser answered";
  } catch (const EngineError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("did not answer"), std::string::npos) << m;
    EXPECT_NE(m.find("vert kernel of vec4 sb_testPass(vec4 x)"), std::string::npos) << m;
  }
  EXPECT_TRUE(browser_children().empty()) << "the hung browser was not killed and reaped";
  EXPECT_EQ(first_difference(in, session->run(p.fn(), p.lib.structs, in, 100)), "");
}

// The webgpu engine, with WGSL written here (the conformance cells run the library's exports):
// values cross the compute and fragment stages bit for bit, out parameters come back through
// ptr<function, T>; Tint's messages name the export's line; a kernel that never ends is an error
// naming the function, its browser is killed and reaped, and the next kernel runs in a fresh one;
// a browser that is missing, too old, or started without WebGPU fails the engine with what to
// install or which flag.
const char* const kPass = "// a vec4 unchanged\nfn sb_testPass(x: vec4f) -> vec4f {\n    return x;\n}\n";
const char* const kPass3 =
    "fn sb_testPass3(a: vec4f, b: vec4f, c: vec4f, x: ptr<function, vec4f>, y: ptr<function, vec4f>,\n"
    "                z: ptr<function, vec4f>) {\n    *x = a;\n    *y = b;\n    *z = c;\n}\n";

TEST(WebGPU, EveryValueCrossesTheComputeAndFragmentStagesBitForBit) {
  PassLibrary p;
  EngineOptions eo;
  eo.glsl_root = p.root.string();
  eo.grid = Grid{128, 128};
  auto engine = open_engine({"webgpu", "swiftshader"}, eo);
  for (Stage s : {Stage::comp, Stage::frag}) {
    std::string why;
    auto session = engine->open("wgsl", s, why);
    ASSERT_TRUE(session) << why;
    EXPECT_NE(session->info().renderer.find("google"), std::string::npos) << session->info().renderer;
    EXPECT_NE(session->info().renderer.find("swiftshader"), std::string::npos) << session->info().renderer;
    // More samples than one grid of the fragment stage's rows holds, and a short last row.
    const std::size_t n = 128 * 130 + 7;
    std::vector<float> in = awkward_values(n);
    // Denormals too: WebGPU flushes them in arithmetic, but a copy keeps them.
    in[12] = 1e-40f;
    in[13] = -1e-45f;
    EXPECT_EQ(first_difference(in, session->run(p.fn(0), p.lib.structs, Kernel{"wgsl", kPass, "sb_testPass", ""}, in, n)), "")
        << stage_name(s);
    // Three chunks in, three out through ptr<function, vec4f>.
    const std::vector<float> in3 = awkward_values(900);
    EXPECT_EQ(first_difference(in3, session->run(p.fn(1), p.lib.structs, Kernel{"wgsl", kPass3, "sb_testPass3", ""}, in3, 300)), "")
        << stage_name(s);
    const Timings& t = session->timings();
    EXPECT_EQ(t.programs, 2);
    std::printf("%s: %d pipelines, %.3f s compiling (module and pipeline), %.3f s executing, %zu samples\n",
                std::string(stage_name(s)).c_str(), t.programs, t.compile, t.execute, t.samples);
  }
}

TEST(WebGPU, WhatTheEngineCannotRunIsNotApplicableWithItsReason) {
  PassLibrary p;
  EngineOptions eo;
  eo.glsl_root = p.root.string();
  auto engine = open_engine({"webgpu", "swiftshader"}, eo);
  std::string why;
  EXPECT_FALSE(engine->open("wgsl", Stage::vert, why));
  EXPECT_NE(why.find("vertex shader may not write storage"), std::string::npos) << why;
  why.clear();
  EXPECT_FALSE(engine->open(pp::Target::vk450, Stage::comp, why));
  EXPECT_NE(why.find("WGSL only"), std::string::npos) << why;
  why.clear();
  EXPECT_FALSE(engine->open("hlsl", Stage::comp, why));
  EXPECT_NE(why.find("WGSL only"), std::string::npos) << why;
}

TEST(WebGPU, TintsMessagesNameTheExportsLine) {
  PassLibrary p;
  EngineOptions eo;
  eo.glsl_root = p.root.string();
  auto engine = open_engine({"webgpu", "swiftshader"}, eo);
  std::string why;
  auto session = engine->open("wgsl", Stage::comp, why);
  ASSERT_TRUE(session) << why;
  // Line 3 of the export: HLSL's float4 is no WGSL type.
  const std::string bad = "// a vec4 unchanged\nfn sb_testPass(x: vec4f) -> vec4f {\n    return float4(x);\n}\n";
  const std::vector<float> in = awkward_values(4);
  try {
    session->run(p.fn(0), p.lib.structs, Kernel{"wgsl", bad, "sb_testPass", ""}, in, 4);
    FAIL() << "Tint compiled a wrong kernel";
  } catch (const CompileError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("<shadebook export --lang wgsl of sb_testPass>:3:"), std::string::npos) << m;
    EXPECT_NE(m.find("error: "), std::string::npos) << m;
    EXPECT_NE(m.find("return float4(x);"), std::string::npos) << m;
    EXPECT_NE(m.find("comp WGSL kernel of vec4 sb_testPass(vec4 x)"), std::string::npos) << m;
  }
  // The session goes on: the next kernel compiles and runs.
  EXPECT_EQ(first_difference(in, session->run(p.fn(0), p.lib.structs, Kernel{"wgsl", kPass, "sb_testPass", ""}, in, 4)), "");
}

TEST(WebGPU, AKernelThatNeverEndsIsAnErrorAndTheBrowserIsKilledAndReplaced) {
  PassLibrary p;
  EngineOptions eo;
  eo.glsl_root = p.root.string();
  eo.kernel_timeout_s = 5;
  auto engine = open_engine({"webgpu", "swiftshader"}, eo);
  std::string why;
  auto session = engine->open("wgsl", Stage::comp, why);
  ASSERT_TRUE(session) << why;
  // An input-dependent loop (no compiler proves it endless) that no input here ends.
  const std::string endless =
      "fn sb_testPass(x: vec4f) -> vec4f {\n    var y = x;\n    loop {\n        if (y.x == 12345.0) {\n            break;\n"
      "        }\n        y = y * 1.0;\n    }\n    return y;\n}\n";
  std::vector<float> in(64 * 4, 1.0f);
  const auto before = browser_children();
  ASSERT_EQ(before.size(), 1u);
  try {
    session->run(p.fn(0), p.lib.structs, Kernel{"wgsl", endless, "sb_testPass", ""}, in, 64);
    FAIL() << "an endless kernel finished";
  } catch (const EngineError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("did not answer"), std::string::npos) << m;
    EXPECT_NE(m.find("comp WGSL kernel of vec4 sb_testPass(vec4 x)"), std::string::npos) << m;
  }
  EXPECT_TRUE(browser_children().empty()) << "the hung browser was not killed and reaped";
  in = awkward_values(64);
  EXPECT_EQ(first_difference(in, session->run(p.fn(0), p.lib.structs, Kernel{"wgsl", kPass, "sb_testPass", ""}, in, 64)), "");
  EXPECT_EQ(browser_children().size(), 1u);
}

// SHADEBOOK_CHROMIUM set for one test's scope.
struct Chromium {
  explicit Chromium(const std::string& program) { ::setenv("SHADEBOOK_CHROMIUM", program.c_str(), 1); }
  ~Chromium() { ::unsetenv("SHADEBOOK_CHROMIUM"); }
};

std::string open_error() {
  try {
    open_engine({"webgpu", "swiftshader"}, EngineOptions{});
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(WebGPU, NoBrowserSaysWhatToInstall) {
  Chromium c("/nonexistent/chromium-headless-shell");
  const std::string m = open_error();
  EXPECT_NE(m.find("install Debian's chromium-headless-shell"), std::string::npos) << m;
}

TEST(WebGPU, ABrowserStartedWithoutWebGpuSaysWhichFlag) {
  // The real browser, with the flags that turn WebGPU on taken out of its command line.
  const fs::path dir = fs::temp_directory_path() / ("sb_webgpu_noflag_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path wrapper = dir / "chromium";
  {
    std::ofstream w(wrapper);
    w << "#!/bin/sh\nfor a; do shift; case \"$a\" in --enable-unsafe-webgpu|--enable-features=Vulkan) ;; *) set -- \"$@\" \"$a\";; esac; done\n"
      << "exec /usr/lib/chromium/chromium-headless-shell \"$@\"\n";
  }
  fs::permissions(wrapper, fs::perms::owner_all);
  {
    Chromium c(wrapper.string());
    const std::string m = open_error();
    EXPECT_NE(m.find("without WebGPU"), std::string::npos) << m;
    EXPECT_NE(m.find("--enable-unsafe-webgpu"), std::string::npos) << m;
  }
  std::error_code ec;
  fs::remove_all(dir, ec);
  EXPECT_TRUE(browser_children().empty());
}

TEST(WebGPU, ATooOldBrowserSaysWhatToInstall) {
  EXPECT_EQ(webgpu_browser_unsupported("HeadlessChrome/156.0.8078.159"), "");
  EXPECT_EQ(webgpu_browser_unsupported("HeadlessChrome/127.0.1.2"), "");
  const std::string m = webgpu_browser_unsupported("HeadlessChrome/120.0.6099.71");
  EXPECT_NE(m.find("HeadlessChrome/120.0.6099.71 is older than Chromium 127"), std::string::npos) << m;
  EXPECT_NE(m.find("install a newer chromium-headless-shell"), std::string::npos) << m;
  EXPECT_NE(webgpu_browser_unsupported("garbage"), "");
}

}  // namespace
}  // namespace shadebook::harness
