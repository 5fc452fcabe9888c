// Noise: its stated definition and value range, continuity, slope bounds, and exact derivatives.
#include <gtest/gtest.h>

#include <random>

#include "mpfr.hpp"
#include "shading/noise_impl.hpp"

namespace {

using shadebake_test::Mp;
using shading::Dual;
using shading::Vec3;

TEST(Noise, HalfAtLatticePointsAndDeterministic) {
  for (int i = -5; i <= 5; ++i) {
    EXPECT_EQ(shading::noise(double(i)), 0.5);
    EXPECT_EQ(shading::noise(Vec3<double>(i, 2 * i, -3 * i)), 0.5);
  }
  EXPECT_EQ(shading::noise(Vec3<double>(0.3, 1.7, -2.2)), shading::noise(Vec3<double>(0.3, 1.7, -2.2)));
  EXPECT_NE(shading::noise(Vec3<double>(0.3, 1.7, -2.2)), shading::noise(Vec3<double>(0.3, 1.7, -2.3)));
  // Gradients are exact doubles in [-1, 1).
  for (int k = 0; k < 1000; ++k) {
    double g = shading::noise_gradient(k, -k, 3 * k, uint32_t(k % 3), 0);
    EXPECT_GE(g, -1.0);
    EXPECT_LT(g, 1.0);
  }
}

// The per-cell gradients (shared hash prefixes) are the per-corner gradients, bit for bit.
TEST(Noise, CellGradientsAreTheCornerGradients) {
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<int64_t> cell(-100000, 100000);
  for (int n = 0; n < 2000; ++n) {
    const int64_t i = cell(rng), j = cell(rng), k = n % 7 == 0 ? -1 : cell(rng);
    const uint32_t channel = uint32_t(n % 5);
    double g[2][2][2][3];
    shading::noise_cell_gradients(i, j, k, channel, g);
    for (int cx = 0; cx < 2; ++cx)
      for (int cy = 0; cy < 2; ++cy)
        for (int cz = 0; cz < 2; ++cz)
          for (int a = 0; a < 3; ++a)
            ASSERT_EQ(g[cx][cy][cz][a], shading::noise_gradient(i + cx, j + cy, k + cz, uint32_t(a), channel))
                << i << " " << j << " " << k << " corner " << cx << cy << cz << " axis " << a;
  }
}

TEST(Noise, RangeLemmasHoldDensely) {
  // The range proof in noise.hpp rests on |A| + |B| = f (1 - f) <= 1/4 and, for the slope bound,
  // |A'| + |B'| <= 1 and |w'| = 6 f (1 - f) <= 3/2 on [0, 1]: checked densely in MPFR.
  Mp worst_ab = 0, worst_slope = 0;
  for (int k = 0; k <= 100000; ++k) {
    Mp f = Mp(k) / 100000, g = 1 - f;
    Mp A = f * g * g, B = -(f * f * g);
    Mp dA = g * (1 - 3 * f), dB = 3 * f * f - 2 * f;
    worst_ab = std::max<Mp>(worst_ab, abs(A) + abs(B));
    worst_slope = std::max<Mp>(worst_slope, abs(dA) + abs(dB));
    EXPECT_LE(6 * f * g, Mp(1.5));
  }
  EXPECT_LE(worst_ab, Mp(0.25));
  EXPECT_GE(worst_ab, Mp(0.2499999));
  EXPECT_LE(worst_slope, Mp(1));
  EXPECT_LT(Mp(0.75) * Mp(shading::kNoise3Scale), Mp(0.5));  // exactly: noise(p) lies inside [0, 1]
  EXPECT_LT(2.5 * shading::kNoise3Scale, shading::kNoise3SlopeBound);
}

TEST(Noise, DenseSamplesStayInTheCertifiedRange) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> d(-50, 50);
  const double lo3 = 0.0, hi3 = 1.0;  // the certified range
  double mn = 1, mx = 0, mn1 = 1, mx1 = 0;
  for (int k = 0; k < 400000; ++k) {
    Vec3<double> p(d(rng), d(rng), d(rng));
    double n = shading::noise(p);
    ASSERT_GE(n, lo3);
    ASSERT_LE(n, hi3);
    mn = std::min(mn, n);
    mx = std::max(mx, n);
    double n1 = shading::noise(d(rng));
    ASSERT_GE(n1, 0.0);
    ASSERT_LE(n1, 1.0);
    mn1 = std::min(mn1, n1);
    mx1 = std::max(mx1, n1);
    Vec3<double> pn = shading::point_noise(p);
    for (int c = 0; c < 3; ++c) {
      ASSERT_GE(pn[c], lo3);
      ASSERT_LE(pn[c], hi3);
    }
  }
  // Typical lattice noise: the 8 hashed gradients rarely align, so 3-D values fill about
  // [0.2, 0.8] of the certified [0, 1] (the bound is reached only by aligned unit gradients).
  EXPECT_LT(mn, 0.3);
  EXPECT_GT(mx, 0.7);
  EXPECT_LT(mn1, 0.1);
  EXPECT_GT(mx1, 0.9);
  std::printf("3-D noise over 4e5 samples: [%.4f, %.4f] (certified [%.4f, %.4f]); 1-D: [%.4f, %.4f]\n", mn, mx, lo3,
              hi3, mn1, mx1);
}

