#include "sample/point_sampling.hpp"

#include <algorithm>
#include <cmath>

namespace sample {

const char* arithmetic_name(Arithmetic a) {
  switch (a) {
    case Arithmetic::Affine:
      return "aa";
    case Arithmetic::Interval:
      return "ia";
    case Arithmetic::Point:
      return "ps";
  }
  return "?";
}

Strata strata_for(int n) {
  Strata s{n, 1};
  for (int a = 1; a * a <= n; ++a)
    if (n % a == 0) s = Strata{n / a, a};
  return s;
}

std::uint64_t mix_bits(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

double unit_from_bits(std::uint64_t bits) { return static_cast<double>(bits >> 11) * 0x1.0p-53; }

std::array<double, 2> stratified_point(int k, Strata strata, std::uint64_t seed) {
  const int ix = k % strata.nx, iy = k / strata.nx;
  const std::uint64_t h = mix_bits(seed ^ mix_bits(static_cast<std::uint64_t>(k)));
  const double jx = unit_from_bits(h), jy = unit_from_bits(mix_bits(h));
  return {(ix + jx) / strata.nx, (iy + jy) / strata.ny};
}

StratifiedEvaluator::StratifiedEvaluator(const PointFunction& function, int samples_per_cell, std::uint64_t seed)
    : function_(function),
      spp_(std::max(1, samples_per_cell)),
      strata_(strata_for(std::max(1, samples_per_cell))),
      seed_(seed) {}

void StratifiedEvaluator::evaluate(const Domain& domain, const Region& region, AreaSample& out) const {
  std::uint64_t region_seed = mix_bits(seed_);
  for (int d = 0; d < domain.axes; ++d)
    region_seed = mix_bits(region_seed ^ static_cast<std::uint64_t>(region.lo[d]) ^
                           (static_cast<std::uint64_t>(region.hi[d]) << 32));
  std::array<AxisRange, kMaxAxes> range{};
  for (int d = 0; d < domain.axes; ++d) range[d] = axis_range(domain, region, d);
  const int channels = function_.channels();
  std::array<double, kMaxChannels> sum{}, lo{}, hi{};
  int valid = 0;
  std::array<double, kMaxAxes> x{};
  std::array<double, kMaxChannels> v{};
  for (int k = 0; k < spp_; ++k) {
    const auto p = stratified_point(k, strata_, region_seed);
    for (int d = 0; d < domain.axes; ++d) {
      double f = d < 2 ? p[static_cast<std::size_t>(d)]
                       : unit_from_bits(mix_bits(region_seed ^ mix_bits(static_cast<std::uint64_t>(k * 8 + d))));
      // Map [0, 1) onto the region's range; stay inside it despite rounding.
      x[d] = std::clamp(range[d].lo + f * (range[d].hi - range[d].lo), range[d].lo, range[d].hi);
    }
    if (!function_.evaluate(x, v)) continue;
    for (int c = 0; c < channels; ++c) {
      sum[c] += v[c];
      lo[c] = valid == 0 ? v[c] : std::min(lo[c], v[c]);
      hi[c] = valid == 0 ? v[c] : std::max(hi[c], v[c]);
    }
    ++valid;
  }
  out = AreaSample{};
  out.evaluations = static_cast<std::uint32_t>(spp_);
  out.empty = valid == 0;
  for (int c = 0; c < channels; ++c) {
    ChannelForm& f = out.channel[static_cast<std::size_t>(c)];
    const double mean = valid ? sum[c] / valid : 0.0;
    f.centre = mean;
    f.lower = valid ? lo[c] : 0.0;
    f.upper = valid ? hi[c] : 0.0;
    f.rest = std::max(mean - f.lower, f.upper - mean);
  }
}

}  // namespace sample
