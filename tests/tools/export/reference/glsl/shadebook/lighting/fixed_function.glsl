/* shadebook/lighting/fixed_function.glsl: OpenGL 2.1's fixed-function lighting, as shader functions.
 * use:      sb_FFMaterial sb_ffFaceMaterial(sb_FFLightModel model, sb_FFMaterial front, sb_FFMaterial back, vec4 color, bool frontFacing)
 * use:      vec3 sb_ffFaceNormal(sb_FFLightModel model, vec3 N, bool frontFacing)
 * use:      sb_FFColor sb_ffBegin(sb_FFLightModel model, sb_FFMaterial material)
 * use:      sb_FFColor sb_ffAddLight(sb_FFColor acc, sb_FFLightModel model, sb_FFMaterial material, sb_FFLight light, vec3 P, vec3 N)
 * use:      vec4 sb_ffSceneColor(sb_FFLightModel model, sb_FFMaterial material)
 * use:      float sb_ffAttenuation(sb_FFLight light, float d)
 * use:      float sb_ffSpotFactor(sb_FFLight light, vec3 VP)
 * use:      float sb_ffSpotCosCutoff(float spotCutoff)
 * use:      sb_FFMaterial sb_ffTrackColor(sb_FFLightModel model, sb_FFMaterial material, vec4 color, bool back)
 * options:  SB_FF_MAX_LIGHTS (8, as GL_MAX_LIGHTS); SB_FF_UNIFORM_BLOCK (0); SB_FF_BLOCK_QUALIFIER (the block's layout and
 *           storage qualifiers: std140, and set 0 / binding SB_FF_BINDING (0) under Vulkan)
 * requires: GLSL 1.10 / ES 1.00 and later (the uniform block: GLSL 1.40 / ES 3.00 and later)
 * targets:  gl110 gl120 gl330 gl450 es100 es300 vk450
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
#ifndef SB_FF_MAX_LIGHTS
#define SB_FF_MAX_LIGHTS 8
#endif
#ifndef SB_FF_UNIFORM_BLOCK
#define SB_FF_UNIFORM_BLOCK 0
#endif
#ifndef SB_FF_BINDING
#define SB_FF_BINDING 0
#endif
#ifndef SB_FF_BLOCK_QUALIFIER
#ifdef VULKAN
#define SB_FF_BLOCK_QUALIFIER layout(std140, set = 0, binding = SB_FF_BINDING) uniform
#else
#define SB_FF_BLOCK_QUALIFIER layout(std140) uniform
#endif
#endif

/* shadebook/common/constants.glsl: the constants every other file shares.
 * requires: GLSL 1.10 / ES 1.00 and later
 * targets:  gl110 gl120 gl330 gl450 es100 es300 vk450
 * ref:      IEEE 754 binary32; ESSL 1.00 §4.5.2 (highp range at least 2^-62 .. 2^62)
 */
#ifndef SB_PI
#define SB_PI      3.14159265358979323846
#endif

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

#ifndef SB_FF_COLOR_MATERIAL_NONE
// glColorMaterial's modes (GL_AMBIENT .. GL_AMBIENT_AND_DIFFUSE) and faces, as small integers.
#define SB_FF_COLOR_MATERIAL_NONE 0
#endif
#ifndef SB_FF_COLOR_MATERIAL_AMBIENT
#define SB_FF_COLOR_MATERIAL_AMBIENT 1
#endif
#ifndef SB_FF_COLOR_MATERIAL_DIFFUSE
#define SB_FF_COLOR_MATERIAL_DIFFUSE 2
#endif
#ifndef SB_FF_COLOR_MATERIAL_AMBIENT_AND_DIFFUSE
#define SB_FF_COLOR_MATERIAL_AMBIENT_AND_DIFFUSE 3
#endif
#ifndef SB_FF_COLOR_MATERIAL_EMISSION
#define SB_FF_COLOR_MATERIAL_EMISSION 4
#endif
#ifndef SB_FF_COLOR_MATERIAL_SPECULAR
#define SB_FF_COLOR_MATERIAL_SPECULAR 5
#endif
#ifndef SB_FF_FACE_FRONT
#define SB_FF_FACE_FRONT 1
#endif
#ifndef SB_FF_FACE_BACK
#define SB_FF_FACE_BACK 2
#endif
#ifndef SB_FF_FACE_FRONT_AND_BACK
#define SB_FF_FACE_FRONT_AND_BACK 3
#endif

