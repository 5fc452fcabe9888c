#pragma once
// Directed rounding without switching the rounding mode.
//
// Every operation in this folder runs in the default IEEE 754 round-to-nearest mode. A bound in a
// direction is obtained in one of two ways, named at each use:
//   * one-ulp widening: an IEEE basic operation (+ - * / sqrt) is correctly rounded, so the exact
//     result lies in [next_down(r), next_up(r)] of the rounded result r (this holds for subnormal
//     results and for overflow to +-inf too: next_down(+inf) = DBL_MAX); this is how Interval
//     products, quotients and roots are rounded (std::nextafter would give the same values;
//     next_up here is bit arithmetic, without a library call); sums use TwoSum instead, which
//     finds the sign of the rounding error and keeps representable sums exact;
//   * error-free bounds: a rounding error that is bounded a priori (|fl(x op y) - x op y| <=
//     u |fl(x op y)| + eta, u = 2^-53, eta = 2^-1075 for products and quotients, 0 for sums) is
//     accumulated into an UpperSum, whose value() is rounded up.
// Library functions (exp, sin, ...) are not correctly rounded: their results are widened by
// kLibmUlps ulps (see there).
// The project compiles with -ffp-contract=off: no fused multiply-add may merge two roundings.
#include <bit>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <limits>

#include "aa/fp_environment.hpp"

