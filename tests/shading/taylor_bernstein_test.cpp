// The Bernstein enclosure of a polynomial's remainder over a box (aa/taylor_model.hpp,
// bernstein_rest): it contains P(c + d) - t0 - t1 . d, evaluated in MPFR with the coefficients
// anywhere within their error bounds, at the box's corners (where the enclosure is exact up to
// its rounding margin, so the margin is what is tested) and inside, for 1 to 3 axes, magnitudes
// from 1e-300 to 1e200, cancelling coefficients and boxes from 1e-3 to 2; it is never wider than
// bounding every term by itself; and on noise cells it narrows the block's form where the box is
// a sizeable part of the cell, without widening it anywhere.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "mpfr.hpp"
#include "shading/noise_block.hpp"
#include "aa/taylor_model.hpp"

#ifndef BERNSTEIN_TRIAL_SCALE
#define BERNSTEIN_TRIAL_SCALE 1  // the stress variant runs 100x the trials
#endif

namespace {

using aa::Affine;
using aa::Interval;
using shadebake_test::Mp;
namespace tm = aa::taylor;

struct Poly {
  double coef[4][4][4] = {};
  double err[4][4][4] = {};
};

// A random polynomial of degree <= 3 per used axis: magnitudes spread over 8 decades around
// `scale`, random signs, some coefficients cancelling each other exactly in pairs' sums, and
// error bounds of 0 or up to 1e-12 relative.
Poly random_poly(std::mt19937_64& rng, int axes, double scale) {
  std::uniform_real_distribution<double> u01(0, 1);
  Poly p;
  const int n1 = axes > 1 ? 4 : 1, n2 = axes > 2 ? 4 : 1;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < n1; ++j)
      for (int k = 0; k < n2; ++k) {
        const double m = scale * std::pow(10.0, -8.0 * u01(rng));
        p.coef[i][j][k] = (rng() & 1 ? m : -m) * (rng() % 7 == 0 ? 0.0 : 1.0);
        p.err[i][j][k] = rng() & 1 ? 0.0 : std::fabs(p.coef[i][j][k]) * 1e-12 * u01(rng);
      }
  if (rng() & 1) p.coef[1][0][0] = -p.coef[0][0][0];  // cancellation in the conversion
  return p;
}

// P(c + h e) - t0 - sum t1_a h_a e_a in MPFR, with every coefficient moved by `shift` (in [-1, 1])
// times its error bound.
Mp remainder_at(const Poly& p, const tm::Frame& f, double t0, const double t1[3], const double e[3], double shift) {
  Mp d[3], total = 0;
  for (int a = 0; a < 3; ++a) d[a] = Mp(f.h[a]) * Mp(e[a]);
  const int n1 = f.axes > 1 ? 4 : 1, n2 = f.axes > 2 ? 4 : 1;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < n1; ++j)
      for (int k = 0; k < n2; ++k) {
        const Mp c = Mp(p.coef[i][j][k]) + Mp(shift) * Mp(p.err[i][j][k]);
        total += c * pow(d[0], i) * pow(d[1], j) * pow(d[2], k);
      }
  total -= Mp(t0);
  for (int a = 0; a < f.axes; ++a) total -= Mp(t1[a]) * d[a];
  return total;
}

