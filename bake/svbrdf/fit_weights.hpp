// What the fit emphasises: weights applied to a texel's samples (of any acquisition) before the
// fit, so that the error it minimises is the error the viewer shows.
//
// A pixel of a rendering sees a surface element under some view direction v; over views from all
// around, the share of the image a surface element covers is proportional to its projected area,
// cos(theta_v) = v.z. So the error of a texel's BRDF as seen in pictures weights each (l, v) by
// v.z (times the sample's own measure), and view directions near grazing, where RenderMan's
// highlights (specular() has no light cosine and no 1/cos normalisation) and any reciprocal lobe
// disagree most, matter as little as the few pixels they cover. Light directions carry no such
// factor: a light can come from anywhere.
//
// max_angle_deg drops samples whose light or view is farther than that from the reference normal
// (the previous engineer's grazing cut, kept as an option for the comparison in the benchmark).
#pragma once

#include "svbrdf/sample.hpp"

#include <string>
#include <vector>

namespace svbrdf {

struct FitWeighting {
  bool view_cosine = true;      // multiply each weight by max(0, v.z)
  double max_angle_deg = 90.0;  // drop samples with l.z or v.z below cos(max_angle_deg)
};

// Applies the weighting in place (samples dropped by the cut are removed).
void apply_fit_weighting(std::vector<BrdfSample> &samples, const FitWeighting &weighting);

std::string to_string(const FitWeighting &weighting);

}  // namespace svbrdf
