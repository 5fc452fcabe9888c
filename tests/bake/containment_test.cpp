// Must show 2: the guarantee. Every shader is baked on the teapot (32 patch charts with gutters,
// regions joined across charts) with AA and with IA at a loose tolerance, so that many texels are
// reconstructed from regions larger than themselves. For random texels in the charts, 1024
// stratified point samples inside the texel's area (those on the surface) must all lie within the
// baked lower and upper bound: zero escapes. A subset is repeated with 200-bit MPFR point samples.
#include <gtest/gtest.h>

#include "bench_objects.hpp"
#include "chart_coverage.hpp"
#include "mpfr_shading.hpp"
#include "sample/point_sampling.hpp"
#include "sample/texture_bake.hpp"
#include "shader_evaluator.hpp"
#include "shaders/registry.hpp"

using namespace bake;
using namespace bake::testing;

namespace {

constexpr std::int64_t kRes = 32;

struct Tally {
  long points = 0, escapes = 0, mpfrPoints = 0, mpfrEscapes = 0;
  std::vector<std::string> examples;
};

void checkShader(const std::string& shader, sample::Arithmetic arith, Tally& tally) {
  const SceneObject object = objectOn("teapot", shader);
  EvaluatorSettings es;
  es.width = es.height = kRes;
  const auto evaluator = makeAreaEvaluator(object, arith, es);
  const sample::ChartMask mask = chartMask(*object.surface, kRes, kRes);
  sample::TextureSettings ts;
  ts.width = ts.height = kRes;
  ts.dilate = 0;
  ts.sampler.tolerance = {1.0 / 16, 1.0 / 16, 1.0 / 16, 1.0 / 16};
  sample::TextureBuffers b(1, 1, 4);
  bakeTexture(*evaluator, &mask, ts, 0, b);
  const double ds = 1.0 / kRes, dt = 1.0 / kRes;
  const ShaderPointFunction point(object, ds, dt);
  // 12 random baked texels, and the 4 texels of the coarsest leaves (reconstructed from the
  // largest regions), in a fixed pseudo-random order.
  std::vector<std::int64_t> texels;
  std::int64_t coarsest = -1;
  int coarsestDepth = 1 << 20;
  for (std::uint64_t k = 0; texels.size() < 12 && k < 100000; ++k) {
    const auto q = static_cast<std::int64_t>(sample::mixBits(k + std::hash<std::string>{}(shader)) % (kRes * kRes));
    if (b.state[static_cast<std::size_t>(q)] == sample::TexelState::Baked) texels.push_back(q);
  }
  for (std::int64_t q = 0; q < kRes * kRes; ++q)
    if (b.state[static_cast<std::size_t>(q)] == sample::TexelState::Baked && b.depth[static_cast<std::size_t>(q)] < coarsestDepth) {
      coarsestDepth = b.depth[static_cast<std::size_t>(q)];
      coarsest = q;
    }
  for (std::int64_t d = 0; d < 4 && coarsest >= 0; ++d) texels.push_back(std::min(kRes * kRes - 1, coarsest + d));
  std::array<double, sample::kMaxAxes> x{};
  std::array<double, sample::kMaxChannels> v{};
  int mpfrLeft = 48;
  for (const std::int64_t q : texels) {
    if (b.state[static_cast<std::size_t>(q)] != sample::TexelState::Baked) continue;
    const std::int64_t i = q % kRes, j = q / kRes;
    for (int k = 0; k < 1024; ++k) {
      const auto p = sample::stratifiedPoint(k, sample::Strata{32, 32}, static_cast<std::uint64_t>(q) * 7919u);
      x[0] = (static_cast<double>(i) + p[0]) / kRes;
      x[1] = (static_cast<double>(j) + p[1]) / kRes;
      if (!point.evaluate(x, v)) continue;  // off the surface (a gutter)
      for (int c = 0; c < 4; ++c) {
        const float lo = b.lower[4 * static_cast<std::size_t>(q) + c], hi = b.upper[4 * static_cast<std::size_t>(q) + c];
        ++tally.points;
        if (!(v[c] >= lo && v[c] <= hi)) {
          ++tally.escapes;
          if (tally.examples.size() < 10)
            tally.examples.push_back(shader + "/" + sample::arithmeticName(arith) + " texel " + std::to_string(i) + "," +
                                     std::to_string(j) + " channel " + std::to_string(c) + ": " + std::to_string(v[c]) +
                                     " not in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
        }
      }
      if (k % 97 == 0 && mpfrLeft > 0) {  // the MPFR subset
        --mpfrLeft;
        const auto piece = object.surface->piece_at(x[0], x[1]);
        const std::array<Mp, 4> m = shadeObjectMp(object, *piece, x[0], x[1], ds, dt);
        for (int c = 0; c < 4; ++c) {
          ++tally.mpfrPoints;
          if (!(m[static_cast<std::size_t>(c)] >= Mp(b.lower[4 * static_cast<std::size_t>(q) + c]) &&
                m[static_cast<std::size_t>(c)] <= Mp(b.upper[4 * static_cast<std::size_t>(q) + c])))
            ++tally.mpfrEscapes;
        }
      }
    }
  }
}

}  // namespace

TEST(Guarantee, PointSamplesOfEveryShaderLieWithinTheBakedBounds) {
  for (const sample::Arithmetic arith : {sample::Arithmetic::Affine, sample::Arithmetic::Interval}) {
    for (const auto& info : shaders::all_shaders()) {
      Tally t;
      checkShader(info.name, arith, t);
      std::printf("%-8s %s: %ld point samples (%ld MPFR), %ld escapes\n", info.name.c_str(), sample::arithmeticName(arith),
                  t.points, t.mpfrPoints, t.escapes + t.mpfrEscapes);
      EXPECT_GT(t.points, 16L * 1024 * 4 / 2) << info.name;  // most samples land on the surface
      EXPECT_GE(t.mpfrPoints, 4L * 24);
      EXPECT_EQ(t.escapes, 0) << info.name << " " << sample::arithmeticName(arith) << ": "
                              << (t.examples.empty() ? "" : t.examples.front());
      EXPECT_EQ(t.mpfrEscapes, 0) << info.name << " " << sample::arithmeticName(arith) << " (MPFR)";
    }
  }
}
