// shadebook/harness/generator.hpp: the test shader for one function, target, stage and pass.
//
// Inputs come from one RGBA32F texture, never literals (compilers fold them): a function's inputs
// flatten to floats, four to a chunk; chunk c of the sample at (x, y) is texel (x, y*N + c) of a
// kernel reading N chunks a sample (a sample's chunks on adjacent rows: a driver's texture tiles
// hold them together).
// Outputs flatten the same way to RGBA32F render targets, up to `max_outputs` chunks per pass
// (several passes when the target has fewer draw buffers than the function has output chunks).
//
// The part every stage shares is call_block(): it reads chunks c0..cN, builds the arguments,
// calls the function and packs the results into vec4s r0..rM. A stage is a wrapper around it,
// another fetch and store:
//   frag                   texel fetch at gl_FragCoord -> RGBA32F render targets
//   vert, GLSL >= 1.30/ES 3.00  texelFetch at gl_VertexID -> transform feedback
//   vert, older and SPIR-V attributes of one point per sample -> varyings -> render targets
//   comp                   storage buffer -> storage buffer (GLSL 4.30 / ES 3.10; es300's kernel
//                          is compiled as ES 3.10, whose language is a superset)
// vk450 kernels are the same text with every location and binding explicit, compiled by glslang
// to SPIR-V for OpenGL (GL_ARB_gl_spirv) and, unchanged, for Vulkan (the vulkan engine).
//
// A Dialect is what the kernel's compiler takes beyond the target's GLSL: WebGL 1 has
// WEBGL_draw_buffers, so its es100 kernels write four render targets per pass through
// GL_EXT_draw_buffers where OpenGL ES 2.0's gl_FragData[0] writes one; every other kernel is the
// same text for every engine that runs its target.
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "shadebook/harness/kernel.hpp"
#include "shadebook/preprocess/preprocess.hpp"

