/* shadebook/common/constants.glsl: the constants every other file shares.
 * requires: HLSL, shader model 5.0 and later (shadebook export's translation of the GLSL)
 * ref:      IEEE 754 binary32; ESSL 1.00 §4.5.2 (highp range at least 2^-62 .. 2^62)
 */
#ifndef SB_EPSILON
// Smallest denominator, length or distance treated as non-zero: 1e-6 is about 8 float ULPs of 1,
// so a value below it is rounding noise for unit-scale inputs (attenuation, lengths, det).
#define SB_EPSILON 1.0e-6f
#endif

/* shadebook/interpolation/catmull_rom.glsl: uniform Catmull-Rom splines, their tangent, and the centripetal variant.
 * use:      float sb_catmullRom(float p0, float p1, float p2, float p3, float t)
 * use:      float2 sb_catmullRom(float2 p0, float2 p1, float2 p2, float2 p3, float t)
 * use:      float3 sb_catmullRom(float3 p0, float3 p1, float3 p2, float3 p3, float t)
 * use:      float4 sb_catmullRom(float4 p0, float4 p1, float4 p2, float4 p3, float t)
 * use:      float sb_catmullRomTangent(float p0, float p1, float p2, float p3, float t)
 * use:      float2 sb_catmullRomTangent(float2 p0, float2 p1, float2 p2, float2 p3, float t)
 * use:      float3 sb_catmullRomTangent(float3 p0, float3 p1, float3 p2, float3 p3, float t)
 * use:      float4 sb_catmullRomTangent(float4 p0, float4 p1, float4 p2, float4 p3, float t)
 * use:      float2 sb_catmullRomCentripetal(float2 p0, float2 p1, float2 p2, float2 p3, float t)
 * use:      float3 sb_catmullRomCentripetal(float3 p0, float3 p1, float3 p2, float3 p3, float t)
 * use:      float4 sb_catmullRomCentripetal(float4 p0, float4 p1, float4 p2, float4 p3, float t)
 * requires: HLSL, shader model 5.0 and later (shadebook export's translation of the GLSL)
 * ref:      the notes §2.3 (2.3.1); Catmull and Rom (1974); Yuksel, Schaefer and Keyser, Parameterization and applications of Catmull-Rom curves, CAD 43(7), 2011; Barry and Goldman, SIGGRAPH 1988
 * domain:   sb_catmullRom: p0 [-10, 10]; p1 [-10, 10]; p2 [-10, 10]; p3 [-10, 10]; t [0, 1]
 * domain:   sb_catmullRomTangent: p0 [-10, 10]; p1 [-10, 10]; p2 [-10, 10]; p3 [-10, 10]; t [0, 1]
 * domain:   sb_catmullRomCentripetal: p0 [-10, 10]; p1 [-10, 10]; p2 [-10, 10]; p3 [-10, 10]; t [0, 1]
 * edges:    sb_catmullRom: t = 0; p2 = p1
 * edges:    sb_catmullRomTangent: t = 0
 * edges:    sb_catmullRomCentripetal: t = 0; p1 = p0; p2 = p1; p3 = p2
 * offdomain: sb_catmullRom: t outside [0, 1] extrapolates the cubic (finite)
 * offdomain: sb_catmullRomCentripetal: coincident neighbours (|p(i+1) - p(i)| < 1e-12) borrow the middle knot interval; p1 == p2 uses interval 1 (finite, but the segment is then not a point)
 */
#ifndef SHADEBOOK_sb_catmullRom_float_float_float_float_float
#define SHADEBOOK_sb_catmullRom_float_float_float_float_float
// (2.3.1) in Horner form: p1 at t = 0, p2 at t = 1, tangent (p2 - p0) / 2 at p1 and (p3 - p1) / 2 at p2.
float sb_catmullRom(float p0, float p1, float p2, float p3, float t) {
    float c1 = p2 - p0;
    float c2 = 2.0f * p0 - 5.0f * p1 + 4.0f * p2 - p3;
    float c3 = 3.0f * (p1 - p2) + p3 - p0;
    return 0.5f * (2.0f * p1 + t * (c1 + t * (c2 + t * c3)));
}
#endif

#ifndef SHADEBOOK_sb_catmullRomTangent_float_float_float_float_float
#define SHADEBOOK_sb_catmullRomTangent_float_float_float_float_float
// d/dt of (2.3.1).
float sb_catmullRomTangent(float p0, float p1, float p2, float p3, float t) {
    float c1 = p2 - p0;
    float c2 = 2.0f * p0 - 5.0f * p1 + 4.0f * p2 - p3;
    float c3 = 3.0f * (p1 - p2) + p3 - p0;
    return 0.5f * c1 + t * (c2 + 1.5f * t * c3);
}
#endif

