/* shadebook/test/limited.glsl: functions for the export tests (not part of the library).
 * use:      float sb_everywhere(float x)
 * use:      float sb_only330(float x)
 * use:      float sb_sample(float x)
 * use:      float sb_TWO(float x)
 * requires: GLSL 1.10 / ES 1.00 and later (sb_only330: GLSL 3.30)
 * targets:  gl110 gl120 gl330 gl450 es100 es300 vk450
 * targets:  sb_only330: gl330 gl450 vk450
 * domain:   sb_everywhere: x [0, 1]
 */
#ifndef SB_TEST_LIMITED_GLSL
#define SB_TEST_LIMITED_GLSL

// Twice, as a macro.
#define SB_TWO 2.0

// x, for every target.
float sb_everywhere(float x) {
    return x;
}

// x, claimed for GLSL 3.30 and later only.
float sb_only330(float x) {
    return sb_everywhere(x);
}

// Its name without the prefix is a keyword from GLSL 4.00 and ES 3.00 on.
float sb_sample(float x) {
    return x;
}

// Without the prefix its name is the macro's.
float sb_TWO(float x) {
    return SB_TWO * x;
}

#endif
