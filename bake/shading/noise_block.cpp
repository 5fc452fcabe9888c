// Block approximations of the noise inside one lattice cell (see noise_block.hpp).
#include "shading/noise_block.hpp"

#include <algorithm>
#include <cmath>
#include <span>

#include "shading/noise.hpp"

namespace shading::detail {

namespace {

// A value computed in round-to-nearest together with the same expression evaluated on absolute
// values (subtraction becomes addition). For an expression of + - * over exact inputs with at
// most m roundings on any path, |computed v - exact v| <= gamma_m * exact a (Higham 3.1), and the
// computed a is within gamma_m of its exact value too.
struct VA {
  double v, a;
};
inline VA operator+(VA x, VA y) { return {x.v + y.v, x.a + y.a}; }
inline VA operator-(VA x, VA y) { return {x.v - y.v, x.a + y.a}; }
inline VA operator*(VA x, VA y) { return {x.v * y.v, x.a * y.a}; }
inline VA operator*(double k, VA y) { return {k * y.v, std::fabs(k) * y.a}; }
inline VA neg(VA x) { return {-x.v, x.a}; }

// Relative and absolute rounding bounds of the coefficients: at most 16 roundings on any path
// (see noise3_taylor), gamma_16 < 2^-49; 2^-47 leaves a factor 4 for the rounding of the
// absolute-value bound itself. Underflow: fewer than 2^12 products, each off by at most 2^-1075.
constexpr double kCoefRel = 0x1p-47;
constexpr double kCoefAbs = 0x1p-1000;
// Final sums of nonnegative terms (remainders): fewer than 2^8 roundings each, so a factor
// 1 + 2^-40 and 2^-1000 absolute bound the exact sum from above.
constexpr double kSumMargin = 1.0 + 0x1p-40;
constexpr double kSumAbs = 0x1p-1000;
// One rounding of a product or sum near v: u |v| + eta, as a bound (2^-52 = 2u).
inline double one_rounding(double v) { return std::fabs(v) * 0x1p-52 + 0x1p-1070; }

// The Hermite bases of noise.hpp shifted to c: p(c + d) = sum_k p[k] d^k.
//   A = f (1-f)^2 = f - 2f^2 + f^3,  B = -f^2 (1-f) = f^3 - f^2,
//   W1 = w = 3f^2 - 2f^3 (value weight of corner 1),  W0 = 1 - w (corner 0).
struct Bases {
  VA A[4], B[4], W[2][4];  // W[0] = W0, W[1] = W1
};
Bases bases_at(double c) {
  const VA x{c, std::fabs(c)}, one{1.0, 1.0};
  const VA x2 = x * x, x3 = x2 * x;
  Bases s;
  s.A[0] = (x - 2.0 * x2) + x3;
  s.A[1] = (one - 4.0 * x) + 3.0 * x2;
  s.A[2] = 3.0 * x - 2.0 * one;
  s.A[3] = one;
  s.B[0] = x3 - x2;
  s.B[1] = 3.0 * x2 - 2.0 * x;
  s.B[2] = 3.0 * x - one;
  s.B[3] = one;
  s.W[1][0] = 3.0 * x2 - 2.0 * x3;
  s.W[1][1] = 6.0 * x - 6.0 * x2;
  s.W[1][2] = 3.0 * one - 6.0 * x;
  s.W[1][3] = -2.0 * one;
  s.W[0][0] = one - s.W[1][0];
  for (int k = 1; k < 4; ++k) s.W[0][k] = neg(s.W[1][k]);
  return s;
}

// Powers h^0..h^3 of a half-width.
struct Powers {
  double p[4] = {1.0, 0.0, 0.0, 0.0};
  Powers() = default;
  explicit Powers(double h) : p{1.0, h, h * h, h * h * h} {}
};

}  // namespace

void noise3_taylor(const double c[3], int64_t i, int64_t j, int64_t k, uint32_t channel, Noise3Taylor& t) {
  double g[2][2][2][3];
  for (int cx = 0; cx < 2; ++cx)
    for (int cy = 0; cy < 2; ++cy)
      for (int cz = 0; cz < 2; ++cz)
        for (int a = 0; a < 3; ++a) g[cx][cy][cz][a] = noise_gradient(i + cx, j + cy, k + cz, uint32_t(a), channel);
  const Bases bx = bases_at(c[0]), by = bases_at(c[1]), bz = bases_at(c[2]);
  // n3 = sum over the slope axis a and the corners of g_(corner, a) H1(c_a, d_a) prod H0(c_b, d_b).
  // The x- and y-slope terms are blended into G_cz(dx, dy) first (both end with the z weight of
  // corner cz), the z-slope term into F_cy(dx, dz) (it ends with the y weight of corner cy).
  double G[2][4][4] = {}, F[2][4][4] = {};
  for (int cz = 0; cz < 2; ++cz)
    for (int cy = 0; cy < 2; ++cy)
      for (int p = 0; p < 4; ++p) {
        const double e = g[0][cy][cz][0] * bx.A[p].v + g[1][cy][cz][0] * bx.B[p].v;
        for (int q = 0; q < 4; ++q) G[cz][p][q] += e * by.W[cy][q].v;
      }
  for (int cz = 0; cz < 2; ++cz)
    for (int cx = 0; cx < 2; ++cx)
      for (int q = 0; q < 4; ++q) {
        const double e = g[cx][0][cz][1] * by.A[q].v + g[cx][1][cz][1] * by.B[q].v;
        for (int p = 0; p < 4; ++p) G[cz][p][q] += bx.W[cx][p].v * e;
      }
  for (int cy = 0; cy < 2; ++cy)
    for (int cx = 0; cx < 2; ++cx)
      for (int r = 0; r < 4; ++r) {
        const double e = g[cx][cy][0][2] * bz.A[r].v + g[cx][cy][1][2] * bz.B[r].v;
        for (int p = 0; p < 4; ++p) F[cy][p][r] += bx.W[cx][p].v * e;
      }
  for (int p = 0; p < 4; ++p)
    for (int q = 0; q < 4; ++q)
      for (int r = 0; r < 4; ++r)
        t.b[p][q][r] = (G[0][p][q] * bz.W[0][r].v + G[1][p][q] * bz.W[1][r].v) +
                       (by.W[0][q].v * F[0][p][r] + by.W[1][q].v * F[1][p][r]);
  // Rounding: the same sums on absolute values, with |g| <= 1 and both corners' bases summed,
  // factor into one product per axis term: abs(b_pqr) <= S1x_p S0y_q S0z_r + S0x_p S1y_q S0z_r +
  // S0x_p S0y_q S1z_r with S1 = |A| + |B| and S0 = |W0| + |W1| (each on absolute values). The
  // depth of the value computation: 5 (bases) + 2 (slope blend) + 4 (product and the sum of four
  // into G) + 3 (product and two sums into b) = 14 roundings at most.
  double s1[3][4], s0[3][4];
  const Bases* ax[3] = {&bx, &by, &bz};
  for (int a = 0; a < 3; ++a)
    for (int p = 0; p < 4; ++p) {
      s1[a][p] = ax[a]->A[p].a + ax[a]->B[p].a;
      s0[a][p] = ax[a]->W[0][p].a + ax[a]->W[1][p].a;
    }
  for (int p = 0; p < 4; ++p)
    for (int q = 0; q < 4; ++q)
      for (int r = 0; r < 4; ++r) {
        const double abs_sum = s1[0][p] * s0[1][q] * s0[2][r] + s0[0][p] * s1[1][q] * s0[2][r] +
                               s0[0][p] * s0[1][q] * s1[2][r];
        t.err[p][q][r] = abs_sum * kCoefRel + kCoefAbs;
      }
}

void noise1_taylor(double c, int64_t i, uint32_t channel, Noise1Taylor& t) {
  const double g0 = noise_gradient(i, 0, 0, 0, channel), g1 = noise_gradient(i + 1, 0, 0, 0, channel);
  const Bases s = bases_at(c);
  for (int p = 0; p < 4; ++p) {
    const VA v = g0 * s.A[p] + g1 * s.B[p];
    t.b[p] = v.v;
    t.err[p] = v.a * kCoefRel + kCoefAbs;
  }
}

namespace {

// Centre and half-width (rounded up) of a box side: every point of [lo, hi] is within h of c.
struct Side {
  double c, h;
};
Side side_of(const aa::Interval& r) {
  const double lo = r.lo(), hi = r.hi();
  const double c = lo + 0.5 * (hi - lo);  // in [lo, hi] (both in [0, 1])
  const double h = std::max(hi - c, c - lo);
  return {c, h + one_rounding(h)};
}

// The linear parts of the input forms over the union of their symbols: d_a = f_a - centre(f_a)
// = sum_s v[s][a] e_s + err_a xi_a (xi_a private to f_a). Used to bound the quadratic part of the
// expansion over the symbols themselves (as an affine product does: e_s^2 lies in [0, 1] and the
// forms' correlations count) instead of over the box, which is what makes the block at least
// as tight as following the polynomial operation by operation.
constexpr int kQuadraticSymbols = 24;  // beyond this many symbols the box bound is used
struct Linear3 {
  int n = 0;
  double v[kQuadraticSymbols][3];
  double R[3] = {0, 0, 0};  // sum_s |v[s][a]|
  double e[3] = {0, 0, 0};  // err_a
};
// False when the forms hold more than kQuadraticSymbols distinct symbols.
bool linear_parts(const aa::Affine* const f[3], int axes, Linear3& L) {
  int head[3] = {0, 0, 0};
  for (;;) {
    std::uint64_t id = ~std::uint64_t{0};
    for (int a = 0; a < axes; ++a)
      if (head[a] < f[a]->size()) id = std::min(id, f[a]->id(head[a]).bits());
    if (id == ~std::uint64_t{0}) break;
    if (L.n == kQuadraticSymbols) return false;
    for (int a = 0; a < 3; ++a) {
      double c = 0.0;
      if (a < axes && head[a] < f[a]->size() && f[a]->id(head[a]).bits() == id) c = f[a]->coef(head[a]++);
      L.v[L.n][a] = c;
      L.R[a] += std::fabs(c);
    }
    ++L.n;
  }
  for (int a = 0; a < axes; ++a) L.e[a] = f[a]->error();
  return true;
}

// An interval containing Q(d) = d^T P d (P symmetric) at every true d of the forms of L.
//   diagonal symbols: (v_s^T P v_s) e_s^2 with e_s^2 in [0, 1];
//   pairs s < t: 2 v_s^T P v_t e_s e_t in +-2 |v_s^T P v_t|;
//   the private error terms: Q(lin + err xi) - Q(lin) within 2 R^T |P| err + err^T |P| err.
// Rounding: every quantity above is a sum of products of the v, P entries; with N = n^2 / 2 + 16
// roundings at most along any path, the error is below gamma_N times the same sums on absolute
// values, which are at most A = (R + err)^T |P| (R + err).
struct Bounds {
  double lo, hi;
};
Bounds quadratic_bound(const double P[3][3], const Linear3& L) {
  double lo = 0.0, hi = 0.0;
  double w[kQuadraticSymbols][3];
  for (int s = 0; s < L.n; ++s) {
    for (int b = 0; b < 3; ++b) w[s][b] = P[0][b] * L.v[s][0] + P[1][b] * L.v[s][1] + P[2][b] * L.v[s][2];
    const double css = w[s][0] * L.v[s][0] + w[s][1] * L.v[s][1] + w[s][2] * L.v[s][2];
    lo += std::min(css, 0.0);
    hi += std::max(css, 0.0);
  }
  double off = 0.0;
  for (int s = 0; s < L.n; ++s)
    for (int t = s + 1; t < L.n; ++t) off += std::fabs(w[s][0] * L.v[t][0] + w[s][1] * L.v[t][1] + w[s][2] * L.v[t][2]);
  double xi = 0.0, abs_all = 0.0;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      const double p = std::fabs(P[a][b]);
      xi += p * (2.0 * L.R[a] + L.e[a]) * L.e[b];
      abs_all += p * (L.R[a] + L.e[a]) * (L.R[b] + L.e[b]);
    }
  const double spread = 2.0 * off + xi;
  const double rounding = (double(L.n) * L.n + 40.0) * 0x1p-52 * abs_all * kSumMargin + kSumAbs;
  return {lo - spread - rounding, hi + spread + rounding};  // the two subtractions: within `rounding`
}

// A polynomial in d (its Taylor coefficients at c, with error bounds) as a first-order form
// over |d_a| <= h_a, scaled by `scale` (an exact double): value v0 + sum_a slope_a d_a, and a
// bound `rest` on everything else (higher-order terms, coefficient errors, the rounding of the
// scaled value and slopes). With L, the quadratic terms are bounded over the symbols of the
// forms (quadratic_bound), their midpoint moved into v0; without, over the box.
struct FirstOrder {
  double v0, slope[3], rest;
};

// coef(p, q, r) and err(p, q, r) give the polynomial (zero outside its degree).
template <class Coef, class Err>
FirstOrder first_order3(Coef&& coef, Err&& err, const Powers h[3], double scale, const Linear3* L) {
  FirstOrder out{};
  double rest = 0.0, quadratic_box = 0.0;  // quadratic_box: sum of |b| h^alpha over |alpha| = 2
  for (int p = 0; p < 4; ++p)
    for (int q = 0; q < 4; ++q)
      for (int r = 0; r < 4; ++r) {
        const int degree = p + q + r;
        const double hp = h[0].p[p] * h[1].p[q] * h[2].p[r];
        const double e = err(p, q, r);
        if (degree == 2) quadratic_box += std::fabs(coef(p, q, r)) * hp;
        rest += (degree >= 3 ? std::fabs(coef(p, q, r)) + e : e) * hp;
      }
  // the box bound of the quadratic part, rounded up (fewer than 16 roundings)
  quadratic_box = quadratic_box * kSumMargin + kSumAbs;
  const double a = std::fabs(scale);
  double v0 = coef(0, 0, 0), slack = 0.0;
  if (L != nullptr) {
    // P: the symmetric matrix of the quadratic part, P_aa = b_(2 e_a), P_ab = b_(e_a + e_b) / 2
    // (halving is exact).
    double P[3][3];
    P[0][0] = coef(2, 0, 0);
    P[1][1] = coef(0, 2, 0);
    P[2][2] = coef(0, 0, 2);
    P[0][1] = P[1][0] = 0.5 * coef(1, 1, 0);
    P[0][2] = P[2][0] = 0.5 * coef(1, 0, 1);
    P[1][2] = P[2][1] = 0.5 * coef(0, 1, 1);
    // Both bounds hold at the true point: keep their intersection.
    Bounds q = quadratic_bound(P, *L);
    q.lo = std::max(q.lo, -quadratic_box);
    q.hi = std::min(q.hi, quadratic_box);
    const double mid = 0.5 * (q.lo + q.hi);
    const double rad = std::max(q.hi - mid, mid - q.lo);
    v0 += mid;
    rest += rad + one_rounding(rad) + one_rounding(v0);  // rad rounded up; v0's sum rounded
  } else {
    rest += quadratic_box;
  }
  out.v0 = scale * v0;
  slack += one_rounding(out.v0);
  const int unit[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int k = 0; k < 3; ++k) {
    out.slope[k] = scale * coef(unit[k][0], unit[k][1], unit[k][2]);
    slack += one_rounding(out.slope[k]) * h[k].p[1];
  }
  out.rest = (a * rest + slack) * kSumMargin + kSumAbs;
  return out;
}

aa::Affine form_of(const FirstOrder& fo, double offset, const aa::Affine* const f[3], int axes, const Side s[3],
                   const aa::Interval& bound) {
  // v0 + offset: one more rounding, into the new symbol's radius.
  const double c0 = offset + fo.v0;
  const double delta = (fo.rest + one_rounding(c0)) * kSumMargin + kSumAbs;
  const double m[3] = {s[0].c, s[1].c, s[2].c};
  return aa::linear_form(c0, std::span<const double>(fo.slope, axes), std::span<const aa::Affine* const>(f, axes),
                         std::span<const double>(m, axes), delta, bound);
}

aa::Interval range_of(const FirstOrder& fo, double offset, const Side s[3], const aa::Interval& bound) {
  const double c0 = offset + fo.v0;
  double r = fo.rest + one_rounding(c0);
  for (int k = 0; k < 3; ++k) r += std::fabs(fo.slope[k]) * s[k].h;
  r = r * kSumMargin + kSumAbs;
  const double lo = std::max(aa::sub_down(c0, r), bound.lo()), hi = std::min(aa::add_up(c0, r), bound.hi());
  return lo <= hi ? aa::Interval::raw(lo, hi) : bound;
}

// The expansion point and half-widths of a block: the forms' centres when every centre lies in
// its cell part (then the quadratic part is bounded over the symbols as well as over the box),
// else the centre of the cell part of the box. The half-widths bound |f_a - c_a| over the true
// values, which lie within the forms' radii and inside the box.
struct Sides {
  Side s[3];
  Powers h[3];
  Linear3 L;
  bool symbolic = false;
};
void choose_sides(const aa::Affine* const f[3], const aa::Interval* box, int axes, Sides& out) {
  // (When a form's bound, and so the box, is much tighter than its affine range, the box
  // centre is the better expansion point.)
  bool centred = f != nullptr;
  for (int a = 0; a < axes && centred; ++a)
    centred = box[a].contains(f[a]->centre()) && f[a]->radius() <= 0.55 * (box[a].hi() - box[a].lo());
  if (centred) centred = linear_parts(f, axes, out.L);
  out.symbolic = centred;
  for (int a = 0; a < 3; ++a) {
    if (a >= axes) out.s[a] = {0.0, 0.0};
    else if (centred) {
      // every true value is within the radius (rounded up) of the centre, and inside the box
      const double c = f[a]->centre();
      const double to_box = std::max(c - box[a].lo(), box[a].hi() - c);
      out.s[a] = {c, std::min(f[a]->radius(), to_box + one_rounding(to_box))};
    }
    else out.s[a] = side_of(box[a]);
    out.h[a] = Powers(out.s[a].h);
  }
}

struct Cell3 {
  Sides sides;
  Noise3Taylor t;
};
void expand3(const aa::Affine* const f[3], const aa::Interval box[3], int64_t i, int64_t j, int64_t k, uint32_t channel,
             Cell3& cell) {
  choose_sides(f, box, 3, cell.sides);
  const double c[3] = {cell.sides.s[0].c, cell.sides.s[1].c, cell.sides.s[2].c};
  noise3_taylor(c, i, j, k, channel, cell.t);
}
const Linear3* symbols_of(const Sides& s) { return s.symbolic ? &s.L : nullptr; }

// n3's value, and its partial derivative along axis a (coefficients (beta_a + 1) b_(beta + e_a)).
FirstOrder value3(const Cell3& cell) {
  return first_order3([&](int p, int q, int r) { return cell.t.b[p][q][r]; },
                      [&](int p, int q, int r) { return cell.t.err[p][q][r]; }, cell.sides.h, kNoise3Scale,
                      symbols_of(cell.sides));
}
FirstOrder partial3(const Cell3& cell, int a) {
  auto shifted = [a](int p, int q, int r, int& pp, int& qq, int& rr) {
    pp = p + (a == 0);
    qq = q + (a == 1);
    rr = r + (a == 2);
    return pp < 4 && qq < 4 && rr < 4;
  };
  return first_order3(
      [&](int p, int q, int r) {
        int pp, qq, rr;
        if (!shifted(p, q, r, pp, qq, rr)) return 0.0;
        const int n = a == 0 ? pp : (a == 1 ? qq : rr);
        return n * cell.t.b[pp][qq][rr];
      },
      [&](int p, int q, int r) {
        int pp, qq, rr;
        if (!shifted(p, q, r, pp, qq, rr)) return 0.0;
        const int n = a == 0 ? pp : (a == 1 ? qq : rr);
        // the error of b, scaled, and the rounding of n b itself
        return (n * cell.t.err[pp][qq][rr] + one_rounding(n * cell.t.b[pp][qq][rr])) * kSumMargin;
      },
      cell.sides.h, kNoise3Scale, symbols_of(cell.sides));
}

}  // namespace

