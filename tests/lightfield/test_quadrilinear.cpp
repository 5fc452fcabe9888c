// The CPU quadrilinear lookup: exact at the samples, exact for multilinear data, equal to an
// independent 16-term formula, clamping, the error lookup, and slab selection for rays.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "lightfield/quadrilinear.hpp"

namespace lightfield {
namespace {

LightField make_field(const SlabGrid& grid, std::uint64_t seed) {
  LightField f;
  f.bounds = Box3{{-1, -1, -1}, {1, 1, 1}};
  f.camera_distance = 3.0;
  f.grid = grid;
  f.value_format = ValueFormat::Rgba32f;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> uni(0.0f, 1.0f);
  for (const Slab& geometry : default_slabs(f.bounds, f.camera_distance)) {
    SlabSamples s;
    s.geometry = geometry;
    for (std::size_t i = 0; i < grid.samples(); ++i) {
      for (int c = 0; c < 4; ++c) s.value.push_back(uni(rng));
      s.error.push_back(uni(rng) * 0.01f);
      s.error.push_back(uni(rng) * 0.01f);
      s.depth.push_back(kMissDepth);
    }
    f.slabs.push_back(std::move(s));
  }
  return f;
}

// Quadrilinear interpolation written independently: the sum over the 16 corners of the product of
// the four 1-D hat weights, in double.
glm::dvec4 reference_lookup(const LightField& f, int slab, double s, double t, double u, double v) {
  const SlabGrid& g = f.grid;
  auto hat = [](double x, int n, int i) {
    const double p = std::clamp(x, 0.0, 1.0) * (n - 1);
    return std::max(0.0, 1.0 - std::abs(p - i));
  };
  glm::dvec4 sum(0.0);
  for (int j = 0; j < g.nt; ++j)
    for (int i = 0; i < g.ns; ++i)
      for (int l = 0; l < g.nv; ++l)
        for (int k = 0; k < g.nu; ++k) {
          const double w = hat(s, g.ns, i) * hat(t, g.nt, j) * hat(u, g.nu, k) * hat(v, g.nv, l);
          if (w > 0.0) sum += w * glm::dvec4(slab_texel(f, slab, i, j, k, l));
        }
  return sum;
}

TEST(QuadrilinearLookup, AxisTap) {
  EXPECT_EQ(axis_tap(0.0f, 5).i0, 0);
  EXPECT_EQ(axis_tap(0.0f, 5).w, 0.0f);
  EXPECT_EQ(axis_tap(1.0f, 5).i0, 3);  // the last cell, weight 1 on the last sample
  EXPECT_EQ(axis_tap(1.0f, 5).w, 1.0f);
  EXPECT_EQ(axis_tap(0.5f, 5).i0, 2);
  EXPECT_EQ(axis_tap(0.5f, 5).w, 0.0f);
  EXPECT_EQ(axis_tap(0.3f, 2).i0, 0);
  EXPECT_NEAR(axis_tap(0.3f, 2).w, 0.3f, 1e-7f);
  EXPECT_EQ(axis_tap(-2.0f, 5).i0, 0);
  EXPECT_EQ(axis_tap(7.0f, 5).w, 1.0f);
  EXPECT_EQ(axis_tap(std::nanf(""), 5).i0, 0);
  EXPECT_EQ(axis_tap(std::nanf(""), 5).w, 0.0f);
}

TEST(QuadrilinearLookup, ExactAtSamples) {
  const LightField f = make_field(SlabGrid{4, 3, 6, 5}, 1);
  const SlabGrid& g = f.grid;
  for (int slab = 0; slab < 6; ++slab)
    for (int j = 0; j < g.nt; ++j)
      for (int i = 0; i < g.ns; ++i)
        for (int l = 0; l < g.nv; ++l)
          for (int k = 0; k < g.nu; ++k) {
            const glm::vec4 got = lookup_slab(f, slab, float(i) / (g.ns - 1), float(j) / (g.nt - 1),
                                              float(k) / (g.nu - 1), float(l) / (g.nv - 1));
            const glm::vec4 want = slab_texel(f, slab, i, j, k, l);
            for (int c = 0; c < 4; ++c) ASSERT_NEAR(got[c], want[c], 1e-6f);
          }
}

TEST(QuadrilinearLookup, MatchesSixteenTermFormula) {
  const LightField f = make_field(SlabGrid{5, 4, 7, 9}, 2);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> uni(-0.1, 1.1);
  double worst = 0.0;
  for (int r = 0; r < 3000; ++r) {
    const int slab = r % 6;
    const double s = uni(rng), t = uni(rng), u = uni(rng), v = uni(rng);
    const glm::vec4 got = lookup_slab(f, slab, float(s), float(t), float(u), float(v));
    // Compare at the float parameters the lookup saw.
    const glm::dvec4 want = reference_lookup(f, slab, float(s), float(t), float(u), float(v));
    for (int c = 0; c < 4; ++c) worst = std::max(worst, std::abs(double(got[c]) - want[c]));
  }
  // Float arithmetic on values in [0, 1]: a few ulps.
  EXPECT_LT(worst, 1e-6);
}

TEST(QuadrilinearLookup, ReproducesMultilinearData) {
  LightField f = make_field(SlabGrid{3, 4, 5, 6}, 4);
  const SlabGrid& g = f.grid;
  auto fn = [](double s, double t, double u, double v) {
    return glm::dvec4(0.2 + 0.3 * s * t - 0.1 * u + 0.4 * s * t * u * v, 0.5 * v, 0.1 + 0.2 * s * u, 1.0 - 0.3 * t * v);
  };
  for (int j = 0; j < g.nt; ++j)
    for (int i = 0; i < g.ns; ++i)
      for (int l = 0; l < g.nv; ++l)
        for (int k = 0; k < g.nu; ++k) {
          const glm::dvec4 x =
              fn(double(i) / (g.ns - 1), double(j) / (g.nt - 1), double(k) / (g.nu - 1), double(l) / (g.nv - 1));
          for (int c = 0; c < 4; ++c) f.slabs[4].value[4 * g.index(i, j, k, l) + c] = float(x[c]);
        }
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<float> uni(0.0f, 1.0f);
  for (int r = 0; r < 2000; ++r) {
    const float s = uni(rng), t = uni(rng), u = uni(rng), v = uni(rng);
    const glm::vec4 got = lookup_slab(f, 4, s, t, u, v);
    const glm::dvec4 want = fn(s, t, u, v);
    for (int c = 0; c < 4; ++c) ASSERT_NEAR(got[c], want[c], 2e-6);
  }
}

TEST(QuadrilinearLookup, ErrorIsTheLargestOverTheSixteenSamples) {
  LightField f = make_field(SlabGrid{4, 4, 4, 4}, 6);
  const SlabGrid& g = f.grid;
  for (float& e : f.slabs[0].error) e = 0.0f;
  // One large error at sample (1, 2, 1, 1); lookups in the cells around it see it, others do not.
  f.slabs[0].error[2 * g.index(1, 2, 1, 1)] = 0.25f;
  f.slabs[0].error[2 * g.index(1, 2, 1, 1) + 1] = 0.5f;
  EXPECT_EQ(lookup_error(f, 0, 0.4f, 0.6f, 0.4f, 0.4f), 0.75f);  // cell (1, 1, 1, 1)
  EXPECT_EQ(lookup_error(f, 0, 0.2f, 0.7f, 0.2f, 0.2f), 0.75f);  // cell (0, 2, 0, 0)
  EXPECT_EQ(lookup_error(f, 0, 0.9f, 0.6f, 0.4f, 0.4f), 0.0f);   // cell (2, 1, 1, 1)
  EXPECT_EQ(lookup_error(f, 0, 0.4f, 0.1f, 0.4f, 0.4f), 0.0f);   // cell (1, 0, 1, 1)
}

TEST(QuadrilinearLookup, RaysPickTheirSlab) {
  LightField f = make_field(SlabGrid{3, 3, 4, 4}, 7);
  // Each slab constant, its index in red.
  for (int slab = 0; slab < 6; ++slab)
    for (std::size_t i = 0; i < f.grid.samples(); ++i) {
      f.slabs[slab].value[4 * i] = float(slab);
      f.slabs[slab].value[4 * i + 3] = 1.0f;
    }
  const Ray from_front{{0.1, 0.2, 10.0}, {0, 0, -1}};  // looks at the box from +z
  const RayLookup a = lookup_ray(f, from_front);
  EXPECT_TRUE(a.covered);
  EXPECT_EQ(a.slab, default_slab_index({2, 1}));
  EXPECT_EQ(a.value.r, float(default_slab_index({2, 1})));
  const RayLookup b = lookup_ray(f, Ray{{0.0, -10.0, 0.3}, {0.1, 1.0, -0.2}});  // from below
  EXPECT_EQ(b.slab, default_slab_index({1, -1}));
  EXPECT_EQ(b.value.r, float(default_slab_index({1, -1})));
  // A ray that passes far beside the box is outside the image window: transparent.
  const RayLookup c = lookup_ray(f, Ray{{50.0, 0.0, 10.0}, {0, 0, -1}});
  EXPECT_FALSE(c.covered);
  EXPECT_EQ(c.value, glm::vec4(0.0f));
  // A field without the ray's slab shows nothing.
  f.slabs.erase(f.slabs.begin() + default_slab_index({2, 1}));
  const RayLookup d = lookup_ray(f, from_front);
  EXPECT_EQ(d.slab, -1);
  EXPECT_FALSE(d.covered);
}

}  // namespace
}  // namespace lightfield
