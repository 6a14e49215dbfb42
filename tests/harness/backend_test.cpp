// tests/harness/backend_test.cpp: the backends make every context the harness needs, on both of
// Mesa's drivers, name the driver they got, and explain the contexts they cannot make.
#include "shadebook/harness/backend.hpp"

#include <gtest/gtest.h>

#include <tuple>

#include "worker.hpp"

namespace shadebook::harness {
namespace {

using testing::in_child;

struct Case {
  std::string backend, driver;
  ContextRequest request;
};

std::string case_name(const ::testing::TestParamInfo<Case>& i) {
  const auto& r = i.param.request;
  std::string api = r.api == Api::gles ? "es" : r.api == Api::gl_core ? "core" : "compat";
  return i.param.backend + "_" + i.param.driver + "_" + api + std::to_string(r.major) + std::to_string(r.minor);
}

class Contexts : public ::testing::TestWithParam<Case> {};

TEST_P(Contexts, AreMadeAndNameTheirDriver) {
  const Case c = GetParam();
  auto r = in_child(c.driver, [&] {
    auto b = open_backend(c.backend, c.driver);
    auto ctx = b->create(c.request);
    const Gl& gl = ctx->gl();
    GLint fbo = -1;
    gl.GetIntegerv(GL_FRAMEBUFFER_BINDING, &fbo);
    check_gl(gl, "query");
    return ctx->info().renderer + " | " + ctx->info().version + " | " + ctx->info().platform;
  });
  ASSERT_TRUE(r.ok) << describe(c.request) << " on " << c.backend << "/" << c.driver << ": " << r.output;
  EXPECT_EQ(r.output.rfind(c.driver, 0), 0u) << r.output;
  const char* expected = c.request.api == Api::gles      ? "OpenGL ES"
                         : c.request.api == Api::gl_core ? "Core Profile"
                                                         : "Compatibility Profile";
  EXPECT_NE(r.output.find(expected), std::string::npos) << r.output;
}

std::vector<Case> cases() {
  std::vector<Case> v;
  for (std::string d : {"llvmpipe", "softpipe"}) {
    for (std::string b : {"egl", "osmesa"}) {
      v.push_back({b, d, {Api::gl_core, 3, 3}});
      v.push_back({b, d, {Api::gl_compat, 3, 0}});
      if (d == "llvmpipe") v.push_back({b, d, {Api::gl_core, 4, 5}});
    }
    v.push_back({"egl", d, {Api::gles, 3, 0}});
  }
  return v;
}

INSTANTIATE_TEST_SUITE_P(Mesa, Contexts, ::testing::ValuesIn(cases()), case_name);

TEST(Contexts, ThatCannotBeMadeSayWhichPlatformVersionAndError) {
  auto r = in_child("softpipe", [] {
    auto b = open_backend("egl", "softpipe");
    b->create({Api::gl_core, 4, 5});
    return std::string("made a 4.5 context on softpipe");
  });
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.output.find("egl (surfaceless)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("OpenGL 4.5 core"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("EGL_BAD_MATCH"), std::string::npos) << r.output;
}

TEST(Contexts, OsmesaRefusesGlesAndTheNextBackendIsTried) {
  auto r = in_child("llvmpipe", [] {
    Opened o = open_first({"osmesa", "egl"}, "llvmpipe", {Api::gles, 3, 0});
    return std::string(o.backend->name()) + " " + o.context->info().version;
  });
  ASSERT_TRUE(r.ok) << r.output;
  EXPECT_EQ(r.output.rfind("egl OpenGL ES", 0), 0u) << r.output;
}

TEST(Contexts, NoBackendAtAllListsEveryReason) {
  auto r = in_child("softpipe", [] {
    open_first({"osmesa", "egl"}, "softpipe", {Api::gl_core, 4, 5});
    return std::string("made it");
  });
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.output.find("osmesa: cannot create OpenGL 4.5 core"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("egl (surfaceless): cannot create OpenGL 4.5 core"), std::string::npos) << r.output;
}

TEST(Contexts, ADriverSetTooLateIsCaught) {
  // GALLIUM_DRIVER=softpipe, but the caller claims llvmpipe: the result must not be filed as llvmpipe.
  auto r = in_child("softpipe", [] {
    open_backend("egl", "llvmpipe")->create({Api::gl_core, 3, 3});
    return std::string("accepted");
  });
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.output.find("asked for llvmpipe but the renderer is 'softpipe'"), std::string::npos) << r.output;
}

TEST(Contexts, TheDevicePlatformWorksOnMesasSoftwareDevice) {
  // The path a GPU machine's vendor driver takes (EGL_EXT_platform_device), on Mesa's own device.
  auto r = in_child("llvmpipe", [] {
    ::setenv("SHADEBOOK_EGL_PLATFORM", "device", 1);
    auto b = open_backend("egl", "llvmpipe");
    auto ctx = b->create({Api::gl_core, 3, 3});
    return ctx->info().platform + " | " + ctx->info().renderer;
  });
  ASSERT_TRUE(r.ok) << r.output;
  EXPECT_EQ(r.output.rfind("device ", 0), 0u) << r.output;
  EXPECT_NE(r.output.find("(software) | llvmpipe"), std::string::npos) << r.output;
}

TEST(Contexts, GlErrorsNameTheStep) {
  auto r = in_child("llvmpipe", [] {
    auto b = open_backend("egl", "llvmpipe");
    auto ctx = b->create({Api::gl_core, 3, 3});
    ctx->gl().BindTexture(0x1234, 0);  // not a texture target
    check_gl(ctx->gl(), "binding a texture");
    return std::string("no error");
  });
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.output, "binding a texture: GL_INVALID_ENUM");
}

}  // namespace
}  // namespace shadebook::harness
