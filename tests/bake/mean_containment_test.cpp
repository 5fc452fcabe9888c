// The guarantee on the box-filtered value: every baked texel's [mean_lower, mean_upper] holds the
// mean of the shader over the texel's area on the charts. Every baked texel is checked
// (a spread eighth of them in sanitizer builds).
//
// The reference is the mean of 1024 stratified point samples (32 x 32) over that area; in a texel
// that a chart's edge crosses each stratum is weighted with its area on the charts and sampled
// there. Where it lies inside the baked bounds the texel passes. Where it lies outside, its own
// error is bounded before the texel is judged: the true mean is the chart-area-weighted mean of
// the means of the texel's pieces, each piece's mean lies in its interval-arithmetic range (not
// the affine arithmetic under test), so the true mean lies in [sum a_k lo_k, sum a_k hi_k] /
// sum a_k (the enclosure, tightened by halving its widest pieces); the texel fails when that
// misses the baked bounds or stays unbounded. The largest bound on the reference's error is
// printed.
//
// Texels that a chart's edge crosses (gutters, mesh triangles) are where a mean over the whole
// texel and the mean over its chart area differ. Nine shaders on the teapot (Bezier charts with
// gutters), sphere, plane and a glTF mesh (the teapot's tessellation), at 32 x 32 (128 x 128 in
// the stress label), baked as `bake texture` bakes (the tolerance on each texel's value, refined
// below the texel within its budget) at two tolerances, and with the older acceptance (the
// tolerance on the range, whole texels and one sub-texel level).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <optional>

#include "bench_objects.hpp"
#include "scene/chart_coverage.hpp"
#include "io/scene.hpp"
#include "sample/point_sampling.hpp"
#include "sample/texture_bake.hpp"
#include "scene/bake_object.hpp"
#include "scene/shader_evaluator.hpp"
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
// Sanitizer builds (about 30 times slower): at most 16 area samples per texel below it (the bounds
// must hold whatever the budget), and every 8th baked texel checked (edge and interior alike).
constexpr int kTexelBudget = 16;
constexpr std::uint64_t kTexelStride = 8;
#else
constexpr std::uint64_t kTexelStride = 1;
constexpr int kTexelBudget = sample::kDefaultTexelBudget;
#endif

struct Result {
  long texels = 0, edge_texels = 0, failures = 0;
  // Texel channels whose point reference fell outside the baked bounds (their reference error was
  // then bounded), and the largest such bound.
  long reference_outside = 0;
  double largest_reference_error = 0;
  int enclosure_pieces = 0;  // the most pieces one enclosure took
  // The closest the reference comes to a bound, over channels whose bounds are not a point
  // (negative: the point reference lies outside by that much, and its bounded error covers it).
  double closest = 1e300;
  std::string example;
};

constexpr int kStrataLevels = 5;  // 32 x 32 strata per texel
constexpr int kStrataSide = 1 << kStrataLevels;

// Mean of 32 x 32 stratified samples over the texel's part on the charts; NaN when none lands. In
// a texel that a chart's edge crosses, each stratum is weighted with its area on the charts and its
// sample is drawn on that part (the jitter is redrawn, up to 64 times, until it lands on a chart),
// so that strata half off the chart neither count whole nor pull their sample towards the edge.
std::array<double, 4> reference_mean(const ShaderPointFunction& f, const sample::ChartMask& mask, std::int64_t i,
                                     std::int64_t j, std::uint64_t seed) {
  const bool edge = mask.on_chart_edge(i, j);
  std::array<double, 4> sum{};
  double weights = 0;
  std::array<double, sample::kMaxAxes> x{};
  std::array<double, sample::kMaxChannels> v{};
  const double side = 1.0 / static_cast<double>(kRes * kStrataSide);
  for (int k = 0; k < kStrataSide * kStrataSide; ++k) {
    double w = 1.0;
    if (edge) {
      const double s0 = static_cast<double>(i * kStrataSide + k % kStrataSide) * side;
      const double t0 = static_cast<double>(j * kStrataSide + k / kStrataSide) * side;
      w = mask.area()->moments(s0, t0, s0 + side, t0 + side).area;
      if (!(w > 0)) continue;
    }
    bool landed = false;
    for (int attempt = 0; attempt < (edge ? 64 : 1) && !landed; ++attempt) {
      const auto p = sample::stratified_point(k, sample::Strata{kStrataSide, kStrataSide},
                                              seed + static_cast<std::uint64_t>(attempt) * 0x9E3779B97F4A7C15ull);
      x[0] = (static_cast<double>(i) + p[0]) / kRes;
      x[1] = (static_cast<double>(j) + p[1]) / kRes;
      landed = f.evaluate(x, v);
    }
    if (!landed) continue;
    for (int c = 0; c < 4; ++c) sum[static_cast<std::size_t>(c)] += w * v[static_cast<std::size_t>(c)];
    weights += w;
  }
  for (double& s : sum) s = weights > 0 ? s / weights : std::nan("");
  return sum;
}

