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
// max_angle_deg drops samples whose light or view is farther than that from the reference normal:
// RenderMan's highlight stays bright at grazing light, which no lobe with a light cosine follows,
// and without the cut those grazing samples pull the lobe away from the configurations pictures
// mostly show (svbrdf_grazing_bench, and the BRDF image test: `bake svbrdf --fit-cut-deg`).
#pragma once

#include "svbrdf/sample.hpp"

#include <string>
#include <vector>

namespace svbrdf {

struct FitWeighting {
  bool view_cosine = true;      // multiply each weight by max(0, v.z)
  double max_angle_deg = 90.0;  // drop samples with l.z or v.z below cos(max_angle_deg)
  // Relative (perceptual) residuals: when > 0, each weight is divided by (y + relative_floor)^2,
  // y the sample's mean radiance over R, G, B, so the fit minimises relative rather than absolute
  // errors: people (and FLIP, which compares in a perceptual colour space) see a dark texel's
  // colour shift as much as a bright highlight's, while absolute least squares lets the
  // highlights, which the lobe cannot match exactly, pull the diffuse colour. 0: absolute.
  double relative_floor = 0.0;
};

// Applies the weighting in place (samples dropped by the cut are removed).
void apply_fit_weighting(std::vector<BrdfSample>& samples, const FitWeighting& weighting);

// The weighting of the maps' fit error: the same view-cosine choice, no cut, absolute residuals.
FitWeighting error_weighting(const FitWeighting& fit_weighting);

std::string to_string(const FitWeighting& weighting);

}  // namespace svbrdf
