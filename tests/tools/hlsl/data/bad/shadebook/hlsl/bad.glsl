/* shadebook/hlsl/bad.glsl: constructs the HLSL translation has no form for (a test library).
 * targets:  gl450
 */
#ifndef SB_HLSL_BAD_GLSL
#define SB_HLSL_BAD_GLSL

mat3 sb_invert(mat3 m) {
    return inverse(m);
}

float sb_point(float point) {
    return point * 2.0;
}

int sb_sideEffect(int i, bool b) {
    int j = i;
    bool c = b && (++j > 2);
    return c ? j : 0;
}

#endif
