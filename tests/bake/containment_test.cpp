// The guarantee. Every shader is baked on the teapot at 256^2 with AA and with IA at
// a loose tolerance, so that many texels are reconstructed from regions larger than themselves.
// To keep the test fast, the chart mask is cut down to a few 8 x 8 windows (the sampler skips
// everything else, as it skips texels outside charts), one of them across a gutter between two
// charts. For random texels of the windows, 1024 stratified point samples inside the texel's
// area (those on the surface) must all lie within the baked lower and upper bound: zero escapes.
// A subset is repeated with 200-bit MPFR point samples.
#include <gtest/gtest.h>

#include "bench_objects.hpp"
#include "scene/chart_coverage.hpp"
#include "mpfr_shading.hpp"
#include "sample/point_sampling.hpp"
#include "sample/texture_bake.hpp"
#include "scene/shader_evaluator.hpp"
#include "shaders/registry.hpp"

using namespace bake;
using namespace bake::testing;

namespace {

constexpr std::int64_t kRes = 256;
constexpr std::int64_t kWindow = 8;

struct Tally {
  long points = 0, escapes = 0, mpfr_points = 0, mpfr_escapes = 0;
  long texels = 0, finite_texels = 0;
  // Escapes the same samples would make from the degenerate bound [value, value]: proves that
  // the detector sees an escape when there is one.
  long escapes_from_value = 0;
  double width_sum = 0;
  int coarsest_depth = 0;
  std::vector<std::string> examples;
};

void check_shader(const std::string& surface_name, const std::string& shader, sample::Arithmetic arith, Tally& tally) {
  const BakeObject object = object_on(surface_name, shader);
  EvaluatorSettings es;
  es.width = es.height = kRes;
  const auto evaluator = make_area_evaluator(object, arith, es);
  // Windows: the middles of three charts and one straddling the gutter between charts 0 and 1.
  const sample::ChartMask charts = chart_mask(*object.surface, kRes, kRes);
  std::vector<std::pair<std::int64_t, std::int64_t>> corners;
  const auto pieces = static_cast<surface::PieceId>(object.surface->piece_count());
  for (const surface::PieceId piece : {0u, 9u % pieces, 20u % pieces}) {
    const surface::Rect r = object.surface->piece_bounds(piece);
    if (piece != 0 && corners.size() == 1 && pieces == 1) {  // one chart: spread the windows over it
      corners.emplace_back(static_cast<std::int64_t>((0.2 * r.s0 + 0.8 * r.s1) * kRes),
                           static_cast<std::int64_t>((0.7 * r.t0 + 0.3 * r.t1) * kRes));
      corners.emplace_back(static_cast<std::int64_t>((0.8 * r.s0 + 0.2 * r.s1) * kRes),
                           static_cast<std::int64_t>((0.3 * r.t0 + 0.7 * r.t1) * kRes));
      break;
    }
    corners.emplace_back(static_cast<std::int64_t>((r.s0 + r.s1) / 2 * kRes) - kWindow / 2,
                         static_cast<std::int64_t>((r.t0 + r.t1) / 2 * kRes) - kWindow / 2);
  }
  corners.emplace_back(
      static_cast<std::int64_t>(object.surface->piece_bounds(0).s1 * kRes) - kWindow / 2,
      static_cast<std::int64_t>((object.surface->piece_bounds(0).t0 + object.surface->piece_bounds(0).t1) / 2 * kRes));
  std::vector<std::uint8_t> windows(static_cast<std::size_t>(kRes * kRes), 0);
  for (const auto& [i0, j0] : corners)
    for (std::int64_t j = j0; j < j0 + kWindow; ++j)
      for (std::int64_t i = i0; i < i0 + kWindow; ++i)
        windows[static_cast<std::size_t>(j * kRes + i)] = charts.covered(i, j) ? 1 : 0;
  const sample::ChartMask mask = charts.keep_only(windows);
  sample::TextureSettings ts;
  ts.width = ts.height = kRes;
  ts.dilate = 0;
  ts.sampler.tolerance = {1.0 / 16, 1.0 / 16, 1.0 / 16, 1.0 / 16};
  sample::TextureBuffers b(1, 1, 4);
  bake_texture(*evaluator, &mask, ts, 0, b);
  const double ds = 1.0 / kRes, dt = 1.0 / kRes;
  const ShaderPointFunction point(object, ds, dt);
  // 12 random baked texels of the windows, and the 4 texels after the coarsest leaf (reconstructed
  // from the largest region), in a fixed pseudo-random order.
  std::vector<std::int64_t> texels;
  std::int64_t coarsest = -1;
  int coarsest_depth = 1 << 20;
  for (std::uint64_t k = 0; texels.size() < 12 && k < 100000; ++k) {
    const auto& [i0, j0] = corners[k % corners.size()];
    const std::uint64_t h = sample::mix_bits(k + std::hash<std::string>{}(shader));
    const std::int64_t q =
        (j0 + static_cast<std::int64_t>(h % kWindow)) * kRes + i0 + static_cast<std::int64_t>((h >> 20) % kWindow);
    if (b.state[static_cast<std::size_t>(q)] == sample::TexelState::Baked &&
        std::find(texels.begin(), texels.end(), q) == texels.end())
      texels.push_back(q);
  }
  for (std::int64_t q = 0; q < kRes * kRes; ++q)
    if (b.state[static_cast<std::size_t>(q)] == sample::TexelState::Baked &&
        b.depth[static_cast<std::size_t>(q)] < coarsest_depth) {
      coarsest_depth = b.depth[static_cast<std::size_t>(q)];
      coarsest = q;
    }
  for (std::int64_t d = 0; d < 4 && coarsest >= 0; ++d) texels.push_back(coarsest + d);
  std::array<double, sample::kMaxAxes> x{};
  std::array<double, sample::kMaxChannels> v{};
  int mpfr_left = 48;
  tally.coarsest_depth = coarsest_depth;
  for (const std::int64_t q : texels) {
    if (b.state[static_cast<std::size_t>(q)] != sample::TexelState::Baked) continue;
    const std::int64_t i = q % kRes, j = q / kRes;
    ++tally.texels;
    const double w = b.bound_width(i, j);
    if (std::isfinite(w)) {
      ++tally.finite_texels;
      tally.width_sum += w;
    }
    for (int k = 0; k < 1024; ++k) {
      const auto p = sample::stratified_point(k, sample::Strata{32, 32}, static_cast<std::uint64_t>(q) * 7919u);
      x[0] = (static_cast<double>(i) + p[0]) / kRes;
      x[1] = (static_cast<double>(j) + p[1]) / kRes;
      if (!point.evaluate(x, v)) continue;  // off the surface (a gutter)
      for (int c = 0; c < 4; ++c) {
        const float lo = b.lower[4 * static_cast<std::size_t>(q) + c],
                    hi = b.upper[4 * static_cast<std::size_t>(q) + c];
        ++tally.points;
        tally.escapes_from_value += v[c] != b.value[4 * static_cast<std::size_t>(q) + c];
        if (!(v[c] >= lo && v[c] <= hi)) {
          ++tally.escapes;
          if (tally.examples.size() < 10)
            tally.examples.push_back(shader + "/" + sample::arithmetic_name(arith) + " texel " + std::to_string(i) +
                                     "," + std::to_string(j) + " channel " + std::to_string(c) + ": " +
                                     std::to_string(v[c]) + " not in [" + std::to_string(lo) + ", " +
                                     std::to_string(hi) + "]");
        }
      }
      if (k % 97 == 0 && mpfr_left > 0) {  // the MPFR subset
        --mpfr_left;
        const auto piece = object.surface->piece_at(x[0], x[1]);
        const std::array<Mp, 4> m = shade_object_mp(object, *piece, x[0], x[1], ds, dt);
        for (int c = 0; c < 4; ++c) {
          ++tally.mpfr_points;
          if (!(m[static_cast<std::size_t>(c)] >= Mp(b.lower[4 * static_cast<std::size_t>(q) + c]) &&
                m[static_cast<std::size_t>(c)] <= Mp(b.upper[4 * static_cast<std::size_t>(q) + c])))
            ++tally.mpfr_escapes;
        }
      }
    }
  }
}

}  // namespace