#ifndef SHADEBOOK_sb_FFLight
#define SHADEBOOK_sb_FFLight
// glLight*: one light, in eye space (glLightfv transforms position and spot direction by the
// modelview matrix current at the call). std140: 7 vec4 slots.
struct sb_FFLight {
    vec4 ambient;               // a_cli, GL default (0, 0, 0, 1)
    vec4 diffuse;               // d_cli
    vec4 specular;              // s_cli
    vec4 position;              // P_pli; w = 0: a directional light toward xyz
    vec3 spotDirection;         // s_dli, GL default (0, 0, -1)
    float spotExponent;         // s_rli in [0, 128]
    float spotCutoff;           // c_rli in degrees: [0, 90], or 180 for no cone
    float spotCosCutoff;        // cos(c_rli), as gl_LightSource[i].spotCosCutoff: sb_ffSpotCosCutoff
    float constantAttenuation;  // k_0i
    float linearAttenuation;    // k_1i
    float quadraticAttenuation; // k_2i
};
#endif

#ifndef SHADEBOOK_sb_FFMaterial
#define SHADEBOOK_sb_FFMaterial
// glMaterial*: one face's material. std140: 5 vec4 slots.
struct sb_FFMaterial {
    vec4 emission;  // e_cm
    vec4 ambient;   // a_cm
    vec4 diffuse;   // d_cm; its alpha is the lit alpha
    vec4 specular;  // s_cm
    float shininess; // s_rm in [0, 128]
};
#endif

#ifndef SHADEBOOK_sb_FFLightModel
#define SHADEBOOK_sb_FFLightModel
// glLightModel* and glColorMaterial.
struct sb_FFLightModel {
    vec4 ambient;          // a_cs, GL_LIGHT_MODEL_AMBIENT
    bool localViewer;      // GL_LIGHT_MODEL_LOCAL_VIEWER
    bool twoSide;          // GL_LIGHT_MODEL_TWO_SIDE
    bool separateSpecular; // GL_LIGHT_MODEL_COLOR_CONTROL == GL_SEPARATE_SPECULAR_COLOR
    int colorMaterial;     // SB_FF_COLOR_MATERIAL_*: NONE when GL_COLOR_MATERIAL is disabled
    int colorMaterialFace; // SB_FF_FACE_*
};
#endif

#ifndef SHADEBOOK_sb_FFColor
#define SHADEBOOK_sb_FFColor
// What lighting produces for one vertex: GL's primary and secondary colours.
struct sb_FFColor {
    vec4 primary;
    vec4 secondary;
};
#endif

#ifndef SHADEBOOK_sb_fixedFunction_pow_float_float
#define SHADEBOOK_sb_fixedFunction_pow_float_float
// x^y with 0^0 = 1, the limit the spec's (N . h)^0 = 1 implies; GLSL leaves pow(0, y) undefined.
float sb_fixedFunction_pow(float x, float y) {
    return x > 0.0 ? pow(x, y) : (y > 0.0 ? 0.0 : 1.0);
}
#endif

#ifndef SHADEBOOK_sb_ffSceneColor_sb_FFLightModel_sb_FFMaterial
#define SHADEBOOK_sb_ffSceneColor_sb_FFLightModel_sb_FFMaterial
// e_cm + a_cm * a_cs: the scene colour (the notes' A_s A_m, gl_FrontLightModelProduct.sceneColor).
vec4 sb_ffSceneColor(sb_FFLightModel model, sb_FFMaterial material) {
    return vec4(material.emission.rgb + model.ambient.rgb * material.ambient.rgb, material.diffuse.a);
}
#endif

