/* shadebook/common/constants.glsl: the constants every other file shares.
 * requires: HLSL, shader model 5.0 and later (shadebook export's translation of the GLSL)
 * ref:      IEEE 754 binary32; ESSL 1.00 §4.5.2 (highp range at least 2^-62 .. 2^62)
 */
#ifndef SB_EPSILON
// Smallest denominator, length or distance treated as non-zero: 1e-6 is about 8 float ULPs of 1,
// so a value below it is rounding noise for unit-scale inputs (attenuation, lengths, det).
#define SB_EPSILON 1.0e-6f
#endif

/* shadebook/geometry/heightfield.glsl: normals of a heightfield y = h(x, z) sampled on a grid.
 * use:      float3 sb_heightfieldNormal(float hL, float hR, float hD, float hU, float2 spacing)
 * use:      float3 sb_heightfieldNormalForward(float h, float hR, float hU, float2 spacing)
 * requires: HLSL, shader model 5.0 and later (shadebook export's translation of the GLSL)
 * ref:      the notes §1.2.2 (the code there, corrected: sign, grid spacing, normalisation)
 * domain:   sb_heightfieldNormal: hL [-100, 100]; hR [-100, 100]; hD [-100, 100]; hU [-100, 100]; spacing [0.01, 10]
 * domain:   sb_heightfieldNormalForward: h [-100, 100]; hR [-100, 100]; hU [-100, 100]; spacing [0.01, 10]
 * edges:    sb_heightfieldNormal: hR = hL; hU = hD
 * edges:    sb_heightfieldNormalForward: hR = h; hU = h
 * offdomain: sb_heightfieldNormal: spacing components below SB_EPSILON (zero or negative) are taken as SB_EPSILON; y = 1 before normalising, so the result is always a unit vector with y > 0
 * offdomain: sb_heightfieldNormalForward: as sb_heightfieldNormal
 * corrects:  the notes' §1.2.2, the heightfield code (correction 3 in glsl/README.md)
 */
#ifndef SHADEBOOK_sb_heightfieldNormal_float_float_float_float_vec2
#define SHADEBOOK_sb_heightfieldNormal_float_float_float_float_vec2
// The surface y = h(x, z) has the upward normal (-dh/dx, 1, -dh/dz) / |...|. hL, hR are the
// heights at x - dx and x + dx, hD, hU at z - dz and z + dz; spacing = (dx, dz) in the units of h.
// Central differences: dh/dx ~ (hR - hL) / (2 dx), exact for quadratic h, error O(dx^2).
float3 sb_heightfieldNormal(float hL, float hR, float hD, float hU, float2 spacing) {
    float2 s = max(spacing, float2(SB_EPSILON, SB_EPSILON)); // zero spacing: huge slope, still finite
    return normalize(float3((hL - hR) / (2.0f * s.x), 1.0f, (hD - hU) / (2.0f * s.y)));
}
#endif

#ifndef SHADEBOOK_sb_heightfieldNormalForward_float_float_float_vec2
#define SHADEBOOK_sb_heightfieldNormalForward_float_float_float_vec2
// Forward differences, as the notes' code: h at (x, z), hR at x + dx, hU at z + dz; error O(dx).
float3 sb_heightfieldNormalForward(float h, float hR, float hU, float2 spacing) {
    float2 s = max(spacing, float2(SB_EPSILON, SB_EPSILON));
    return normalize(float3((h - hR) / s.x, 1.0f, (h - hU) / s.y));
}
#endif
