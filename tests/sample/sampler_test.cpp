// The adaptive sampler over hand-derived area forms: acceptance by per-texel width, reconstruction
// from the linear part, guaranteed bounds, sub-texel box-filter bounds, skipping outside charts,
// provenance-driven splitting in n dimensions, and independence from the thread count.
#include <gtest/gtest.h>

#include <cstring>
#include <mutex>
#include <set>

#include "analytic_evaluators.hpp"
#include "sample/adaptive_sampler.hpp"
#include "sample/point_sampling.hpp"
#include "sample/reconstruct.hpp"
#include "sample/texture_bake.hpp"

using namespace sample;
using namespace sample::testing;

namespace {

TextureSettings settings(std::int64_t w, std::int64_t h, double tol, int threads = 0) {
  TextureSettings s;
  s.width = w;
  s.height = h;
  s.dilate = 0;
  s.sampler.tolerance = {tol, tol, tol, tol};
  s.sampler.threads = threads;
  return s;
}

// Every one of n x n stratified points of texel (i, j) lies within the texel's baked bound.
int escapes(const PointFunction& f, const TextureBuffers& b, int n) {
  int bad = 0;
  std::array<double, kMaxAxes> x{};
  std::array<double, kMaxChannels> v{};
  for (std::int64_t j = 0; j < b.height; ++j)
    for (std::int64_t i = 0; i < b.width; ++i) {
      if (b.state[b.index(i, j)] != TexelState::Baked) continue;
      for (int k = 0; k < n * n; ++k) {
        const auto p = stratified_point(k, Strata{n, n}, static_cast<std::uint64_t>(j * b.width + i));
        x[0] = (static_cast<double>(i) + p[0]) / static_cast<double>(b.width);
        x[1] = (static_cast<double>(j) + p[1]) / static_cast<double>(b.height);
        f.evaluate(x, v);
        for (int c = 0; c < f.channels(); ++c) {
          const std::size_t q = 4 * b.index(i, j) + static_cast<std::size_t>(c);
          if (!(v[c] >= b.lower[q] && v[c] <= b.upper[q])) ++bad;
        }
      }
    }
  return bad;
}

}  // namespace

TEST(Sampler, LinearFunctionIsOneAreaSampleWithExactTexels) {
  LinearEvaluator f;
  TextureBuffers out(1, 1, 4);
  // Per-texel width of a linear function is |b|/W + |c|/H <= 0.7/32: within tolerance 1/32.
  const TextureSummary s = bake_texture(f, nullptr, settings(32, 32, 1.0 / 32), 0, out);
  EXPECT_EQ(s.sampler.area_samples, 1u);
  EXPECT_EQ(s.covered_texels, 32 * 32);
  EXPECT_EQ(escapes(f, out, 8), 0);
  // The value at each texel is the function at the texel centre (the linear part, not the mean of
  // the region), and the bound is as wide as the function's range over the texel.
  std::array<double, kMaxAxes> x{};
  std::array<double, kMaxChannels> v{};
  for (int j = 0; j < 32; j += 7)
    for (int i = 0; i < 32; i += 5) {
      x[0] = (i + 0.5) / 32, x[1] = (j + 0.5) / 32;
      static_cast<const PointFunction&>(f).evaluate(x, v);
      for (int c = 0; c < 4; ++c) {
        const std::size_t q = 4 * out.index(i, j) + c;
        EXPECT_NEAR(out.value[q], v[c], 1e-6);
        EXPECT_NEAR(out.upper[q] - out.lower[q], (std::abs(f.b[c]) + std::abs(f.c[c])) / 32, 1e-6);
      }
    }
}

