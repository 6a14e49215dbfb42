/* shadebook/wgsl/constructs.glsl: every construct the WGSL translation rewrites (a test library).
 * use:      float sb_mod(float x, float y)
 * requires: GLSL 4.50
 * targets:  gl450
 */
#ifndef SB_WGSL_CONSTRUCTS_GLSL
#define SB_WGSL_CONSTRUCTS_GLSL

#define SB_HALF 0.5
#define SB_COUNT 3
#ifndef SB_SCALE_DEFAULT
#define SB_SCALE_DEFAULT 2.0
#endif
#ifdef VULKAN
#define SB_WHICH 1
#else
#define SB_WHICH 2
#endif
const float SB_SCALE = 2.0;

struct sb_Pair {
    vec3 a;
    highp float b;
};

float sb_mod(float x, float y) { return mod(x, y); }
vec3 sb_mod(vec3 x, float y) { return mod(x, y); }
float sb_atan2(float y, float x) { return atan(y, x); }
float sb_mixed(int i, float x) { return i * x + i + 1; }
void sb_outs(in vec3 a, out vec3 b, inout float c) { b = a; c += 1.0; }
float sb_callsOuts(float c) { vec3 b; sb_outs(vec3(1.0), b, c); return b.x + c; }
float sb_writesIn(float x) { x = x * SB_SCALE; return x; }
float sb_keepsCaller(float x) { float y = x; float z = sb_writesIn(y); return y + z; }
float sb_safeSide(float x) { return x > 0.0 ? sqrt(x) : 0.0; }
float sb_bothSafe(float x) { return x > 0.0 ? x * SB_HALF : -x; }
int sb_loop(int n) { int s = 0; for (int i = 0; i < SB_COUNT; ++i) { if (i < n) s += i; } return s; }
sb_Pair sb_makePair(vec3 a, float b) { sb_Pair p = sb_Pair(a, b); return p; }
bool sb_same(vec3 a, vec3 b) { return a == b; }
vec4 sb_setXyz(vec4 v, vec3 x) { v.xyz = x; return v; }
vec2 sb_stpq(vec4 v) { return v.st + v.pq; }
mat3 sb_upperLeft(mat4 m) { return mat3(m); }
float sb_which() { return float(SB_WHICH) * SB_SCALE_DEFAULT; }

#endif
