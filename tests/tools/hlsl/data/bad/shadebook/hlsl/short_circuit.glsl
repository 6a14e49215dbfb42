/* shadebook/hlsl/short_circuit.glsl: an operand of && with a side effect (a test library).
 * use:      int sb_shortCircuit(int i, bool b)
 * requires: GLSL 4.50
 * targets:  gl450
 */
#ifndef SB_HLSL_SHORT_CIRCUIT_GLSL
#define SB_HLSL_SHORT_CIRCUIT_GLSL

int sb_shortCircuit(int i, bool b) {
    int j = i;
    bool c = b && (++j > 2); // j counts only where b holds: GLSL's && skips its right operand
    return c ? j : 0;
}

#endif
