/* shadebook/lighting/blinn_phong.glsl: Blinn-Phong's specular factor with the halfway vector, and its energy-normalised form.
 * use:      vec3 sb_halfway(vec3 L, vec3 V)
 * use:      float sb_blinnPhong(vec3 N, vec3 L, vec3 V, float shininess)
 * use:      float sb_blinnPhongHalfway(vec3 N, vec3 L, vec3 H, float shininess)
 * use:      float sb_blinnPhongNormalization(float shininess)
 * use:      float sb_blinnPhongNormalized(vec3 N, vec3 L, vec3 V, float shininess)
 * requires: GLSL 1.10 / ES 1.00 and later
 * targets:  gl110 gl120 gl330 gl450 es100 es300 vk450
 * ref:      the notes §3.2 (3.2.8), (3.2.9); Blinn, Models of Light Reflection for Computer Synthesized Pictures, SIGGRAPH 1977; Giesen, The Blinn-Phong Normalization Zoo (2009)
 * mirror:   harness/reference/shadebook/lighting/blinn_phong.hpp
 * summary:  sb_halfway: the halfway vector H = (L + V) / |L + V| (3.2.9)
 * summary:  sb_blinnPhongHalfway: Blinn-Phong specular term for a given halfway vector (3.2.8): the cheaper form
 * summary:  sb_blinnPhong: Blinn-Phong specular term max(<N, H>, 0)^shininess on the lit side (3.2.8), (3.2.9)
 * summary:  sb_blinnPhongNormalization: the factor that makes the Blinn-Phong lobe conserve energy
 * summary:  sb_blinnPhongNormalized: the energy-normalised Blinn-Phong lobe, a BRDF value
 * domain:   sb_halfway: L unit; V unit
 * domain:   sb_blinnPhong: N unit; L unit; V unit; shininess [0, 128]
 * domain:   sb_blinnPhongHalfway: N unit; L unit; H unit; shininess [0, 128]
 * domain:   sb_blinnPhongNormalization: shininess [0, 128]
 * domain:   sb_blinnPhongNormalized: N unit; L unit; V unit; shininess [0, 128]
 * edges:    sb_halfway: V = -L; V = L
 * edges:    sb_blinnPhong: L = N; V = N; V = -L; shininess = 0
 * edges:    sb_blinnPhongHalfway: L = N; H = N; shininess = 0
 * edges:    sb_blinnPhongNormalization: shininess = 0
 * edges:    sb_blinnPhongNormalized: L = N; V = N; shininess = 0
 * ops:      sb_halfway: add 3, dot 1, inversesqrt 1, mul 3
 * ops:      sb_blinnPhong: dot 3, add 3, inversesqrt 1, mul 3, min 1, pow(shininess) 1
 * ops:      sb_blinnPhongHalfway: dot 2, min 1, pow(shininess) 1
 * ops:      sb_blinnPhongNormalization: max 1, add 3, mul 4, div 1, exp2 1
 * ops:      sb_blinnPhongNormalized: dot 3, add 6, inversesqrt 1, mul 8, min 1, pow(shininess) 1, div 1, exp2 1
 * offdomain: sb_halfway: V = -L has no halfway vector: vec3(0)
 * offdomain: sb_blinnPhong: 0 whenever dot(N, L) <= 0 (3.2.8); V = -L gives 0 (for shininess > 0); shininess 0 gives 1 on the lit side; a non-unit N: <N, H> is clamped to 1 before the power (result in [0, 1])
 * offdomain: sb_blinnPhongHalfway: 0 whenever dot(N, L) <= 0; shininess 0 gives 1 on the lit side; a non-unit H: <N, H> is clamped to 1 before the power
 * offdomain: sb_blinnPhongNormalization: shininess < 0 is taken as 0 (1/pi): the formula's denominator vanishes near -2
 * offdomain: sb_blinnPhongNormalized: as sb_blinnPhong, times sb_blinnPhongNormalization
 */
#ifndef SB_LIGHTING_BLINN_PHONG_GLSL
#define SB_LIGHTING_BLINN_PHONG_GLSL

#include "shadebook/common/safe.glsl"

// (3.2.9): H = (L + V) / |L + V|.
vec3 sb_halfway(vec3 L, vec3 V) {
    return sb_safeNormalize(L + V, vec3(0.0)); // V = -L: no halfway direction
}

// (3.2.8) with the halfway vector given: max(<N, H>, 0)^shininess if <N, L> > 0, else 0. This is
// the form that is cheaper than Phong: for a directional light and a viewer at infinity H is one
// vector per light, computed once (sb_halfway, on the CPU or in the vertex shader), and what is
// left per sample is two dot products and the power. With H computed per sample it is not
// cheaper (`shadebook bench check`): its normalisation costs more than Phong's reflection.
float sb_blinnPhongHalfway(vec3 N, vec3 L, vec3 H, float shininess) {
    if (dot(N, L) <= 0.0) {
        return 0.0;
    }
    return sb_safePow(min(dot(N, H), 1.0), shininess); // max(<N, H>, 0)^f; GLSL's pow(0, 0) is undefined
}

// (3.2.8), (3.2.9): the halfway vector of this L and V, then sb_blinnPhongHalfway.
float sb_blinnPhong(vec3 N, vec3 L, vec3 V, float shininess) {
    return sb_blinnPhongHalfway(N, L, sb_halfway(L, V), shininess);
}

// The factor that makes the lobe conserve energy: with f = k <N, H>^s, the reflected fraction
// integral of f <N, L> over the hemisphere is exactly 1 for V = N when
// k = (s + 2)(s + 4) / (8 pi (s + 2^(-s/2))). s = 0 gives 1/pi, Lambert's BRDF; the familiar
// (s + 8) / (8 pi) approximates it, up to 8% too bright (around s = 10).
float sb_blinnPhongNormalization(float shininess) {
    float s = max(shininess, 0.0); // a negative exponent is no lobe at all; s + 2^(-s/2) is 0 near s = -2
    return (s + 2.0) * (s + 4.0) / (8.0 * SB_PI * (s + exp2(-0.5 * s)));
}

// The normalised lobe: a BRDF value. Multiply by <N, L> and the light's colour, like a
// Lambertian k_d / pi term; it is not the notes' (3.2.8) factor, which is not normalised.
float sb_blinnPhongNormalized(vec3 N, vec3 L, vec3 V, float shininess) {
    return sb_blinnPhongNormalization(shininess) * sb_blinnPhong(N, L, V, shininess);
}

#endif
