// Interval versions of the elementary and shading functions. Each states how it bounds the range.
#include <cmath>
#include <numbers>

#include "aa/interval.hpp"

namespace aa {
namespace {

// pi/2 and pi rounded up: the doubles nearest to them are below the exact values.
const double kHalfPiUp = next_up(std::numbers::pi / 2);
const double kPiUp = next_up(std::numbers::pi);

Interval clamp_to(Interval r, double lo, double hi) {
  return Interval::raw(std::max(r.lo(), lo), std::min(r.hi(), hi), r.flags());
}

void sincos_raw(double x, double* s, double* c) { ::sincos(x, s, c); }

// Rigorous sign of a libm value v (error <= 1 ulp): +1, -1, or 0 if undetermined.
int libm_sign(double v) {
  if (libm_down(v) > 0.0) return 1;
  if (libm_up(v) < 0.0) return -1;
  return 0;
}

// Range of sin (phase = 0) or cos (phase = 1) over [p, q], true width < pi (so at most one critical
// point inside). The derivative (cos for sin, -sin for cos) is evaluated at both ends with its
// rigorous sign: equal strict signs mean monotone; + then - means a maximum (1) inside, - then + a
// minimum (-1). An undetermined sign means an end lies (almost) on a critical point: its extremum
// (the sign of the function there) is included.
void trig_piece(bool is_cos, double p, double q, double& lo, double& hi) {
  double sp, cp, sq, cq;
  sincos_raw(p, &sp, &cp);
  sincos_raw(q, &sq, &cq);
  const double fp = is_cos ? cp : sp, fq = is_cos ? cq : sq;
  const double dp = is_cos ? -sp : cp, dq = is_cos ? -sq : cq;
  lo = std::min(lo, libm_down(std::min(fp, fq)));
  hi = std::max(hi, libm_up(std::max(fp, fq)));
  const int sdp = libm_sign(dp), sdq = libm_sign(dq);
  if (sdp > 0 && sdq < 0) hi = 1.0;
  if (sdp < 0 && sdq > 0) lo = -1.0;
  if (sdp == 0) (fp > 0.0 ? hi : lo) = (fp > 0.0 ? 1.0 : -1.0);
  if (sdq == 0) (fq > 0.0 ? hi : lo) = (fq > 0.0 ? 1.0 : -1.0);
}

Interval trig_range(bool is_cos, const Interval& x) {
  const double a = x.lo(), b = x.hi();
  if (!x.is_bounded() || !(b - a < 6.0)) return Interval::raw(-1.0, 1.0, x.flags());
  if (a == b && a == 0.0) return Interval(is_cos ? 1.0 : 0.0, is_cos ? 1.0 : 0.0, x.flags());
  double lo = kInf, hi = -kInf;
  if (b - a > 3.0) {  // two pieces of width < pi
    const double m = a + 0.5 * (b - a);
    trig_piece(is_cos, a, m, lo, hi);
    trig_piece(is_cos, m, b, lo, hi);
  } else {
    trig_piece(is_cos, a, b, lo, hi);
  }
  return Interval::raw(std::max(lo, -1.0), std::min(hi, 1.0), x.flags());
}

double pow_raw(double t, double p) { return std::pow(t, p); }

// Lower and upper bounds of t^p at a point (libm pow widened; exact zero stays zero).
double pow_down(double t, double p) {
  if (t == 0.0) return pow_raw(t, p);
  return libm_down(pow_raw(t, p));
}
double pow_up(double t, double p) {
  if (t == 0.0) return pow_raw(t, p);
  return libm_up(pow_raw(t, p));
}

// Flag Overflow when a finite input produced an infinite bound.
Flags overflow_flag(const Interval& in, const Interval& out) {
  if ((std::isinf(out.hi()) && std::isfinite(in.hi()) && std::isfinite(in.lo())) ||
      (std::isinf(out.lo()) && std::isfinite(in.lo()) && std::isfinite(in.hi())))
    return Flag::Overflow;
  return {};
}

// Bounds of smoothstep(a, b, x) at a point (a, b, x doubles), see the Interval smoothstep.
Interval smoothstep_point(double a, double b, double x) {
  if (x < a) return Interval(0.0);
  if (!(x < b)) return Interval(1.0);
  // a <= x < b, so b - a > 0 and w in [0, 1].
  Interval w = (Interval(x) - Interval(a)) / (Interval(b) - Interval(a));
  w = clamp_to(w, 0.0, 1.0);
  Interval s = sqr(w) * (Interval(3.0) - Interval(2.0) * w);
  return clamp_to(s, 0.0, 1.0);
}

}  // namespace

std::string to_string(Flags f) {
  if (f.none()) return "none";
  std::string s;
  auto add = [&](Flag g, const char* name) {
    if (!f.has(g)) return;
    if (!s.empty()) s += '|';
    s += name;
  };
  add(Flag::DivisionByZero, "DivisionByZero");
  add(Flag::DomainClipped, "DomainClipped");
  add(Flag::Overflow, "Overflow");
  add(Flag::NonFiniteInput, "NonFiniteInput");
  add(Flag::Discontinuity, "Discontinuity");
  return s;
}

Interval Interval::from_nonfinite(double v) noexcept {
  if (v == kInf) return raw(kMaxDouble, kInf, Flag::NonFiniteInput);
  if (v == -kInf) return raw(-kInf, -kMaxDouble, Flag::NonFiniteInput);
  return entire(Flag::NonFiniteInput);
}

Interval Interval::invalid(double lo, double hi, Flags flags) noexcept {
  if (lo == kInf && hi == kInf) return raw(kMaxDouble, kInf, flags | Flag::NonFiniteInput);
  if (lo == -kInf && hi == -kInf) return raw(-kInf, -kMaxDouble, flags | Flag::NonFiniteInput);
  return entire(flags | Flag::NonFiniteInput);
}

double Interval::mid() const noexcept {
  if (lo_ == hi_) return lo_;
  if (lo_ == -kInf) return hi_ == kInf ? 0.0 : -kMaxDouble;
  if (hi_ == kInf) return kMaxDouble;
  double m = 0.5 * (lo_ + hi_);
  if (!std::isfinite(m)) m = 0.5 * lo_ + 0.5 * hi_;
  return std::clamp(m, lo_, hi_);
}

double Interval::rad() const noexcept {
  const double m = mid();
  return std::max(sub_up(hi_, m), sub_up(m, lo_));
}

// ---- pow ---------------------------------------------------------------------------------------
// Integer powers: t^n is monotone on t >= 0 and on t <= 0 (even n: symmetric; odd n: increasing),
// so the range comes from the ends (and 0 for even n straddling 0); libm pow widened by 2 ulps.
// A negative exponent with 0 in the range is a pole: the whole line, DivisionByZero.
Interval pow(const Interval& x, int n) noexcept {
  const Flags f = x.flags();
  if (n == 0) return Interval(1.0, 1.0, f);
  if (n == 1) return x;
  if (n == 2) return sqr(x);
  const double a = x.lo(), b = x.hi(), p = n;
  const bool even = (n % 2) == 0;
  Interval r;
  if (n > 0) {
    if (!even) {
      r = Interval::raw(pow_down(a, p), pow_up(b, p), f);
    } else if (a >= 0.0) {
      r = Interval::raw(pow_down(a, p), pow_up(b, p), f);
    } else if (b <= 0.0) {
      r = Interval::raw(pow_down(b, p), pow_up(a, p), f);
    } else {
      r = Interval::raw(0.0, pow_up(std::max(-a, b), p), f);
    }
    if (even) r = Interval::raw(std::max(r.lo(), 0.0), r.hi(), f);
  } else {
    if (x.contains_zero()) return Interval::entire(f | Flag::DivisionByZero);
    if (a > 0.0) {
      r = Interval::raw(std::max(pow_down(b, p), 0.0), pow_up(a, p), f);
    } else if (even) {
      r = Interval::raw(std::max(pow_down(a, p), 0.0), pow_up(b, p), f);
    } else {
      r = Interval::raw(pow_down(b, p), std::min(pow_up(a, p), 0.0), f);
    }
  }
  r.add_flags(overflow_flag(x, r));
  return r;
}

// Real exponent: an integral p (|p| < 2^31) is pow(x, int), defined for negative x too. Otherwise
// the domain is t >= 0 (t > 0 for p < 0): a range reaching below 0 is clipped (DomainClipped),
// t^p is increasing for p > 0 and decreasing for p < 0; 0 with p < 0 is a pole (upper bound inf,
// DivisionByZero). A NaN or infinite exponent gives the whole line, NonFiniteInput.
Interval pow(const Interval& x, double p) noexcept {
  Flags f = x.flags();
  if (!std::isfinite(p)) return Interval::entire(f | Flag::NonFiniteInput);
  if (p == std::trunc(p) && std::fabs(p) < 0x1p31) return pow(x, static_cast<int>(p));
  double a = x.lo(), b = x.hi();
  if (a < 0.0) {
    f |= Flag::DomainClipped;
    a = 0.0;
    if (b < 0.0) {
      if (p > 0.0) return Interval(0.0, 0.0, f);
      return Interval::entire(f | Flag::DivisionByZero);
    }
  }
  Interval r;
  if (p > 0.0) {
    r = Interval::raw(std::max(pow_down(a, p), 0.0), pow_up(b, p), f);
  } else {
    // The pole at 0: the upper bound is inf; at [0, 0] the lower one is the largest double (an
    // interval never has lo = +inf: [DBL_MAX, inf] with the flag, as for a point at +inf).
    if (a == 0.0) f |= Flag::DivisionByZero;
    const double lo = b == 0.0 ? kMaxDouble : std::min(std::max(pow_down(b, p), 0.0), kMaxDouble);
    r = Interval::raw(lo, a == 0.0 ? kInf : pow_up(a, p), f);
  }
  r.add_flags(overflow_flag(Interval::raw(a, b), r));
  return r;
}

// IEEE 1788 pow(x, p) = exp(p log x): x is clipped to [0, inf) (DomainClipped). For t > 0, t^s is
// monotone in t for fixed s and in s for fixed t, so its extremes over the box are at corners;
// t = 0 contributes 0 (if some s > 0) and a pole (if some s < 0: upper bound inf, DivisionByZero).
Interval pow(const Interval& x, const Interval& p) noexcept {
  Flags f = x.flags() | p.flags();
  double a = x.lo();
  const double b = x.hi(), c = p.lo(), d = p.hi();
  if (a < 0.0) {
    f |= Flag::DomainClipped;
    a = 0.0;
    if (b < 0.0) return Interval::entire(f);
  }
  if (b == 0.0 && d <= 0.0) return Interval::entire(f | Flag::DomainClipped | Flag::DivisionByZero);
  double lo = kInf, hi = -kInf;
  auto corner = [&](double t, double s) {
    const double v = pow_raw(t, s);
    lo = std::min(lo, libm_down(v));
    hi = std::max(hi, libm_up(v));
  };
  if (b > 0.0) {
    corner(b, c);
    corner(b, d);
  }
  if (a > 0.0) {
    corner(a, c);
    corner(a, d);
  } else {
    if (d > 0.0) lo = std::min(lo, 0.0), hi = std::max(hi, 0.0);
    if (c < 0.0) hi = kInf, f |= Flag::DivisionByZero;
  }
  if (lo == kInf) return Interval::entire(f | Flag::DomainClipped);
  Interval r = Interval::raw(std::max(lo, 0.0), hi, f);
  r.add_flags(overflow_flag(Interval::raw(a, b), r));
  return r;
}

// ---- exp, log ----------------------------------------------------------------------------------
// Monotone: libm at the ends, widened by 2 ulps (exp(0) = 1 exactly); overflow of a finite bound
// gives +inf and the Overflow flag.
Interval exp(const Interval& x) noexcept {
  const double a = x.lo(), b = x.hi();
  const double lo = (a == 0.0) ? 1.0 : std::max(libm_down(std::exp(a)), 0.0);
  const double hi = (b == 0.0) ? 1.0 : libm_up(std::exp(b));
  Interval r = Interval::raw(lo, hi, x.flags());
  r.add_flags(overflow_flag(x, r));
  return r;
}

// Increasing on (0, inf): libm at the ends widened by 2 ulps (log(1) = 0 exactly). A range reaching
// 0 has lower bound -inf (DivisionByZero: the pole at 0); one reaching below 0 is clipped
// (DomainClipped); one entirely at or below 0 gives the whole line.
Interval log(const Interval& x) noexcept {
  Flags f = x.flags();
  const double a = x.lo(), b = x.hi();
  if (a < 0.0) f |= Flag::DomainClipped;
  if (b <= 0.0) return Interval::entire(f | Flag::DivisionByZero);
  const double hi = (b == 1.0) ? 0.0 : libm_up(std::log(b));
  if (a <= 0.0) return Interval::raw(-kInf, hi, f | Flag::DivisionByZero);
  const double lo = (a == 1.0) ? 0.0 : libm_down(std::log(a));
  return Interval::raw(lo, hi, f);
}

// ---- trigonometric -----------------------------------------------------------------------------
// sin, cos: a width >= 6 (or unbounded) gives [-1, 1]; otherwise at most two pieces of width < pi
// are bounded by trig_piece (rigorous derivative signs at the ends, libm widened by 2 ulps).
Interval sin(const Interval& x) noexcept { return trig_range(false, x); }
Interval cos(const Interval& x) noexcept { return trig_range(true, x); }

// tan is increasing between poles (zeros of cos), which are pi apart. A width >= 3 (< pi, so it
// may hold a pole) or cos changing sign between the ends (exactly one zero then, as the width is
// < pi) gives the whole line with DivisionByZero; otherwise libm at the ends widened by 2 ulps.
Interval tan(const Interval& x) noexcept {
  const Flags f = x.flags();
  const double a = x.lo(), b = x.hi();
  if (!x.is_bounded() || !(b - a < 3.0)) return Interval::entire(f | Flag::DivisionByZero);
  if (a == 0.0 && b == 0.0) return Interval(0.0, 0.0, f);
  const int sa = libm_sign(std::cos(a)), sb = libm_sign(std::cos(b));
  if (sa == 0 || sa != sb) return Interval::entire(f | Flag::DivisionByZero);
  return Interval::raw(libm_down(std::tan(a)), libm_up(std::tan(b)), f);
}

// Increasing: libm at the ends widened by 2 ulps, clipped to [-pi/2, pi/2] rounded outward.
Interval atan(const Interval& x) noexcept {
  const double a = x.lo(), b = x.hi();
  const double lo = (a == 0.0) ? 0.0 : std::max(libm_down(std::atan(a)), -kHalfPiUp);
  const double hi = (b == 0.0) ? 0.0 : std::min(libm_up(std::atan(b)), kHalfPiUp);
  return Interval::raw(lo, hi, x.flags());
}

// The angle of the points of a box. A box that touches or crosses the negative x axis (the branch
// cut: y's range contains 0 and x's reaches below 0) gets [-pi, pi] (Discontinuity): on the axis
// itself atan2 is +pi for y = +0 but -pi for y = -0, and a point evaluation can produce either
// zero, so both ends belong to the range. Otherwise the box lies in the half-plane x >= 0 or off
// the x axis, where atan2 is continuous except at the origin and monotone along each edge, so its
// extremes over the box are at corners: libm atan2 at the corners, widened by 2 ulps; exact 0 for
// a corner on the positive x axis and [pi/2] rounded outward for one on the y axis (the signs of
// zeros do not matter there: atan2(+-0, x > 0) = +-0, atan2(y != 0, +-0) = sign(y) pi/2; the same
// for the limits at a finite corner coordinate beside an infinite one). A box containing the
// origin gets [-pi, pi] (Discontinuity), as atan2(+-0, +-0) of libm is 0 or +-pi.
Interval atan2(const Interval& y, const Interval& x) noexcept {
  Flags f = y.flags() | x.flags();
  const double yl = (y.lo() == 0.0) ? 0.0 : y.lo(), yh = (y.hi() == 0.0) ? 0.0 : y.hi();
  const double xl = (x.lo() == 0.0) ? 0.0 : x.lo(), xh = (x.hi() == 0.0) ? 0.0 : x.hi();
  const bool y_has_zero = yl <= 0.0 && 0.0 <= yh;
  if (y_has_zero && xl < 0.0) return Interval::raw(-kPiUp, kPiUp, f | Flag::Discontinuity);
  // A box containing the origin: IEEE 1788 leaves atan2(0, 0) undefined, but the point evaluation
  // the shaders make gives 0 for (+-0, +0) and +-pi for (+-0, -0), and an x range [0, ...] may hold
  // -0: all of [-pi, pi] belongs to the range (measured: skipping the origin corner let the
  // expression-tree stress test escape).
  if (y_has_zero && xl == 0.0) return Interval::raw(-kPiUp, kPiUp, f | Flag::Discontinuity);
  const double half_pi_down = std::numbers::pi / 2;
  double lo = kInf, hi = -kInf;
  auto corner = [&](double yy, double xx) {
    if (yy == 0.0 && xx == 0.0) return;  // the origin: outside the domain
    if (yy == 0.0) {                     // xx > 0 here: exact 0
      lo = std::min(lo, 0.0);
      hi = std::max(hi, 0.0);
      return;
    }
    if (xx == 0.0 || (std::isinf(yy) && std::isfinite(xx))) {  // on the y axis (or its limit): sign(yy) pi/2
      lo = std::min(lo, yy > 0.0 ? half_pi_down : -kHalfPiUp);
      hi = std::max(hi, yy > 0.0 ? kHalfPiUp : -half_pi_down);
      return;
    }
    if (xx == kInf && std::isfinite(yy)) {  // the limit along the positive x axis: exact 0
      lo = std::min(lo, 0.0);
      hi = std::max(hi, 0.0);
      return;
    }
    const double v = std::atan2(yy, xx);
    lo = std::min(lo, libm_down(v));
    hi = std::max(hi, libm_up(v));
  };
  corner(yl, xl);
  corner(yl, xh);
  corner(yh, xl);
  corner(yh, xh);
  return Interval::raw(std::max(lo, -kPiUp), std::min(hi, kPiUp), f);
}

// ---- functions added for the RenderMan shaders -------------------------------------------------
// asin, acos, exp2 and log2 take libm at the ends widened by 2 ulps (measured within 1 ulp by
// LibmAccuracy). glibc's sinh, cosh, tanh and log10 are not within 1 ulp (measured up to 1.8, 1.0,
// 2.2 and 1.6 ulps), so they are not used: sinh, cosh and tanh are built from exp (and a series
// near 0), log10 from log2 times an outward-rounded log10(2). Exact cases stay exact where the
// standard's vectors have them (asin(0), acos(1), 2^n, log2(2^n), log10(10^k)).
namespace {

const Interval kLn2 = Interval::raw(0x1.62e42fefa39efp-1, 0x1.62e42fefa39fp-1);        // ln 2
const Interval kLog10Of2 = Interval::raw(0x1.34413509f79fep-2, 0x1.34413509f79ffp-2);  // log10(2)
const double kHalfPiDown = std::numbers::pi / 2;                                       // the double below pi/2
const double kPiDown = std::numbers::pi;                                               // the double below pi

// e^t / 2 at a point: for |t| <= 700 the libm enclosure of e^t halved (exact: the halves are normal
// numbers, >= e^-700 / 2 > 2^-1011); beyond, exp(t - ln 2) over the interval t - [ln 2], which stays
// finite up to t = 710.47 (e^t itself overflows at 709.78).
Interval half_exp_at(double t) {
  if (std::fabs(t) <= 700.0) {
    const Interval e = exp(Interval(t));
    return Interval::raw(0.5 * e.lo(), 0.5 * e.hi());
  }
  return exp(Interval(t) - kLn2);
}

}  // namespace

// sinh at a point (an enclosure). |t| < 1/2: sinh t = t + t^3/6 + R with the Lagrange remainder
// R = cosh(xi) t^5 / 120, of the sign of t and |R| <= cosh(1/2) |t|^5 / 120 < 0.0095 |t|^5 (no
// cancellation near 0). Elsewhere e^t/2 - e^-t/2 (the subtraction loses at most a factor
// (e^t + e^-t)/(e^t - e^-t) < 2.2 of relative accuracy for |t| >= 1/2). Overflow gives an upper
// bound of +inf (for t > 0) or a lower bound of -inf.
Interval sinh_at(double t) noexcept {
  if (t == 0.0) return Interval(0.0);
  if (std::fabs(t) < 0.5) {
    const Interval s(t);
    const Interval base = s + sqr(s) * s / 6.0;
    const double a = std::fabs(t);
    const double r = mul_up(mul_up(mul_up(a, a), mul_up(a, a)), mul_up(a, 0.0095));
    return base + (t > 0.0 ? Interval::raw(0.0, r) : Interval::raw(-r, 0.0));
  }
  return half_exp_at(t) - half_exp_at(-t);
}

// cosh at a point: e^t/2 + e^-t/2 (no cancellation), at least 1.
Interval cosh_at(double t) noexcept {
  if (t == 0.0) return Interval(1.0);
  const Interval c = half_exp_at(t) + half_exp_at(-t);
  return Interval::raw(std::max(c.lo(), 1.0), std::max(c.hi(), 1.0));
}

// tanh at a point: sinh / cosh in interval arithmetic, within [-1, 1]. For |t| >= 20,
// 1 - |tanh t| = 2 / (e^{2|t|} + 1) < 2 e^-40 < 2^-57, so |tanh t| lies in (1 - 2^-53, 1): the
// interval [next_down(1), 1] (signed).
Interval tanh_at(double t) noexcept {
  if (t == 0.0) return Interval(0.0);
  if (std::fabs(t) >= 20.0) {
    const double below_one = next_down(1.0);
    return t > 0.0 ? Interval::raw(below_one, 1.0) : Interval::raw(-1.0, -below_one);
  }
  const Interval q = sinh_at(t) / cosh_at(t);
  return Interval::raw(std::max(q.lo(), -1.0), std::min(q.hi(), 1.0));
}

// asin at a point of [-1, 1]: libm widened by 2 ulps, within [-pi/2, pi/2] rounded outward; exact at
// 0, [pi/2] rounded outward at +-1.
Interval asin_at(double t) noexcept {
  if (t == 0.0) return Interval(0.0);
  if (t == 1.0) return Interval::raw(kHalfPiDown, kHalfPiUp);
  if (t == -1.0) return Interval::raw(-kHalfPiUp, -kHalfPiDown);
  const double r = std::asin(t);
  return Interval::raw(std::max(libm_down(r), -kHalfPiUp), std::min(libm_up(r), kHalfPiUp));
}

// acos at a point of [-1, 1]: libm widened by 2 ulps, within [0, pi] rounded up; exact at 1,
// [pi/2] and [pi] rounded outward at 0 and -1.
Interval acos_at(double t) noexcept {
  if (t == 1.0) return Interval(0.0);
  if (t == 0.0) return Interval::raw(kHalfPiDown, kHalfPiUp);
  if (t == -1.0) return Interval::raw(kPiDown, kPiUp);
  const double r = std::acos(t);
  return Interval::raw(std::max(libm_down(r), 0.0), std::min(libm_up(r), kPiUp));
}

// 2^t at a point: exact for integers in [-1074, 1023], else libm widened by 2 ulps (at least 0).
Interval exp2_at(double t) noexcept {
  if (t == std::trunc(t) && t >= -1074.0 && t <= 1023.0) return Interval(std::ldexp(1.0, static_cast<int>(t)));
  const double r = std::exp2(t);
  return Interval::raw(std::max(libm_down(r), 0.0), libm_up(r));
}

// log2 at a point t > 0: exact for powers of two, else libm widened by 2 ulps.
Interval log2_at(double t) noexcept {
  if (std::isfinite(t)) {
    int e = 0;
    if (std::frexp(t, &e) == 0.5) return Interval(static_cast<double>(e - 1));
  }
  const double r = std::log2(t);
  return Interval::raw(libm_down(r), libm_up(r));
}

// log10 at a point t > 0: exact for 10^k, k = 0..22 (the powers of ten that are doubles), else
// log2(t) log10(2) in interval arithmetic.
Interval log10_at(double t) noexcept {
  double p = 1.0;
  for (int k = 0; k <= 22 && p <= t; ++k, p *= 10.0)
    if (p == t) return Interval(static_cast<double>(k));
  return log2_at(t) * kLog10Of2;
}

namespace {
// [-1, 1] clipping for asin and acos: DomainClipped where the range leaves it; a range entirely
// outside becomes the nearest end (the value of f(clamp(x, -1, 1))).
void clip_unit(double& a, double& b, Flags& f) {
  if (a < -1.0 || b > 1.0) f |= Flag::DomainClipped;
  a = std::clamp(a, -1.0, 1.0);
  b = std::clamp(b, -1.0, 1.0);
}

// log2 / log10 over a range (increasing on (0, inf)): as log, a range reaching 0 has lower bound
// -inf (DivisionByZero), one reaching below 0 is clipped (DomainClipped), one at or below 0 is the
// whole line.
Interval log_base(const Interval& x, Interval (*at)(double) noexcept) {
  Flags f = x.flags();
  const double a = x.lo(), b = x.hi();
  if (a < 0.0) f |= Flag::DomainClipped;
  if (b <= 0.0) return Interval::entire(f | Flag::DivisionByZero);
  const double hi = (b == kInf) ? kInf : at(b).hi();
  if (a <= 0.0) return Interval::raw(-kInf, hi, f | Flag::DivisionByZero);
  return Interval::raw(at(a).lo(), hi, f);
}
}  // namespace

// asin: increasing on [-1, 1]; the argument clipped (clip_unit), the ends by asin_at.
Interval asin(const Interval& x) noexcept {
  Flags f = x.flags();
  double a = x.lo(), b = x.hi();
  clip_unit(a, b, f);
  return Interval::raw(asin_at(a).lo(), asin_at(b).hi(), f);
}

// acos: decreasing on [-1, 1]; the argument clipped (clip_unit), the ends by acos_at.
Interval acos(const Interval& x) noexcept {
  Flags f = x.flags();
  double a = x.lo(), b = x.hi();
  clip_unit(a, b, f);
  return Interval::raw(acos_at(b).lo(), acos_at(a).hi(), f);
}

// sinh: increasing; the ends by sinh_at; an infinite end stays infinite; overflow of a finite end
// gives an infinite bound and the Overflow flag.
Interval sinh(const Interval& x) noexcept {
  const double a = x.lo(), b = x.hi();
  const double lo = (a == -kInf) ? -kInf : sinh_at(a).lo();
  const double hi = (b == kInf) ? kInf : sinh_at(b).hi();
  Interval r = Interval::raw(lo, hi, x.flags());
  r.add_flags(overflow_flag(x, r));
  return r;
}

// cosh: decreasing on t <= 0, increasing on t >= 0 (minimum 1 at 0); the ends by cosh_at.
Interval cosh(const Interval& x) noexcept {
  const double a = x.lo(), b = x.hi();
  auto upper_at = [](double t) { return std::isinf(t) ? kInf : cosh_at(t).hi(); };
  auto lower_at = [](double t) { return std::isinf(t) ? kInf : cosh_at(t).lo(); };
  double lo, hi;
  if (a >= 0.0) {
    lo = lower_at(a), hi = upper_at(b);
  } else if (b <= 0.0) {
    lo = lower_at(b), hi = upper_at(a);
  } else {
    lo = 1.0, hi = std::max(upper_at(a), upper_at(b));
  }
  if (lo == kInf) lo = kMaxDouble;  // never lo = +inf (the point +-inf: [DBL_MAX, inf])
  Interval r = Interval::raw(lo, hi, x.flags());
  r.add_flags(overflow_flag(x, r));
  return r;
}

// tanh: increasing, within [-1, 1]; the ends by tanh_at (+-1 at infinite ends).
Interval tanh(const Interval& x) noexcept {
  const double a = x.lo(), b = x.hi();
  const double lo = (a == -kInf) ? -1.0 : tanh_at(a).lo();
  const double hi = (b == kInf) ? 1.0 : tanh_at(b).hi();
  return Interval::raw(lo, hi, x.flags());
}

// 2^x: increasing, at least 0; the ends by exp2_at; overflow of a finite end gives +inf (Overflow).
Interval exp2(const Interval& x) noexcept {
  const double a = x.lo(), b = x.hi();
  const double lo = (a == -kInf) ? 0.0 : std::min(exp2_at(a).lo(), kMaxDouble);
  const double hi = (b == kInf) ? kInf : exp2_at(b).hi();
  Interval r = Interval::raw(lo, hi, x.flags());
  r.add_flags(overflow_flag(x, r));
  return r;
}

Interval log2(const Interval& x) noexcept { return log_base(x, log2_at); }
Interval log10(const Interval& x) noexcept { return log_base(x, log10_at); }

// ---- discontinuous -----------------------------------------------------------------------------
// floor and ceil are exact on doubles and monotone; a range crossing an integer is flagged
// Discontinuity (the result is then the join of the sides, [floor(lo), floor(hi)]).
Interval floor(const Interval& x) noexcept {
  const double lo = std::floor(x.lo()), hi = std::floor(x.hi());
  Interval r = Interval::raw(lo, hi, x.flags());
  if (lo != hi) r.add_flags(Flag::Discontinuity);
  return r;
}
Interval ceil(const Interval& x) noexcept {
  const double lo = std::ceil(x.lo()), hi = std::ceil(x.hi());
  Interval r = Interval::raw(lo, hi, x.flags());
  if (lo != hi) r.add_flags(Flag::Discontinuity);
  return r;
}

// x - floor(x): exact shift inside one unit cell, otherwise the join [0, 1] (Discontinuity).
Interval fract(const Interval& x) noexcept {
  if (!x.is_bounded()) return Interval::raw(0.0, 1.0, x.flags() | Flag::Discontinuity);
  const double k = std::floor(x.lo());
  if (std::floor(x.hi()) != k) return Interval::raw(0.0, 1.0, x.flags() | Flag::Discontinuity);
  return clamp_to(x - Interval(k), 0.0, 1.0);
}

// a - b floor(a / b). A divisor range containing 0 gives the whole line (DivisionByZero). If a / b
// stays inside one unit cell k the result is a - b k (interval arithmetic), intersected with the
// range of mod, [0, b] for b > 0 and [b, 0] for b < 0; otherwise it is that range (Discontinuity).
Interval mod(const Interval& a, const Interval& b) noexcept {
  const Flags f = a.flags() | b.flags();
  if (b.contains_zero()) return Interval::entire(f | Flag::DivisionByZero);
  const bool positive = b.lo() > 0.0;
  const double range_lo = positive ? 0.0 : b.lo();
  const double range_hi = positive ? b.hi() : 0.0;
  const Interval q = a / b;
  const double k = std::floor(q.lo());
  if (!q.is_bounded() || std::floor(q.hi()) != k || !std::isfinite(k))
    return Interval::raw(range_lo, range_hi, f | Flag::Discontinuity);
  Interval r = a - b * Interval(k);
  r = Interval::raw(std::max(r.lo(), range_lo), std::min(r.hi(), range_hi), f);
  if (r.lo() > r.hi()) r = Interval::raw(range_lo, range_hi, f);
  return r;
}

// 0 where x < edge, 1 elsewhere; [0, 1] (Discontinuity) where unknown.
Interval step(const Interval& edge, const Interval& x) noexcept {
  const Flags f = edge.flags() | x.flags();
  const Bool3 below = x < edge;
  if (below.is_true()) return Interval(0.0, 0.0, f);
  if (below.is_false()) return Interval(1.0, 1.0, f);
  return Interval::raw(0.0, 1.0, f | Flag::Discontinuity);
}

// smoothstep(a, b, x) = 0 if x < a, else 1 if x >= b, else w^2 (3 - 2w) with w = (x - a)/(b - a).
// It is nondecreasing in x and nonincreasing in a and in b (also where a >= b, where it is the
// step at a), so its range over the box is [s(a.hi, b.hi, x.lo), s(a.lo, b.lo, x.hi)]; each end is
// evaluated with interval arithmetic.
Interval smoothstep(const Interval& e0, const Interval& e1, const Interval& x) noexcept {
  const Flags f = e0.flags() | e1.flags() | x.flags();
  const Interval lo = smoothstep_point(e0.hi(), e1.hi(), x.lo());
  const Interval hi = smoothstep_point(e0.lo(), e1.lo(), x.hi());
  return Interval::raw(lo.lo(), std::max(lo.lo(), hi.hi()), f);
}

Interval clamp(const Interval& x, const Interval& lo, const Interval& hi) noexcept { return min(max(x, lo), hi); }

// a + t (b - a): the same function as (1 - t) a + t b, with t once (tighter in interval arithmetic).
Interval mix(const Interval& a, const Interval& b, const Interval& t) noexcept { return a + t * (b - a); }

}  // namespace aa
