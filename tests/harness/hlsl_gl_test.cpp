// tests/harness/hlsl_gl_test.cpp: HLSL exports on the GPU path (llvmpipe, GL_ARB_gl_spirv, the
// harness's HLSL kernels), for what the conformance cells alone do not show:
//   - an HLSL caller that multiplies the library's matrices as their comment says (mul(v, M) for
//     GLSL's M * v, mul(M, v) for v * M, mul(N, M) for M * N) gets GLSL's result;
//   - sb_quatSlerp writes its `in` parameter q1: the caller's variable is unchanged afterwards in
//     HLSL as in GLSL, and the harness catches an export where it is not (q1 made inout).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>

#include "shadebook/export/export.hpp"
#include "shadebook/harness/executor.hpp"
#include "shadebook/harness/oracle.hpp"
#include "shadebook/harness/registry.hpp"
#include "shadebook/harness/runner.hpp"
#include "shadebook/transform/rotation.hpp"
#include "worker.hpp"

namespace shadebook::harness {
namespace {

const std::string kRoot = SHADEBOOK_SOURCE_DIR "/glsl";

std::string hlsl_of(const std::vector<std::string>& roots) {
  std::string err;
  auto lib = exporter::Library::open(kRoot, &err);
  if (!lib) return "";
  exporter::Options o;
  o.roots = roots;
  o.language = "hlsl";
  o.banner = false;
  o.proof = "-";
  exporter::Export e = exporter::run(*lib, o);
  return e.ok ? e.text : "";
}

Function function_of(const std::string& display_ret, const std::string& name, const std::vector<std::pair<std::string, std::string>>& params) {
  Function f;
  f.sig.ret = *parse_type(display_ret);
  f.sig.name = name;
  for (const auto& [t, n] : params) f.sig.params.push_back({*parse_type(t), n, Dir::in});
  f.file = "tests/harness/hlsl_gl_test.cpp";
  return f;
}

// Runs `fn` (an HLSL function of `source`) over `inputs` on egl/llvmpipe in a child process; the
// floats it wrote, as text (one per line), or the error.
testing::ChildResult run_on_gpu(const Function& fn, const std::string& source, Stage stage, const std::vector<float>& inputs,
                                std::size_t count) {
  return testing::in_child("llvmpipe", [&] {
    auto backend = open_backend("egl", "llvmpipe");
    auto ctx = backend->create(request_for(pp::Target::vk450, stage));
    Executor ex(*ctx, kRoot, Grid{16, 16});
    const Executor::HlslSource src{source, fn.sig.name, "5.0"};
    std::vector<float> out = ex.run_hlsl(fn, {}, src, stage, inputs, count);
    std::ostringstream s;
    s.precision(9);
    for (float v : out) s << v << "\n";
    return s.str();
  });
}

std::vector<float> floats(const std::string& text) {
  std::vector<float> v;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) v.push_back(std::strtof(l.c_str(), nullptr));
  return v;
}

TEST(HlslMatrices, CalledAsTheirCommentSaysTheyGiveGlslsProducts) {
  const std::string lib = hlsl_of({"sb_rotateAxis", "sb_rotateX", "sb_rotateY"});
  ASSERT_FALSE(lib.empty());
  ASSERT_NE(lib.find("GLSL's m * v is mul(v, m) in HLSL, v * m is mul(m, v), and m * n is mul(n, m)"), std::string::npos);
  // As an engine programmer writes it, following the comment: GLSL R * v, v * R and (Rx * Ry) * v.
  const std::string caller = lib +
                             "\nfloat3 sb_test_mv(float3 axis, float a, float3 v) { return mul(v, sb_rotateAxis(axis, a)); }\n"
                             "float3 sb_test_vm(float3 axis, float a, float3 v) { return mul(sb_rotateAxis(axis, a), v); }\n"
                             "float3 sb_test_mm(float3 axis, float a, float3 v) { return mul(v, mul(sb_rotateY(a), sb_rotateX(a))); }\n";
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1.f, 1.f);
  const std::size_t n = 256;
  std::vector<float> in;
  for (std::size_t i = 0; i < n * 7; ++i) in.push_back(i % 7 == 3 ? 3.f * u(rng) : u(rng));
  for (const char* which : {"sb_test_mv", "sb_test_vm", "sb_test_mm"}) {
    for (Stage stage : {Stage::comp, Stage::frag}) {
      Function fn = function_of("vec3", which, {{"vec3", "axis"}, {"float", "a"}, {"vec3", "v"}});
      auto r = run_on_gpu(fn, caller, stage, in, n);
      ASSERT_TRUE(r.ok) << which << ": " << r.output;
      std::vector<float> got = floats(r.output);
      ASSERT_EQ(got.size(), n * 3) << r.output;
      for (std::size_t s = 0; s < n; ++s) {
        const float* x = &in[s * 7];
        const glm::dvec3 axis(x[0], x[1], x[2]), v(x[4], x[5], x[6]);
        const double a = x[3];
        const glm::dmat3 R = ref::rotateAxis<double>(axis, a);
        const glm::dvec3 want = std::string(which) == "sb_test_mv"   ? R * v
                                : std::string(which) == "sb_test_vm" ? v * R
                                                                     : (ref::rotateX<double>(a) * ref::rotateY<double>(a)) * v;
        for (int c = 0; c < 3; ++c)
          ASSERT_NEAR(got[s * 3 + static_cast<std::size_t>(c)], want[c], 2e-5 * (1 + glm::length(v)))
              << which << " " << stage_name(stage) << " sample " << s << " component " << c;
      }
    }
  }
}

