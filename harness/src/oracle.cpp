// harness/src/oracle.cpp: inputs, expectations with budgets, comparison.
#include "shadebook/harness/oracle.hpp"

#include <algorithm>
#include <cfloat>
#include <bit>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <sstream>

namespace shadebook::harness {
namespace {

constexpr float kMinNormal = FLT_MIN;

std::uint64_t fnv(const std::string& s) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}

std::string hex(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%a", v);
  return buf;
}

float to_float(double v) { return static_cast<float>(v); }

double ulp32(double r) {
  double a = std::fabs(r);
  if (!(a >= static_cast<double>(kMinNormal))) return 0x1p-149;
  // 2^(e - 23) for a = m * 2^e, m in [1, 2): the double's own exponent field, shifted.
  const auto bits = std::bit_cast<std::uint64_t>(a);
  return std::bit_cast<double>((bits & 0x7ff0000000000000ull) - (std::uint64_t{23} << 52));
}

Spec default_spec(const Leaf&) {
  Spec s;
  s.kind = Spec::Kind::range;
  s.lo = -10;
  s.hi = 10;
  return s;
}

// The spec of a leaf: its own path, else its parameter's (for a whole struct: "light any").
Spec spec_of(const Contract& c, const Leaf& leaf, std::vector<std::string>* notes) {
  auto it = c.domain.find(leaf.path);
  if (it != c.domain.end()) return it->second;
  std::string p = leaf.path;
  while (p.find('.') != std::string::npos) {
    p = p.substr(0, p.rfind('.'));
    it = c.domain.find(p);
    if (it != c.domain.end()) return it->second;
  }
  if (notes) notes->push_back("no domain for " + leaf.path + ": [-10, 10]");
  return default_spec(leaf);
}

struct Gen {
  std::mt19937_64 rng;
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
  bool coin() { return (rng() & 1u) != 0; }
  double gauss() { return std::normal_distribution<double>(0.0, 1.0)(rng); }

