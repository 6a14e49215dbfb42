/* shadebook/lighting/fixed_function.glsl: OpenGL 2.1's fixed-function lighting, as shader functions.
 * use:      fn sb_ffFaceMaterial(model: sb_FFLightModel, front: sb_FFMaterial, back: sb_FFMaterial, color: vec4f, frontFacing: bool) -> sb_FFMaterial
 * use:      fn sb_ffFaceNormal(model: sb_FFLightModel, N: vec3f, frontFacing: bool) -> vec3f
 * use:      fn sb_ffBegin(model: sb_FFLightModel, material: sb_FFMaterial) -> sb_FFColor
 * use:      fn sb_ffAddLight(acc: sb_FFColor, model: sb_FFLightModel, material: sb_FFMaterial, light: sb_FFLight, P: vec3f, N: vec3f) -> sb_FFColor
 * use:      fn sb_ffSceneColor(model: sb_FFLightModel, material: sb_FFMaterial) -> vec4f
 * use:      fn sb_ffAttenuation(light: sb_FFLight, d: f32) -> f32
 * use:      fn sb_ffSpotFactor(light: sb_FFLight, VP: vec3f) -> f32
 * use:      fn sb_ffSpotCosCutoff(spotCutoff: f32) -> f32
 * use:      fn sb_ffTrackColor(model: sb_FFLightModel, material: sb_FFMaterial, color: vec4f, back: bool) -> sb_FFMaterial
 * options:  SB_FF_MAX_LIGHTS (8, as GL_MAX_LIGHTS); SB_FF_UNIFORM_BLOCK (0); SB_FF_BLOCK_QUALIFIER (the block's layout and
 *           storage qualifiers: std140, and set 0 / binding SB_FF_BINDING (0) under Vulkan)
 * requires: WGSL (shadebook export's translation of the GLSL)
 * ref:      OpenGL 2.1 spec §2.14.1 (Lighting), §2.14.2 (Lighting Parameter Specification), §2.14.3 (ColorMaterial);
 *           the notes §3.1, §3.2 (the same model, written for one light)
 * domain:   sb_ffFaceMaterial: model.ambient [0, 1]; model.localViewer any; model.twoSide any; model.separateSpecular any; model.colorMaterial [0, 5]; model.colorMaterialFace [1, 3]; front.emission [0, 1]; front.ambient [0, 1]; front.diffuse [0, 1]; front.specular [0, 1]; front.shininess [0, 128]; back.emission [0, 1]; back.ambient [0, 1]; back.diffuse [0, 1]; back.specular [0, 1]; back.shininess [0, 128]; color [0, 1]; frontFacing any
 * domain:   sb_ffFaceNormal: model.ambient [0, 1]; model.localViewer any; model.twoSide any; model.separateSpecular any; model.colorMaterial [0, 5]; model.colorMaterialFace [1, 3]; N unit; frontFacing any
 * domain:   sb_ffBegin: model.ambient [0, 1]; model.localViewer any; model.twoSide any; model.separateSpecular any; model.colorMaterial [0, 5]; model.colorMaterialFace [1, 3]; material.emission [0, 1]; material.ambient [0, 1]; material.diffuse [0, 1]; material.specular [0, 1]; material.shininess [0, 128]
 * domain:   sb_ffAddLight: acc.primary [0, 4]; acc.secondary [0, 4]; model.ambient [0, 1]; model.localViewer any; model.twoSide any; model.separateSpecular any; model.colorMaterial [0, 5]; model.colorMaterialFace [1, 3]; material.emission [0, 1]; material.ambient [0, 1]; material.diffuse [0, 1]; material.specular [0, 1]; material.shininess [0, 128]; light.ambient [0, 1]; light.diffuse [0, 1]; light.specular [0, 1]; light.position [-10, 10]; light.spotDirection unit; light.spotExponent [0, 128]; light.spotCutoff [0, 90]; light.spotCosCutoff [0, 1]; light.constantAttenuation [0, 4]; light.linearAttenuation [0, 4]; light.quadraticAttenuation [0, 4]; P [-10, 10]; N unit
 * domain:   sb_ffSceneColor: model.ambient [0, 1]; model.localViewer any; model.twoSide any; model.separateSpecular any; model.colorMaterial [0, 5]; model.colorMaterialFace [1, 3]; material.emission [0, 1]; material.ambient [0, 1]; material.diffuse [0, 1]; material.specular [0, 1]; material.shininess [0, 128]
 * domain:   sb_ffAttenuation: light.ambient [0, 1]; light.diffuse [0, 1]; light.specular [0, 1]; light.position [-10, 10]; light.spotDirection unit; light.spotExponent [0, 128]; light.spotCutoff [0, 90]; light.spotCosCutoff [0, 1]; light.constantAttenuation [0, 4]; light.linearAttenuation [0, 4]; light.quadraticAttenuation [0, 4]; d [0, 100]
 * domain:   sb_ffSpotFactor: light.ambient [0, 1]; light.diffuse [0, 1]; light.specular [0, 1]; light.position [-10, 10]; light.spotDirection unit; light.spotExponent [0, 128]; light.spotCutoff [0, 90]; light.spotCosCutoff [0, 1]; light.constantAttenuation [0, 4]; light.linearAttenuation [0, 4]; light.quadraticAttenuation [0, 4]; VP unit
 * domain:   sb_ffSpotCosCutoff: spotCutoff [0, 90]
 * domain:   sb_ffTrackColor: model.ambient [0, 1]; model.localViewer any; model.twoSide any; model.separateSpecular any; model.colorMaterial [0, 5]; model.colorMaterialFace [1, 3]; material.emission [0, 1]; material.ambient [0, 1]; material.diffuse [0, 1]; material.specular [0, 1]; material.shininess [0, 128]; color [0, 1]; back any
 * edges:    sb_ffAttenuation: d = 0
 * edges:    sb_ffSpotCosCutoff: spotCutoff = 0
 * offdomain: sb_ffAttenuation: kc + kl d + kq d^2 below SB_TINY (all coefficients zero: Inf in GL) gives 1 / SB_TINY, finite
 * offdomain: sb_ffSpotFactor: a cutoff of 180 or more gives 1 (no cone); a zero spot direction is taken as (0, 0, -1), GL's default; 0^0 is 1
 * offdomain: sb_ffSpotCosCutoff: 180 (no cone) gives -1
 * offdomain: sb_ffAddLight: P at a positional light gives a zero light vector (no diffuse or specular, ambient kept); a zero L + V gives no highlight; shininess is clamped to [0, 128] as glMaterial requires
 * offdomain: sb_ffTrackColor: an unknown mode or face leaves the material as it is
 */