// sb_quatSlerp negates q1 when dot(q0, q1) < 0. The HLSL kernel passes its own variable as q1 and
// poisons every output with NaN if that variable changed (hlsl_kernel.hpp).
TEST(HlslInParameters, AWrittenInParameterLeavesTheCallersVariableAlone) {
  Library lib = scan_library(kRoot);
  const Function* fn = nullptr;
  for (const Function* f : lib.functions())
    if (f->sig.key() == "sb_quatSlerp(vec4,vec4,float)") fn = f;
  ASSERT_NE(fn, nullptr);
  const std::string source = hlsl_of({"sb_quatSlerp"});
  const std::string sig = "float4 sb_quatSlerp(float4 q0, float4 q1, float t) {";  // the definition, not its use: line
  ASSERT_NE(source.find(sig), std::string::npos) << source;
  RunOptions o;
  o.glsl_root = kRoot;
  o.samples = 512;
  const Prepared p = prepare(*fn, lib, o);
  ASSERT_TRUE(p.error.empty()) << p.error;
  std::size_t flipped = 0;  // samples where the body writes q1
  for (std::size_t s = 0; s < p.inputs.count; ++s) {
    const float* x = &p.inputs.values[s * 9];
    flipped += x[0] * x[4] + x[1] * x[5] + x[2] * x[6] + x[3] * x[7] < 0;
  }
  ASSERT_GT(flipped, 10u);
  for (bool planted : {false, true}) {
    std::string text = source;
    if (planted) text.replace(text.find(sig), sig.size(), "float4 sb_quatSlerp(float4 q0, inout float4 q1, float t) {");
    for (Stage stage : {Stage::comp, Stage::frag}) {
      auto r = testing::in_child("llvmpipe", [&] {
        auto backend = open_backend("egl", "llvmpipe");
        auto ctx = backend->create(request_for(pp::Target::vk450, stage));
        Executor ex(*ctx, kRoot);
        const Executor::HlslSource src{text, "sb_quatSlerp", "5.0"};
        std::vector<float> gpu = ex.run_hlsl(*fn, lib.structs, src, stage, p.inputs.values, p.inputs.count);
        Result res;
        compare(p.layout, p.inputs, p.expected, gpu, res);
        std::size_t nan = 0;
        for (float v : gpu) nan += std::isnan(v);
        return std::string(res.pass() ? "pass " : "fail ") + std::to_string(nan / 4);  // 4 floats a sample
      });
      ASSERT_TRUE(r.ok) << r.output;
      if (!planted) {
        EXPECT_EQ(r.output, "pass 0") << stage_name(stage);
      } else {
        // The samples whose q1 the body negated are NaN (a dot product within rounding of 0 may go
        // either way on the GPU): the caller saw the write, and the check fails.
        ASSERT_EQ(r.output.rfind("fail ", 0), 0u) << r.output;
        const long nan = std::stol(r.output.substr(5));
        EXPECT_NEAR(static_cast<double>(nan), static_cast<double>(flipped), 4.0) << stage_name(stage);
      }
    }
  }
}

}  // namespace
}  // namespace shadebook::harness
