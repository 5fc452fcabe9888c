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
  if constexpr (std::is_same_v<S, aa::Affine>)
    return ctx.input(aa::Interval(lo, hi), aa::Group::Surface);
  else
    return S(lo, hi);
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

// An affine form's value where its input symbol x is e and every other symbol is free: what must
// contain the function at the point x(e).
aa::Interval form_at(const aa::Affine& y, aa::SymbolId x, double e) {
  double other = y.error();
  for (int i = 0; i < y.size(); ++i)
    if (y.id(i) != x) other += std::abs(y.coef(i));
  const double lin = y.centre() + y.coefficient(x) * e;
  return aa::Interval(lin - other * (1 + 1e-12) - 1e-300, lin + other * (1 + 1e-12) + 1e-300);
}

// The point an input form stands for at e (exactly, in MPFR; inputs carry no error term here).
Mp point_of(const aa::Affine& x, double e) {
  EXPECT_EQ(x.error(), 0.0);
  return Mp(x.centre()) + Mp(x.coefficient(x.id(0))) * Mp(e);
}

// The spline as one block (shading/spline_block.hpp): the form, not only its range, holds the
// spline at every point, and what is not linear in x is second order in the range's width (the
// Catmull-Rom curvature of these knots is at most 350, so half of it times (w/2)^2, twice, is
// below 100 w^2), where joining the segments operation by operation kept nothing linear.
TEST(NoiseArea, SplineBlockKeepsTheLinearPart) {
  std::vector<double> k = {.25, .25, .20, .20, .20, .25, .25, .15, .15, .10, .10, .25, .10};
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u01(0, 1);
  int narrow = 0;
  for (int b = 0; b < 1000; ++b) {
    const double w = std::pow(10.0, -0.5 - 3 * u01(rng)), lo = (1 - w) * u01(rng);
    aa::AffineContext ctx;
    const aa::Affine x = ctx.input(aa::Interval(lo, lo + w), aa::Group::Surface);
    const aa::Affine y = shading::spline(x, std::span<const double>(k));
    const double nonlinear = y.radius() - std::abs(y.coefficient(x.id(0)));
    EXPECT_LE(2 * nonlinear, 100 * w * w + 1e-12) << "[" << lo << ", " << lo + w << "]";
    narrow += w < 0.01;
    for (int i = 0; i <= 40; ++i) {
      const double e = -1.0 + i / 20.0;
      Mp v = shading::spline(point_of(x, e), std::span<const double>(k));
      const aa::Interval at = form_at(y, x.id(0), e);
      ASSERT_GE(v, Mp(at.lo())) << "[" << lo << ", " << lo + w << "] at " << e;
      ASSERT_LE(v, Mp(at.hi())) << "[" << lo << ", " << lo + w << "] at " << e;
      ASSERT_GE(v, Mp(aa::lower(y)));
      ASSERT_LE(v, Mp(aa::upper(y)));
    }
  }
  EXPECT_GT(narrow, 300);
}

// fract_profile: a ring profile of fract(x) over ranges that straddle an integer is bounded by the
// join of its two branches, not by the profile's whole range; the result holds at every point.
TEST(NoiseArea, FractProfileJoinsTheBranches) {
  const auto profile = [](const auto& u) {
    using S = std::decay_t<decltype(u)>;
    using namespace aa;
    return S(smoothstep(S(0.0), S(0.8), u) - smoothstep(S(0.83), S(1.0), u));
  };
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> u01(0, 1);
  for (int b = 0; b < 1000; ++b) {
    const double w = std::pow(10.0, -0.5 - 3 * u01(rng)), lo = 7 + u01(rng) - w * u01(rng);
    aa::AffineContext ctx;
    const aa::Affine x = ctx.input(aa::Interval(lo, lo + w), aa::Group::Surface);
    const aa::Affine y = shading::fract_profile(x, profile);
    const aa::Interval yi = shading::fract_profile(aa::Interval(lo, lo + w), profile);
    if (std::floor(lo) != std::floor(lo + w) && w < 0.1) {
      // Across the ring's boundary the profile rises from 0 by at most 3 (w / 0.8)^2 / ... and falls
      // to 0 with slope at most 1.5 / 0.17: far below the [-1, 1] of fract-then-profile.
      EXPECT_LT(aa::upper(y) - aa::lower(y), 10 * w) << lo;
      EXPECT_LT(yi.hi() - yi.lo(), 10 * w) << lo;
    }
    for (int i = 0; i <= 40; ++i) {
      const double e = -1.0 + i / 20.0;
      Mp v = profile(Mp(aa::fract(point_of(x, e))));
      const aa::Interval at = form_at(y, x.id(0), e);
      ASSERT_GE(v, Mp(at.lo())) << lo << " " << w << " at " << e;
      ASSERT_LE(v, Mp(at.hi())) << lo << " " << w << " at " << e;
      // The interval's points are [lo, lo + w] itself (the affine input may round a hair outward).
      Mp vi = profile(Mp(aa::fract(Mp(lo) + (Mp(lo + w) - Mp(lo)) * Mp(i) / 40)));
      ASSERT_GE(vi, Mp(yi.lo()));
      ASSERT_LE(vi, Mp(yi.hi()));
    }
  }
}

}  // namespace