TEST(TaylorBernstein, RestContainsMpfrAtCornersAndInside) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u01(0, 1);
  long checks = 0;
  for (double scale : {1e-300, 1e-150, 1e-20, 1.0, 1e20, 1e200}) {
    for (int trial = 0; trial < 300 * BERNSTEIN_TRIAL_SCALE; ++trial) {
      const int axes = 1 + static_cast<int>(rng() % 3);
      Interval box[3];
      for (int a = 0; a < axes; ++a) {
        const double c = 4.0 * u01(rng) - 2.0, h = std::pow(10.0, -3.0 + 3.3 * u01(rng));
        box[a] = Interval(c - h, c + h);
      }
      const tm::Frame f = tm::frame_of(box, axes);
      const Poly p = random_poly(rng, axes, scale);
      // t0, t1: the model's linear part (what to_form subtracts), or none (the range)
      const tm::Model m = tm::from_coefficients(p.coef, p.err, f);
      const double zero[3] = {0, 0, 0};
      const bool linear = rng() & 1;
      const double t0 = linear ? m.t0 : 0.0;
      const double* t1 = linear ? m.t1 : zero;
      const tm::Enclosure r = tm::bernstein_rest(p.coef, p.err, f, t0, t1);
      ASSERT_LE(r.lo, r.hi);
      const int corners = 1 << axes;
      for (int s = 0; s < corners + 8; ++s) {
        double e[3] = {0, 0, 0};
        for (int a = 0; a < axes; ++a) e[a] = s < corners ? ((s >> a) & 1 ? 1.0 : -1.0) : 2.0 * u01(rng) - 1.0;
        for (double shift : {-1.0, 1.0}) {
          const Mp v = remainder_at(p, f, t0, t1, e, shift);
          ASSERT_TRUE(Mp(r.lo) <= v && v <= Mp(r.hi))
              << "scale " << scale << " trial " << trial << " axes " << axes << " point " << s << ": [" << r.lo << ", "
              << r.hi << "] misses " << static_cast<double>(v);
          ++checks;
        }
      }
    }
  }
  std::printf("Bernstein enclosure containment: %ld points checked\n", checks);
}

// The ranges that to_range and to_form give for the polynomial itself (the Bernstein range of P,
// intersected with the model's) contain P at the box's corners and inside, and to_form's form at
// the point contains it too.
TEST(TaylorBernstein, RangesAndFormsOfThePolynomialContainMpfr) {
  std::mt19937_64 rng(20);
  std::uniform_real_distribution<double> u01(0, 1);
  long checks = 0;
  for (double scale : {1e-150, 1.0, 1e150}) {
    for (int trial = 0; trial < 300 * BERNSTEIN_TRIAL_SCALE; ++trial) {
      const int axes = 1 + static_cast<int>(rng() % 3);
      Interval box[3];
      aa::AffineContext ctx;
      Affine in[3];
      for (int a = 0; a < axes; ++a) {
        const double c = 4.0 * u01(rng) - 2.0, h = std::pow(10.0, -2.0 + 2.3 * u01(rng));
        box[a] = Interval(c - h, c + h);
        in[a] = ctx.input(box[a], aa::Group::Surface);
      }
      const Affine* const x[3] = {&in[0], &in[1], &in[2]};
      const bool symbolic = rng() & 1;
      const tm::Frame f = symbolic ? tm::frame_of(x, box, axes) : tm::frame_of(box, axes);
      const Poly p = random_poly(rng, axes, scale);
      const Interval r = tm::to_range(p.coef, p.err, f, 1.0, 0.0, Interval::entire());
      const Affine z = tm::to_form(p.coef, p.err, f, x, 1.0, 0.0, Interval::entire());
      const double zero[3] = {0, 0, 0};
      const int corners = 1 << axes;
      for (int s = 0; s < corners + 8; ++s) {
        double e[3] = {0, 0, 0};
        for (int a = 0; a < axes; ++a) e[a] = s < corners ? ((s >> a) & 1 ? 1.0 : -1.0) : 2.0 * u01(rng) - 1.0;
        for (double shift : {-1.0, 1.0}) {
          const Mp v = remainder_at(p, f, 0.0, zero, e, shift);
          ASSERT_TRUE(Mp(r.lo()) <= v && v <= Mp(r.hi())) << "to_range, scale " << scale << " trial " << trial;
          ASSERT_TRUE(Mp(z.range().lo()) <= v && v <= Mp(z.range().hi())) << "to_form range, trial " << trial;
          // the form at this point: its input symbols set to where the point is (each input's
          // symbol value at c + h e from its own centre and radius), the rest free; points of the
          // frame's box outside an input's own range are not values of the form
          bool inside = true;
          Mp sym[3];
          for (int a = 0; a < axes; ++a) {
            const Mp xv = Mp(f.c[a]) + Mp(f.h[a]) * Mp(e[a]);
            inside = inside && Mp(box[a].lo()) <= xv && xv <= Mp(box[a].hi());
            sym[a] = (xv - Mp(in[a].centre())) / Mp(in[a].coef(0));
          }
          const shadebake_test::FormAt at =
              axes == 1 ? shadebake_test::form_at(z, {{in[0].id(0), sym[0]}})
              : axes == 2
                  ? shadebake_test::form_at(z, {{in[0].id(0), sym[0]}, {in[1].id(0), sym[1]}})
                  : shadebake_test::form_at(z, {{in[0].id(0), sym[0]}, {in[1].id(0), sym[1]}, {in[2].id(0), sym[2]}});
          if (inside) {
            ASSERT_TRUE(at.contains(v)) << "to_form, scale " << scale << " trial " << trial;
          }
          ++checks;
        }
      }
    }
  }
  std::printf("polynomial ranges and forms: %ld points checked\n", checks);
}

