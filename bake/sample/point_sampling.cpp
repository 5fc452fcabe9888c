#include "sample/point_sampling.hpp"

#include <algorithm>
#include <cmath>

namespace bake::sample {

const char* arithmeticName(Arithmetic a) {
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

Strata strataFor(int n) {
  Strata s{n, 1};
  for (int a = 1; a * a <= n; ++a)
    if (n % a == 0) s = Strata{n / a, a};
  return s;
}

std::uint64_t mixBits(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

double unitFromBits(std::uint64_t bits) { return static_cast<double>(bits >> 11) * 0x1.0p-53; }

std::array<double, 2> stratifiedPoint(int k, Strata strata, std::uint64_t seed) {
  const int ix = k % strata.nx, iy = k / strata.nx;
  const std::uint64_t h = mixBits(seed ^ mixBits(static_cast<std::uint64_t>(k)));
  const double jx = unitFromBits(h), jy = unitFromBits(mixBits(h));
  return {(ix + jx) / strata.nx, (iy + jy) / strata.ny};
}

StratifiedEvaluator::StratifiedEvaluator(const PointFunction& function, int samplesPerCell, std::uint64_t seed)
    : function_(function),
      spp_(std::max(1, samplesPerCell)),
      strata_(strataFor(std::max(1, samplesPerCell))),
      seed_(seed) {}

void StratifiedEvaluator::evaluate(const Domain& domain, const Region& region, AreaSample& out) const {
  std::uint64_t regionSeed = mixBits(seed_);
  for (int d = 0; d < domain.axes; ++d)
    regionSeed = mixBits(regionSeed ^ static_cast<std::uint64_t>(region.lo[d]) ^
                         (static_cast<std::uint64_t>(region.hi[d]) << 32));
  std::array<AxisRange, kMaxAxes> range{};
  for (int d = 0; d < domain.axes; ++d) range[d] = axisRange(domain, region, d);
  const int channels = function_.channels();
  std::array<double, kMaxChannels> sum{}, lo{}, hi{};
  int valid = 0;
  std::array<double, kMaxAxes> x{};
  std::array<double, kMaxChannels> v{};
  for (int k = 0; k < spp_; ++k) {
    const auto p = stratifiedPoint(k, strata_, regionSeed);
    for (int d = 0; d < domain.axes; ++d) {
      double f = d < 2 ? p[static_cast<std::size_t>(d)]
                       : unitFromBits(mixBits(regionSeed ^ mixBits(static_cast<std::uint64_t>(k * 8 + d))));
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

}  // namespace bake::sample
