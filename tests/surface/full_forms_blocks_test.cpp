// The block approximations built on aa::linear_form and aa::sum_of_products (the noise cell
// block, normalize, the Bezier patch block) fed with full forms whose derived symbols are
// disjoint, at K = 8, 16, 24 and 32: the merges inside them are as long as they can be (a scratch
// buffer sized for two forms overflowed there). Each result must hold at most K terms and contain,
// at random noise assignments, the double evaluation of the same function at the operands' values
// (within 1e-9 for the double evaluation's own rounding: the exact containment of these blocks is
// tested against MPFR in their own tests). Run in the default set and under ASan/UBSan.
#include <gtest/gtest.h>

#include <vector>

#include "../aa/mpfr_support.hpp"
#include "shading/noise.hpp"
#include "shading/vec.hpp"
#include "surface/patch.hpp"
#include "surface/teapot.hpp"

namespace {

using aa::Affine;
using aa::AffineContext;
using aa_test::MpExact;
using aa_test::Noise;
using aa_test::Rng;
using shading::Vec3;

constexpr int kBudgets[] = {8, 16, 24, 32};
constexpr int kTrials = 12;
const MpExact kTol(1e-9);

// centre + scale * (a form of K terms: two shared inputs and K - 2 derived symbols of its own).
Affine full_form(const Affine& u, const Affine& v, Rng& rng, double centre, double scale) {
  const int k = u.context()->max_symbols();
  Affine x = u * rng.uniform(-1.0, 1.0) + v * rng.uniform(-1.0, 1.0);
  for (int guard = 0; x.size() < k && guard < 4 * k; ++guard)
    x = x + sqr(u * rng.uniform(0.5, 1.0) + rng.uniform(-1.0, 1.0)) * rng.uniform(-0.1, 0.1);
  return centre + scale * x;
}

void expect_contains(const Affine& z, const Noise& noise, double point_value, int budget, const char* what) {
  ASSERT_LE(z.size(), budget) << what;
  const aa_test::Check c = aa_test::affine_contains(z, noise, MpExact(point_value), kTol);
  EXPECT_TRUE(c.ok()) << what << ": point " << point_value << ", " << aa_test::describe(z);
}

TEST(FullFormBlocks, NoiseNormalizeAndBezier) {
  const auto cps = surface::teapot_patches(1.0);
  const auto flips = surface::teapot_patch_flips();
  const surface::ShapePatch<surface::BezierShape> patch(surface::BezierShape(cps[3], flips[3]));
  long checks = 0;
  for (int k : kBudgets)
    for (int trial = 0; trial < kTrials; ++trial) {
      AffineContext ctx(k);
      Rng rng(100 * k + trial);
      const Affine u = ctx.input(0.0, 1.0, aa::Group::Surface), v = ctx.input(0.0, 1.0, aa::Group::Surface);
      // Three full forms, small enough for the noise to stay within a few cells.
      const Vec3<Affine> p(full_form(u, v, rng, 2.3, 0.01), full_form(u, v, rng, -1.7, 0.01),
                           full_form(u, v, rng, 0.4, 0.01));
      Noise noise;
      double pv[3];
      for (int a = 0; a < 3; ++a) pv[a] = static_cast<double>(aa_test::form_value(p[a], noise, rng, rng.noise()));

      const Affine n3 = shading::noise(p);
      expect_contains(n3, noise, shading::noise(Vec3<double>(pv[0], pv[1], pv[2])), k, "noise(p)");
      const Affine n1 = shading::noise(p[0]);
      expect_contains(n1, noise, shading::noise(pv[0]), k, "noise(x)");

      const Vec3<Affine> q = shading::normalize(p);
      const Vec3<double> qd = shading::normalize(Vec3<double>(pv[0], pv[1], pv[2]));
      for (int a = 0; a < 3; ++a) expect_contains(q[a], noise, qd[a], k, "normalize");

      // Bezier patch at (s, t) = 0.4 + 0.01 * (full forms), inside [0, 1]^2.
      const Affine s = full_form(u, v, rng, 0.4, 0.01), t = full_form(u, v, rng, 0.6, 0.01);
      const double sd = static_cast<double>(aa_test::form_value(s, noise, rng, rng.noise()));
      const double td = static_cast<double>(aa_test::form_value(t, noise, rng, rng.noise()));
      const auto pa = patch.evaluate(s, t, surface::Derivatives::Normal);
      const auto pd = patch.evaluate(sd, td, surface::Derivatives::Normal);
      for (int a = 0; a < 3; ++a) {
        expect_contains(pa.P[a].v, noise, pd.P[a].v, k, "Bezier P");
        expect_contains(pa.N[a].v, noise, pd.N[a].v, k, "Bezier N");
      }
      checks += 12;
    }
  EXPECT_GT(checks, 0);
}

}  // namespace
