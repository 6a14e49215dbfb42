/* shadebook/toy/toy.glsl: functions the harness tests itself on (not part of the library).
 * use:       float sb_toyScale(float x, float k), vec3 sb_toyScale(vec3 x, float k), ...
 * targets:   gl110 gl120 gl330 gl450 es100 es300 vk450
 * domain:    sb_toyScale: x [-100, 100]; k [0.5, 4]
 * edges:     sb_toyScale: x = 0; x = -k
 * ops:       sb_toyScale: mul 1, add 1
 * domain:    sb_toyLight: N unit; L unit; shininess [1, 128]
 * ops:       sb_toyLight: dot 1, max 2, pow(shininess) 1
 * offdomain: sb_toyLight: finite for any input: pow's base is kept >= 0 and its exponent >= 1
 * domain:    sb_toyRotate: m rotation; v [-10, 10]
 * ops:       sb_toyRotate: mul 3, add 2
 * domain:    sb_toyTranslate: T rigid; d [-10, 10]
 * ops:       sb_toyTranslate: add 1
 * domain:    sb_toyShade: light.direction unit; light.intensity [0, 10]; N unit
 * ops:       sb_toyShade: dot 1, max 1, mul 1
 * domain:    sb_toySplit: x [-8, 8]
 * edges:     sb_toySplit: x = 0; x = 1
 * ops:       sb_toySplit: floor 1, add 1
 * mirror:    tests/harness/toy_reference.hpp */
#ifndef SB_TOY_TOY_GLSL
#define SB_TOY_TOY_GLSL

struct sb_ToyLight {
    vec3 direction;
    float intensity;
};

float sb_toyScale(float x, float k) { return x * k + 1.0; }

vec3 sb_toyScale(vec3 x, float k) {
    return x * k + 1.0;
}

float sb_toyLight(vec3 N, vec3 L, float shininess) {
    return pow(max(dot(N, L), 0.0), max(shininess, 1.0));
}

vec3 sb_toyRotate(mat3 m, vec3 v) { return m * v; }

mat4 sb_toyTranslate(mat4 T, vec3 d) {
    mat4 r = T;
    r[3] = vec4(T[3].xyz + d, 1.0);
    return r;
}

float sb_toyShade(sb_ToyLight light, vec3 N) {
    return light.intensity * max(dot(N, light.direction), 0.0);
}

// The whole part as an int, the fraction through an out parameter, and whether x is whole.
bool sb_toySplit(float x, out int whole, out float part) {
    float f = floor(x);
    whole = int(f);
    part = x - f;
    return part == 0.0;
}

#endif
