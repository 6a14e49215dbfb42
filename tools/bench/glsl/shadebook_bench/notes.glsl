/* shadebook_bench/notes.glsl: the notes' lighting formulas, literally, for shadebook bench check only.
 * targets:  gl330 gl450 es300
 * ref:      the notes §3.1.1 (3.1.1), §3.1.2 (3.1.2), §3.2 (3.2.3) to (3.2.9)
 * domain:   sb_benchNotesAttenuation: d [0, 1000]; kc [0, 10]; kl [0, 10]; kq [0, 10]
 * domain:   sb_benchNotesSpotFactor: L unit; spotDirection unit; exponent [0, 128]
 * domain:   sb_benchNotesLambert: N unit; L unit
 * domain:   sb_benchNotesLightVector: lightPosition [-10, 10]; position [-10, 10]
 * domain:   sb_benchNotesLightDistance: lightPosition [-10, 10]; position [-10, 10]
 * domain:   sb_benchNotesViewVector: position [-10, 10]
 * domain:   sb_benchNotesReflectedLight: N unit; L unit
 * domain:   sb_benchNotesPhong: N unit; L unit; V unit; shininess [0, 128]
 * domain:   sb_benchNotesHalfway: L unit; V unit
 * domain:   sb_benchNotesBlinnPhong: N unit; L unit; V unit; shininess [0, 128]
 * domain:   sb_benchNotesBlinnPhongGivenH: N unit; L unit; H unit; shininess [0, 128]
 * ops:      sb_benchNotesAttenuation: add 2, mul 3, div 1
 * ops:      sb_benchNotesSpotFactor: dot 1, max 1, pow(exponent) 1
 * ops:      sb_benchNotesLambert: dot 1, max 1
 * ops:      sb_benchNotesLightVector: sub 6, length 1, div 3
 * ops:      sb_benchNotesLightDistance: sub 3, length 1
 * ops:      sb_benchNotesViewVector: length 1, div 3
 * ops:      sb_benchNotesReflectedLight: dot 1, mul 6, sub 3
 * ops:      sb_benchNotesPhong: dot 3, mul 6, sub 3, max 1, pow(shininess) 1
 * ops:      sb_benchNotesHalfway: add 6, length 1, div 3
 * ops:      sb_benchNotesBlinnPhong: add 6, length 1, div 3, dot 2, max 1, pow(shininess) 1
 * ops:      sb_benchNotesBlinnPhongGivenH: dot 2, max 1, pow(shininess) 1
 */
#ifndef SB_BENCH_NOTES_GLSL
#define SB_BENCH_NOTES_GLSL
// (3.1.1): 1 / (k_c + k_l d + k_q d^2)
float sb_benchNotesAttenuation(float d, float kc, float kl, float kq) {
    return 1.0 / (kc + kl * d + kq * d * d);
}
// (3.1.2)'s numerator: max(<-R, L>, 0)^p, R the spot's direction
float sb_benchNotesSpotFactor(vec3 L, vec3 spotDirection, float exponent) {
    return pow(max(dot(-spotDirection, L), 0.0), exponent);
}
// (3.2.3) without the colours: max(<N, L>, 0)
float sb_benchNotesLambert(vec3 N, vec3 L) {
    return max(dot(N, L), 0.0);
}
// (3.2.4): L = (l - v) / |l - v|
vec3 sb_benchNotesLightVector(vec4 lightPosition, vec3 position) {
    return (lightPosition.xyz - position) / length(lightPosition.xyz - position);
}
// |l - v|, the d of (3.1.1)
float sb_benchNotesLightDistance(vec4 lightPosition, vec3 position) {
    return length(lightPosition.xyz - position);
}
// (3.2.7) as printed: V = -(-v) / |-v|
vec3 sb_benchNotesViewVector(vec3 position) {
    return -(-position) / length(-position);
}
// (3.2.6): R = 2 <N, L> N - L
vec3 sb_benchNotesReflectedLight(vec3 N, vec3 L) {
    return 2.0 * dot(N, L) * N - L;
}
// (3.2.5) with (3.2.6): max(<R, V>, 0)^f if <N, L> > 0, else 0
float sb_benchNotesPhong(vec3 N, vec3 L, vec3 V, float shininess) {
    vec3 R = 2.0 * dot(N, L) * N - L;
    if (dot(N, L) > 0.0) {
        return pow(max(dot(R, V), 0.0), shininess);
    }
    return 0.0;
}
// (3.2.9): H = (L + V) / |L + V|
vec3 sb_benchNotesHalfway(vec3 L, vec3 V) {
    return (L + V) / length(L + V);
}
// (3.2.8) with (3.2.9): max(<N, H>, 0)^f if <N, L> > 0, else 0
float sb_benchNotesBlinnPhong(vec3 N, vec3 L, vec3 V, float shininess) {
    vec3 H = (L + V) / length(L + V);
    if (dot(N, L) > 0.0) {
        return pow(max(dot(N, H), 0.0), shininess);
    }
    return 0.0;
}
// (3.2.8) with H given: the case the notes' "more efficient" rests on (a directional light and a
// viewer at infinity: one H per light, not per sample)
float sb_benchNotesBlinnPhongGivenH(vec3 N, vec3 L, vec3 H, float shininess) {
    if (dot(N, L) > 0.0) {
        return pow(max(dot(N, H), 0.0), shininess);
    }
    return 0.0;
}
#endif