TEST(Sampler, TighterToleranceRefinesAndStaysGuaranteed) {
  QuadraticEvaluator f;
  TextureBuffers coarse(1, 1, 1), fine(1, 1, 1);
  const TextureSummary a = bake_texture(f, nullptr, settings(64, 64, 0.2), 0, coarse);
  // s^2 + t^2 varies by up to 2/64 + 2/64 across a texel: 0.07 is reachable, barely.
  const TextureSummary b = bake_texture(f, nullptr, settings(64, 64, 0.07), 0, fine);
  EXPECT_LT(a.sampler.area_samples, b.sampler.area_samples);
  EXPECT_LE(a.largest_bound, 0.2);
  EXPECT_LE(b.largest_bound, 0.07);
  EXPECT_GT(b.largest_bound, 0.06);
  for (const auto& l : b.sampler.levels) EXPECT_EQ(l.unresolved, 0u);
  EXPECT_EQ(escapes(f, coarse, 6), 0);
  EXPECT_EQ(escapes(f, fine, 6), 0);
  // Per-level counts add up and a region is split into four.
  std::uint64_t evaluated = 0;
  for (std::size_t k = 0; k < b.sampler.levels.size(); ++k) {
    evaluated += b.sampler.levels[k].evaluated;
    if (k > 0) {
      const auto& parent = b.sampler.levels[k - 1];
      EXPECT_EQ(b.sampler.levels[k].evaluated, 4 * (parent.evaluated - parent.accepted));
    }
  }
  EXPECT_EQ(evaluated, b.sampler.area_samples);
}

TEST(Sampler, NonPowerOfTwoResolution) {
  QuadraticEvaluator f;
  TextureBuffers out(1, 1, 1);
  // Across a texel the function varies by up to 2/37 + 2/11 = 0.236.
  const TextureSummary s = bake_texture(f, nullptr, settings(37, 11, 0.25), 0, out);
  EXPECT_EQ(s.covered_texels, 37 * 11);
  EXPECT_EQ(escapes(f, out, 6), 0);
  EXPECT_LE(s.largest_bound, 0.25);
  EXPECT_GT(s.sampler.area_samples, 1u);
}

TEST(Sampler, HardEdgeRefinesOnlyAlongTheEdge) {
  DiscEvaluator f;
  TextureBuffers out(1, 1, 2);
  const TextureSummary s = bake_texture(f, nullptr, settings(128, 128, 0.5), 0, out);
  EXPECT_EQ(escapes(f, out, 8), 0);
  // The circle of radius 0.3 crosses about 2 pi 0.3 128 ~ 240 texels per row of texels it meets;
  // uniform refinement would take 4^7 = 16384 texel samples. The edge texels are [0, 1].
  const std::uint64_t finest = s.sampler.levels.back().evaluated;
  EXPECT_LT(finest, 2000u);
  EXPECT_GT(finest, 400u);
  EXPECT_LT(s.sampler.area_samples, 5000u);
  int edge = 0;
  for (std::size_t k = 0; k < out.state.size(); ++k)
    if (out.upper[4 * k] - out.lower[4 * k] > 0.5) ++edge;
  EXPECT_GT(edge, 200);
  EXPECT_LT(edge, 1000);
  // Each edge texel is a finest-level leaf still wider than the tolerance.
  EXPECT_EQ(s.sampler.levels.back().unresolved, static_cast<std::uint64_t>(edge));
}

