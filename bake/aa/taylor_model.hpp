#pragma once
// Second-order Taylor models: how block approximations (noise cells, polynomial patches) turn a
// smooth function of up to three affine forms into one affine form, instead of following the
// function operation by operation.
//
// A model describes f over the true values x of its inputs around an expansion point c
// (doubles), with |x_a - c_a| <= h_a:
//
//   f(c + d) = t0 + sum_a t1_a d_a + sum_(a <= b) t2_ab d_a d_b + r,   |r| <= rest,
//
// where every coefficient is known within its error bound (e0, e1_a, e2_ab). Models come from the
// Taylor coefficients of a polynomial (from_coefficients: the terms of degree >= 3 bounded over
// the box), and combine by sums and products (the product's terms of degree >= 3 bounded from
// the factors' per-degree magnitudes). to_form turns a model into
//
//   t0 + q_mid + sum_a t1_a (x_a - c_a) + delta e_new         (aa::linear_form),
//
// with the quadratic part bounded twice, over the box (sum |t2| h^2) and over the input forms'
// own symbols (as an affine product does: e_s^2 in [0, 1], correlations between the inputs
// count), and the tighter bound kept; its midpoint q_mid moves into the centre, its radius, the
// remainder and all coefficient errors into delta. to_range gives the interval instead.
//
// Rounding: values are computed in round-to-nearest; each coefficient carries a bound on its
// error that includes the rounding of the operation that made it (u |v| + eta per product or
// sum, u = 2^-53, eta = 2^-1075); these bounds and the remainders are themselves sums and
// products of nonnegative numbers computed in round-to-nearest, so a final factor 1 + 2^-40
// (more than (1 - u)^-1000) and 2^-1000 absolute make them upper bounds. No rounding mode is
// switched.

#include <cstdint>

#include "aa/aa.hpp"

