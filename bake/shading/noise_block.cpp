// Block approximations of the noise inside one lattice cell (see noise_block.hpp).
#include "shading/noise_block.hpp"

#include <algorithm>
#include <cmath>
#include <span>

#include "shading/noise.hpp"
#include "aa/taylor_model.hpp"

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

// Relative and absolute rounding bounds of the coefficients: at most 14 roundings on any path
// (see noise3_taylor), so gamma_14 of the absolute-value computation bounds the error, and that
// computation (the abs_sum bound, 4 more roundings) is within gamma_18 of its exact value:
// 14 u (1 + 15 u)(1 + 19 u) < 16 u = 2^-49. Underflow: fewer than 2^12 products, each off by at
// most 2^-1075.
constexpr double kCoefRel = 0x1p-49;
constexpr double kCoefAbs = 0x1p-1000;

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

}  // namespace

void noise3_taylor(const double c[3], int64_t i, int64_t j, int64_t k, uint32_t channel, Noise3Taylor& t) {
  double g[2][2][2][3];
  noise_cell_gradients(i, j, k, channel, g);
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
        const double abs_sum =
            s1[0][p] * s0[1][q] * s0[2][r] + s0[0][p] * s1[1][q] * s0[2][r] + s0[0][p] * s0[1][q] * s1[2][r];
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

using aa::taylor::Frame;

aa::Affine noise3_cell_block(const Vec3<aa::Affine>& f, const aa::Interval box[3], int64_t i, int64_t j, int64_t k,
                             uint32_t channel, Vec3<aa::Affine>* gradient) {
  const aa::Affine* const x[3] = {&f.x, &f.y, &f.z};
  const Frame frame = aa::taylor::frame_of(x, box, 3);
  Noise3Taylor t;
  noise3_taylor(frame.c, i, j, k, channel, t);
  if (gradient) {
    const aa::Interval slope_bound(-kNoise3SlopeBound, kNoise3SlopeBound);
    double dc[4][4][4], de[4][4][4];
    for (int a = 0; a < 3; ++a) {
      aa::taylor::partial_coefficients(t.b, t.err, frame, a, dc, de);
      (*gradient)[a] = aa::taylor::to_form(dc, de, frame, x, kNoise3Scale, 0.0, slope_bound);
    }
  }
  // the value lies in [1/2 - 3K/4, 1/2 + 3K/4], inside [0, 1] (noise.hpp)
  return aa::taylor::to_form(t.b, t.err, frame, x, kNoise3Scale, 0.5, aa::Interval(0.0, 1.0));
}

aa::Interval noise3_cell_range(const aa::Interval box[3], int64_t i, int64_t j, int64_t k, uint32_t channel,
                               Vec3<aa::Interval>* gradient) {
  const Frame frame = aa::taylor::frame_of(box, 3);
  Noise3Taylor t;
  noise3_taylor(frame.c, i, j, k, channel, t);
  if (gradient) {
    const aa::Interval slope_bound(-kNoise3SlopeBound, kNoise3SlopeBound);
    double dc[4][4][4], de[4][4][4];
    for (int a = 0; a < 3; ++a) {
      aa::taylor::partial_coefficients(t.b, t.err, frame, a, dc, de);
      (*gradient)[a] = aa::taylor::to_range(dc, de, frame, kNoise3Scale, 0.0, slope_bound);
    }
  }
  return aa::taylor::to_range(t.b, t.err, frame, kNoise3Scale, 0.5, aa::Interval(0.0, 1.0));
}

namespace {

// A cell that a piece meets: its lattice index, the frame of the piece's part of it (fractional
// coordinates) and the Taylor expansion of its polynomial at the frame's point.
struct CellPart {
  int64_t at[3];
  Frame frame;
  Noise3Taylor t;
};

// The form  offset + scale (G . (p - p0) + [lo, hi])  containing offset + scale P_c(p - cell_c)
// for every cell c and every true p in it, where P_c is the polynomial of coefficients coef_of(c)
// (the cell polynomial or one of its partial derivatives), G the volume-weighted mean of the
// cells' slopes at their frames' points, and [lo, hi] the hull of the cells' Bernstein rests.
// The bound is the hull of the cells' Bernstein ranges, clipped to `clip` (a range known to hold
// P_c everywhere).
//
// In cell c at p = cell + fc + d (fc the frame point, |d_a| <= h_a):
//   P(fc + d) - G . (p - p0) = [P(fc + d) - t0 - G . d] + (t0 - G . D),  D = cell + fc - p0,
// with t0 = fl(G . D): the bracket is what bernstein_rest bounds; the second term is the rounding
// of t0 and of D (D_a: two roundings, at most 2 u (|cell_a + fc_a| + |p0_a|) (1 + u); t0: three
// products and two sums, at most 3 u (|G| . |D|)): 8 u sum |G_a| (|cell_a| + |fc_a| + |p0_a|)
// covers both with room. The form c0 + sum g_a (p_a - p0_a) + delta e then rounds c0 = offset +
// scale mid (twice) and g_a = scale G_a (once each, over |p_a - p0_a| <= H_a).
template <class CoefOf>
aa::Affine common_linear_form(int axes, const aa::Affine* const x[], const double p0[], const double H[],
                              const CellPart* cells, int n, CoefOf&& coef_of, double scale, double offset,
                              const aa::Interval& clip) {
  using aa::Interval;
  auto one_rounding = [](double v) { return std::fabs(v) * 0x1p-52 + 0x1p-1070; };
  auto slope_of = [](const double(*coef)[4][4], int a) { return coef[a == 0][a == 1][a == 2]; };
  // the common slope only chooses the linear part (any choice is rigorous): plain arithmetic
  double G[3] = {0.0, 0.0, 0.0}, volume = 0.0;
  for (int c = 0; c < n; ++c) {
    const double(*coef)[4][4] = coef_of(c).coef;
    const Frame& f = cells[c].frame;
    double v = 1.0;
    for (int a = 0; a < axes; ++a) v *= 2.0 * f.h[a];
    for (int a = 0; a < axes; ++a) G[a] += v * slope_of(coef, a);
    volume += v;
  }
  if (volume > 0.0) {
    for (double& g : G) g /= volume;
  } else {
    for (int a = 0; a < axes; ++a) G[a] = slope_of(coef_of(0).coef, a);
  }
  double lo = aa::kInf, hi = -aa::kInf, rlo = aa::kInf, rhi = -aa::kInf;
  for (int c = 0; c < n; ++c) {
    const CellPart& cell = cells[c];
    double D[3] = {0.0, 0.0, 0.0}, slack = 0.0;
    for (int a = 0; a < axes; ++a) {
      D[a] = (double(cell.at[a]) + cell.frame.c[a]) - p0[a];
      slack += std::fabs(G[a]) * (std::fabs(double(cell.at[a])) + std::fabs(cell.frame.c[a]) + std::fabs(p0[a]));
    }
    const double t0 = (G[0] * D[0] + G[1] * D[1]) + G[2] * D[2];  // (unused axes: exact zeros)
    slack = (8.0 * aa::kUnitRoundoff * slack) * (1.0 + 0x1p-40) + 0x1p-1000;
    const auto poly = coef_of(c);
    aa::taylor::Enclosure range;
    const aa::taylor::Enclosure rest = aa::taylor::bernstein_rest(poly.coef, poly.err, cell.frame, t0, G, &range);
    lo = std::min(lo, aa::sub_down(rest.lo, slack));
    hi = std::max(hi, aa::add_up(rest.hi, slack));
    rlo = std::min(rlo, range.lo);
    rhi = std::max(rhi, range.hi);
  }
  const double mid = 0.5 * (lo + hi);
  const double rad = std::max(hi - mid, mid - lo);
  const double sv0 = scale * mid, c0 = offset + sv0;
  double g[3], slack = one_rounding(sv0) + one_rounding(c0);
  for (int a = 0; a < axes; ++a) {
    g[a] = scale * G[a];
    slack += one_rounding(g[a]) * H[a];
  }
  const double delta = (std::fabs(scale) * (rad + one_rounding(rad)) + slack) * (1.0 + 0x1p-40) + 0x1p-1000;
  const Interval hull = Interval(offset) + Interval(rlo, rhi) * scale;
  const double blo = std::max(hull.lo(), clip.lo()), bhi = std::min(hull.hi(), clip.hi());
  const Interval bound = blo <= bhi ? Interval::raw(blo, bhi) : clip;
  const auto k = static_cast<std::size_t>(axes);
  return aa::linear_form(c0, std::span<const double>(g, k), std::span<const aa::Affine* const>(x, k),
                         std::span<const double>(p0, k), delta, bound);
}

struct CoefRef {
  const double (*coef)[4][4];
  const double (*err)[4][4];
};

}  // namespace

aa::Affine noise3_cells_block(const Vec3<aa::Affine>& p, const int64_t first[3], const int64_t last[3],
                              const int64_t offset[3], uint32_t channel, Vec3<aa::Affine>* gradient) {
  using aa::Interval;
  const aa::Affine* const x[3] = {&p.x, &p.y, &p.z};
  // p0: the forms' centres; H[a] >= |p_a - p0_a| at every true value
  double p0[3], H[3];
  Interval pr[3];
  for (int a = 0; a < 3; ++a) {
    pr[a] = x[a]->range();
    p0[a] = x[a]->centre();
    H[a] = std::max(aa::sub_up(pr[a].hi(), p0[a]), aa::sub_up(p0[a], pr[a].lo()));
  }
  CellPart cells[kNoiseCellCap];
  int n = 0;
  for (int64_t i = first[0]; i <= last[0]; ++i)
    for (int64_t j = first[1]; j <= last[1]; ++j)
      for (int64_t k = first[2]; k <= last[2]; ++k) {
        if (n == kNoiseCellCap) return aa::Affine::from_interval(Interval(0.0, 1.0));  // the caller's cap
        CellPart& c = cells[n++];
        c.at[0] = i;
        c.at[1] = j;
        c.at[2] = k;
        // the part of the box in this cell, in its fractional coordinates (outward rounded)
        Interval box[3];
        for (int a = 0; a < 3; ++a) box[a] = cell_part(pr[a] - Interval(double(c.at[a])));
        c.frame = aa::taylor::frame_of(box, 3);
        noise3_taylor(c.frame.c, i + offset[0], j + offset[1], k + offset[2], channel, c.t);
      }
  if (n == 0) return aa::Affine::from_interval(Interval(0.0, 1.0));  // (an empty span: not from noise3_channel)
  if (gradient) {
    const Interval slope_bound(-kNoise3SlopeBound, kNoise3SlopeBound);
    double dc[kNoiseCellCap][4][4][4], de[kNoiseCellCap][4][4][4];
    for (int a = 0; a < 3; ++a) {
      for (int c = 0; c < n; ++c)
        aa::taylor::partial_coefficients(cells[c].t.b, cells[c].t.err, cells[c].frame, a, dc[c], de[c]);
      (*gradient)[a] = common_linear_form(
          3, x, p0, H, cells, n,
          [&](int c) {
            return CoefRef{dc[c], de[c]};
          },
          kNoise3Scale, 0.0, slope_bound);
    }
  }
  // the value lies in [1/2 - 3K/4, 1/2 + 3K/4], inside [0, 1] (noise.hpp)
  return common_linear_form(
      3, x, p0, H, cells, n,
      [&](int c) {
        return CoefRef{cells[c].t.b, cells[c].t.err};
      },
      kNoise3Scale, 0.5, Interval(0.0, 1.0));
}

namespace {

// The 1-D expansion as a polynomial of the first axis.
void noise1_coefficients(double c, int64_t i, uint32_t channel, double coef[4][4][4], double err[4][4][4]) {
  Noise1Taylor t;
  noise1_taylor(c, i, channel, t);
  for (int p = 0; p < 4; ++p)
    for (int q = 0; q < 4; ++q)
      for (int r = 0; r < 4; ++r) {
        coef[p][q][r] = q == 0 && r == 0 ? t.b[p] : 0.0;
        err[p][q][r] = q == 0 && r == 0 ? t.err[p] : 0.0;
      }
}

}  // namespace

// noise1 = 1/2 + 2 n1; d noise1 / df = 2 n1'.
aa::Affine noise1_cell_block(const aa::Affine& f, const aa::Interval& box, int64_t i, uint32_t channel,
                             aa::Affine* slope) {
  const aa::Affine* const x[1] = {&f};
  const Frame frame = aa::taylor::frame_of(x, &box, 1);
  double coef[4][4][4], err[4][4][4];
  noise1_coefficients(frame.c[0], i, channel, coef, err);
  if (slope) {
    double dc[4][4][4], de[4][4][4];
    aa::taylor::partial_coefficients(coef, err, frame, 0, dc, de);
    *slope = aa::taylor::to_form(dc, de, frame, x, 2.0, 0.0, aa::Interval(-kNoise1SlopeBound, kNoise1SlopeBound));
  }
  return aa::taylor::to_form(coef, err, frame, x, 2.0, 0.5, aa::Interval(0.0, 1.0));
}

aa::Interval noise1_cell_range(const aa::Interval& box, int64_t i, uint32_t channel, aa::Interval* slope) {
  const Frame frame = aa::taylor::frame_of(&box, 1);
  double coef[4][4][4], err[4][4][4];
  noise1_coefficients(frame.c[0], i, channel, coef, err);
  if (slope) {
    double dc[4][4][4], de[4][4][4];
    aa::taylor::partial_coefficients(coef, err, frame, 0, dc, de);
    *slope = aa::taylor::to_range(dc, de, frame, 2.0, 0.0, aa::Interval(-kNoise1SlopeBound, kNoise1SlopeBound));
  }
  return aa::taylor::to_range(coef, err, frame, 2.0, 0.5, aa::Interval(0.0, 1.0));
}

aa::Affine noise1_cells_block(const aa::Affine& x, int64_t first, int64_t last, int64_t offset, uint32_t channel,
                              aa::Affine* slope) {
  using aa::Interval;
  const aa::Affine* const xs[1] = {&x};
  const Interval pr = x.range();
  const double p0[1] = {x.centre()};
  const double H[1] = {std::max(aa::sub_up(pr.hi(), p0[0]), aa::sub_up(p0[0], pr.lo()))};
  CellPart cells[kNoiseCellCap];
  int n = 0;
  for (int64_t i = first; i <= last; ++i) {
    if (n == kNoiseCellCap) return aa::Affine::from_interval(Interval(0.0, 1.0));  // the caller's cap
    CellPart& c = cells[n++];
    c.at[0] = i;
    c.at[1] = c.at[2] = 0;
    const Interval box = cell_part(pr - Interval(double(i)));
    c.frame = aa::taylor::frame_of(&box, 1);
    noise1_coefficients(c.frame.c[0], i + offset, channel, c.t.b, c.t.err);
  }
  if (n == 0) return aa::Affine::from_interval(Interval(0.0, 1.0));  // (an empty span: not from noise1_channel)
  if (slope) {
    double dc[kNoiseCellCap][4][4][4], de[kNoiseCellCap][4][4][4];
    for (int c = 0; c < n; ++c)
      aa::taylor::partial_coefficients(cells[c].t.b, cells[c].t.err, cells[c].frame, 0, dc[c], de[c]);
    *slope = common_linear_form(
        1, xs, p0, H, cells, n,
        [&](int c) {
          return CoefRef{dc[c], de[c]};
        },
        2.0, 0.0, Interval(-kNoise1SlopeBound, kNoise1SlopeBound));
  }
  // noise1 = 1/2 + 2 n1, inside [0, 1] (noise.hpp)
  return common_linear_form(
      1, xs, p0, H, cells, n,
      [&](int c) {
        return CoefRef{cells[c].t.b, cells[c].t.err};
      },
      2.0, 0.5, Interval(0.0, 1.0));
}

}  // namespace shading::detail