namespace aa {

inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline constexpr double kMaxDouble = DBL_MAX;
// Unit roundoff of round-to-nearest double.
inline constexpr double kUnitRoundoff = 0x1p-53;
// Smallest positive subnormal (2 * eta).
inline constexpr double kMinSubnormal = 0x1p-1074;

// Smallest double above x (IEEE 754 nextUp): +inf and NaN stay, next_up(-inf) = -DBL_MAX.
// Bit manipulation instead of std::nextafter: no library call, same result.
inline double next_up(double x) noexcept {
  if (!(x < kInf)) return x;           // +inf or NaN
  if (x == 0.0) return kMinSubnormal;  // +0 and -0
  auto bits = std::bit_cast<std::uint64_t>(x);
  bits += (x > 0.0) ? 1u : ~std::uint64_t{0};  // towards larger magnitude if positive, else smaller
  return std::bit_cast<double>(bits);
}

// Largest double below x (IEEE 754 nextDown).
inline double next_down(double x) noexcept { return -next_up(-x); }

// Branch-free outward steps for a value v that is the round-to-nearest result of one operation
// on exact operands: below_rounded(v) <= exact <= above_rounded(v). The step |v| 2^-51 + 2^-1074
// is at least 2 ulps of v (4 u |v|) for normal v, at least the smallest subnormal otherwise; the
// operations that apply it round by at most u |result| each, which leaves more than the u |v| of
// the original rounding (subnormal sums and differences are exact). Infinite v stays infinite.
// Cheaper than add_down/add_up (no TwoSum, no branch) and at most 3 ulps looser: for bounds whose
// last ulps do not matter (the affine range handed to the next approximation). Not for
// below_rounded(+inf) or above_rounded(-inf) (NaN).
inline double below_rounded(double v) noexcept { return v - (std::fabs(v) * 0x1p-51 + 0x1p-1074); }
inline double above_rounded(double v) noexcept { return v + (std::fabs(v) * 0x1p-51 + 0x1p-1074); }

// Glibc's libm is not correctly rounded. Its documented maximum errors for x86_64 double in
// round-to-nearest (sysdeps/x86_64/fpu/libm-test-ulps, "Known Maximum Errors in Math Functions" of
// the glibc manual) are: exp 1, log 1, sin 1, cos 1, sincos 1, tan 0 (i.e. below 1), atan 1,
// atan2 0, pow 1 ulp. A result within 1 ulp of the exact value f is within 2 ulps of the rounded
// result r even where f and r sit on either side of a power of two (the ulp halves there), so
// libm results are widened by 2 ulps. tests/aa/containment_test measures the largest error seen
// against MPFR for each function and fails if it exceeds 1 ulp, which keeps this margin honest.
inline constexpr int kLibmUlps = 2;

inline double libm_down(double r) noexcept {
  for (int i = 0; i < kLibmUlps; ++i) r = next_down(r);
  return r;
}
inline double libm_up(double r) noexcept {
  for (int i = 0; i < kLibmUlps; ++i) r = next_up(r);
  return r;
}

// Exact rounding error of a sum (Knuth's TwoSum): x + y = s + err exactly when s is finite.
// Returns NaN or inf when s overflowed or an input is infinite.
inline double two_sum_error(double x, double y, double s) noexcept {
  const double yy = s - x;
  const double xx = s - yy;
  return (x - xx) + (y - yy);
}

// Sum rounded down / up: tight (the exact sum when it is representable), from TwoSum. (Measured:
// no slower in interval expressions than one-ulp widening.)
inline double add_down(double x, double y) noexcept {
  const double s = x + y;
  if (s == kInf) return (x == kInf || y == kInf) ? kInf : kMaxDouble;  // finite overflow
  if (s == -kInf) return -kInf;
  return two_sum_error(x, y, s) < 0.0 ? next_down(s) : s;
}
inline double add_up(double x, double y) noexcept {
  const double s = x + y;
  if (s == -kInf) return (x == -kInf || y == -kInf) ? -kInf : -kMaxDouble;
  if (s == kInf) return kInf;
  return two_sum_error(x, y, s) > 0.0 ? next_up(s) : s;
}
inline double sub_down(double x, double y) noexcept { return add_down(x, -y); }
inline double sub_up(double x, double y) noexcept { return add_up(x, -y); }

// Products and quotients rounded down / up by one-ulp widening. A zero factor (or an infinite
// divisor) gives an exact zero, also for 0 * inf, which IEEE 1788 defines as 0 for bounds. A
// result that underflowed to zero keeps the sign of the exact value: the bound on that side is 0.
inline double mul_down(double x, double y) noexcept {
  if (x == 0.0 || y == 0.0) return 0.0;
  const double p = x * y;
  if (p == 0.0) return std::signbit(x) != std::signbit(y) ? -kMinSubnormal : 0.0;
  return next_down(p);
}
inline double mul_up(double x, double y) noexcept {
  if (x == 0.0 || y == 0.0) return 0.0;
  const double p = x * y;
  if (p == 0.0) return std::signbit(x) != std::signbit(y) ? 0.0 : kMinSubnormal;
  return next_up(p);
}
inline double div_down(double x, double y) noexcept {
  if (x == 0.0 || std::isinf(y)) return 0.0;
  const double q = x / y;
  if (q == 0.0) return std::signbit(x) != std::signbit(y) ? -kMinSubnormal : 0.0;
  return next_down(q);
}
inline double div_up(double x, double y) noexcept {
  if (x == 0.0 || std::isinf(y)) return 0.0;
  const double q = x / y;
  if (q == 0.0) return std::signbit(x) != std::signbit(y) ? 0.0 : kMinSubnormal;
  return next_up(q);
}
inline double sqrt_down(double x) noexcept {
  if (x == 0.0 || x == kInf) return std::sqrt(x);
  const double r = next_down(std::sqrt(x));
  return r < 0.0 ? 0.0 : r;
}
inline double sqrt_up(double x) noexcept {
  if (x == 0.0 || x == kInf) return std::sqrt(x);
  return next_up(std::sqrt(x));
}

// Accumulates nonnegative error contributions; value() is an upper bound on their exact sum.
//
// Contributions:
//   add_exact(v):        v is exactly the quantity (a representable error radius, an exact TwoSum
//                        error, a coefficient being condensed);
//   add(v, k):           v was computed in round-to-nearest from nonnegative exact values by at most
//                        k successive roundings (sums, products, quotients; a sum of n terms counts
//                        n - 1), so that, apart from underflow, the exact quantity is at most
//                        v (1 - u)^-k (u = 2^-53);
//   add_underflow(k):    k absolute underflow errors of eta = 2^-1075 each (one per product or
//                        quotient above that may have underflowed).
// The running sum is rounded to nearest too (one more rounding per contribution). With K the
// largest k plus the number of contributions, value() multiplies by M = 1 + (K + 6) 2^-52:
//   * (1 - u)^-K <= 1 + (K + 1) 2^-53 for K < 2^26, and the rounding of the product itself costs
//     at most a factor (1 - u) when the product is a normal number, so fl(sum M) leaves at least
//     3 2^-52 of relative slack beyond all rounding errors;
//   * above 2^-960 that slack exceeds 2^-1011, more than any count (< 2^60) of underflow errors;
//   * below 2^-960 the product is rounded up by one ulp (which also covers a subnormal product)
//     and the underflow count times 2^-1074 (twice eta) is added, rounded up.
// This keeps subnormal arithmetic (slow on x86: a microcode assist per operation) and the
// bit manipulation of next_up out of the normal path. A single exact contribution is returned as
// it is.
class UpperSum {
 public:
  UpperSum() = default;
  void add_exact(double v) noexcept {
    if (v != 0.0) {
      sum_ += v;
      ++terms_;
    }
  }
  void add(double v, int roundings) noexcept {
    sum_ += v;
    ++terms_;
    if (roundings > chain_) chain_ = roundings;
    rounded_ = true;
  }
  void add_underflow(int k) noexcept { underflows_ += k; }
  double raw() const noexcept { return sum_; }
  double value() const noexcept {
    if (!rounded_ && underflows_ == 0 && terms_ <= 1) return sum_;
    const double margin = 1.0 + (chain_ + terms_ + 6) * 0x1p-52;
    double r = sum_ * margin;
    if (r < 0x1p-960) {
      r = next_up(r);
      if (underflows_ > 0) r = next_up(r + underflows_ * kMinSubnormal);
    }
    return r;
  }

