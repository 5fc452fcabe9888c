// Area bakes of real shaders: the paper's figure-3 claim as a test (AA's per-texel bound widths on
// wood beat IA's at the same maximum level), and thread-count independence with a real shader.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "../bench/bake/wood_figures.hpp"
#include "aa/aa.hpp"
#include "scene/world_surface.hpp"

using namespace bake;

TEST(WoodWidths, AffineBeatsIntervalAtTheSameMaximumLevel) {
  const BakeObject wood = bench::wood_on_plane();
  // A tolerance nothing meets: every texel refined to the finest level with both.
  const bench::WoodBake ia = bench::bake_wood(wood, sample::Arithmetic::Interval, 128, 1e-9, 0);
  const bench::WoodBake aa = bench::bake_wood(wood, sample::Arithmetic::Affine, 128, 1e-9, 0);
  EXPECT_EQ(ia.summary.sampler.levels.size(), aa.summary.sampler.levels.size());
  EXPECT_EQ(ia.summary.sampler.levels.back().evaluated, 128u * 128u);
  EXPECT_EQ(aa.summary.sampler.levels.back().evaluated, 128u * 128u);
  std::printf(
      "wood 128^2  <1/256  <3%%  5-10%%  >10%%\n  IA  %5.1f%% %5.1f%% %5.1f%% %5.1f%%\n  AA  %5.1f%% %5.1f%% %5.1f%% "
      "%5.1f%%\n",
      100 * ia.fractions.below1over256, 100 * ia.fractions.below3percent, 100 * ia.fractions.from5to10percent,
      100 * ia.fractions.above10percent, 100 * aa.fractions.below1over256, 100 * aa.fractions.below3percent,
      100 * aa.fractions.from5to10percent, 100 * aa.fractions.above10percent);
  EXPECT_GT(aa.fractions.below3percent, ia.fractions.below3percent);
  EXPECT_GE(aa.fractions.below1over256, ia.fractions.below1over256);
  EXPECT_LT(aa.fractions.above10percent, ia.fractions.above10percent);
  EXPECT_LT(aa.summary.mean_bound, ia.summary.mean_bound);
}

TEST(Threads, RealShaderBakeIsTheSameOnOneAndManyThreads) {
  // Wood on the teapot: regions joined across charts, gutters skipped, uneven refinement.
  const BakeObject wood = bench::object("teapot", "wood");
  EvaluatorSettings es;
  es.width = es.height = 24;
  const auto evaluator = make_area_evaluator(wood, sample::Arithmetic::Affine, es);
  const sample::ChartMask mask = chart_mask(*wood.surface, 24, 24);
  sample::TextureSettings ts;
  ts.width = ts.height = 24;
  ts.sampler.tolerance = {1.0 / 8, 1.0 / 8, 1.0 / 8, 1.0 / 8};
  sample::TextureBuffers one(1, 1, 4), many(1, 1, 4);
  ts.sampler.threads = 1;
  const auto a = sample::bake_texture(*evaluator, &mask, ts, 0, one);
  ts.sampler.threads = 4;
  ts.sampler.parallel_grain_cells = 4;
  const auto b = sample::bake_texture(*evaluator, &mask, ts, 0, many);
  EXPECT_EQ(a.sampler.area_samples, b.sampler.area_samples);
  EXPECT_GT(a.sampler.levels.size(), 3u);
  for (auto plane : {&sample::TextureBuffers::value, &sample::TextureBuffers::lower, &sample::TextureBuffers::upper,
                     &sample::TextureBuffers::mean_lower, &sample::TextureBuffers::mean_upper})
    EXPECT_EQ(std::memcmp((one.*plane).data(), (many.*plane).data(), (one.*plane).size() * sizeof(float)), 0);
}

// A shader that needs no derivatives must not pay for them: the world-space wrapper every scene
// object has passes the material's level on to the surface (the teapot's patch block then skips
// the derivative models), and its result is the wrapped surface's at that level.
TEST(WorldSurface, PassesTheMaterialsDerivativeLevelOn) {
  const BakeObject wood = bench::object("teapot", "wood");
  ASSERT_EQ(wood.material->derivatives(), surface::Derivatives::None);
  const auto* world = dynamic_cast<const WorldSurface*>(wood.surface.get());
  ASSERT_NE(world, nullptr);
  aa::AffineContext ctx(16);
  const surface::Rect r = wood.surface->piece_bounds(0);
  const aa::Affine s = ctx.input(0.5 * (r.s0 + r.s1), 0.01 * (r.s1 - r.s0), aa::Group::Surface);
  const aa::Affine t = ctx.input(0.5 * (r.t0 + r.t1), 0.01 * (r.t1 - r.t0), aa::Group::Surface);
  const surface::Geometry<aa::Affine> none = wood.surface->geometry(0, s, t, surface::Derivatives::None);
  const surface::Geometry<aa::Affine> all = wood.surface->geometry(0, s, t, surface::Derivatives::Normal);
  const surface::Geometry<aa::Affine> direct = world->object().geometry(0, s, t, surface::Derivatives::None);
  for (int k = 0; k < 3; ++k) {
    EXPECT_TRUE(none.P[k].du.is_exact_constant() && none.P[k].du.centre() == 0.0) << k;
    EXPECT_TRUE(none.N[k].dv.is_exact_constant() && none.N[k].dv.centre() == 0.0) << k;
    EXPECT_FALSE(all.N[k].du.is_exact_constant() && all.P[k].du.is_exact_constant()) << k;
    EXPECT_EQ(none.P[k].v.centre(), direct.P[k].v.centre()) << k;
    EXPECT_EQ(none.P[k].v.radius(), direct.P[k].v.radius()) << k;
    EXPECT_EQ(none.N[k].v.centre(), direct.N[k].v.centre()) << k;
  }
}

// Brushed's Ward lobe squares h . X / ax and h . Y / ay. Written as products, the interval of a
// square of a range around 0 reached below 0, so the exponent's range reached far above 0 and exp
// overflowed to +inf: on a teapot texel away from the apexes (103, 61 at 128^2, where the point
// values lie in [0.0100, 0.0141]) the interval range was [0.01, +inf] on every colour channel,
// down to pieces of 2^-16 of the texel, and the mean containment test could not bound its
// reference's error there. As squares the range is finite.
TEST(BrushedRanges, FiniteAwayFromTheApexes) {
  const BakeObject brushed = bench::object("teapot", "brushed");
  EvaluatorSettings es;
  es.width = es.height = 128;
  for (const auto arith : {sample::Arithmetic::Interval, sample::Arithmetic::Affine}) {
    const auto evaluator = make_area_evaluator(brushed, arith, es);
    const sample::Domain domain = sample::texture_domain(128, 128, 2, 0);
    for (std::int64_t q = 0; q < 16; ++q) {  // the texel's 4 x 4 quarter-side pieces
      sample::Region r;
      r.lo = {(103 << 2) + q % 4, (61 << 2) + q / 4};
      r.hi = {r.lo[0] + 1, r.lo[1] + 1};
      sample::AreaSample s;
      evaluator->evaluate(domain, r, s);
      ASSERT_FALSE(s.empty || s.split_first);
      for (std::size_t c = 0; c < 3; ++c)
        EXPECT_TRUE(std::isfinite(s.channel[c].upper))
            << sample::arithmetic_name(arith) << " piece " << q << " channel " << c;
    }
  }
}
