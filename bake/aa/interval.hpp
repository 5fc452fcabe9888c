#pragma once
// aa::Interval: a closed range [lo, hi] of doubles, outward rounded.
//
// Rounding: + and - are rounded down/up exactly (TwoSum tells the sign of the rounding error,
// so a representable result stays tight); * / and sqrt are widened by one ulp (the basic operations
// are correctly rounded, so one ulp is enough; exact zeros stay exact); libm functions by
// kLibmUlps ulps (rounding.hpp). The rounding mode is never switched.
//
// Representation: lo <= hi; lo may be -inf and hi +inf (unbounded ranges as in IEEE 1788), never
// lo = +inf or hi = -inf. There is no empty interval: every degenerate case gives a defined,
// nonempty result (see each function) plus a flag. Bounds are never NaN.
#include <algorithm>
#include <cmath>

#include "aa/bool3.hpp"
#include "aa/flags.hpp"
#include "aa/rounding.hpp"

namespace aa {

class Interval {
 public:
  constexpr Interval() noexcept = default;  // [0, 0]
  // A point. NaN gives the whole line, +-inf gives [DBL_MAX, inf] / [-inf, -DBL_MAX], both flagged
  // NonFiniteInput.
  Interval(double v) noexcept : lo_(v), hi_(v) {  // NOLINT: implicit on purpose (mixed arithmetic)
    if (!std::isfinite(v)) *this = from_nonfinite(v);
  }
  // [lo, hi]. NaN bounds or lo > hi give the whole line flagged NonFiniteInput.
  Interval(double lo, double hi, Flags flags = {}) noexcept : lo_(lo), hi_(hi), flags_(flags) {
    if (!(lo <= hi) || lo == kInf || hi == -kInf) *this = invalid(lo, hi, flags);
  }

  static Interval entire(Flags flags = {}) noexcept { return raw(-kInf, kInf, flags); }
  // No checks: the caller guarantees lo <= hi, no NaN.
  static Interval raw(double lo, double hi, Flags flags = {}) noexcept {
    Interval r;
    r.lo_ = lo;
    r.hi_ = hi;
    r.flags_ = flags;
    return r;
  }

  double lo() const noexcept { return lo_; }
  double hi() const noexcept { return hi_; }
  Flags flags() const noexcept { return flags_; }
  void add_flags(Flags f) noexcept { flags_ |= f; }

  // Midpoint (rounded to nearest; finite for bounded intervals, 0 for the whole line).
  double mid() const noexcept;
  // Upper bound on the distance from mid() to either bound.
  double rad() const noexcept;
  // Upper bound on hi - lo.
  double width() const noexcept { return sub_up(hi_, lo_); }
  bool is_point() const noexcept { return lo_ == hi_; }
  bool is_bounded() const noexcept { return std::isfinite(lo_) && std::isfinite(hi_); }
  bool is_entire() const noexcept { return lo_ == -kInf && hi_ == kInf; }
  bool contains(double v) const noexcept { return lo_ <= v && v <= hi_; }
  bool contains(const Interval& o) const noexcept { return lo_ <= o.lo_ && o.hi_ <= hi_; }
  bool contains_zero() const noexcept { return lo_ <= 0.0 && 0.0 <= hi_; }

  Interval& operator+=(const Interval& o) noexcept;
  Interval& operator-=(const Interval& o) noexcept;
  Interval& operator*=(const Interval& o) noexcept;
  Interval& operator/=(const Interval& o) noexcept;

 private:
  static Interval from_nonfinite(double v) noexcept;
  static Interval invalid(double lo, double hi, Flags flags) noexcept;

