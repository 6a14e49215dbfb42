// shadebook/export/wgsl.hpp: the WGSL language of `shadebook export --lang wgsl`.
//
// WGSL is a Backend of the export core (export.hpp) like GLSL and HLSL: the same selection (roots,
// tree-shaking, --prefix, banner, --guard, --emit cpp), written by the translator's WGSL writer
// over the typed tree of the library's GLSL (tools/export/src/translate.hpp), so names, doc
// comments and the layout stay as the library has them (docs/wgsl.md has the whole table):
//
//   float vec3 ivec2 mat3    f32 vec3f vec2i mat3x3f; T x[N] -> x: array<T, N>
//   vec3 f(float x) { }      fn f(x: f32) -> vec3f { }; a prototype: nothing (WGSL needs none)
//   float y = e;             let y: f32 = e; (var where y is written again, or has no initializer)
//   out / inout T p          p: ptr<function, T>, *p in the body, &x at the call sites
//   a written in parameter   x_in: T, copied first thing into var x = x_in
//   overloads                one name each (WGSL has none): wgsl::overload_name
//   #define X 1.0            const X: f32 = 1.0; #if / #ifdef decided at export, with -D
//   c ? a : b                select(b, a, c) where both sides are safe to evaluate, else an if
//   mod(x, y)                x - y * floor(x / y) (WGSL's % truncates); atan(y, x) -> atan2
//   int / float mixes        written out: f32(i), 2.0 for a literal 2 where GLSL converts it
//   inversesqrt, faceforward inverseSqrt, faceForward; lessThan(a, b) -> (a < b); a == b (vectors) -> all(a == b)
//   if (c) s;                if (c) { s; } (WGSL's bodies are blocks); ++i -> i++
// A construct WGSL has no form for (an interface block, isnan, a do-while, an unsafe ?: inside an
// expression, a function-like macro) is an error naming the function and the construct.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace shadebook::exporter::wgsl {

// Whether `name` is a WGSL keyword, reserved word, predeclared type or built-in function (a name
// the exported code must not declare: a module-scope one would take the built-in's calls).
bool reserved(std::string_view name);

// The WGSL name of one overload of `name` among `overloads` (each: the GLSL return type and the
// parameter count of one overload, itself included): the name itself when it has no other
// overload; else the name and its return type's size as lygia names them (nothing for float, 2 3 4
// for vec2 vec3 vec4, 3x3 for mat3, i for int, 3i for ivec3, ...) when that tells the overloads
// apart; else the name, '_' and its parameter count when that does; else both.
struct Overload {
  std::string return_type;  // GLSL: "vec3"
  std::size_t params = 0;
};
std::string overload_name(const std::string& name, const Overload& self, const std::vector<Overload>& overloads);

}  // namespace shadebook::exporter::wgsl
