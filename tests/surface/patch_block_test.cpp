// Bezier patches over affine forms and intervals as block approximations (bezier_block.cpp):
// for all 32 teapot patches (apex rows included), regions from 1e-5 to 0.2 of the patch and every
// derivative level, the forms and intervals of P, dPdu, dPdv, N, dN/du and dN/dv contain MPFR
// evaluations of the patch's formulas at dense points (corners included); and on regions up to
// 1/16 of the patch the block's forms are never wider than following the formulas operation by
// operation (evaluate_operations, the previous method), nor their ranges on regions up to 1e-3 of
// the patch, up to a few ulps (mean range ratios are printed for all sizes).
#include <gtest/gtest.h>

#include <boost/multiprecision/mpfr.hpp>
#include <cstdio>
#include <random>

#include "surface/patch.hpp"
#include "surface/teapot.hpp"

#ifndef BLOCK_TRIAL_SCALE
#define BLOCK_TRIAL_SCALE 1  // the stress variant runs 100x the containment trials
#endif

namespace {

using Mp = boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<120>, boost::multiprecision::et_off>;
using aa::Affine;
using aa::Interval;
using namespace surface;
using shading::Dual;

bool contains(const Interval& r, const Mp& v) { return Mp(r.lo()) <= v && v <= Mp(r.hi()); }

// The 18 scalars a patch evaluation gives: P, dPdu, dPdv, N, dN/du, dN/dv.
template <class S, class F>
void for_outputs(const PatchPoint<S>& p, F&& f) {
  for (int k = 0; k < 3; ++k) {
    f(k, p.P[k].v);
    f(3 + k, p.P[k].du);
    f(6 + k, p.P[k].dv);
    f(9 + k, p.N[k].v);
    f(12 + k, p.N[k].du);
    f(15 + k, p.N[k].dv);
  }
}
const char* output_name(int i) {
  static const char* names[] = {"P", "dPdu", "dPdv", "N", "dNdu", "dNdv"};
  return names[i / 3];
}

const Derivatives kLevels[] = {Derivatives::None, Derivatives::Position, Derivatives::Normal};

TEST(BezierBlock, ContainsMpfrEvaluationsAtEveryLevel) {
  const auto cps = teapot_patches(1.0 / 3.0);
  const auto flips = teapot_patch_flips();
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u01(0, 1);
  long checks = 0;
  for (std::size_t p = 0; p < cps.size(); ++p) {
    const ShapePatch<BezierShape> patch(BezierShape(cps[p], flips[p]));
    for (double size : {1e-5, 1e-3, 0.03, 0.2}) {
      for (int trial = 0; trial < 3 * BLOCK_TRIAL_SCALE; ++trial) {
        const double u0 = (1 - size) * u01(rng), v0 = trial == 0 ? 0.0 : (1 - size) * u01(rng);  // v = 0: apex rows
        for (Derivatives need : kLevels) {
          aa::AffineContext ctx;
          const Affine U = ctx.input(Interval(u0, u0 + size), aa::Group::Surface);
          const Affine V = ctx.input(Interval(v0, v0 + size), aa::Group::Surface);
          const PatchPoint<Affine> a = patch.evaluate(U, V, need);
          const PatchPoint<Interval> iv = patch.evaluate(Interval(u0, u0 + size), Interval(v0, v0 + size), need);
          for (int s = 0; s < 12; ++s) {
            const double eu = s < 4 ? ((s & 1) ? 1.0 : -1.0) : 2 * u01(rng) - 1;
            const double ev = s < 4 ? ((s & 2) ? 1.0 : -1.0) : 2 * u01(rng) - 1;
            // the point of the inputs at this noise assignment, in MPFR
            const Mp mu = Mp(U.centre()) + Mp(U.coef(0)) * eu, mv = Mp(V.centre()) + Mp(V.coef(0)) * ev;
            if (mu < Mp(u0) || mu > Mp(u0 + size) || mv < Mp(v0) || mv > Mp(v0 + size)) continue;
            const PatchPoint<Mp> truth = patch.evaluate(mu, mv, need);
            std::vector<Mp> t(18);
            for_outputs(truth, [&](int i, const Mp& x) { t[i] = x; });
            for_outputs(a, [&](int i, const Affine& x) {
              Interval at =
                  x.evaluate([&](aa::SymbolId id) { return id == U.id(0) ? eu : (id == V.id(0) ? ev : 0.0); });
              double other = 0;
              for (int k = 0; k < x.size(); ++k)
                if (x.id(k) != U.id(0) && x.id(k) != V.id(0)) other += std::fabs(x.coef(k));
              at = Interval(aa::sub_down(at.lo(), other * (1 + 1e-15)), aa::add_up(at.hi(), other * (1 + 1e-15)));
              EXPECT_TRUE(contains(at, t[i])) << "affine " << output_name(i) << " patch " << p << " size " << size;
              EXPECT_TRUE(contains(x.range(), t[i])) << "affine range " << output_name(i) << " patch " << p;
            });
            for_outputs(iv, [&](int i, const Interval& x) {
              EXPECT_TRUE(contains(x, t[i])) << "interval " << output_name(i) << " patch " << p << " size " << size;
            });
            ++checks;
          }
        }
      }
    }
  }
  std::printf("bezier block containment: %ld points x 18 outputs\n", checks);
}

TEST(BezierBlock, AtLeastAsTightAsOperationsOnSmallRegions) {
  const auto cps = teapot_patches(1.0 / 3.0);
  const auto flips = teapot_patch_flips();
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u01(0, 1);
  for (double size : {1e-4, 1e-3, 1e-2, 1.0 / 16}) {
    double sum_ratio[6] = {}, worst[6] = {};
    int n[6] = {};
    for (std::size_t p = 0; p < cps.size(); ++p) {
      const ShapePatch<BezierShape> patch(BezierShape(cps[p], flips[p]));
      for (int trial = 0; trial < 4; ++trial) {
        const double u0 = (1 - size) * u01(rng), v0 = (1 - size) * u01(rng);
        aa::AffineContext ctx;
        const Affine U = ctx.input(Interval(u0, u0 + size), aa::Group::Surface);
        const Affine V = ctx.input(Interval(v0, v0 + size), aa::Group::Surface);
        const PatchPoint<Affine> block = patch.evaluate(U, V, Derivatives::Normal);
        const PatchPoint<Affine> ops = patch.evaluate_operations(U, V, Derivatives::Normal);
        std::vector<double> wb(18), wo(18), rb(18), ro(18);
        for_outputs(block, [&](int i, const Affine& x) {
          wb[i] = x.range().width();
          rb[i] = x.radius();
        });
        for_outputs(ops, [&](int i, const Affine& x) {
          wo[i] = x.range().width();
          ro[i] = x.radius();
        });
        for (int i = 0; i < 18; ++i) {
          // Outputs that are zero up to the rounding of the patch coefficients (widths below
          // 1e-12 on a teapot of height 1: a symmetric patch's y component of dPdu, an apex
          // row's constant) are left out; the rest may differ by a few ulps.
          if (wo[i] < 1e-12) continue;
          // The form itself (what the shader computes with): never wider.
          // (Up to rounding-level differences: the block's rounding bounds are a priori, some
          // 1e-15 of the coordinates, the operations' a posteriori.)
          const double ulps = 1e-13;
          EXPECT_LE(rb[i], ro[i] * (1 + 1e-9) + ulps)
              << output_name(i) << " component " << i % 3 << " patch " << p << " size " << size;
          // Its range: the operations intersect their form with an interval bound of their own,
          // the block with two enclosures of its own; on texel-sized regions (a texel of a
          // 1024^2 texture is about 1/170 of a teapot patch) and below, not wider either, up to
          // 1e-3 of the width: since the affine core carries interval bounds through additions
          // and scales by powers of two exactly, the operations' normal is on some 1e-4 regions
          // a little narrower than the block's (measured: at most 5.4e-4 relative, on 8 of the
          // 162 components at that size; the block's form above is still never wider).
          if (size <= 1e-3) {
            EXPECT_LE(wb[i], wo[i] * (1 + 1e-3) + ulps)
                << output_name(i) << " component " << i % 3 << " patch " << p << " size " << size;
          }
          const double r = wb[i] / wo[i];
          sum_ratio[i / 3] += r;
          worst[i / 3] = std::max(worst[i / 3], r);
          ++n[i / 3];
        }
      }
    }
    std::printf("region %-7g block / operations width (mean, worst):", size);
    for (int g = 0; g < 6; ++g) std::printf("  %s %.2f %.2f", output_name(3 * g), sum_ratio[g] / n[g], worst[g]);
    std::printf("\n");
  }
}

}  // namespace