const SB_FF_MAX_LIGHTS: i32 = 8;
const SB_FF_UNIFORM_BLOCK: i32 = 0;
const SB_FF_BINDING: i32 = 0;

/* shadebook/common/constants.glsl: the constants every other file shares.
 * requires: WGSL (shadebook export's translation of the GLSL)
 * ref:      IEEE 754 binary32; ESSL 1.00 §4.5.2 (highp range at least 2^-62 .. 2^62)
 */
const SB_PI: f32 = 3.14159265358979323846;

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

// glColorMaterial's modes (GL_AMBIENT .. GL_AMBIENT_AND_DIFFUSE) and faces, as small integers.
const SB_FF_COLOR_MATERIAL_NONE: i32 = 0;
const SB_FF_COLOR_MATERIAL_AMBIENT: i32 = 1;
const SB_FF_COLOR_MATERIAL_DIFFUSE: i32 = 2;
const SB_FF_COLOR_MATERIAL_AMBIENT_AND_DIFFUSE: i32 = 3;
const SB_FF_COLOR_MATERIAL_EMISSION: i32 = 4;
const SB_FF_COLOR_MATERIAL_SPECULAR: i32 = 5;
const SB_FF_FACE_FRONT: i32 = 1;
const SB_FF_FACE_BACK: i32 = 2;
const SB_FF_FACE_FRONT_AND_BACK: i32 = 3;

// glLight*: one light, in eye space (glLightfv transforms position and spot direction by the
// modelview matrix current at the call). std140: 7 vec4 slots.
struct sb_FFLight {
    ambient: vec4f,               // a_cli, GL default (0, 0, 0, 1)
    diffuse: vec4f,               // d_cli
    specular: vec4f,              // s_cli
    position: vec4f,              // P_pli; w = 0: a directional light toward xyz
    spotDirection: vec3f,         // s_dli, GL default (0, 0, -1)
    spotExponent: f32,            // s_rli in [0, 128]
    spotCutoff: f32,              // c_rli in degrees: [0, 90], or 180 for no cone
    spotCosCutoff: f32,           // cos(c_rli), as gl_LightSource[i].spotCosCutoff: sb_ffSpotCosCutoff
    constantAttenuation: f32,     // k_0i
    linearAttenuation: f32,       // k_1i
    quadraticAttenuation: f32,    // k_2i
}

