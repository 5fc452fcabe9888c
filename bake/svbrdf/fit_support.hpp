// What the per-texel fits of both lobe models share: the samples in the form the inner loops read,
// the robust diffuse-only start, and the normal's slope parameterisation.
#pragma once

#include "svbrdf/sample.hpp"

#include <span>
#include <vector>

namespace svbrdf {

struct PackedSample {
  V3<double> l, v;
  Rgb y;
  double w;
};

// Checks every sample (finite, non-negative weight) and packs them. Throws std::invalid_argument
// when samples is empty or a sample holds a non-finite value.
std::vector<PackedSample> pack_samples(std::span<const BrdfSample> samples);

// Robust diffuse-only linear fit Y ~ a . l (Huber IRLS, Y = the channel mean); returns a
// (rho_d * n for a Lambertian texel), zero where the fit is undefined.
Vec3 robust_diffuse_fit(const std::vector<PackedSample>& samples);

// The normal normalize(p, q, 1) of slopes (p, q), and the slopes of a normal guess clamped to
// |p|, |q| <= max_slope; false for a guess at or below the horizon.
inline V3<double> slope_normal(double p, double q) { return normalized(V3<double>{p, q, 1.0}); }
bool slopes_of(const Vec3& n, double max_slope, double& p, double& q);

// Half the weighted sum of squared radiances: the cost of the zero model.
double signal_cost(const std::vector<PackedSample>& samples);

}  // namespace svbrdf