  // Half uniform, half log-spread magnitudes (down to 2^-24 of the range's larger end).
  double in_range(double lo, double hi) {
    if (lo == hi) return lo;
    if (coin()) return uniform(lo, hi);
    double top = std::max(std::fabs(lo), std::fabs(hi));
    double bottom = top * 0x1p-24;
    bool neg = lo < 0 && (hi <= 0 || coin());
    double lim = neg ? std::fabs(lo) : std::fabs(hi);
    double start = neg ? (hi < 0 ? std::fabs(hi) : bottom) : (lo > 0 ? lo : bottom);
    start = std::max(start, bottom);
    if (start >= lim) return uniform(lo, hi);
    double m = std::exp2(uniform(std::log2(start), std::log2(lim)));
    return neg ? -m : m;
  }
};

void unit_vector(Gen& g, int n, float* out) {
  double v[4] = {0, 0, 0, 0}, len = 0;
  do {
    len = 0;
    for (int i = 0; i < n; ++i) {
      v[i] = g.gauss();
      len += v[i] * v[i];
    }
  } while (len < 1e-6);
  len = std::sqrt(len);
  for (int i = 0; i < n; ++i) out[i] = to_float(v[i] / len);
}

// Column-major mat3 of a unit quaternion (x, y, z, w).
void quat_to_mat3(const double q[4], double m[9]) {
  double x = q[0], y = q[1], z = q[2], w = q[3];
  m[0] = 1 - 2 * (y * y + z * z); m[1] = 2 * (x * y + w * z);     m[2] = 2 * (x * z - w * y);
  m[3] = 2 * (x * y - w * z);     m[4] = 1 - 2 * (x * x + z * z); m[5] = 2 * (y * z + w * x);
  m[6] = 2 * (x * z + w * y);     m[7] = 2 * (y * z - w * x);     m[8] = 1 - 2 * (x * x + y * y);
}

void random_leaf(Gen& g, const Leaf& leaf, const Spec& s, float* out) {
  const int n = leaf.size;
  if (leaf.type.scalar == Scalar::bool_) {
    for (int i = 0; i < n; ++i) out[i] = g.coin() ? 1.f : 0.f;
    return;
  }
  switch (s.kind) {
    case Spec::Kind::range:
    case Spec::Kind::any: {
      double lo = s.kind == Spec::Kind::any ? -0x1p20 : s.lo, hi = s.kind == Spec::Kind::any ? 0x1p20 : s.hi;
      for (int i = 0; i < n; ++i) {
        double v = g.in_range(lo, hi);
        if (leaf.type.scalar == Scalar::int_) v = std::clamp(std::round(v), std::ceil(lo), std::floor(hi));
        float f = to_float(v);
        if (f < lo) f = std::nextafter(f, std::numeric_limits<float>::infinity());
        if (f > hi) f = std::nextafter(f, -std::numeric_limits<float>::infinity());
        out[i] = f;
      }
      return;
    }
    case Spec::Kind::unit: unit_vector(g, n, out); return;
    case Spec::Kind::unitquat: unit_vector(g, 4, out); return;
    case Spec::Kind::rotation:
    case Spec::Kind::rigid: {
      float qf[4];
      unit_vector(g, 4, qf);
      double q[4] = {qf[0], qf[1], qf[2], qf[3]}, m[9];
      quat_to_mat3(q, m);
      if (s.kind == Spec::Kind::rotation) {
        for (int i = 0; i < 9; ++i) out[i] = to_float(m[i]);
      } else {
        for (int c = 0; c < 3; ++c) {
          for (int r = 0; r < 3; ++r) out[c * 4 + r] = to_float(m[c * 3 + r]);
          out[c * 4 + 3] = 0.f;
        }
        for (int r = 0; r < 3; ++r) out[12 + r] = to_float(g.in_range(-10, 10));
        out[15] = 1.f;
      }
      return;
    }
  }
}

bool in_spec(const Leaf& leaf, const Spec& s, const float* v) {
  const int n = leaf.size;
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) return false;
  auto orthonormal3 = [](const float* m, int stride) {
    double det = 0;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        double d = 0;
        for (int k = 0; k < 3; ++k) d += double(m[a * stride + k]) * double(m[b * stride + k]);
        if (std::fabs(d - (a == b ? 1.0 : 0.0)) > 1e-5) return false;
      }
    const float* c0 = m; const float* c1 = m + stride; const float* c2 = m + 2 * stride;
    det = double(c0[0]) * (double(c1[1]) * c2[2] - double(c1[2]) * c2[1]) -
          double(c1[0]) * (double(c0[1]) * c2[2] - double(c0[2]) * c2[1]) +
          double(c2[0]) * (double(c0[1]) * c1[2] - double(c0[2]) * c1[1]);
    return det > 0;
  };
  switch (s.kind) {
    case Spec::Kind::any: return true;
    case Spec::Kind::range:
      for (int i = 0; i < n; ++i)
        if (double(v[i]) < double(to_float(s.lo)) || double(v[i]) > double(to_float(s.hi))) return false;
      return true;
    case Spec::Kind::unit:
    case Spec::Kind::unitquat: {
      double len = 0;
      for (int i = 0; i < n; ++i) len += double(v[i]) * v[i];
      return std::fabs(std::sqrt(len) - 1.0) <= 1e-6;
    }
    case Spec::Kind::rotation: return n == 9 && orthonormal3(v, 3);
    case Spec::Kind::rigid:
      return n == 16 && orthonormal3(v, 4) && v[3] == 0.f && v[7] == 0.f && v[11] == 0.f && v[15] == 1.f;
  }
  return false;
}

