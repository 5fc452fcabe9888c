// A whole parameter map: every covered texel acquired (any DirectionAcquisition), weighted
// (fit_weights.hpp) and fitted (fit.hpp), in parallel over tiles with warm starts, then dilated.
//
// Parallelism and determinism: the map is cut into square tiles of `tile` texels; TBB runs tiles
// in parallel, and inside a tile texels are visited row by row, each fit warm-started from the
// previous texel fitted in the tile (neighbours are usually alike, so Levenberg-Marquardt starts
// near the answer and fewer cold starts are needed). Every result depends only on the tile
// layout, never on the thread count or schedule: the maps are the same for any --threads.
//
// Texels the fit cannot use are left uncovered (coverage 0) and counted: a texel whose centre
// lies outside every chart (the conservative chart mask also marks texels that only touch a chart),
// a degenerate reference frame (dP/ds vanishing at a pole or apex), or no finite sample. Samples
// with a non-finite radiance (a shader undefined at a point, e.g. brushed at an apex) are dropped
// and counted.
#pragma once

#include "svbrdf/acquisition.hpp"
#include "svbrdf/fit.hpp"
#include "svbrdf/fit_weights.hpp"
#include "svbrdf/maps.hpp"

#include "sample/adaptive_sampler.hpp"

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>

namespace svbrdf {

// Makes the probe of texel (i, j), or throws std::invalid_argument where the texel cannot be
// fitted (its centre outside the charts, a degenerate frame).
using TexelFactory = std::function<std::unique_ptr<TexelProbe>(int i, int j)>;

struct MapFitOptions {
  int tile = 8;     // tile side in texels
  int threads = 0;  // 0: all cores
  bool warm_start = true;
  FitWeighting weighting;
  FitOptions fit;  // its warm_start is set per texel
};

struct MapFitStats {
  AcquisitionCounters acquisition;  // summed over texels (seconds: summed thread time)
  double fit_seconds = 0.0;         // summed thread time
  std::uint64_t lm_runs = 0, lm_iterations = 0;
  std::int64_t texels_fitted = 0;
  std::int64_t texels_skipped = 0;  // covered by the chart mask but not fittable (see above)
  std::uint64_t non_finite_samples = 0;
  double wall_seconds = 0.0;
  int threads = 0;
};

// Progress: the sampler's counter type (cells = texels here), for bake's progress bar.
using MapFitProgress = sample::Progress;

// covered: width x height bytes, row-major (row 0 = t = 0), nonzero = inside a chart.
SvbrdfMaps fit_map(int width, int height, const std::vector<std::uint8_t>& covered, const TexelFactory& texels,
                   const DirectionAcquisition& acquisition, const MapFitOptions& options, MapFitStats& stats,
                   MapFitProgress* progress = nullptr);

// The lobe model for a whole map (`--lobe auto`): a sample of covered texels (up to `texels`,
// evenly spread over the covered ones in row order) is acquired and fitted with each model, cold
// started; the model whose mean fit error (maps' definition: over all acquired samples) is lower
// wins, RenderMan on a tie (it is cheaper to fit and to display). Deterministic.
struct LobeTrial {
  LobeModel chosen = LobeModel::RenderMan;
  int texels = 0;
  double ward_error = 0.0, renderman_error = 0.0;  // mean fit error over the sampled texels
  double seconds = 0.0;                            // wall time of the trial
};
LobeTrial choose_lobe_model(int width, int height, const std::vector<std::uint8_t>& covered, const TexelFactory& texels,
                            const DirectionAcquisition& acquisition, const MapFitOptions& options,
                            int trial_texels = 48);

// Grows the maps `rings` texels beyond the fitted texels: an unfilled texel next to filled ones
// (8-neighbourhood) takes all parameters, ambient and opacity of the filled neighbour with the
// lowest fit error (ties: the first in a fixed neighbour order). Parameters are copied, not
// averaged: an average of two lobes (tangent angles across the canonical wrap, say) is not a lobe
// of either. Coverage stays 0 there. Returns the number of texels filled.
std::int64_t dilate(SvbrdfMaps& maps, int rings);

}  // namespace svbrdf
