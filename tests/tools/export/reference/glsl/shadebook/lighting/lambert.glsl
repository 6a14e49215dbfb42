/* shadebook/lighting/lambert.glsl: Lambert's cosine law, the diffuse factor of the Phong equation.
 * use:      float sb_lambert(vec3 N, vec3 L)
 * requires: GLSL 1.10 / ES 1.00 and later
 * targets:  gl110 gl120 gl330 gl450 es100 es300 vk450
 * ref:      the notes §3.2 (3.2.3); OpenGL 2.1 spec §2.14.1
 * domain:   sb_lambert: N unit; L unit
 * edges:    sb_lambert: L = N; L = -N
 * offdomain: sb_lambert: non-unit N or L scale the result by |N| |L|; zero vectors give 0
 */
#ifndef SHADEBOOK_sb_lambert_vec3_vec3
#define SHADEBOOK_sb_lambert_vec3_vec3
// max(<N, L>, 0): N the unit normal, L the unit vector from the surface to the light.
float sb_lambert(vec3 N, vec3 L) {
    return max(dot(N, L), 0.0);
}
#endif
