// The guarantee on the box-filtered value: every baked texel's [mean_lower, mean_upper] holds the
// mean of the shader over the texel's area on the charts. The reference is the mean of 1024
// stratified point samples over that area (samples off the charts are dropped), computed twice
// with independent jitter; its own error is estimated as 3 times the two references' difference
// (plus float rounding of the stored bounds), and a texel fails when the reference lies farther
// outside its bounds than that. Texels that a chart's edge crosses (gutters, mesh triangles) are
// where a mean over the whole texel and the mean over its chart area differ; every such texel of
// a sample is tested, with interior ones beside them. Nine shaders on the teapot (Bezier charts
// with gutters), sphere, plane and a glTF mesh (the teapot's tessellation), at 32 x 32 (128 x 128
// in the stress label), baked as `bake texture` bakes (the tolerance on each texel's value,
// refined below the texel within its budget) at two tolerances, and with the older acceptance
// (the tolerance on the range, whole texels and one sub-texel level).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "bench_objects.hpp"
#include "chart_coverage.hpp"
#include "io/scene.hpp"
#include "sample/point_sampling.hpp"
#include "sample/texture_bake.hpp"
#include "scene_object.hpp"
#include "shader_evaluator.hpp"
#include "shaders/registry.hpp"
#include "surface/gltf_io.hpp"
#include "test_folder.hpp"

using namespace bake;

