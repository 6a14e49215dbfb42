// shadebook/export/hlsl.hpp: the HLSL language of `shadebook export --lang hlsl`.
//
// HLSL is a Backend of the export core (export.hpp) like GLSL: the same selection (roots,
// tree-shaking, --prefix, banner, --guard, --emit cpp), rendered by a translator of shadebook's
// own that reads the GLSL text of every exported declaration with a typed parser (types of
// parameters, locals, struct fields, macros and built-in results) and rewrites only what HLSL
// spells differently, so names, comments, macros and the layout stay as the library has them:
//
//   vec3, mat3, ivec2        float3, float3x3, int2 (a GLSL matCxR is HLSL floatCxR: every GLSL
//                            column is an HLSL row, so m[i] is the same vector in both)
//   M * v, v * M, M * N      mul(v, M), mul(M, v), mul(N, M) (the same convention)
//   vec3(s), vec3(v4)        float3(s, s, s) or (float3)e; v4.xyz
//   mat3(s), mat3(m4)        the diagonal written out; (float3x3)m4
//   inversesqrt fract mix    rsqrt frac lerp; atan(y, x) -> atan2; mod(x, y) -> x - y * floor(x / y)
//   a == b (vectors)         all(a == b); lessThan(a, b) -> (a < b) and the rest of the family
//   1.0, const globals       1.0f, static const; precision qualifiers and statements dropped
//   .stpq                    .xyzw; in, out and inout kept as written
// A construct HLSL has no form for (an interface block, a GLSL-only macro in a conditional, a
// built-in without an HLSL intrinsic) is an error naming the function and the construct.
//
// Shader models (--shader-model): the text is for HLSL as both compilers read it; the model
// decides which rules it is checked against. 5.0 (FXC, HLSL before 2021): `&&`, `||` and `?:`
// evaluate every operand, so an operand with a side effect is an error. 6.0 (DXC, HLSL 2021):
// they short-circuit as in GLSL. Neither model's 16-bit or 64-bit types are used.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace shadebook::exporter::hlsl {

// "5.0", "6.0": the shader models export offers.
const std::vector<std::string>& shader_models();
// Whether `name` is an HLSL keyword, reserved word or intrinsic function (a name the exported
// code must not declare).
bool reserved(std::string_view name);

}  // namespace shadebook::exporter::hlsl