// Fixed values for one leaf: whole-leaf patterns.
std::vector<std::vector<float>> specials(const Leaf& leaf, const Spec& s) {
  std::vector<std::vector<float>> out;
  const int n = leaf.size;
  auto fill = [&](float v) { out.push_back(std::vector<float>(static_cast<std::size_t>(n), v)); };
  if (leaf.type.scalar == Scalar::bool_) {
    fill(0.f);
    fill(1.f);
    return out;
  }
  if (s.kind == Spec::Kind::range || s.kind == Spec::Kind::any) {
    for (float v : {0.f, kMinNormal, -kMinNormal, 1.f, -1.f, 2.f, -2.f, 0.5f}) fill(v);
    if (s.kind == Spec::Kind::range) {
      float lo = to_float(s.lo), hi = to_float(s.hi);
      fill(lo);
      fill(hi);
      if (leaf.type.scalar == Scalar::float_) {
        fill(std::nextafter(lo, hi));
        fill(std::nextafter(hi, lo));
      }
    }
    if (leaf.type.scalar == Scalar::int_)
      for (auto& v : out)
        for (auto& f : v) f = std::round(f);
    return out;
  }
  if (s.kind == Spec::Kind::unit || s.kind == Spec::Kind::unitquat) {
    for (int i = 0; i < n; ++i)
      for (float sign : {1.f, -1.f}) {
        std::vector<float> v(static_cast<std::size_t>(n), 0.f);
        v[static_cast<std::size_t>(i)] = sign;
        out.push_back(v);
      }
    fill(0.f);          // the zero vector (off the domain: must stay finite)
    fill(kMinNormal);   // a tiny vector: its dot product underflows
    fill(1.f);          // not normalised
    return out;
  }
  // rotation / rigid: the identity, and the zero matrix (off the domain).
  std::vector<float> id(static_cast<std::size_t>(n), 0.f);
  int dim = n == 9 ? 3 : 4;
  for (int i = 0; i < dim; ++i) id[static_cast<std::size_t>(i * dim + i)] = 1.f;
  out.push_back(id);
  fill(0.f);
  return out;
}

const Leaf* find_leaf(const Layout& l, const std::string& path) {
  for (const auto& leaf : l.inputs)
    if (leaf.path == path) return &leaf;
  return nullptr;
}

}  // namespace

std::string_view status_name(Status s) {
  switch (s) {
    case Status::pass: return "pass";
    case Status::fail: return "fail";
    case Status::error: return "error";
    case Status::unsupported: return "unsupported";
  }
  return "?";
}

Inputs make_inputs(const Function& fn, const Layout& l, std::size_t random_count, std::uint64_t seed) {
  Inputs in;
  Gen g{std::mt19937_64(seed ^ fnv(fn.sig.key()))};
  const auto nf = static_cast<std::size_t>(l.in_floats);
  std::vector<Spec> specs;
  for (const auto& leaf : l.inputs) specs.push_back(spec_of(fn.contract, leaf, &in.notes));

  auto base = [&] {
    std::vector<float> v(nf);
    for (std::size_t i = 0; i < l.inputs.size(); ++i)
      random_leaf(g, l.inputs[i], specs[i], v.data() + l.inputs[i].offset);
    return v;
  };
  auto push = [&](const std::vector<float>& v, Origin o) {
    bool ok = true;
    for (std::size_t i = 0; i < l.inputs.size(); ++i)
      ok = ok && in_spec(l.inputs[i], specs[i], v.data() + l.inputs[i].offset);
    in.values.insert(in.values.end(), v.begin(), v.end());
    in.origin.push_back(o);
    in.in_domain.push_back(ok);
    ++in.count;
  };

  // Special values, one leaf at a time.
  for (std::size_t i = 0; i < l.inputs.size(); ++i)
    for (const auto& sv : specials(l.inputs[i], specs[i])) {
      auto v = base();
      std::copy(sv.begin(), sv.end(), v.begin() + l.inputs[i].offset);
      push(v, Origin::special);
    }
  // Every scalar-valued leaf (range, any) at once: all-zero coefficients and the like.
  for (float s : {0.f, 1.f, -1.f, 2.f, kMinNormal}) {
    auto v = base();
    for (std::size_t i = 0; i < l.inputs.size(); ++i)
      if (specs[i].kind == Spec::Kind::range || specs[i].kind == Spec::Kind::any)
        std::fill_n(v.begin() + l.inputs[i].offset, l.inputs[i].size, s);
    push(v, Origin::special);
  }
  {  // everything zero, vectors too
    std::vector<float> v(nf, 0.f);
    push(v, Origin::special);
  }
  // The function's edges.
  for (const auto& e : fn.contract.edges) {
    const Leaf* target = find_leaf(l, e.param);
    const Leaf* other = e.kind == Edge::Kind::constant ? nullptr : find_leaf(l, e.other);
    if (!target || (e.kind != Edge::Kind::constant && (!other || other->size != target->size))) {
      in.notes.push_back("edge '" + e.text + "' names no input of matching size: skipped");
      continue;
    }
    for (int b = 0; b < 16; ++b) {
      auto v = base();
      for (int k = 0; k < target->size; ++k) {
        float x = e.kind == Edge::Kind::constant ? to_float(e.value) : v[static_cast<std::size_t>(other->offset + k)];
        v[static_cast<std::size_t>(target->offset + k)] = e.kind == Edge::Kind::negated ? -x : x;
      }
      push(v, Origin::edge);
      if (target->size == 1 && target->type.scalar == Scalar::float_) {
        auto at = static_cast<std::size_t>(target->offset);
        for (float dir : {1.f, -1.f}) {
          auto w = v;
          w[at] = std::nextafter(w[at], dir * std::numeric_limits<float>::infinity());
          push(w, Origin::edge);
        }
      }
    }
  }
  for (std::size_t i = 0; i < random_count; ++i) push(base(), Origin::random);
  return in;
}

