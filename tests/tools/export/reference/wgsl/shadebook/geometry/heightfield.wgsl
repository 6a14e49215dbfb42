/* shadebook/common/constants.glsl: the constants every other file shares.
 * requires: WGSL (shadebook export's translation of the GLSL)
 * ref:      IEEE 754 binary32; ESSL 1.00 §4.5.2 (highp range at least 2^-62 .. 2^62)
 */
// Smallest denominator, length or distance treated as non-zero: 1e-6 is about 8 float ULPs of 1,
// so a value below it is rounding noise for unit-scale inputs (attenuation, lengths, det).
const SB_EPSILON: f32 = 1.0e-6;

/* shadebook/geometry/heightfield.glsl: normals of a heightfield y = h(x, z) sampled on a grid.
 * use:      fn sb_heightfieldNormal(hL: f32, hR: f32, hD: f32, hU: f32, spacing: vec2f) -> vec3f
 * use:      fn sb_heightfieldNormalForward(h: f32, hR: f32, hU: f32, spacing: vec2f) -> vec3f
 * requires: WGSL (shadebook export's translation of the GLSL)
 * ref:      the notes §1.2.2 (the code there, corrected: sign, grid spacing, normalisation)
 * domain:   sb_heightfieldNormal: hL [-100, 100]; hR [-100, 100]; hD [-100, 100]; hU [-100, 100]; spacing [0.01, 10]
 * domain:   sb_heightfieldNormalForward: h [-100, 100]; hR [-100, 100]; hU [-100, 100]; spacing [0.01, 10]
 * edges:    sb_heightfieldNormal: hR = hL; hU = hD
 * edges:    sb_heightfieldNormalForward: hR = h; hU = h
 * offdomain: sb_heightfieldNormal: spacing components below SB_EPSILON (zero or negative) are taken as SB_EPSILON; y = 1 before normalising, so the result is always a unit vector with y > 0
 * offdomain: sb_heightfieldNormalForward: as sb_heightfieldNormal
 * corrects:  the notes' §1.2.2, the heightfield code (correction 3 in glsl/README.md)
 */
// The surface y = h(x, z) has the upward normal (-dh/dx, 1, -dh/dz) / |...|. hL, hR are the
// heights at x - dx and x + dx, hD, hU at z - dz and z + dz; spacing = (dx, dz) in the units of h.
// Central differences: dh/dx ~ (hR - hL) / (2 dx), exact for quadratic h, error O(dx^2).
fn sb_heightfieldNormal(hL: f32, hR: f32, hD: f32, hU: f32, spacing: vec2f) -> vec3f {
    let s: vec2f = max(spacing, vec2f(SB_EPSILON)); // zero spacing: huge slope, still finite
    return normalize(vec3f((hL - hR) / (2.0 * s.x), 1.0, (hD - hU) / (2.0 * s.y)));
}

// Forward differences, as the notes' code: h at (x, z), hR at x + dx, hU at z + dz; error O(dx).
fn sb_heightfieldNormalForward(h: f32, hR: f32, hU: f32, spacing: vec2f) -> vec3f {
    let s: vec2f = max(spacing, vec2f(SB_EPSILON));
    return normalize(vec3f((h - hR) / s.x, 1.0, (h - hU) / s.y));
}
