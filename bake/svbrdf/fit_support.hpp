// What the per-texel fits of both lobe models share: the samples in the form the inner loops read,
// the robust diffuse-only start, and the normal's slope parameterisation.
#pragma once

#include "svbrdf/sample.hpp"

#include <array>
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

// The weighted Gram sums of one channel's linear model y ~ a D + b S (D, S a lobe model's two basis
// terms), from which the best colours (a, b) of a fixed lobe follow in closed form.
struct ColourGram {
  double dd = 0, ds = 0, ss = 0, dy = 0, sy = 0, yy = 0;
  void add(double w, double d, double s, double y) {
    dd += w * d * d, ds += w * d * s, ss += w * s * s, dy += w * d * y, sy += w * s * y, yy += w * y * y;
  }
  // sum w (a D + b S - y)^2
  double cost(double a, double b) const {
    return a * a * dd + 2 * a * b * ds + b * b * ss - 2 * a * dy - 2 * b * sy + yy;
  }
};

// The best colours of a fixed lobe: terms(sample) gives its basis terms {D, S}; solve(gram, cost)
// the constrained optimum (a, b) of one channel and its cost. Returns 1/2 the weighted squared
// residual over the three channels.
template <class Terms, class Solve>
double best_colours(const std::vector<PackedSample>& samples, Terms terms, Solve solve, Rgb& a, Rgb& b) {
  std::array<ColourGram, 3> gram;
  for (const PackedSample& k : samples) {
    const auto [d, s] = terms(k);
    for (int c = 0; c < 3; ++c) gram[std::size_t(c)].add(k.w, d, s, k.y[c]);
  }
  double total = 0.0;
  for (int c = 0; c < 3; ++c) {
    double cost = 0.0;
    const std::array<double, 2> ab = solve(gram[std::size_t(c)], cost);
    a[c] = ab[0];
    b[c] = ab[1];
    total += cost > 0.0 ? cost : 0.0;
  }
  return 0.5 * total;
}

// Half the weighted sum of squared radiances: the cost of the zero model.
double signal_cost(const std::vector<PackedSample>& samples);

}  // namespace svbrdf