// Every shader with AA and IA on the sphere; every shader with AA on the teapot (32 Bezier
// charts; IA bounds of its bicubic geometry are too wide to shade: they are unbounded, which
// contains everything and proves nothing, so IA is left out there).
TEST(Guarantee, PointSamplesOfEveryShaderLieWithinTheBakedBounds) {
  long finite = 0, tested = 0;
  struct Run {
    const char* surface;
    sample::Arithmetic arith;
  };
  for (const Run run : {Run{"sphere", sample::Arithmetic::Affine}, Run{"sphere", sample::Arithmetic::Interval},
                        Run{"teapot", sample::Arithmetic::Affine}}) {
    const sample::Arithmetic arith = run.arith;
    for (const auto& info : shaders::all_shaders()) {
      Tally t;
      check_shader(run.surface, info.name, arith, t);
      std::printf(
          "%-6s %-8s %s: %ld point samples (%ld MPFR) in %ld texels (coarsest leaf at level %d), %ld escapes;"
          " finite bounds at %ld texels, mean width %.4f\n",
          run.surface, info.name.c_str(), sample::arithmetic_name(arith), t.points, t.mpfr_points, t.texels,
          t.coarsest_depth, t.escapes + t.mpfr_escapes, t.finite_texels,
          t.finite_texels ? t.width_sum / t.finite_texels : 0.0);
      EXPECT_GT(t.escapes_from_value, 0) << info.name << ": the samples do vary, so a zero-width bound would fail";
      EXPECT_GT(t.points, 12L * 1024 * 4 / 2) << info.name;  // most samples land on the surface
      finite += t.finite_texels;
      tested += t.texels;
      EXPECT_GE(t.mpfr_points, 4L * 24);
      EXPECT_EQ(t.escapes, 0) << run.surface << " " << info.name << " " << sample::arithmetic_name(arith) << ": "
                              << (t.examples.empty() ? "" : t.examples.front());
      EXPECT_EQ(t.mpfr_escapes, 0) << run.surface << " " << info.name << " " << sample::arithmetic_name(arith)
                                   << " (MPFR)";
    }
  }
  // Containment of unbounded bounds proves nothing: most tested texels must have finite bounds.
  std::printf("finite bounds at %ld of %ld tested texels\n", finite, tested);
  EXPECT_GT(finite, tested * 3 / 4);
}
