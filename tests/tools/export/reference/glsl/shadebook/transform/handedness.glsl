/* shadebook/transform/handedness.glsl: switching between right- and left-handed conventions.
 * use:      vec3 sb_flipHandedness(vec3 v)
 * use:      mat3 sb_flipHandedness(mat3 m)
 * use:      mat4 sb_flipHandedness(mat4 m)
 * use:      vec2 sb_flipTexCoordOrigin(vec2 uv)
 * requires: GLSL 1.10 / ES 1.00 and later
 * targets:  gl110 gl120 gl330 gl450 es100 es300 vk450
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
vec3 sb_flipHandedness(vec3 v) {
    return vec3(v.x, v.y, -v.z);
}
#endif

#ifndef SHADEBOOK_sb_flipHandedness_mat3
#define SHADEBOOK_sb_flipHandedness_mat3
// S m S: the same transform expressed in the other convention (rotations about x and y change sense).
mat3 sb_flipHandedness(mat3 m) {
    return mat3( m[0].x,  m[0].y, -m[0].z,
                 m[1].x,  m[1].y, -m[1].z,
                -m[2].x, -m[2].y,  m[2].z);
}
#endif

#ifndef SHADEBOOK_sb_flipHandedness_mat4
#define SHADEBOOK_sb_flipHandedness_mat4
// S m S with S = diag(1, 1, -1, 1).
mat4 sb_flipHandedness(mat4 m) {
    return mat4( m[0].x,  m[0].y, -m[0].z,  m[0].w,
                 m[1].x,  m[1].y, -m[1].z,  m[1].w,
                -m[2].x, -m[2].y,  m[2].z, -m[2].w,
                 m[3].x,  m[3].y, -m[3].z,  m[3].w);
}
#endif

#ifndef SHADEBOOK_sb_flipTexCoordOrigin_vec2
#define SHADEBOOK_sb_flipTexCoordOrigin_vec2
// OpenGL's texture origin is the bottom-left texel (t up); images and Direct3D start at the top
// left (v down). The map is its own inverse.
vec2 sb_flipTexCoordOrigin(vec2 uv) {
    return vec2(uv.x, 1.0 - uv.y);
}
#endif
