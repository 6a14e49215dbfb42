// shadebook/harness/oracle.hpp: the verifier: inputs, the double-precision reference, the error
// budget, and the comparison that turns GPU results into a Result.
//
// Inputs, per function (the same for every configuration, from one seed):
//   special  fixed values per leaf (0, +-min normal, +-1, +-2, 0.5, the domain's ends and one
//            ULP inside them; axis and zero vectors; identity quaternion and matrix), each with
//            the other leaves random, then every scalar leaf at once at 0, 1, -1, 2, min normal
//   edge     each `edges:` entry on 16 random bases; a scalar edge also one ULP either side
//   random   seeded, exponents spread log-wise over the domain (half the draws), uniform (half)
// A sample outside the function's domain is "off-domain": it is only checked to give finite
// results (the library promises no NaN or Inf for finite inputs) and is reported apart.
//
// The budget model (see harness/README.md, "Error budgets"). Per sample x and output component c
// with reference r = f(x) in double, from the `ops:` line, in half-ULP units:
//   H      = sum of count * w(op) over the rounding ops, whose errors propagate through the rest
//            of the function: add/mul 1, div 5 (2.5 ULP), inversesqrt 4 (2 ULP), sqrt 9
//            (1/inversesqrt), dot 5, cross 3, length 14, normalize 10, reflect 8, mix 3,
//            smoothstep 11, log/log2 6 (3 ULP; plus 2^-21 absolute), tan 5, asin/acos/atan 8192
//            (Vulkan's 4096 ULP); clamp/min/max/abs/sign/floor/fract/step 0 (exact: their kinks
//            are covered by kappa); sin/cos/tan carry an absolute 2^-11 instead
//   V(x)   = the ops whose bound is relative to their own result, taken as r's:
//            exp/exp2 6 + 4|arg| ((3 + 2|x|) ULP, arg = ln|r| or log2|r|), pow(P) 6 + 4|log2 r| +
//            max(5.55|P|, 8.32|log2 r|) (exp2(P*log2 b): exp2's (3 + 2|arg|) ULP, plus log2's
//            error (2^-21 absolute in [0.5, 2], else 3 ULP of log2 b = log2(r)/P) times P, which
//            moves the result by ln2 times that, relatively); P is the named parameter's value or
//            a constant
//   kappa  = sum over inputs i of |f(x with x_i * (1 + 2^-24)) - f(x)|: how far half-ULP
//            roundings upstream move the result; for a sum of terms it is 2^-24 times the sum of
//            their magnitudes (what cancellation exposes), and at a discontinuity it is the jump,
//            which is where a fixed epsilon is wrong
//   budget = H * max(kappa, ulp(|R|)/2) + V * ulp(r)/2     every rounding, propagated; |R| is the
//                                                            largest component of r's vector or
//                                                            matrix (a unit vector's small
//                                                            components err on the scale of 1)
//          + H_lin * 2^-24 * M * min(1, |r|)                 cancellation floor: M = the sample's
//                                                            largest input magnitude (pow exponents
//                                                            excluded), H_lin = H of + * dot ...,
//                                                            capped at |r| so a small result of
//                                                            large inputs (1/d^2) keeps a relative
//                                                            budget
//          + (n_trig * 2^-11 + n_log * 2^-21) * max(1, M)    absolute bounds of sin/cos and log
//          + (H + V) * 2^-126                                denormals flushed (llvmpipe)
//   and at least 4 * noise, where noise = the largest |f_float - f_double| over x and its 4
//   perturbations above: the formula's own single-precision rounding, sampled. It sees what
//   kappa cannot: a value cancelling itself inside the formula (cross(v2 - v1, v3 - v1) with v1
//   large, Catmull-Rom's cubic near t = 1), where the error is set by intermediate magnitudes
//   the inputs do not show; 4 covers a GPU that orders or contracts the same operations
//   differently. The float reference is the library's own template at T = float.
// An int or bool output gets 0.5 + (H + V) * kappa: exact, except next to a step.
// A sample with denormal inputs may also match the reference at those inputs flushed to zero.
// A sample fails when |gpu - r| > budget or the GPU result is not finite; budget_ratio is the
// largest |gpu - r| / budget (1.0 = at the edge of what the spec allows).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "shadebook/harness/generator.hpp"
#include "shadebook/harness/kernel.hpp"