namespace aa::taylor {

inline constexpr int kMaxAxes = 3;
// Beyond this many distinct symbols in the inputs the quadratic part is bounded over the box only.
inline constexpr int kQuadraticSymbols = 24;

// The linear parts of the input forms over the union of their symbols:
// x_a - centre(x_a) = sum_s v[s][a] e_s + err_a xi_a (xi_a private to x_a).
struct LinearParts {
  int n = 0;
  double v[kQuadraticSymbols][kMaxAxes];
  double R[kMaxAxes] = {0, 0, 0};  // sum_s |v[s][a]|
  double e[kMaxAxes] = {0, 0, 0};  // err_a
};

// Where a model is expanded. For affine inputs whose centres lie in their boxes (and whose
// ranges are not much wider than the boxes), c = the forms' centres and the quadratic part is
// also bounded over their symbols; otherwise c = the centre of the box (which must contain every
// true value of the input; for noise cells, the part of the range inside the cell).
struct Frame {
  int axes = 0;
  double c[kMaxAxes] = {0, 0, 0};
  double h[kMaxAxes] = {0, 0, 0};  // |x_a - c_a| <= h_a at every true value
  double hp[kMaxAxes][4];          // powers h_a^0..h_a^3 (rounded to nearest)
  bool symbolic = false;
  LinearParts L;
};
Frame frame_of(const aa::Affine* const x[], const aa::Interval box[], int axes);
Frame frame_of(const aa::Interval box[], int axes);

// f(c + d) = t0 + t1 . d + sum_(a <= b) t2[a][b] d_a d_b + r, |r| <= rest (see above).
// t2 uses the upper triangle a <= b; e* are the coefficient error bounds.
struct Model {
  double t0 = 0, t1[kMaxAxes] = {0, 0, 0}, t2[kMaxAxes][kMaxAxes] = {};
  double e0 = 0, e1[kMaxAxes] = {0, 0, 0}, e2[kMaxAxes][kMaxAxes] = {};
  double rest = 0;
};

// From the Taylor coefficients at the frame's point of a polynomial of degree <= 3 in each
// variable: coef[p][q][r] (of d0^p d1^q d2^r; unused axes must have zero coefficients beyond
// degree 0) with error bounds err[p][q][r].
Model from_coefficients(const double coef[4][4][4], const double err[4][4][4], const Frame& f);
// The model of the partial derivative along axis a of the same polynomial (coefficients
// (beta_a + 1) coef[beta + e_a]).
Model partial_from_coefficients(const double coef[4][4][4], const double err[4][4][4], const Frame& f, int a);

Model operator+(const Model& x, const Model& y);
Model operator-(const Model& x, const Model& y);
Model operator*(const Model& x, double k);
// The product; needs the frame for the degree >= 3 terms it drops into rest.
Model product(const Model& x, const Model& y, const Frame& f);

// offset + scale * f as a form of the inputs x (those of frame_of), with bound() = bound.
aa::Affine to_form(const Model& m, const Frame& f, const aa::Affine* const x[], double scale, double offset,
                   const aa::Interval& bound);
// offset + scale * f as an interval (intersected with bound).
aa::Interval to_range(const Model& m, const Frame& f, double scale, double offset, const aa::Interval& bound);

// The same for the polynomial of coef (within err) itself, whose model is
// from_coefficients(coef, err, f). Where the box's half-width on an axis is at least
// kBernsteinSide, the polynomial less the model's linear part is also bounded by its Bernstein
// coefficients over the frame's box (bernstein_rest), and the tighter of that and the model's
// remainder is kept; the range is also
// intersected with the polynomial's own Bernstein range. The model's remainder bounds every term
// by itself (sum |b| h^alpha), which over a third of a noise cell is several times the true
// variation; the Bernstein coefficients of a polynomial bound its range over the box, with an
// excess that shrinks as the square of the box.
aa::Affine to_form(const double coef[4][4][4], const double err[4][4][4], const Frame& f, const aa::Affine* const x[],
                   double scale, double offset, const aa::Interval& bound);
aa::Interval to_range(const double coef[4][4][4], const double err[4][4][4], const Frame& f, double scale,
                      double offset, const aa::Interval& bound);
// The coefficients of the partial derivative along axis a of the polynomial of coef:
// dc[beta] = (beta_a + 1) coef[beta + e_a], with error bounds de (partial_from_coefficients is
// from_coefficients of these).
void partial_coefficients(const double coef[4][4][4], const double err[4][4][4], const Frame& f, int a,
                          double dc[4][4][4], double de[4][4][4]);

// Below this half-width on every used axis the Bernstein bound is not computed: on small boxes
// the model's remainder is already close to the true one (the excess of both shrinks as h^2
// against the linear part's h). Measured on marble (64^2 teapot, tolerance 1/256, three runs
// each, CPU s): half-widths from 0.02 cost 7 % more time for 0.4 % fewer area samples; from 0.05
// or 0.1 the time of no Bernstein bound at all (25.4, 25.2 and 25.7 s), while bench_bake_noise_width
// reads the same widths from 0.05 as from 0.02 on pieces of 0.1 cells and more.
inline constexpr double kBernsteinSide = 0.05;

// An interval [lo, hi] containing P(c + d) - t0 - sum_a t1[a] d_a for every |d_a| <= h_a of the
// frame, where P is the polynomial of coef within err (t0 = t1 = 0: P's range), from the
// Bernstein coefficients of degree 3 per used axis over the box (the range of a polynomial over
// a box lies between its smallest and largest Bernstein coefficient).
struct Enclosure {
  double lo, hi;
};
// range, when given, receives the Bernstein enclosure of P itself over the same box.
Enclosure bernstein_rest(const double coef[4][4][4], const double err[4][4][4], const Frame& f, double t0,
                         const double t1[kMaxAxes], Enclosure* range = nullptr);

// The Taylor shift of a polynomial of degree <= 3 in each of two variables, sum a[i][j] x^j y^i
// (i: power of y, j: power of x, as the patches store their power basis), to (cx, cy):
// coef[p][q][0] = coefficient of dx^p dy^q, with error bounds (every other entry zero).
void taylor_shift2(const double a[4][4], double cx, double cy, double coef[4][4][4], double err[4][4][4]);

}  // namespace aa::taylor
