// normalize over affine forms (shading/normalize_block.cpp) and intervals (the template in
// vec.hpp): the components contain MPFR evaluations of v / |v| at the true values of random
// input vectors (corners included: inputs, a derived product, constant ranges), for boxes from far from the
// origin (the block) to boxes around it (the operation-level fallback, each component within
// [-1, 1], flagged); and the block is on average narrower than the operation-level normalize
// (the previous method) at every box size. On single boxes it can be a little wider (its
// quadratic bound, sum |H| h^2 per component, and the one-sided bounds interval arithmetic gives
// the chain of operations): the worst ratio is printed.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "mpfr.hpp"
#include "shading/vec.hpp"

#ifndef NORMALIZE_TRIAL_SCALE
#define NORMALIZE_TRIAL_SCALE 1
#endif

namespace {

using aa::Affine;
using aa::Interval;
using shadebake_test::Mp;
using shading::Vec3;

bool contains(const Interval& r, const Mp& v) { return Mp(r.lo()) <= v && v <= Mp(r.hi()); }

// A random vector of forms v_a = alpha_a U + beta_a V + gamma_a W + c_a + E_a: centre c (|c| =
// scale), inputs U, V, a derived value W = (U + 1/2)(V - 1/4) (a product: not an input symbol)
// shared by the three components, and a private constant range E_a = [-elo_a, ehi_a] in each.
// The true values are those of this definition at u, v in [-1, 1] and E_a in its range.
struct Definition {
  double alpha[3], beta[3], gamma[3], c[3], elo[3], ehi[3];
  Vec3<Mp> at(const Mp& u, const Mp& v, const double t[3]) const {  // t_a in [0, 1] picks E_a
    const Mp w = (u + Mp(0.5)) * (v - Mp(0.25));
    Vec3<Mp> x;
    for (int a = 0; a < 3; ++a)
      x[a] = Mp(alpha[a]) * u + Mp(beta[a]) * v + Mp(gamma[a]) * w + Mp(c[a]) - Mp(elo[a]) +
             Mp(t[a]) * (Mp(elo[a]) + Mp(ehi[a]));
    return x;
  }
};
Affine derived(const Affine& U, const Affine& V) { return (U + 0.5) * (V - 0.25); }
Vec3<Affine> random_forms(std::mt19937_64& rng, const Affine& U, const Affine& V, double scale, double size,
                          Definition& d) {
  std::normal_distribution<double> g(0, 1);
  std::uniform_real_distribution<double> u01(0, 1);
  double c[3] = {g(rng), g(rng), g(rng)};
  const double n = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
  const Affine W = derived(U, V);
  Vec3<Affine> v;
  for (int a = 0; a < 3; ++a) {
    d.c[a] = c[a] / n * scale;
    d.alpha[a] = size * g(rng);
    d.beta[a] = size * g(rng);
    d.gamma[a] = 0.3 * size * g(rng);
    d.elo[a] = 0.05 * size * u01(rng);
    d.ehi[a] = 0.05 * size * u01(rng);
    v[a] =
        U * d.alpha[a] + V * d.beta[a] + W * d.gamma[a] + d.c[a] + Affine::from_interval(Interval(-d.elo[a], d.ehi[a]));
  }
  return v;
}

// The operation-level normalize (what Vec3<Affine> used before the block).
Vec3<Affine> normalize_operations(const Vec3<Affine>& v) {
  const Affine inv = 1.0 / aa::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
  return Vec3<Affine>(v.x * inv, v.y * inv, v.z * inv);
}

TEST(NormalizeBlock, AffineAndIntervalContainMpfrSamples) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u01(0, 1);
  long checks = 0, zero_boxes = 0;
  const int trials = 1050 * NORMALIZE_TRIAL_SCALE;
  // size relative to |c|: the block (<= 0.1), near its limit (0.25), and boxes that may hold the
  // origin (the fallback)
  for (double rel : {1e-6, 1e-3, 0.03, 0.1, 0.25, 1.0, 3.0}) {
    for (int trial = 0; trial < trials / 7 + 1; ++trial) {
      const double scale = std::pow(10.0, 4 * u01(rng) - 2);  // |c| from 1e-2 to 1e2
      aa::AffineContext ctx;
      const Affine U = ctx.input(0.0, 1.0, aa::Group::Surface), V = ctx.input(0.0, 1.0, aa::Group::Surface);
      Definition def;
      const Vec3<Affine> v = random_forms(rng, U, V, scale, rel * scale, def);
      const Vec3<Affine> n = shading::normalize(v);
      const Vec3<Interval> iv(v.x.range(), v.y.range(), v.z.range());
      const Vec3<Interval> ni = shading::normalize(iv);
      bool flagged = false;
      for (int a = 0; a < 3; ++a) {
        ASSERT_TRUE(n[a].range().is_bounded()) << "rel " << rel << " trial " << trial;
        ASSERT_GE(n[a].range().lo(), -1.0);
        ASSERT_LE(n[a].range().hi(), 1.0);
        ASSERT_TRUE(ni[a].is_bounded());
        flagged = flagged || n[a].flags().has(aa::Flag::DivisionByZero);
      }
      zero_boxes += flagged;
      for (int s = 0; s < 10; ++s) {
        // corners of (u, v) and of the E_a first, then random points
        const double eu = s < 4 ? ((s & 1) ? 1.0 : -1.0) : 2 * u01(rng) - 1;
        const double ev = s < 4 ? ((s & 2) ? 1.0 : -1.0) : 2 * u01(rng) - 1;
        const double t[3] = {s < 4 ? double(s & 1) : u01(rng), s < 4 ? double((s >> 1) & 1) : u01(rng),
                             s < 4 ? double(s == 0 || s == 3) : u01(rng)};
        const Vec3<Mp> x = def.at(Mp(eu), Mp(ev), t);
        for (int a = 0; a < 3; ++a) ASSERT_TRUE(contains(v[a].range(), x[a])) << "the test's own inputs";
        // the inputs' noise symbols at this point; every other symbol of the output is widened over
        auto value = [&](aa::SymbolId id) { return id == U.id(0) ? eu : (id == V.id(0) ? ev : 0.0); };
        const Mp r = sqrt(x.x * x.x + x.y * x.y + x.z * x.z);
        if (r == 0) continue;
        for (int a = 0; a < 3; ++a) {
          const Mp truth = x[a] / r;
          // the output at this assignment, widened by the symbols the inputs do not hold
          Interval at = n[a].evaluate(value);
          double other = 0;
          for (int k = 0; k < n[a].size(); ++k)
            if (n[a].id(k) != U.id(0) && n[a].id(k) != V.id(0)) other += std::fabs(n[a].coef(k));
          at = Interval(aa::sub_down(at.lo(), other * (1 + 1e-15)), aa::add_up(at.hi(), other * (1 + 1e-15)));
          ASSERT_TRUE(contains(at, truth)) << "affine, component " << a << " rel " << rel << " trial " << trial;
          ASSERT_TRUE(contains(n[a].range(), truth)) << "affine range, component " << a << " rel " << rel;
          ASSERT_TRUE(contains(ni[a], truth)) << "interval, component " << a << " rel " << rel;
        }
        ++checks;
      }
    }
  }
  std::printf("normalize containment: %ld points x 3 components (%ld boxes with |v| possibly 0: DivisionByZero)\n",
              checks, zero_boxes);
  EXPECT_GE(checks, 10000L * NORMALIZE_TRIAL_SCALE);
  EXPECT_GT(zero_boxes, 0);
}