namespace {

// The default run bakes 32 x 32; the stress variant (bake_mean_containment_stress) 128 x 128.
#ifndef MEAN_CONTAINMENT_RES
#define MEAN_CONTAINMENT_RES 32
#endif
constexpr std::int64_t kRes = MEAN_CONTAINMENT_RES;
#ifdef SHADEBAKE_SANITIZE
// Sanitizer builds (about 30 times slower): at most 16 area samples per texel below it; the bounds
// must hold whatever the budget.
constexpr int kTexelBudget = 16;
#else
constexpr int kTexelBudget = sample::kDefaultTexelBudget;
#endif

struct Result {
  long texels = 0, edgeTexels = 0, failures = 0;
  // The closest the reference comes to a bound, over channels whose bounds are not a point
  // (negative: outside by that much, allowed up to the reference error).
  double closest = 1e300;
  double largestReferenceError = 0;
  std::string example;
};

// Mean of 32 x 32 stratified samples over the texel's part on the charts; NaN when none lands.
std::array<double, 4> referenceMean(const ShaderPointFunction& f, std::int64_t i, std::int64_t j, std::uint64_t seed) {
  std::array<double, 4> sum{};
  long n = 0;
  std::array<double, sample::kMaxAxes> x{};
  std::array<double, sample::kMaxChannels> v{};
  for (int k = 0; k < 1024; ++k) {
    const auto p = sample::stratifiedPoint(k, sample::Strata{32, 32}, seed);
    x[0] = (static_cast<double>(i) + p[0]) / kRes;
    x[1] = (static_cast<double>(j) + p[1]) / kRes;
    if (!f.evaluate(x, v)) continue;
    for (int c = 0; c < 4; ++c) sum[static_cast<std::size_t>(c)] += v[static_cast<std::size_t>(c)];
    ++n;
  }
  for (double& s : sum) s = n > 0 ? s / static_cast<double>(n) : std::nan("");
  return sum;
}

// How a check bakes: as `bake texture` does (MeanBound, its sub-levels and budget) at a tolerance,
// or with the range acceptance at a number of sub-levels.
struct Mode {
  bool meanTarget = true;
  double tolerance = 1.0 / 64;
  int subLevels = sample::kDefaultSubLevels;
};

// clip = false bakes with every covered texel counted as wholly on its chart (the control).
Result check(const SceneObject& object, const std::string& label, const Mode& mode, bool clip = true) {
  EvaluatorSettings es;
  es.width = es.height = kRes;
  const auto evaluator = makeAreaEvaluator(object, sample::Arithmetic::Affine, es);
  const sample::ChartMask clipped = chartMask(*object.surface, kRes, kRes);
  std::vector<std::uint8_t> covered(static_cast<std::size_t>(kRes * kRes));
  for (std::int64_t q = 0; q < kRes * kRes; ++q) covered[static_cast<std::size_t>(q)] = clipped.covered(q % kRes, q / kRes);
  const sample::ChartMask mask = clip ? clipped : sample::ChartMask::fromTexels(kRes, kRes, covered);
  sample::TextureSettings ts;
  ts.width = ts.height = kRes;
  ts.dilate = 0;
  ts.subLevels = mode.subLevels;
  ts.sampler.tolerance = {mode.tolerance, mode.tolerance, mode.tolerance, mode.tolerance};
  if (mode.meanTarget) {
    ts.sampler.acceptance = sample::Acceptance::MeanBound;
    ts.sampler.cellBudget = kTexelBudget;
  }
  sample::TextureBuffers b(1, 1, 4);
  sample::bakeTexture(*evaluator, &mask, ts, 0, b);
  const ShaderPointFunction point(object, 1.0 / kRes, 1.0 / kRes);
  // Up to 64 edge texels and 24 interior ones, spread by a fixed hash.
  std::vector<std::int64_t> edge, interior;
  for (std::int64_t q = 0; q < kRes * kRes; ++q) {
    if (b.state[static_cast<std::size_t>(q)] != sample::TexelState::Baked) continue;
    (clipped.onChartEdge(q % kRes, q / kRes) ? edge : interior).push_back(q);
  }
  auto spread = [](std::vector<std::int64_t>& v, std::size_t n) {
    std::sort(v.begin(), v.end(), [](std::int64_t a, std::int64_t c) {
      return sample::mixBits(static_cast<std::uint64_t>(a)) < sample::mixBits(static_cast<std::uint64_t>(c));
    });
    if (v.size() > n) v.resize(n);
  };
  spread(edge, 64);
  spread(interior, 24);
  Result r;
  for (const auto* list : {&edge, &interior})
    for (const std::int64_t q : *list) {
      const std::int64_t i = q % kRes, j = q / kRes;
      const auto a = referenceMean(point, i, j, static_cast<std::uint64_t>(q) * 7919u);
      const auto c2 = referenceMean(point, i, j, static_cast<std::uint64_t>(q) * 7919u + 104729u);
      if (std::isnan(a[0]) || std::isnan(c2[0])) continue;  // the samples missed a sliver of chart
      ++r.texels;
      r.edgeTexels += list == &edge;
      for (int c = 0; c < 4; ++c) {
        const std::size_t k = 4 * static_cast<std::size_t>(q) + static_cast<std::size_t>(c);
        const double lo = b.meanLower[k], hi = b.meanUpper[k];
        const double refError = 3.0 * std::abs(a[static_cast<std::size_t>(c)] - c2[static_cast<std::size_t>(c)]);
        const double allowance = refError + 1e-6 * (1.0 + std::abs(a[static_cast<std::size_t>(c)]));
        r.largestReferenceError = std::max(r.largestReferenceError, refError);
        const double ref = 0.5 * (a[static_cast<std::size_t>(c)] + c2[static_cast<std::size_t>(c)]);
        const double outside = std::max(lo - ref, ref - hi);
        if (hi - lo > 1e-9) r.closest = std::min(r.closest, -outside);
        if (outside > allowance) {
          ++r.failures;
          if (r.example.empty())
            r.example = label + " texel " + std::to_string(i) + "," + std::to_string(j) + " channel " + std::to_string(c) +
                        (list == &edge ? " (chart edge)" : "") + ": reference " + std::to_string(ref) + " (error " +
                        std::to_string(refError) + ") not in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
        }
      }
    }
  return r;
}

// A glTF model: the teapot's tessellation (UV triangles with the atlas's gutters), written here.
SceneObject gltfObject(const std::string& shader) {
  const std::filesystem::path file = test_support::test_folder("mesh-" + shader) / "teapot.gltf";
  const SceneObject teapot = bake::testing::objectOn("teapot", shader);
  surface::write_gltf(teapot.surface->tessellate(4), file.string());
  io::Scene scene;
  scene.name = "mean";
  scene.camera = io::defaultCamera();
  scene.lights = io::defaultLights();
  io::Model m;
  m.name = "mesh";
  m.gltf = file;
  m.where = "test";
  m.material.shader = shader;
  m.material.name = shader;
  m.material.where = "test";
  return makeSceneObject(scene, m);
}

}  // namespace

