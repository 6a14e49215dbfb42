/* shadebook/lighting/lambert.glsl: Lambert's cosine law, the diffuse factor of the Phong equation.
 * use:      fn sb_lambert(N: vec3f, L: vec3f) -> f32
 * requires: WGSL (shadebook export's translation of the GLSL)
 * ref:      the notes §3.2 (3.2.3); OpenGL 2.1 spec §2.14.1
 * domain:   sb_lambert: N unit; L unit
 * edges:    sb_lambert: L = N; L = -N
 * offdomain: sb_lambert: non-unit N or L scale the result by |N| |L|; zero vectors give 0
 */
// max(<N, L>, 0): N the unit normal, L the unit vector from the surface to the light.
fn sb_lambert(N: vec3f, L: vec3f) -> f32 {
    return max(dot(N, L), 0.0);
}
