/* shadebook/common/constants.glsl: the constants every other file shares.
 * requires: GLSL 1.10 / ES 1.00 and later
 * targets:  gl110 gl120 gl330 gl450 es100 es300 vk450
 * ref:      IEEE 754 binary32; ESSL 1.00 §4.5.2 (highp range at least 2^-62 .. 2^62)
 */
#ifndef SB_PI
#define SB_PI      3.14159265358979323846
#endif

/* shadebook/interpolation/lerp.glsl: linear interpolation in the notes' form (1 - t) a + t b.
 * use:      float sb_lerp(float a, float b, float t)
 * use:      vec2 sb_lerp(vec2 a, vec2 b, float t)
 * use:      vec3 sb_lerp(vec3 a, vec3 b, float t)
 * use:      vec4 sb_lerp(vec4 a, vec4 b, float t)
 * requires: GLSL 1.10 / ES 1.00 and later
 * targets:  gl110 gl120 gl330 gl450 es100 es300 vk450
 * ref:      the notes §2.1 (2.1.1)
 * domain:   sb_lerp: a [-100, 100]; b [-100, 100]; t [0, 1]
 * edges:    sb_lerp: t = 0; b = a
 * offdomain: sb_lerp: t outside [0, 1] extrapolates along the line (finite)
 */
#ifndef SHADEBOOK_sb_lerp_float_float_float
#define SHADEBOOK_sb_lerp_float_float_float
float sb_lerp(float a, float b, float t) {
    return (1.0 - t) * a + t * b; // (2.1.1) as written: exact at t = 0 and t = 1, unlike a + t (b - a)
}
#endif

#ifndef SHADEBOOK_sb_lerp_vec2_vec2_float
#define SHADEBOOK_sb_lerp_vec2_vec2_float
vec2 sb_lerp(vec2 a, vec2 b, float t) {
    return (1.0 - t) * a + t * b; // (2.1.1) as written: exact at t = 0 and t = 1, unlike a + t (b - a)
}
#endif

#ifndef SHADEBOOK_sb_lerp_vec3_vec3_float
#define SHADEBOOK_sb_lerp_vec3_vec3_float
vec3 sb_lerp(vec3 a, vec3 b, float t) {
    return (1.0 - t) * a + t * b; // (2.1.1) as written: exact at t = 0 and t = 1, unlike a + t (b - a)
}
#endif

#ifndef SHADEBOOK_sb_lerp_vec4_vec4_float
#define SHADEBOOK_sb_lerp_vec4_vec4_float
vec4 sb_lerp(vec4 a, vec4 b, float t) {
    return (1.0 - t) * a + t * b; // (2.1.1) as written: exact at t = 0 and t = 1, unlike a + t (b - a)
}
#endif

/* shadebook/interpolation/cosine.glsl: cosine interpolation, a lerp eased at both ends.
 * use:      float sb_cosineInterp(float a, float b, float t)
 * use:      vec2 sb_cosineInterp(vec2 a, vec2 b, float t)
 * use:      vec3 sb_cosineInterp(vec3 a, vec3 b, float t)
 * use:      vec4 sb_cosineInterp(vec4 a, vec4 b, float t)
 * requires: GLSL 1.10 / ES 1.00 and later
 * targets:  gl110 gl120 gl330 gl450 es100 es300 vk450
 * ref:      the notes §2.2 (2.2.1); Bourke, Interpolation methods (1999)
 * domain:   sb_cosineInterp: a [-100, 100]; b [-100, 100]; t [0, 1]
 * edges:    sb_cosineInterp: t = 0; b = a
 * offdomain: sb_cosineInterp: t outside [0, 1] oscillates between a and b (periodic, finite)
 */
#ifndef SHADEBOOK_sb_cosineInterp_weight_float
#define SHADEBOOK_sb_cosineInterp_weight_float
// (2.2.1): t' = (1 - cos(pi t)) / 2 replaces t in (2.1.1); flat tangents at both ends.
float sb_cosineInterp_weight(float t) {
    return 0.5 * (1.0 - cos(SB_PI * t));
}
#endif

#ifndef SHADEBOOK_sb_cosineInterp_float_float_float
#define SHADEBOOK_sb_cosineInterp_float_float_float
float sb_cosineInterp(float a, float b, float t) {
    return sb_lerp(a, b, sb_cosineInterp_weight(t));
}
#endif

#ifndef SHADEBOOK_sb_cosineInterp_vec2_vec2_float
#define SHADEBOOK_sb_cosineInterp_vec2_vec2_float
vec2 sb_cosineInterp(vec2 a, vec2 b, float t) {
    return sb_lerp(a, b, sb_cosineInterp_weight(t));
}
#endif

#ifndef SHADEBOOK_sb_cosineInterp_vec3_vec3_float
#define SHADEBOOK_sb_cosineInterp_vec3_vec3_float
vec3 sb_cosineInterp(vec3 a, vec3 b, float t) {
    return sb_lerp(a, b, sb_cosineInterp_weight(t));
}
#endif

#ifndef SHADEBOOK_sb_cosineInterp_vec4_vec4_float
#define SHADEBOOK_sb_cosineInterp_vec4_vec4_float
vec4 sb_cosineInterp(vec4 a, vec4 b, float t) {
    return sb_lerp(a, b, sb_cosineInterp_weight(t));
}
#endif
