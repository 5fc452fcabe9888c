#include "svbrdf/fit_support.hpp"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace svbrdf {

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

}  // namespace

std::vector<PackedSample> pack_samples(std::span<const BrdfSample> samples) {
  if (samples.empty()) throw std::invalid_argument("svbrdf fit: no samples");
  std::vector<PackedSample> out;
  out.reserve(samples.size());
  for (const BrdfSample& s : samples) {
    if (!s.light.allFinite() || !s.view.allFinite() || !s.radiance.allFinite() || !std::isfinite(s.weight) ||
        s.weight < 0.0)
      throw std::invalid_argument("svbrdf fit: a sample holds a non-finite value or a negative weight");
    out.push_back({to_v3(s.light), to_v3(s.view), s.radiance, s.weight});
  }
  return out;
}

Vec3 robust_diffuse_fit(const std::vector<PackedSample>& samples) {
  std::vector<double> robust(samples.size(), 1.0), residual(samples.size());
  Vec3 a = Vec3::Zero();
  for (int round = 0; round < 5; ++round) {
    Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
    Vec3 rhs = Vec3::Zero();
    for (size_t k = 0; k < samples.size(); ++k) {
      const PackedSample& s = samples[k];
      if (!(s.l.z > 0.0)) continue;
      Vec3 l(s.l.x, s.l.y, s.l.z);
      double w = s.w * robust[k];
      m += w * l * l.transpose();
      rhs += w * l * s.y.mean();
    }
    Eigen::LDLT<Eigen::Matrix3d> ldlt(m);
    if (ldlt.info() != Eigen::Success) break;
    a = ldlt.solve(rhs);
    if (!a.allFinite()) return Vec3::Zero();
    for (size_t k = 0; k < samples.size(); ++k) {
      const PackedSample& s = samples[k];
      residual[k] = s.y.mean() - (a.x() * s.l.x + a.y() * s.l.y + a.z() * s.l.z);
    }
    std::vector<double> abs_res(residual.size());
    for (size_t k = 0; k < residual.size(); ++k) abs_res[k] = std::abs(residual[k]);
    double sigma = 1.4826 * median(abs_res);
    if (!(sigma > 0.0)) break;
    constexpr double kHuber = 1.345;
    for (size_t k = 0; k < residual.size(); ++k) {
      double r = std::abs(residual[k]) / sigma;
      robust[k] = r <= kHuber ? 1.0 : kHuber / r;
    }
  }
  return a;
}

bool slopes_of(const Vec3& n, double max_slope, double& p, double& q) {
  if (!(n.z() > 1e-3) || !n.allFinite()) return false;
  p = std::clamp(n.x() / n.z(), -max_slope, max_slope);
  q = std::clamp(n.y() / n.z(), -max_slope, max_slope);
  return true;
}

double signal_cost(const std::vector<PackedSample>& samples) {
  double sum = 0.0;
  for (const PackedSample& s : samples) sum += s.w * s.y.square().sum();
  return 0.5 * sum;
}

}  // namespace svbrdf
