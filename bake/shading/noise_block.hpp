#pragma once
// Block approximations of the lattice noise inside one cell (noise.hpp defines the noise).
//
// Inside cell (i, j, k) the 3-D noise is 1/2 + K n3(f) with n3 a polynomial of degree 3 in each
// fractional coordinate f_a. Instead of following that polynomial operation by operation (some
// 100 affine operations, each with its own new symbol), its Taylor expansion at a point c of the
// cell part of the box is computed exactly in plain floating point, with rounding bounds:
//
//   n3(c + d) = sum_alpha b_alpha d^alpha   (alpha in {0..3}^3, 64 coefficients),
//
// and the affine result is the first-order part applied to the centred input forms plus the
// rest bounded over the box |d_a| <= h_a:
//
//   noise(f) in 1/2 + K b_000 + sum_a K b_(e_a) (f_a - c_a) + [-R, R],
//   R = K (sum_(|alpha| >= 2) |b_alpha| h^alpha + rounding bounds),
//
// which is rigorous for every f in the box (the expansion of a polynomial is finite, so this
// remainder is exact up to the triangle inequality), costs one pass over 64 coefficients and adds
// one symbol. On boxes wider than 2 taylor::kBernsteinSide the rest is also bounded by the
// Bernstein coefficients of the polynomial less its linear part over the box, and the tighter
// bound is kept (the triangle inequality over 60 terms is several times the true rest there:
// measured by bench_bake_noise_width, the affine noise over pieces of 0.8 cells is 2.1x the true
// range instead of 4.5x). Rounding: every coefficient is a sum of products of exact inputs (c, the corner
// gradients, small integers) computed along at most 14 roundings, so its error is at most
// gamma_14 times the same sum evaluated on absolute values (Higham, Accuracy and Stability of
// Numerical Algorithms, 3.1), which is bounded alongside; 2^-49 relative covers gamma_14 with
// room, 2^-1000 absolute covers underflow.
//
// The gradient of the noise is a polynomial too; its expansion follows from the same
// coefficients (d n3 / d f_a has coefficients alpha_a b_alpha at d^(alpha - e_a)), which is how
// dual numbers over affine forms get their derivative parts.
//
// The 1-D noise works the same way with 4 coefficients.

#include <algorithm>
#include <cstdint>

#include "aa/aa.hpp"
#include "shading/vec.hpp"

namespace shading::detail {

// The part of a fractional coordinate's range inside its cell ([0, 1]): it contains every true
// coordinate of a point of that cell.
inline aa::Interval cell_part(const aa::Interval& r) {
  const double lo = std::max(r.lo(), 0.0), hi = std::min(r.hi(), 1.0);
  return lo <= hi ? aa::Interval::raw(lo, hi) : aa::Interval(std::clamp(r.lo(), 0.0, 1.0));
}

// The Taylor expansion of the 3-D noise cell polynomial n3 of cell (i, j, k) at the point c of
// the cell ([0, 1]^3): b[p][q][r] is the coefficient of dx^p dy^q dz^r, err[p][q][r] a bound on
// its rounding error.
struct Noise3Taylor {
  double b[4][4][4];
  double err[4][4][4];
};
void noise3_taylor(const double c[3], int64_t i, int64_t j, int64_t k, uint32_t channel, Noise3Taylor& t);

// 1-D: the expansion of n1 of cell i at c in [0, 1].
struct Noise1Taylor {
  double b[4];
  double err[4];
};
void noise1_taylor(double c, int64_t i, uint32_t channel, Noise1Taylor& t);

// The affine forms of noise(p) over the part of cell (i, j, k) given by box[a] (subsets of
// [0, 1] containing every true fractional coordinate of this cell), from the fractional
// coordinate forms f (f[a] = p[a] - cell[a]). `gradient`, when not null, receives the forms of the
// noise's partial derivatives d noise / d f_a over the same box.
aa::Affine noise3_cell_block(const Vec3<aa::Affine>& f, const aa::Interval box[3], int64_t i, int64_t j, int64_t k,
                             uint32_t channel, Vec3<aa::Affine>* gradient);
// The same as an interval (value and, when `gradient` is not null, the partial derivatives).
aa::Interval noise3_cell_range(const aa::Interval box[3], int64_t i, int64_t j, int64_t k, uint32_t channel,
                               Vec3<aa::Interval>* gradient);

// noise(p) over a piece that meets several cells (first[a]..last[a] per axis, at most
// kNoiseCellCap in all; offset shifts the cells' lattice as in noise3_channel) as one form with
// one linear part for all of them: the mean of the cells' slopes at the centres of their parts
// of the box (weighted by the parts' volumes), with each cell's polynomial less that linear part
// bounded by its Bernstein coefficients over the cell's part of the box (taylor::bernstein_rest),
// and the hull of those rests on one new symbol. The noise is C1, so neighbouring cells'
// linear parts differ only by second-order terms; the join of per-cell forms it replaces adds
// half the difference of their linear parts on a new symbol instead. The bound is the hull of
// the cells' Bernstein ranges. `gradient`, when not null, receives the partial derivatives
// d noise / d p_a over the same piece, made the same way from the cells' derivative polynomials.
aa::Affine noise3_cells_block(const Vec3<aa::Affine>& p, const int64_t first[3], const int64_t last[3],
                              const int64_t offset[3], uint32_t channel, Vec3<aa::Affine>* gradient);

// 1-D: the same over cells first..last (lattice shifted by offset); `slope` receives d noise / dx.
aa::Affine noise1_cells_block(const aa::Affine& x, int64_t first, int64_t last, int64_t offset, uint32_t channel,
                              aa::Affine* slope);

// 1-D: noise(x) over the part box of cell i from f = x - i; `slope` receives d noise / d f.
aa::Affine noise1_cell_block(const aa::Affine& f, const aa::Interval& box, int64_t i, uint32_t channel,
                             aa::Affine* slope);
aa::Interval noise1_cell_range(const aa::Interval& box, int64_t i, uint32_t channel, aa::Interval* slope);

}  // namespace shading::detail
