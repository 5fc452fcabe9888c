#include "svbrdf/fit_renderman.hpp"

#include <unsupported/Eigen/AutoDiff>

#include <algorithm>
#include <array>
#include <cmath>

namespace svbrdf {
namespace {

constexpr int kUnknowns = 9;
using XVec = Eigen::Matrix<double, kUnknowns, 1>;
using XMat = Eigen::Matrix<double, kUnknowns, kUnknowns>;
using Grad = Eigen::Matrix<double, 3, 1>;
using AD = Eigen::AutoDiffScalar<Grad>;

// Layout of the unknown vector.
constexpr int kD0 = 0;               // rho_d per channel
constexpr int kS0 = 3;               // rho_s per channel
constexpr int kLogR = 6;             // log roughness (the exponent is 1 / roughness)
constexpr int kP = 7;                // normal slope along x
constexpr int kQ = 8;                // normal slope along y
constexpr int kShape0 = 6;           // first of the 3 shape unknowns (the AutoDiff derivatives)
constexpr double kMaxAlbedo = 16.0;  // a box for the colours, far beyond any shader's

struct Shape {
  double roughness, p, q;
};

BrdfParams params_from_x(const XVec& x) {
  BrdfParams p;
  p.lobe = LobeModel::RenderMan;
  for (int c = 0; c < 3; ++c) {
    p.diffuse[c] = x[kD0 + c];
    p.specular[c] = x[kS0 + c];
  }
  p.alpha_t = p.alpha_b = std::exp(x[kLogR]);
  p.normal = to_vec3(slope_normal(x[kP], x[kQ]));
  p.tangent_angle = 0.0;
  return p;
}

XVec x_from(const Shape& shape, const Rgb& rho_d, const Rgb& rho_s) {
  XVec x;
  for (int c = 0; c < 3; ++c) {
    x[kD0 + c] = std::clamp(rho_d[c], 0.0, kMaxAlbedo);
    x[kS0 + c] = std::clamp(rho_s[c], 0.0, kMaxAlbedo);
  }
  x[kLogR] = std::log(shape.roughness);
  x[kP] = shape.p;
  x[kQ] = shape.q;
  return x;
}

class RenderManProblem {
 public:
  explicit RenderManProblem(const std::vector<PackedSample>& samples) : samples_(samples) {}

  double cost(const XVec& x) const {
    const V3<double> n = slope_normal(x[kP], x[kQ]);
    const double exponent = std::exp(-x[kLogR]);
    const Rgb rho_d = x.segment<3>(kD0).array(), rho_s = x.segment<3>(kS0).array();
    double sum = 0.0;
    for (const PackedSample& k : samples_) {
      const RenderManTerms<double> t = renderman_terms(k.l, k.v, n, exponent);
      const Rgb r = rho_d * t.diffuse + rho_s * t.specular - k.y;
      sum += k.w * r.square().sum();
    }
    return 0.5 * sum;
  }

  double linearize(const XVec& x, XMat& jtj, XVec& jtr) const {
    const AD log_r(x[kLogR], 3, 0), p(x[kP], 3, 1), q(x[kQ], 3, 2);
    const AD exponent = exp(-log_r);
    const V3<AD> n = normalized(V3<AD>{p, q, AD(1.0)});
    jtj.setZero();
    jtr.setZero();
    double sum = 0.0;
    XVec row;
    for (const PackedSample& k : samples_) {
      const RenderManTerms<AD> t = renderman_terms(k.l, k.v, n, exponent);
      const double d = t.diffuse.value(), s = t.specular.value();
      const double sw = std::sqrt(k.w);
      for (int c = 0; c < 3; ++c) {
        const double a = x[kD0 + c], b = x[kS0 + c];
        row.setZero();
        row[kD0 + c] = d;
        row[kS0 + c] = s;
        row.segment<3>(kShape0) = a * t.diffuse.derivatives() + b * t.specular.derivatives();
        row *= sw;
        const double r = sw * (a * d + b * s - k.y[c]);
        jtj.noalias() += row * row.transpose();
        jtr.noalias() += row * r;
        sum += r * r;
      }
    }
    return 0.5 * sum;
  }

