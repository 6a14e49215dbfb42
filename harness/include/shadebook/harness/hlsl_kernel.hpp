// shadebook/harness/hlsl_kernel.hpp: the HLSL kernels of `shadebook check --lang hlsl`.
//
// A function's HLSL cell runs its `shadebook export --lang hlsl` alone (tree-shaken, with its
// doc comments and banner-less), followed by a kernel wrapper written in HLSL: it reads the
// sample's input chunks from a structured buffer, builds the arguments, calls the function and
// writes the output chunks (SV_Target0..3 in the fragment stage, a structured buffer in the
// compute stage). glslang's HLSL front end compiles it to SPIR-V (for Vulkan, its only client for
// HLSL); compile::spirv_for_opengl_from_hlsl makes that module what GL_ARB_gl_spirv accepts, and
// the executor runs it on llvmpipe in a GL 4.5 context beside a GLSL vertex shader (SPIR-V too: a
// program is SPIR-V throughout or not at all).
//
// After the call the wrapper compares every `in` argument's variable with the value it was built
// from: HLSL's `in` parameters are copies as GLSL's are, so a variable the caller passed never
// changes. If one did (a translation that made a written `in` parameter `inout`), every output of
// the sample is NaN, which the oracle reports as a failure.
#pragma once

#include <string>

#include "shadebook/harness/generator.hpp"

namespace shadebook::harness {

// A function's HLSL cell: `source`, its `shadebook export --lang hlsl` text, in which it is called
// `function`, written for shader model `model` (the cell's target is hlsl_target(model)).
struct HlslSource {
  std::string source;
  std::string function;
  std::string model;
};

// `source`: the function's HLSL export; `function`: its name there.
KernelText generate_hlsl(const Function& fn, const StructTable& structs, const std::string& source,
                         const std::string& function, Stage stage, const Grid& grid, int pass);

// Whether the HLSL kernels have this stage ("" if so): the fragment and compute stages.
std::string hlsl_stage_unsupported(Stage s);

// The HLSL spelling of a harness type (float3, float3x3, a struct's name).
std::string hlsl_type(const Type& t);

}  // namespace shadebook::harness
