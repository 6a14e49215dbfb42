/* shadebook/common/constants.glsl: the constants every other file shares.
 * requires: HLSL, shader model 5.0 and later (shadebook export's translation of the GLSL)
 * ref:      IEEE 754 binary32; ESSL 1.00 §4.5.2 (highp range at least 2^-62 .. 2^62)
 */
#ifndef SB_EPSILON
// Smallest denominator, length or distance treated as non-zero: 1e-6 is about 8 float ULPs of 1,
// so a value below it is rounding noise for unit-scale inputs (attenuation, lengths, det).
#define SB_EPSILON 1.0e-6f
#endif

/* shadebook/interpolation/lerp.glsl: linear interpolation in the notes' form (1 - t) a + t b.
 * use:      float sb_lerp(float a, float b, float t)
 * use:      float2 sb_lerp(float2 a, float2 b, float t)
 * use:      float3 sb_lerp(float3 a, float3 b, float t)
 * use:      float4 sb_lerp(float4 a, float4 b, float t)
 * requires: HLSL, shader model 5.0 and later (shadebook export's translation of the GLSL)
 * ref:      the notes §2.1 (2.1.1)
 * domain:   sb_lerp: a [-100, 100]; b [-100, 100]; t [0, 1]
 * edges:    sb_lerp: t = 0; b = a
 * offdomain: sb_lerp: t outside [0, 1] extrapolates along the line (finite)
 */
#ifndef SHADEBOOK_sb_lerp_float_float_float
#define SHADEBOOK_sb_lerp_float_float_float
float sb_lerp(float a, float b, float t) {
    return (1.0f - t) * a + t * b; // (2.1.1) as written: exact at t = 0 and t = 1, unlike a + t (b - a)
}
#endif

#ifndef SHADEBOOK_sb_lerp_vec2_vec2_float
#define SHADEBOOK_sb_lerp_vec2_vec2_float
float2 sb_lerp(float2 a, float2 b, float t) {
    return (1.0f - t) * a + t * b; // (2.1.1) as written: exact at t = 0 and t = 1, unlike a + t (b - a)
}
#endif

#ifndef SHADEBOOK_sb_lerp_vec3_vec3_float
#define SHADEBOOK_sb_lerp_vec3_vec3_float
float3 sb_lerp(float3 a, float3 b, float t) {
    return (1.0f - t) * a + t * b; // (2.1.1) as written: exact at t = 0 and t = 1, unlike a + t (b - a)
}
#endif

#ifndef SHADEBOOK_sb_lerp_vec4_vec4_float
#define SHADEBOOK_sb_lerp_vec4_vec4_float
float4 sb_lerp(float4 a, float4 b, float t) {
    return (1.0f - t) * a + t * b; // (2.1.1) as written: exact at t = 0 and t = 1, unlike a + t (b - a)
}
#endif

/* shadebook/interpolation/bilinear.glsl: bilinear interpolation on the unit square and on a rectangle.
 * use:      float sb_bilinear(float q00, float q10, float q01, float q11, float2 t)
 * use:      float2 sb_bilinear(float2 q00, float2 q10, float2 q01, float2 q11, float2 t)
 * use:      float3 sb_bilinear(float3 q00, float3 q10, float3 q01, float3 q11, float2 t)
 * use:      float4 sb_bilinear(float4 q00, float4 q10, float4 q01, float4 q11, float2 t)
 * use:      float sb_bilinear(float2 p, float2 p0, float2 p1, float q00, float q10, float q01, float q11)
 * use:      float2 sb_bilinear(float2 p, float2 p0, float2 p1, float2 q00, float2 q10, float2 q01, float2 q11)
 * use:      float3 sb_bilinear(float2 p, float2 p0, float2 p1, float3 q00, float3 q10, float3 q01, float3 q11)
 * use:      float4 sb_bilinear(float2 p, float2 p0, float2 p1, float4 q00, float4 q10, float4 q01, float4 q11)
 * requires: HLSL, shader model 5.0 and later (shadebook export's translation of the GLSL)
 * ref:      the notes §2.1.1 (2.1.2) to (2.1.5)
 * domain:   sb_bilinear: q00 [-100, 100]; q10 [-100, 100]; q01 [-100, 100]; q11 [-100, 100]; t [0, 1]; p [-1, 1]; p0 [-10, -1]; p1 [1, 10]
 * edges:    sb_bilinear: t = 0; q10 = q00; p = p0; p = p1
 * offdomain: sb_bilinear: p outside the rectangle (or t outside [0, 1]) extrapolates; a rectangle side shorter than SB_EPSILON uses coordinate 0 along it (finite)
 */
#ifndef SHADEBOOK_sb_bilinear_unitCoords_vec2_vec2_vec2
#define SHADEBOOK_sb_bilinear_unitCoords_vec2_vec2_vec2
// Position in a rectangle to unit-square coordinates; a side shorter than SB_EPSILON counts as
// degenerate and takes coordinate 0 there (the q00/q01 side), instead of dividing by zero.
float2 sb_bilinear_unitCoords(float2 p, float2 p0, float2 p1) {
    float2 d = p1 - p0;
    return float2(abs(d.x) > SB_EPSILON ? (p.x - p0.x) / d.x : 0.0f,
                  abs(d.y) > SB_EPSILON ? (p.y - p0.y) / d.y : 0.0f);
}
#endif