// Every Bernstein coefficient is a combination of the scaled coefficients with weights of
// magnitude at most 1, so the enclosure is never wider than sum |coef| h^alpha (up to its margin).
TEST(TaylorBernstein, NeverWiderThanTheTermByTermBound) {
  std::mt19937_64 rng(18);
  std::uniform_real_distribution<double> u01(0, 1);
  for (int trial = 0; trial < 2000; ++trial) {
    const int axes = 1 + static_cast<int>(rng() % 3);
    Interval box[3];
    for (int a = 0; a < axes; ++a) {
      const double c = u01(rng), h = std::pow(10.0, -2.0 + 2.0 * u01(rng));
      box[a] = Interval(c - h, c + h);
    }
    const tm::Frame f = tm::frame_of(box, axes);
    const Poly p = random_poly(rng, axes, 1.0);
    const double zero[3] = {0, 0, 0};
    const tm::Enclosure r = tm::bernstein_rest(p.coef, p.err, f, 0.0, zero);
    double terms = 0;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
        for (int k = 0; k < 4; ++k)
          terms += (std::fabs(p.coef[i][j][k]) + p.err[i][j][k]) * f.hp[0][i] * f.hp[1][j] * f.hp[2][k];
    EXPECT_LE(r.hi - r.lo, 2.0 * terms * (1 + 1e-12) + 1e-300) << "trial " << trial;
  }
}

// On a noise cell the block's form is never wider with the Bernstein enclosure, clearly narrower
// on boxes of a third of the cell and more, and the same on small boxes (below kBernsteinSide).
TEST(TaylorBernstein, NarrowsTheNoiseBlockOnLargeBoxes) {
  std::mt19937_64 rng(19);
  std::uniform_real_distribution<double> u01(0, 1);
  for (double side : {0.01, 0.3, 0.8}) {
    double with = 0, without = 0;
    for (int trial = 0; trial < 200; ++trial) {
      Interval box[3];
      for (int a = 0; a < 3; ++a) {
        const double lo = (1.0 - side) * u01(rng);
        box[a] = Interval(lo, lo + side);
      }
      const int64_t i = int64_t(rng() % 64) - 32, j = int64_t(rng() % 64) - 32, k = int64_t(rng() % 64) - 32;
      aa::AffineContext ctx;
      const Affine x0 = ctx.input(box[0], aa::Group::Surface), x1 = ctx.input(box[1], aa::Group::Surface),
                   x2 = ctx.input(box[2], aa::Group::Surface);
      const Affine* const x[3] = {&x0, &x1, &x2};
      const tm::Frame f = tm::frame_of(x, box, 3);
      shading::detail::Noise3Taylor t;
      shading::detail::noise3_taylor(f.c, i, j, k, 0, t);
      const double w_with = tm::to_form(t.b, t.err, f, x, 1.0, 0.0, Interval::entire()).radius();
      const double w_without =
          tm::to_form(tm::from_coefficients(t.b, t.err, f), f, x, 1.0, 0.0, Interval::entire()).radius();
      EXPECT_LE(w_with, w_without * (1 + 1e-12)) << "side " << side << " trial " << trial;
      with += w_with;
      without += w_without;
    }
    std::printf("noise cell, side %.2f: affine radius with / without the Bernstein enclosure %.3f\n", side,
                with / without);
    // measured: 0.825 at a third of the cell, 0.331 at 0.8
    if (side < 2 * tm::kBernsteinSide)
      EXPECT_EQ(with, without);
    else
      EXPECT_LT(with, (side < 0.5 ? 0.9 : 0.5) * without) << "side " << side;
  }
}

}  // namespace
