/* shadebook/broken.glsl: a library file with a type error on line 6, for the log mapping test.
 * targets:  gl120 gl330 es100 es300 vk450
 * ops:      sb_broken: add 1 */
float sb_broken(float x) {
    float y = x + 1.0;
    vec3 z = y;
    return y;
}
