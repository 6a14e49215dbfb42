/* shadebook/common/constants.glsl: the constants every other file shares.
 * requires: WGSL (shadebook export's translation of the GLSL)
 * ref:      IEEE 754 binary32; ESSL 1.00 §4.5.2 (highp range at least 2^-62 .. 2^62)
 */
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

/* shadebook/geometry/vertex_normal.glsl: a vertex normal as the normalised sum of its faces' normals.
 * use:      fn sb_vertexNormal(normalSum: vec3f) -> vec3f
 * use:      fn sb_vertexNormal(n1: vec3f, n2: vec3f, n3: vec3f) -> vec3f
 * use:      fn sb_vertexNormal(n1: vec3f, n2: vec3f, n3: vec3f, n4: vec3f) -> vec3f
 * use:      fn sb_vertexNormal(n1: vec3f, n2: vec3f, n3: vec3f, n4: vec3f, n5: vec3f, n6: vec3f) -> vec3f
 * requires: WGSL (shadebook export's translation of the GLSL)
 * ref:      the notes §1.2.1 (1.2.2), with (1.2.1) or (1.2.3) face normals
 * domain:   sb_vertexNormal: normalSum [-10, 10]; n1 unit; n2 unit; n3 unit; n4 unit; n5 unit; n6 unit
 * edges:    sb_vertexNormal: normalSum = 0; n2 = -n1
 * offdomain: sb_vertexNormal: a zero sum (no faces, or faces that cancel) gives vec3(0)
 */
// (1.2.2): N_v = sum N_i / |sum N_i|. The weighting is the face normals': unit normals from
// sb_triangleNormal weight every face equally, sb_triangleNormalArea weights them by area.
// Accumulate any number of faces into normalSum in a loop, or pass up to six directly.
fn sb_vertexNormal_1(normalSum: vec3f) -> vec3f {
    return sb_safeNormalize3(normalSum, vec3f(0.0)); // faces that cancel have no average direction
}

fn sb_vertexNormal_3(n1: vec3f, n2: vec3f, n3: vec3f) -> vec3f {
    return sb_vertexNormal_1(n1 + n2 + n3);
}

fn sb_vertexNormal_4(n1: vec3f, n2: vec3f, n3: vec3f, n4: vec3f) -> vec3f {
    return sb_vertexNormal_1(n1 + n2 + n3 + n4);
}

fn sb_vertexNormal_6(n1: vec3f, n2: vec3f, n3: vec3f, n4: vec3f, n5: vec3f, n6: vec3f) -> vec3f {
    return sb_vertexNormal_1(n1 + n2 + n3 + n4 + n5 + n6);
}
