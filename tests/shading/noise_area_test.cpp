// The area version of noise: AA and IA over boxes inside one cell, across a few cells (joined per
// cell) and beyond the cell cap (certified range) contain dense samples evaluated in MPFR; and
// inside one cell AA is much tighter than the cell's range.
#include <gtest/gtest.h>

#include <random>

#include "mpfr.hpp"
#include "shading/noise_impl.hpp"
#include "shading/spline.hpp"

namespace {

using shadebake_test::Mp;
using shading::Dual;
using shading::Vec3;

template <class S>
S input(aa::AffineContext& ctx, double lo, double hi) {
  if constexpr (std::is_same_v<S, aa::Affine>) return ctx.input(aa::Interval(lo, hi), aa::Group::Surface);
  else return S(lo, hi);
}

template <class S>
void check_boxes(double size, int boxes, double* mean_width) {
  std::mt19937_64 rng(uint64_t(size * 1e6) + (std::is_same_v<S, aa::Affine> ? 0 : 99));
  std::uniform_real_distribution<double> d(-30, 30), u01(0, 1);
  double width = 0;
  for (int b = 0; b < boxes; ++b) {
    // The box is the image of (u, v) in [-1, 1]^2 under an affine map, as on a surface.
    Vec3<double> c(d(rng), d(rng), d(rng));
    Vec3<double> a(size * (u01(rng) - 0.5), size * (u01(rng) - 0.5), size * u01(rng));
    Vec3<double> e(size * u01(rng), size * (u01(rng) - 0.5), size * (u01(rng) - 0.5));
    aa::AffineContext ctx;
    S u = input<S>(ctx, -1, 1), v = input<S>(ctx, -1, 1);
    Vec3<S> p(u * a.x + v * e.x + c.x, u * a.y + v * e.y + c.y, u * a.z + v * e.z + c.z);
    // Duals too: the derivative parts must contain the true partials.
    Vec3<Dual<S>> pd = shading::make_dual(p, Vec3<S>(S(a.x), S(a.y), S(a.z)), Vec3<S>(S(e.x), S(e.y), S(e.z)));
    S n = shading::noise(p);
    Dual<S> nd = shading::noise(pd);
    Vec3<S> pn = shading::point_noise(p);
    S n1 = shading::noise(p.x);
    double lo = aa::lower(n), hi = aa::upper(n);
    width += hi - lo;
    for (int k = 0; k < 40; ++k) {
      Mp U(2 * u01(rng) - 1), V(2 * u01(rng) - 1);
      if (k < 4) U = (k & 1) ? 1 : -1, V = (k & 2) ? 1 : -1;
      Vec3<Mp> q(U * a.x + V * e.x + c.x, U * a.y + V * e.y + c.y, U * a.z + V * e.z + c.z);
      Mp val = shading::noise(q);
      ASSERT_GE(val, Mp(lo)) << "box " << b;
      ASSERT_LE(val, Mp(hi)) << "box " << b;
      Vec3<Mp> pv = shading::point_noise(q);
      for (int c3 = 0; c3 < 3; ++c3) {
        ASSERT_GE(pv[c3], Mp(aa::lower(pn[c3])));
        ASSERT_LE(pv[c3], Mp(aa::upper(pn[c3])));
      }
      Mp v1 = shading::noise(q.x);
      ASSERT_GE(v1, Mp(aa::lower(n1)));
      ASSERT_LE(v1, Mp(aa::upper(n1)));
      // partial derivative along u by a tiny MPFR central difference
      const Mp h("1e-30");
      Vec3<Mp> qp(q.x + h * a.x, q.y + h * a.y, q.z + h * a.z), qm(q.x - h * a.x, q.y - h * a.y, q.z - h * a.z);
      Mp du = (shading::noise(qp) - shading::noise(qm)) / (2 * h);
      ASSERT_GE(du, Mp(aa::lower(nd.du)) - Mp("1e-40"));
      ASSERT_LE(du, Mp(aa::upper(nd.du)) + Mp("1e-40"));
      ASSERT_GE(val, Mp(aa::lower(nd.v)));
      ASSERT_LE(val, Mp(aa::upper(nd.v)));
    }
  }
  *mean_width = width / boxes;
}

TEST(NoiseArea, ContainsMpfrSamplesAtEveryScale) {
  // 0.01: one cell mostly; 0.5 and 1.5: several cells joined; 6: beyond the cap, certified range.
  for (double size : {0.01, 0.5, 1.5, 6.0}) {
    double w_aa = 0, w_ia = 0;
    check_boxes<aa::Affine>(size, 150, &w_aa);
    check_boxes<aa::Interval>(size, 150, &w_ia);
    std::printf("box size %-5g mean width of noise: AA %.4g, IA %.4g\n", size, w_aa, w_ia);
    if (size >= 6.0) {
      EXPECT_LE(w_aa, 1.0 + 1e-12);  // the certified range
    }
    if (size <= 0.01) {
      EXPECT_LT(w_aa, 0.05);  // a polynomial tracked closely inside one cell
      EXPECT_LT(w_aa, w_ia);
    }
  }
}

TEST(NoiseArea, SplineOverRangesContainsSamples) {
  std::vector<double> k = {.25, .25, .20, .20, .20, .25, .25, .15, .15, .10, .10, .25, .10};
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u01(0, 1);
  for (int b = 0; b < 500; ++b) {
    double lo = 1.4 * u01(rng) - 0.2, w = std::pow(10.0, -3 * u01(rng));
    aa::AffineContext ctx;
    aa::Affine x = ctx.input(aa::Interval(lo, lo + w), aa::Group::Surface);
    aa::Affine y = shading::spline(x, std::span<const double>(k));
    aa::Interval yi = shading::spline(aa::Interval(lo, lo + w), std::span<const double>(k));
    for (int i = 0; i <= 50; ++i) {
      Mp xm = Mp(lo) + Mp(w) * i / 50;
      Mp v = shading::spline(xm, std::span<const double>(k));
      ASSERT_GE(v, Mp(aa::lower(y)));
      ASSERT_LE(v, Mp(aa::upper(y)));
      ASSERT_GE(v, Mp(yi.lo()));
      ASSERT_LE(v, Mp(yi.hi()));
    }
  }
}

}  // namespace
