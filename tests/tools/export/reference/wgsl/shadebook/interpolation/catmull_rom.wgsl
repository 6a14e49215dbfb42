/* shadebook/common/constants.glsl: the constants every other file shares.
 * requires: WGSL (shadebook export's translation of the GLSL)
 * ref:      IEEE 754 binary32; ESSL 1.00 §4.5.2 (highp range at least 2^-62 .. 2^62)
 */
// Smallest denominator, length or distance treated as non-zero: 1e-6 is about 8 float ULPs of 1,
// so a value below it is rounding noise for unit-scale inputs (attenuation, lengths, det).
const SB_EPSILON: f32 = 1.0e-6;

/* shadebook/interpolation/catmull_rom.glsl: uniform Catmull-Rom splines, their tangent, and the centripetal variant.
 * use:      fn sb_catmullRom(p0: f32, p1: f32, p2: f32, p3: f32, t: f32) -> f32
 * use:      fn sb_catmullRom(p0: vec2f, p1: vec2f, p2: vec2f, p3: vec2f, t: f32) -> vec2f
 * use:      fn sb_catmullRom(p0: vec3f, p1: vec3f, p2: vec3f, p3: vec3f, t: f32) -> vec3f
 * use:      fn sb_catmullRom(p0: vec4f, p1: vec4f, p2: vec4f, p3: vec4f, t: f32) -> vec4f
 * use:      fn sb_catmullRomTangent(p0: f32, p1: f32, p2: f32, p3: f32, t: f32) -> f32
 * use:      fn sb_catmullRomTangent(p0: vec2f, p1: vec2f, p2: vec2f, p3: vec2f, t: f32) -> vec2f
 * use:      fn sb_catmullRomTangent(p0: vec3f, p1: vec3f, p2: vec3f, p3: vec3f, t: f32) -> vec3f
 * use:      fn sb_catmullRomTangent(p0: vec4f, p1: vec4f, p2: vec4f, p3: vec4f, t: f32) -> vec4f
 * use:      fn sb_catmullRomCentripetal(p0: vec2f, p1: vec2f, p2: vec2f, p3: vec2f, t: f32) -> vec2f
 * use:      fn sb_catmullRomCentripetal(p0: vec3f, p1: vec3f, p2: vec3f, p3: vec3f, t: f32) -> vec3f
 * use:      fn sb_catmullRomCentripetal(p0: vec4f, p1: vec4f, p2: vec4f, p3: vec4f, t: f32) -> vec4f
 * requires: WGSL (shadebook export's translation of the GLSL)
 * ref:      the notes §2.3 (2.3.1); Catmull and Rom (1974); Yuksel, Schaefer and Keyser, Parameterization and applications of Catmull-Rom curves, CAD 43(7), 2011; Barry and Goldman, SIGGRAPH 1988
 * domain:   sb_catmullRom: p0 [-10, 10]; p1 [-10, 10]; p2 [-10, 10]; p3 [-10, 10]; t [0, 1]
 * domain:   sb_catmullRomTangent: p0 [-10, 10]; p1 [-10, 10]; p2 [-10, 10]; p3 [-10, 10]; t [0, 1]
 * domain:   sb_catmullRomCentripetal: p0 [-10, 10]; p1 [-10, 10]; p2 [-10, 10]; p3 [-10, 10]; t [0, 1]
 * edges:    sb_catmullRom: t = 0; p2 = p1
 * edges:    sb_catmullRomTangent: t = 0
 * edges:    sb_catmullRomCentripetal: t = 0; p1 = p0; p2 = p1; p3 = p2
 * offdomain: sb_catmullRom: t outside [0, 1] extrapolates the cubic (finite)
 * offdomain: sb_catmullRomCentripetal: coincident neighbours (|p(i+1) - p(i)| < 1e-12) borrow the middle knot interval; p1 == p2 uses interval 1 (finite, but the segment is then not a point)
 */
// (2.3.1) in Horner form: p1 at t = 0, p2 at t = 1, tangent (p2 - p0) / 2 at p1 and (p3 - p1) / 2 at p2.
fn sb_catmullRom(p0: f32, p1: f32, p2: f32, p3: f32, t: f32) -> f32 {
    let c1: f32 = p2 - p0;
    let c2: f32 = 2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3;
    let c3: f32 = 3.0 * (p1 - p2) + p3 - p0;
    return 0.5 * (2.0 * p1 + t * (c1 + t * (c2 + t * c3)));
}

