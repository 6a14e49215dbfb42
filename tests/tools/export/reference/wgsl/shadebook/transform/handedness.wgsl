/* shadebook/transform/handedness.glsl: switching between right- and left-handed conventions.
 * use:      fn sb_flipHandedness(v: vec3f) -> vec3f
 * use:      fn sb_flipHandedness(m: mat3x3f) -> mat3x3f
 * use:      fn sb_flipHandedness(m: mat4x4f) -> mat4x4f
 * use:      fn sb_flipTexCoordOrigin(uv: vec2f) -> vec2f
 * requires: WGSL (shadebook export's translation of the GLSL)
 * ref:      the notes §1.1 and §1.1.1 (OpenGL: +z toward the viewer, texture origin bottom left)
 * domain:   sb_flipHandedness: v [-100, 100]; m any
 * domain:   sb_flipTexCoordOrigin: uv [0, 1]
 * offdomain: sb_flipTexCoordOrigin: uv outside [0, 1] (repeat) maps as 1 - v as well
 * corrects:  the notes' §1.1, handedness and rotation sense (correction 1 in glsl/README.md)
 */
// S = diag(1, 1, -1): OpenGL's right-handed eye space (+z toward the viewer) to a left-handed one
// (+z into the screen, as in Direct3D) and back; S is its own inverse.
fn sb_flipHandedness3(v: vec3f) -> vec3f {
    return vec3f(v.x, v.y, -v.z);
}

// S m S: the same transform expressed in the other convention (rotations about x and y change sense).
fn sb_flipHandedness3x3(m: mat3x3f) -> mat3x3f {
    return mat3x3f( m[0].x,  m[0].y, -m[0].z,
                    m[1].x,  m[1].y, -m[1].z,
                   -m[2].x, -m[2].y,  m[2].z);
}

// S m S with S = diag(1, 1, -1, 1).
fn sb_flipHandedness4x4(m: mat4x4f) -> mat4x4f {
    return mat4x4f( m[0].x,  m[0].y, -m[0].z,  m[0].w,
                    m[1].x,  m[1].y, -m[1].z,  m[1].w,
                   -m[2].x, -m[2].y,  m[2].z, -m[2].w,
                    m[3].x,  m[3].y, -m[3].z,  m[3].w);
}

// OpenGL's texture origin is the bottom-left texel (t up); images and Direct3D start at the top
// left (v down). The map is its own inverse.
fn sb_flipTexCoordOrigin(uv: vec2f) -> vec2f {
    return vec2f(uv.x, 1.0 - uv.y);
}
