// How an area sample's bound on the mean shrinks below a texel: for a shader on a surface, the
// pieces of side 2^-k texel (k = 0 .. levels) at texels spread over the charts are evaluated with
// affine (and interval) arithmetic, and the medians over the texels of
//   2 rest      the width of the bound on the piece's mean (what `--tol` is compared with),
//   AA range    the width of the bound on the piece's values,
//   sampled     the range of 64 point samples in the piece (the truth the range bounds),
// are printed per level. A form whose remainder is second order shrinks it by 4 per level; by 2
// for a first-order (kink, clipped) remainder; not at all where a built-in loses the linear part.
//
//   bench_bake_texel_rest [shader=wood] [surface=teapot] [res=128] [texels=200] [levels=6] [symbols=16]
//                         [params={}]   (shader parameters as JSON, e.g. '{"Ks":0,"Kd":0,"Ka":1}')
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bench_common.hpp"
#include "scene/chart_coverage.hpp"
#include "sample/point_sampling.hpp"
#include "sample/texture_bake.hpp"
#include "scene/shader_evaluator.hpp"

using namespace bake;

int main(int argc, char** argv) {
  const std::string shader = argc > 1 ? argv[1] : "wood";
  const std::string surface = argc > 2 ? argv[2] : "teapot";
  const std::int64_t res = argc > 3 ? std::atoll(argv[3]) : 128;
  const int texels = argc > 4 ? std::atoi(argv[4]) : 200;
  const int levels = argc > 5 ? std::atoi(argv[5]) : 6;
  const int symbols = argc > 6 ? std::atoi(argv[6]) : 16;
  const io::Json params = argc > 7 ? io::Json::parse(argv[7]) : io::Json::object();
  const BakeObject object = bench::object(surface, shader, params);
  const sample::ChartMask mask = chart_mask(*object.surface, res, res);
  EvaluatorSettings es;
  es.width = es.height = res;
  es.symbols = symbols;
  const auto aa = make_area_evaluator(object, sample::Arithmetic::Affine, es);
  const auto ia = make_area_evaluator(object, sample::Arithmetic::Interval, es);
  const ShaderPointFunction point(object, 1.0 / static_cast<double>(res), 1.0 / static_cast<double>(res));
  // Texels wholly inside a chart, spread evenly.
  std::vector<std::array<std::int64_t, 2>> picked;
  const std::int64_t inside = mask.covered_count();
  std::int64_t seen = 0;
  for (std::int64_t j = 0; j < res; ++j)
    for (std::int64_t i = 0; i < res; ++i)
      if (mask.covered(i, j) && !mask.on_chart_edge(i, j) && seen++ % std::max<std::int64_t>(1, inside / texels) == 0)
        picked.push_back({i, j});
  std::printf("%s on %s, %lldx%lld, %zu texels; medians over the texels of the widest channel\n", shader.c_str(),
              surface.c_str(), static_cast<long long>(res), static_cast<long long>(res), picked.size());
  std::printf("%5s %12s %12s %12s %12s %12s %12s\n", "level", "AA 2 rest", "p90 2 rest", "AA range", "IA range",
              "sampled", "AA/sampled");
  for (int k = 0; k <= levels; ++k) {
    const sample::Domain domain = sample::texture_domain(res, res, k, 0);
    std::vector<double> rest, range, ia_range, sampled, ratio;
    for (const auto& [i, j] : picked) {
      sample::Region r;
      r.lo = {i << k, j << k};
      r.hi = {(i << k) + 1, (j << k) + 1};
      sample::AreaSample a, b;
      aa->evaluate(domain, r, a);
      ia->evaluate(domain, r, b);
      if (a.empty || a.split_first) continue;
      double wr = 0, wa = 0, wi = 0, ws = 0;
      std::array<double, 4> lo{1e300, 1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300, -1e300};
      const sample::AxisRange sr = sample::axis_range(domain, r, 0), tr = sample::axis_range(domain, r, 1);
      for (int q = 0; q < 64; ++q) {
        std::array<double, sample::kMaxAxes> x{};
        x[0] = sr.lo + (sr.hi - sr.lo) * ((q % 8) + 0.5) / 8;
        x[1] = tr.lo + (tr.hi - tr.lo) * ((q / 8) + 0.5) / 8;
        std::array<double, sample::kMaxChannels> v{};
        if (!point.evaluate(x, v)) continue;
        for (int c = 0; c < 4; ++c) lo[c] = std::min(lo[c], v[c]), hi[c] = std::max(hi[c], v[c]);
      }
      for (int c = 0; c < 4; ++c) {
        wr = std::max(wr, 2 * a.channel[c].rest);
        wa = std::max(wa, a.channel[c].upper - a.channel[c].lower);
        wi = std::max(wi, b.channel[c].upper - b.channel[c].lower);
        ws = std::max(ws, hi[c] - lo[c]);
      }
      rest.push_back(wr), range.push_back(wa), ia_range.push_back(wi), sampled.push_back(ws);
      if (ws > 0) ratio.push_back(wa / ws);
    }
    std::vector<double> sorted = rest;
    std::sort(sorted.begin(), sorted.end());
    const double p90 = sorted.empty() ? 0.0 : sorted[sorted.size() * 9 / 10];
    std::printf("%5d %12.4g %12.4g %12.4g %12.4g %12.4g %12.4g\n", k, bench::median(rest), p90, bench::median(range),
                bench::median(ia_range), bench::median(sampled), ratio.empty() ? 0.0 : bench::median(ratio));
  }
  return 0;
}
