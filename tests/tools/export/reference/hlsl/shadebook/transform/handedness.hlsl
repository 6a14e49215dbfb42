/* shadebook/transform/handedness.glsl: switching between right- and left-handed conventions.
 * use:      float3 sb_flipHandedness(float3 v)
 * use:      float3x3 sb_flipHandedness(float3x3 m)
 * use:      float4x4 sb_flipHandedness(float4x4 m)
 * use:      float2 sb_flipTexCoordOrigin(float2 uv)
 * requires: HLSL, shader model 5.0 and later (shadebook export's translation of the GLSL)
 * ref:      the notes §1.1 and §1.1.1 (OpenGL: +z toward the viewer, texture origin bottom left)
 * domain:   sb_flipHandedness: v [-100, 100]; m any
 * domain:   sb_flipTexCoordOrigin: uv [0, 1]
 * offdomain: sb_flipTexCoordOrigin: uv outside [0, 1] (repeat) maps as 1 - v as well
 * corrects:  the notes' §1.1, handedness and rotation sense (correction 1 in glsl/README.md)
 */
#ifndef SHADEBOOK_sb_flipHandedness_vec3
#define SHADEBOOK_sb_flipHandedness_vec3
// S = diag(1, 1, -1): OpenGL's right-handed eye space (+z toward the viewer) to a left-handed one
// (+z into the screen, as in Direct3D) and back; S is its own inverse.
float3 sb_flipHandedness(float3 v) {
    return float3(v.x, v.y, -v.z);
}
#endif

#ifndef SHADEBOOK_sb_flipHandedness_mat3
#define SHADEBOOK_sb_flipHandedness_mat3
// S m S: the same transform expressed in the other convention (rotations about x and y change sense).
// HLSL: a matrix here is GLSL's with each GLSL column an HLSL row (m[i] is column i in both), so
// GLSL's m * v is mul(v, m) in HLSL, v * m is mul(m, v), and m * n is mul(n, m).
float3x3 sb_flipHandedness(float3x3 m) {
    return float3x3( m[0].x,  m[0].y, -m[0].z,
                     m[1].x,  m[1].y, -m[1].z,
                    -m[2].x, -m[2].y,  m[2].z);
}
#endif

#ifndef SHADEBOOK_sb_flipHandedness_mat4
#define SHADEBOOK_sb_flipHandedness_mat4
// S m S with S = diag(1, 1, -1, 1).
// HLSL: a matrix here is GLSL's with each GLSL column an HLSL row (m[i] is column i in both), so
// GLSL's m * v is mul(v, m) in HLSL, v * m is mul(m, v), and m * n is mul(n, m).
float4x4 sb_flipHandedness(float4x4 m) {
    return float4x4( m[0].x,  m[0].y, -m[0].z,  m[0].w,
                     m[1].x,  m[1].y, -m[1].z,  m[1].w,
                    -m[2].x, -m[2].y,  m[2].z, -m[2].w,
                     m[3].x,  m[3].y, -m[3].z,  m[3].w);
}
#endif

#ifndef SHADEBOOK_sb_flipTexCoordOrigin_vec2
#define SHADEBOOK_sb_flipTexCoordOrigin_vec2
// OpenGL's texture origin is the bottom-left texel (t up); images and Direct3D start at the top
// left (v down). The map is its own inverse.
float2 sb_flipTexCoordOrigin(float2 uv) {
    return float2(uv.x, 1.0f - uv.y);
}
#endif