namespace shadebook::harness {

enum class Stage { frag, vert, comp };

std::string_view stage_name(Stage s);                 // "frag"
std::optional<Stage> parse_stage(std::string_view s);  // "frag" -> Stage::frag

// How one function's values lie in the input texture and the outputs.
struct Layout {
  std::vector<Leaf> inputs;   // every in/inout leaf, in parameter order, offsets into the input floats
  std::vector<Leaf> outputs;  // the return value's leaves ("return", "return.x"), then out/inout parameters
  int in_floats = 0;
  int out_floats = 0;
  int in_chunks() const { return (in_floats + 3) / 4; }
  int out_chunks() const { return (out_floats + 3) / 4; }
};

// Throws std::runtime_error for a type the harness cannot flatten (an unknown struct).
Layout layout_of(const Signature& sig, const StructTable& structs);

// The float expressions, one per float of layout_of's order, that flatten a value `e` of type t
// (ints converted, bools 1 or 0), appended to `out`, in a kernel language's spelling: "glsl",
// "hlsl" (float literals with an f), "wgsl" (f32(), select()). Throws like layout_of.
void flatten_value(const Type& t, const std::string& e, const StructTable& structs, std::vector<std::string>& out,
                   std::string_view language = "glsl");

// The other way, for the kernels of another language (hlsl_kernel.hpp, wgsl_kernel.hpp), whose
// inputs are float4 / vec4f chunks c0, c1, ...: statements that give `var` (declared already) the
// value of type t from input floats k.. (ints and bools converted; structs field by field), in
// `language`'s spelling ("hlsl", "wgsl"); `type_name` spells t's vectors and matrices.
void build_value(const Type& t, const std::string& var, int& k, const StructTable& structs, std::string_view language,
                 std::string (*type_name)(const Type&), std::string& out);

enum class Dialect { gl, webgl };
std::string_view dialect_name(Dialect d);  // "gl", "webgl"

// What a stage can write per pass on a target (draw buffers; 1 for es100's gl_FragData[0], 4
// with WebGL's draw buffers).
int max_outputs(pp::Target t, Stage s, Dialect d = Dialect::gl);

// Where a kernel's results go.
enum class Capture { render_targets, transform_feedback, storage_buffer };
enum class VertexCapture { transform_feedback, varying };
VertexCapture vertex_capture(pp::Target t);
bool has_compute(pp::Target t);  // the target's GLSL has a compute stage (gl450, es300 as ES 3.10, vk450)
constexpr int kComputeGroup = 64;  // local_size_x of compute kernels

struct KernelText {
  std::string wrapper;   // the text that #includes the library file; flattened by the preprocessor
  std::string other;     // the other stage's shader, complete (#version included); empty for compute
  Capture capture = Capture::render_targets;
  bool spirv = false;    // vk450: both shaders go through glslang to SPIR-V for OpenGL
  bool hlsl = false;     // the kernel is HLSL (hlsl_kernel.hpp): glslang's HLSL front end, inputs in a buffer
  std::vector<std::string> attributes;  // vertex attributes, bound to locations 0, 1, ...
  std::vector<std::string> captured;  // vertex stage: the varyings transform feedback captures, in order
  int first_chunk = 0;   // output chunks [first_chunk, first_chunk + chunks) are written by this pass
  int chunks = 0;
  // The #version line the kernel needs when it is not its target's ("#version 310 es": es300's
  // compute kernels, since ES 3.00 has no compute stage and ES 3.10's language is a superset).
  std::string version;
  Dialect dialect = Dialect::gl;
};

// Where a kernel's library code comes from, when not from #include-ing the function's file: the
// text of its `shadebook export` (alone, tree-shaken, renamed), which the wrapper holds instead,
// and the names it calls under there (`shadebook check --export`).
struct KernelSource {
  std::string text;                           // the export, without #version (the wrapper's preprocessing writes it)
  std::string function;                       // the function's name in it ("xp_blinnPhong")
  std::map<std::string, std::string> types;   // struct names that changed ("sb_Light" -> "xp_Light")
  std::string error;                          // why there is no export (the kernel is then an error)
};
// By function file + "|" + signature key + "|" + target name.
using KernelSources = std::map<std::string, KernelSource>;
std::string kernel_source_key(const Function& fn, pp::Target target);
// The export standing for `fn`'s file in `sources` (null when `sources` is: #include the file).
// Throws CompileError when the export is missing or failed, naming the function and target.
const KernelSource* find_kernel_source(const KernelSources* sources, const Function& fn, pp::Target target);

struct Grid {
  int width = 128;   // samples per row
  int height = 128;  // rows
};

// `src`: the library code from an export instead of the function's file (null: #include it).
KernelText generate(const Function& fn, const StructTable& structs, pp::Target target, Stage stage,
                    const Grid& grid, int pass, Dialect dialect = Dialect::gl, const KernelSource* src = nullptr);

// Several functions in one kernel, so that a driver compiles one program for them, not one each
// (llvmpipe's cost per program is mostly fixed: its vertex and fragment pipelines around the
// shader). Member m's input chunks follow member m-1's in the input texture or buffer (chunk c
// of member m is chunk in_chunk + c of the batch), and so do its outputs; every member has its
// own arguments and call, and one draw or dispatch computes them all. One member is exactly
// generate(fn, ...) above.
struct Member {
  const Function* fn = nullptr;
  Layout layout;
  int in_chunk = 0;   // its first input chunk in the batch
  int out_chunk = 0;  // its first output chunk in the batch
};
struct Batch {
  std::vector<Member> members;
  int in_chunks = 0;        // over every member
  int out_chunks = 0;
  int outputs_per_pass = 1; // render targets (or varyings) a pass writes: max_outputs, or the context's
};

// What one kernel may hold on a context (the executor reads them from GL).
struct KernelLimits {
  int draw_buffers = 4;          // GL_MAX_DRAW_BUFFERS
  int es100_draw_buffers = 1;    // GLSL ES 1.00: gl_FragData[0] only, unless GL_EXT_draw_buffers
  int feedback_chunks = 16;      // GL_MAX_TRANSFORM_FEEDBACK_INTERLEAVED_COMPONENTS / 4
  int vertex_outputs = 15;       // vec4 outputs of a vertex shader besides gl_Position
  int texture_rows = 4096;       // GL_MAX_TEXTURE_SIZE: the input texture is grid height x in_chunks rows
  int members = 16;              // functions per kernel: bounds its size, and what a failing one costs
};

// One batch of one function (what generate(fn, ...) runs). Throws like layout_of.
Batch single(const Function& fn, const StructTable& structs, pp::Target target, Stage stage, Dialect dialect = Dialect::gl);

// The functions, in order, into batches a kernel of this target and stage can hold on a context
// with these limits: consecutive functions share a batch while its outputs fit one pass (the
// storage buffers of the compute stage have no such limit) and its inputs fit the texture. A
// function that needs more than one pass, or whose layout cannot be made, is a batch of its own.
std::vector<Batch> plan_batches(const std::vector<const Function*>& fns, const StructTable& structs, pp::Target target,
                                Stage stage, const Grid& grid, const KernelLimits& limits);

// `src`: one function's export (a batch of one only: see Executor::run_all).
KernelText generate(const Batch& batch, const StructTable& structs, pp::Target target, Stage stage, const Grid& grid,
                    int pass, Dialect dialect = Dialect::gl, const KernelSource* src = nullptr);
int passes(const Batch& b, pp::Target t, Stage s);

// Whether the generator has this stage for this target ("" if so, else why not).
std::string stage_unsupported(pp::Target t, Stage s);

// Passes needed to write every output chunk.
int passes(const Layout& l, pp::Target t, Stage s, Dialect d = Dialect::gl);

// The shared body: argument construction from c0..c{in_chunks-1}, the call, the results in
// vec4 r0..r{out_chunks-1}. Exposed for tests and for the other stages.
std::string call_block(const Function& fn, const StructTable& structs, const Layout& l, const KernelSource* src = nullptr);
// The same for member `m` of a batch: its chunks c<in_chunk>.., its results r<out_chunk>.., its
// variables named apart from the other members' (member 0's as call_block's).
std::string call_block(const Member& member, int m, const StructTable& structs, const KernelSource* src = nullptr);

}  // namespace shadebook::harness
