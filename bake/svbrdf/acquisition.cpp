#include "svbrdf/acquisition.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace svbrdf {

AcquisitionCounters& AcquisitionCounters::operator+=(const AcquisitionCounters& o) {
  samples += o.samples;
  point_evaluations += o.point_evaluations;
  seconds += o.seconds;
  return *this;
}

UniformAcquisition::UniformAcquisition(const UniformAcquisitionOptions& options)
    : options_(options),
      pairs_(uniform_direction_pairs(options.light_z, options.light_phi, options.view_z, options.view_phi, options.seed,
                                     std::cos(options.range.max_light_deg * kPi / 180.0),
                                     std::cos(options.range.max_view_deg * kPi / 180.0))) {}

std::string UniformAcquisition::setting() const {
  return std::to_string(options_.light_z) + "x" + std::to_string(options_.light_phi) + " lights x " +
         std::to_string(options_.view_z) + "x" + std::to_string(options_.view_phi) + " views";
}

std::vector<BrdfSample> UniformAcquisition::acquire(const TexelShader& shader, AcquisitionCounters& counters) const {
  auto start = std::chrono::steady_clock::now();
  // The in-texel positions come from their own stream, so the direction pattern is the same for
  // every texel.
  Random random(options_.seed ^ 0x9e3779b97f4a7c15ull);
  std::vector<BrdfSample> out;
  out.reserve(pairs_.size());
  // The texel's points: one random place in each cell of a grid x grid grid over the texel
  // (its centre without jitter), the same points for every direction pair, so that the samples
  // differ only by their directions: the texel's variation is averaged, never turned into noise
  // between directions that a lobe would fit.
  const int grid = options_.jitter_in_texel ? std::max(1, options_.texel_grid) : 1;
  std::vector<Eigen::Vector2d> points;
  for (int j = 0; j < grid; ++j)
    for (int i = 0; i < grid; ++i)
      points.emplace_back(options_.jitter_in_texel
                              ? Eigen::Vector2d((i + random.uniform()) / grid, (j + random.uniform()) / grid)
                              : Eigen::Vector2d(0.5, 0.5));
  if (options_.jitter_in_texel && !options_.shared_texel_points) points.assign(1, Eigen::Vector2d(0.5, 0.5));
  for (const DirectionPair& d : pairs_) {
    if (options_.jitter_in_texel && !options_.shared_texel_points) points[0] = {random.uniform(), random.uniform()};
    Rgb ci = Rgb::Zero();
    for (const Eigen::Vector2d& offset : points) ci += shader.point(offset, d.light, d.view);
    out.push_back({d.light, d.view, ci / double(points.size()), 1.0});
  }
  counters.samples += out.size();
  counters.point_evaluations += out.size() * points.size();
  counters.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace svbrdf
