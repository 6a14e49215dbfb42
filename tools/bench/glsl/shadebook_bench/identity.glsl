/* shadebook_bench/identity.glsl: a pass-through kernel, for shadebook bench check only.
 * use:      vec4 sb_benchIdentity(vec4 x)
 * targets:  gl330 gl450 es300
 * domain:   sb_benchIdentity: x [-1, 1]
 * ops:      sb_benchIdentity: mul 0
 */
#ifndef SB_BENCH_IDENTITY_GLSL
#define SB_BENCH_IDENTITY_GLSL
vec4 sb_benchIdentity(vec4 x) { return x; }
#endif
