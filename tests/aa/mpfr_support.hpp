#pragma once
// Test support: the MPFR reference type, random affine forms and noise assignments, and exact
// containment checks (all arithmetic of a check is done in MPFR, so the check itself never rounds
// in our favour).
#include <boost/multiprecision/mpfr.hpp>

#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <unordered_map>

#include "aa/aa.hpp"

namespace aa_test {

// Mp: the 200-bit reference for transcendental functions. MpExact: 2400 bits, enough to hold
// any sum of products of two doubles exactly (exponents 2^-2148 .. 2^2048 would need more, but
// noise values are >= 2^-60 or 0 and at most a few dozen terms are summed), so form values and the
// containment checks themselves are exact; only transcendental references round (to 200 bits,
// far below the ulp-level slack of every bound they are compared with).
using Mp = boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<200>, boost::multiprecision::et_off>;
using MpExact =
    boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<2400>, boost::multiprecision::et_off>;

#ifndef AA_TRIAL_SCALE
#define AA_TRIAL_SCALE 1
#endif
inline constexpr long kTrialScale = AA_TRIAL_SCALE;

// The stress builds compile the same tests with more trials; their test names get a suffix so
// that ctest (which keys tests and their labels by name) keeps the two sets apart.
#if AA_TRIAL_SCALE > 1
#define AA_SUITE(name) name##_stress
#else
#define AA_SUITE(name) name
#endif

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : gen_(seed) {}
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(gen_); }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(gen_); }
  bool chance(double p) { return uniform(0.0, 1.0) < p; }
  // A noise value in [-1, 1] with extra weight on the ends, near the ends and 0.
  double noise() {
    const int k = integer(0, 9);
    if (k == 0) return -1.0;
    if (k == 1) return 1.0;
    if (k == 2) return 1.0 - std::ldexp(1.0, -integer(1, 52));
    if (k == 3) return -1.0 + std::ldexp(1.0, -integer(1, 52));
    if (k == 4) return 0.0;
    return uniform(-1.0, 1.0);
  }
  // A magnitude: mostly moderate, sometimes tiny or huge (1e-300 .. 1e300).
  double scale() {
    const int k = integer(0, 9);
    if (k < 6) return std::pow(10.0, uniform(-3.0, 3.0));
    if (k < 8) return std::pow(10.0, uniform(-300.0, -3.0));
    return std::pow(10.0, uniform(3.0, 300.0));
  }
  std::mt19937_64& engine() { return gen_; }

 private:
  std::mt19937_64 gen_;
};

// Noise values of every symbol of the operands (by id bits), plus one per form for its
// anonymous error term.
struct Noise {
  std::unordered_map<std::uint64_t, double> value;
  double get_or_draw(std::uint64_t id, Rng& rng) {
    auto it = value.find(id);
    if (it != value.end()) return it->second;
    const double e = rng.noise();
    value.emplace(id, e);
    return e;
  }
};

// The exact value of form x at the noise assignment (its symbols drawn if new), with its error
// term at err_noise.
inline MpExact form_value(const aa::Affine& x, Noise& noise, Rng& rng, double err_noise) {
  MpExact v = x.centre();
  for (int i = 0; i < x.size(); ++i) v += MpExact(x.coef(i)) * MpExact(noise.get_or_draw(x.id(i).bits(), rng));
  v += MpExact(x.error()) * MpExact(err_noise);
  return v;
}

struct Check {
  bool range_ok = true;
  bool value_ok = true;
  bool radius_ok = true;  // radius() >= sum |coefficients| + error, exactly
  bool ok() const { return range_ok && value_ok && radius_ok; }
};

// tol: the uncertainty of a reference value that was itself rounded (0 for exact references).
inline bool interval_contains(const aa::Interval& r, const MpExact& v, const MpExact& tol = MpExact(0)) {
  return MpExact(r.lo()) - tol <= v && v <= MpExact(r.hi()) + tol;
}

// Containment of the true value z_true in the result form z: its range, and its value at the
// operands' noise assignment (symbols z shares with the operands take their values; z's new
// symbols and its error term are free in [-1, 1], so they widen the value by their radius).
inline Check affine_contains(const aa::Affine& z, const Noise& noise, const MpExact& z_true,
                             const MpExact& tol = MpExact(0)) {
  Check c;
  if (z.is_entire()) return c;
  c.range_ok = interval_contains(z.range(), z_true, tol);
  MpExact v = z.centre();
  MpExact slack = z.error();
  for (int i = 0; i < z.size(); ++i) {
    auto it = noise.value.find(z.id(i).bits());
    if (it != noise.value.end())
      v += MpExact(z.coef(i)) * MpExact(it->second);
    else
      slack += abs(MpExact(z.coef(i)));
  }
  c.value_ok = abs(z_true - v) <= slack + tol;
  MpExact sum = z.error();
  for (int i = 0; i < z.size(); ++i) sum += abs(MpExact(z.coef(i)));
  c.radius_ok = sum <= MpExact(z.radius());
  return c;
}

inline std::string describe(const aa::Affine& x) {
  std::string s = "centre " + std::to_string(x.centre()) + " err " + std::to_string(x.error()) + " terms";
  char buf[64];
  for (int i = 0; i < x.size(); ++i) {
    std::snprintf(buf, sizeof buf, " [%llu%s]%.17g", static_cast<unsigned long long>(x.id(i).serial()),
                  x.id(i).is_input() ? "i" : "", x.coef(i));
    s += buf;
  }
  const aa::Interval r = x.range();
  std::snprintf(buf, sizeof buf, " range [%.17g, %.17g]", r.lo(), r.hi());
  return s + buf + " flags " + aa::to_string(x.flags());
}

inline std::string to_string(const MpExact& v) { return v.str(25, std::ios_base::scientific); }

}  // namespace aa_test
