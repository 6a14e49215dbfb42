// tests/harness/kernel_test.cpp: reading signatures, structs and contracts from library text, and
// the shaders generated from them (no GL here).
#include "shadebook/harness/kernel.hpp"

#include <gtest/gtest.h>

#include "shadebook/harness/executor.hpp"
#include "shadebook/harness/generator.hpp"

namespace shadebook::harness {
namespace {

const char* const kFile = R"(/* shadebook/x/y.glsl: test.
 * targets:  gl110 gl330 es300
 * domain:   sb_attenuation: d [0, 1000]; kc [0, 10]; kl [0, 10]; kq [1e-3, 10]
 * domain:   sb_shade: light.position [-10, 10]; light.color [0, 1]; N unit
 * edges:    sb_attenuation: d = 0; kl = kc; kq = -kl
 * ops:      sb_attenuation: add 2, mul 2, div 1, max 1
 * ops:      sb_shade: dot 1, pow(8) 1, pow(light.power) 2
 * ops:      sb_lerp: mix 1
 * ops:      sb_split:
 * offdomain: sb_attenuation: all-zero coefficients give 1/SB_EPSILON
 * summary:  sb_attenuation: distance attenuation (3.1.1)
 * targets:  sb_shade: gl330 */
#ifndef X
#define X
struct sb_Light { vec3 position; vec4 color; float power, radius; };
float sb_attenuation(float d, float kc, float kl, float kq) {
    return 1.0 / max(kc + (kl + kq * d) * d, 1e-6); // { not a brace that counts
}
float sb_x_helper(float a) { return a; }
vec3 sb_lerp(vec3 a, vec3 b, float t) { return mix(a, b, t); }
vec2 sb_lerp(
    const in vec2 a,
    highp vec2 b,
    float t) { return mix(a, b, t); }
void sb_split(in mat3 m, out vec3 x, inout float y) { x = m[0]; y += 1.0; }
float sb_shade(sb_Light light, vec3 N) { return light.power * N.x; }
#endif
)";

TEST(Kernel, ReadsSignaturesOverloadsAndStructs) {
  LibraryFile f = parse_library_file(kFile, "shadebook/x/y.glsl");
  EXPECT_TRUE(f.errors.empty()) << f.errors.front();
  ASSERT_EQ(f.functions.size(), 5u);  // the private sb_x_helper is not public
  EXPECT_EQ(f.functions[0].sig.key(), "sb_attenuation(float,float,float,float)");
  EXPECT_EQ(f.functions[0].sig.line, 16);
  EXPECT_EQ(f.functions[1].sig.key(), "sb_lerp(vec3,vec3,float)");
  EXPECT_EQ(f.functions[2].sig.key(), "sb_lerp(vec2,vec2,float)");
  EXPECT_EQ(f.functions[3].sig.display(), "void sb_split(mat3 m, out vec3 x, inout float y)");
  ASSERT_EQ(f.structs.size(), 1u);
  ASSERT_EQ(f.structs[0].fields.size(), 4u);
  EXPECT_EQ(f.structs[0].fields[3].name, "radius");
  StructTable st{{"sb_Light", f.structs[0]}};
  Type light = f.functions[4].sig.params[0].type;
  EXPECT_EQ(flat_size(light, st), 3 + 4 + 1 + 1);
  std::vector<Leaf> ls;
  leaves(light, "light", 0, st, ls);
  ASSERT_EQ(ls.size(), 4u);
  EXPECT_EQ(ls[1].path, "light.color");
  EXPECT_EQ(ls[1].offset, 3);
}

TEST(Kernel, ReadsTheContract) {
  LibraryFile f = parse_library_file(kFile, "shadebook/x/y.glsl");
  const Contract& c = f.functions[0].contract;
  ASSERT_EQ(c.targets.size(), 3u);
  EXPECT_EQ(c.targets[2], pp::Target::es300);
  EXPECT_EQ(c.domain.at("d").hi, 1000);
  EXPECT_EQ(c.domain.at("kq").lo, 1e-3);
  ASSERT_EQ(c.edges.size(), 3u);
  EXPECT_EQ(c.edges[0].kind, Edge::Kind::constant);
  EXPECT_EQ(c.edges[1].kind, Edge::Kind::param);
  EXPECT_EQ(c.edges[1].other, "kc");
  EXPECT_EQ(c.edges[2].kind, Edge::Kind::negated);
  ASSERT_EQ(c.ops.size(), 4u);
  EXPECT_EQ(c.ops[2].name, "div");
  EXPECT_NE(c.offdomain.find("1/SB_EPSILON"), std::string::npos);
  EXPECT_EQ(c.summary, "distance attenuation (3.1.1)");
  EXPECT_EQ(f.functions[4].contract.summary, "");  // none given
  const Contract& s = f.functions[4].contract;
  ASSERT_EQ(s.targets.size(), 1u);  // its own targets line wins
  EXPECT_EQ(s.domain.at("N").kind, Spec::Kind::unit);
  EXPECT_EQ(s.ops[1].arg, "8");
  EXPECT_EQ(s.ops[2].arg, "light.power");
  EXPECT_EQ(s.ops[2].count, 2);
}

TEST(Kernel, BadContractLinesAreErrorsWithTheirLine) {
  LibraryFile f = parse_library_file(
      "/* targets: gl330 gl999\n * domain: sb_f: x [3, 1]\n * edges: sb_f: x 0\n * ops: sb_g: add 1 */\n"
      "float sb_f(float x) { return x; }\n",
      "a.glsl");
  ASSERT_EQ(f.errors.size(), 5u);
  EXPECT_EQ(f.errors[0], "a.glsl:1: error: unknown target 'gl999'; the targets are gl110 gl120 gl330 gl450 es100 es300 vk450");
  EXPECT_NE(f.errors[1].find("a.glsl:2: error: domain entry 'x [3, 1]'"), std::string::npos) << f.errors[1];
  EXPECT_NE(f.errors[2].find("a.glsl:3: error: edge 'x 0'"), std::string::npos) << f.errors[2];
  EXPECT_NE(f.errors[3].find("a.glsl:5: error: sb_f has no ops line"), std::string::npos) << f.errors[3];
  EXPECT_NE(f.errors[4].find("a.glsl:4: error: contract for 'sb_g', which the file does not define"), std::string::npos)
      << f.errors[4];
}

TEST(Kernel, SpecsParse) {
  EXPECT_EQ(parse_spec("[-1, 2.5]")->hi, 2.5);
  EXPECT_EQ(parse_spec("rigid")->kind, Spec::Kind::rigid);
  EXPECT_EQ(parse_spec("unitquat")->kind, Spec::Kind::unitquat);
  EXPECT_FALSE(parse_spec("[1]"));
  EXPECT_FALSE(parse_spec("positive"));
}

TEST(Generator, FeedsInputsFromATextureAndWritesEveryOutput) {
  LibraryFile f = parse_library_file(kFile, "shadebook/x/y.glsl");
  StructTable st{{"sb_Light", f.structs[0]}};
  const Function& split = f.functions[3];
  Layout l = layout_of(split.sig, st);
  EXPECT_EQ(l.in_floats, 9 + 1);  // m, y (x is out only)
  EXPECT_EQ(l.out_floats, 3 + 1);
  KernelText core = generate(split, st, pp::Target::gl330, Stage::frag, {}, 0);
  EXPECT_NE(core.wrapper.find("#include \"shadebook/x/y.glsl\""), std::string::npos);
  EXPECT_NE(core.wrapper.find("texelFetch(sb_harness_in"), std::string::npos);
  EXPECT_NE(core.wrapper.find("mat3 sb_harness_a_m = mat3(c0.x, c0.y, c0.z, c0.w, c1.x"), std::string::npos) << core.wrapper;
  EXPECT_NE(core.wrapper.find("float sb_harness_a_y = c2.y;"), std::string::npos) << core.wrapper;
  EXPECT_NE(core.wrapper.find("vec3 sb_harness_a_x;"), std::string::npos);
  EXPECT_EQ(core.wrapper.find("#version"), std::string::npos);  // the preprocessor writes it
  KernelText old = generate(split, st, pp::Target::gl110, Stage::frag, {}, 0);
  EXPECT_NE(old.wrapper.find("texture2D(sb_harness_in"), std::string::npos);
  EXPECT_NE(old.wrapper.find("gl_FragData[0] = r0;"), std::string::npos);
  EXPECT_EQ(old.other.rfind("#version 110", 0), 0u);

  // A struct argument is built with its constructor; a literal never appears as an input.
  KernelText shade = generate(f.functions[4], st, pp::Target::es300, Stage::frag, {}, 0);
  EXPECT_NE(shade.wrapper.find("sb_Light sb_harness_a_light = sb_Light(vec3(c0.x, c0.y, c0.z), vec4(c0.w, c1.x, c1.y, c1.z), c1.w, c2.x);"),
            std::string::npos)
      << shade.wrapper;
}

TEST(Generator, Es100WritesOneOutputPerPass) {
  LibraryFile f = parse_library_file("/* targets: es100 gl330 */\nmat4 sb_m(mat4 a) { return a; }\n", "m.glsl");
  Layout l = layout_of(f.functions[0].sig, {});
  EXPECT_EQ(passes(l, pp::Target::es100, Stage::frag), 4);
  EXPECT_EQ(passes(l, pp::Target::gl330, Stage::frag), 1);
  KernelText k = generate(f.functions[0], {}, pp::Target::es100, Stage::frag, {}, 2);
  EXPECT_EQ(k.first_chunk, 2);
  EXPECT_NE(k.wrapper.find("gl_FragData[0] = r2;"), std::string::npos) << k.wrapper;
}

TEST(Generator, OtherStagesAreNotSilentlyFragment) {
  LibraryFile f = parse_library_file("/* targets: gl120 gl330 gl450 es100 es300 vk450 */\nfloat sb_f(float a) { return a; }\n",
                                     "f.glsl");
  const Function& fn = f.functions[0];
  const std::string call = "float sb_harness_ret = sb_f(sb_harness_a_a);";  // the same call block everywhere
  // No compute stage before GLSL 4.30 / ES 3.10: an error, not a fragment kernel.
  EXPECT_THROW(generate(fn, {}, pp::Target::gl330, Stage::comp, {}, 0), std::runtime_error);
  EXPECT_THROW(generate(fn, {}, pp::Target::es100, Stage::comp, {}, 0), std::runtime_error);

  KernelText v = generate(fn, {}, pp::Target::gl450, Stage::vert, {}, 0);
  EXPECT_EQ(v.capture, Capture::transform_feedback);
  EXPECT_NE(v.wrapper.find("gl_VertexID"), std::string::npos) << v.wrapper;
  EXPECT_NE(v.wrapper.find(call), std::string::npos) << v.wrapper;
  ASSERT_EQ(v.captured.size(), 1u);
  EXPECT_EQ(v.captured[0], "sb_harness_out0");

  // Before GLSL 1.30: a point per sample, a vertex texture fetch, a varying to a render target.
  KernelText old = generate(fn, {}, pp::Target::gl120, Stage::vert, {}, 0);
  EXPECT_EQ(old.capture, Capture::render_targets);
  EXPECT_NE(old.wrapper.find("attribute vec2 sb_harness_texel;"), std::string::npos) << old.wrapper;
  EXPECT_NE(old.wrapper.find("texture2DLod(sb_harness_in"), std::string::npos) << old.wrapper;
  EXPECT_NE(old.wrapper.find("varying vec4 sb_harness_v0;"), std::string::npos) << old.wrapper;
  EXPECT_NE(old.wrapper.find("sb_harness_v0 = r0;"), std::string::npos) << old.wrapper;
  EXPECT_NE(old.wrapper.find(call), std::string::npos) << old.wrapper;
  EXPECT_NE(old.other.find("gl_FragData[0] = sb_harness_v0;"), std::string::npos) << old.other;
  EXPECT_EQ(old.wrapper.find("gl_VertexID"), std::string::npos) << old.wrapper;

  // The compute stage: storage buffers in and out, one invocation per sample.
  KernelText c = generate(fn, {}, pp::Target::es300, Stage::comp, {}, 0);
  EXPECT_EQ(c.capture, Capture::storage_buffer);
  EXPECT_TRUE(c.other.empty());
  EXPECT_NE(c.wrapper.find("layout(local_size_x = 64) in;"), std::string::npos) << c.wrapper;
  EXPECT_NE(c.wrapper.find("buffer sb_harness_in_block"), std::string::npos) << c.wrapper;
  EXPECT_NE(c.wrapper.find("gl_GlobalInvocationID.x"), std::string::npos) << c.wrapper;
  EXPECT_NE(c.wrapper.find(call), std::string::npos) << c.wrapper;
  EXPECT_NE(c.wrapper.find("precision highp float;"), std::string::npos) << c.wrapper;

  // vk450: SPIR-V for OpenGL, so every location and binding is explicit, in both shaders.
  KernelText s = generate(fn, {}, pp::Target::vk450, Stage::frag, {}, 0);
  EXPECT_TRUE(s.spirv);
  EXPECT_NE(s.wrapper.find("layout(binding = 0) uniform sampler2D sb_harness_in;"), std::string::npos) << s.wrapper;
  EXPECT_NE(s.other.find("layout(location = 0) in vec2 sb_harness_pos;"), std::string::npos) << s.other;
  KernelText sv = generate(fn, {}, pp::Target::vk450, Stage::vert, {}, 0);
  EXPECT_EQ(sv.capture, Capture::render_targets);  // SPIR-V's outputs have no names to capture by
  EXPECT_NE(sv.wrapper.find("layout(location = 0) flat out vec4 sb_harness_v0;"), std::string::npos) << sv.wrapper;
  EXPECT_NE(sv.other.find("layout(location = 0) flat in vec4 sb_harness_v0;"), std::string::npos) << sv.other;
  EXPECT_FALSE(generate(fn, {}, pp::Target::gl450, Stage::frag, {}, 0).spirv);
}

// Several functions in one kernel (plan_batches, generate(Batch)): each member reads its own
// input chunks and writes its own output chunks; consecutive functions share a kernel while their
// outputs fit one pass.
TEST(Generator, BatchesGiveEachFunctionItsOwnChunks) {
  LibraryFile f = parse_library_file(kFile, "shadebook/x/y.glsl");
  StructTable st{{"sb_Light", f.structs[0]}};
  std::vector<const Function*> fns;
  for (const auto& fn : f.functions) fns.push_back(&fn);  // attenuation, lerp x2, split, shade
  KernelLimits lim;
  lim.draw_buffers = 8;
  std::vector<Batch> b = plan_batches(fns, st, pp::Target::gl330, Stage::frag, {}, lim);
  ASSERT_EQ(b.size(), 1u);  // one output chunk each, 8 render targets
  ASSERT_EQ(b[0].members.size(), 5u);
  EXPECT_EQ(b[0].out_chunks, 5);
  EXPECT_EQ(b[0].outputs_per_pass, 8);
  EXPECT_EQ(passes(b[0], pp::Target::gl330, Stage::frag), 1);
  const Member& lerp = b[0].members[1];
  EXPECT_EQ(lerp.in_chunk, 1);  // after attenuation's one chunk
  EXPECT_EQ(lerp.out_chunk, 1);
  EXPECT_EQ(b[0].members[3].in_chunk, 1 + 2 + 2);  // lerp(vec3): 7 floats, lerp(vec2): 5
  KernelText k = generate(b[0], st, pp::Target::gl330, Stage::frag, {}, 0);
  EXPECT_EQ(k.chunks, 5);
  EXPECT_NE(k.wrapper.find("float sb_harness_ret = sb_attenuation(sb_harness_a_d, sb_harness_a_kc"), std::string::npos) << k.wrapper;
  EXPECT_NE(k.wrapper.find("vec3 sb_harness_a1_a = vec3(c1.x, c1.y, c1.z);"), std::string::npos) << k.wrapper;
  EXPECT_NE(k.wrapper.find("vec3 sb_harness_ret1 = sb_lerp(sb_harness_a1_a, sb_harness_a1_b, sb_harness_a1_t);"),
            std::string::npos) << k.wrapper;
  EXPECT_NE(k.wrapper.find("vec4 r1 = vec4(sb_harness_ret1.x"), std::string::npos) << k.wrapper;
  EXPECT_NE(k.wrapper.find("mat3 sb_harness_a3_m = mat3(c5.x"), std::string::npos) << k.wrapper;
  EXPECT_NE(k.wrapper.find("vec4 r3 = vec4(sb_harness_a3_x.x, sb_harness_a3_x.y, sb_harness_a3_x.z, sb_harness_a3_y);"),
            std::string::npos) << k.wrapper;
  EXPECT_NE(k.wrapper.find("layout(location = 4) out vec4 sb_harness_out4;"), std::string::npos) << k.wrapper;
  EXPECT_NE(k.wrapper.find("sb_harness_out4 = r4;"), std::string::npos) << k.wrapper;
  EXPECT_EQ(k.wrapper.find("#include \"shadebook/x/y.glsl\""), k.wrapper.rfind("#include \"shadebook/x/y.glsl\""));  // once

  // Four render targets: the outputs of one pass fill a kernel, the next function starts another.
  lim.draw_buffers = 4;
  b = plan_batches(fns, st, pp::Target::gl330, Stage::frag, {}, lim);
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(b[0].members.size(), 4u);
  ASSERT_EQ(b[1].members.size(), 1u);
  EXPECT_EQ(b[1].members[0].fn, fns[4]);
  EXPECT_EQ(generate(b[1], st, pp::Target::gl330, Stage::frag, {}, 0).wrapper,
            generate(*fns[4], st, pp::Target::gl330, Stage::frag, {}, 0).wrapper);
  // At most `members` functions a kernel.
  lim.members = 3;
  EXPECT_EQ(plan_batches(fns, st, pp::Target::gl330, Stage::frag, {}, lim).size(), 2u);
  lim.members = 16;
  // The compute stage's storage buffers hold any number of outputs.
  b = plan_batches(fns, st, pp::Target::es300, Stage::comp, {}, lim);
  ASSERT_EQ(b.size(), 1u);
  KernelText c = generate(b[0], st, pp::Target::es300, Stage::comp, {}, 0);
  EXPECT_NE(c.wrapper.find("sb_harness_out[sb_harness_s * 5u + 4u] = r4;"), std::string::npos) << c.wrapper;
  // The input texture's height bounds a batch's input chunks: 128 rows a chunk.
  lim.texture_rows = 128 * 4;
  for (const Batch& x : plan_batches(fns, st, pp::Target::gl330, Stage::frag, {}, lim)) EXPECT_LE(x.in_chunks, 4);
}

TEST(Generator, ABatchOfOneIsTheFunctionsOwnKernel) {
  LibraryFile f = parse_library_file(kFile, "shadebook/x/y.glsl");
  StructTable st{{"sb_Light", f.structs[0]}};
  KernelLimits lim;
  lim.draw_buffers = 8;
  for (pp::Target t : {pp::Target::gl110, pp::Target::gl330, pp::Target::es300})
    for (Stage s : {Stage::frag, Stage::vert}) {
      const Function& fn = f.functions[3];  // sb_split: an out and an inout parameter
      std::vector<Batch> b = plan_batches({&fn}, st, t, s, {}, lim);
      ASSERT_EQ(b.size(), 1u);
      KernelText one = generate(b[0], st, t, s, {}, 0), own = generate(fn, st, t, s, {}, 0);
      EXPECT_EQ(one.wrapper, own.wrapper) << pp::target_name(t) << " " << stage_name(s);
      EXPECT_EQ(one.other, own.other);
    }
}

// GLSL ES 1.00: in the fragment stage gl_FragData is the kernel's own (mediump) output, so a
// function writes one chunk per pass, alone; a vertex-stage batch's outputs leave through the
// harness's fragment shader, which GL_EXT_draw_buffers lets write several render targets.
TEST(Generator, Es100BatchesOnlyTheVertexStage) {
  LibraryFile f = parse_library_file(kFile, "shadebook/x/y.glsl");
  StructTable st{{"sb_Light", f.structs[0]}};
  std::vector<const Function*> fns;
  for (const auto& fn : f.functions) fns.push_back(&fn);
  KernelLimits lim;
  lim.draw_buffers = lim.es100_draw_buffers = 8;
  EXPECT_EQ(plan_batches(fns, st, pp::Target::es100, Stage::frag, {}, lim).size(), fns.size());
  std::vector<Batch> v = plan_batches(fns, st, pp::Target::es100, Stage::vert, {}, lim);
  ASSERT_EQ(v.size(), 1u);
  KernelText k = generate(v[0], st, pp::Target::es100, Stage::vert, {}, 0);
  EXPECT_EQ(k.wrapper.find("GL_EXT_draw_buffers"), std::string::npos) << k.wrapper;
  EXPECT_EQ(k.other.rfind("#version 100\n#extension GL_EXT_draw_buffers : require\n", 0), 0u) << k.other;
  EXPECT_NE(k.other.find("gl_FragData[4] = sb_harness_v4;"), std::string::npos) << k.other;
  lim.es100_draw_buffers = 1;  // a context without the extension
  EXPECT_EQ(plan_batches(fns, st, pp::Target::es100, Stage::vert, {}, lim).size(), fns.size());
}

}  // namespace
}  // namespace shadebook::harness