#ifndef SHADEBOOK_sb_ffAttenuation_sb_FFLight_float
#define SHADEBOOK_sb_ffAttenuation_sb_FFLight_float
// (2.4 of the spec; the notes' 3.1.1): 1 / (k0 + k1 d + k2 d^2), the sum as a dot product as Mesa
// forms it. The floor keeps all-zero coefficients finite.
float sb_ffAttenuation(sb_FFLight light, float d) {
    vec3 k = vec3(light.constantAttenuation, light.linearAttenuation, light.quadraticAttenuation);
    return 1.0 / max(dot(k, vec3(1.0, d, d * d)), SB_TINY);
}
#endif

#ifndef SHADEBOOK_sb_ffSpotFactor_sb_FFLight_vec3
#define SHADEBOOK_sb_ffSpotFactor_sb_FFLight_vec3
// The spot factor for the unit vector VP from the vertex to the light (the notes' 3.1.2 numerator):
// (-VP . s)^s_rl when -VP . s >= cos(cutoff), else 0; 1 for a cutoff of 180 (no cone).
float sb_ffSpotFactor(sb_FFLight light, vec3 VP) {
    float spot = 1.0; // one return: llvmpipe (Mesa 22.3, ES 1.00) computes early returns in fp16
    if (light.spotCutoff < 180.0) {
        vec3 s = sb_safeNormalize(light.spotDirection, vec3(0.0, 0.0, -1.0));
        float sd = dot(-VP, s);
        spot = 0.0;
        if (sd >= light.spotCosCutoff) {
            spot = sb_fixedFunction_pow(sd, light.spotExponent);
        }
    }
    return spot;
}
#endif

#ifndef SHADEBOOK_sb_ffSpotCosCutoff_float
#define SHADEBOOK_sb_ffSpotCosCutoff_float
// cos(cutoff) for sb_FFLight.spotCosCutoff; -1 for 180 (every direction is inside).
float sb_ffSpotCosCutoff(float spotCutoff) {
    return spotCutoff >= 180.0 ? -1.0 : cos(spotCutoff * (SB_PI / 180.0));
}
#endif

