/* shadebook/common/constants.glsl: the constants every other file shares.
 * requires: HLSL, shader model 5.0 and later (shadebook export's translation of the GLSL)
 * ref:      IEEE 754 binary32; ESSL 1.00 §4.5.2 (highp range at least 2^-62 .. 2^62)
 */
#ifndef SB_PI
#define SB_PI      3.14159265358979323846f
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

/* shadebook/interpolation/cosine.glsl: cosine interpolation, a lerp eased at both ends.
 * use:      float sb_cosineInterp(float a, float b, float t)
 * use:      float2 sb_cosineInterp(float2 a, float2 b, float t)
 * use:      float3 sb_cosineInterp(float3 a, float3 b, float t)
 * use:      float4 sb_cosineInterp(float4 a, float4 b, float t)
 * requires: HLSL, shader model 5.0 and later (shadebook export's translation of the GLSL)
 * ref:      the notes §2.2 (2.2.1); Bourke, Interpolation methods (1999)
 * domain:   sb_cosineInterp: a [-100, 100]; b [-100, 100]; t [0, 1]
 * edges:    sb_cosineInterp: t = 0; b = a
 * offdomain: sb_cosineInterp: t outside [0, 1] oscillates between a and b (periodic, finite)
 */
#ifndef SHADEBOOK_sb_cosineInterp_weight_float
#define SHADEBOOK_sb_cosineInterp_weight_float
// (2.2.1): t' = (1 - cos(pi t)) / 2 replaces t in (2.1.1); flat tangents at both ends.
float sb_cosineInterp_weight(float t) {
    return 0.5f * (1.0f - cos(SB_PI * t));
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
float2 sb_cosineInterp(float2 a, float2 b, float t) {
    return sb_lerp(a, b, sb_cosineInterp_weight(t));
}
#endif

#ifndef SHADEBOOK_sb_cosineInterp_vec3_vec3_float
#define SHADEBOOK_sb_cosineInterp_vec3_vec3_float
float3 sb_cosineInterp(float3 a, float3 b, float t) {
    return sb_lerp(a, b, sb_cosineInterp_weight(t));
}
#endif

#ifndef SHADEBOOK_sb_cosineInterp_vec4_vec4_float
#define SHADEBOOK_sb_cosineInterp_vec4_vec4_float
float4 sb_cosineInterp(float4 a, float4 b, float t) {
    return sb_lerp(a, b, sb_cosineInterp_weight(t));
}
#endif
