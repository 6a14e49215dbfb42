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
 * use:      fn sb_safePow(x: f32, y: f32) -> f32
 * requires: WGSL (shadebook export's translation of the GLSL)
 * ref:      GLSL 4.60 §8.4 (normalize of a zero vector and atan(0, 0) are undefined)
 * domain:   sb_safeNormalize: v [-10, 10]; fallback [-1, 1]
 * domain:   sb_safePow: x [0, 1]; y [0, 128]
 * edges:    sb_safeNormalize: v = 0
 * edges:    sb_safePow: x = 0; y = 0
 * offdomain: sb_safeNormalize: |v|^2 <= SB_TINY (|v| <= 1e-9) gives fallback
 * offdomain: sb_safePow: x <= SB_TINY (zero or negative) gives 0 for y > 0 and 1 for y <= 0 (0^0 = 1), instead of GLSL's undefined pow
 */
fn sb_safeNormalize3(v: vec3f, fallback: vec3f) -> vec3f {
    let l2: f32 = dot(v, v);
    if (l2 > SB_TINY) {
        return v * inverseSqrt(l2);
    } else {
        return fallback;
    }
}

// max(x, 0)^y with 0^y = 0 for y > 0 and 0^0 = 1: GLSL's pow is undefined for x < 0 and for
// x = 0, y <= 0. (Flooring x at a small constant instead would be wrong for small y: 1e-18^0.01 = 0.66.)
fn sb_safePow(x: f32, y: f32) -> f32 {
    if (x > SB_TINY) {
        return pow(x, y);
    } else {
        return select(1.0, 0.0, y > 0.0);
    }
}

/* shadebook/lighting/attenuation.glsl: distance and cone falloff of a light.
 * use:      fn sb_attenuation(d: f32, kc: f32, kl: f32, kq: f32) -> f32
 * use:      fn sb_spotFactor(L: vec3f, spotDirection: vec3f, exponent: f32, cosCutoff: f32) -> f32
 * requires: WGSL (shadebook export's translation of the GLSL)
 * ref:      the notes §3.1.1 (3.1.1), §3.1.2 (3.1.2); OpenGL 2.1 spec §2.14.1; Karis, Real Shading in Unreal Engine 4, SIGGRAPH 2013 course (windowed falloff)
 * domain:   sb_attenuation: d [0, 1000]; kc [0, 10]; kl [0, 10]; kq [0, 10]
 * domain:   sb_spotFactor: L unit; spotDirection unit; exponent [0, 128]; cosCutoff [-1, 1]
 * edges:    sb_attenuation: d = 0; kc = 0; kl = 0; kq = 0
 * edges:    sb_spotFactor: spotDirection = -L; spotDirection = L; exponent = 0; cosCutoff = -1
 * offdomain: sb_attenuation: all-zero coefficients (a denominator below SB_EPSILON) give 1/SB_EPSILON = 1e6, not Inf; negative values are off the domain
 * offdomain: sb_spotFactor: exponent 0 gives 1 everywhere, behind the spot too (0^0 = 1 via sb_safePow; OpenGL's uniform spot); cosCutoff <= -1 means no cone (OpenGL's 180 degree cutoff): 1; non-unit vectors: the cosine is clamped to 1 before the power (result in [0, 1])
 */
// (3.1.1): 1 / (kc + kl d + kq d^2), d the distance to the light.
fn sb_attenuation(d: f32, kc: f32, kl: f32, kq: f32) -> f32 {
    return 1.0 / max(kc + (kl + kq * d) * d, SB_EPSILON); // all-zero coefficients: finite, not Inf
}

// OpenGL's spot light: 0 outside the cone <-L, R> < cos(cutoff), the factor above inside; a
// cosCutoff of -1 (a 180 degree cutoff) is no spot light at all: 1.
fn sb_spotFactor_4(L: vec3f, spotDirection: vec3f, exponent: f32, cosCutoff: f32) -> f32 {
    if (cosCutoff <= -1.0) {
        return 1.0;
    }
    let c: f32 = dot(-L, spotDirection);
    if (c < cosCutoff) {
        return 0.0;
    } else {
        return sb_safePow(min(c, 1.0), exponent);
    }
}

/* shadebook/lighting/blinn_phong.glsl: Blinn-Phong's specular factor with the halfway vector, and its energy-normalised form.
 * use:      fn sb_halfway(L: vec3f, V: vec3f) -> vec3f
 * use:      fn sb_blinnPhong(N: vec3f, L: vec3f, V: vec3f, shininess: f32) -> f32
 * use:      fn sb_blinnPhongHalfway(N: vec3f, L: vec3f, H: vec3f, shininess: f32) -> f32
 * requires: WGSL (shadebook export's translation of the GLSL)
 * ref:      the notes §3.2 (3.2.8), (3.2.9); Blinn, Models of Light Reflection for Computer Synthesized Pictures, SIGGRAPH 1977; Giesen, The Blinn-Phong Normalization Zoo (2009)
 * domain:   sb_halfway: L unit; V unit
 * domain:   sb_blinnPhong: N unit; L unit; V unit; shininess [0, 128]
 * domain:   sb_blinnPhongHalfway: N unit; L unit; H unit; shininess [0, 128]
 * edges:    sb_halfway: V = -L; V = L
 * edges:    sb_blinnPhong: L = N; V = N; V = -L; shininess = 0
 * edges:    sb_blinnPhongHalfway: L = N; H = N; shininess = 0
 * offdomain: sb_halfway: V = -L has no halfway vector: vec3(0)
 * offdomain: sb_blinnPhong: 0 whenever dot(N, L) <= 0 (3.2.8); V = -L gives 0 (for shininess > 0); shininess 0 gives 1 on the lit side; a non-unit N: <N, H> is clamped to 1 before the power (result in [0, 1])
 * offdomain: sb_blinnPhongHalfway: 0 whenever dot(N, L) <= 0; shininess 0 gives 1 on the lit side; a non-unit H: <N, H> is clamped to 1 before the power
 * corrects:  the notes' §3.2, (3.2.8), "a more computationally efficient manner" (correction 13 in glsl/README.md)
 */
// (3.2.9): H = (L + V) / |L + V|.
fn sb_halfway(L: vec3f, V: vec3f) -> vec3f {
    return sb_safeNormalize3(L + V, vec3f(0.0)); // V = -L: no halfway direction
}

// (3.2.8) with the halfway vector given: max(<N, H>, 0)^shininess if <N, L> > 0, else 0. This is
// the form that is cheaper than Phong: for a directional light and a viewer at infinity H is one
// vector per light, computed once (sb_halfway, on the CPU or in the vertex shader), and what is
// left per sample is two dot products and the power. With H computed per sample it is not
// cheaper (`shadebook bench check`): its normalisation costs more than Phong's reflection.
fn sb_blinnPhongHalfway(N: vec3f, L: vec3f, H: vec3f, shininess: f32) -> f32 {
    if (dot(N, L) <= 0.0) {
        return 0.0;
    }
    return sb_safePow(min(dot(N, H), 1.0), shininess); // max(<N, H>, 0)^f; GLSL's pow(0, 0) is undefined
}

// (3.2.8), (3.2.9): the halfway vector of this L and V, then sb_blinnPhongHalfway.
fn sb_blinnPhong(N: vec3f, L: vec3f, V: vec3f, shininess: f32) -> f32 {
    return sb_blinnPhongHalfway(N, L, sb_halfway(L, V), shininess);
}

/* shadebook/lighting/lambert.glsl: Lambert's cosine law, the diffuse factor of the Phong equation.
 * use:      fn sb_lambert(N: vec3f, L: vec3f) -> f32
 * requires: WGSL (shadebook export's translation of the GLSL)
 * ref:      the notes §3.2 (3.2.3); OpenGL 2.1 spec §2.14.1
 * domain:   sb_lambert: N unit; L unit
 * edges:    sb_lambert: L = N; L = -N
 * offdomain: sb_lambert: non-unit N or L scale the result by |N| |L|; zero vectors give 0
 */
// max(<N, L>, 0): N the unit normal, L the unit vector from the surface to the light.
fn sb_lambert(N: vec3f, L: vec3f) -> f32 {
    return max(dot(N, L), 0.0);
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

/* shadebook/lighting/phong.glsl: Phong's specular factor with the reflected light vector.
 * use:      fn sb_phong(N: vec3f, L: vec3f, V: vec3f, shininess: f32) -> f32
 * requires: WGSL (shadebook export's translation of the GLSL)
 * ref:      the notes §3.2 (3.2.5), (3.2.6) corrected; Phong, Illumination for Computer Generated Pictures, CACM 18(6), 1975
 * domain:   sb_phong: N unit; L unit; V unit; shininess [0, 128]
 * edges:    sb_phong: L = N; V = L; V = N; shininess = 0
 * offdomain: sb_phong: 0 whenever dot(N, L) <= 0 (3.2.5); shininess 0 gives 1 on the lit side (0^0 = 1, via sb_safePow); negative shininess is off the domain (finite: 1 where <R, V> <= 0); non-unit vectors: <R, V> is clamped to 1 before the power, so the result stays in [0, 1]
 * corrects:  the notes' §3.2, (3.2.6), the reflection vector (correction 10 in glsl/README.md)
 */
// (3.2.5): max(<R, V>, 0)^shininess if <N, L> > 0, else 0.
fn sb_phong(N: vec3f, L: vec3f, V: vec3f, shininess: f32) -> f32 {
    if (dot(N, L) <= 0.0) {
        return 0.0; // light behind the surface: no highlight
    }
    let R: vec3f = reflect(-L, N);
    return sb_safePow(min(dot(R, V), 1.0), shininess); // max(<R, V>, 0)^f; GLSL's pow(0, 0) is undefined
}

/* shadebook/lighting/phong_model.glsl: the whole Phong lighting equation for one light, in eye space.
 * use:      struct sb_Light { vec4 position; vec4 ambient; vec4 diffuse; vec4 specular; vec3 spotDirection; float spotExponent; float spotCosCutoff; float constantAttenuation; float linearAttenuation; float quadraticAttenuation; }
 * use:      struct sb_Material { vec4 emission; vec4 ambient; vec4 diffuse; vec4 specular; float shininess; }
 * use:      fn sb_phongLight(light: sb_Light, material: sb_Material, position: vec3f, N: vec3f) -> vec3f
 * use:      fn sb_blinnPhongLight(light: sb_Light, material: sb_Material, position: vec3f, N: vec3f) -> vec3f
 * use:      fn sb_phongShade(light: sb_Light, material: sb_Material, sceneAmbient: vec4f, position: vec3f, N: vec3f) -> vec4f
 * use:      fn sb_blinnPhongShade(light: sb_Light, material: sb_Material, sceneAmbient: vec4f, position: vec3f, N: vec3f) -> vec4f
 * requires: WGSL (shadebook export's translation of the GLSL)
 * ref:      the notes §3.1, §3.2 (3.2.1) to (3.2.9), (3.2.2) corrected; OpenGL 2.1 spec §2.14.1 (equation 2.4)
 * domain:   sb_phongLight: light.position [-10, 10]; light.ambient [0, 1]; light.diffuse [0, 1]; light.specular [0, 1]; light.spotDirection unit; light.spotExponent [0, 128]; light.spotCosCutoff [-1, 1]; light.constantAttenuation [0, 10]; light.linearAttenuation [0, 10]; light.quadraticAttenuation [0, 10]; material.emission [0, 1]; material.ambient [0, 1]; material.diffuse [0, 1]; material.specular [0, 1]; material.shininess [0, 128]; position [-10, 10]; N unit
 * domain:   sb_blinnPhongLight: light.position [-10, 10]; light.ambient [0, 1]; light.diffuse [0, 1]; light.specular [0, 1]; light.spotDirection unit; light.spotExponent [0, 128]; light.spotCosCutoff [-1, 1]; light.constantAttenuation [0, 10]; light.linearAttenuation [0, 10]; light.quadraticAttenuation [0, 10]; material.emission [0, 1]; material.ambient [0, 1]; material.diffuse [0, 1]; material.specular [0, 1]; material.shininess [0, 128]; position [-10, 10]; N unit
 * domain:   sb_phongShade: light.position [-10, 10]; light.ambient [0, 1]; light.diffuse [0, 1]; light.specular [0, 1]; light.spotDirection unit; light.spotExponent [0, 128]; light.spotCosCutoff [-1, 1]; light.constantAttenuation [0, 10]; light.linearAttenuation [0, 10]; light.quadraticAttenuation [0, 10]; material.emission [0, 1]; material.ambient [0, 1]; material.diffuse [0, 1]; material.specular [0, 1]; material.shininess [0, 128]; sceneAmbient [0, 1]; position [-10, 10]; N unit
 * domain:   sb_blinnPhongShade: light.position [-10, 10]; light.ambient [0, 1]; light.diffuse [0, 1]; light.specular [0, 1]; light.spotDirection unit; light.spotExponent [0, 128]; light.spotCosCutoff [-1, 1]; light.constantAttenuation [0, 10]; light.linearAttenuation [0, 10]; light.quadraticAttenuation [0, 10]; material.emission [0, 1]; material.ambient [0, 1]; material.diffuse [0, 1]; material.specular [0, 1]; material.shininess [0, 128]; sceneAmbient [0, 1]; position [-10, 10]; N unit
 * edges:    sb_phongLight: light.position.w = 0; light.spotCosCutoff = -1; light.constantAttenuation = 0; light.linearAttenuation = 0; light.quadraticAttenuation = 0; N = 0
 * edges:    sb_blinnPhongLight: light.position.w = 0; light.spotCosCutoff = -1; light.constantAttenuation = 0; N = 0
 * edges:    sb_phongShade: light.position.w = 0; light.spotCosCutoff = -1; position = 0; N = 0
 * edges:    sb_blinnPhongShade: light.position.w = 0; light.spotCosCutoff = -1; position = 0; N = 0
 * offdomain: sb_phongLight: N need not be unit (it is normalised; a zero N lights only the ambient term); directional lights (|position.w| <= SB_EPSILON) are not attenuated; a light at the point itself gives L = 0 (ambient only); all-zero attenuation coefficients give the finite 1/SB_EPSILON
 * offdomain: sb_blinnPhongLight: as sb_phongLight
 * offdomain: sb_phongShade: as sb_phongLight; the eye at the point (position = 0) takes V = +z
 * offdomain: sb_blinnPhongShade: as sb_phongShade
 * corrects:  the notes' §3.2, (3.2.2), the ambient term (correction 9 in glsl/README.md)
 */
// The fields of gl_LightSourceParameters, in eye space. position.w = 0: directional light
// (xyz points towards it); spotCosCutoff = -1: no spot cone (OpenGL's 180 degree cutoff).
struct sb_Light {
    position: vec4f,
    ambient: vec4f,
    diffuse: vec4f,
    specular: vec4f,
    spotDirection: vec3f,
    spotExponent: f32,
    spotCosCutoff: f32,
    constantAttenuation: f32,
    linearAttenuation: f32,
    quadraticAttenuation: f32,
}

// The fields of gl_MaterialParameters. The notes' equation has no emission: leave it 0 for it.
struct sb_Material {
    emission: vec4f,
    ambient: vec4f,
    diffuse: vec4f,
    specular: vec4f,
    shininess: f32,
}

// One light's share: attenuation (3.1.1) times spot (3.1.2) times
// A_l A_m + D_l D_m max(<N, L>, 0) + S_l S_m spec (3.2.2 light part, 3.2.3, 3.2.5 or 3.2.8).
// The notes do not say which terms attenuation and spot scale; as in OpenGL, all three of the
// light's terms, its ambient included (the scene's ambient is not scaled).
fn sb_phongModel_light(light: sb_Light, material: sb_Material, position: vec3f, N: vec3f, blinn: bool) -> vec3f {
    let n: vec3f = sb_safeNormalize3(N, vec3f(0.0)); // interpolated normals are not unit
    let L: vec3f = sb_lightVector(light.position, position);
    let V: vec3f = sb_viewVector(position);
    var att: f32;
    if (sb_isDirectional(light.position)) {
        att = 1.0;
    } else {
        att = sb_attenuation(sb_lightDistance(light.position, position), light.constantAttenuation,
                         light.linearAttenuation, light.quadraticAttenuation);
    }
    let spot: f32 = sb_spotFactor_4(L, light.spotDirection, light.spotExponent, light.spotCosCutoff);
    var spec: f32;
    if (blinn) {
        spec = sb_blinnPhong(n, L, V, material.shininess);
    } else {
        spec = sb_phong(n, L, V, material.shininess);
    }
    return (att * spot) * (light.ambient.rgb * material.ambient.rgb
                           + light.diffuse.rgb * material.diffuse.rgb * sb_lambert(n, L)
                           + light.specular.rgb * material.specular.rgb * spec);
}

fn sb_phongLight(light: sb_Light, material: sb_Material, position: vec3f, N: vec3f) -> vec3f {
    return sb_phongModel_light(light, material, position, N, false);
}

fn sb_blinnPhongLight(light: sb_Light, material: sb_Material, position: vec3f, N: vec3f) -> vec3f {
    return sb_phongModel_light(light, material, position, N, true);
}

// (3.2.1) for one light: emission + A_s A_m + the light's share, with A_s the scene's ambient
// colour (gl_LightModel.ambient). The notes' A_s = gl_FrontLightModelProduct.sceneColor is
// already e_cm + A_s A_m: multiplying it by A_m again applies the material twice. The alpha is
// the material's diffuse alpha, as in OpenGL (summing RGBA terms would add up the alphas).
// For several lights add sb_phongLight of the others to the rgb.
fn sb_phongShade(light: sb_Light, material: sb_Material, sceneAmbient: vec4f, position: vec3f, N: vec3f) -> vec4f {
    let rgb: vec3f = material.emission.rgb + sceneAmbient.rgb * material.ambient.rgb
             + sb_phongLight(light, material, position, N);
    return vec4f(rgb, material.diffuse.a);
}

fn sb_blinnPhongShade(light: sb_Light, material: sb_Material, sceneAmbient: vec4f, position: vec3f, N: vec3f) -> vec4f {
    let rgb: vec3f = material.emission.rgb + sceneAmbient.rgb * material.ambient.rgb
             + sb_blinnPhongLight(light, material, position, N);
    return vec4f(rgb, material.diffuse.a);
}