std::string format_input(const Layout& l, const float* in) {
  std::string s;
  for (const auto& leaf : l.inputs) {
    if (!s.empty()) s += ", ";
    s += leaf.path + " = ";
    if (leaf.size > 1) s += "(";
    for (int i = 0; i < leaf.size; ++i) s += (i ? ", " : "") + hex(in[leaf.offset + i]);
    if (leaf.size > 1) s += ")";
  }
  return s;
}

namespace {

struct Weights {
  double fixed = 0, lin = 0;
  double absolute = 0;  // an absolute error a language's rules add (WGSL's inherited acos and asin)
  int trig = 0, logs = 0;
  struct Var {
    std::string name, arg;
    int count;
  };
  std::vector<Var> var;
  std::vector<std::string> exponent_leaves;
};

Weights weights_of(const Contract& c, std::string_view rules, std::vector<std::string>& notes) {
  Weights w;
  for (const auto& op : c.ops) {
    const double k = op.count;
    const std::optional<library::OpCost> cost = library::op_cost(op.name);
    if (!cost) {
      notes.push_back("unknown op '" + op.name + "': counted as one rounding");
      continue;
    }
    const double x = cost->roundings;
    switch (cost->kind) {
      case library::OpCost::Kind::rounded: w.fixed += k * x; w.lin += k * x; break;
      case library::OpCost::Kind::exact: break;
      case library::OpCost::Kind::trig: w.trig += op.count; w.fixed += k * x; break;
      case library::OpCost::Kind::fixed: w.fixed += k * x; break;
      case library::OpCost::Kind::log: w.fixed += k * x; w.logs += op.count; break;
      case library::OpCost::Kind::exponent:
        w.var.push_back({op.name, op.arg, op.count});
        if (op.name == "pow" && !op.arg.empty()) w.exponent_leaves.push_back(op.arg);
        break;
    }
    // WGSL gives acos and asin no bound of their own: they inherit from atan2(sqrt(1 - x*x), x)
    // and atan2(x, sqrt(1 - x*x)). x*x rounds by up to 2^-24, which sqrt turns into up to 2^-12
    // where 1 - x*x is near 0 (|x| near 1), and atan2 passes on with a slope of at most 1.
    if (rules == "wgsl" && (op.name == "acos" || op.name == "asin")) w.absolute += k * 0x1p-12;
  }
  if (c.ops.empty()) {
    notes.push_back("no ops line: budget of 4 roundings");
    w.fixed = w.lin = 4;
  }
  return w;
}

}  // namespace

bool rules_differ(const Contract& c, std::string_view rules) {
  if (rules != "wgsl") return false;
  return std::any_of(c.ops.begin(), c.ops.end(), [](const Op& op) { return op.name == "acos" || op.name == "asin"; });
}

