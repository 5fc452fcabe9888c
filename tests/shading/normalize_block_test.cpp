// normalize over affine forms (shading/normalize_block.cpp) and intervals (the template in
// vec.hpp): the components contain MPFR evaluations of v / |v| at random assignments of every
// symbol of the inputs (corners included) and of their error terms, for boxes from far from the
// origin (the block) to boxes around it (the operation-level fallback, each component within
// [-1, 1], flagged); and the block is on average narrower than the operation-level normalize
// (the previous method) at every box size, never wider on boxes up to 1e-3 of |v|.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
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

// A random vector of forms: centre c (|c| = scale), inputs U, V, a derived symbol W (a product,
// so not an input) shared by the three components, and a private error term in each.
Vec3<Affine> random_forms(std::mt19937_64& rng, const Affine& U, const Affine& V, const Affine& W, double scale,
                          double size) {
  std::normal_distribution<double> g(0, 1);
  std::uniform_real_distribution<double> u01(0, 1);
  double c[3] = {g(rng), g(rng), g(rng)};
  const double n = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
  Vec3<Affine> v;
  for (int a = 0; a < 3; ++a) {
    const double ca = c[a] / n * scale;
    v[a] = U * (size * g(rng)) + V * (size * g(rng)) + W * (0.3 * size * g(rng)) + ca +
           Affine::from_interval(Interval(-0.05 * size * u01(rng), 0.05 * size * u01(rng)));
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
      const Affine W = (U + 0.5) * (V - 0.25);  // a derived symbol
      const Vec3<Affine> v = random_forms(rng, U, V, W, scale, rel * scale);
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
      // every symbol the inputs hold
      std::vector<aa::SymbolId> syms;
      for (int a = 0; a < 3; ++a)
        for (int k = 0; k < v[a].size(); ++k) syms.push_back(v[a].id(k));
      for (int s = 0; s < 10; ++s) {
        std::map<std::uint64_t, double> e;
        for (aa::SymbolId id : syms)
          if (!e.count(id.bits())) e[id.bits()] = s < 4 ? ((s + int(e.size())) % 2 ? 1.0 : -1.0) : 2 * u01(rng) - 1;
        auto value = [&](aa::SymbolId id) {
          const auto it = e.find(id.bits());
          return it == e.end() ? 0.0 : it->second;
        };
        Vec3<Mp> x;
        for (int a = 0; a < 3; ++a) {
          Mp t = Mp(v[a].centre());
          for (int k = 0; k < v[a].size(); ++k) t += Mp(v[a].coef(k)) * Mp(value(v[a].id(k)));
          t += Mp(v[a].error()) * Mp(s < 4 ? (s & 1 ? 1.0 : -1.0) : 2 * u01(rng) - 1);
          x[a] = t;
        }
        const Mp r = sqrt(x.x * x.x + x.y * x.y + x.z * x.z);
        if (r == 0) continue;
        for (int a = 0; a < 3; ++a) {
          const Mp truth = x[a] / r;
          // the output at this assignment, widened by the symbols the inputs do not hold
          Interval at = n[a].evaluate(value);
          double other = 0;
          for (int k = 0; k < n[a].size(); ++k)
            if (!e.count(n[a].id(k).bits())) other += std::fabs(n[a].coef(k));
          at = Interval(aa::sub_down(at.lo(), other * (1 + 1e-15)), aa::add_up(at.hi(), other * (1 + 1e-15)));
          ASSERT_TRUE(contains(at, truth)) << "affine, component " << a << " rel " << rel << " trial " << trial;
          ASSERT_TRUE(contains(n[a].range(), truth)) << "affine range, component " << a << " rel " << rel;
          ASSERT_TRUE(contains(ni[a], truth)) << "interval, component " << a << " rel " << rel;
        }
        ++checks;
      }
    }
  }
  std::printf("normalize containment: %ld points x 3 components (%ld boxes with |v| possibly 0: DivisionByZero)\n", checks, zero_boxes);
  EXPECT_GE(checks, 10000L * NORMALIZE_TRIAL_SCALE);
  EXPECT_GT(zero_boxes, 0);
}

TEST(NormalizeBlock, AtLeastAsTightAsTheOperationLevelNormalizeOnSmallBoxes) {
  std::mt19937_64 rng(12);
  for (double rel : {1e-5, 1e-3, 1e-2, 0.05}) {
    double mean = 0, worst = 0;
    const int trials = 300;
    for (int trial = 0; trial < trials; ++trial) {
      aa::AffineContext ctx;
      const Affine U = ctx.input(0.0, 1.0, aa::Group::Surface), V = ctx.input(0.0, 1.0, aa::Group::Surface);
      const Affine W = (U + 0.5) * (V - 0.25);
      const Vec3<Affine> v = random_forms(rng, U, V, W, 1.0, rel);
      const Vec3<Affine> block = shading::normalize(v), ops = normalize_operations(v);
      for (int a = 0; a < 3; ++a) {
        const double wb = block[a].range().width(), wo = ops[a].range().width();
        // where the first-order part dominates the block is never wider; beyond, its quadratic
        // bound (sum |H| h^2 per component) can lose a little to the products' on single boxes
        if (rel <= 1e-3) EXPECT_LE(wb, wo * (1 + 1e-12)) << "rel " << rel << " trial " << trial << " component " << a;
        mean += wb / wo / (3 * trials);
        worst = std::max(worst, wb / wo);
      }
    }
    std::printf("box size %-6g block / operation-level width: mean %.3f worst %.3f\n", rel, mean, worst);
    EXPECT_LT(mean, 1.0) << "rel " << rel;
  }
}

}  // namespace
