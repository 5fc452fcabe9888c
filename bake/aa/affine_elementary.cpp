// Non-affine operations on affine forms.
//
// Univariate functions follow one scheme (seed paper, section 3): with [a, b] the range of x,
// choose a slope alpha in plain floating point, then bound the band of g(t) = f(t) - alpha t over
// [a, b] rigorously with interval arithmetic, and return alpha x + mid(band) + rad(band) e_new
// (AffineOps::apply_linear; e_new a new symbol with x's groups). How the band is bounded:
//   * convex f (convex_band): max g is at an end (g(a), g(b) in interval arithmetic); min g is
//     bounded below by the supporting line at a point t near the tangent point f'(t) = alpha:
//     g(s) >= g(t) + g'(t)(s - t) for every s, minimised over s in {a, b}, with g(t) and
//     g'(t) = f'(t) - alpha as intervals. Any t gives a rigorous bound; a good t gives a tight one.
//   * concave f: the mirror image (concave_band).
//   * other smooth f (taylor_band): Taylor at the midpoint m with Lagrange remainder,
//     g(s) in g(m) + g'(m)(s - m) + f''([a, b]) / 2 (s - m)^2, all in interval arithmetic.
// Slopes: Chebyshev (the secant slope, optimal for convex and concave f) unless the range of the
// result would leave the sign of f (exp, 1/x, x^2, x^p): then min-range (the slope at the end where
// f is smallest, which makes g monotone and the result's range that of f). For sin, cos, tan,
// atan and smoothstep the slope is f'(m), within O(w^2) of the Chebyshev slope; where that form's
// range would be wider than interval arithmetic's, the interval result is used (slope 0).
// Rounding: every f value is an interval (libm widened by 2 ulps, or IEEE operations widened by
// one ulp); the band is an interval rounded outward; apply_linear bounds the rounding of
// alpha x + beta and rounds delta up. Domain edges are stated per function.
#include <cmath>
#include <numbers>

#include "aa/affine.hpp"
#include "aa/affine_ops.hpp"

