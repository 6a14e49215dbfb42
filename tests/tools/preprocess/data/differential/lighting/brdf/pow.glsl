#pragma once
// pragma-once file with CRLF lines and a backslash continuation
#define SB_DIFF_SCHLICK_POWER \
    5.0
float sb_diffPow5(float x) { float x2 = x * x; return x2 * x2 * x; }
