/* shadebook/common/constants.glsl: the constants every other file shares.
 * requires: GLSL 1.10 / ES 1.00 and later
 * targets:  gl110 gl120 gl330 gl450 es100 es300 vk450
 * ref:      IEEE 754 binary32; ESSL 1.00 §4.5.2 (highp range at least 2^-62 .. 2^62)
 */
#ifndef SB_EPSILON
// Smallest denominator, length or distance treated as non-zero: 1e-6 is about 8 float ULPs of 1,
// so a value below it is rounding noise for unit-scale inputs (attenuation, lengths, det).
#define SB_EPSILON 1.0e-6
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

/* shadebook/interpolation/bilinear.glsl: bilinear interpolation on the unit square and on a rectangle.
 * use:      float sb_bilinear(float q00, float q10, float q01, float q11, vec2 t)
 * use:      vec2 sb_bilinear(vec2 q00, vec2 q10, vec2 q01, vec2 q11, vec2 t)
 * use:      vec3 sb_bilinear(vec3 q00, vec3 q10, vec3 q01, vec3 q11, vec2 t)
 * use:      vec4 sb_bilinear(vec4 q00, vec4 q10, vec4 q01, vec4 q11, vec2 t)
 * use:      float sb_bilinear(vec2 p, vec2 p0, vec2 p1, float q00, float q10, float q01, float q11)
 * use:      vec2 sb_bilinear(vec2 p, vec2 p0, vec2 p1, vec2 q00, vec2 q10, vec2 q01, vec2 q11)
 * use:      vec3 sb_bilinear(vec2 p, vec2 p0, vec2 p1, vec3 q00, vec3 q10, vec3 q01, vec3 q11)
 * use:      vec4 sb_bilinear(vec2 p, vec2 p0, vec2 p1, vec4 q00, vec4 q10, vec4 q01, vec4 q11)
 * requires: GLSL 1.10 / ES 1.00 and later
 * targets:  gl110 gl120 gl330 gl450 es100 es300 vk450
 * ref:      the notes §2.1.1 (2.1.2) to (2.1.5)
 * domain:   sb_bilinear: q00 [-100, 100]; q10 [-100, 100]; q01 [-100, 100]; q11 [-100, 100]; t [0, 1]; p [-1, 1]; p0 [-10, -1]; p1 [1, 10]
 * edges:    sb_bilinear: t = 0; q10 = q00; p = p0; p = p1
 * offdomain: sb_bilinear: p outside the rectangle (or t outside [0, 1]) extrapolates; a rectangle side shorter than SB_EPSILON uses coordinate 0 along it (finite)
 */
#ifndef SHADEBOOK_sb_bilinear_unitCoords_vec2_vec2_vec2
#define SHADEBOOK_sb_bilinear_unitCoords_vec2_vec2_vec2
// Position in a rectangle to unit-square coordinates; a side shorter than SB_EPSILON counts as
// degenerate and takes coordinate 0 there (the q00/q01 side), instead of dividing by zero.
vec2 sb_bilinear_unitCoords(vec2 p, vec2 p0, vec2 p1) {
    vec2 d = p1 - p0;
    return vec2(abs(d.x) > SB_EPSILON ? (p.x - p0.x) / d.x : 0.0,
                abs(d.y) > SB_EPSILON ? (p.y - p0.y) / d.y : 0.0);
}
#endif

#ifndef SHADEBOOK_sb_bilinear_float_float_float_float_vec2
#define SHADEBOOK_sb_bilinear_float_float_float_float_vec2
// Unit square: q00 at t = (0, 0), q10 at (1, 0), q01 at (0, 1), q11 at (1, 1); x first (2.1.2, 2.1.3), then y (2.1.4).
float sb_bilinear(float q00, float q10, float q01, float q11, vec2 t) {
    return sb_lerp(sb_lerp(q00, q10, t.x), sb_lerp(q01, q11, t.x), t.y);
}
#endif

#ifndef SHADEBOOK_sb_bilinear_vec2_vec2_vec2_float_float_float_float
#define SHADEBOOK_sb_bilinear_vec2_vec2_vec2_float_float_float_float
// Rectangle with corners p0 = (x0, y0) and p1 = (x1, y1): (2.1.5), evaluated as the unit-square form.
float sb_bilinear(vec2 p, vec2 p0, vec2 p1, float q00, float q10, float q01, float q11) {
    return sb_bilinear(q00, q10, q01, q11, sb_bilinear_unitCoords(p, p0, p1));
}
#endif

