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

// The angle of the points of a box that neither contains the origin nor touches the negative
// x axis is an arc whose ends are at corners: libm atan2 at the four corners, widened by 2 ulps.
// A box that touches or crosses the negative x axis (the branch cut), or contains the origin, gets
// [-pi, pi] (Discontinuity): on the axis itself atan2 is +pi for y = +0 but -pi for y = -0, and a
// point evaluation can produce either zero, so both ends belong to the range.
Interval atan2(const Interval& y, const Interval& x) noexcept {
  Flags f = y.flags() | x.flags();
  const double yl = (y.lo() == 0.0) ? 0.0 : y.lo(), yh = y.hi(), xl = x.lo(), xh = x.hi();
  if (y.contains_zero() && xl < 0.0) return Interval::raw(-kPiUp, kPiUp, f | Flag::Discontinuity);
  if (y.contains_zero() && x.contains_zero()) return Interval::raw(-kPiUp, kPiUp, f | Flag::Discontinuity);
  double lo = kInf, hi = -kInf;
  auto corner = [&](double yy, double xx) {
    if (yy == 0.0 && xx > 0.0) {  // exact 0
      lo = std::min(lo, 0.0);
      hi = std::max(hi, 0.0);
      return;
    }
    const double v = std::atan2(yy == 0.0 ? 0.0 : yy, xx);
    lo = std::min(lo, libm_down(v));
    hi = std::max(hi, libm_up(v));
  };
  corner(yl, xl);
  corner(yl, xh);
  corner(yh, xl);
  corner(yh, xh);
  return Interval::raw(std::max(lo, -kPiUp), std::min(hi, kPiUp), f);
}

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

Interval clamp(const Interval& x, const Interval& lo, const Interval& hi) noexcept {
  return min(max(x, lo), hi);
}

// a + t (b - a): the same function as (1 - t) a + t b, with t once (tighter in interval arithmetic).
Interval mix(const Interval& a, const Interval& b, const Interval& t) noexcept {
  return a + t * (b - a);
}

}  // namespace aa
