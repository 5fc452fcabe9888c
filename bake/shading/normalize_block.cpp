// normalize(v) = v / |v| over affine forms as one block (see vec.hpp).
//
// With n = v / r, r = |v|, around the point c (the frame of the three input forms):
//   n(c + d) = n + J d + (1/2) d^T H_i d + R3,
//   J_ab = (delta_ab - n_a n_b) / r,
//   H_iab = (3 n_i n_a n_b - delta_ia n_b - delta_ib n_a - delta_ab n_i) / r^2,
// all at c, computed in plain floating point with bounds on their rounding errors.
// The Lagrange remainder: along a direction d with |d| = D, writing a = n . d and p = d - a n,
// n' = p / r, n'' = -(2 a p + |p|^2 n) / r^2, n''' = ((6 a^2 - 3 |p|^2) p + 6 a |p|^2 n) / r^3,
// and |n'''|^2 = D^6 (36 t - 72 t^2 + 45 t^3) / r^6 with t = |p|^2 / D^2 in [0, 1], at most 9 D^6 / r^6;
// so each component's remainder is at most (1/6) 3 D^3 / r_min^3 = D^3 / (2 r_min^3), r_min the
// smallest |v| over the box (which must stay away from 0). The quadratic part is then bounded
// over the input forms' symbols (aa/taylor_model.hpp), so the result is at least as tight
// as dividing by the norm operation by operation to second order, with one new symbol per
// component instead of some seven.
#include <cmath>

#include "aa/taylor_model.hpp"
#include "shading/vec.hpp"

namespace shading {

namespace {

// Lower bound on |v| over the box.
double norm_lower(const aa::Interval box[3]) {
  double s = 0.0;
  for (int a = 0; a < 3; ++a) {
    const aa::Interval& b = box[a];
    const double m = b.contains_zero() ? 0.0 : std::min(std::fabs(b.lo()), std::fabs(b.hi()));
    s = aa::add_down(s, aa::mul_down(m, m));
  }
  return aa::sqrt_down(s);
}

// The operation-level normalize (the fallback near the origin or for unbounded input), each
// component within [-1, 1].
Vec3<aa::Affine> normalize_operations(const Vec3<aa::Affine>& v) {
  const aa::Affine inv = 1.0 / aa::sqrt(dot(v, v));
  return Vec3<aa::Affine>(unit_component(v.x * inv), unit_component(v.y * inv), unit_component(v.z * inv));
}

}  // namespace

aa::Affine unit_component(const aa::Affine& x) {
  static const aa::Interval unit(-1.0, 1.0);
  if (x.is_entire() || !x.range().is_bounded()) {
    aa::Affine z = aa::Affine::from_interval(unit);  // a constant form: [-1, 1] exactly
    z.add_flags(x.flags());
    return z;
  }
  return aa::intersect_bound(x, unit);
}

Vec3<aa::Affine> normalize(const Vec3<aa::Affine>& v) {
  using aa::Interval;
  // Constants (a plane's normal, a distant light's direction): nothing to expand; intervals.
  if (symbol_free(v)) return normalize_symbol_free(v);
  const Interval box[3] = {v.x.range(), v.y.range(), v.z.range()};
  if (!box[0].is_bounded() || !box[1].is_bounded() || !box[2].is_bounded()) return normalize_operations(v);
  const double rmin = norm_lower(box);
  const aa::Affine* const x[3] = {&v.x, &v.y, &v.z};
  const aa::taylor::Frame f = aa::taylor::frame_of(x, box, 3);
  // D^2 >= sum h_a^2, D^3 and r_min^3 rounded up and down; the remainder D^3 / (2 r_min^3) is
  // only worth it (and only finite) well away from the origin: D <= r_min / 2.
  double d2 = 0.0;
  for (int a = 0; a < 3; ++a) d2 = aa::add_up(d2, aa::mul_up(f.h[a], f.h[a]));
  const double d = aa::sqrt_up(d2);
  if (!(rmin > 0.0) || !(d <= 0.5 * rmin)) return normalize_operations(v);
  const double d3 = aa::mul_up(d2, d);
  const double r3 = aa::mul_down(aa::mul_down(rmin, rmin), rmin);
  const double remainder = aa::div_up(d3, aa::mul_down(2.0, r3));

  // The expansion's coefficients in plain floating point: r = |c| (3 roundings on positive terms
  // and a square root: relative error below 3u, u = 2^-53), q = 1/r and n_a = c_a q (below 5u);
  // J and H are polynomials of degree <= 3 in n and q with coefficients 0, +-1, 3, 1/2, each
  // computed along at most 8 more roundings, so each entry's error is below 50u times the same
  // expression on magnitudes (|n_a| <= 1 + 5u): at most 2q for J, 6q^2 for H, 1 for n. The bounds
  // used, 2^-44 (512u) times those for J and H, 2^-50 (8u) for n, plus 2^-980 for underflow,
  // cover that with room, and the use of the computed q in them.
  const double r = std::sqrt(f.c[0] * f.c[0] + f.c[1] * f.c[1] + f.c[2] * f.c[2]);
  const double q = 1.0 / r, q2 = q * q;
  constexpr double kSlack = 0x1p-44, kTiny = 0x1p-980;
  const double e0 = 0x1p-50 + kTiny, eJ = kSlack * 2.0 * q + kTiny, eH = kSlack * 6.0 * q2 + kTiny;
  if (!std::isfinite(remainder) || !std::isfinite(eH) || !(r > 0.0)) return normalize_operations(v);
  const double n[3] = {f.c[0] * q, f.c[1] * q, f.c[2] * q};
  // v_i times the range of 1 / |v| (|v|^2 as an affine dot product, so correlations count) bounds
  // each component too, and is sometimes tighter on one side, where a component's own box edge
  // dominates: the result's bound is the intersection.
  const Interval norm2 = dot(v, v).range();
  const Interval inv_norm = Interval(1.0) / sqrt(Interval(std::max(norm2.lo(), aa::mul_down(rmin, rmin)), norm2.hi()));
  Vec3<aa::Affine> out;
  for (int i = 0; i < 3; ++i) {
    aa::taylor::Model m;
    m.t0 = n[i];
    m.e0 = e0;
    for (int a = 0; a < 3; ++a) {
      m.t1[a] = ((i == a ? 1.0 : 0.0) - n[i] * n[a]) * q;
      m.e1[a] = eJ;
      for (int b = a; b < 3; ++b) {
        double H = 3.0 * n[i] * n[a] * n[b];
        if (i == a) H -= n[b];
        if (i == b) H -= n[a];
        if (a == b) H -= n[i];
        H *= q2;
        // the coefficient of d_a d_b in (1/2) d^T H_i d: H_iab for a < b, H_iaa / 2
        m.t2[a][b] = a == b ? 0.5 * H : H;
        m.e2[a][b] = eH;
      }
    }
    m.rest = remainder;
    out[i] = aa::intersect_bound(aa::taylor::to_form(m, f, x, 1.0, 0.0, Interval(-1.0, 1.0)),
                                 unit_component(box[i] * inv_norm));
  }
  return out;
}

}  // namespace shading
