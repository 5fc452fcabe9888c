#include "svbrdf/sample.hpp"

#include <limits>

namespace svbrdf {

double relative_rms(const BrdfParams& p, std::span<const BrdfSample> samples) {
  double residual = 0.0, signal = 0.0;
  for (const BrdfSample& s : samples) {
    Rgb r = radiance(p, s.light, s.view) - s.radiance;
    residual += s.weight * r.square().sum();
    signal += s.weight * s.radiance.square().sum();
  }
  if (signal > 0.0) return std::sqrt(residual / signal);
  return residual > 0.0 ? std::numeric_limits<double>::infinity() : 0.0;
}

}  // namespace svbrdf