  double lo_ = 0.0;
  double hi_ = 0.0;
  Flags flags_;
};

// Same bounds (flags ignored).
inline bool identical(const Interval& a, const Interval& b) noexcept { return a.lo() == b.lo() && a.hi() == b.hi(); }

// Smallest interval containing both (the join), flags OR-ed.
inline Interval hull(const Interval& a, const Interval& b) noexcept {
  return Interval::raw(std::min(a.lo(), b.lo()), std::max(a.hi(), b.hi()), a.flags() | b.flags());
}

// ---- arithmetic -------------------------------------------------------------------------------
inline Interval operator+(const Interval& a) noexcept { return a; }
inline Interval operator-(const Interval& a) noexcept { return Interval::raw(-a.hi(), -a.lo(), a.flags()); }

inline Interval operator+(const Interval& a, const Interval& b) noexcept {
  return Interval::raw(add_down(a.lo(), b.lo()), add_up(a.hi(), b.hi()), a.flags() | b.flags());
}
inline Interval operator-(const Interval& a, const Interval& b) noexcept {
  return Interval::raw(sub_down(a.lo(), b.hi()), sub_up(a.hi(), b.lo()), a.flags() | b.flags());
}

// Sign-case multiplication: two products in all but the straddling case.
inline Interval operator*(const Interval& a, const Interval& b) noexcept {
  const double al = a.lo(), ah = a.hi(), bl = b.lo(), bh = b.hi();
  double lo, hi;
  if (al >= 0.0) {
    if (bl >= 0.0) {
      lo = mul_down(al, bl);
      hi = mul_up(ah, bh);
    } else if (bh <= 0.0) {
      lo = mul_down(ah, bl);
      hi = mul_up(al, bh);
    } else {
      lo = mul_down(ah, bl);
      hi = mul_up(ah, bh);
    }
  } else if (ah <= 0.0) {
    if (bl >= 0.0) {
      lo = mul_down(al, bh);
      hi = mul_up(ah, bl);
    } else if (bh <= 0.0) {
      lo = mul_down(ah, bh);
      hi = mul_up(al, bl);
    } else {
      lo = mul_down(al, bh);
      hi = mul_up(al, bl);
    }
  } else {
    if (bl >= 0.0) {
      lo = mul_down(al, bh);
      hi = mul_up(ah, bh);
    } else if (bh <= 0.0) {
      lo = mul_down(ah, bl);
      hi = mul_up(al, bl);
    } else {
      lo = std::min(mul_down(al, bh), mul_down(ah, bl));
      hi = std::max(mul_up(al, bl), mul_up(ah, bh));
    }
  }
  return Interval::raw(lo, hi, a.flags() | b.flags());
}

// Division by a range containing 0 gives the whole line flagged DivisionByZero.
inline Interval operator/(const Interval& a, const Interval& b) noexcept {
  const double al = a.lo(), ah = a.hi(), bl = b.lo(), bh = b.hi();
  const Flags f = a.flags() | b.flags();
  if (bl <= 0.0 && bh >= 0.0) return Interval::entire(f | Flag::DivisionByZero);
  double lo, hi;
  if (bl > 0.0) {
    if (al >= 0.0) {
      lo = div_down(al, bh);
      hi = div_up(ah, bl);
    } else if (ah <= 0.0) {
      lo = div_down(al, bl);
      hi = div_up(ah, bh);
    } else {
      lo = div_down(al, bl);
      hi = div_up(ah, bl);
    }
  } else {
    if (al >= 0.0) {
      lo = div_down(ah, bh);
      hi = div_up(al, bl);
    } else if (ah <= 0.0) {
      lo = div_down(ah, bl);
      hi = div_up(al, bh);
    } else {
      lo = div_down(ah, bh);
      hi = div_up(al, bh);
    }
  }
  return Interval::raw(lo, hi, f);
}

// Mixed operations with a double: the same bounds as with the point interval, without its sign
// cases. A non-finite scalar takes the general path (which flags it).
inline Interval operator+(const Interval& a, double b) noexcept {
  if (!std::isfinite(b)) return a + Interval(b);
  return Interval::raw(add_down(a.lo(), b), add_up(a.hi(), b), a.flags());
}
inline Interval operator+(double a, const Interval& b) noexcept { return b + a; }
inline Interval operator-(const Interval& a, double b) noexcept { return a + (-b); }
inline Interval operator-(double a, const Interval& b) noexcept {
  if (!std::isfinite(a)) return Interval(a) - b;
  return Interval::raw(sub_down(a, b.hi()), sub_up(a, b.lo()), b.flags());
}
inline Interval operator*(const Interval& a, double b) noexcept {
  if (!std::isfinite(b)) return a * Interval(b);
  if (b >= 0.0) return Interval::raw(mul_down(a.lo(), b), mul_up(a.hi(), b), a.flags());
  return Interval::raw(mul_down(a.hi(), b), mul_up(a.lo(), b), a.flags());
}
inline Interval operator*(double a, const Interval& b) noexcept { return b * a; }
inline Interval operator/(const Interval& a, double b) noexcept {
  if (!std::isfinite(b) || b == 0.0) return a / Interval(b);
  if (b > 0.0) return Interval::raw(div_down(a.lo(), b), div_up(a.hi(), b), a.flags());
  return Interval::raw(div_down(a.hi(), b), div_up(a.lo(), b), a.flags());
}
inline Interval operator/(double a, const Interval& b) noexcept { return Interval(a) / b; }

inline Interval& Interval::operator+=(const Interval& o) noexcept { return *this = *this + o; }
inline Interval& Interval::operator-=(const Interval& o) noexcept { return *this = *this - o; }
inline Interval& Interval::operator*=(const Interval& o) noexcept { return *this = *this * o; }
inline Interval& Interval::operator/=(const Interval& o) noexcept { return *this = *this / o; }

inline Interval recip(const Interval& a) noexcept { return Interval(1.0) / a; }

// x^2: tighter than x * x when the range straddles 0 (the result never goes below 0).
inline Interval sqr(const Interval& a) noexcept {
  const double al = a.lo(), ah = a.hi();
  if (al >= 0.0) return Interval::raw(mul_down(al, al), mul_up(ah, ah), a.flags());
  if (ah <= 0.0) return Interval::raw(mul_down(ah, ah), mul_up(al, al), a.flags());
  const double m = std::max(-al, ah);
  return Interval::raw(0.0, mul_up(m, m), a.flags());
}

// sqrt clips the argument to [0, inf): a range reaching below 0 is flagged DomainClipped, one
// entirely below 0 gives [0, 0] (the value of sqrt(max(x, 0))).
inline Interval sqrt(const Interval& a) noexcept {
  Flags f = a.flags();
  double lo = a.lo();
  double hi = a.hi();
  if (lo < 0.0) {
    f |= Flag::DomainClipped;
    lo = 0.0;
    if (hi < 0.0) hi = 0.0;
  }
  return Interval::raw(sqrt_down(lo), sqrt_up(hi), f);
}

inline Interval abs(const Interval& a) noexcept {
  if (a.lo() >= 0.0) return a;
  if (a.hi() <= 0.0) return -a;
  return Interval::raw(0.0, std::max(-a.lo(), a.hi()), a.flags());
}
inline Interval min(const Interval& a, const Interval& b) noexcept {
  return Interval::raw(std::min(a.lo(), b.lo()), std::min(a.hi(), b.hi()), a.flags() | b.flags());
}
inline Interval max(const Interval& a, const Interval& b) noexcept {
  return Interval::raw(std::max(a.lo(), b.lo()), std::max(a.hi(), b.hi()), a.flags() | b.flags());
}

// ---- elementary functions (interval_elementary.cpp; each states its method) ------------------
Interval pow(const Interval& x, int n) noexcept;
Interval pow(const Interval& x, double p) noexcept;
Interval pow(const Interval& x, const Interval& p) noexcept;  // x^p = exp(p log x), x clipped to >= 0
Interval exp(const Interval& x) noexcept;
Interval log(const Interval& x) noexcept;
Interval sin(const Interval& x) noexcept;
Interval cos(const Interval& x) noexcept;
Interval tan(const Interval& x) noexcept;
Interval atan(const Interval& x) noexcept;
Interval atan2(const Interval& y, const Interval& x) noexcept;
// Added for the RenderMan shaders (interval_elementary.cpp states each method):
Interval asin(const Interval& x) noexcept;  // x clipped to [-1, 1] (DomainClipped)
Interval acos(const Interval& x) noexcept;  // x clipped to [-1, 1] (DomainClipped)
Interval sinh(const Interval& x) noexcept;
Interval cosh(const Interval& x) noexcept;
Interval tanh(const Interval& x) noexcept;
Interval exp2(const Interval& x) noexcept;   // 2^x
Interval log2(const Interval& x) noexcept;   // as log: pole at 0, below 0 clipped
Interval log10(const Interval& x) noexcept;  // as log: pole at 0, below 0 clipped
// Enclosures of the functions at a point (the ends above; used by the Affine versions too).
Interval asin_at(double t) noexcept;  // t in [-1, 1]
Interval acos_at(double t) noexcept;  // t in [-1, 1]
Interval sinh_at(double t) noexcept;
Interval cosh_at(double t) noexcept;
Interval tanh_at(double t) noexcept;
Interval exp2_at(double t) noexcept;
Interval log2_at(double t) noexcept;   // t > 0
Interval log10_at(double t) noexcept;  // t > 0
Interval floor(const Interval& x) noexcept;
Interval ceil(const Interval& x) noexcept;
Interval fract(const Interval& x) noexcept;                       // x - floor(x)
Interval mod(const Interval& a, const Interval& b) noexcept;      // a - b floor(a / b)
Interval step(const Interval& edge, const Interval& x) noexcept;  // 0 if x < edge else 1
Interval smoothstep(const Interval& e0, const Interval& e1, const Interval& x) noexcept;
Interval clamp(const Interval& x, const Interval& lo, const Interval& hi) noexcept;
Interval mix(const Interval& a, const Interval& b, const Interval& t) noexcept;  // (1-t) a + t b

// ---- comparisons: certainly / certainly not / unknown over the ranges --------------------------
inline Bool3 operator<(const Interval& a, const Interval& b) noexcept {
  if (a.hi() < b.lo()) return Bool3(true);
  if (a.lo() >= b.hi()) return Bool3(false);
  return Bool3::unknown();
}
inline Bool3 operator<=(const Interval& a, const Interval& b) noexcept {
  if (a.hi() <= b.lo()) return Bool3(true);
  if (a.lo() > b.hi()) return Bool3(false);
  return Bool3::unknown();
}
inline Bool3 operator>(const Interval& a, const Interval& b) noexcept { return b < a; }
inline Bool3 operator>=(const Interval& a, const Interval& b) noexcept { return b <= a; }
inline Bool3 operator<(const Interval& a, double b) noexcept { return a < Interval(b); }
inline Bool3 operator<(double a, const Interval& b) noexcept { return Interval(a) < b; }
inline Bool3 operator<=(const Interval& a, double b) noexcept { return a <= Interval(b); }
inline Bool3 operator<=(double a, const Interval& b) noexcept { return Interval(a) <= b; }
inline Bool3 operator>(const Interval& a, double b) noexcept { return Interval(b) < a; }
inline Bool3 operator>(double a, const Interval& b) noexcept { return b < Interval(a); }
inline Bool3 operator>=(const Interval& a, double b) noexcept { return Interval(b) <= a; }
inline Bool3 operator>=(double a, const Interval& b) noexcept { return b <= Interval(a); }

// select: a where cond is true, b where false, the join of both (flagged Discontinuity) where
// unknown.
inline Interval select(Bool3 cond, const Interval& a, const Interval& b) noexcept {
  if (cond.is_true()) return a;
  if (cond.is_false()) return b;
  Interval h = hull(a, b);
  h.add_flags(Flag::Discontinuity);
  return h;
}
inline Interval select(bool cond, const Interval& a, const Interval& b) noexcept { return cond ? a : b; }

// Bounds for generic code.
inline double lower(const Interval& x) noexcept { return x.lo(); }
inline double upper(const Interval& x) noexcept { return x.hi(); }
inline Interval to_interval(const Interval& x) noexcept { return x; }

}  // namespace aa