 private:
  double sum_ = 0.0;
  int terms_ = 0;
  int chain_ = 0;
  int underflows_ = 0;
  bool rounded_ = false;
};

// The same bound in one step, for the common case of a fixed chain: an upper bound on a
// nonnegative exact quantity that was computed as v from nonnegative exact values by at most 64
// roundings (sums, products, quotients, relative error <= u each) with at most `underflows`
// (< 2^40) absolute underflow errors of eta. v (1 + 2^-46) leaves 128 u of relative slack, which
// covers (1 - u)^-64 and the rounding of the product whenever it is normal; below 2^-960 the result
// is rounded up by one ulp (covering a subnormal product) and the underflows are added. An exact 0
// computed without possible underflows stays 0.
inline double up_err(double v, int underflows) noexcept {
  double r = v * (1.0 + 0x1p-46);
  if (r < 0x1p-960) {
    if (r == 0.0 && underflows == 0) return 0.0;
    r = next_up(r + underflows * kMinSubnormal);
  }
  return r;
}

// Lower bound on an exact nonnegative quantity whose value v was computed by at most k roundings
// with at most `underflows` underflow errors: exact >= v (1 - u)^k - underflows eta, and
// (1 - u)^k >= 1 - (k + 1) 2^-53; clamped at 0.
// As in UpperSum, above 2^-960 the margin's 3 2^-52 of extra relative slack covers underflow.
inline double lower_bound_of_rounded(double v, int roundings, int underflows) noexcept {
  const double margin = 1.0 - (roundings + 4) * 0x1p-52;
  double r = next_down(v * margin);
  if (underflows > 0 && r < 0x1p-960) r = next_down(r - underflows * kMinSubnormal);
  return r > 0.0 ? r : 0.0;
}

}  // namespace aa
