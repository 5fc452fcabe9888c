// The per-texel fit: weighted nonlinear least squares of one lobe model (brdf_params.hpp) to
// samples. What follows is the Ward model's fit; the RenderMan model's is in fit_renderman.hpp.
//
// Unknowns (11): per channel c a diffuse share d_c and the specular albedo s_c = rho_s_c, both in
// [0, 1], with rho_d_c = d_c * (1 - s_c). This reparameterisation turns "albedos in [0, 1] and
// rho_d + rho_s <= 1" into a box. Then log a_t and log a_b, boxed to the roughness range; the
// normal n = normalize(p, q, 1) with |p|, |q| <= max_slope (tilt below about 71 degrees at the
// default; slopes have no pole at the reference normal, unlike two angles); and the tangent angle
// psi (free, periodic). Minimised: sum_k w_k sum_c (Ci_c(l_k, v_k) - y_kc)^2 with the box-
// constrained Levenberg-Marquardt of bounded_lm.hpp and exact Jacobians (Eigen's AutoDiffScalar
// over the 5 frame/roughness unknowns; the model is linear in the albedos).
//
// Starting values (the fit is not convex in the frame and roughness):
//  1. a robust diffuse-only linear fit Y_k ~ a . l_k (Y = channel mean; Huber-reweighted so that
//     highlights do not pull it) gives a diffuse normal normalize(a);
//  2. the sample that most exceeds that diffuse prediction, and the brightest sample, give two more
//     normal guesses, their half vectors normalize(l + v);
//  3. for every normal guess, a grid of roughness pairs {0.03, 0.1, 0.3}^2 and tangent angles
//     {0, pi/4} (with both orders of the pair this covers lobe orientations 45 degrees apart);
//  4. each candidate gets its optimal albedos from an exact constrained linear least-squares
//     solve (a 2-unknown quadratic programme per channel on the triangle rho_d, rho_s >= 0,
//     rho_d + rho_s <= 1), and the best `lm_starts` candidates (the best of each normal guess
//     first) start a Levenberg-Marquardt run; the lowest final cost wins.
//  5. with a warm start (a neighbour's result, FitOptions::warm_start), one more run starts from
//     it (with its own optimal albedos), and only `warm_lm_starts` grid candidates run besides.
#pragma once

#include "svbrdf/bounded_lm.hpp"
#include "svbrdf/sample.hpp"

#include <span>

namespace svbrdf {

struct FitOptions {
  LobeModel lobe = LobeModel::Ward;  // the model fitted
  double min_roughness = kMinRoughness;
  double max_roughness = kMaxRoughness;
  double max_slope = 2.0;  // |p|, |q| of the normal (p, q, 1)
  int lm_starts = 4;       // Levenberg-Marquardt runs from the best candidates
  BoundedLmOptions lm;
  // Warm start (a neighbouring texel's fit): Levenberg-Marquardt runs from it first, then from
  // only the best `warm_lm_starts` grid candidates (neighbours are usually alike, and when they are
  // not the grid still offers its best guess). Null: the cold start above.
  const BrdfParams* warm_start = nullptr;
  int warm_lm_starts = 1;
  // RenderMan model: a warm start whose fit is within this relative RMS ends the texel's fit.
  double good_enough = 1e-3;
};

struct FitResult {
  BrdfParams params;       // canonical() form
  double fit_error = 0.0;  // relative_rms(params, samples)
  double cost = 0.0;       // 1/2 sum_k w_k sum_c r_kc^2 at params
  int candidates = 0;      // starting candidates scored
  int lm_runs = 0;
  int lm_iterations = 0;   // over all runs
  bool converged = false;  // the winning run met a stopping test
};

// Fits one texel. Throws std::invalid_argument when samples is empty or holds a non-finite value.
FitResult fit_texel(std::span<const BrdfSample> samples, const FitOptions& options = {});

// The optimal albedos for a fixed lobe (frame and roughness in p): exact weighted least squares
// per channel under rho_d, rho_s >= 0, rho_d + rho_s <= 1. Returns p with the albedos replaced.
BrdfParams best_albedos(const BrdfParams& p, std::span<const BrdfSample> samples);

}  // namespace svbrdf