#ifndef SHADEBOOK_sb_bilinear_float_float_float_float_vec2
#define SHADEBOOK_sb_bilinear_float_float_float_float_vec2
// Unit square: q00 at t = (0, 0), q10 at (1, 0), q01 at (0, 1), q11 at (1, 1); x first (2.1.2, 2.1.3), then y (2.1.4).
float sb_bilinear(float q00, float q10, float q01, float q11, float2 t) {
    return sb_lerp(sb_lerp(q00, q10, t.x), sb_lerp(q01, q11, t.x), t.y);
}
#endif

#ifndef SHADEBOOK_sb_bilinear_vec2_vec2_vec2_float_float_float_float
#define SHADEBOOK_sb_bilinear_vec2_vec2_vec2_float_float_float_float
// Rectangle with corners p0 = (x0, y0) and p1 = (x1, y1): (2.1.5), evaluated as the unit-square form.
float sb_bilinear(float2 p, float2 p0, float2 p1, float q00, float q10, float q01, float q11) {
    return sb_bilinear(q00, q10, q01, q11, sb_bilinear_unitCoords(p, p0, p1));
}
#endif

#ifndef SHADEBOOK_sb_bilinear_vec2_vec2_vec2_vec2_vec2
#define SHADEBOOK_sb_bilinear_vec2_vec2_vec2_vec2_vec2
// Unit square: q00 at t = (0, 0), q10 at (1, 0), q01 at (0, 1), q11 at (1, 1); x first (2.1.2, 2.1.3), then y (2.1.4).
float2 sb_bilinear(float2 q00, float2 q10, float2 q01, float2 q11, float2 t) {
    return sb_lerp(sb_lerp(q00, q10, t.x), sb_lerp(q01, q11, t.x), t.y);
}
#endif

#ifndef SHADEBOOK_sb_bilinear_vec2_vec2_vec2_vec2_vec2_vec2_vec2
#define SHADEBOOK_sb_bilinear_vec2_vec2_vec2_vec2_vec2_vec2_vec2
// Rectangle with corners p0 = (x0, y0) and p1 = (x1, y1): (2.1.5), evaluated as the unit-square form.
float2 sb_bilinear(float2 p, float2 p0, float2 p1, float2 q00, float2 q10, float2 q01, float2 q11) {
    return sb_bilinear(q00, q10, q01, q11, sb_bilinear_unitCoords(p, p0, p1));
}
#endif

#ifndef SHADEBOOK_sb_bilinear_vec3_vec3_vec3_vec3_vec2
#define SHADEBOOK_sb_bilinear_vec3_vec3_vec3_vec3_vec2
// Unit square: q00 at t = (0, 0), q10 at (1, 0), q01 at (0, 1), q11 at (1, 1); x first (2.1.2, 2.1.3), then y (2.1.4).
float3 sb_bilinear(float3 q00, float3 q10, float3 q01, float3 q11, float2 t) {
    return sb_lerp(sb_lerp(q00, q10, t.x), sb_lerp(q01, q11, t.x), t.y);
}
#endif

#ifndef SHADEBOOK_sb_bilinear_vec2_vec2_vec2_vec3_vec3_vec3_vec3
#define SHADEBOOK_sb_bilinear_vec2_vec2_vec2_vec3_vec3_vec3_vec3
// Rectangle with corners p0 = (x0, y0) and p1 = (x1, y1): (2.1.5), evaluated as the unit-square form.
float3 sb_bilinear(float2 p, float2 p0, float2 p1, float3 q00, float3 q10, float3 q01, float3 q11) {
    return sb_bilinear(q00, q10, q01, q11, sb_bilinear_unitCoords(p, p0, p1));
}
#endif

#ifndef SHADEBOOK_sb_bilinear_vec4_vec4_vec4_vec4_vec2
#define SHADEBOOK_sb_bilinear_vec4_vec4_vec4_vec4_vec2
// Unit square: q00 at t = (0, 0), q10 at (1, 0), q01 at (0, 1), q11 at (1, 1); x first (2.1.2, 2.1.3), then y (2.1.4).
float4 sb_bilinear(float4 q00, float4 q10, float4 q01, float4 q11, float2 t) {
    return sb_lerp(sb_lerp(q00, q10, t.x), sb_lerp(q01, q11, t.x), t.y);
}
#endif

#ifndef SHADEBOOK_sb_bilinear_vec2_vec2_vec2_vec4_vec4_vec4_vec4
#define SHADEBOOK_sb_bilinear_vec2_vec2_vec2_vec4_vec4_vec4_vec4
// Rectangle with corners p0 = (x0, y0) and p1 = (x1, y1): (2.1.5), evaluated as the unit-square form.
float4 sb_bilinear(float2 p, float2 p0, float2 p1, float4 q00, float4 q10, float4 q01, float4 q11) {
    return sb_bilinear(q00, q10, q01, q11, sb_bilinear_unitCoords(p, p0, p1));
}
#endif
