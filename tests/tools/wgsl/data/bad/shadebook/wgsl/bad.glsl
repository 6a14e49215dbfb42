/* shadebook/wgsl/bad.glsl: constructs the WGSL translation has no form for (a test library).
 * targets:  gl450
 */
#ifndef SB_WGSL_BAD_GLSL
#define SB_WGSL_BAD_GLSL

#define SB_TWICE(x) (2.0 * (x))

bool sb_nan(float x) {
    return isnan(x);
}

float sb_twice(float x) {
    return SB_TWICE(x);
}

float sb_deep(float x) {
    return 1.0 + (x > 0.0 ? sqrt(x) : 0.0) * 2.0 + (x > 1.0 ? log(x) : 0.0);
}

int sb_doWhile(int n) {
    int i = 0;
    do { i += 1; } while (i < n);
    return i;
}

// Overloads whose WGSL names collide: both return float and take two parameters.
float sb_pick(float a, float b) { return a; }
float sb_pick(vec2 a, float b) { return a.x + b; }

#endif
