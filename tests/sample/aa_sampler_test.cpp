// The sampler over analytic functions evaluated with aa's Affine and Interval: containment of
// point samples (double, and a subset in 200-bit MPFR) in the baked per-texel bounds, AA tighter
// than IA at the same finest level, and output independent of the thread count.
#include <gtest/gtest.h>

#include <boost/multiprecision/mpfr.hpp>
#include <cstring>

#include "aa/aa.hpp"
#include "sample/aa_forms.hpp"
#include "sample/point_sampling.hpp"
#include "sample/texture_bake.hpp"

using namespace sample;
using Mpfr =
    boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<200>, boost::multiprecision::et_off>;

namespace {

// Four channels with the usual suspects: transcendental, polynomial through smoothstep, a square
// root, a discontinuous mod.
struct Analytic {
  template <class S>
  std::array<S, 4> operator()(const std::array<S, kMaxAxes>& x) const {
    using namespace aa;
    using std::exp, std::sin, std::sqrt;
    const S& s = x[0];
    const S& t = x[1];
    const S a = 0.5 + 0.4 * sin(12.0 * s + 3.0 * t * t) * exp(-1.0 * t);
    const S b = smoothstep(S(0.3), S(0.6), s * s + t);
    const S c = sqrt(s * s + t * t + 0.01) * 0.6;
    const S d = mod(5.0 * s + 3.0 * t, S(1.0));
    return {a, b, c, d};
  }
};

// Expressions that use their inputs several times: intervals lose the correlation (the
// dependency problem), affine forms keep it.
struct Dependent {
  template <class S>
  std::array<S, 4> operator()(const std::array<S, kMaxAxes>& x) const {
    using namespace aa;
    const S w = x[0] * 0.8 + x[1] * 0.1;
    const S a = w * w * (3.0 - 2.0 * w);                            // smoothstep's polynomial written out
    const S b = x[0] * (1.0 - x[0]) + x[1] * 0.5;                   // x (1 - x)
    const S c = (x[0] + x[1]) * (x[0] - x[1]) - x[0] * x[0] + 0.5;  // = 0.5 - t^2
    const S d = (x[0] - x[1]) * (x[0] - x[1]) - x[0] * x[0] + 2.0 * x[0] * x[1] + 0.2;  // = t^2 + 0.2
    return {a, b, c, d};
  }
};

template <class P>
std::array<P, 4> at(P s, P t) {
  std::array<P, kMaxAxes> x{};
  x[0] = s, x[1] = t;
  return Analytic{}(x);
}

TextureSettings settings(std::int64_t n, double tol, int threads = 0) {
  TextureSettings s;
  s.width = s.height = n;
  s.dilate = 0;
  s.sampler.tolerance = {tol, tol, tol, tol};
  s.sampler.threads = threads;
  return s;
}

struct Escapes {
  long tested = 0, escaped = 0;
};

// 1024 stratified points in each of `texels` random texels: every value within [lower, upper].
Escapes check(const TextureBuffers& b, int texels, int points_per_side, bool mpfr, std::uint64_t seed) {
  Escapes e;
  for (int k = 0; k < texels; ++k) {
    const std::uint64_t h = mix_bits(seed + static_cast<std::uint64_t>(k));
    const std::int64_t i = static_cast<std::int64_t>(h % static_cast<std::uint64_t>(b.width));
    const std::int64_t j = static_cast<std::int64_t>((h >> 32) % static_cast<std::uint64_t>(b.height));
    const std::size_t q = 4 * b.index(i, j);
    for (int p = 0; p < points_per_side * points_per_side; ++p) {
      const auto u = stratified_point(p, Strata{points_per_side, points_per_side}, h);
      const double s = (static_cast<double>(i) + u[0]) / static_cast<double>(b.width);
      const double t = (static_cast<double>(j) + u[1]) / static_cast<double>(b.height);
      for (int c = 0; c < 4; ++c) {
        bool inside = false;
        if (mpfr) {
          const Mpfr v = at<Mpfr>(Mpfr(s), Mpfr(t))[static_cast<std::size_t>(c)];
          inside = v >= Mpfr(b.lower[q + c]) && v <= Mpfr(b.upper[q + c]);
        } else {
          const double v = at<double>(s, t)[static_cast<std::size_t>(c)];
          inside = v >= b.lower[q + c] && v <= b.upper[q + c];
        }
        ++e.tested;
        if (!inside) ++e.escaped;
      }
    }
  }
  return e;
}

double mean_width(const TextureBuffers& b, int c) {
  double sum = 0;
  for (std::size_t k = 0; k < b.state.size(); ++k) sum += b.upper[4 * k + c] - b.lower[4 * k + c];
  return sum / static_cast<double>(b.state.size());
}

}  // namespace