// A guaranteed enclosure of the texel's mean over its chart area: the interval range of each
// piece of the texel weighted with the piece's area on the charts (1 inside a texel that no chart
// edge crosses). It starts from the 32 x 32 strata and halves the piece that adds most to its width
// until the width is within kEnclosureWidth, it misses [lower, upper] on a channel (a failure
// whatever the pieces not yet halved), or kEnclosureBudget pieces were evaluated (checked after each
// batch of 64 halvings, so one enclosure may take up to 256 more).
constexpr double kEnclosureWidth = 1.0 / 512;
constexpr int kEnclosureBudget = 8192;
constexpr int kEnclosureLevels = 16;  // the finest piece: 2^-16 of a texel's side

using Channels = std::array<double, 4>;
struct Enclosure {
  Channels lower{}, upper{};
  int pieces = 0;
};
Enclosure mean_enclosure(const sample::AreaEvaluator& interval, const sample::ChartMask& mask, std::int64_t i,
                         std::int64_t j, const Channels& baked_lower, const Channels& baked_upper) {
  const sample::Domain domain = sample::texture_domain(kRes, kRes, kEnclosureLevels, 0);
  const bool edge = mask.on_chart_edge(i, j);
  const double unit_side = 1.0 / static_cast<double>(kRes << kEnclosureLevels);
  struct Piece {
    sample::Region region;
    double weight = 0;  // its area on the charts, in units of the texel's area
    Channels lo{}, hi{};
    double width() const {
      double w = 0;
      for (int c = 0; c < 4; ++c) w = std::max(w, hi[static_cast<std::size_t>(c)] - lo[static_cast<std::size_t>(c)]);
      return weight * w;
    }
    bool operator<(const Piece& o) const { return width() < o.width(); }
  };
  Enclosure e;
  // Evaluates a piece; false when it lies off the charts.
  auto evaluate = [&](const sample::Region& r, Piece& p) {
    const double side = static_cast<double>(r.hi[0] - r.lo[0]) * unit_side;
    const double texel_area = 1.0 / static_cast<double>(std::int64_t{1} << (2 * kEnclosureLevels));
    const double relative = static_cast<double>((r.hi[0] - r.lo[0]) * (r.hi[1] - r.lo[1])) * texel_area;
    p.region = r;
    p.weight = relative;
    if (edge) {
      const double s0 = static_cast<double>(r.lo[0]) * unit_side, t0 = static_cast<double>(r.lo[1]) * unit_side;
      p.weight *= mask.area()->moments(s0, t0, s0 + side, t0 + side).area;
      if (!(p.weight > 0)) return false;
    }
    sample::AreaSample s;
    interval.evaluate(domain, r, s);
    ++e.pieces;
    // No range (a piece over more surface pieces than the evaluator joins, or none found on a
    // chart sliver): unbounded, so it is the first to be halved.
    const bool none = s.empty || s.split_first;
    for (int c = 0; c < 4; ++c) {
      p.lo[static_cast<std::size_t>(c)] = none ? -HUGE_VAL : s.channel[static_cast<std::size_t>(c)].lower;
      p.hi[static_cast<std::size_t>(c)] = none ? HUGE_VAL : s.channel[static_cast<std::size_t>(c)].upper;
    }
    return true;
  };
  std::vector<Piece> heap, finest;  // finest: pieces that cannot be halved any more
  const std::int64_t strata = std::int64_t{1} << (kEnclosureLevels - kStrataLevels);
  for (std::int64_t b = 0; b < kStrataSide; ++b)
    for (std::int64_t a = 0; a < kStrataSide; ++a) {
      sample::Region r;
      r.lo[0] = (i << kEnclosureLevels) + a * strata;
      r.lo[1] = (j << kEnclosureLevels) + b * strata;
      r.hi[0] = r.lo[0] + strata;
      r.hi[1] = r.lo[1] + strata;
      Piece p;
      if (evaluate(r, p)) heap.push_back(p);
    }
  // The enclosure from the pieces, summed afresh (no running sums to drift).
  auto enclose = [&] {
    Channels lo{}, hi{};
    double area = 0;
    for (const auto* pieces : {&heap, &finest})
      for (const Piece& p : *pieces) {
        area += p.weight;
        for (std::size_t c = 0; c < 4; ++c) lo[c] += p.weight * p.lo[c], hi[c] += p.weight * p.hi[c];
      }
    for (std::size_t c = 0; c < 4; ++c) {
      // The sums and the division round: widen by a relative 1e-12 (far above 10^4 roundings).
      const double l = lo[c] / area, u = hi[c] / area;
      e.lower[c] = area > 0 && std::isfinite(l) ? l - 1e-12 * (1.0 + std::abs(l)) : -HUGE_VAL;
      e.upper[c] = area > 0 && std::isfinite(u) ? u + 1e-12 * (1.0 + std::abs(u)) : HUGE_VAL;
    }
  };
  auto settled = [&] {
    double width = 0;
    for (std::size_t c = 0; c < 4; ++c) {
      if (e.lower[c] > baked_upper[c] || e.upper[c] < baked_lower[c]) return true;  // a failure
      width = std::max(width, e.upper[c] - e.lower[c]);
    }
    return width <= kEnclosureWidth;
  };
  std::make_heap(heap.begin(), heap.end());
  enclose();
  while (!settled() && e.pieces < kEnclosureBudget && !heap.empty()) {
    // Halve the widest pieces, a batch at a time (the sums are redone after each batch).
    for (int k = 0; k < 64 && !heap.empty(); ++k) {
      std::pop_heap(heap.begin(), heap.end());
      const Piece p = heap.back();
      heap.pop_back();
      if (p.region.hi[0] - p.region.lo[0] < 2) {  // finest: it stays as it is
        finest.push_back(p);
        continue;
      }
      const std::int64_t h = (p.region.hi[0] - p.region.lo[0]) / 2;
      for (int q = 0; q < 4; ++q) {
        sample::Region r = p.region;
        r.lo[0] += (q & 1) * h;
        r.lo[1] += (q >> 1) * h;
        r.hi[0] = r.lo[0] + h;
        r.hi[1] = r.lo[1] + h;
        Piece child;
        if (evaluate(r, child)) {
          heap.push_back(child);
          std::push_heap(heap.begin(), heap.end());
        }
      }
    }
    enclose();
  }
  return e;
}

