/* shadebook/lighting/phong.glsl: Phong's specular factor with the reflected light vector.
 * use:      vec3 sb_reflectedLight(vec3 N, vec3 L)
 * use:      float sb_phong(vec3 N, vec3 L, vec3 V, float shininess)
 * requires: GLSL 1.10 / ES 1.00 and later
 * targets:  gl110 gl120 gl330 gl450 es100 es300 vk450
 * ref:      the notes §3.2 (3.2.5), (3.2.6) corrected; Phong, Illumination for Computer Generated Pictures, CACM 18(6), 1975
 * mirror:   harness/reference/shadebook/lighting/phong.hpp
 * summary:  sb_reflectedLight: the reflected light vector R = 2 <N, L> N - L = reflect(-L, N) (3.2.6)
 * summary:  sb_phong: Phong specular term max(<R, V>, 0)^shininess on the lit side (3.2.5)
 * domain:   sb_reflectedLight: N unit; L unit
 * domain:   sb_phong: N unit; L unit; V unit; shininess [0, 128]
 * edges:    sb_reflectedLight: L = N
 * edges:    sb_phong: L = N; V = L; V = N; shininess = 0
 * ops:      sb_reflectedLight: reflect 1
 * ops:      sb_phong: dot 2, reflect 1, min 1, pow(shininess) 1
 * offdomain: sb_phong: 0 whenever dot(N, L) <= 0 (3.2.5); shininess 0 gives 1 on the lit side (0^0 = 1, via sb_safePow); negative shininess is off the domain (finite: 1 where <R, V> <= 0); non-unit vectors: <R, V> is clamped to 1 before the power, so the result stays in [0, 1]
 */
#ifndef SB_LIGHTING_PHONG_GLSL
#define SB_LIGHTING_PHONG_GLSL

#include "shadebook/common/safe.glsl"

// (3.2.6): R = 2 <N, L> N - L, the mirror image of L about N. GLSL's reflect(I, N) = I - 2 <N, I> N
// takes the incident direction I (towards the surface), so R = reflect(-L, N); the notes'
// reflect(L, N) is -R.
vec3 sb_reflectedLight(vec3 N, vec3 L) {
    return reflect(-L, N);
}

// (3.2.5): max(<R, V>, 0)^shininess if <N, L> > 0, else 0.
float sb_phong(vec3 N, vec3 L, vec3 V, float shininess) {
    if (dot(N, L) <= 0.0) {
        return 0.0; // light behind the surface: no highlight
    }
    vec3 R = reflect(-L, N);
    return sb_safePow(min(dot(R, V), 1.0), shininess); // max(<R, V>, 0)^f; GLSL's pow(0, 0) is undefined
}

#endif