aa::Affine noise3_cell_block(const Vec3<aa::Affine>& f, const aa::Interval box[3], int64_t i, int64_t j, int64_t k,
                             uint32_t channel, Vec3<aa::Affine>* gradient) {
  const aa::Affine* const x[3] = {&f.x, &f.y, &f.z};
  Cell3 cell;
  expand3(x, box, i, j, k, channel, cell);
  const aa::Interval value_bound(0.0, 1.0);  // contains [1/2 - 3K/4, 1/2 + 3K/4] (noise.hpp)
  if (gradient) {
    const aa::Interval slope_bound(-kNoise3SlopeBound, kNoise3SlopeBound);
    for (int a = 0; a < 3; ++a) (*gradient)[a] = form_of(partial3(cell, a), 0.0, x, 3, cell.sides.s, slope_bound);
  }
  return form_of(value3(cell), 0.5, x, 3, cell.sides.s, value_bound);
}

aa::Interval noise3_cell_range(const aa::Interval box[3], int64_t i, int64_t j, int64_t k, uint32_t channel,
                               Vec3<aa::Interval>* gradient) {
  Cell3 cell;
  expand3(nullptr, box, i, j, k, channel, cell);
  if (gradient) {
    const aa::Interval slope_bound(-kNoise3SlopeBound, kNoise3SlopeBound);
    for (int a = 0; a < 3; ++a) (*gradient)[a] = range_of(partial3(cell, a), 0.0, cell.sides.s, slope_bound);
  }
  return range_of(value3(cell), 0.5, cell.sides.s, aa::Interval(0.0, 1.0));
}