// How a check bakes: as `bake texture` does (MeanBound, its sub-levels and budget) at a tolerance,
// or with the range acceptance at a number of sub-levels.
struct Mode {
  bool mean_target = true;
  double tolerance = 1.0 / 64;
  int sub_levels = sample::kDefaultSubLevels;
};

// clip = false bakes with every covered texel counted as wholly on its chart (the control).
// Checks every stride-th baked texel (spread by a hash).
Result check(const BakeObject& object, const std::string& label, const Mode& mode, bool clip = true,
             std::uint64_t stride = kTexelStride) {
  EvaluatorSettings es;
  es.width = es.height = kRes;
  const auto evaluator = make_area_evaluator(object, sample::Arithmetic::Affine, es);
  const auto interval = make_area_evaluator(object, sample::Arithmetic::Interval, es);
  const sample::ChartMask clipped = chart_mask(*object.surface, kRes, kRes);
  std::vector<std::uint8_t> covered(static_cast<std::size_t>(kRes * kRes));
  for (std::int64_t q = 0; q < kRes * kRes; ++q)
    covered[static_cast<std::size_t>(q)] = clipped.covered(q % kRes, q / kRes);
  const sample::ChartMask mask = clip ? clipped : sample::ChartMask::from_texels(kRes, kRes, covered);
  sample::TextureSettings ts;
  ts.width = ts.height = kRes;
  ts.dilate = 0;
  ts.sub_levels = mode.sub_levels;
  ts.sampler.tolerance = {mode.tolerance, mode.tolerance, mode.tolerance, mode.tolerance};
  if (mode.mean_target) {
    ts.sampler.acceptance = sample::Acceptance::MeanBound;
    ts.sampler.cell_budget = kTexelBudget;
  }
  sample::TextureBuffers b(1, 1, 4);
  sample::bake_texture(*evaluator, &mask, ts, 0, b);
  const ShaderPointFunction point(object, 1.0 / kRes, 1.0 / kRes);
  Result r;
  for (std::int64_t q = 0; q < kRes * kRes; ++q) {
    if (b.state[static_cast<std::size_t>(q)] != sample::TexelState::Baked ||
        sample::mix_bits(static_cast<std::uint64_t>(q)) % stride != 0)
      continue;
    const std::int64_t i = q % kRes, j = q / kRes;
    const bool edge = clipped.on_chart_edge(i, j);
    ++r.texels;
    r.edge_texels += edge;
    const auto ref = reference_mean(point, clipped, i, j, static_cast<std::uint64_t>(q) * 7919u);
    std::optional<Enclosure> enclosure;  // computed where the point reference is not enough
    for (int c = 0; c < 4; ++c) {
      const std::size_t k = 4 * static_cast<std::size_t>(q) + static_cast<std::size_t>(c);
      const std::size_t ck = static_cast<std::size_t>(c);
      const double lo = b.mean_lower[k], hi = b.mean_upper[k];
      // NaN when no sample landed on a sliver of chart: only the enclosure can judge it.
      const double outside = std::isnan(ref[ck]) ? HUGE_VAL : std::max(lo - ref[ck], ref[ck] - hi);
      if (hi - lo > 1e-9 && !std::isnan(ref[ck])) r.closest = std::min(r.closest, -outside);
      if (outside <= 0) continue;
      ++r.reference_outside;
      if (!enclosure) {
        Channels bl{}, bu{};
        for (std::size_t d = 0; d < 4; ++d) {
          bl[d] = b.mean_lower[4 * static_cast<std::size_t>(q) + d];
          bu[d] = b.mean_upper[4 * static_cast<std::size_t>(q) + d];
        }
        enclosure = mean_enclosure(*interval, clipped, i, j, bl, bu);
        r.enclosure_pieces = std::max(r.enclosure_pieces, enclosure->pieces);
      }
      const double el = enclosure->lower[ck], eu = enclosure->upper[ck];
      if (!std::isnan(ref[ck]))
        r.largest_reference_error = std::max(r.largest_reference_error, std::max(ref[ck] - el, eu - ref[ck]));
      // An enclosure that stayed unbounded (pieces with no range down to the finest level) bounds
      // nothing: the point reference outside the baked bounds then stands, a failure.
      if (!std::isfinite(el) || !std::isfinite(eu) || el > hi || eu < lo) {
        ++r.failures;
        if (r.example.empty())
          r.example = label + " texel " + std::to_string(i) + "," + std::to_string(j) + " channel " +
                      std::to_string(c) + (edge ? " (chart edge)" : "") + ": the mean lies in [" + std::to_string(el) +
                      ", " + std::to_string(eu) + "] (point reference " + std::to_string(ref[ck]) + "), not in [" +
                      std::to_string(lo) + ", " + std::to_string(hi) + "]";
      }
    }
  }
  return r;
}

