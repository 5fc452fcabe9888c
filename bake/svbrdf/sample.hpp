// One observation of a texel's response and the fit error over a set of them.
#pragma once

#include "svbrdf/brdf_params.hpp"

#include <span>

namespace svbrdf {

// Directions in the texel's reference frame (frame.hpp), unit length, l towards the light and v
// towards the eye; radiance = the shader's Ci under one distant light of intensity 1 from l, seen
// from v (no ambient light); weight = the sample's share of the domain (uniform sampling: 1).
struct BrdfSample {
  Vec3 light = Vec3::UnitZ();
  Vec3 view = Vec3::UnitZ();
  Rgb radiance = Rgb::Zero();
  double weight = 1.0;
};

// The fit error: relative RMS over the samples and channels,
//   e = sqrt( sum_k w_k sum_c (Ci_c(l_k, v_k) - y_kc)^2 / sum_k w_k sum_c y_kc^2 ).
// A set whose radiance is all zero gives 0 when the model is zero there too, and +inf otherwise.
double relative_rms(const BrdfParams& p, std::span<const BrdfSample> samples);

}  // namespace svbrdf
