/* shadebook/common/constants.glsl: the constants every other file shares.
 * requires: WGSL (shadebook export's translation of the GLSL)
 * ref:      IEEE 754 binary32; ESSL 1.00 §4.5.2 (highp range at least 2^-62 .. 2^62)
 */
// Smallest denominator, length or distance treated as non-zero: 1e-6 is about 8 float ULPs of 1,
// so a value below it is rounding noise for unit-scale inputs (attenuation, lengths, det).
const SB_EPSILON: f32 = 1.0e-6;

// Floor for squared lengths and pow bases: 1e-18 is a normal float, and still representable
// in the smallest highp range ES 1.00 allows (2^-62 = 2.2e-19), so no GPU flushes it to zero.
const SB_TINY: f32 = 1.0e-18;

/* shadebook/common/safe.glsl: normalize and atan that never return NaN.
 * use:      fn sb_safeNormalize(v: vec3f, fallback: vec3f) -> vec3f
 * requires: WGSL (shadebook export's translation of the GLSL)
 * ref:      GLSL 4.60 §8.4 (normalize of a zero vector and atan(0, 0) are undefined)
 * domain:   sb_safeNormalize: v [-10, 10]; fallback [-1, 1]
 * edges:    sb_safeNormalize: v = 0
 * offdomain: sb_safeNormalize: |v|^2 <= SB_TINY (|v| <= 1e-9) gives fallback
 */
fn sb_safeNormalize3(v: vec3f, fallback: vec3f) -> vec3f {
    let l2: f32 = dot(v, v);
    if (l2 > SB_TINY) {
        return v * inverseSqrt(l2);
    } else {
        return fallback;
    }
}

/* shadebook/lighting/light_vector.glsl: the light and view vectors of a point in eye space, for point and directional lights.
 * use:      fn sb_isDirectional(lightPosition: vec4f) -> bool
 * use:      fn sb_lightVector(lightPosition: vec4f, position: vec3f) -> vec3f
 * use:      fn sb_lightDistance(lightPosition: vec4f, position: vec3f) -> f32
 * use:      fn sb_viewVector(position: vec3f) -> vec3f
 * requires: WGSL (shadebook export's translation of the GLSL)
 * ref:      the notes §3.1.3, §3.2 (3.2.4), (3.2.7) corrected; OpenGL 2.1 spec §2.14.1
 * domain:   sb_isDirectional: lightPosition [-10, 10]
 * domain:   sb_lightVector: lightPosition [-10, 10]; position [-10, 10]
 * domain:   sb_lightDistance: lightPosition [-10, 10]; position [-10, 10]
 * domain:   sb_viewVector: position [-10, 10]
 * edges:    sb_lightVector: lightPosition.w = 0
 * edges:    sb_lightDistance: lightPosition.w = 0
 * edges:    sb_viewVector: position = 0
 * offdomain: sb_lightVector: |w| <= SB_EPSILON counts as directional (w = 0); a light at the point itself gives vec3(0)
 * offdomain: sb_lightDistance: directional lights give 0
 * offdomain: sb_viewVector: the eye itself (position = 0) gives vec3(0, 0, 1), the direction back along OpenGL's view axis
 * corrects:  the notes' §3.2, (3.2.7), the view vector (correction 11 in glsl/README.md)
 */
// (3.1.3): a light position with w = 0 is a direction, the light infinitely far away.
fn sb_isDirectional(lightPosition: vec4f) -> bool {
    return abs(lightPosition.w) <= SB_EPSILON;
}

// (3.2.4): L = (l - v) / |l - v|, from the point v to the light at l = xyz / w; for a
// directional light L = xyz / |xyz|, the same at every point (OpenGL's convention: the
// position of a directional light is the direction towards it).
fn sb_lightVector(lightPosition: vec4f, position: vec3f) -> vec3f {
    let toLight: vec3f = select(lightPosition.xyz / lightPosition.w - position, lightPosition.xyz, sb_isDirectional(lightPosition));
    return sb_safeNormalize3(toLight, vec3f(0.0)); // light at the point: no direction
}

// d in (3.1.1): |l - v|; 0 for a directional light (its attenuation is 1).
fn sb_lightDistance(lightPosition: vec4f, position: vec3f) -> f32 {
    return select(length(lightPosition.xyz / lightPosition.w - position), 0.0, sb_isDirectional(lightPosition));
}

// (3.2.7) corrected: in eye space the eye is at the origin, so V = (0 - v) / |0 - v| = -v / |v|.
// The notes' V = -(-v) / |-v| = v / |v| points from the eye to the surface.
fn sb_viewVector(position: vec3f) -> vec3f {
    return sb_safeNormalize3(-position, vec3f(0.0, 0.0, 1.0));
}