#ifndef SHADEBOOK_sb_ffTrackColor_sb_FFLightModel_sb_FFMaterial_vec4_bool
#define SHADEBOOK_sb_ffTrackColor_sb_FFLightModel_sb_FFMaterial_vec4_bool
// §2.14.3: with colour material on for this face, the vertex colour replaces one material colour.
sb_FFMaterial sb_ffTrackColor(sb_FFLightModel model, sb_FFMaterial material, vec4 color, bool back) {
    bool face = model.colorMaterialFace == SB_FF_FACE_FRONT_AND_BACK ||
                model.colorMaterialFace == (back ? SB_FF_FACE_BACK : SB_FF_FACE_FRONT);
    int mode = face ? model.colorMaterial : SB_FF_COLOR_MATERIAL_NONE; // one return (see above)
    sb_FFMaterial m = material;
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
#endif

#ifndef SHADEBOOK_sb_ffAddLight_sb_FFColor_sb_FFLightModel_sb_FFMaterial_sb_FFLight_vec3_vec3
#define SHADEBOOK_sb_ffAddLight_sb_FFColor_sb_FFLightModel_sb_FFMaterial_sb_FFLight_vec3_vec3
// Adds one light's terms for the vertex at P with normal N (already flipped for a back face) and
// its face's material: ambient and diffuse to the primary colour, specular to the secondary one
// with separate specular, else to the primary one.
sb_FFColor sb_ffAddLight(sb_FFColor acc, sb_FFLightModel model, sb_FFMaterial material, sb_FFLight light,
                         vec3 P, vec3 N) {
    vec3 VP;
    float att = 1.0;
    if (light.position.w != 0.0) {
        vec3 v = light.position.xyz / light.position.w - P;
        float invD = inversesqrt(max(dot(v, v), SB_TINY)); // P at the light: VP = 0, d = 1e-9
        VP = v * invD;
        att = sb_ffAttenuation(light, 1.0 / invD);        // d as Mesa forms it: 1 / rsq(d^2)
    } else {
        VP = sb_safeNormalize(light.position.xyz, vec3(0.0, 0.0, 1.0)); // a zero direction: GL's default
    }
    att *= sb_ffSpotFactor(light, VP);

    // h = VP + VP_e; VP_e = -P / |P| for a local viewer (an eye at P: looking down -z), else +z.
    vec3 h = model.localViewer ? VP - sb_safeNormalize(P, vec3(0.0, 0.0, -1.0)) : VP + vec3(0.0, 0.0, 1.0);
    h = sb_safeNormalize(h, vec3(0.0)); // L opposite V: no highlight

    float nl = dot(N, VP);
    float nh = dot(N, h);
    float kd = max(nl, 0.0) * att;
    float ks = (nl > 0.0 ? sb_fixedFunction_pow(max(nh, 0.0), clamp(material.shininess, 0.0, 128.0)) : 0.0) * att;

    acc.primary.rgb = att * (light.ambient.rgb * material.ambient.rgb) + acc.primary.rgb;
    acc.primary.rgb = kd * (light.diffuse.rgb * material.diffuse.rgb) + acc.primary.rgb;
    if (model.separateSpecular) {
        acc.secondary.rgb = ks * (light.specular.rgb * material.specular.rgb) + acc.secondary.rgb;
    } else {
        acc.primary.rgb = ks * (light.specular.rgb * material.specular.rgb) + acc.primary.rgb;
    }
    return acc;
}
#endif

#ifndef SHADEBOOK_sb_ffFaceMaterial_sb_FFLightModel_sb_FFMaterial_sb_FFMaterial_vec4_bool
#define SHADEBOOK_sb_ffFaceMaterial_sb_FFLightModel_sb_FFMaterial_sb_FFMaterial_vec4_bool
// Two-sided lighting: a back face takes the back material, else the front one serves both faces;
// colour material then replaces the tracked colour of that face's material (spec §2.14.3).
sb_FFMaterial sb_ffFaceMaterial(sb_FFLightModel model, sb_FFMaterial front, sb_FFMaterial back, vec4 color,
                                bool frontFacing) {
    bool useBack = model.twoSide && !frontFacing;
    sb_FFMaterial m = front;
    if (useBack) {
        m = back;
    }
    if (model.colorMaterial != SB_FF_COLOR_MATERIAL_NONE) {
        m = sb_ffTrackColor(model, m, color, useBack);
    }
    return m;
}
#endif

#ifndef SHADEBOOK_sb_ffFaceNormal_sb_FFLightModel_vec3_bool
#define SHADEBOOK_sb_ffFaceNormal_sb_FFLightModel_vec3_bool
// The normal a face is lit with: -N for a back face under two-sided lighting (N as given:
// GL_NORMALIZE is the caller's).
vec3 sb_ffFaceNormal(sb_FFLightModel model, vec3 N, bool frontFacing) {
    return model.twoSide && !frontFacing ? -N : N;
}
#endif

#ifndef SHADEBOOK_sb_ffBegin_sb_FFLightModel_sb_FFMaterial
#define SHADEBOOK_sb_ffBegin_sb_FFLightModel_sb_FFMaterial
// The colours before any light: the scene colour, and a secondary colour of (0, 0, 0, 1).
sb_FFColor sb_ffBegin(sb_FFLightModel model, sb_FFMaterial material) {
    sb_FFColor c;
    c.primary = sb_ffSceneColor(model, material);
    c.secondary = vec4(0.0, 0.0, 0.0, 1.0);
    return c;
}
#endif
#if SB_FF_UNIFORM_BLOCK && ((defined(GL_ES) && __VERSION__ >= 300) || (!defined(GL_ES) && __VERSION__ >= 140))
#ifndef SHADEBOOK_sb_FFLightingBlock
#define SHADEBOOK_sb_FFLightingBlock
SB_FF_BLOCK_QUALIFIER sb_FFLightingBlock {
    sb_FFLight sb_ffLights[SB_FF_MAX_LIGHTS];
    sb_FFMaterial sb_ffFrontMaterial;
    sb_FFMaterial sb_ffBackMaterial;
    sb_FFLightModel sb_ffLightModel;
    int sb_ffLightCount;
};
#endif
#endif