Expected expect(const Function& fn, const Layout& l, const Inputs& in, const Reference& ref,
                const Reference* ref_float, std::string_view rules) {
  Expected e;
  const auto ni = static_cast<std::size_t>(l.in_floats), no = static_cast<std::size_t>(l.out_floats);
  e.ref.resize(in.count * no);
  e.budget.resize(in.count * no);
  e.ref_ftz.assign(in.count * no, std::numeric_limits<double>::quiet_NaN());
  e.ref_finite.resize(in.count, true);
  std::vector<std::string> notes;
  const Weights w = weights_of(fn.contract, rules, notes);
  std::vector<bool> perturb(ni, false), in_m(ni, false);
  for (const auto& leaf : l.inputs) {
    bool exponent = std::find(w.exponent_leaves.begin(), w.exponent_leaves.end(), leaf.path) != w.exponent_leaves.end();
    for (int k = 0; k < leaf.size; ++k) {
      perturb[static_cast<std::size_t>(leaf.offset + k)] = leaf.type.scalar == Scalar::float_;
      in_m[static_cast<std::size_t>(leaf.offset + k)] = !exponent;
    }
  }
  std::vector<bool> discrete(no, false);
  std::vector<std::pair<int, int>> leaf_of(no);  // each output component's leaf [offset, offset + size)
  for (const auto& leaf : l.outputs)
    for (int k = 0; k < leaf.size; ++k) {
      discrete[static_cast<std::size_t>(leaf.offset + k)] = leaf.type.scalar != Scalar::float_;
      leaf_of[static_cast<std::size_t>(leaf.offset + k)] = {leaf.offset, leaf.offset + leaf.size};
    }

  std::vector<double> x(ni), xp(ni), r(no), rp(no), kappa(no), noise(no), rf(no), rpd(no);
  for (std::size_t s = 0; s < in.count; ++s) {
    const float* v = in.values.data() + s * ni;
    double m = 0;
    for (std::size_t i = 0; i < ni; ++i) {
      x[i] = v[i];
      if (in_m[i]) m = std::max(m, std::fabs(x[i]));
    }
    bool denormal = false;
    for (std::size_t i = 0; i < ni; ++i) {
      xp[i] = x[i];
      if (x[i] != 0 && std::fabs(x[i]) < static_cast<double>(kMinNormal)) {
        denormal = true;
        xp[i] = std::copysign(0.0, x[i]);
      }
    }
    if (denormal) {
      ref(xp.data(), rp.data());
      std::copy(rp.begin(), rp.end(), e.ref_ftz.begin() + static_cast<std::ptrdiff_t>(s * no));
    }
    ref(x.data(), r.data());
    bool finite = true;
    for (std::size_t c = 0; c < no; ++c) finite = finite && std::isfinite(r[c]);
    e.ref_finite[s] = finite;
    // kappa: each input moved by half an ULP on its own, the output moves summed. For a sum of
    // terms this is 2^-24 times the sum of the terms' magnitudes, the size of the rounding errors
    // that cancellation exposes; at a discontinuity it is the jump.
    std::fill(kappa.begin(), kappa.end(), 0.0);
    for (std::size_t i = 0; i < ni; ++i) {
      if (!perturb[i] || x[i] == 0) continue;
      std::copy(x.begin(), x.end(), xp.begin());
      xp[i] = x[i] * (1 + 0x1p-24);
      ref(xp.data(), rp.data());
      for (std::size_t c = 0; c < no; ++c) {
        double d = std::fabs(rp[c] - r[c]);
        kappa[c] += std::isfinite(d) ? d : std::numeric_limits<double>::infinity();
      }
    }
    // noise: the formula's float rounding at x and 4 perturbations of it (same inputs both sides).
    std::fill(noise.begin(), noise.end(), 0.0);
    if (ref_float) {
      for (int pattern = 0; pattern < 5; ++pattern) {
        for (std::size_t i = 0; i < ni; ++i) {
          double sign = pattern == 1 ? 1 : pattern == 2 ? -1 : pattern == 3 ? (i % 2 ? 1 : -1) : ((s + i * 7) % 3 ? 1 : -1);
          xp[i] = pattern == 0 || !perturb[i] ? x[i] : static_cast<double>(std::nextafter(static_cast<float>(x[i]), static_cast<float>(sign * INFINITY)));
        }
        (*ref_float)(xp.data(), rf.data());
        if (pattern == 0) std::copy(r.begin(), r.end(), rpd.begin());
        else ref(xp.data(), rpd.data());
        for (std::size_t c = 0; c < no; ++c) {
          double d = std::fabs(rf[c] - rpd[c]);
          if (std::isfinite(d)) noise[c] = std::max(noise[c], d);
        }
      }
    }
    for (std::size_t c = 0; c < no; ++c) {
      // A vector's or matrix's components carry errors on the scale of the whole value (a unit
      // vector's near-zero component is as uncertain as its large ones): ULPs of the leaf's largest.
      double scale = 0;
      for (int k = leaf_of[c].first; k < leaf_of[c].second; ++k) scale = std::max(scale, std::fabs(r[static_cast<std::size_t>(k)]));
      double H = w.fixed, V = 0;
      double lr = std::fabs(r[c]) > 0 ? std::min(std::fabs(std::log2(std::fabs(r[c]))), 126.0) : 126.0;
      for (const auto& var : w.var) {
        double arg = var.name == "exp" ? lr * std::log(2.0) : lr;
        double wt = 6 + 4 * arg;
        if (var.name == "pow") {
          double p = 128;
          if (!var.arg.empty()) {
            char* end = nullptr;
            double num = std::strtod(var.arg.c_str(), &end);
            if (end != var.arg.c_str() && *end == '\0') p = num;
            else if (const Leaf* leaf = find_leaf(l, var.arg)) p = x[static_cast<std::size_t>(leaf->offset)];
          }
          // log2's error (2^-21 absolute in [0.5, 2], 3 ULP outside) times P, in exp2's argument
          wt += std::max(5.55 * std::fabs(p), 8.32 * lr);
        }
        V += var.count * wt;
      }
      double b;
      if (discrete[c]) b = 0.5 + (H + V) * kappa[c];
      else
        b = H * std::max(kappa[c], ulp32(scale) / 2) + V * ulp32(r[c]) / 2 + w.lin * 0x1p-24 * m * std::min(1.0, std::fabs(r[c])) +
            (w.trig * 0x1p-11 + w.logs * 0x1p-21) * std::max(1.0, m) + w.absolute + (H + V) * 0x1p-126;
      if (!discrete[c]) b = std::max(b, 4 * noise[c]);
      e.ref[s * no + c] = r[c];
      e.budget[s * no + c] = b;
    }
  }
  return e;
}

