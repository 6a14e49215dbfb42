#ifndef SB_DIFF_CONSTS
#define SB_DIFF_CONSTS
const float sb_diffPi = 3.14159265358979;
const float sb_diffEpsilon = 1e-4; // keeps divisions finite
#define SB_DIFF_SQUARE(x) ((x) * (x))
#endif
