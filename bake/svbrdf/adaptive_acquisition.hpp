// Adaptive acquisition of one texel's response on the project's n-dimensional area sampler
// (bake/sample): the six-axis domain of acquisition.hpp (texel area x light hemisphere x view
// hemisphere), each region evaluated as one affine area sample (TexelShader::area) and split, by
// provenance, along the inputs that make its bound wider than the tolerance. Highlights (narrow in
// the light and view directions) are refined; smooth, diffuse parts are accepted as large regions
// whose linear part describes them.
//
// The domain and the two grids. The fit's base grid has `*_cells` cells on each light and view
// (theta, phi) axis and one cell on the texel axes. The sampler's cells are finer: each base cell cut
// 2^sub_levels times along each direction axis, and the texel cut 2^texel_levels times along s
// and t (texel_area; otherwise the texel axes are its centre, zero width, and sub-texel variation
// is not averaged in). These fine cells are where refinement stops. A region is accepted when the
// non-linear remainder of its affine forms is within the tolerance (the sampler's
// Acceptance::LinearRemainder: 2 rest <= tolerance on R, G and B): its linear part then reproduces
// the shader within tolerance / 2 everywhere in it, which is what the samples read. (The texture's
// per-cell test would also ask the shader to vary by less than the tolerance across a cell, which
// a Lambertian texel's cosine does not at any useful cell size.) Splits follow the provenance of
// the remainder (each axis's own linear term is taken out of its group's width).
//
// From region results to fit samples (what the fit sees, and with which weight):
//  - A leaf covering whole base cells gives one sample per base cell, at its centre: the value is
//    the leaf's linear part there (within `rest` of the shader), the directions those of the
//    centre's (theta, phi). A leaf smaller than a base cell (where the sampler refined) gives one sample
//    at its own centre. So smooth parts of the domain give the base grid, highlights more.
//  - A leaf still wider than the tolerance (at the finest cells, or one the sampler could not
//    split further) gives a point sample of the shader at the same places instead: its linear
//    part could be off by its whole rest, and the point value is exact.
//  - Weight = the place's volume in the domain (its share of texel x light x view), so the
//    weighted sum over samples approximates the integral of the squared residual over the domain
//    whatever the refinement; the weights of one texel sum to 1.
#pragma once

#include "svbrdf/acquisition.hpp"

#include "sample/adaptive_sampler.hpp"

namespace svbrdf {

struct AdaptiveAcquisitionOptions {
  int light_z_cells = 4, light_w_cells = 8;  // base grid of the light (theta, phi) axes
  int view_z_cells = 4, view_w_cells = 8;    // base grid of the view (theta, phi) axes
  int sub_levels = 2;                        // fine cells: base cells halved this often per axis
  double tolerance = 1.0 / 32;               // 2 x the non-linear remainder, on each of R, G, B
  bool texel_area = true;                    // the texel axes span the texel (else its centre)
  int texel_levels = 1;                      // fine cells of the texel: 2^texel_levels per side
  DirectionRange range;                      // the directions acquired (acquisition.hpp)
};

class AdaptiveAcquisition final : public DirectionAcquisition {
 public:
  explicit AdaptiveAcquisition(const AdaptiveAcquisitionOptions& options);
  std::string name() const override { return "adaptive"; }
  std::string setting() const override;
  // Throws std::runtime_error when the shader has no area evaluation.
  std::vector<BrdfSample> acquire(const TexelShader& shader, AcquisitionCounters& counters) const override;

  // The domain acquire() samples (exposed for tests).
  sample::Domain domain() const;
  const AdaptiveAcquisitionOptions& options() const { return options_; }
  // The sampler's statistics of the last acquire() on this thread (levels, area samples).
  static const sample::SamplerStats& last_stats();

 private:
  AdaptiveAcquisitionOptions options_;
};

}  // namespace svbrdf