void compare(const Layout& l, const Inputs& in, const Expected& e, const std::vector<float>& gpu, Result& r) {
  const auto ni = static_cast<std::size_t>(l.in_floats), no = static_cast<std::size_t>(l.out_floats);
  r.samples = in.count;
  r.in_domain = r.off_domain = r.off_domain_nonfinite = r.failures = 0;
  r.max_ulp = r.max_abs = r.budget_ratio = 0;
  std::size_t ref_nonfinite = 0;
  // The worst sample of each measure, by index: the strings (its input in %a, the output's name)
  // are made once at the end, not each time a worse sample turns up.
  struct Best {
    bool set = false;
    double value = 0, ref = 0;
    std::size_t s = 0, c = 0;
    void note(double v, std::size_t sample, std::size_t out, double reference) {
      if (set && !(v > value)) return;
      set = true, value = v, s = sample, c = out, ref = reference;
    }
  } nonfinite, by_ulp, by_abs, by_ratio;
  for (std::size_t s = 0; s < in.count; ++s) {
    const float* g_s = gpu.data() + s * no;
    if (!in.in_domain[s]) {
      ++r.off_domain;
      for (std::size_t c = 0; c < no; ++c)
        if (!std::isfinite(g_s[c])) {
          ++r.off_domain_nonfinite;
          if (!nonfinite.set) nonfinite.note(1, s, c, e.ref[s * no + c]);
          break;
        }
      continue;
    }
    ++r.in_domain;
    if (!e.ref_finite[s]) {
      ++ref_nonfinite;
      continue;
    }
    bool failed = false;
    for (std::size_t c = 0; c < no; ++c) {
      const std::size_t at = s * no + c;
      double g = g_s[c], ref = e.ref[at];
      const double b = e.budget[at];
      const bool finite = std::isfinite(g);
      double err = finite ? std::fabs(g - ref) : std::numeric_limits<double>::infinity();
      const double alt = e.ref_ftz[at];
      if (finite && !std::isnan(alt) && std::fabs(g - alt) < err) {
        err = std::fabs(g - alt);
        ref = alt;
      }
      if (!finite && !nonfinite.set) nonfinite.note(1, s, c, e.ref[at]);
      by_ulp.note(err / ulp32(ref), s, c, e.ref[at]);
      by_abs.note(err, s, c, e.ref[at]);
      by_ratio.note(err == 0 ? 0 : err / b, s, c, e.ref[at]);
      if (!(err <= b)) failed = true;
    }
    if (failed) ++r.failures;
  }
  auto finish = [&](const Best& b, Worst& w) {
    if (!b.set) return;
    w.set = true;
    w.value = b.value;
    w.sample = b.s;
    for (const auto& leaf : l.outputs)
      if (static_cast<int>(b.c) >= leaf.offset && static_cast<int>(b.c) < leaf.offset + leaf.size)
        w.output = leaf.size == 1 ? leaf.path : leaf.path + "[" + std::to_string(static_cast<int>(b.c) - leaf.offset) + "]";
    w.gpu = gpu[b.s * no + b.c];
    w.ref = b.ref;
    w.budget = e.budget[b.s * no + b.c];
    w.input = format_input(l, in.values.data() + b.s * ni);
  };
  finish(nonfinite, r.first_nonfinite);
  finish(by_ulp, r.worst_ulp);
  finish(by_abs, r.worst_abs);
  finish(by_ratio, r.worst_ratio);
  r.max_ulp = r.worst_ulp.value;
  r.max_abs = r.worst_abs.value;
  r.budget_ratio = r.worst_ratio.value;
  std::ostringstream msg;
  if (r.failures) msg << r.failures << " of " << r.in_domain << " in-domain samples over budget";
  if (r.off_domain_nonfinite) msg << (r.failures ? "; " : "") << r.off_domain_nonfinite << " of " << r.off_domain
                                  << " off-domain samples not finite";
  if (ref_nonfinite) msg << (msg.tellp() > 0 ? "; " : "") << ref_nonfinite << " in-domain samples where the reference is not finite";
  r.status = (r.failures || r.off_domain_nonfinite || ref_nonfinite) ? Status::fail : Status::pass;
  r.message = msg.str();
}