TEST(NormalizeBlock, NarrowerOnAverageThanTheOperationLevelNormalize) {
  std::mt19937_64 rng(12);
  for (double rel : {1e-5, 1e-3, 1e-2, 0.05}) {
    double mean = 0, worst = 0;
    const int trials = 300;
    for (int trial = 0; trial < trials; ++trial) {
      aa::AffineContext ctx;
      const Affine U = ctx.input(0.0, 1.0, aa::Group::Surface), V = ctx.input(0.0, 1.0, aa::Group::Surface);
      Definition def;
      const Vec3<Affine> v = random_forms(rng, U, V, 1.0, rel, def);
      const Vec3<Affine> block = shading::normalize(v), ops = normalize_operations(v);
      for (int a = 0; a < 3; ++a) {
        const double wb = block[a].range().width(), wo = ops[a].range().width();
        mean += wb / wo / (3 * trials);
        worst = std::max(worst, wb / wo);
      }
    }
    std::printf("box size %-6g block / operation-level width: mean %.3f worst %.3f\n", rel, mean, worst);
    EXPECT_LT(mean, 1.0) << "rel " << rel;
  }
}

// Symbol-free vectors (constant forms, with or without a private error range) take the interval
// path: the results stay symbol-free, contain v / |v| and v . w (MPFR at the corners of the
// ranges), and are never wider than the operation-level normalize and the products and sums on
// the forms (the path they replace) beyond rounding: directed rounding of each interval product
// can cost a few ulps of the value where the forms' error accounting cost fewer.
// Sum over components of the largest |x_a| |y_a|: the magnitude of a dot product's terms.
double magnitude(const Vec3<Affine>& x, const Vec3<Affine>& y) {
  double m = 0.0;
  for (int a = 0; a < 3; ++a) m += aa::abs(x[a]).range().hi() * aa::abs(y[a]).range().hi();
  return m;
}
// now is no wider than before plus 16 ulps of the larger of before's ends and mag.
bool no_wider(const Affine& now, const Affine& before, double mag) {
  const Interval r = before.range();
  const double ulps = 16.0 * 0x1p-52 * std::max({std::fabs(r.lo()), std::fabs(r.hi()), mag}) + 0x1p-1000;
  return now.range().width() <= r.width() + ulps;
}