namespace shadebook::harness {

// The CPU reference of one overload, in double: `in` holds Layout::in_floats values, `out`
// receives Layout::out_floats (the registry adapts shadebook::ref::<name><double> to this).
using Reference = std::function<void(const double* in, double* out)>;

enum class Origin : std::uint8_t { special, edge, random };

struct Inputs {
  std::size_t count = 0;
  std::vector<float> values;  // count * in_floats
  std::vector<Origin> origin;
  std::vector<bool> in_domain;
  std::vector<std::string> notes;  // defaults taken ("no domain for x: [-10, 10]")
};

Inputs make_inputs(const Function& fn, const Layout& l, std::size_t random_count, std::uint64_t seed);

// "d = 0x1p+0, N = (0x1p+0, 0x0p+0, 0x0p+0)": every input leaf, exactly.
std::string format_input(const Layout& l, const float* in);

// The expected values, with each component's budget (see above).
struct Expected {
  std::vector<double> ref;     // count * out_floats
  // The reference with denormal inputs flushed to (signed) zero, where a sample has any (NaN
  // otherwise): a driver may flush denormals (llvmpipe does), so either answer is allowed.
  std::vector<double> ref_ftz;
  std::vector<double> budget;  // same
  std::vector<bool> ref_finite;
};
// `ref_float`, when given, is the reference evaluated in float: the noise term of the budget.
// `rules`: whose accuracy rules the budgets follow: "glsl" (GLSL's and Vulkan's, above; HLSL's
// cells too) or "wgsl" (the WGSL specification's, which are GLSL's but for acos and asin: no bound
// of their own, inherited from atan2(sqrt(1 - x*x), x), up to 2^-12 absolute near |x| = 1).
Expected expect(const Function& fn, const Layout& l, const Inputs& in, const Reference& ref,
                const Reference* ref_float = nullptr, std::string_view rules = "glsl");
// Whether `rules` give fn's contract other budgets than GLSL's (then expect() is run for them).
bool rules_differ(const Contract& c, std::string_view rules);

struct Worst {
  double value = 0;       // the error (ULP, absolute or ratio)
  std::size_t sample = 0;
  std::string output;     // "return.y"
  float gpu = 0;
  double ref = 0;
  double budget = 0;
  std::string input;      // format_input of the sample
  bool set = false;
};

enum class Status { pass, fail, error, unsupported };
std::string_view status_name(Status s);

struct Result {
  // configuration
  std::string function;  // "float sb_attenuation(float d, float kc, float kl, float kq)"
  std::string name;      // "sb_attenuation"
  std::string key;       // "sb_attenuation(float,float,float,float)"
  std::string file;
  std::string backend, driver, platform, renderer, gl_version, target, stage;
  std::string lang = "glsl";  // "hlsl": the function's HLSL export ran (target "hlsl5.0", "hlsl6.0")
  std::uint64_t seed = 0;
  // findings
  Status status = Status::error;
  std::string message;  // why it is error/unsupported, or a one-line summary of a failure
  std::string known;    // a failure listed as known (shadebook check --known FILE), with its reason
  std::size_t samples = 0, in_domain = 0, off_domain = 0, off_domain_nonfinite = 0, failures = 0;
  double max_ulp = 0, max_abs = 0, budget_ratio = 0;
  Worst worst_ulp, worst_abs, worst_ratio, first_nonfinite;
  bool pass() const { return status == Status::pass; }
};

// Compares GPU output (count * out_floats) with the expectation; fills the findings of `r`.
void compare(const Layout& l, const Inputs& in, const Expected& e, const std::vector<float>& gpu, Result& r);

// A readable multi-line report of one result (what a failing test prints).
std::string describe(const Result& r);

}  // namespace shadebook::harness