// d/dt of (2.3.1).
fn sb_catmullRomTangent(p0: f32, p1: f32, p2: f32, p3: f32, t: f32) -> f32 {
    let c1: f32 = p2 - p0;
    let c2: f32 = 2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3;
    let c3: f32 = 3.0 * (p1 - p2) + p3 - p0;
    return 0.5 * c1 + t * (c2 + 1.5 * t * c3);
}

// (2.3.1) in Horner form: p1 at t = 0, p2 at t = 1, tangent (p2 - p0) / 2 at p1 and (p3 - p1) / 2 at p2.
fn sb_catmullRom2(p0: vec2f, p1: vec2f, p2: vec2f, p3: vec2f, t: f32) -> vec2f {
    let c1: vec2f = p2 - p0;
    let c2: vec2f = 2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3;
    let c3: vec2f = 3.0 * (p1 - p2) + p3 - p0;
    return 0.5 * (2.0 * p1 + t * (c1 + t * (c2 + t * c3)));
}

// d/dt of (2.3.1).
fn sb_catmullRomTangent2(p0: vec2f, p1: vec2f, p2: vec2f, p3: vec2f, t: f32) -> vec2f {
    let c1: vec2f = p2 - p0;
    let c2: vec2f = 2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3;
    let c3: vec2f = 3.0 * (p1 - p2) + p3 - p0;
    return 0.5 * c1 + t * (c2 + 1.5 * t * c3);
}

// (2.3.1) in Horner form: p1 at t = 0, p2 at t = 1, tangent (p2 - p0) / 2 at p1 and (p3 - p1) / 2 at p2.
fn sb_catmullRom3(p0: vec3f, p1: vec3f, p2: vec3f, p3: vec3f, t: f32) -> vec3f {
    let c1: vec3f = p2 - p0;
    let c2: vec3f = 2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3;
    let c3: vec3f = 3.0 * (p1 - p2) + p3 - p0;
    return 0.5 * (2.0 * p1 + t * (c1 + t * (c2 + t * c3)));
}

// d/dt of (2.3.1).
fn sb_catmullRomTangent3(p0: vec3f, p1: vec3f, p2: vec3f, p3: vec3f, t: f32) -> vec3f {
    let c1: vec3f = p2 - p0;
    let c2: vec3f = 2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3;
    let c3: vec3f = 3.0 * (p1 - p2) + p3 - p0;
    return 0.5 * c1 + t * (c2 + 1.5 * t * c3);
}

// (2.3.1) in Horner form: p1 at t = 0, p2 at t = 1, tangent (p2 - p0) / 2 at p1 and (p3 - p1) / 2 at p2.
fn sb_catmullRom4(p0: vec4f, p1: vec4f, p2: vec4f, p3: vec4f, t: f32) -> vec4f {
    let c1: vec4f = p2 - p0;
    let c2: vec4f = 2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3;
    let c3: vec4f = 3.0 * (p1 - p2) + p3 - p0;
    return 0.5 * (2.0 * p1 + t * (c1 + t * (c2 + t * c3)));
}

// d/dt of (2.3.1).
fn sb_catmullRomTangent4(p0: vec4f, p1: vec4f, p2: vec4f, p3: vec4f, t: f32) -> vec4f {
    let c1: vec4f = p2 - p0;
    let c2: vec4f = 2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3;
    let c3: vec4f = 3.0 * (p1 - p2) + p3 - p0;
    return 0.5 * c1 + t * (c2 + 1.5 * t * c3);
}