namespace aa {

using detail::AffineOps;

namespace {

const double kHalfPi = std::numbers::pi / 2;             // below pi/2
const double kHalfPiUp = next_up(std::numbers::pi / 2);  // above pi/2

Interval g_at(const Interval& ft, double alpha, double t) { return ft - Interval(alpha) * Interval(t); }

Interval checked(double lo, double hi) { return Interval(lo, hi); }

Interval convex_band(double a, double b, double alpha, const Interval& fa, const Interval& fb, double t,
                     const Interval& ft, const Interval& dft) {
  const Interval ga = g_at(fa, alpha, a), gb = g_at(fb, alpha, b);
  const double hi = std::max(ga.hi(), gb.hi());
  const Interval gt = g_at(ft, alpha, t);
  const Interval dg = dft - Interval(alpha);
  const Interval la = gt + dg * (Interval(a) - Interval(t));
  const Interval lb = gt + dg * (Interval(b) - Interval(t));
  return checked(std::min(la.lo(), lb.lo()), hi);
}

Interval concave_band(double a, double b, double alpha, const Interval& fa, const Interval& fb, double t,
                      const Interval& ft, const Interval& dft) {
  return -convex_band(a, b, -alpha, -fa, -fb, t, -ft, -dft);
}

Interval taylor_band(double a, double b, double alpha, double m, const Interval& fm, const Interval& dfm,
                     const Interval& d2f) {
  const Interval h = Interval::raw(sub_down(a, m), sub_up(b, m));
  const Interval h2_half = sqr(h) * Interval(0.5);
  return g_at(fm, alpha, m) + (dfm - Interval(alpha)) * h + d2f * h2_half;
}

// A point of [a, b] (the midpoint for NaN or out-of-range input).
double clamp_t(double t, double a, double b) {
  if (t >= a && t <= b) return t;
  if (t < a) return a;
  if (t > b) return b;
  return a + 0.5 * (b - a);
}

double midpoint(double a, double b) { return a + 0.5 * (b - a); }

// Lower end of the range of alpha t + band over t in [a, b].
double form_lower(double a, double b, double alpha, const Interval& band) {
  return (Interval(alpha) * Interval::raw(a, b) + band).lo();
}

Affine constant(double v, Flags f) {
  Affine z(v);
  return AffineOps::set_flags(z, f);
}

Interval libm_point(double r) { return Interval::raw(libm_down(r), libm_up(r)); }

// ---- narrow ranges: the Taylor form (AffineOps::apply_taylor) ---------------------------------
// Where the range is narrow relative to the function's scale, the Taylor form needs one libm
// call and a few operations, against the Chebyshev construction's four calls and some twenty
// interval operations, at the same width to leading order. Each function states its bounds on
// f(m), f'(m) and f'' over the range. Relative error constants: kLib = 2^-51 covers a libm result
// within 1 ulp (documented, see rounding.hpp) and IEEE results within 1/2 ulp; kFew = 2^-48 covers
// a few more roundings of a quantity derived from those. They are only used on normal numbers
// (>= 2^-900 in magnitude), where relative bounds hold and their products stay normal.
constexpr double kLib = 0x1p-51;
constexpr double kFew = 0x1p-48;
constexpr double kNormalFloor = 0x1p-900;

bool normal_or_zero(double v) { return v == 0.0 || std::fabs(v) >= kNormalFloor; }

// Upper / lower bounds on a quantity v computed from exact values with a relative error of at
// most 24 u (u = 2^-53; a few roundings, or a libm value within 2 ulps and some roundings): 2^-48 |v|
// = 32 u |v| exceeds that error plus the two roundings of the bound itself, and 2^-900 covers the
// absolute errors of tiny values. No branches and no bit manipulation (the narrow-range paths run
// these a dozen times per operation); the loss, 2^-48 relative, is far below the widths they bound.
inline double up4(double v) { return v + (std::fabs(v) * 0x1p-48 + 0x1p-900); }
inline double down4(double v) { return v - (std::fabs(v) * 0x1p-48 + 0x1p-900); }

struct NarrowRange {
  double m, hmax;
};

// Midpoint and half-width (rounded up) of [a, b].
NarrowRange narrow(double a, double b) {
  const double m = midpoint(a, b);
  return {m, up4(std::max(b - m, m - a))};
}

// |v| (1 + rel) rounded up: an upper bound on a magnitude known to relative error rel.
// (For a normal product, multiplying by 1 + rel + 2^-51 instead of rounding up by one ulp is at
// least as large: fl(p (1 + 2^-51)) >= p + ulp(p).)
double up_rel(double v, double rel) {
  const double p = std::fabs(v) * (1.0 + rel + 0x1p-51);
  return p >= 0x1p-1020 ? p : next_up(p);
}
// |v| rel rounded up: the error bound itself. rel is a power of two, so the product is exact
// for the normal numbers it is used on (|v| rel >= 2^-951).
double rel_err(double v, double rel) { return std::fabs(v) * rel; }

// t^p at a point (interval pow, which widens libm by 2 ulps).
Interval pow_at(double t, double p) { return pow(Interval(t), p); }

// x^p over t in [a, b], a >= 0 (a > 0 for p < 0), p not 0 or 1. Convex for p > 1 (increasing) and
// p < 0 (decreasing), concave for 0 < p < 1. Chebyshev slope; min-range when the form's range
// would go below 0. f'(t) = p f(t) / t as an interval (t > 0).
Affine power_positive(const Affine& x, double a, double b, double p, Flags f) {
  const Interval fa = pow_at(a, p), fb = pow_at(b, p);
  if (!fb.is_bounded() || !fa.is_bounded()) return Affine::entire(x.flags() | f | Flag::Overflow);
  if (a == b) return AffineOps::apply_linear(x, 0.0, fa, fa, f);
  double alpha = (std::pow(b, p) - std::pow(a, p)) / (b - a);
  double t = std::pow(alpha / p, 1.0 / (p - 1.0));
  t = clamp_t(t, a, b);
  if (!(t > 0.0)) t = midpoint(a, b);
  const Interval ft = pow_at(t, p);
  const Interval dft = Interval(p) * ft / Interval(t);
  const bool convex = p > 1.0 || p < 0.0;
  Interval band = convex ? convex_band(a, b, alpha, fa, fb, t, ft, dft) : concave_band(a, b, alpha, fa, fb, t, ft, dft);
  if (convex && form_lower(a, b, alpha, band) < 0.0) {
    if (p > 1.0) {  // alpha <= f'(a) <= f'(t): g nondecreasing
      alpha = (a == 0.0) ? 0.0 : std::max((Interval(p) * fa / Interval(a)).lo(), 0.0);
      band = checked(g_at(fa, alpha, a).lo(), g_at(fb, alpha, b).hi());
    } else {  // alpha >= f'(b) >= f'(t): g nonincreasing
      alpha = (Interval(p) * fb / Interval(b)).hi();
      band = checked(g_at(fb, alpha, b).lo(), g_at(fa, alpha, a).hi());
    }
  }
  return AffineOps::apply_linear(x, alpha, band,
                                 p > 0.0 ? Interval::raw(fa.lo(), fb.hi()) : Interval::raw(fb.lo(), fa.hi()), f);
}

// Taylor band for the trigonometric-like functions, with the fallback to the interval result.
// The two are compared by what they add that is not linear in x: the band against the interval.
// Both results keep iv as their bound, so the Taylor form is never wider; comparing whole widths
// instead (alpha (b - a) + band against iv) rejected it for every monotone function, whose exact
// range iv is always a little narrower, and dropped the linear part where it mattered most
// (smoothstep: a texel's mean could then not be bounded better than its range).
Affine taylor_or_interval(const Affine& x, double a, double b, const Interval& iv, const Interval& fm,
                          const Interval& dfm, const Interval& d2f, double m, Flags f) {
  const double alpha = dfm.mid();
  const Interval band = taylor_band(a, b, alpha, m, fm, dfm, d2f);
  if (!band.is_bounded() || !(band.hi() - band.lo() < iv.hi() - iv.lo()))
    return AffineOps::apply_linear(x, 0.0, iv, iv, f);
  return AffineOps::apply_linear(x, alpha, band, iv, f);
}

// max(0, t) on a range straddling 0: Chebyshev (secant) slope b / (b - a); g is convex and
// piecewise linear, so its max is at an end and its min at the kink (g(0) = 0) or an end.
Affine max0_straddling(const Affine& d, double a, double b) {
  const double alpha = b / (b - a);
  const Interval ga = g_at(Interval(0.0), alpha, a), gb = g_at(Interval(b), alpha, b);
  const Interval band = checked(std::min({0.0, ga.lo(), gb.lo()}), std::max({0.0, ga.hi(), gb.hi()}));
  return AffineOps::apply_linear(d, alpha, band, Interval(0.0, b), {});
}

// The smoothstep polynomial S(t) = 0 (t <= 0), 3t^2 - 2t^3 (0 < t < 1), 1 (t >= 1) on a point.
Interval cubic_at(double t) {
  if (t <= 0.0) return Interval(0.0);
  if (t >= 1.0) return Interval(1.0);
  const Interval w(t);
  const Interval s = sqr(w) * (Interval(3.0) - Interval(2.0) * w);
  return Interval::raw(std::max(s.lo(), 0.0), std::min(s.hi(), 1.0));
}

// S(w) for an affine w. S is C1 with S'' = 6 - 12t on (0, 1) and 0 outside, so the Taylor band
// holds across the joins at 0 and 1 (integral remainder); S is nondecreasing, so its interval
// range is [S(a), S(b)].
Affine smooth_cubic(const Affine& w, Flags f) {
  const Interval r = w.range();
  const double a = r.lo(), b = r.hi();
  if (b <= 0.0) return constant(0.0, w.flags() | f);
  if (a >= 1.0) return constant(1.0, w.flags() | f);
  const Interval iv = Interval::raw(cubic_at(a).lo(), cubic_at(b).hi());
  if (a == b || !r.is_bounded()) return AffineOps::apply_linear(w, 0.0, iv, iv, f);
  const double m = midpoint(a, b);
  const Interval fm = cubic_at(m);
  Interval dfm(0.0);
  if (m > 0.0 && m < 1.0) {
    const Interval mm(m);
    dfm = Interval(6.0) * mm * (Interval(1.0) - mm);
  }
  const Interval inner = Interval::raw(std::max(a, 0.0), std::min(b, 1.0));
  Interval d2f = Interval(6.0) - Interval(12.0) * inner;
  if (a < 0.0 || b > 1.0) d2f = hull(d2f, Interval(0.0));
  return taylor_or_interval(w, a, b, iv, fm, dfm, d2f, m, f);
}

// The form that carries a new symbol for a binary operation's interval fallback.
const Affine& base_of(const Affine& x, const Affine& y) { return x.context() != nullptr ? x : y; }

}  // namespace

// ---- division ----------------------------------------------------------------------------------
// x / c (AffineOps::divide): each coefficient x_i / c rounds with error <= u |x_i / c| + eta;
// err / |c| is rounded up. c = 0 gives the whole line (DivisionByZero).
Affine operator/(const Affine& x, double c) { return AffineOps::divide(x, c); }

namespace {
// A power of two near |v| (1 for 0 or non-finite v): dividing by it is exact unless the result
// under- or overflows, and brings the centre of a form to [1, 2).
double power_of_two_near(double v) {
  if (v == 0.0 || !std::isfinite(v)) return 1.0;
  return std::ldexp(1.0, std::ilogb(v));
}
}  // namespace

// x / y = (x / s) (1 / (y / s)) with s a power of two near y's centre, so that the reciprocal is
// taken near 1 and neither it nor its slopes under- or overflow when y is tiny or huge.
Affine operator/(const Affine& x, const Affine& y) {
  if (y.is_exact_constant()) return x / y.centre();
  const double yc = std::fabs(y.centre());
  if (yc > 0x1p-500 && yc < 0x1p500) return x * recip(y);
  const double s = power_of_two_near(y.centre());
  if (s == 1.0) return x * recip(y);
  return (x / s) * recip(y / s);
}

// c / x as Affine(c) / x (scaled as above: no intermediate reciprocal of a tiny or huge x).
Affine operator/(double c, const Affine& x) { return Affine(c) / x; }

// ---- reciprocal, square, roots, powers ---------------------------------------------------------
// 1/t: a range containing 0 gives the whole line (DivisionByZero); for b < 0, 1/x = -(1/(-x)).
// On a > 0, 1/t is convex: Chebyshev slope -1/(ab) with tangent point sqrt(ab); min-range
// (slope >= f'(b) = -1/b^2) when the form's range would reach 0.
Affine recip(const Affine& x) {
  if (x.is_entire()) return Affine::entire(x.flags() | Flag::DivisionByZero);
  const Interval r = x.range();
  if (r.contains_zero()) return Affine::entire(x.flags() | Flag::DivisionByZero);
  if (r.hi() < 0.0) return -recip(-x);
  // Far from 1 the slope -1/(ab) and the band's terms (f'' = 2/t^3) under- or overflow:
  // 1/x = (1/(x/s))/s with s a power of two near the centre.
  if (!(r.lo() > 0x1p-200 && r.hi() < 0x1p200)) {
    const double s = std::ldexp(1.0, std::ilogb(x.centre() > 0.0 ? x.centre() : r.hi()));
    if (s != 1.0 && std::isfinite(s) && s > 0.0) return recip(x / s) / s;
  }
  const double a = r.lo(), b = r.hi();
  // Narrow (b - a <= a/2, where f'' varies by at most 3.4x; its maximum is used): f(m) = 1/m, f'(m) = -1/m^2, f'' = 2/t^3 in (0, 2/a^3].
  if (b - a <= 0.5 * a) {  // a in (2^-200, 2^200): 1/m, 1/m^2 and 2/a^3 are normal numbers
    const auto [m, h] = narrow(a, b);
    const double fm = 1.0 / m;
    const double d1 = -(fm * fm);
    const double ia = 1.0 / a;
    const double c_hi = up_rel(2.0 * ia * ia * ia, kFew);
    const Interval range = Interval::raw(div_down(1.0, b), div_up(1.0, a));
    return AffineOps::apply_taylor(x, {m, h, fm, rel_err(fm, kLib), d1, rel_err(d1, kFew), 0.0, c_hi, range}, {});
  }
  const Interval fa = Interval(1.0) / Interval(a), fb = Interval(1.0) / Interval(b);
  if (!fa.is_bounded()) return Affine::entire(x.flags() | Flag::Overflow);
  if (a == b) return AffineOps::apply_linear(x, 0.0, fa, fa, {});
  double alpha = -(1.0 / a) * (1.0 / b);
  const double t = clamp_t(std::sqrt(a) * std::sqrt(b), a, b);
  const Interval ft = Interval(1.0) / Interval(t);
  Interval band = convex_band(a, b, alpha, fa, fb, t, ft, -sqr(ft));
  if (form_lower(a, b, alpha, band) <= 0.0) {
    alpha = (-sqr(fb)).hi();
    band = checked(g_at(fb, alpha, b).lo(), g_at(fa, alpha, a).hi());
  }
  return AffineOps::apply_linear(x, alpha, band, Interval::raw(fb.lo(), fa.hi()), {});
}

// t^2: convex, Chebyshev slope a + b, tangent point (a + b)/2; min-range when the form's range
// would go below 0: slope 2a (a >= 0), 2b (b <= 0), or 0 with the interval [0, max^2].
Affine sqr(const Affine& x) {
  if (x.is_entire()) return x;
  const Interval r = x.range();
  const double a = r.lo(), b = r.hi();
  // Within (-2^400, 2^400): the exact Taylor form t^2 = m^2 + 2m (t - m) + (t - m)^2 with
  // f'' = 2, i.e. the Chebyshev slope a + b up to the choice of m; the bound sqr(r) keeps the range
  // at or above 0.
  if (a > -0x1p400 && b < 0x1p400 && a != b) {
    const auto [m, h] = narrow(a, b);
    const double fm = m * m;  // rounded to nearest: error <= u fm = fm 2^-53 when normal
    if (fm == 0.0 ? m == 0.0 : fm >= kNormalFloor)
      return AffineOps::apply_taylor(x, {m, h, fm, rel_err(fm, 0x1p-52), 2.0 * m, 0.0, 2.0, 2.0, sqr(r)}, {});
  }
  const Interval fa = sqr(Interval(a)), fb = sqr(Interval(b));
  if (a == b) return AffineOps::apply_linear(x, 0.0, fa, fa, {});
  double alpha = a + b;
  const double t = clamp_t(0.5 * alpha, a, b);
  Interval band = convex_band(a, b, alpha, fa, fb, t, sqr(Interval(t)), Interval(2.0) * Interval(t));
  if (form_lower(a, b, alpha, band) < 0.0) {
    if (a >= 0.0) {
      alpha = 2.0 * a;
      band = checked(g_at(fa, alpha, a).lo(), g_at(fb, alpha, b).hi());
    } else if (b <= 0.0) {
      alpha = 2.0 * b;
      band = checked(g_at(fb, alpha, b).lo(), g_at(fa, alpha, a).hi());
    } else {
      alpha = 0.0;
      band = sqr(r);
    }
  }
  return AffineOps::apply_linear(x, alpha, band, sqr(r), {});
}

// sqrt: the argument is clipped to [0, inf) (DomainClipped; entirely below 0 gives 0). Concave:
// Chebyshev slope 1/(sqrt a + sqrt b), tangent point 1/(4 alpha^2); f'(t) = 1/(2 sqrt t). At the
// domain edge a = 0 the band's ends are g(0) = 0 and g(b); the tangent point stays > 0.
Affine sqrt(const Affine& x) {
  if (x.is_entire()) return x;
  const Interval r = x.range();
  double a = r.lo();
  const double b = r.hi();
  Flags f;
  if (b < 0.0) return constant(0.0, x.flags() | Flag::DomainClipped);
  if (a < 0.0) {
    a = 0.0;
    f |= Flag::DomainClipped;
  }
  if (b == 0.0) return constant(0.0, x.flags() | f);
  // Narrow (b - a <= a/2): f(m) = sqrt m, f'(m) = 1/(2 sqrt m), f'' = -1/(4 t^1.5) in
  // [-1/(4 a^1.5), 0); concave, so f(b) <= f(m) + f'(m)(b - m).
  // Only for a in [2^-600, 2^600], where f''(a) is a normal number.
  if (b - a <= 0.5 * a && a >= 0x1p-600 && b <= 0x1p600) {
    const auto [m, h] = narrow(a, b);
    const double fm = std::sqrt(m);
    const double d1 = 0.5 / fm;
    const double sa = std::sqrt(a);
    const double c_lo = -up_rel(0.25 / (a * sa), kFew);
    const Interval range = Interval::raw(sqrt_down(a), up_rel(fm + d1 * h, kFew));
    return AffineOps::apply_taylor(x, {m, h, fm, rel_err(fm, kLib), d1, rel_err(d1, kFew), c_lo, 0.0, range}, f);
  }
  const Interval fa = sqrt(Interval(a)), fb = sqrt(Interval(b));
  if (a == b) return AffineOps::apply_linear(x, 0.0, fa, fa, f);
  const double alpha = 1.0 / (std::sqrt(a) + std::sqrt(b));
  double t = clamp_t(0.25 / (alpha * alpha), a, b);
  if (!(t > 0.0)) t = midpoint(a, b);
  const Interval ft = sqrt(Interval(t));
  const Interval band = concave_band(a, b, alpha, fa, fb, t, ft, Interval(0.5) / ft);
  return AffineOps::apply_linear(x, alpha, band, Interval::raw(fa.lo(), fb.hi()), f);
}

// Integer powers. n = 0 gives 1 (also for 0^0), 1 gives x, 2 sqr, -1 recip. On one side of 0 it is
// power_positive (using x^n = (+-1)^n (-x)^n for x <= 0). Straddling 0 (n > 0): even n is convex
// (Chebyshev, or the interval [0, max^n] if the range would go below 0); odd n has its inflection
// at 0, so the band is the hull of the concave band on [a, 0] and the convex band on [0, b] for the
// one secant slope. Negative n with 0 in the range: the whole line (DivisionByZero).
Affine pow(const Affine& x, int n) {
  if (n == 0) return constant(1.0, x.flags());
  if (n == 1) return x;
  if (n == 2) return sqr(x);
  if (n == -1) return recip(x);
  if (x.is_entire()) return x;
  const Interval r = x.range();
  const double a = r.lo(), b = r.hi(), p = n;
  const bool even = (n % 2) == 0;
  if (n < 0 && r.contains_zero()) return Affine::entire(x.flags() | Flag::DivisionByZero);
  if (a >= 0.0) return power_positive(x, a, b, p, {});
  if (b <= 0.0) {
    const Affine q = power_positive(-x, -b, -a, p, {});
    return even ? q : -q;
  }
  const Interval fa = pow_at(a, p), fb = pow_at(b, p);
  if (!fa.is_bounded() || !fb.is_bounded()) return Affine::entire(x.flags() | Flag::Overflow);
  const double alpha = (std::pow(b, p) - std::pow(a, p)) / (b - a);
  auto df = [&](double t) { return Interval(p) * pow_at(t, p - 1.0); };
  const double root = std::pow(std::fabs(alpha) / p, 1.0 / (p - 1.0));
  if (even) {
    const double t = clamp_t(alpha < 0.0 ? -root : root, a, b);
    Interval band = convex_band(a, b, alpha, fa, fb, t, pow_at(t, p), df(t));
    if (form_lower(a, b, alpha, band) < 0.0) return AffineOps::apply_linear(x, 0.0, pow(r, n), pow(r, n), {});
    return AffineOps::apply_linear(x, alpha, band, pow(r, n), {});
  }
  const Interval zero(0.0);
  const double t1 = clamp_t(-root, a, 0.0), t2 = clamp_t(root, 0.0, b);
  const Interval left = concave_band(a, 0.0, alpha, fa, zero, t1, pow_at(t1, p), df(t1));
  const Interval right = convex_band(0.0, b, alpha, zero, fb, t2, pow_at(t2, p), df(t2));
  return AffineOps::apply_linear(x, alpha, hull(left, right), Interval::raw(fa.lo(), fb.hi()), {});
}

// Real exponents: integral p is pow(x, int). Otherwise the domain is t >= 0 (t > 0 for p < 0): the
// argument is clipped (DomainClipped); entirely below 0 gives 0 for p > 0; 0 in the range with
// p < 0 is a pole (whole line, DivisionByZero). A NaN or infinite p gives the whole line.
Affine pow(const Affine& x, double p) {
  if (!std::isfinite(p)) return Affine::entire(x.flags() | Flag::NonFiniteInput);
  if (p == std::trunc(p) && std::fabs(p) < 0x1p31) return pow(x, static_cast<int>(p));
  if (x.is_entire()) return x;
  const Interval r = x.range();
  double a = r.lo();
  const double b = r.hi();
  Flags f;
  if (a < 0.0) {
    f |= Flag::DomainClipped;
    if (b < 0.0) {
      if (p > 0.0) return constant(0.0, x.flags() | f);
      return Affine::entire(x.flags() | f | Flag::DivisionByZero);
    }
    a = 0.0;
  }
  if (p < 0.0 && a == 0.0) return Affine::entire(x.flags() | f | Flag::DivisionByZero);
  if (b == 0.0) return constant(0.0, x.flags() | f);
  return power_positive(x, a, b, p, f);
}

// ---- exp, log ----------------------------------------------------------------------------------
// exp: convex; Chebyshev slope (e^b - e^a)/(b - a), tangent point log(alpha); min-range (slope
// e^a rounded down) when the form's range would go below 0. Overflow of e^b gives the whole line
// (Overflow).
Affine exp(const Affine& x) {
  if (x.is_entire()) return x;
  const Interval r = x.range();
  const double a = r.lo(), b = r.hi();
  // Narrow (b - a <= 1): f(m) = f'(m) = e^m (libm), f'' = e^t in (0, e^m e^h] with
  // e^h <= 1 + h + 0.65 h^2 for h <= 0.7 (h is at most 1/2 here); by convexity e^t >= e^m (1 - h).
  if (b - a <= 1.0) {
    const auto [m, h] = narrow(a, b);
    const double fm = std::exp(m);
    if (fm >= kNormalFloor && fm < 0x1p900) {
      const double fm_err = rel_err(fm, kLib);
      const double c_hi = up_rel(fm * (1.0 + h + 0.65 * h * h), kFew);
      const Interval range = Interval::raw(std::max(0.0, down4(fm * (1.0 - h))), c_hi);
      return AffineOps::apply_taylor(x, {m, h, fm, fm_err, fm, fm_err, 0.0, c_hi, range}, {});
    }
  }
  const Interval fa = exp(Interval(a)), fb = exp(Interval(b));
  if (!fb.is_bounded()) return Affine::entire(x.flags() | Flag::Overflow);
  if (a == b) return AffineOps::apply_linear(x, 0.0, fa, fa, {});
  double alpha = (std::exp(b) - std::exp(a)) / (b - a);
  const double t = clamp_t(std::log(alpha), a, b);
  const Interval ft = exp(Interval(t));
  Interval band = convex_band(a, b, alpha, fa, fb, t, ft, ft);
  if (!std::isfinite(alpha) || form_lower(a, b, alpha, band) < 0.0) {
    alpha = fa.lo();
    band = checked(g_at(fa, alpha, a).lo(), g_at(fb, alpha, b).hi());
  }
  return AffineOps::apply_linear(x, alpha, band, Interval::raw(fa.lo(), fb.hi()), {});
}

// log: concave on (0, inf); Chebyshev slope (log b - log a)/(b - a), tangent point 1/alpha,
// f'(t) = 1/t. A range reaching 0 or below gives the whole line (DivisionByZero for the pole at 0,
// DomainClipped if it reaches below 0).
Affine log(const Affine& x) {
  if (x.is_entire()) return x;
  const Interval r = x.range();
  const double a = r.lo(), b = r.hi();
  if (a <= 0.0) {
    Flags f = Flag::DivisionByZero;
    if (a < 0.0) f |= Flag::DomainClipped;
    return Affine::entire(x.flags() | f);
  }
  // Narrow (b - a <= a/2): f(m) = log m (libm), f'(m) = 1/m, f'' = -1/t^2 in [-1/a^2, 0);
  // log b <= log m + (b - m)/m (concave), log a >= log m - (m - a)/a (mean value).
  // Only for a in [2^-500, 2^500], where 1/a^2 is a normal number.
  if (b - a <= 0.5 * a && a >= 0x1p-500 && b <= 0x1p500) {
    const auto [m, h] = narrow(a, b);
    const double fm = std::log(m);
    if (normal_or_zero(fm)) {
      const double fm_err = rel_err(fm, kLib);
      const double d1 = 1.0 / m;
      const double ia = 1.0 / a;
      const double c_lo = -up_rel(ia * ia, kFew);
      const double lo = down4(down4(fm - up_rel(h * ia, kFew)) - fm_err);
      const double hi = up4(up4(fm + up_rel(h * d1, kFew)) + fm_err);
      const Interval range = Interval::raw(lo, hi);
      return AffineOps::apply_taylor(x, {m, h, fm, fm_err, d1, rel_err(d1, kFew), c_lo, 0.0, range}, {});
    }
  }
  const Interval fa = log(Interval(a)), fb = log(Interval(b));
  if (a == b) return AffineOps::apply_linear(x, 0.0, fa, fa, {});
  const double alpha = (std::log(b) - std::log(a)) / (b - a);
  const double t = clamp_t(1.0 / alpha, a, b);
  const Interval band = concave_band(a, b, alpha, fa, fb, t, log(Interval(t)), Interval(1.0) / Interval(t));
  return AffineOps::apply_linear(x, alpha, band, Interval::raw(fa.lo(), fb.hi()), {});
}

// ---- trigonometric -----------------------------------------------------------------------------
// sin, cos: slope f'(m) at the midpoint, Taylor band with f''([a, b]) = -f([a, b]) (interval sin or
// cos of the range). Ranges of width >= 3 (or unbounded) use the interval result, which is
// [-1, 1] or close to it there.
namespace {

// Widest range taken by the one-sincos narrow form (wider: the interval range and a Taylor band).
// 1.5 measured no faster on Table 1 than 1.0.
constexpr double kTrigNarrowWidth = 1.0;
Affine trig(const Affine& x, bool is_cos) {
  if (x.is_entire())
    return AffineOps::apply_linear(Affine(0.0), 0.0, Interval(-1.0, 1.0), Interval(-1.0, 1.0), x.flags());
  const Interval r = x.range();
  const double a = r.lo(), b = r.hi();
  // Narrow (b - a <= 1): one sincos at m. With d = t - m in [-h, h]:
  //   sin t = sin m cos d + cos m sin d,  cos t = cos m cos d - sin m sin d,
  //   cos d in [1 - h^2/2, 1],  sin d in [-h, h],
  // which encloses f(t) over the range to O(h^3) (its range, the bound) and f''(t) = -f(t) (the
  // remainder); f(m), f'(m) from libm within their errors.
  if (b - a <= kTrigNarrowWidth && r.is_bounded() && a != b) {
    const auto [m, h] = narrow(a, b);
    double sm, cm;
    ::sincos(m, &sm, &cm);
    const double fm = is_cos ? cm : sm, d1 = is_cos ? -sm : cm;
    if (normal_or_zero(fm) && normal_or_zero(d1)) {
      const double fm_err = rel_err(fm, kLib), d1_err = rel_err(d1, kLib);
      const double shrink = fm * (1.0 - 0.5 * h * h);  // fm cos d at |d| = h
      const double p_lo = std::min(fm, shrink), p_hi = std::max(fm, shrink);
      const double q = up4(up4(std::fabs(d1) * h) + fm_err + d1_err * h);  // |f'(m) sin d| + errors
      const double lo = std::max(-1.0, down4(down4(p_lo) - q)), hi = std::min(1.0, up4(up4(p_hi) + q));
      const Interval range = Interval::raw(lo, hi);
      return AffineOps::apply_taylor(x, {m, h, fm, fm_err, d1, d1_err, -hi, -lo, range}, {});
    }
  }
  const Interval iv = is_cos ? cos(r) : sin(r);
  if (a == b || !(b - a < 3.0)) return AffineOps::apply_linear(x, 0.0, iv, iv, {});
  const double m = midpoint(a, b);
  double s, c;
  ::sincos(m, &s, &c);
  const Interval fm = libm_point(is_cos ? c : s);
  const Interval dfm = libm_point(is_cos ? -s : c);
  return taylor_or_interval(x, a, b, iv, fm, dfm, -iv, m, {});
}
}  // namespace

Affine sin(const Affine& x) { return trig(x, false); }
Affine cos(const Affine& x) { return trig(x, true); }

// tan: a pole in the range gives the whole line (DivisionByZero, see the interval tan). Slope
// f'(m) = 1 + tan(m)^2, Taylor band with f'' = 2 T (1 + T^2), T = tan([a, b]) (increasing in T).
Affine tan(const Affine& x) {
  if (x.is_entire()) return Affine::entire(x.flags() | Flag::DivisionByZero);
  const Interval r = x.range();
  const Interval iv = tan(r);
  if (iv.is_entire()) return Affine::entire(x.flags() | iv.flags());
  const double a = r.lo(), b = r.hi();
  if (a == b) return AffineOps::apply_linear(x, 0.0, iv, iv, {});
  const double m = midpoint(a, b);
  const Interval fm = libm_point(std::tan(m));
  const Interval dfm = Interval(1.0) + sqr(fm);
  auto d2 = [](double t) {
    const Interval tt(t);
    return Interval(2.0) * tt * (Interval(1.0) + sqr(tt));
  };
  const Interval d2f = Interval::raw(d2(iv.lo()).lo(), d2(iv.hi()).hi());
  return taylor_or_interval(x, a, b, iv, fm, dfm, d2f, m, {});
}

// atan: slope f'(m) = 1/(1 + m^2); Taylor band with f''(t) = -2t/(1 + t^2)^2, whose range over
// [a, b] is the hull of its values at a, b and, inside, its extremes -+3 sqrt(3)/8 at +-1/sqrt(3).
Affine atan(const Affine& x) {
  if (x.is_entire())
    return AffineOps::apply_linear(Affine(0.0), 0.0, Interval(-kHalfPiUp, kHalfPiUp), Interval(-kHalfPiUp, kHalfPiUp),
                                   x.flags());
  const Interval r = x.range();
  const Interval iv = atan(r);
  const double a = r.lo(), b = r.hi();
  if (a == b) return AffineOps::apply_linear(x, 0.0, iv, iv, {});
  const double m = midpoint(a, b);
  const Interval mm(m);
  const Interval fm = atan(mm);
  const Interval dfm = Interval(1.0) / (Interval(1.0) + sqr(mm));
  auto d2 = [](double t) {
    const Interval tt(t);
    return Interval(-2.0) * tt / sqr(Interval(1.0) + sqr(tt));
  };
  Interval d2f = hull(d2(a), d2(b));
  const double kCrit = 0.57735026918962573, kCritUp = 0.57735026918962585;  // bracket 1/sqrt(3)
  const double kExtreme = 0.64951905283833;                                 // > 3 sqrt(3)/8
  if (a <= kCritUp && b >= kCrit) d2f = hull(d2f, Interval(-kExtreme));
  if (a <= -kCrit && b >= -kCritUp) d2f = hull(d2f, Interval(kExtreme));
  return taylor_or_interval(x, a, b, iv, fm, dfm, d2f, m, {});
}

// atan2(y, x) by the identities atan(y/x) (x > 0), pi/2 - atan(x/y) (y > 0), -pi/2 - atan(x/y)
// (y < 0), choosing the better-conditioned quotient; pi/2 enters as a constant form whose error
// covers its rounding. A box that touches the negative x axis or the origin gets the interval
// result (Discontinuity across the branch cut) on a new symbol with both operands' groups.
Affine atan2(const Affine& y, const Affine& x) {
  const Flags f = x.flags() | y.flags();
  if (x.is_entire() || y.is_entire()) return Affine::entire(f | Flag::Discontinuity);
  const Interval ry = y.range(), rx = x.range();
  const double ymin = ry.contains_zero() ? 0.0 : std::min(std::fabs(ry.lo()), std::fabs(ry.hi()));
  const bool use_x = rx.lo() > 0.0 && rx.lo() >= ymin;
  const Interval iv = atan2(ry, rx);
  if (use_x || (rx.lo() > 0.0 && ymin == 0.0)) {
    Affine z = atan(y / x);
    return AffineOps::restrict(z, iv);
  }
  if (ry.lo() > 0.0 || ry.hi() < 0.0) {
    const Affine half_pi = Affine::from_interval(Interval(kHalfPi, kHalfPiUp));
    const Affine t = atan(x / y);
    Affine z = ry.lo() > 0.0 ? half_pi - t : -half_pi - t;
    return AffineOps::restrict(z, iv);
  }
  return AffineOps::apply_linear(base_of(y, x), 0.0, iv, iv, f, x.mask() | y.mask());
}

// ---- functions added for the RenderMan shaders ---------------------------------------------------
// asin, acos, sinh, cosh, tanh, exp2, log2, log10: the Chebyshev scheme of this file (secant slope,
// band by convex_band / concave_band on each piece where f is convex or concave), with f and f' at
// points from the interval enclosures of interval_elementary.cpp (asin_at, ..., log10_at: libm
// widened by 2 ulps where libm is measured within 1 ulp, exp-based or series-based otherwise) and
// everything else in interval arithmetic; apply_linear bounds the rounding of alpha x + beta. The
// slope alpha and the tangent points are plain floating point (any value is rigorous, a good one
// tight). Where the band is unbounded, the interval result is used (slope 0, a new symbol). The
// interval result is the bound.
// No narrow-range Taylor form (these are not on the hot paths measured in aa_bench).
namespace {

const Interval kLn2 = Interval::raw(0x1.62e42fefa39efp-1, 0x1.62e42fefa39fp-1);    // ln 2
const Interval kLn10 = Interval::raw(0x1.26bb1bbb55515p+1, 0x1.26bb1bbb55516p+1);  // ln 10

using PointFn = Interval (*)(double) noexcept;  // an enclosure of f or f' at a point

// The band of g = f - alpha t over [p, q] where f is convex (convex) or concave there; t is the
// tangent point (clamped into [p, q]; any point is rigorous).
Interval curved_band(bool convex, double p, double q, double alpha, const Interval& fp, const Interval& fq, double t,
                     PointFn f, PointFn df) {
  t = clamp_t(t, p, q);
  const Interval ft = f(t), dft = df(t);
  return convex ? convex_band(p, q, alpha, fp, fq, t, ft, dft) : concave_band(p, q, alpha, fp, fq, t, ft, dft);
}

// alpha x + band, or the interval result iv on a new symbol where the band is unbounded (an
// infinite derivative at the tangent point) or alpha not finite. (The form's own range is never
// narrower than iv for a monotone f: the bound iv keeps range() at the interval result, the form
// keeps the correlation.)
Affine finish_curved(const Affine& x, double a, double b, double alpha, const Interval& band, const Interval& iv,
                     Flags f) {
  (void)a;
  (void)b;
  if (!std::isfinite(alpha) || !band.is_bounded()) return AffineOps::apply_linear(x, 0.0, iv, iv, f);
  return AffineOps::apply_linear(x, alpha, band, iv, f);
}

// f with f(0) = 0, convex on [0, b] and concave on [a, 0] (convex_right; the mirror image
// otherwise): one secant slope over [a, b], the band of the piece on each side of 0 that the range
// covers, their hull where it straddles 0 (as the odd powers). tangent(alpha, s): the point on the
// side of sign s where f' = alpha (NaN where there is none: the midpoint is taken).
Affine odd_inflection(const Affine& x, double a, double b, const Interval& iv, Flags f, PointFn fn, PointFn dfn,
                      double (*tangent)(double, double), bool convex_right) {
  const Interval fa = fn(a), fb = fn(b);
  if (a == b) return AffineOps::apply_linear(x, 0.0, iv, iv, f);
  const double alpha = (fb.mid() - fa.mid()) / (b - a);
  const Interval zero(0.0);
  Interval band;
  if (a >= 0.0) {
    band = curved_band(convex_right, a, b, alpha, fa, fb, tangent(alpha, 1.0), fn, dfn);
  } else if (b <= 0.0) {
    band = curved_band(!convex_right, a, b, alpha, fa, fb, tangent(alpha, -1.0), fn, dfn);
  } else {
    band = hull(curved_band(!convex_right, a, 0.0, alpha, fa, zero, tangent(alpha, -1.0), fn, dfn),
                curved_band(convex_right, 0.0, b, alpha, zero, fb, tangent(alpha, 1.0), fn, dfn));
  }
  return finish_curved(x, a, b, alpha, band, iv, f);
}

// f'(t) enclosures.
Interval asin_d(double t) noexcept {  // 1 / sqrt((1 - t)(1 + t)); unbounded at +-1
  return Interval(1.0) / sqrt((Interval(1.0) - Interval(t)) * (Interval(1.0) + Interval(t)));
}
Interval tanh_d(double t) noexcept { return Interval(1.0) - sqr(tanh_at(t)); }
Interval exp2_d(double t) noexcept { return exp2_at(t) * kLn2; }
Interval log2_d(double t) noexcept { return Interval(1.0) / (Interval(t) * kLn2); }
Interval log10_d(double t) noexcept { return Interval(1.0) / (Interval(t) * kLn10); }

// log2, log10: concave on (0, inf); Chebyshev slope, tangent point 1/(alpha ln base). A range
// reaching 0 or below gives the whole line (DivisionByZero for the pole, DomainClipped below 0),
// as log.
Affine log_base(const Affine& x, PointFn fn, PointFn dfn, const Interval& ln_base,
                Interval (*ivf)(const Interval&) noexcept) {
  if (x.is_entire()) return x;
  const Interval r = x.range();
  const double a = r.lo(), b = r.hi();
  if (a <= 0.0) {
    Flags f = Flag::DivisionByZero;
    if (a < 0.0) f |= Flag::DomainClipped;
    return Affine::entire(x.flags() | f);
  }
  const Interval iv = ivf(r);
  if (!iv.is_bounded()) return Affine::entire(x.flags() | Flag::Overflow);
  if (a == b) return AffineOps::apply_linear(x, 0.0, iv, iv, {});
  const Interval fa = fn(a), fb = fn(b);
  const double alpha = (fb.mid() - fa.mid()) / (b - a);
  const Interval band = curved_band(false, a, b, alpha, fa, fb, 1.0 / (alpha * ln_base.mid()), fn, dfn);
  return finish_curved(x, a, b, alpha, band, iv, {});
}

}  // namespace

// asin: the argument is clipped to [-1, 1] (DomainClipped; a range entirely outside gives the
// value at the nearer end). Convex on [0, 1], concave on [-1, 0] (odd_inflection); tangent point
// sqrt(1 - 1/alpha^2); f' = 1/sqrt(1 - t^2) is unbounded at +-1, where only the band's ends (the
// values asin(+-1)) and the tangent point inside are used.
Affine asin(const Affine& x) {
  const Interval full = Interval::raw(-kHalfPiUp, kHalfPiUp);
  if (x.is_entire()) return AffineOps::apply_linear(Affine(0.0), 0.0, full, full, x.flags() | Flag::DomainClipped);
  const Interval r = x.range();
  const Interval iv = asin(r);
  double a = r.lo(), b = r.hi();
  Flags f;
  if (a < -1.0 || b > 1.0) f |= Flag::DomainClipped;
  a = std::clamp(a, -1.0, 1.0);
  b = std::clamp(b, -1.0, 1.0);
  return odd_inflection(
      x, a, b, iv, f, asin_at, asin_d,
      [](double alpha, double s) { return s * std::sqrt(1.0 - 1.0 / (alpha * alpha)); }, true);
}

// acos = pi/2 - asin (exactly the same function); pi/2 enters as a constant form whose error covers
// its rounding, and the interval acos of the range is the bound.
Affine acos(const Affine& x) {
  const Affine half_pi = Affine::from_interval(Interval(kHalfPi, kHalfPiUp));
  Affine z = half_pi - asin(x);
  return AffineOps::restrict(z, acos(x.is_entire() ? Interval::entire() : x.range()));
}

// sinh: convex on [0, inf), concave on (-inf, 0] (odd_inflection); tangent point +-acosh(alpha)
// (none for alpha < 1: the midpoint); f' = cosh. Overflow of the range gives the whole line
// (Overflow).
Affine sinh(const Affine& x) {
  if (x.is_entire()) return x;
  const Interval r = x.range();
  const Interval iv = sinh(r);
  if (!iv.is_bounded()) return Affine::entire(x.flags() | Flag::Overflow);
  return odd_inflection(
      x, r.lo(), r.hi(), iv, {}, sinh_at, cosh_at, [](double alpha, double s) { return s * std::acosh(alpha); }, true);
}

// cosh: convex; Chebyshev slope, tangent point asinh(alpha), f' = sinh. The form's range may dip
// below 1; the bound (the interval cosh, >= 1) keeps range() above. Overflow: the whole line.
Affine cosh(const Affine& x) {
  if (x.is_entire()) return x;
  const Interval r = x.range();
  const Interval iv = cosh(r);
  if (!iv.is_bounded()) return Affine::entire(x.flags() | Flag::Overflow);
  const double a = r.lo(), b = r.hi();
  if (a == b) return AffineOps::apply_linear(x, 0.0, iv, iv, {});
  const Interval fa = cosh_at(a), fb = cosh_at(b);
  const double alpha = (fb.mid() - fa.mid()) / (b - a);
  const Interval band = curved_band(true, a, b, alpha, fa, fb, std::asinh(alpha), cosh_at, sinh_at);
  return finish_curved(x, a, b, alpha, band, iv, {});
}

// tanh: concave on [0, inf), convex on (-inf, 0] (odd_inflection); tangent point
// +-atanh(sqrt(1 - alpha)); f' = 1 - tanh^2 from the interval tanh at the point.
Affine tanh(const Affine& x) {
  const Interval unit = Interval::raw(-1.0, 1.0);
  if (x.is_entire()) return AffineOps::apply_linear(Affine(0.0), 0.0, unit, unit, x.flags());
  const Interval r = x.range();
  const Interval iv = tanh(r);
  return odd_inflection(
      x, r.lo(), r.hi(), iv, {}, tanh_at, tanh_d,
      [](double alpha, double s) { return s * std::atanh(std::sqrt(1.0 - alpha)); }, false);
}

// exp2: convex; Chebyshev slope, tangent point log2(alpha / ln 2), f' = 2^t ln 2; min-range (slope
// f'(a) rounded down, so g is nondecreasing) when the form's range would go below 0, as exp.
// Overflow of the range gives the whole line (Overflow).
Affine exp2(const Affine& x) {
  if (x.is_entire()) return x;
  const Interval r = x.range();
  const Interval iv = exp2(r);
  if (!iv.is_bounded()) return Affine::entire(x.flags() | Flag::Overflow);
  const double a = r.lo(), b = r.hi();
  if (a == b) return AffineOps::apply_linear(x, 0.0, iv, iv, {});
  const Interval fa = exp2_at(a), fb = exp2_at(b);
  double alpha = (fb.mid() - fa.mid()) / (b - a);
  Interval band = curved_band(true, a, b, alpha, fa, fb, std::log2(alpha / kLn2.mid()), exp2_at, exp2_d);
  if (!std::isfinite(alpha) || form_lower(a, b, alpha, band) < 0.0) {
    alpha = std::max((fa * kLn2).lo(), 0.0);
    band = checked(g_at(fa, alpha, a).lo(), g_at(fb, alpha, b).hi());
  }
  return finish_curved(x, a, b, alpha, band, iv, {});
}

Affine log2(const Affine& x) { return log_base(x, log2_at, log2_d, kLn2, log2); }
Affine log10(const Affine& x) { return log_base(x, log10_at, log10_d, kLn10, log10); }

// ---- piecewise linear --------------------------------------------------------------------------
// |t|: exact (x or -x) on one side of 0; straddling 0, Chebyshev (secant) slope (a + b)/(b - a),
// band from the ends and the kink g(0) = 0. The range of the result may dip below 0 by up to the
// band (affine arithmetic keeps the correlation instead of the sign).
Affine abs(const Affine& x) {
  if (x.is_entire()) return x;
  const Interval r = x.range();
  const double a = r.lo(), b = r.hi();
  if (a >= 0.0) return x;
  if (b <= 0.0) return -x;
  const double alpha = (a + b) / (b - a);
  const Interval ga = g_at(Interval(-a), alpha, a), gb = g_at(Interval(b), alpha, b);
  const Interval band = checked(std::min({0.0, ga.lo(), gb.lo()}), std::max({0.0, ga.hi(), gb.hi()}));
  return AffineOps::apply_linear(x, alpha, band, Interval(0.0, std::max(-a, b)), {});
}

// max(x, y) = y + max(0, x - y) and min(x, y) = x - max(0, x - y): exact (x or y) when the sign of
// x - y is known over its range, else max0_straddling on the difference (correlations kept).
Affine max(const Affine& x, const Affine& y) {
  if (x.is_entire() || y.is_entire()) return Affine::entire(x.flags() | y.flags());
  const Affine d = x - y;
  const Interval r = d.range();
  if (r.lo() >= 0.0) {
    Affine z = x;
    z.add_flags(y.flags());
    return z;
  }
  if (r.hi() <= 0.0) {
    Affine z = y;
    z.add_flags(x.flags());
    return z;
  }
  Affine z = y + max0_straddling(d, r.lo(), r.hi());
  return AffineOps::restrict(z, max(x.range(), y.range()));
}

Affine min(const Affine& x, const Affine& y) {
  if (x.is_entire() || y.is_entire()) return Affine::entire(x.flags() | y.flags());
  const Affine d = x - y;
  const Interval r = d.range();
  if (r.lo() >= 0.0) {
    Affine z = y;
    z.add_flags(x.flags());
    return z;
  }
  if (r.hi() <= 0.0) {
    Affine z = x;
    z.add_flags(y.flags());
    return z;
  }
  Affine z = x - max0_straddling(d, r.lo(), r.hi());
  return AffineOps::restrict(z, min(x.range(), y.range()));
}

Affine clamp(const Affine& x, const Affine& lo, const Affine& hi) {
  Affine z = min(max(x, lo), hi);
  return AffineOps::restrict(z, clamp(x.range(), lo.range(), hi.range()));
}

// a + t (b - a): the same function as (1 - t) a + t b with one product instead of two.
Affine mix(const Affine& a, const Affine& b, const Affine& t) {
  Affine z = a + t * (b - a);
  return AffineOps::restrict(z, mix(a.range(), b.range(), t.range()));
}

// ---- discontinuous -----------------------------------------------------------------------------
// floor: exact (a constant) inside one unit cell. Crossing one integer k + 1: the join of the
// two sides, [k, k + 1], on a new symbol (slope 0). Crossing more: slope 1 with
// floor(t) - t in [-1, 0] (the staircase follows x). Both flagged Discontinuity.
Affine floor(const Affine& x) {
  if (x.is_entire()) return x;
  const Interval r = x.range();
  const double ka = std::floor(r.lo()), kb = std::floor(r.hi());
  if (ka == kb) return constant(ka, x.flags());
  if (kb - ka == 1.0) return AffineOps::apply_linear(x, 0.0, Interval(ka, kb), Interval(ka, kb), Flag::Discontinuity);
  return AffineOps::apply_linear(x, 1.0, Interval(-1.0, 0.0), Interval(ka, kb), Flag::Discontinuity);
}

Affine ceil(const Affine& x) {
  Affine z = -floor(-x);
  return AffineOps::restrict(z, ceil(x.range()));
}

// fract = x - floor(x): exactly x - k inside one unit cell k; otherwise the join [0, 1] on a new
// symbol (Discontinuity).
Affine fract(const Affine& x) {
  if (x.is_entire())
    return AffineOps::apply_linear(Affine(0.0), 0.0, Interval(0.0, 1.0), Interval(0.0, 1.0), x.flags());
  const Interval r = x.range();
  const double k = std::floor(r.lo());
  if (std::floor(r.hi()) == k) {
    Affine z = x - k;
    return AffineOps::restrict(z, Interval(0.0, 1.0));
  }
  return AffineOps::apply_linear(x, 0.0, Interval(0.0, 1.0), Interval(0.0, 1.0), Flag::Discontinuity);
}

// mod(a, b) = a - b floor(a/b). A divisor range containing 0 gives the whole line (DivisionByZero).
// If a/b stays in one unit cell k, the result is the affine a - k b; otherwise the join of the
// sides, the range of mod ([0, b] for b > 0, [b, 0] for b < 0), on a new symbol (Discontinuity).
Affine mod(const Affine& a, const Affine& b) {
  const Flags f = a.flags() | b.flags();
  if (a.is_entire() || b.is_entire()) return Affine::entire(f | Flag::DivisionByZero);
  const Interval rb = b.range();
  if (rb.contains_zero()) return Affine::entire(f | Flag::DivisionByZero);
  const Affine q = a / b;
  const Interval rq = q.range();
  const double k = std::floor(rq.lo());
  if (rq.is_bounded() && std::floor(rq.hi()) == k) {
    Affine z = a - b * k;
    z.add_flags(f);
    return AffineOps::restrict(z, mod(a.range(), b.range()));
  }
  const Interval range = rb.lo() > 0.0 ? Interval(0.0, rb.hi()) : Interval(rb.lo(), 0.0);
  return AffineOps::apply_linear(base_of(a, b), 0.0, range, range, f | Flag::Discontinuity, a.mask() | b.mask());
}

// step(edge, x) = 0 where x < edge, 1 elsewhere; unknown: [0, 1] on a new symbol with the groups
// of x - edge (Discontinuity).
Affine step(const Affine& edge, const Affine& x) {
  const Flags f = edge.flags() | x.flags();
  const Bool3 below = x < edge;
  if (below.is_true()) return constant(0.0, f);
  if (below.is_false()) return constant(1.0, f);
  return AffineOps::apply_linear(base_of(x, edge), 0.0, Interval(0.0, 1.0), Interval(0.0, 1.0), f | Flag::Discontinuity,
                                 below.mask() | x.mask() | edge.mask());
}

// smoothstep(e0, e1, x): where e1 - e0 > 0 over its range it is S((x - e0)/(e1 - e0)) with the
// cubic S of smooth_cubic (exact same function: x < e0 iff w < 0, x >= e1 iff w >= 1). Constant
// e1 <= e0 is the step at e0. Otherwise the interval smoothstep on a new symbol.
Affine smoothstep(const Affine& e0, const Affine& e1, const Affine& x) {
  const Flags f = e0.flags() | e1.flags() | x.flags();
  if (e0.is_entire() || e1.is_entire() || x.is_entire())
    return AffineOps::apply_linear(Affine(0.0), 0.0, Interval(0.0, 1.0), Interval(0.0, 1.0), f);
  const Affine den = e1 - e0;
  const Interval rden = den.range();
  if (rden.lo() > 0.0) {
    Affine w = (x - e0) / den;
    AffineOps::restrict(w, (x.range() - e0.range()) / rden);
    Affine z = smooth_cubic(w, f);
    return AffineOps::restrict(z, smoothstep(e0.range(), e1.range(), x.range()));
  }
  if (e0.is_exact_constant() && e1.is_exact_constant()) return step(e0, x);
  const Interval iv = smoothstep(e0.range(), e1.range(), x.range());
  const Affine& base = x.context() ? x : base_of(e0, e1);
  return AffineOps::apply_linear(base, 0.0, iv, iv, f, e0.mask() | e1.mask() | x.mask());
}

// ---- comparisons and select --------------------------------------------------------------------
namespace {
Bool3 less(const Interval& d, GroupMask m, bool or_equal) {
  if (or_equal ? d.hi() <= 0.0 : d.hi() < 0.0) return Bool3(true);
  if (or_equal ? d.lo() > 0.0 : d.lo() >= 0.0) return Bool3(false);
  return Bool3::unknown(m);
}
Bool3 less_const(const Affine& x, double c, bool or_equal) {
  const Interval r = x.range();
  if (or_equal ? r.hi() <= c : r.hi() < c) return Bool3(true);
  if (or_equal ? r.lo() > c : r.lo() >= c) return Bool3(false);
  return Bool3::unknown(x.mask());
}
Bool3 greater_const(const Affine& x, double c, bool or_equal) {  // c < x  (or c <= x)
  const Interval r = x.range();
  if (or_equal ? c <= r.lo() : c < r.lo()) return Bool3(true);
  if (or_equal ? c > r.hi() : c >= r.hi()) return Bool3(false);
  return Bool3::unknown(x.mask());
}
}  // namespace

Bool3 operator<(const Affine& x, const Affine& y) {
  if (y.is_exact_constant()) return less_const(x, y.centre(), false);
  if (x.is_exact_constant()) return greater_const(y, x.centre(), false);
  const Affine d = x - y;
  return less(d.range(), d.mask(), false);
}
Bool3 operator<=(const Affine& x, const Affine& y) {
  if (y.is_exact_constant()) return less_const(x, y.centre(), true);
  if (x.is_exact_constant()) return greater_const(y, x.centre(), true);
  const Affine d = x - y;
  return less(d.range(), d.mask(), true);
}
Bool3 operator>(const Affine& x, const Affine& y) { return y < x; }
Bool3 operator>=(const Affine& x, const Affine& y) { return y <= x; }
Bool3 operator<(const Affine& x, double y) { return less_const(x, y, false); }
Bool3 operator<=(const Affine& x, double y) { return less_const(x, y, true); }
Bool3 operator>(const Affine& x, double y) { return greater_const(x, y, false); }
Bool3 operator>=(const Affine& x, double y) { return greater_const(x, y, true); }
Bool3 operator<(double x, const Affine& y) { return greater_const(y, x, false); }
Bool3 operator<=(double x, const Affine& y) { return greater_const(y, x, true); }
Bool3 operator>(double x, const Affine& y) { return less_const(y, x, false); }
Bool3 operator>=(double x, const Affine& y) { return less_const(y, x, true); }

Affine select(Bool3 cond, const Affine& a, const Affine& b) {
  if (cond.is_true()) return a;
  if (cond.is_false()) return b;
  Affine z = join(a, b, cond.mask());
  z.add_flags(Flag::Discontinuity);
  return z;
}

}  // namespace aa