// glMaterial*: one face's material. std140: 5 vec4 slots.
struct sb_FFMaterial {
    emission: vec4f,  // e_cm
    ambient: vec4f,   // a_cm
    diffuse: vec4f,   // d_cm; its alpha is the lit alpha
    specular: vec4f,  // s_cm
    shininess: f32, // s_rm in [0, 128]
}

// glLightModel* and glColorMaterial.
struct sb_FFLightModel {
    ambient: vec4f,          // a_cs, GL_LIGHT_MODEL_AMBIENT
    localViewer: bool,       // GL_LIGHT_MODEL_LOCAL_VIEWER
    twoSide: bool,           // GL_LIGHT_MODEL_TWO_SIDE
    separateSpecular: bool,  // GL_LIGHT_MODEL_COLOR_CONTROL == GL_SEPARATE_SPECULAR_COLOR
    colorMaterial: i32,      // SB_FF_COLOR_MATERIAL_*: NONE when GL_COLOR_MATERIAL is disabled
    colorMaterialFace: i32,  // SB_FF_FACE_*
}

// What lighting produces for one vertex: GL's primary and secondary colours.
struct sb_FFColor {
    primary: vec4f,
    secondary: vec4f,
}

// x^y with 0^0 = 1, the limit the spec's (N . h)^0 = 1 implies; GLSL leaves pow(0, y) undefined.
fn sb_fixedFunction_pow(x: f32, y: f32) -> f32 {
    if (x > 0.0) {
        return pow(x, y);
    } else {
        return select(1.0, 0.0, y > 0.0);
    }
}

// e_cm + a_cm * a_cs: the scene colour (the notes' A_s A_m, gl_FrontLightModelProduct.sceneColor).
fn sb_ffSceneColor(model: sb_FFLightModel, material: sb_FFMaterial) -> vec4f {
    return vec4f(material.emission.rgb + model.ambient.rgb * material.ambient.rgb, material.diffuse.a);
}

// (2.4 of the spec; the notes' 3.1.1): 1 / (k0 + k1 d + k2 d^2), the sum as a dot product as Mesa
// forms it. The floor keeps all-zero coefficients finite.
fn sb_ffAttenuation(light: sb_FFLight, d: f32) -> f32 {
    let k: vec3f = vec3f(light.constantAttenuation, light.linearAttenuation, light.quadraticAttenuation);
    return 1.0 / max(dot(k, vec3f(1.0, d, d * d)), SB_TINY);
}

// The spot factor for the unit vector VP from the vertex to the light (the notes' 3.1.2 numerator):
// (-VP . s)^s_rl when -VP . s >= cos(cutoff), else 0; 1 for a cutoff of 180 (no cone).
fn sb_ffSpotFactor(light: sb_FFLight, VP: vec3f) -> f32 {
    var spot: f32 = 1.0; // one return: llvmpipe (Mesa 22.3, ES 1.00) computes early returns in fp16
    if (light.spotCutoff < 180.0) {
        let s: vec3f = sb_safeNormalize3(light.spotDirection, vec3f(0.0, 0.0, -1.0));
        let sd: f32 = dot(-VP, s);
        spot = 0.0;
        if (sd >= light.spotCosCutoff) {
            spot = sb_fixedFunction_pow(sd, light.spotExponent);
        }
    }
    return spot;
}

// cos(cutoff) for sb_FFLight.spotCosCutoff; -1 for 180 (every direction is inside).
fn sb_ffSpotCosCutoff(spotCutoff: f32) -> f32 {
    return select(cos(spotCutoff * (SB_PI / 180.0)), -1.0, spotCutoff >= 180.0);
}

// §2.14.3: with colour material on for this face, the vertex colour replaces one material colour.
fn sb_ffTrackColor(model: sb_FFLightModel, material: sb_FFMaterial, color: vec4f, back: bool) -> sb_FFMaterial {
    let face: bool = model.colorMaterialFace == SB_FF_FACE_FRONT_AND_BACK ||
                model.colorMaterialFace == (select(SB_FF_FACE_FRONT, SB_FF_FACE_BACK, back));
    let mode: i32 = select(SB_FF_COLOR_MATERIAL_NONE, model.colorMaterial, face); // one return (see above)
    var m: sb_FFMaterial = material;
    if (mode == SB_FF_COLOR_MATERIAL_AMBIENT || mode == SB_FF_COLOR_MATERIAL_AMBIENT_AND_DIFFUSE) {
        m.ambient = color;
    }
    if (mode == SB_FF_COLOR_MATERIAL_DIFFUSE || mode == SB_FF_COLOR_MATERIAL_AMBIENT_AND_DIFFUSE) {
        m.diffuse = color;
    }
    if (mode == SB_FF_COLOR_MATERIAL_EMISSION) {
        m.emission = color;
    }
    if (mode == SB_FF_COLOR_MATERIAL_SPECULAR) {
        m.specular = color;
    }
    return m;
}