#ifndef SHADEBOOK_sb_bilinear_vec2_vec2_vec2_vec2_vec2
#define SHADEBOOK_sb_bilinear_vec2_vec2_vec2_vec2_vec2
// Unit square: q00 at t = (0, 0), q10 at (1, 0), q01 at (0, 1), q11 at (1, 1); x first (2.1.2, 2.1.3), then y (2.1.4).
vec2 sb_bilinear(vec2 q00, vec2 q10, vec2 q01, vec2 q11, vec2 t) {
    return sb_lerp(sb_lerp(q00, q10, t.x), sb_lerp(q01, q11, t.x), t.y);
}
#endif

#ifndef SHADEBOOK_sb_bilinear_vec2_vec2_vec2_vec2_vec2_vec2_vec2
#define SHADEBOOK_sb_bilinear_vec2_vec2_vec2_vec2_vec2_vec2_vec2
// Rectangle with corners p0 = (x0, y0) and p1 = (x1, y1): (2.1.5), evaluated as the unit-square form.
vec2 sb_bilinear(vec2 p, vec2 p0, vec2 p1, vec2 q00, vec2 q10, vec2 q01, vec2 q11) {
    return sb_bilinear(q00, q10, q01, q11, sb_bilinear_unitCoords(p, p0, p1));
}
#endif

#ifndef SHADEBOOK_sb_bilinear_vec3_vec3_vec3_vec3_vec2
#define SHADEBOOK_sb_bilinear_vec3_vec3_vec3_vec3_vec2
// Unit square: q00 at t = (0, 0), q10 at (1, 0), q01 at (0, 1), q11 at (1, 1); x first (2.1.2, 2.1.3), then y (2.1.4).
vec3 sb_bilinear(vec3 q00, vec3 q10, vec3 q01, vec3 q11, vec2 t) {
    return sb_lerp(sb_lerp(q00, q10, t.x), sb_lerp(q01, q11, t.x), t.y);
}
#endif

#ifndef SHADEBOOK_sb_bilinear_vec2_vec2_vec2_vec3_vec3_vec3_vec3
#define SHADEBOOK_sb_bilinear_vec2_vec2_vec2_vec3_vec3_vec3_vec3
// Rectangle with corners p0 = (x0, y0) and p1 = (x1, y1): (2.1.5), evaluated as the unit-square form.
vec3 sb_bilinear(vec2 p, vec2 p0, vec2 p1, vec3 q00, vec3 q10, vec3 q01, vec3 q11) {
    return sb_bilinear(q00, q10, q01, q11, sb_bilinear_unitCoords(p, p0, p1));
}
#endif

#ifndef SHADEBOOK_sb_bilinear_vec4_vec4_vec4_vec4_vec2
#define SHADEBOOK_sb_bilinear_vec4_vec4_vec4_vec4_vec2
// Unit square: q00 at t = (0, 0), q10 at (1, 0), q01 at (0, 1), q11 at (1, 1); x first (2.1.2, 2.1.3), then y (2.1.4).
vec4 sb_bilinear(vec4 q00, vec4 q10, vec4 q01, vec4 q11, vec2 t) {
    return sb_lerp(sb_lerp(q00, q10, t.x), sb_lerp(q01, q11, t.x), t.y);
}
#endif

#ifndef SHADEBOOK_sb_bilinear_vec2_vec2_vec2_vec4_vec4_vec4_vec4
#define SHADEBOOK_sb_bilinear_vec2_vec2_vec2_vec4_vec4_vec4_vec4
// Rectangle with corners p0 = (x0, y0) and p1 = (x1, y1): (2.1.5), evaluated as the unit-square form.
vec4 sb_bilinear(vec2 p, vec2 p0, vec2 p1, vec4 q00, vec4 q10, vec4 q01, vec4 q11) {
    return sb_bilinear(q00, q10, q01, q11, sb_bilinear_unitCoords(p, p0, p1));
}
#endif
