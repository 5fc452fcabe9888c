#include "svbrdf/fit_weights.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace svbrdf {

void apply_fit_weighting(std::vector<BrdfSample>& samples, const FitWeighting& weighting) {
  const double min_z = std::cos(weighting.max_angle_deg * kPi / 180.0);
  const bool cut = weighting.max_angle_deg < 90.0;
  std::erase_if(samples, [&](const BrdfSample& s) { return cut && (s.light.z() < min_z || s.view.z() < min_z); });
  if (weighting.view_cosine)
    for (BrdfSample& s : samples) s.weight *= std::max(0.0, s.view.z());
  if (weighting.relative_floor > 0.0)
    for (BrdfSample& s : samples) {
      const double d = std::max(0.0, s.radiance.mean()) + weighting.relative_floor;
      s.weight /= d * d;
    }
}

FitWeighting error_weighting(const FitWeighting& fit_weighting) {
  return FitWeighting{fit_weighting.view_cosine, 90.0, 0.0};
}

std::string to_string(const FitWeighting& w) {
  char text[160];
  char relative[48] = "";
  if (w.relative_floor > 0.0) std::snprintf(relative, sizeof relative, ", relative (floor %.3g)", w.relative_floor);
  std::snprintf(text, sizeof text, "%s%s%s", w.view_cosine ? "view-cosine weights" : "measure weights",
                w.max_angle_deg < 90.0 ? (", cut at " + std::to_string(int(w.max_angle_deg)) + " deg").c_str() : "",
                relative);
  return text;
}

}  // namespace svbrdf