// Centripetal Catmull-Rom (alpha = 1/2): knots spaced by |p(i+1) - p(i)|^(1/2). Evaluated as the
// cubic Hermite segment p1 -> p2 whose tangents are the non-uniform Catmull-Rom tangents scaled to
// t in [0, 1]; equal to the Barry-Goldman pyramid. No cusps or self-intersections within a segment.
fn sb_catmullRomCentripetal2(p0: vec2f, p1: vec2f, p2: vec2f, p3: vec2f, t: f32) -> vec2f {
    var d0: f32 = sqrt(length(p1 - p0));
    var d1: f32 = sqrt(length(p2 - p1));
    var d2: f32 = sqrt(length(p3 - p2));
    // coincident points have no knot interval: borrow the middle one (or 1 when p1 == p2)
    if (d1 < SB_EPSILON) { d1 = 1.0; }
    if (d0 < SB_EPSILON) { d0 = d1; }
    if (d2 < SB_EPSILON) { d2 = d1; }
    let m1: vec2f = ((p1 - p0) / d0 - (p2 - p0) / (d0 + d1) + (p2 - p1) / d1) * d1;
    let m2: vec2f = ((p2 - p1) / d1 - (p3 - p1) / (d1 + d2) + (p3 - p2) / d2) * d1;
    let c2: vec2f = 3.0 * (p2 - p1) - 2.0 * m1 - m2;
    let c3: vec2f = 2.0 * (p1 - p2) + m1 + m2;
    return p1 + t * (m1 + t * (c2 + t * c3));
}

// Centripetal Catmull-Rom (alpha = 1/2): knots spaced by |p(i+1) - p(i)|^(1/2). Evaluated as the
// cubic Hermite segment p1 -> p2 whose tangents are the non-uniform Catmull-Rom tangents scaled to
// t in [0, 1]; equal to the Barry-Goldman pyramid. No cusps or self-intersections within a segment.
fn sb_catmullRomCentripetal3(p0: vec3f, p1: vec3f, p2: vec3f, p3: vec3f, t: f32) -> vec3f {
    var d0: f32 = sqrt(length(p1 - p0));
    var d1: f32 = sqrt(length(p2 - p1));
    var d2: f32 = sqrt(length(p3 - p2));
    // coincident points have no knot interval: borrow the middle one (or 1 when p1 == p2)
    if (d1 < SB_EPSILON) { d1 = 1.0; }
    if (d0 < SB_EPSILON) { d0 = d1; }
    if (d2 < SB_EPSILON) { d2 = d1; }
    let m1: vec3f = ((p1 - p0) / d0 - (p2 - p0) / (d0 + d1) + (p2 - p1) / d1) * d1;
    let m2: vec3f = ((p2 - p1) / d1 - (p3 - p1) / (d1 + d2) + (p3 - p2) / d2) * d1;
    let c2: vec3f = 3.0 * (p2 - p1) - 2.0 * m1 - m2;
    let c3: vec3f = 2.0 * (p1 - p2) + m1 + m2;
    return p1 + t * (m1 + t * (c2 + t * c3));
}

// Centripetal Catmull-Rom (alpha = 1/2): knots spaced by |p(i+1) - p(i)|^(1/2). Evaluated as the
// cubic Hermite segment p1 -> p2 whose tangents are the non-uniform Catmull-Rom tangents scaled to
// t in [0, 1]; equal to the Barry-Goldman pyramid. No cusps or self-intersections within a segment.
fn sb_catmullRomCentripetal4(p0: vec4f, p1: vec4f, p2: vec4f, p3: vec4f, t: f32) -> vec4f {
    var d0: f32 = sqrt(length(p1 - p0));
    var d1: f32 = sqrt(length(p2 - p1));
    var d2: f32 = sqrt(length(p3 - p2));
    // coincident points have no knot interval: borrow the middle one (or 1 when p1 == p2)
    if (d1 < SB_EPSILON) { d1 = 1.0; }
    if (d0 < SB_EPSILON) { d0 = d1; }
    if (d2 < SB_EPSILON) { d2 = d1; }
    let m1: vec4f = ((p1 - p0) / d0 - (p2 - p0) / (d0 + d1) + (p2 - p1) / d1) * d1;
    let m2: vec4f = ((p2 - p1) / d1 - (p3 - p1) / (d1 + d2) + (p3 - p2) / d2) * d1;
    let c2: vec4f = 3.0 * (p2 - p1) - 2.0 * m1 - m2;
    let c3: vec4f = 2.0 * (p1 - p2) + m1 + m2;
    return p1 + t * (m1 + t * (c2 + t * c3));
}
