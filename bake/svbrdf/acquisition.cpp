#include "svbrdf/acquisition.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace svbrdf {

AcquisitionCounters& AcquisitionCounters::operator+=(const AcquisitionCounters& o) {
  samples += o.samples;
  point_evaluations += o.point_evaluations;
  area_evaluations += o.area_evaluations;
  seconds += o.seconds;
  return *this;
}

UniformAcquisition::UniformAcquisition(const UniformAcquisitionOptions& options)
    : options_(options),
      pairs_(uniform_direction_pairs(options.light_z, options.light_phi, options.view_z, options.view_phi, options.seed,
                                     std::cos(options.range.max_light_deg * kPi / 180.0),
                                     std::cos(options.range.max_view_deg * kPi / 180.0))) {}

Vec3 direction_from_angles(double theta, double phi) {
  const double s = std::sin(theta);
  return {s * std::cos(phi), s * std::sin(phi), std::cos(theta)};
}

double direction_measure(double theta0, double theta1, double phi0, double phi1) {
  return (std::cos(theta0) - std::cos(theta1)) * (phi1 - phi0);
}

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

namespace {

double total_seconds(const AcquisitionRun& r) { return r.acquisition.seconds + r.fit_seconds; }

// log-log interpolation of y at error e between (e0, y0) and (e1, y1).
double interpolate(double e, double e0, double y0, double e1, double y1) {
  if (e0 == e1 || y0 <= 0 || y1 <= 0) return std::max(y0, y1);
  double t = (std::log(e) - std::log(e0)) / (std::log(e1) - std::log(e0));
  return std::exp(std::log(y0) + t * (std::log(y1) - std::log(y0)));
}

}  // namespace

EqualErrorComparison compare_at_equal_error(const AcquisitionRun& adaptive,
                                            std::span<const AcquisitionRun> uniform_sweep) {
  if (uniform_sweep.empty()) throw std::invalid_argument("compare_at_equal_error: empty sweep");
  if (!(adaptive.validation_error > 0.0))
    throw std::invalid_argument("compare_at_equal_error: the adaptive error must be positive");
  std::vector<AcquisitionRun> sweep(uniform_sweep.begin(), uniform_sweep.end());
  for (const AcquisitionRun& r : sweep)
    if (!(r.validation_error > 0.0))
      throw std::invalid_argument("compare_at_equal_error: a uniform error is not positive");
  std::sort(sweep.begin(), sweep.end(), [](const AcquisitionRun& a, const AcquisitionRun& b) {
    return a.acquisition.samples < b.acquisition.samples;
  });

  EqualErrorComparison out;
  double target = adaptive.validation_error;
  out.target_error = target;
  auto set_from = [&](const AcquisitionRun& r) {
    out.uniform_samples = static_cast<double>(r.acquisition.samples);
    out.uniform_seconds = total_seconds(r);
  };
  bool found = false;
  for (size_t i = 0; i + 1 < sweep.size() && !found; ++i) {
    double e0 = sweep[i].validation_error, e1 = sweep[i + 1].validation_error;
    if ((e0 - target) * (e1 - target) <= 0.0) {
      out.bracket = Bracket::inside;
      out.uniform_samples = interpolate(target, e0, static_cast<double>(sweep[i].acquisition.samples), e1,
                                        static_cast<double>(sweep[i + 1].acquisition.samples));
      out.uniform_seconds = interpolate(target, e0, total_seconds(sweep[i]), e1, total_seconds(sweep[i + 1]));
      found = true;
    }
  }
  if (!found) {
    auto best = std::min_element(sweep.begin(), sweep.end(),
                                 [](const auto& a, const auto& b) { return a.validation_error < b.validation_error; });
    if (sweep.size() == 1 && sweep[0].validation_error == target) {
      out.bracket = Bracket::inside;
      set_from(sweep[0]);
    } else if (target < best->validation_error) {
      out.bracket = Bracket::below_sweep;
      set_from(*best);
    } else {
      out.bracket = Bracket::above_sweep;  // even the smallest uniform run does better
      set_from(sweep.front());
    }
  }
  double adaptive_samples = static_cast<double>(adaptive.acquisition.samples);
  out.sample_ratio = adaptive_samples > 0 ? out.uniform_samples / adaptive_samples : 0.0;
  double adaptive_seconds = total_seconds(adaptive);
  out.time_ratio = adaptive_seconds > 0 ? out.uniform_seconds / adaptive_seconds : 0.0;
  return out;
}

std::string to_string(Bracket b) {
  switch (b) {
    case Bracket::inside:
      return "inside";
    case Bracket::below_sweep:
      return "below_sweep";
    case Bracket::above_sweep:
      return "above_sweep";
  }
  return "?";
}

}  // namespace svbrdf
