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
 * use:      the whole equation for lights[0 .. lightCount), all in one call (an array parameter, which the harness's
 *           kernels do not take: proven by tests/harness/fixed_function_gl_test.cpp against Mesa's pipeline):
 *           sb_FFColor sb_fixedFunction_lighting(sb_FFLightModel model, sb_FFMaterial front, sb_FFMaterial back, sb_FFLight lights[SB_FF_MAX_LIGHTS], int lightCount, vec3 P, vec3 N, vec4 color, bool frontFacing)
 * use:      the same from the std140 uniform block sb_FFLightingBlock (define SB_FF_UNIFORM_BLOCK 1; GLSL 1.40 / ES 3.00 and later):
 *           sb_FFColor sb_fixedFunction_lightingBlock(vec3 P, vec3 N, vec4 color, bool frontFacing)
 * options:  SB_FF_MAX_LIGHTS (8, as GL_MAX_LIGHTS); SB_FF_UNIFORM_BLOCK (0); SB_FF_BLOCK_QUALIFIER (the block's layout and
 *           storage qualifiers: std140, and set 0 / binding SB_FF_BINDING (0) under Vulkan)
 * requires: GLSL 1.10 / ES 1.00 and later (the uniform block: GLSL 1.40 / ES 3.00 and later)
 * targets:  gl110 gl120 gl330 gl450 es100 es300 vk450
 * ref:      OpenGL 2.1 spec §2.14.1 (Lighting), §2.14.2 (Lighting Parameter Specification), §2.14.3 (ColorMaterial);
 *           the notes §3.1, §3.2 (the same model, written for one light)
 * mirror:   harness/reference/shadebook/lighting/fixed_function.hpp
 * summary:  sb_ffFaceMaterial: the material a face is lit with under two-sided lighting and colour material
 * summary:  sb_ffFaceNormal: the normal a face is lit with: -N for a back face under two-sided lighting
 * summary:  sb_ffBegin: the colours before any light: the scene colour and a black secondary colour
 * summary:  sb_ffAddLight: adds one light's ambient, diffuse and specular terms as OpenGL 2.1 does
 * summary:  sb_ffSceneColor: the scene colour e_cm + a_cm a_cs (the notes' A_s A_m corrected)
 * summary:  sb_ffAttenuation: OpenGL's attenuation 1 / (k0 + k1 d + k2 d^2) of a positional light
 * summary:  sb_ffSpotFactor: OpenGL's spot factor: exponent inside the cone, 0 outside, 1 without a cone
 * summary:  sb_ffSpotCosCutoff: the cosine of a spot cutoff given in degrees, -1 for 180 (no cone)
 * summary:  sb_ffTrackColor: glColorMaterial: the vertex colour replaces one material colour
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
 * ops:      sb_ffFaceMaterial: mul 0
 * ops:      sb_ffFaceNormal: mul 0
 * ops:      sb_ffBegin: add 3, mul 3
 * ops:      sb_ffAddLight: div 3, add 16, mul 22, dot 5, inversesqrt 4, max 5, pow(material.shininess) 1, pow(light.spotExponent) 1
 * ops:      sb_ffSceneColor: add 3, mul 3
 * ops:      sb_ffAttenuation: dot 1, mul 1, div 1, max 1
 * ops:      sb_ffSpotFactor: dot 2, inversesqrt 1, mul 3, pow(light.spotExponent) 1
 * ops:      sb_ffSpotCosCutoff: cos 1, mul 1
 * ops:      sb_ffTrackColor: mul 0
 * offdomain: sb_ffAttenuation: kc + kl d + kq d^2 below SB_TINY (all coefficients zero: Inf in GL) gives 1 / SB_TINY, finite
 * offdomain: sb_ffSpotFactor: a cutoff of 180 or more gives 1 (no cone); a zero spot direction is taken as (0, 0, -1), GL's default; 0^0 is 1
 * offdomain: sb_ffSpotCosCutoff: 180 (no cone) gives -1
 * offdomain: sb_ffAddLight: P at a positional light gives a zero light vector (no diffuse or specular, ambient kept); a zero L + V gives no highlight; shininess is clamped to [0, 128] as glMaterial requires
 * offdomain: sb_ffTrackColor: an unknown mode or face leaves the material as it is
 *
 * The model, spec §2.14.1, for the vertex at eye-space position P with normal N:
 *   c = e_cm + a_cm a_cs + sum_i att_i spot_i [ a_cm a_cli + (N . VP_i)+ d_cm d_cli + f_i (N . h_i)+^s_rm s_cm s_cli ]
 * with VP_i the unit vector to light i (its position when w = 0), att_i = 1 / (k0 + k1 d + k2 d^2)
 * for positional lights (1 for directional), spot_i = (-VP_i . s_i)+^s_rli inside the cone and 0
 * outside (1 for a cutoff of 180), h_i = VP_i + VP_e with VP_e = -P/|P| (local viewer) or (0, 0, 1),
 * normalised, f_i = 1 when N . VP_i > 0, and ()+ = max(, 0). Alpha is d_cm's alpha. With
 * separate specular the specular sum goes to the secondary colour instead (alpha 1), else the
 * secondary colour is (0, 0, 0, 1). Two-sided lighting lights back faces with the back material and
 * -N; colour material replaces the material colour named by its mode with the vertex colour.
 *
 * Evaluation order: each light adds its ambient, then diffuse, then specular term to the running
 * colour, and the light-times-material products are formed first, as Mesa's fixed-function
 * program does; so where both sides compute the same operations the results are bit-exact. The
 * structs hold what glLight / glMaterial / glLightModel store (positions and directions already in
 * eye space), in the order of GLSL 1.10's gl_LightSourceParameters.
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

#ifndef SB_LIGHTING_FIXED_FUNCTION_GLSL
#define SB_LIGHTING_FIXED_FUNCTION_GLSL

#include "shadebook/common/constants.glsl"
#include "shadebook/common/safe.glsl"

// glColorMaterial's modes (GL_AMBIENT .. GL_AMBIENT_AND_DIFFUSE) and faces, as small integers.
#define SB_FF_COLOR_MATERIAL_NONE 0
#define SB_FF_COLOR_MATERIAL_AMBIENT 1
#define SB_FF_COLOR_MATERIAL_DIFFUSE 2
#define SB_FF_COLOR_MATERIAL_AMBIENT_AND_DIFFUSE 3
#define SB_FF_COLOR_MATERIAL_EMISSION 4
#define SB_FF_COLOR_MATERIAL_SPECULAR 5
#define SB_FF_FACE_FRONT 1
#define SB_FF_FACE_BACK 2
#define SB_FF_FACE_FRONT_AND_BACK 3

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

// glMaterial*: one face's material. std140: 5 vec4 slots.
struct sb_FFMaterial {
    vec4 emission;  // e_cm
    vec4 ambient;   // a_cm
    vec4 diffuse;   // d_cm; its alpha is the lit alpha
    vec4 specular;  // s_cm
    float shininess; // s_rm in [0, 128]
};

// glLightModel* and glColorMaterial.
struct sb_FFLightModel {
    vec4 ambient;          // a_cs, GL_LIGHT_MODEL_AMBIENT
    bool localViewer;      // GL_LIGHT_MODEL_LOCAL_VIEWER
    bool twoSide;          // GL_LIGHT_MODEL_TWO_SIDE
    bool separateSpecular; // GL_LIGHT_MODEL_COLOR_CONTROL == GL_SEPARATE_SPECULAR_COLOR
    int colorMaterial;     // SB_FF_COLOR_MATERIAL_*: NONE when GL_COLOR_MATERIAL is disabled
    int colorMaterialFace; // SB_FF_FACE_*
};

// What lighting produces for one vertex: GL's primary and secondary colours.
struct sb_FFColor {
    vec4 primary;
    vec4 secondary;
};

// x^y with 0^0 = 1, the limit the spec's (N . h)^0 = 1 implies; GLSL leaves pow(0, y) undefined.
float sb_fixedFunction_pow(float x, float y) {
    return x > 0.0 ? pow(x, y) : (y > 0.0 ? 0.0 : 1.0);
}

// e_cm + a_cm * a_cs: the scene colour (the notes' A_s A_m, gl_FrontLightModelProduct.sceneColor).
vec4 sb_ffSceneColor(sb_FFLightModel model, sb_FFMaterial material) {
    return vec4(material.emission.rgb + model.ambient.rgb * material.ambient.rgb, material.diffuse.a);
}

// (2.4 of the spec; the notes' 3.1.1): 1 / (k0 + k1 d + k2 d^2), the sum as a dot product as Mesa
// forms it. The floor keeps all-zero coefficients finite.
float sb_ffAttenuation(sb_FFLight light, float d) {
    vec3 k = vec3(light.constantAttenuation, light.linearAttenuation, light.quadraticAttenuation);
    return 1.0 / max(dot(k, vec3(1.0, d, d * d)), SB_TINY);
}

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

// cos(cutoff) for sb_FFLight.spotCosCutoff; -1 for 180 (every direction is inside).
float sb_ffSpotCosCutoff(float spotCutoff) {
    return spotCutoff >= 180.0 ? -1.0 : cos(spotCutoff * (SB_PI / 180.0));
}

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

// The normal a face is lit with: -N for a back face under two-sided lighting (N as given:
// GL_NORMALIZE is the caller's).
vec3 sb_ffFaceNormal(sb_FFLightModel model, vec3 N, bool frontFacing) {
    return model.twoSide && !frontFacing ? -N : N;
}

// The colours before any light: the scene colour, and a secondary colour of (0, 0, 0, 1).
sb_FFColor sb_ffBegin(sb_FFLightModel model, sb_FFMaterial material) {
    sb_FFColor c;
    c.primary = sb_ffSceneColor(model, material);
    c.secondary = vec4(0.0, 0.0, 0.0, 1.0);
    return c;
}

// The whole equation for one vertex: P and N in eye space, `color` the vertex colour for colour
// material, `frontFacing` which face is drawn; lights [0, lightCount) are enabled. This is
//   m = sb_ffFaceMaterial(...); n = sb_ffFaceNormal(...); c = sb_ffBegin(model, m);
//   c = sb_ffAddLight(c, model, m, lights[i], P, n) for each light.
sb_FFColor sb_fixedFunction_lighting(sb_FFLightModel model, sb_FFMaterial front, sb_FFMaterial back,
                                     sb_FFLight lights[SB_FF_MAX_LIGHTS], int lightCount,
                                     vec3 P, vec3 N, vec4 color, bool frontFacing) {
    sb_FFMaterial m = sb_ffFaceMaterial(model, front, back, color, frontFacing);
    vec3 n = sb_ffFaceNormal(model, N, frontFacing);
    sb_FFColor c = sb_ffBegin(model, m);
    for (int i = 0; i < SB_FF_MAX_LIGHTS; ++i) { // constant bound: ES 1.00 Appendix A
        if (i < lightCount) {
            c = sb_ffAddLight(c, model, m, lights[i], P, n);
        }
    }
    return c;
}

// The core-profile form: every parameter in one std140 uniform block (GLSL 1.40 / ES 3.00 and
// later; opt in with SB_FF_UNIFORM_BLOCK 1). Byte offsets: lights at 0 (112 bytes each), then the
// front and back materials (80 each), the light model (48), the light count: 1108 bytes for 8 lights.
#if SB_FF_UNIFORM_BLOCK && ((defined(GL_ES) && __VERSION__ >= 300) || (!defined(GL_ES) && __VERSION__ >= 140))
SB_FF_BLOCK_QUALIFIER sb_FFLightingBlock {
    sb_FFLight sb_ffLights[SB_FF_MAX_LIGHTS];
    sb_FFMaterial sb_ffFrontMaterial;
    sb_FFMaterial sb_ffBackMaterial;
    sb_FFLightModel sb_ffLightModel;
    int sb_ffLightCount;
};

sb_FFColor sb_fixedFunction_lightingBlock(vec3 P, vec3 N, vec4 color, bool frontFacing) {
    return sb_fixedFunction_lighting(sb_ffLightModel, sb_ffFrontMaterial, sb_ffBackMaterial, sb_ffLights,
                                     sb_ffLightCount, P, N, color, frontFacing);
}
#endif

#endif
