/* shadebook/hlsl/constructs.glsl: every construct the HLSL translation rewrites (a test library).
 * use:      float sb_mod(float x, float y)
 * requires: GLSL 4.50
 * targets:  gl450
 */
#ifndef SB_HLSL_CONSTRUCTS_GLSL
#define SB_HLSL_CONSTRUCTS_GLSL

#define SB_HALF 0.5
const float SB_SCALE = 2.0;

struct sb_Pair {
    vec3 a;
    highp float b;
};

float sb_mod(float x, float y) { return mod(x, y); }
float sb_atan2(float y, float x) { return atan(y, x); }
vec3 sb_builtins(vec3 v, float t) { return mix(v, vec3(1.0), t) * inversesqrt(t) + fract(v); }
vec4 sb_splat(float s) { return vec4(s) + vec4(SB_HALF) + vec4(s * 2.0); }
vec3 sb_truncate(vec4 v) { return vec3(v) + vec3(v * 2.0); }
mat3 sb_upperLeft(mat4 m) { return mat3(m); }
mat4 sb_extend(mat3 m) { return mat4(m); }
mat3 sb_diagonal(float s) { return mat3(s); }
sb_Pair sb_makePair(vec3 a, float b) { sb_Pair p = sb_Pair(a, b); return p; }
bool sb_same(vec3 a, vec3 b) { return a == b; }
bool sb_differ(mat2 a, mat2 b) { return a != b; }
bvec3 sb_less(vec3 a, vec3 b) { return lessThan(a, b); }
bool sb_anyGreater(vec3 a, vec3 b) { return any(greaterThanEqual(a, b)) && !all(equal(a, b)); }
vec2 sb_stpq(vec4 v) { return v.st + v.pq; }
void sb_outs(in vec3 a, out vec3 b, inout float c) { b = a; c += 1.0; }
float sb_writesIn(float x) { x = x * SB_SCALE; return x; }
vec3 sb_mulMV(mat3 m, vec3 v) { return m * v; }
vec3 sb_mulVM(vec3 v, mat3 m) { return v * m; }
mat3 sb_mulMM(mat3 a, mat3 b) { mat3 c = a; c *= b; return a * b + c; }
highp float sb_precision(lowp float x) { mediump float y = x; return y; }
int sb_loop(int n) { int s = 0; for (int i = 0; i < 8; ++i) { if (i < n) { s += i; } } return s; }

#endif