TEST(NormalizeBlock, SymbolFreeVectorsAreIntervalsContainedAndNoWider) {
  std::mt19937_64 rng(21);
  std::normal_distribution<double> g(0, 1);
  std::uniform_real_distribution<double> u01(0, 1);
  for (int trial = 0; trial < 2000; ++trial) {
    const double size = trial % 4 == 0 ? 0.0 : std::pow(10.0, -1.0 - 14.0 * u01(rng));  // some exact points
    double lo[2][3], hi[2][3];
    Vec3<Affine> v[2];
    for (int k = 0; k < 2; ++k)
      for (int a = 0; a < 3; ++a) {
        const double c = g(rng) * (trial % 3 == 0 ? 1e-3 : 1.0);
        lo[k][a] = c - size * u01(rng);
        hi[k][a] = c + size * u01(rng);
        v[k][a] = size == 0.0 ? Affine(c) : Affine::from_interval(Interval(lo[k][a], hi[k][a]));
        if (size == 0.0) lo[k][a] = hi[k][a] = c;
      }
    const Vec3<Affine> n = shading::normalize(v[0]), ops = normalize_operations(v[0]);
    const Affine d = shading::dot(v[0], v[1]), dd = shading::dot(v[0], v[0]);
    const Affine d_ops = v[0].x * v[1].x + v[0].y * v[1].y + v[0].z * v[1].z;
    const Affine dd_ops = aa::sqr(v[0].x) + aa::sqr(v[0].y) + aa::sqr(v[0].z);
    for (int a = 0; a < 3; ++a) {
      EXPECT_EQ(n[a].size(), 0);
      EXPECT_TRUE(no_wider(n[a], ops[a], 0.0)) << trial << " " << n[a].range().width() << " " << ops[a].range().width();
    }
    EXPECT_EQ(d.size(), 0);
    EXPECT_TRUE(no_wider(d, d_ops, magnitude(v[0], v[1])))
        << trial << " " << d.range().width() << " " << d_ops.range().width();
    EXPECT_TRUE(no_wider(dd, dd_ops, magnitude(v[0], v[0])))
        << trial << " " << dd.range().width() << " " << dd_ops.range().width();
    EXPECT_GE(dd.range().lo(), 0.0);
    for (int corner = 0; corner < 64; ++corner) {
      Vec3<Mp> x, y;
      for (int a = 0; a < 3; ++a) {
        x[a] = Mp((corner >> a) & 1 ? hi[0][a] : lo[0][a]);
        y[a] = Mp((corner >> (a + 3)) & 1 ? hi[1][a] : lo[1][a]);
      }
      const Mp norm = sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
      for (int a = 0; a < 3; ++a) EXPECT_TRUE(contains(n[a].range(), x[a] / norm)) << trial << " " << a;
      EXPECT_TRUE(contains(d.range(), x[0] * y[0] + x[1] * y[1] + x[2] * y[2])) << trial;
      EXPECT_TRUE(contains(dd.range(), x[0] * x[0] + x[1] * x[1] + x[2] * x[2])) << trial;
    }
  }
}

}  // namespace
