/* shadebook/common/constants.glsl: the constants every other file shares.
 * requires: GLSL 1.10 / ES 1.00 and later
 * targets:  gl110 gl120 gl330 gl450 es100 es300 vk450
 * ref:      IEEE 754 binary32; ESSL 1.00 §4.5.2 (highp range at least 2^-62 .. 2^62)
 */
#ifndef SB_TINY
// Floor for squared lengths and pow bases: 1e-18 is a normal float, and still representable
// in the smallest highp range ES 1.00 allows (2^-62 = 2.2e-19), so no GPU flushes it to zero.
#define SB_TINY 1.0e-18
#endif

/* shadebook/common/safe.glsl: normalize and atan that never return NaN.
 * use:      vec3 sb_safeNormalize(vec3 v, vec3 fallback)
 * requires: GLSL 1.10 / ES 1.00 and later
 * targets:  gl110 gl120 gl330 gl450 es100 es300 vk450
 * ref:      GLSL 4.60 §8.4 (normalize of a zero vector and atan(0, 0) are undefined)
 * domain:   sb_safeNormalize: v [-10, 10]; fallback [-1, 1]
 * edges:    sb_safeNormalize: v = 0
 * offdomain: sb_safeNormalize: |v|^2 <= SB_TINY (|v| <= 1e-9) gives fallback
 */
#ifndef SHADEBOOK_sb_safeNormalize_vec3_vec3
#define SHADEBOOK_sb_safeNormalize_vec3_vec3
vec3 sb_safeNormalize(vec3 v, vec3 fallback) {
    float l2 = dot(v, v);
    return l2 > SB_TINY ? v * inversesqrt(l2) : fallback;
}
#endif

/* shadebook/geometry/vertex_normal.glsl: a vertex normal as the normalised sum of its faces' normals.
 * use:      vec3 sb_vertexNormal(vec3 normalSum)
 * use:      vec3 sb_vertexNormal(vec3 n1, vec3 n2, vec3 n3)
 * use:      vec3 sb_vertexNormal(vec3 n1, vec3 n2, vec3 n3, vec3 n4)
 * use:      vec3 sb_vertexNormal(vec3 n1, vec3 n2, vec3 n3, vec3 n4, vec3 n5, vec3 n6)
 * requires: GLSL 1.10 / ES 1.00 and later
 * targets:  gl110 gl120 gl330 gl450 es100 es300 vk450
 * ref:      the notes §1.2.1 (1.2.2), with (1.2.1) or (1.2.3) face normals
 * domain:   sb_vertexNormal: normalSum [-10, 10]; n1 unit; n2 unit; n3 unit; n4 unit; n5 unit; n6 unit
 * edges:    sb_vertexNormal: normalSum = 0; n2 = -n1
 * offdomain: sb_vertexNormal: a zero sum (no faces, or faces that cancel) gives vec3(0)
 */
#ifndef SHADEBOOK_sb_vertexNormal_vec3
#define SHADEBOOK_sb_vertexNormal_vec3
// (1.2.2): N_v = sum N_i / |sum N_i|. The weighting is the face normals': unit normals from
// sb_triangleNormal weight every face equally, sb_triangleNormalArea weights them by area.
// Accumulate any number of faces into normalSum in a loop, or pass up to six directly.
vec3 sb_vertexNormal(vec3 normalSum) {
    return sb_safeNormalize(normalSum, vec3(0.0)); // faces that cancel have no average direction
}
#endif

#ifndef SHADEBOOK_sb_vertexNormal_vec3_vec3_vec3
#define SHADEBOOK_sb_vertexNormal_vec3_vec3_vec3
vec3 sb_vertexNormal(vec3 n1, vec3 n2, vec3 n3) {
    return sb_vertexNormal(n1 + n2 + n3);
}
#endif

#ifndef SHADEBOOK_sb_vertexNormal_vec3_vec3_vec3_vec3
#define SHADEBOOK_sb_vertexNormal_vec3_vec3_vec3_vec3
vec3 sb_vertexNormal(vec3 n1, vec3 n2, vec3 n3, vec3 n4) {
    return sb_vertexNormal(n1 + n2 + n3 + n4);
}
#endif

#ifndef SHADEBOOK_sb_vertexNormal_vec3_vec3_vec3_vec3_vec3_vec3
#define SHADEBOOK_sb_vertexNormal_vec3_vec3_vec3_vec3_vec3_vec3
vec3 sb_vertexNormal(vec3 n1, vec3 n2, vec3 n3, vec3 n4, vec3 n5, vec3 n6) {
    return sb_vertexNormal(n1 + n2 + n3 + n4 + n5 + n6);
}
#endif