TEST(Guarantee, MeanBoundsHoldTheMeanOverTheTexelsChartArea) {
  long texels = 0, edgeTexels = 0;
  int shaderIndex = 0;
  // The command's acceptance at the demo's tolerance and at the default one, and the range
  // acceptance on whole texels and with one sub-texel level (other code paths of the sink).
  const Mode modes[] = {{true, 1.0 / 64}, {true, 1.0 / 256}, {false, 1.0 / 16, 0}, {false, 1.0 / 16, 1}};
  for (const auto& info : shaders::all_shaders()) {
    const Mode& mode = modes[shaderIndex++ % 4];
    for (const std::string surfaceName : {"teapot", "sphere", "plane", "gltf"}) {
      const SceneObject object = surfaceName == "gltf" ? gltfObject(info.name) : bake::testing::objectOn(surfaceName, info.name);
      const Result r = check(object, surfaceName + "/" + info.name, mode);
      std::printf("%-7s %-8s %s tol %.4g sub %d: %ld texels (%ld on chart edges), %ld outside; closest to a bound %+.3g, "
                  "reference error up to %.3g\n",
                  surfaceName.c_str(), info.name.c_str(), mode.meanTarget ? "mean " : "range", mode.tolerance,
                  mode.subLevels, r.texels, r.edgeTexels, r.failures, r.closest, r.largestReferenceError);
      EXPECT_EQ(r.failures, 0) << r.example;
      EXPECT_GT(r.texels, 16) << surfaceName << "/" << info.name;
      texels += r.texels;
      edgeTexels += r.edgeTexels;
    }
  }
  // The chart edges are there to be tested: the teapot's gutters and the mesh's triangles.
  EXPECT_GT(edgeTexels, 9 * 64);
  std::printf("%ld texels, %ld on chart edges\n", texels, edgeTexels);
}

// The control: the same check on a bake that treats every covered texel as wholly on its chart
// (the mean taken over the whole texel, the patch extrapolated into the gutter) finds texels whose
// bounds miss the chart-area mean, so the check can fail and the clipping is what passes it.
TEST(Guarantee, WithoutClippingToTheChartsTheMeanBoundsMissOnChartEdges) {
  long failures = 0;
  for (const std::string shader : {"wood", "marble", "plastic", "matte"}) {
    const Result r = check(bake::testing::objectOn("teapot", shader), "teapot/" + shader, Mode{false, 1.0 / 16, 1}, /*clip=*/false);
    std::printf("unclipped teapot %-8s: %ld of %ld texel channels outside, closest to a bound %+.3g\n", shader.c_str(),
                r.failures, r.texels, r.closest);
    failures += r.failures;
  }
  EXPECT_GT(failures, 0);
}

#if MEAN_CONTAINMENT_RES >= 128
// Stress label only: the teapot with wood and marble at 128 x 128, baked as `bake texture` bakes by
// default (tolerance 1/256 on each texel's value); the worst margin is printed.
TEST(Guarantee, TeapotWoodAndMarbleAtTheDefaultTolerance) {
  for (const std::string shader : {"wood", "marble"}) {
    const Result r = check(bake::testing::objectOn("teapot", shader), "teapot/" + shader, Mode{true, 1.0 / 256});
    std::printf("teapot %-7s at %lld^2, tolerance 1/256: %ld texels (%ld on chart edges), %ld outside; worst margin "
                "%+.3g (reference error up to %.3g)\n",
                shader.c_str(), static_cast<long long>(kRes), r.texels, r.edgeTexels, r.failures, r.closest,
                r.largestReferenceError);
    EXPECT_EQ(r.failures, 0) << r.example;
  }
}
#endif
