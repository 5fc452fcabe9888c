// Levenberg-Marquardt for small least-squares problems with box constraints.
//
// Why not Eigen's unsupported LevenbergMarquardt: it has no bounds, and the fit needs them (albedos
// in [0, 1], roughness in its range, the normal's tilt). Reparameterising bounds away (sigmoids)
// stalls where the truth sits on a bound (rho_s = 0 for a matte texel). So this is the textbook
// method (Marquardt's scaled damping, step accepted only when the cost falls) plus an active set:
// a coordinate that sits on a bound while the descent direction points out of the box is held
// fixed for that step, the others are solved for, and the step is clipped to the box. N is small
// (the texel fit has 11 unknowns), so the normal equations are formed densely and solved with
// Eigen's LDLT.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <algorithm>
#include <cmath>

namespace svbrdf {

struct BoundedLmOptions {
  int max_iterations = 200;       // accepted or rejected steps together
  double step_tolerance = 1e-10;  // stop when max |dx_i| <= tol * (1 + max |x_i|)
  double cost_tolerance = 1e-9;   // ... or when 3 accepted steps in a row lower the cost by less
  double initial_lambda = 1e-3;   //     than this fraction
};

struct BoundedLmReport {
  int iterations = 0;
  bool converged = false;  // a stopping test was met (not the iteration cap)
  double initial_cost = 0.0;
  double final_cost = 0.0;
};

// Problem: double cost(const Vec &x) const;  (1/2 sum of squared residuals)
//          double linearize(const Vec &x, Mat &jtj, Vec &jtr) const;  (returns the cost at x)
template <int N, class Problem>
BoundedLmReport bounded_lm(const Problem& problem, Eigen::Matrix<double, N, 1>& x,
                           const Eigen::Matrix<double, N, 1>& lower, const Eigen::Matrix<double, N, 1>& upper,
                           const BoundedLmOptions& options = {}) {
  using Vec = Eigen::Matrix<double, N, 1>;
  using Mat = Eigen::Matrix<double, N, N>;
  x = x.cwiseMax(lower).cwiseMin(upper);
  Mat jtj;
  Vec jtr;
  double cost = problem.linearize(x, jtj, jtr);
  BoundedLmReport report;
  report.initial_cost = cost;
  double lambda = options.initial_lambda;
  int small_decreases = 0;
  while (report.iterations < options.max_iterations) {
    if (cost == 0.0) {
      report.converged = true;
      break;
    }
    // Active set: held at a bound where -gradient points outwards.
    Eigen::Matrix<int, N, 1> free_index;
    int free_count = 0;
    for (int i = 0; i < N; ++i) {
      bool held = (x[i] <= lower[i] && jtr[i] > 0.0) || (x[i] >= upper[i] && jtr[i] < 0.0);
      if (!held) free_index[free_count++] = i;
    }
    if (free_count == 0) {
      report.converged = true;
      break;
    }
    double max_diag = jtj.diagonal().maxCoeff();
    double floor = 1e-9 * max_diag + 1e-300;
    Eigen::MatrixXd m(free_count, free_count);
    Eigen::VectorXd rhs(free_count);
    for (int a = 0; a < free_count; ++a) {
      rhs[a] = -jtr[free_index[a]];
      for (int b = 0; b < free_count; ++b) m(a, b) = jtj(free_index[a], free_index[b]);
    }
    for (int a = 0; a < free_count; ++a) m(a, a) += lambda * std::max(m(a, a), floor);
    Eigen::VectorXd step = m.ldlt().solve(rhs);
    Vec candidate = x;
    for (int a = 0; a < free_count; ++a) candidate[free_index[a]] += step[a];
    candidate = candidate.cwiseMax(lower).cwiseMin(upper);
    ++report.iterations;
    double moved = (candidate - x).cwiseAbs().maxCoeff();
    if (!(moved > options.step_tolerance * (1.0 + x.cwiseAbs().maxCoeff()))) {
      report.converged = true;
      break;
    }
    double candidate_cost = problem.cost(candidate);
    if (candidate_cost < cost) {
      double decrease = (cost - candidate_cost) / cost;
      x = candidate;
      cost = problem.linearize(x, jtj, jtr);
      lambda = std::max(lambda / 3.0, 1e-12);
      small_decreases = decrease < options.cost_tolerance ? small_decreases + 1 : 0;
      if (small_decreases >= 3) {
        report.converged = true;
        break;
      }
    } else {
      lambda *= 4.0;
      if (lambda > 1e16) {
        report.converged = true;  // no descent left at any damping: a (constrained) minimum
        break;
      }
    }
  }
  report.final_cost = cost;
  return report;
}

}  // namespace svbrdf