namespace {

struct Cell1 {
  Sides sides;
  Noise1Taylor t;
};
void expand1(const aa::Affine* f, const aa::Interval& box, int64_t i, uint32_t channel, Cell1& cell) {
  const aa::Affine* const x[3] = {f, nullptr, nullptr};
  const aa::Interval boxes[3] = {box, aa::Interval(0.0), aa::Interval(0.0)};
  choose_sides(f ? x : nullptr, boxes, 1, cell.sides);
  noise1_taylor(cell.sides.s[0].c, i, channel, cell.t);
}
// noise1 = 1/2 + 2 n1 (value), d noise1 / df = 2 n1' (coefficients (p + 1) b_(p+1)).
FirstOrder value1(const Cell1& cell) {
  return first_order3([&](int p, int q, int r) { return q == 0 && r == 0 ? cell.t.b[p] : 0.0; },
                      [&](int p, int q, int r) { return q == 0 && r == 0 ? cell.t.err[p] : 0.0; }, cell.sides.h, 2.0,
                      symbols_of(cell.sides));
}
FirstOrder slope1(const Cell1& cell) {
  return first_order3([&](int p, int q, int r) { return q == 0 && r == 0 && p < 3 ? (p + 1) * cell.t.b[p + 1] : 0.0; },
                      [&](int p, int q, int r) {
                        if (q != 0 || r != 0 || p >= 3) return 0.0;
                        return ((p + 1) * cell.t.err[p + 1] + one_rounding((p + 1) * cell.t.b[p + 1])) * kSumMargin;
                      },
                      cell.sides.h, 2.0, symbols_of(cell.sides));
}

}  // namespace

aa::Affine noise1_cell_block(const aa::Affine& f, const aa::Interval& box, int64_t i, uint32_t channel, aa::Affine* slope) {
  Cell1 cell;
  expand1(&f, box, i, channel, cell);
  const aa::Affine* const x[3] = {&f, nullptr, nullptr};
  if (slope)
    *slope = form_of(slope1(cell), 0.0, x, 1, cell.sides.s, aa::Interval(-kNoise1SlopeBound, kNoise1SlopeBound));
  return form_of(value1(cell), 0.5, x, 1, cell.sides.s, aa::Interval(0.0, 1.0));
}

aa::Interval noise1_cell_range(const aa::Interval& box, int64_t i, uint32_t channel, aa::Interval* slope) {
  Cell1 cell;
  expand1(nullptr, box, i, channel, cell);
  if (slope) *slope = range_of(slope1(cell), 0.0, cell.sides.s, aa::Interval(-kNoise1SlopeBound, kNoise1SlopeBound));
  return range_of(value1(cell), 0.5, cell.sides.s, aa::Interval(0.0, 1.0));
}

}  // namespace shading::detail
