// shadebook/harness/wgsl_kernel.hpp: the WGSL kernels of `shadebook check --lang wgsl`.
//
// A function's WGSL cell runs its `shadebook export --lang wgsl` alone (tree-shaken, banner-less),
// followed by a kernel wrapper written in WGSL: sample s's input chunks are elements s * IN .. of a
// read-only storage buffer of vec4f (binding 0), the wrapper builds the arguments (an out or inout
// parameter is a `var` passed as `&var`: WGSL's ptr<function, T>), calls the function and writes
// the output chunks to elements s * OUT .. of a read_write storage buffer (binding 1). Binding 2 is
// a uniform of the sample count and the grid's width. The compute stage runs one invocation per
// sample (workgroup_size 64); the fragment stage one fragment per sample over a triangle that
// covers the grid's rows, writing the same storage buffer (WebGPU lets fragment shaders write
// storage buffers, so no colour attachment limits a pass: 32 bytes by default, two rgba32float).
// The entry point is `sb_harness_main`; the vertex shader of the fragment stage is the engine's.
#pragma once

#include <string>

#include "shadebook/harness/engine.hpp"
#include "shadebook/harness/generator.hpp"

namespace shadebook::harness {

// `source`: the function's WGSL export; `function`: its name there.
KernelText generate_wgsl(const Function& fn, const StructTable& structs, const std::string& source,
                         const std::string& function, Stage stage);

// Whether the WGSL kernels have this stage ("" if so): the compute and fragment stages (WebGPU's
// vertex shaders may not write storage buffers).
std::string wgsl_stage_unsupported(Stage s);

// The WGSL spelling of a harness type (f32, vec3f, vec3<bool>, mat3x3f, a struct's name).
std::string wgsl_type(const Type& t);

// The line of `kernel` (1-based) where the export ends: a message on a later line is about the
// harness's wrapper, an earlier one about the export.
int wgsl_export_lines(const KernelText& kernel);

}  // namespace shadebook::harness
