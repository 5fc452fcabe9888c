// The stress checks (texel_checks.hpp) on ordinary bakes, in the default run: texels on a chart's
// edge, where sub-texel pieces miss the object, are means over the part found (once they were sums
// over it, darker and more transparent than every piece: alpha 0.75 where the shader gives 1),
// and a value beyond float's range saturates instead of turning into an infinite texel.
#include <gtest/gtest.h>

#include <limits>

#include "../bench/bake/bench_common.hpp"
#include "scene/chart_coverage.hpp"
#include "scene/shader_evaluator.hpp"
#include "texel_checks.hpp"

namespace bake {
namespace {

sample::TextureBuffers bake16(const BakeObject& object, sample::Arithmetic arith, int sub_levels) {
  EvaluatorSettings es;
  es.width = es.height = 16;
  es.spp = 4;
  const auto evaluator = make_area_evaluator(object, arith, es);
  const sample::ChartMask mask = chart_mask(*object.surface, 16, 16);
  sample::TextureSettings ts;
  ts.width = ts.height = 16;
  ts.sub_levels = sub_levels;
  ts.dilate = 2;
  ts.sampler.tolerance = {1.0 / 64, 1.0 / 64, 1.0 / 64, 1.0 / 64};
  ts.sampler.threads = 1;
  sample::TextureBuffers buffers(1, 1, 4);
  const sample::TextureSummary s = sample::bake_texture(*evaluator, &mask, ts, 0, buffers, nullptr);
  EXPECT_TRUE(shadebake::stress::texels_sound(buffers, s.sampler.flags));
  return buffers;
}

TEST(ChartEdges, OpaqueMaterialGivesAlphaOneOnEveryBakedTexel) {
  // The teapot's charts have edges inside texels at 16 x 16; matte with Os = 1 is opaque everywhere.
  const BakeObject object = bench::object("teapot", "matte");
  for (const auto arith : {sample::Arithmetic::Affine, sample::Arithmetic::Interval}) {
    SCOPED_TRACE(sample::arithmetic_name(arith));
    const sample::TextureBuffers b = bake16(object, arith, 2);
    int baked = 0;
    for (std::size_t k = 0; k < b.state.size(); ++k) {
      if (b.state[k] != sample::TexelState::Baked) continue;
      ++baked;
      ASSERT_EQ(b.value[4 * k + 3], 1.0f) << "texel " << k;
      ASSERT_LE(b.mean_lower[4 * k + 3], 1.0f) << "texel " << k;
      ASSERT_GE(b.mean_upper[4 * k + 3], 1.0f) << "texel " << k;
    }
    EXPECT_GT(baked, 50);
  }
}

TEST(ChartEdges, FloatValueSaturates) {
  EXPECT_EQ(sample::float_value(1e300), std::numeric_limits<float>::max());
  EXPECT_EQ(sample::float_value(-1e300), -std::numeric_limits<float>::max());
  EXPECT_EQ(sample::float_value(0.5), 0.5f);
}

}  // namespace
}  // namespace bake
