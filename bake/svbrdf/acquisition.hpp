// Acquiring a texel's response to one distant light: which (light, view) directions the shader is
// sampled at, and what that cost.
//
// The shader side is abstract (TexelShader; material_texel.hpp binds a texel of a surface and a
// material to it). It answers for a distant light of intensity 1 and colour (1, 1, 1)
// from `light` (towards the light), seen from `view` (towards the eye), with no ambient light:
// that is the texel's Ci(l, v) of brdf_params.hpp. Directions are in the reference frame (frame.hpp) of
// the point where the shader is sampled.
#pragma once

#include "svbrdf/directions.hpp"
#include "svbrdf/frame.hpp"
#include "svbrdf/sample.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace svbrdf {

// Which directions are acquired: light and view within these angles of the reference normal. The
// view stops short of the horizon by default: such views cover almost no pixels of a picture
// (fit_weights.hpp).
struct DirectionRange {
  double max_light_deg = 90.0;
  double max_view_deg = 85.0;
};

class TexelShader {
 public:
  virtual ~TexelShader() = default;
  // Ci at the point `texel_offset` in [0, 1]^2 of the texel (0.5, 0.5 = its centre), for
  // directions given in the reference frame *at that point* (frame.hpp): the maps are tangent-
  // space maps that the viewer applies in the frame it interpolates per pixel, so a sample's
  // directions are relative to the frame where it is taken. On a curved surface a fixed world
  // direction is a different local direction at each point of a texel; taking every sample in its
  // own frame keeps the surface's curvature out of the texel's BRDF.
  virtual Rgb point(const Eigen::Vector2d& texel_offset, const Vec3& light_local, const Vec3& view_local) const = 0;
};

// One texel as a whole map needs it: its response (TexelShader) and the parts the fit cannot hold.
class TexelProbe : public TexelShader {
 public:
  virtual Rgb ambient_response() const = 0;  // Ci under an ambient light of intensity 1 alone
  virtual double opacity() const = 0;        // Oi
};

// What an acquisition spent.
struct AcquisitionCounters {
  std::uint64_t samples = 0;            // samples handed to the fit
  std::uint64_t point_evaluations = 0;  // TexelShader::point calls
  double seconds = 0.0;                 // wall time inside acquire()
  AcquisitionCounters& operator+=(const AcquisitionCounters& o);
};

// A strategy for one texel (today the uniform one below; an adaptive one over texel x light x
// view with affine area samples lost to it at equal validation error and was removed:
// bake/svbrdf/README.md, "Acquisition").
class DirectionAcquisition {
 public:
  virtual ~DirectionAcquisition() = default;
  virtual std::string name() const = 0;     // "uniform"
  virtual std::string setting() const = 0;  // its parameters in words, for tables
  virtual std::vector<BrdfSample> acquire(const TexelShader& shader, AcquisitionCounters& counters) const = 0;
};

struct UniformAcquisitionOptions {
  int light_z = 6, light_phi = 12;  // stratified light set: light_z x light_phi cells
  int view_z = 6, view_phi = 12;    // stratified view set
  DirectionRange range;             // cells of equal solid angle within it
  std::uint64_t seed = 1;
  bool jitter_in_texel = true;  // each sample at a random point of the texel (else the centre)
  // With jitter: each sample is the mean of texel_grid x texel_grid points, one at a random place
  // in each cell of a regular grid over the texel, so that it estimates the texel's mean response
  // (its box-filtered BRDF) for that light and view. One point per sample (texel_grid 1) makes
  // the texel's variation look like noise between directions, which the lobe then fits.
  int texel_grid = 1;
  // false: each sample at its own random point of the texel (texel_grid ignored), the old
  // behaviour; right for an independent validation set (a Monte Carlo estimate over texel x
  // directions), wrong for a fit, which then sees the texel's variation as noise.
  bool shared_texel_points = true;
};

// Every light of a stratified uniform set with every view of another one (directions.hpp), weight
// 1 each (equal solid angle cells). Samples whose light or view lies below the geometric horizon
// of the reference frame cannot occur (both sets are upper-hemisphere sets).
class UniformAcquisition final : public DirectionAcquisition {
 public:
  explicit UniformAcquisition(const UniformAcquisitionOptions& options);
  std::string name() const override { return "uniform"; }
  std::string setting() const override;
  std::vector<BrdfSample> acquire(const TexelShader& shader, AcquisitionCounters& counters) const override;
  std::size_t samples_per_texel() const { return pairs_.size(); }

 private:
  UniformAcquisitionOptions options_;
  std::vector<DirectionPair> pairs_;
};

}  // namespace svbrdf