TEST(Sampler, SubTexelLevelsBoundTheBoxFilteredValue) {
  // The exact mean of s^2 + t^2 over a texel lies within the box-filter bound, and sub-texel levels
  // make that bound tighter; the range bound stays guaranteed.
  QuadraticEvaluator f;
  auto exact_mean = [](double a, double b) { return (b * b * b - a * a * a) / (3 * (b - a)); };
  double widest[2] = {0, 0};
  for (int sub = 0; sub <= 2; sub += 2) {
    TextureSettings ts = settings(16, 16, 1e-6);  // never met: refine to the finest level
    ts.sub_levels = sub;
    TextureBuffers out(1, 1, 1);
    const TextureSummary s = bake_texture(f, nullptr, ts, 0, out);
    EXPECT_EQ(s.max_depth, 4 + sub);
    EXPECT_EQ(escapes(f, out, 6), 0);
    for (int j = 0; j < 16; ++j)
      for (int i = 0; i < 16; ++i) {
        const double m = exact_mean(i / 16.0, (i + 1) / 16.0) + exact_mean(j / 16.0, (j + 1) / 16.0);
        const std::size_t q = 4 * out.index(i, j);
        EXPECT_LE(out.mean_lower[q], m);
        EXPECT_GE(out.mean_upper[q], m);
        EXPECT_LE(out.mean_lower[q], out.value[q]);
        EXPECT_GE(out.mean_upper[q], out.value[q]);
        EXPECT_NEAR(out.value[q], m, 1e-3);
      }
    widest[sub / 2] = s.largest_mean_bound;
  }
  EXPECT_LT(widest[1], widest[0] / 8);  // rest shrinks as (1/4)^levels
}

TEST(Sampler, SkipsRegionsOutsideTheCharts) {
  DiscEvaluator f;
  // One triangle in the lower-left corner of a 64 x 64 texture.
  const ChartMask mask = ChartMask::from_triangles({UvTriangle{{0.05, 0.45, 0.05}, {0.05, 0.05, 0.45}}}, 64, 64);
  TextureSettings ts = settings(64, 64, 0.5);
  ts.dilate = 2;
  TextureBuffers out(1, 1, 2);
  const TextureSummary s = bake_texture(f, &mask, ts, 0, out);
  EXPECT_EQ(s.covered_texels, mask.covered_count());
  std::uint64_t skipped = 0;
  for (const auto& l : s.sampler.levels) skipped += l.skipped;
  const std::vector<float> error = out.range_width_plane();
  EXPECT_GT(skipped, 0u);
  for (std::int64_t j = 0; j < 64; ++j)
    for (std::int64_t i = 0; i < 64; ++i) {
      const TexelState st = out.state[out.index(i, j)];
      if (mask.covered(i, j)) {
        EXPECT_EQ(st, TexelState::Baked);
        continue;
      }
      // Within two texels (Chebyshev) of a covered texel: dilated; otherwise empty and zero.
      bool near = false;
      for (std::int64_t dj = -2; dj <= 2; ++dj)
        for (std::int64_t di = -2; di <= 2; ++di) {
          const std::int64_t x = i + di, y = j + dj;
          near = near || (x >= 0 && y >= 0 && x < 64 && y < 64 && mask.covered(x, y));
        }
      EXPECT_EQ(st, near ? TexelState::Dilated : TexelState::Empty) << i << "," << j;
      if (!near) {
        for (int c = 0; c < 4; ++c) EXPECT_EQ(out.value[4 * out.index(i, j) + c], 0.0f);
      }
      EXPECT_EQ(error[out.index(i, j)], 0.0f);
    }
}

TEST(Sampler, OutputDoesNotDependOnThreadCount) {
  DiscEvaluator disc;
  QuadraticEvaluator quad;
  for (const AreaEvaluator* f : {static_cast<const AreaEvaluator*>(&disc), static_cast<const AreaEvaluator*>(&quad)}) {
    TextureSettings ts = settings(96, 80, 0.01);
    ts.sub_levels = 1;
    ts.dilate = 1;
    TextureBuffers one(1, 1, 1), many(1, 1, 1);
    ts.sampler.threads = 1;
    const TextureSummary a = bake_texture(*f, nullptr, ts, 0, one);
    ts.sampler.threads = 4;
    ts.sampler.parallel_grain_cells = 2;  // as much task splitting as possible
    const TextureSummary b = bake_texture(*f, nullptr, ts, 0, many);
    EXPECT_EQ(a.sampler.threads, 1);
    EXPECT_EQ(b.sampler.threads, 4);
    EXPECT_EQ(a.sampler.area_samples, b.sampler.area_samples);
    ASSERT_EQ(a.sampler.levels.size(), b.sampler.levels.size());
    for (std::size_t k = 0; k < a.sampler.levels.size(); ++k) {
      EXPECT_EQ(a.sampler.levels[k].evaluated, b.sampler.levels[k].evaluated);
      EXPECT_EQ(a.sampler.levels[k].accepted, b.sampler.levels[k].accepted);
    }
    auto same = [](const auto& x, const auto& y) {
      return x.size() == y.size() && std::memcmp(x.data(), y.data(), x.size() * sizeof(x[0])) == 0;
    };
    EXPECT_TRUE(same(one.value, many.value));
    EXPECT_TRUE(same(one.lower, many.lower));
    EXPECT_TRUE(same(one.upper, many.upper));
    EXPECT_TRUE(same(one.mean_lower, many.mean_lower));
    EXPECT_TRUE(same(one.mean_upper, many.mean_upper));
    EXPECT_TRUE(same(one.state, many.state));
    EXPECT_TRUE(same(one.depth, many.depth));
  }
}