#ifndef SHADEBOOK_sb_catmullRom_vec2_vec2_vec2_vec2_float
#define SHADEBOOK_sb_catmullRom_vec2_vec2_vec2_vec2_float
// (2.3.1) in Horner form: p1 at t = 0, p2 at t = 1, tangent (p2 - p0) / 2 at p1 and (p3 - p1) / 2 at p2.
float2 sb_catmullRom(float2 p0, float2 p1, float2 p2, float2 p3, float t) {
    float2 c1 = p2 - p0;
    float2 c2 = 2.0f * p0 - 5.0f * p1 + 4.0f * p2 - p3;
    float2 c3 = 3.0f * (p1 - p2) + p3 - p0;
    return 0.5f * (2.0f * p1 + t * (c1 + t * (c2 + t * c3)));
}
#endif

#ifndef SHADEBOOK_sb_catmullRomTangent_vec2_vec2_vec2_vec2_float
#define SHADEBOOK_sb_catmullRomTangent_vec2_vec2_vec2_vec2_float
// d/dt of (2.3.1).
float2 sb_catmullRomTangent(float2 p0, float2 p1, float2 p2, float2 p3, float t) {
    float2 c1 = p2 - p0;
    float2 c2 = 2.0f * p0 - 5.0f * p1 + 4.0f * p2 - p3;
    float2 c3 = 3.0f * (p1 - p2) + p3 - p0;
    return 0.5f * c1 + t * (c2 + 1.5f * t * c3);
}
#endif

#ifndef SHADEBOOK_sb_catmullRom_vec3_vec3_vec3_vec3_float
#define SHADEBOOK_sb_catmullRom_vec3_vec3_vec3_vec3_float
// (2.3.1) in Horner form: p1 at t = 0, p2 at t = 1, tangent (p2 - p0) / 2 at p1 and (p3 - p1) / 2 at p2.
float3 sb_catmullRom(float3 p0, float3 p1, float3 p2, float3 p3, float t) {
    float3 c1 = p2 - p0;
    float3 c2 = 2.0f * p0 - 5.0f * p1 + 4.0f * p2 - p3;
    float3 c3 = 3.0f * (p1 - p2) + p3 - p0;
    return 0.5f * (2.0f * p1 + t * (c1 + t * (c2 + t * c3)));
}
#endif

#ifndef SHADEBOOK_sb_catmullRomTangent_vec3_vec3_vec3_vec3_float
#define SHADEBOOK_sb_catmullRomTangent_vec3_vec3_vec3_vec3_float
// d/dt of (2.3.1).
float3 sb_catmullRomTangent(float3 p0, float3 p1, float3 p2, float3 p3, float t) {
    float3 c1 = p2 - p0;
    float3 c2 = 2.0f * p0 - 5.0f * p1 + 4.0f * p2 - p3;
    float3 c3 = 3.0f * (p1 - p2) + p3 - p0;
    return 0.5f * c1 + t * (c2 + 1.5f * t * c3);
}
#endif

#ifndef SHADEBOOK_sb_catmullRom_vec4_vec4_vec4_vec4_float
#define SHADEBOOK_sb_catmullRom_vec4_vec4_vec4_vec4_float
// (2.3.1) in Horner form: p1 at t = 0, p2 at t = 1, tangent (p2 - p0) / 2 at p1 and (p3 - p1) / 2 at p2.
float4 sb_catmullRom(float4 p0, float4 p1, float4 p2, float4 p3, float t) {
    float4 c1 = p2 - p0;
    float4 c2 = 2.0f * p0 - 5.0f * p1 + 4.0f * p2 - p3;
    float4 c3 = 3.0f * (p1 - p2) + p3 - p0;
    return 0.5f * (2.0f * p1 + t * (c1 + t * (c2 + t * c3)));
}
#endif

#ifndef SHADEBOOK_sb_catmullRomTangent_vec4_vec4_vec4_vec4_float
#define SHADEBOOK_sb_catmullRomTangent_vec4_vec4_vec4_vec4_float
// d/dt of (2.3.1).
float4 sb_catmullRomTangent(float4 p0, float4 p1, float4 p2, float4 p3, float t) {
    float4 c1 = p2 - p0;
    float4 c2 = 2.0f * p0 - 5.0f * p1 + 4.0f * p2 - p3;
    float4 c3 = 3.0f * (p1 - p2) + p3 - p0;
    return 0.5f * c1 + t * (c2 + 1.5f * t * c3);
}
#endif