std::string describe(const Result& r) {
  std::ostringstream o;
  if (r.target.empty()) {  // a configuration that produced no rows (its worker died)
    o << r.backend << "/" << r.driver << ": " << status_name(r.status) << ": " << r.message << "\n";
    return o.str();
  }
  o << r.function << "  [" << r.file << "]\n";
  o << "  " << r.backend << " / " << r.driver << " (" << r.renderer << ", " << r.platform << ") " << r.target << " "
    << r.stage << ", seed " << r.seed << ": " << status_name(r.status);
  if (!r.message.empty()) o << ": " << r.message;
  o << "\n";
  if (r.status == Status::error || r.status == Status::unsupported) return o.str();
  o << "  samples " << r.samples << " (" << r.in_domain << " in domain, " << r.off_domain << " off domain, "
    << r.off_domain_nonfinite << " of those not finite)\n";
  char buf[256];
  // An error is "not finite" when the GPU gave NaN or Inf (never printf's "inf" where a number is meant).
  auto error_text = [](double v, const char* format) {
    if (!std::isfinite(v)) return std::string("not finite");
    char b[64];
    std::snprintf(b, sizeof b, format, v);
    return std::string(b);
  };
  auto value_text = [](double v) { return std::isnan(v) ? std::string("NaN") : std::isinf(v) ? std::string(v > 0 ? "+Inf" : "-Inf") : hex(v); };
  o << "  max ulp " << error_text(r.max_ulp, "%.3g") << ", max abs " << error_text(r.max_abs, "%.3g");
  if (std::isfinite(r.max_abs)) o << " (" << hex(r.max_abs) << ")";
  o << ", budget ratio " << error_text(r.budget_ratio, "%.3g") << "\n";
  auto show = [&](const char* what, const Worst& w) {
    if (!w.set) return;
    std::snprintf(buf, sizeof buf, "%s: %s = %s (gpu) vs %s (reference), budget %s, at ", what, w.output.c_str(),
                  value_text(static_cast<double>(w.gpu)).c_str(), value_text(w.ref).c_str(), value_text(w.budget).c_str());
    o << "  " << buf << w.input << "\n";
  };
  show("worst ratio", r.worst_ratio);
  if (r.worst_ulp.sample != r.worst_ratio.sample) show("worst ulp", r.worst_ulp);
  if (r.worst_abs.sample != r.worst_ratio.sample) show("worst abs", r.worst_abs);
  if (r.first_nonfinite.set) show("not finite", r.first_nonfinite);
  return o.str();
}

}  // namespace shadebook::harness