TEST(Sampler, PointSamplingIsUniformAndDeterministic) {
  QuadraticEvaluator quad;
  StratifiedEvaluator ps(quad, 16);
  TextureSettings ts = settings(32, 16, 1e-9);
  TextureBuffers a(1, 1, 1), b(1, 1, 1);
  const TextureSummary sa = bake_texture(ps, nullptr, ts, 0, a);
  ts.sampler.threads = 1;
  const TextureSummary sb = bake_texture(ps, nullptr, ts, 0, b);
  // Only texel-sized regions are evaluated, each with 16 point samples.
  EXPECT_EQ(sa.sampler.area_samples, 32u * 16u);
  EXPECT_EQ(sa.sampler.levels.back().evaluated, 32u * 16u);
  EXPECT_EQ(sa.sampler.shader_evaluations, 32u * 16u * 16u);
  EXPECT_EQ(std::memcmp(a.value.data(), b.value.data(), a.value.size() * 4), 0);
  // The mean of 16 stratified samples of s^2 + t^2 is close to the texel's mean.
  for (int j = 0; j < 16; ++j)
    for (int i = 0; i < 32; ++i) {
      const double s0 = i / 32.0, s1 = (i + 1) / 32.0, t0 = j / 16.0, t1 = (j + 1) / 16.0;
      const double mean =
          (s1 * s1 * s1 - s0 * s0 * s0) / (3 * (s1 - s0)) + (t1 * t1 * t1 - t0 * t0 * t0) / (3 * (t1 - t0));
      const std::size_t q = 4 * a.index(i, j);
      EXPECT_NEAR(a.value[q], mean, 0.015);  // about 4 standard deviations of the estimate
      EXPECT_LE(a.lower[q], a.value[q]);
      EXPECT_GE(a.upper[q], a.value[q]);
      EXPECT_GE(a.lower[q], s0 * s0 + t0 * t0 - 1e-6);  // sample range lies within the true range
      EXPECT_LE(a.upper[q], s1 * s1 + t1 * t1 + 1e-6);
    }
}

TEST(Sampler, FloatRoundingIsOutward) {
  const double x = 0.1;  // not a float
  EXPECT_LT(static_cast<double>(float_down(x)), x);
  EXPECT_GT(static_cast<double>(float_up(x)), x);
  EXPECT_EQ(float_down(0.5), 0.5f);
  EXPECT_EQ(float_up(0.5), 0.5f);
  EXPECT_EQ(float_down(1e300), std::numeric_limits<float>::max());
  EXPECT_TRUE(std::isinf(float_up(1e300)));
}

