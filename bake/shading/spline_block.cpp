#include "shading/spline_block.hpp"

#include <algorithm>
#include <cmath>

namespace shading::detail {

namespace {

using aa::Interval;

// Catmull-Rom basis (without the factor 1/2) and its first and second derivatives in t, in
// interval arithmetic. Each polynomial is written with t once where possible.
struct Basis {
  Interval b[4];
};
Basis value(const Interval& t) {
  const Interval omt = Interval(1.0) - t, t2 = sqr(t);
  return {{-(t * sqr(omt)), t2 * (Interval(3.0) * t - Interval(5.0)) + Interval(2.0),
           t * (Interval(1.0) + Interval(4.0) * t - Interval(3.0) * t2), -(t2 * omt)}};
}
Basis slope(const Interval& t) {
  const Interval t2 = sqr(t);
  return {{Interval(-1.0) + Interval(4.0) * t - Interval(3.0) * t2, Interval(9.0) * t2 - Interval(10.0) * t,
           Interval(1.0) + Interval(8.0) * t - Interval(9.0) * t2, Interval(3.0) * t2 - Interval(2.0) * t}};
}
Basis curvature(const Interval& t) {  // linear in t: exact ranges
  return {{Interval(4.0) - Interval(6.0) * t, Interval(18.0) * t - Interval(10.0), Interval(8.0) - Interval(18.0) * t,
           Interval(6.0) * t - Interval(2.0)}};
}
Interval apply(const Basis& b, const double* k) {
  return Interval(0.5) *
         (Interval(k[0]) * b.b[0] + Interval(k[1]) * b.b[1] + Interval(k[2]) * b.b[2] + Interval(k[3]) * b.b[3]);
}

// f(T) on the segments that the local coordinate y in Y (segment j covers y in [j, j + 1]) may lie
// in, each on its own part of Y, joined; fn(basis, j) gives f from the basis at t = y - j.
template <class Fn>
Interval over_segments(const Interval& y, int segments, Basis (*basis)(const Interval&), Fn&& fn) {
  const int j0 = std::clamp(static_cast<int>(std::floor(y.lo())), 0, segments - 1);
  const int j1 = std::clamp(static_cast<int>(std::floor(y.hi())), 0, segments - 1);
  Interval r;
  for (int j = j0; j <= j1; ++j) {
    const Interval t = y - Interval(static_cast<double>(j));
    const Interval part = fn(basis(Interval::raw(std::clamp(t.lo(), 0.0, 1.0), std::clamp(t.hi(), 0.0, 1.0))), j);
    r = j == j0 ? part : hull(r, part);
  }
  return r;
}

}  // namespace

bool spline_block(const aa::Affine& x, const double* knots, std::size_t n, aa::Affine& out) {
  const Interval range = x.range();
  const double a = range.lo(), b = range.hi();
  // Only where the clamp to [0, 1] does nothing: there the spline is C1 (Catmull-Rom) and piecewise
  // cubic, which is all the Taylor form needs.
  if (n < 4 || !(a >= 0.0) || !(b <= 1.0) || x.is_entire()) return false;
  const int segments = static_cast<int>(n) - 3;
  const Interval scale(static_cast<double>(segments));
  const double m = a + 0.5 * (b - a);
  const auto at = [&](const Basis& basis, int j) { return apply(basis, knots + j); };
  const Interval fm = over_segments(Interval(m) * scale, segments, value, at);
  const Interval dfm = over_segments(Interval(m) * scale, segments, slope, at) * scale;
  // f'' over the whole range (it jumps at breakpoints; f' does not, so Taylor's remainder holds).
  const Interval d2f = over_segments(Interval::raw(a, b) * scale, segments, curvature, at) * sqr(scale);
  if (!fm.is_bounded() || !dfm.is_bounded() || !d2f.is_bounded()) return false;
  // f(x) = f(m) + f'(m)(x - m) + R, R in f''[a, b] (x - m)^2 / 2, so with alpha ~ f'(m):
  // f(x) - alpha (x - m) lies in band = f(m) + (f'(m) - alpha) H + f'' H^2 / 2, H = [a, b] - m.
  const double alpha = dfm.mid();
  const Interval h = hull(Interval(a) - Interval(m), Interval(b) - Interval(m));
  const Interval band = fm + (dfm - Interval(alpha)) * h + Interval(0.5) * d2f * sqr(h);
  // The spline's range over [a, b], segment by segment (a bound on the result either way).
  const Interval iv = over_segments(Interval::raw(a, b) * scale, segments, value, at);
  if (!band.is_bounded() || !iv.is_bounded()) return false;
  const double mm[1] = {m};
  const aa::Affine* xs[1] = {&x};
  // As for the elementary functions: the Taylor form unless its non-linear part is wider than
  // the range itself (a wide range with a large f''), then the range on a new symbol.
  const bool taylor = band.hi() - band.lo() < iv.hi() - iv.lo();
  const Interval rest = taylor ? band : iv;
  const double c0 = rest.mid();
  const double delta = std::max((rest - Interval(c0)).hi(), (Interval(c0) - rest).hi());
  const double g[1] = {taylor ? alpha : 0.0};
  const Interval own = Interval(c0) + Interval(g[0]) * h + Interval(-delta, delta);
  const Interval bound = Interval::raw(std::max(own.lo(), iv.lo()), std::min(own.hi(), iv.hi()));
  out = aa::linear_form(c0, g, xs, mm, delta, bound, x.flags());
  return true;
}

}  // namespace shading::detail