#ifndef SHADEBOOK_sb_catmullRomCentripetal_vec2_vec2_vec2_vec2_float
#define SHADEBOOK_sb_catmullRomCentripetal_vec2_vec2_vec2_vec2_float
// Centripetal Catmull-Rom (alpha = 1/2): knots spaced by |p(i+1) - p(i)|^(1/2). Evaluated as the
// cubic Hermite segment p1 -> p2 whose tangents are the non-uniform Catmull-Rom tangents scaled to
// t in [0, 1]; equal to the Barry-Goldman pyramid. No cusps or self-intersections within a segment.
float2 sb_catmullRomCentripetal(float2 p0, float2 p1, float2 p2, float2 p3, float t) {
    float d0 = sqrt(length(p1 - p0));
    float d1 = sqrt(length(p2 - p1));
    float d2 = sqrt(length(p3 - p2));
    // coincident points have no knot interval: borrow the middle one (or 1 when p1 == p2)
    if (d1 < SB_EPSILON) { d1 = 1.0f; }
    if (d0 < SB_EPSILON) { d0 = d1; }
    if (d2 < SB_EPSILON) { d2 = d1; }
    float2 m1 = ((p1 - p0) / d0 - (p2 - p0) / (d0 + d1) + (p2 - p1) / d1) * d1;
    float2 m2 = ((p2 - p1) / d1 - (p3 - p1) / (d1 + d2) + (p3 - p2) / d2) * d1;
    float2 c2 = 3.0f * (p2 - p1) - 2.0f * m1 - m2;
    float2 c3 = 2.0f * (p1 - p2) + m1 + m2;
    return p1 + t * (m1 + t * (c2 + t * c3));
}
#endif

#ifndef SHADEBOOK_sb_catmullRomCentripetal_vec3_vec3_vec3_vec3_float
#define SHADEBOOK_sb_catmullRomCentripetal_vec3_vec3_vec3_vec3_float
// Centripetal Catmull-Rom (alpha = 1/2): knots spaced by |p(i+1) - p(i)|^(1/2). Evaluated as the
// cubic Hermite segment p1 -> p2 whose tangents are the non-uniform Catmull-Rom tangents scaled to
// t in [0, 1]; equal to the Barry-Goldman pyramid. No cusps or self-intersections within a segment.
float3 sb_catmullRomCentripetal(float3 p0, float3 p1, float3 p2, float3 p3, float t) {
    float d0 = sqrt(length(p1 - p0));
    float d1 = sqrt(length(p2 - p1));
    float d2 = sqrt(length(p3 - p2));
    // coincident points have no knot interval: borrow the middle one (or 1 when p1 == p2)
    if (d1 < SB_EPSILON) { d1 = 1.0f; }
    if (d0 < SB_EPSILON) { d0 = d1; }
    if (d2 < SB_EPSILON) { d2 = d1; }
    float3 m1 = ((p1 - p0) / d0 - (p2 - p0) / (d0 + d1) + (p2 - p1) / d1) * d1;
    float3 m2 = ((p2 - p1) / d1 - (p3 - p1) / (d1 + d2) + (p3 - p2) / d2) * d1;
    float3 c2 = 3.0f * (p2 - p1) - 2.0f * m1 - m2;
    float3 c3 = 2.0f * (p1 - p2) + m1 + m2;
    return p1 + t * (m1 + t * (c2 + t * c3));
}
#endif

#ifndef SHADEBOOK_sb_catmullRomCentripetal_vec4_vec4_vec4_vec4_float
#define SHADEBOOK_sb_catmullRomCentripetal_vec4_vec4_vec4_vec4_float
// Centripetal Catmull-Rom (alpha = 1/2): knots spaced by |p(i+1) - p(i)|^(1/2). Evaluated as the
// cubic Hermite segment p1 -> p2 whose tangents are the non-uniform Catmull-Rom tangents scaled to
// t in [0, 1]; equal to the Barry-Goldman pyramid. No cusps or self-intersections within a segment.
float4 sb_catmullRomCentripetal(float4 p0, float4 p1, float4 p2, float4 p3, float t) {
    float d0 = sqrt(length(p1 - p0));
    float d1 = sqrt(length(p2 - p1));
    float d2 = sqrt(length(p3 - p2));
    // coincident points have no knot interval: borrow the middle one (or 1 when p1 == p2)
    if (d1 < SB_EPSILON) { d1 = 1.0f; }
    if (d0 < SB_EPSILON) { d0 = d1; }
    if (d2 < SB_EPSILON) { d2 = d1; }
    float4 m1 = ((p1 - p0) / d0 - (p2 - p0) / (d0 + d1) + (p2 - p1) / d1) * d1;
    float4 m2 = ((p2 - p1) / d1 - (p3 - p1) / (d1 + d2) + (p3 - p2) / d2) * d1;
    float4 c2 = 3.0f * (p2 - p1) - 2.0f * m1 - m2;
    float4 c3 = 2.0f * (p1 - p2) + m1 + m2;
    return p1 + t * (m1 + t * (c2 + t * c3));
}
#endif