namespace shadebook::harness {
namespace {

TEST(ContextSupport, WhatAContextLacksIsNamedNotRun) {
  ContextInfo gl33{"egl", "surfaceless", "softpipe", "3.3 (Core Profile) Mesa 22.3.6", "3.30", "GL_ARB_gl_spirv_fake GL_X"};
  ContextInfo gl45{"egl", "surfaceless", "llvmpipe", "4.5 (Core Profile) Mesa 22.3.6", "4.50", "GL_A GL_ARB_gl_spirv GL_B"};
  ContextInfo es30{"egl", "surfaceless", "softpipe", "OpenGL ES 3.0 Mesa 22.3.6", "3.00", ""};
  ContextInfo es31{"egl", "surfaceless", "softpipe", "OpenGL ES 3.1 Mesa 22.3.6", "3.10", ""};
  EXPECT_NE(context_unsupported(gl33, pp::Target::gl330, Stage::comp).find("no compute shaders"), std::string::npos);
  EXPECT_EQ(context_unsupported(gl33, pp::Target::gl330, Stage::frag), "");
  EXPECT_EQ(context_unsupported(gl45, pp::Target::gl450, Stage::comp), "");
  EXPECT_NE(context_unsupported(es30, pp::Target::es300, Stage::comp).find("GLES 3.1"), std::string::npos);
  EXPECT_EQ(context_unsupported(es31, pp::Target::es300, Stage::comp), "");
  // GL_ARB_gl_spirv as a whole word only: a longer name that starts with it does not count.
  EXPECT_NE(context_unsupported(gl33, pp::Target::vk450, Stage::frag).find("GL_ARB_gl_spirv"), std::string::npos);
  EXPECT_EQ(context_unsupported(gl45, pp::Target::vk450, Stage::vert), "");
  EXPECT_TRUE(has_extension("GL_A GL_B", "GL_B"));
  EXPECT_FALSE(has_extension("GL_AB GL_BA", "GL_B"));
}

}  // namespace
}  // namespace shadebook::harness