// Acceptance::MeanBound: the tolerance bounds each texel's box-filtered value. A disc's edge makes
// every texel it crosses [0, 1] in range, however deep it is refined; its mean is still bounded
// to the tolerance by refining below the texel along the edge only (the pieces straddling it
// halve their share of the area with each level).
TEST(Sampler, MeanBoundCertifiesTexelsAcrossAHardEdge) {
  DiscEvaluator f;
  constexpr std::int64_t n = 32;
  auto bake = [&](double tol, int budget, TextureBuffers& out) {
    TextureSettings ts = settings(n, n, tol);
    ts.sub_levels = 8;
    ts.sampler.acceptance = Acceptance::MeanBound;
    ts.sampler.cell_budget = budget;
    return bake_texture(f, nullptr, ts, 0, out);
  };
  TextureBuffers coarse(1, 1, 2), fine(1, 1, 2), starved(1, 1, 2);
  const TextureSummary sc = bake(1.0 / 8, 512, coarse);
  const TextureSummary sf = bake(1.0 / 32, 512, fine);
  const TextureSummary ss = bake(1.0 / 32, 8, starved);
  EXPECT_EQ(escapes(f, coarse, 8), 0);
  EXPECT_EQ(escapes(f, fine, 8), 0);
  // The circle crosses about 2 pi 0.3 32 / (4 / pi) ~ 47..80 texels; all are certified.
  EXPECT_GT(sc.sampler.cells_refined, 40u);
  EXPECT_EQ(sc.uncertified_texels, 0);
  EXPECT_EQ(sf.uncertified_texels, 0);
  EXPECT_EQ(sc.certified_texels, n * n);
  EXPECT_LE(sc.largest_mean_bound, 1.0 / 8);
  EXPECT_LE(sf.largest_mean_bound, 1.0 / 32);
  EXPECT_GT(sf.sampler.area_samples, sc.sampler.area_samples);  // the tolerance means something
  // A budget too small to meet it: the texels are counted, and keep bounds that hold.
  EXPECT_GT(ss.uncertified_texels, 20);
  EXPECT_EQ(ss.uncertified_texels, static_cast<std::int64_t>(ss.sampler.cells_over_budget));
  EXPECT_EQ(escapes(f, starved, 8), 0);
  // The reference mean: 512 x 512 strata per texel. The edge crosses at most 3 * 512 of them,
  // each off by at most its area, so the reference is within 3 / 512 of the true mean.
  constexpr int kStrata = 512;
  const double ref_error = 3.0 / kStrata;
  for (const TextureBuffers* b : {&coarse, &fine, &starved})
    for (std::int64_t j = 0; j < n; ++j)
      for (std::int64_t i = 0; i < n; ++i) {
        const std::size_t q = 4 * b->index(i, j);
        if (b->upper[q] - b->lower[q] < 0.5) continue;  // not on the edge: exact
        double inside = 0;
        std::array<double, kMaxAxes> x{};
        std::array<double, kMaxChannels> v{};
        for (int y = 0; y < kStrata; ++y)
          for (int s = 0; s < kStrata; ++s) {
            x[0] = (static_cast<double>(i) + (s + 0.5) / kStrata) / n;
            x[1] = (static_cast<double>(j) + (y + 0.5) / kStrata) / n;
            f.evaluate(x, v);
            inside += v[0];
          }
        const double mean = inside / (kStrata * kStrata);
        EXPECT_LE(b->mean_lower[q], mean + ref_error) << i << "," << j;
        EXPECT_GE(b->mean_upper[q], mean - ref_error) << i << "," << j;
        EXPECT_LE(b->mean_lower[q], b->value[q]);
        EXPECT_GE(b->mean_upper[q], b->value[q]);
      }
  // Deterministic whatever the thread count.
  TextureBuffers one(1, 1, 2);
  TextureSettings ts = settings(n, n, 1.0 / 32, 1);
  ts.sub_levels = 8;
  ts.sampler.acceptance = Acceptance::MeanBound;
  ts.sampler.cell_budget = 512;
  bake_texture(f, nullptr, ts, 0, one);
  EXPECT_EQ(one.value, fine.value);
  EXPECT_EQ(one.mean_lower, fine.mean_lower);
  EXPECT_EQ(one.mean_upper, fine.mean_upper);
}
