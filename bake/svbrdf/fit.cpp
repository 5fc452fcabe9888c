#include "svbrdf/fit.hpp"

#include "svbrdf/fit_renderman.hpp"
#include "svbrdf/fit_support.hpp"

#include <unsupported/Eigen/AutoDiff>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace svbrdf {
namespace {

constexpr int kUnknowns = 11;
using XVec = Eigen::Matrix<double, kUnknowns, 1>;
using XMat = Eigen::Matrix<double, kUnknowns, kUnknowns>;
using Grad = Eigen::Matrix<double, 5, 1>;
using AD = Eigen::AutoDiffScalar<Grad>;

// Layout of the unknown vector.
constexpr int kD0 = 0;     // d_c, c = 0..2: diffuse share, rho_d = d (1 - s)
constexpr int kS0 = 3;     // s_c = rho_s
constexpr int kLogAt = 6;  // log a_t
constexpr int kLogAb = 7;  // log a_b
constexpr int kP = 8;      // normal slope along x
constexpr int kQ = 9;      // normal slope along y
constexpr int kPsi = 10;   // tangent angle
constexpr int kLobe0 = 6;  // first of the 5 lobe unknowns (the AutoDiff derivatives)

BrdfParams params_from_x(const XVec& x) {
  BrdfParams p;
  for (int c = 0; c < 3; ++c) {
    p.specular[c] = x[kS0 + c];
    p.diffuse[c] = x[kD0 + c] * (1.0 - x[kS0 + c]);
  }
  p.alpha_t = std::exp(x[kLogAt]);
  p.alpha_b = std::exp(x[kLogAb]);
  p.normal = to_vec3(slope_normal(x[kP], x[kQ]));
  p.tangent_angle = x[kPsi];
  return p;
}

// The lobe unknowns of a candidate: roughness pair, normal slopes, tangent angle.
struct Lobe {
  double alpha_t, alpha_b, p, q, psi;
};

XVec x_from(const Lobe& lobe, const Rgb& rho_d, const Rgb& rho_s) {
  XVec x;
  for (int c = 0; c < 3; ++c) {
    double s = std::clamp(rho_s[c], 0.0, 1.0);
    x[kS0 + c] = s;
    x[kD0 + c] = s < 1.0 ? std::clamp(rho_d[c] / (1.0 - s), 0.0, 1.0) : 0.0;
  }
  x[kLogAt] = std::log(lobe.alpha_t);
  x[kLogAb] = std::log(lobe.alpha_b);
  x[kP] = lobe.p;
  x[kQ] = lobe.q;
  x[kPsi] = lobe.psi;
  return x;
}

class TexelProblem {
 public:
  explicit TexelProblem(const std::vector<PackedSample>& samples) : samples_(samples) {}

  double cost(const XVec& x) const {
    LobeFrame<double> f = lobe_frame(slope_normal(x[kP], x[kQ]), x[kPsi]);
    double at = std::exp(x[kLogAt]), ab = std::exp(x[kLogAb]);
    BrdfParams p = params_from_x(x);
    double sum = 0.0;
    for (const PackedSample& k : samples_) {
      WardTerms<double> t = ward_terms(k.l, k.v, f, at, ab);
      Rgb r = p.diffuse * t.diffuse + p.specular * t.specular - k.y;
      sum += k.w * r.square().sum();
    }
    return 0.5 * sum;
  }