// Adds one light's terms for the vertex at P with normal N (already flipped for a back face) and
// its face's material: ambient and diffuse to the primary colour, specular to the secondary one
// with separate specular, else to the primary one.
fn sb_ffAddLight(acc_in: sb_FFColor, model: sb_FFLightModel, material: sb_FFMaterial, light: sb_FFLight,
                         P: vec3f, N: vec3f) -> sb_FFColor {
    var acc = acc_in;
    var VP: vec3f;
    var att: f32 = 1.0;
    if (light.position.w != 0.0) {
        let v: vec3f = light.position.xyz / light.position.w - P;
        let invD: f32 = inverseSqrt(max(dot(v, v), SB_TINY)); // P at the light: VP = 0, d = 1e-9
        VP = v * invD;
        att = sb_ffAttenuation(light, 1.0 / invD);        // d as Mesa forms it: 1 / rsq(d^2)
    } else {
        VP = sb_safeNormalize3(light.position.xyz, vec3f(0.0, 0.0, 1.0)); // a zero direction: GL's default
    }
    att *= sb_ffSpotFactor(light, VP);

    // h = VP + VP_e; VP_e = -P / |P| for a local viewer (an eye at P: looking down -z), else +z.
    var h: vec3f;
    if (model.localViewer) {
        h = VP - sb_safeNormalize3(P, vec3f(0.0, 0.0, -1.0));
    } else {
        h = VP + vec3f(0.0, 0.0, 1.0);
    }
    h = sb_safeNormalize3(h, vec3f(0.0)); // L opposite V: no highlight

    let nl: f32 = dot(N, VP);
    let nh: f32 = dot(N, h);
    let kd: f32 = max(nl, 0.0) * att;
    var ks_branch: f32;
    if (nl > 0.0) {
        ks_branch = sb_fixedFunction_pow(max(nh, 0.0), clamp(material.shininess, 0.0, 128.0));
    } else {
        ks_branch = 0.0;
    }
    let ks: f32 = (ks_branch) * att;

    acc.primary = vec4f(att * (light.ambient.rgb * material.ambient.rgb) + acc.primary.rgb, acc.primary.w);
    acc.primary = vec4f(kd * (light.diffuse.rgb * material.diffuse.rgb) + acc.primary.rgb, acc.primary.w);
    if (model.separateSpecular) {
        acc.secondary = vec4f(ks * (light.specular.rgb * material.specular.rgb) + acc.secondary.rgb, acc.secondary.w);
    } else {
        acc.primary = vec4f(ks * (light.specular.rgb * material.specular.rgb) + acc.primary.rgb, acc.primary.w);
    }
    return acc;
}

// Two-sided lighting: a back face takes the back material, else the front one serves both faces;
// colour material then replaces the tracked colour of that face's material (spec §2.14.3).
fn sb_ffFaceMaterial(model: sb_FFLightModel, front: sb_FFMaterial, back: sb_FFMaterial, color: vec4f,
                     frontFacing: bool) -> sb_FFMaterial {
    let useBack: bool = model.twoSide && !frontFacing;
    var m: sb_FFMaterial = front;
    if (useBack) {
        m = back;
    }
    if (model.colorMaterial != SB_FF_COLOR_MATERIAL_NONE) {
        m = sb_ffTrackColor(model, m, color, useBack);
    }
    return m;
}

// The normal a face is lit with: -N for a back face under two-sided lighting (N as given:
// GL_NORMALIZE is the caller's).
fn sb_ffFaceNormal(model: sb_FFLightModel, N: vec3f, frontFacing: bool) -> vec3f {
    return select(N, -N, model.twoSide && !frontFacing);
}

// The colours before any light: the scene colour, and a secondary colour of (0, 0, 0, 1).
fn sb_ffBegin(model: sb_FFLightModel, material: sb_FFMaterial) -> sb_FFColor {
    var c: sb_FFColor;
    c.primary = sb_ffSceneColor(model, material);
    c.secondary = vec4f(0.0, 0.0, 0.0, 1.0);
    return c;
}