TEST(AaSampler, PointSamplesStayInsideTheBounds) {
  for (const Arithmetic arith : {Arithmetic::Affine, Arithmetic::Interval}) {
    FunctionAreaEvaluator<aa::Affine, Analytic, 4> affine(Analytic{});
    FunctionAreaEvaluator<aa::Interval, Analytic, 4> interval(Analytic{});
    const AreaEvaluator& f = arith == Arithmetic::Affine ? static_cast<const AreaEvaluator&>(affine) : interval;
    TextureBuffers b(1, 1, 4);
    // A loose tolerance so that many texels are reconstructed from regions larger than a texel.
    const TextureSummary s = bake_texture(f, nullptr, settings(64, 0.05), 0, b);
    EXPECT_GT(s.sampler.area_samples, 100u);
    const Escapes d = check(b, 200, 32, false, 1);
    EXPECT_EQ(d.tested, 200L * 1024 * 4);
    EXPECT_EQ(d.escaped, 0) << arithmetic_name(arith);
    const Escapes m = check(b, 8, 16, true, 2);
    EXPECT_EQ(m.escaped, 0) << arithmetic_name(arith) << " (mpfr)";
  }
}

TEST(AaSampler, AffineKeepsDependenciesThatIntervalsLose) {
  FunctionAreaEvaluator<aa::Affine, Dependent, 4> affine(Dependent{});
  FunctionAreaEvaluator<aa::Interval, Dependent, 4> interval(Dependent{});
  TextureBuffers a(1, 1, 4), i(1, 1, 4);
  // A tolerance nothing meets: both refine every texel to the finest level. Texels are large
  // (8 x 8 texture) so that the dependency problem of intervals shows.
  const TextureSummary sa = bake_texture(affine, nullptr, settings(8, 1e-9), 0, a);
  const TextureSummary si = bake_texture(interval, nullptr, settings(8, 1e-9), 0, i);
  EXPECT_EQ(sa.sampler.levels.back().evaluated, 8u * 8u);
  EXPECT_EQ(si.sampler.levels.back().evaluated, 8u * 8u);
  for (int c = 0; c < 4; ++c) {
    std::printf("channel %d: mean texel bound width AA %.4f IA %.4f\n", c, mean_width(a, c), mean_width(i, c));
    EXPECT_LT(mean_width(a, c), 0.9 * mean_width(i, c)) << "channel " << c;
  }
}

TEST(AaSampler, AffineReconstructsGradientsInsideCoarseRegions) {
  // The same tolerance takes far fewer area samples with AA than with IA, because a region whose
  // variation is mostly linear passes with AA.
  FunctionAreaEvaluator<aa::Affine, Analytic, 4> affine(Analytic{});
  FunctionAreaEvaluator<aa::Interval, Analytic, 4> interval(Analytic{});
  TextureBuffers a(1, 1, 4), i(1, 1, 4);
  const TextureSummary sa = bake_texture(affine, nullptr, settings(128, 0.1), 0, a);
  const TextureSummary si = bake_texture(interval, nullptr, settings(128, 0.1), 0, i);
  EXPECT_LT(sa.sampler.area_samples * 2, si.sampler.area_samples);
}

TEST(AaSampler, SameOutputForOneAndManyThreads) {
  FunctionAreaEvaluator<aa::Affine, Analytic, 4> affine(Analytic{});
  TextureSettings ts = settings(80, 0.02, 1);
  ts.sub_levels = 1;
  TextureBuffers one(1, 1, 4), many(1, 1, 4);
  bake_texture(affine, nullptr, ts, 0, one);
  ts.sampler.threads = 3;
  ts.sampler.parallel_grain_cells = 4;
  bake_texture(affine, nullptr, ts, 0, many);
  EXPECT_EQ(std::memcmp(one.lower.data(), many.lower.data(), one.lower.size() * 4), 0);
  EXPECT_EQ(std::memcmp(one.upper.data(), many.upper.data(), one.upper.size() * 4), 0);
  EXPECT_EQ(std::memcmp(one.value.data(), many.value.data(), one.value.size() * 4), 0);
  EXPECT_EQ(std::memcmp(one.mean_lower.data(), many.mean_lower.data(), one.mean_lower.size() * 4), 0);
}
