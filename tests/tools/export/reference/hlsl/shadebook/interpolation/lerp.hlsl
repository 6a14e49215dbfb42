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