// A glTF model: the teapot's tessellation (UV triangles with the atlas's gutters), written here.
BakeObject gltf_object(const std::string& shader) {
  const std::filesystem::path file = test_support::test_folder("mesh-" + shader) / "teapot.gltf";
  const BakeObject teapot = bake::testing::object_on("teapot", shader);
  surface::write_gltf(teapot.surface->tessellate(4), file.string());
  io::Scene scene;
  scene.name = "mean";
  scene.camera = io::default_camera();
  scene.lights = io::default_lights();
  io::Model m;
  m.name = "mesh";
  m.gltf = file;
  m.where = "test";
  m.material.shader = shader;
  m.material.name = shader;
  m.material.where = "test";
  return make_bake_object(scene, m);
}

}  // namespace

TEST(Guarantee, MeanBoundsHoldTheMeanOverTheTexelsChartArea) {
  long texels = 0, edge_texels = 0;
  int shader_index = 0;
  // The command's acceptance at the demo's tolerance and at the default one, and the range
  // acceptance on whole texels and with one sub-texel level (other code paths of the sink).
  const Mode modes[] = {{true, 1.0 / 64}, {true, 1.0 / 256}, {false, 1.0 / 16, 0}, {false, 1.0 / 16, 1}};
  for (const auto& info : shaders::all_shaders()) {
    const Mode& mode = modes[shader_index++ % 4];
    for (const std::string surface_name : {"teapot", "sphere", "plane", "gltf"}) {
      const BakeObject object =
          surface_name == "gltf" ? gltf_object(info.name) : bake::testing::object_on(surface_name, info.name);
      const Result r = check(object, surface_name + "/" + info.name, mode);
      std::printf(
          "%-7s %-8s %s tol %.4g sub %d: %ld texels (%ld on chart edges), %ld channels outside; point "
          "reference closest to a bound %+.3g, outside on %ld channels with its error bounded by %.3g (up "
          "to %d pieces)\n",
          surface_name.c_str(), info.name.c_str(), mode.mean_target ? "mean " : "range", mode.tolerance,
          mode.sub_levels, r.texels, r.edge_texels, r.failures, r.closest, r.reference_outside,
          r.largest_reference_error, r.enclosure_pieces);
      EXPECT_EQ(r.failures, 0) << r.example;
      EXPECT_GT(r.texels, 16) << surface_name << "/" << info.name;
      texels += r.texels;
      edge_texels += r.edge_texels;
    }
  }
  // The chart edges are there to be tested: the teapot's gutters and the mesh's triangles.
  EXPECT_GT(edge_texels, 9 * 64);
  std::printf("%ld texels, %ld on chart edges\n", texels, edge_texels);
}

