// The per-texel fit of the RenderMan lobe model (renderman_lobe.hpp), called by fit_texel() for
// FitOptions::lobe == LobeModel::RenderMan.
//
// Mostly linear: for a fixed lobe shape (roughness and normal) the colours are a linear least-
// squares problem, per channel two unknowns (rho_d, rho_s >= 0) solved exactly in closed form. So
// the shape is chosen first: a few normals (a robust diffuse-only fit's, the reference normal, the
// half vector of the sample most above the diffuse prediction, a warm start's) times a roughness
// grid, each scored with its exact colours; Levenberg-Marquardt (bounded_lm.hpp) then refines all
// nine unknowns (three rho_d, three rho_s, log roughness, the normal's two slopes) from the best
// candidate, with exact Jacobians (AutoDiffScalar over the three shape unknowns). With a warm start
// (the neighbouring texel's result) the run from it comes first, and when it already reproduces the
// samples within `FitOptions::good_enough` (relative RMS) nothing else runs.
#pragma once

#include "svbrdf/fit.hpp"
#include "svbrdf/fit_support.hpp"

namespace svbrdf {

FitResult fit_renderman_texel(const std::vector<PackedSample>& samples, std::span<const BrdfSample> original,
                              const FitOptions& options);

}  // namespace svbrdf