  double linearize(const XVec& x, XMat& jtj, XVec& jtr) const {
    AD log_at(x[kLogAt], 5, 0), log_ab(x[kLogAb], 5, 1);
    AD p(x[kP], 5, 2), q(x[kQ], 5, 3), psi(x[kPsi], 5, 4);
    AD at = exp(log_at), ab = exp(log_ab);
    LobeFrame<AD> f = lobe_frame(normalized(V3<AD>{p, q, AD(1.0)}), psi);
    BrdfParams params = params_from_x(x);
    jtj.setZero();
    jtr.setZero();
    double sum = 0.0;
    XVec row;
    for (const PackedSample& k : samples_) {
      WardTerms<AD> t = ward_terms(k.l, k.v, f, at, ab);
      double d = t.diffuse.value(), s = t.specular.value();
      double sw = std::sqrt(k.w);
      for (int c = 0; c < 3; ++c) {
        double share = x[kD0 + c], rho_s = x[kS0 + c];
        row.setZero();
        row[kD0 + c] = (1.0 - rho_s) * d;
        row[kS0 + c] = s - share * d;
        row.segment<5>(kLobe0) = params.diffuse[c] * t.diffuse.derivatives() + rho_s * t.specular.derivatives();
        row *= sw;
        double r = sw * (params.diffuse[c] * d + rho_s * s - k.y[c]);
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

// Exact minimiser of sum w (a D + b S - y)^2 over the triangle a, b >= 0, a + b <= 1, from the
// Gram sums. A convex quadratic on a polygon: the optimum is the unconstrained one when feasible,
// else on an edge, so the interior point and the three clamped edge optima are compared.
std::array<double, 2> solve_triangle(const ColourGram& g, double& cost_out) {
  std::array<std::array<double, 2>, 4> trial;
  int n = 0;
  double det = g.dd * g.ss - g.ds * g.ds;
  if (det > 1e-14 * std::max(1e-300, g.dd * g.ss)) {
    double a = (g.dy * g.ss - g.sy * g.ds) / det, b = (g.sy * g.dd - g.dy * g.ds) / det;
    if (a >= 0 && b >= 0 && a + b <= 1) trial[n++] = {a, b};
  }
  trial[n++] = {0.0, g.ss > 0 ? std::clamp(g.sy / g.ss, 0.0, 1.0) : 0.0};  // a = 0
  trial[n++] = {g.dd > 0 ? std::clamp(g.dy / g.dd, 0.0, 1.0) : 0.0, 0.0};  // b = 0
  // a + b = 1: a = t, b = 1 - t.
  double curvature = g.dd - 2 * g.ds + g.ss;
  double slope = g.ds - g.ss - g.dy + g.sy;
  double t = curvature > 0 ? std::clamp(-slope / curvature, 0.0, 1.0) : 0.0;
  trial[n++] = {t, 1.0 - t};
  double best_cost = INFINITY;
  std::array<double, 2> best{0.0, 0.0};
  for (int i = 0; i < n; ++i) {
    double c = g.cost(trial[i][0], trial[i][1]);
    if (c < best_cost) {
      best_cost = c;
      best = trial[i];
    }
  }
  cost_out = best_cost;
  return best;
}

// Optimal albedos for a fixed lobe; returns 1/2 the weighted squared residual.
double albedos_for(const std::vector<PackedSample>& samples, const LobeFrame<double>& f, double at, double ab,
                   Rgb& rho_d, Rgb& rho_s) {
  return best_colours(
      samples,
      [&](const PackedSample& k) {
        const WardTerms<double> t = ward_terms(k.l, k.v, f, at, ab);
        return std::array<double, 2>{t.diffuse, t.specular};
      },
      solve_triangle, rho_d, rho_s);
}

}  // namespace

BrdfParams best_albedos(const BrdfParams& p, std::span<const BrdfSample> samples) {
  std::vector<PackedSample> packed = pack_samples(samples);
  BrdfParams out = p;
  albedos_for(packed, lobe_frame(p), p.alpha_t, p.alpha_b, out.diffuse, out.specular);
  return out;
}

FitResult fit_texel(std::span<const BrdfSample> samples, const FitOptions& options) {
  std::vector<PackedSample> packed = pack_samples(samples);
  if (!(options.min_roughness > 0.0) || !(options.max_roughness >= options.min_roughness) ||
      !(options.max_slope > 0.0) || options.lm_starts < 1 || options.warm_lm_starts < 0)
    throw std::invalid_argument("svbrdf fit: invalid options");
  if (options.lobe == LobeModel::RenderMan) return fit_renderman_texel(packed, samples, options);

  // 1.-2. Normal guesses.
  std::vector<std::array<double, 2>> normals;
  auto add_normal = [&](const Vec3& n) {
    double p, q;
    if (!slopes_of(n, options.max_slope, p, q)) return;
    Vec3 m = Vec3(p, q, 1.0).normalized();
    for (const auto& e : normals)
      if (Vec3(e[0], e[1], 1.0).normalized().dot(m) > std::cos(1e-2)) return;  // same guess
    normals.push_back({p, q});
  };
  Vec3 a = robust_diffuse_fit(packed);
  double rho_guess = a.norm();
  Vec3 n_diffuse = rho_guess > 0.0 ? Vec3(a / rho_guess) : Vec3::UnitZ();
  add_normal(n_diffuse);
  {
    size_t brightest = 0, most_above = 0;
    double best_y = -INFINITY, best_excess = -INFINITY;
    for (size_t k = 0; k < packed.size(); ++k) {
      const PackedSample& s = packed[k];
      double y = s.y.mean();
      double nl = std::max(0.0, n_diffuse.x() * s.l.x + n_diffuse.y() * s.l.y + n_diffuse.z() * s.l.z);
      double excess = y - rho_guess * nl;
      if (y > best_y) best_y = y, brightest = k;
      if (excess > best_excess) best_excess = excess, most_above = k;
    }
    for (size_t k : {most_above, brightest}) {
      const PackedSample& s = packed[k];
      Vec3 h(s.l.x + s.v.x, s.l.y + s.v.y, s.l.z + s.v.z);
      if (h.norm() > 1e-9) add_normal(h.normalized());
    }
  }
  add_normal(Vec3::UnitZ());

  // 3.-4. Candidates with exact albedos, scored.
  struct Candidate {
    Lobe lobe;
    Rgb rho_d, rho_s;
    double cost;
    int normal;
  };
  std::vector<Candidate> candidates;
  const double grid[] = {0.03, 0.1, 0.3};
  const double angles[] = {0.0, kPi / 4};
  for (int ni = 0; ni < static_cast<int>(normals.size()); ++ni) {
    for (double at : grid)
      for (double ab : grid)
        for (double psi : angles) {
          if (at == ab && psi != 0.0) continue;  // isotropic: the angle does not matter
          Candidate c;
          c.lobe = {std::clamp(at, options.min_roughness, options.max_roughness),
                    std::clamp(ab, options.min_roughness, options.max_roughness), normals[ni][0], normals[ni][1], psi};
          LobeFrame<double> f = lobe_frame(slope_normal(c.lobe.p, c.lobe.q), psi);
          c.cost = albedos_for(packed, f, c.lobe.alpha_t, c.lobe.alpha_b, c.rho_d, c.rho_s);
          c.normal = ni;
          candidates.push_back(c);
        }
  }
  std::sort(candidates.begin(), candidates.end(),
            [](const Candidate& x, const Candidate& y) { return x.cost < y.cost; });
  // The best candidate of each normal guess first, then the next best overall (fewer besides a
  // warm start).
  const int grid_starts = options.warm_start ? options.warm_lm_starts : options.lm_starts;
  std::vector<const Candidate*> starts;
  std::vector<bool> normal_used(normals.size(), false);
  for (const Candidate& c : candidates) {
    if (static_cast<int>(starts.size()) >= grid_starts) break;
    if (!normal_used[c.normal]) {
      normal_used[c.normal] = true;
      starts.push_back(&c);
    }
  }
  for (const Candidate& c : candidates) {
    if (static_cast<int>(starts.size()) >= grid_starts) break;
    if (std::find(starts.begin(), starts.end(), &c) == starts.end()) starts.push_back(&c);
  }

  XVec lower, upper;
  lower.setZero();
  upper.setOnes();
  lower[kLogAt] = lower[kLogAb] = std::log(options.min_roughness);
  upper[kLogAt] = upper[kLogAb] = std::log(options.max_roughness);
  lower[kP] = lower[kQ] = -options.max_slope;
  upper[kP] = upper[kQ] = options.max_slope;
  lower[kPsi] = -INFINITY;
  upper[kPsi] = INFINITY;

  TexelProblem problem(packed);
  FitResult result;
  result.candidates = static_cast<int>(candidates.size());
  double best_cost = INFINITY;
  XVec best_x;
  std::vector<XVec> initial;
  if (const BrdfParams* w = options.warm_start) {
    double p = 0.0, q = 0.0;
    slopes_of(w->normal, options.max_slope, p, q);
    Lobe lobe{std::clamp(w->alpha_t, options.min_roughness, options.max_roughness),
              std::clamp(w->alpha_b, options.min_roughness, options.max_roughness), p, q, w->tangent_angle};
    Rgb rho_d, rho_s;
    albedos_for(packed, lobe_frame(slope_normal(p, q), lobe.psi), lobe.alpha_t, lobe.alpha_b, rho_d, rho_s);
    initial.push_back(x_from(lobe, rho_d, rho_s));
  }
  for (const Candidate* c : starts) initial.push_back(x_from(c->lobe, c->rho_d, c->rho_s));
  for (XVec x : initial) {
    BoundedLmReport report = bounded_lm<kUnknowns>(problem, x, lower, upper, options.lm);
    ++result.lm_runs;
    result.lm_iterations += report.iterations;
    if (report.final_cost < best_cost) {
      best_cost = report.final_cost;
      best_x = x;
      result.converged = report.converged;
    }
  }
  result.params = canonical(params_from_x(best_x));
  result.cost = best_cost;
  result.fit_error = relative_rms(result.params, samples);
  return result;
}

}  // namespace svbrdf