TEST(Noise, DoubleMatchesMpfrEvaluation) {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> d(-20, 20);
  for (int k = 0; k < 2000; ++k) {
    Vec3<double> p(d(rng), d(rng), d(rng));
    Mp exact = shading::noise(Vec3<Mp>(Mp(p.x), Mp(p.y), Mp(p.z)));
    EXPECT_NEAR(shading::noise(p), exact.convert_to<double>(), 1e-15);
    Mp e1 = shading::noise(Mp(p.x));
    EXPECT_NEAR(shading::noise(p.x), e1.convert_to<double>(), 1e-15);
  }
}

TEST(Noise, ContinuousWithContinuousGradientAcrossCells) {
  // Across a lattice plane the value and the full gradient agree from both sides (C1).
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> d(-10, 10);
  const Mp h("1e-30");
  for (int k = 0; k < 300; ++k) {
    Mp y(d(rng)), z(d(rng));
    Mp x = floor(Mp(d(rng)));
    auto n = [&](const Mp& a, const Mp& b, const Mp& c) { return shading::noise(Vec3<Mp>(a, b, c)); };
    Mp left = n(x - h, y, z), right = n(x + h, y, z);
    EXPECT_LT(abs(left - right), Mp("1e-25"));
    // one-sided x slopes
    Mp sl = (n(x, y, z) - n(x - h, y, z)) / h, sr = (n(x + h, y, z) - n(x, y, z)) / h;
    EXPECT_LT(abs(sl - sr), Mp("1e-20"));
  }
}

TEST(Noise, DualDerivativesMatchMpfrDifferencesAndSlopeBound) {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> d(-10, 10);
  const Mp h("1e-25");
  double max_slope = 0, max_slope1 = 0;
  for (int k = 0; k < 3000; ++k) {
    Vec3<double> p(d(rng), d(rng), d(rng));
    // p as a function of (u, v): p(u, v) = p + a u + b v
    Vec3<double> a(d(rng) * 0.1, d(rng) * 0.1, d(rng) * 0.1), b(d(rng) * 0.1, 0.0, d(rng) * 0.1);
    Vec3<Dual<double>> pd = shading::make_dual(p, a, b);
    Dual<double> n = shading::noise(pd);
    auto at = [&](const Mp& u, const Mp& v) {
      return shading::noise(
          Vec3<Mp>(Mp(p.x) + a.x * u + b.x * v, Mp(p.y) + a.y * u + b.y * v, Mp(p.z) + a.z * u + b.z * v));
    };
    double fd_u = ((at(h, 0) - at(-h, 0)) / (2 * h)).convert_to<double>();
    double fd_v = ((at(0, h) - at(0, -h)) / (2 * h)).convert_to<double>();
    EXPECT_NEAR(n.v, shading::noise(p), 0.0);
    EXPECT_NEAR(n.du, fd_u, 1e-13);
    EXPECT_NEAR(n.dv, fd_v, 1e-13);
    // gradient along each axis within the stated bound
    for (int axis = 0; axis < 3; ++axis) {
      Vec3<double> e(axis == 0, axis == 1, axis == 2);
      Dual<double> g = shading::noise(shading::make_dual(p, e, e));
      max_slope = std::max(max_slope, std::abs(g.du));
      EXPECT_LE(std::abs(g.du), shading::kNoise3SlopeBound);
    }
    Dual<double> n1 = shading::noise(Dual<double>(p.x, 1.0, 0.0));
    max_slope1 = std::max(max_slope1, std::abs(n1.du));
    EXPECT_LE(std::abs(n1.du), shading::kNoise1SlopeBound);
    Mp x(p.x);
    double fd1 = ((shading::noise(x + h) - shading::noise(x - h)) / (2 * h)).convert_to<double>();
    EXPECT_NEAR(n1.du, fd1, 1e-13);
  }
  std::printf("largest slopes seen: 3-D %.4f (bound %.4f), 1-D %.4f (bound %.1f)\n", max_slope,
              shading::kNoise3SlopeBound, max_slope1, shading::kNoise1SlopeBound);
}

}  // namespace
