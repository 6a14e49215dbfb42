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