// The control: the same check on a bake that treats every covered texel as wholly on its chart
// (the mean taken over the whole texel, the patch extrapolated into the gutter) finds texels whose
// bounds miss the chart-area mean, so the check can fail and the clipping is what passes it.
TEST(Guarantee, WithoutClippingToTheChartsTheMeanBoundsMissOnChartEdges) {
  long failures = 0;
  for (const std::string shader : {"wood", "marble", "plastic", "matte"}) {
    // Every texel even in sanitizer builds: the misses are a few texels on the charts' edges.
    const Result r = check(bake::testing::object_on("teapot", shader), "teapot/" + shader, Mode{false, 1.0 / 16, 1},
                           /*clip=*/false, /*stride=*/1);
    std::printf("unclipped teapot %-8s: %ld channels outside in %ld texels, point reference closest to a bound %+.3g\n",
                shader.c_str(), r.failures, r.texels, r.closest);
    failures += r.failures;
  }
  EXPECT_GT(failures, 0);
}

#if MEAN_CONTAINMENT_RES >= 128
// Stress label only: the teapot with wood and marble at 128 x 128, baked as `bake texture` bakes by
// default (tolerance 1/256 on each texel's value); the worst margin is printed.
TEST(Guarantee, TeapotWoodAndMarbleAtTheDefaultTolerance) {
  for (const std::string shader : {"wood", "marble"}) {
    const Result r = check(bake::testing::object_on("teapot", shader), "teapot/" + shader, Mode{true, 1.0 / 256});
    std::printf(
        "teapot %-7s at %lld^2, tolerance 1/256: %ld texels (%ld on chart edges), %ld channels outside; "
        "worst margin of the point reference %+.3g, outside on %ld channels with its error bounded by %.3g\n",
        shader.c_str(), static_cast<long long>(kRes), r.texels, r.edge_texels, r.failures, r.closest,
        r.reference_outside, r.largest_reference_error);
    EXPECT_EQ(r.failures, 0) << r.example;
  }
}
#endif