 private:
  const std::vector<PackedSample>& samples_;
};

// Exact minimiser of sum w (a D + b S - y)^2 over a, b >= 0 from the Gram sums: the unconstrained
// optimum when it is feasible, else the better of the two edges' clamped optima.
std::array<double, 2> solve_quadrant(const ColourGram& g, double& cost) {
  const double det = g.dd * g.ss - g.ds * g.ds;
  if (det > 1e-14 * std::max(1e-300, g.dd * g.ss)) {
    const double a = (g.dy * g.ss - g.sy * g.ds) / det, b = (g.sy * g.dd - g.dy * g.ds) / det;
    if (a >= 0 && b >= 0) {
      cost = g.cost(a, b);
      return {a, b};
    }
  }
  const std::array<double, 2> only_b{0.0, g.ss > 0 ? std::max(0.0, g.sy / g.ss) : 0.0};
  const std::array<double, 2> only_a{g.dd > 0 ? std::max(0.0, g.dy / g.dd) : 0.0, 0.0};
  const double cb = g.cost(only_b[0], only_b[1]), ca = g.cost(only_a[0], only_a[1]);
  cost = std::min(ca, cb);
  return ca <= cb ? only_a : only_b;
}

// The exact colours for a fixed shape; returns 1/2 the weighted squared residual.
double colours_for(const std::vector<PackedSample>& samples, const Shape& shape, Rgb& rho_d, Rgb& rho_s) {
  const V3<double> n = slope_normal(shape.p, shape.q);
  const double exponent = 1.0 / shape.roughness;
  return best_colours(
      samples,
      [&](const PackedSample& k) {
        const RenderManTerms<double> t = renderman_terms(k.l, k.v, n, exponent);
        return std::array<double, 2>{t.diffuse, t.specular};
      },
      solve_quadrant, rho_d, rho_s);
}

}  // namespace

FitResult fit_renderman_texel(const std::vector<PackedSample>& packed, std::span<const BrdfSample> samples,
                              const FitOptions& options) {
  XVec lower, upper;
  lower.setZero();
  upper.setConstant(kMaxAlbedo);
  lower[kLogR] = std::log(options.min_roughness);
  upper[kLogR] = std::log(options.max_roughness);
  lower[kP] = lower[kQ] = -options.max_slope;
  upper[kP] = upper[kQ] = options.max_slope;
  const auto clamp_roughness = [&](double r) { return std::clamp(r, options.min_roughness, options.max_roughness); };

  const RenderManProblem problem(packed);
  const double good_cost = options.good_enough * options.good_enough * signal_cost(packed);
  FitResult result;
  double best_cost = INFINITY;
  XVec best_x = x_from(Shape{clamp_roughness(0.1), 0.0, 0.0}, Rgb::Zero(), Rgb::Zero());
  const auto run = [&](XVec x) {
    const BoundedLmReport report = bounded_lm<kUnknowns>(problem, x, lower, upper, options.lm);
    ++result.lm_runs;
    result.lm_iterations += report.iterations;
    if (report.final_cost < best_cost) {
      best_cost = report.final_cost;
      best_x = x;
      result.converged = report.converged;
    }
  };

  // A warm start first; where it already reproduces the samples, it is the answer.
  std::vector<std::array<double, 2>> normals;
  if (const BrdfParams* w = options.warm_start) {
    double p = 0.0, q = 0.0;
    if (slopes_of(w->normal, options.max_slope, p, q)) {
      const Shape shape{clamp_roughness(w->alpha_t), p, q};
      Rgb rho_d, rho_s;
      colours_for(packed, shape, rho_d, rho_s);
      run(x_from(shape, rho_d, rho_s));
      normals.push_back({p, q});
    }
  }
  if (!(best_cost <= good_cost)) {
    // Normal guesses: the robust diffuse fit's, the reference normal, the half vector of the sample
    // most above the diffuse prediction.
    const auto add_normal = [&](const Vec3& n) {
      double p, q;
      if (!slopes_of(n, options.max_slope, p, q)) return;
      const Vec3 m = Vec3(p, q, 1.0).normalized();
      for (const auto& e : normals)
        if (Vec3(e[0], e[1], 1.0).normalized().dot(m) > std::cos(1e-2)) return;  // the same guess
      normals.push_back({p, q});
    };
    const Vec3 a = robust_diffuse_fit(packed);
    const double rho_guess = a.norm();
    const Vec3 n_diffuse = rho_guess > 0.0 ? Vec3(a / rho_guess) : Vec3::UnitZ();
    add_normal(n_diffuse);
    add_normal(Vec3::UnitZ());
    std::size_t most_above = 0;
    double best_excess = -INFINITY;
    for (std::size_t k = 0; k < packed.size(); ++k) {
      const PackedSample& s = packed[k];
      const double nl = std::max(0.0, n_diffuse.x() * s.l.x + n_diffuse.y() * s.l.y + n_diffuse.z() * s.l.z);
      const double excess = s.y.mean() - rho_guess * nl;
      if (excess > best_excess) best_excess = excess, most_above = k;
    }
    const PackedSample& s = packed[most_above];
    const Vec3 h(s.l.x + s.v.x, s.l.y + s.v.y, s.l.z + s.v.z);
    if (h.norm() > 1e-9) add_normal(h.normalized());

    struct Candidate {
      Shape shape;
      Rgb rho_d, rho_s;
      double cost;
    };
    std::vector<Candidate> candidates;
    for (const auto& n : normals)
      for (const double r : {0.02, 0.05, 0.1, 0.2, 0.5}) {
        Candidate c{Shape{clamp_roughness(r), n[0], n[1]}, Rgb::Zero(), Rgb::Zero(), 0.0};
        c.cost = colours_for(packed, c.shape, c.rho_d, c.rho_s);
        candidates.push_back(c);
      }
    std::sort(candidates.begin(), candidates.end(),
              [](const Candidate& x, const Candidate& y) { return x.cost < y.cost; });
    result.candidates = static_cast<int>(candidates.size());
    const int starts = std::min<int>(options.warm_start ? std::max(options.warm_lm_starts, 1) : options.lm_starts,
                                     static_cast<int>(candidates.size()));
    for (int i = 0; i < starts && !(best_cost <= good_cost); ++i)
      run(x_from(candidates[std::size_t(i)].shape, candidates[std::size_t(i)].rho_d, candidates[std::size_t(i)].rho_s));
  }
  result.params = canonical(params_from_x(best_x));
  result.cost = best_cost;
  result.fit_error = relative_rms(result.params, samples);
  return result;
}

}  // namespace svbrdf
