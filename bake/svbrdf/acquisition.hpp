// Acquiring a texel's response to one distant light: which (light, view) directions the shader is
// sampled at, what that cost, and how two strategies are compared at equal error.
//
// The shader side is abstract (TexelShader; material_texel.hpp binds a texel of a surface and a
// material to it). Both methods answer for a distant light of intensity 1 and colour (1, 1, 1)
// from `light` (towards the light), seen from `view` (towards the eye), with no ambient light:
// that is the texel's Ci(l, v) of ward.hpp. Directions are in the reference frame (frame.hpp) of
// the point where the shader is sampled.
#pragma once

#include "svbrdf/directions.hpp"
#include "svbrdf/frame.hpp"
#include "svbrdf/sample.hpp"

#include "sample/area_sample.hpp"
#include "sample/domain.hpp"

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace svbrdf {

// The acquisition domain of one texel, as the adaptive sampler (bake/sample) sees it: six axes,
// each a range of [0, 1] with the provenance group of its input:
//   kTexelU, kTexelV        the sample's position inside the texel, in [0, 1]             Surface
//   kLightTheta, kLightPhi  the light direction's polar angle theta in [0, theta_max] and
//                           azimuth phi in [0, 2 pi] (radians) in the reference frame       Light
//   kViewTheta, kViewPhi    the view direction likewise                                    View
// Angles rather than (cos theta, phi): cos and sin of a narrow angle range are tight in affine
// arithmetic, while sqrt(1 - z^2) near the normal (z = 1) is not. A box's solid angle is
// (cos theta_0 - cos theta_1) (phi_1 - phi_0) (direction_measure below).
inline constexpr int kTexelU = 0, kTexelV = 1, kLightTheta = 2, kLightPhi = 3, kViewTheta = 4, kViewPhi = 5;
inline constexpr int kAcquisitionAxes = 6;

// The direction (sin theta cos phi, sin theta sin phi, cos theta).
Vec3 direction_from_angles(double theta, double phi);
// The solid angle of theta in [theta0, theta1] x phi in [phi0, phi1].
double direction_measure(double theta0, double theta1, double phi0, double phi1);

// Which directions are acquired (both strategies alike): light and view within these angles of the
// reference normal. The view stops short of the horizon by default: a view direction at grazing
// makes faceforward() (every shader's Nf) undecidable for an area sample, whose bounds then join
// both sides, while such views cover almost no pixels of a picture (fit_weights.hpp).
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
  // An area sample of Ci (channels 0..2) over a region of a domain laid out as above (the domain's
  // axis ranges may be narrower than [0, 1]; the region's inputs are domain.axis[d] ranges), by
  // affine arithmetic over the region's inputs: slopes along the six axes, a guaranteed bound,
  // width per provenance group. The directions are relative to the frame at the centre of the
  // region's texel part (the point where the acquisition reads the region's linear part), so the
  // value there means what point() means. Returns false where the shader has no area evaluation.
  virtual bool area(const sample::Domain& domain, const sample::Region& region, sample::AreaSample& out) const = 0;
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
  std::uint64_t area_evaluations = 0;   // TexelShader::area calls
  double seconds = 0.0;                 // wall time inside acquire()
  AcquisitionCounters& operator+=(const AcquisitionCounters& o);
};

// A strategy for one texel: the uniform one below, the adaptive one in adaptive_acquisition.hpp
// (the project's n-dimensional sampler over the texel x light x view domain above, refining with
// TexelShader::area where the bounds are wider than a tolerance: the highlights). Both implement
// this interface, so the comparison below treats them alike.
class DirectionAcquisition {
 public:
  virtual ~DirectionAcquisition() = default;
  virtual std::string name() const = 0;     // "uniform", "adaptive"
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

// The comparison behind the adaptive path: samples and time, adaptive against uniform, at equal
// fit error. The fit error compared is not the error over each strategy's own samples (fewer,
// cleverly placed samples are easier to fit and would flatter either side) but the validation
// error: the relative RMS (sample.hpp) of each fitted texel against one common, dense, independent
// validation set of the shader, averaged over the texels.
struct AcquisitionRun {
  std::string strategy;             // DirectionAcquisition::name()
  std::string setting;              // DirectionAcquisition::setting()
  AcquisitionCounters acquisition;  // summed over texels
  double fit_seconds = 0.0;         // summed over texels
  double fit_error = 0.0;           // mean over texels of the error over the texel's own samples
  double validation_error = 0.0;    // mean over texels of the error over the validation set
  int texels = 0;
};

enum class Bracket {
  inside,       // the uniform sweep reaches the adaptive run's error: interpolated
  below_sweep,  // adaptive is more accurate than every uniform run: the ratios are lower bounds
  above_sweep,  // adaptive is less accurate than every uniform run: the ratios are upper bounds
};

struct EqualErrorComparison {
  double target_error = 0.0;  // the adaptive run's validation error
  Bracket bracket = Bracket::inside;
  double uniform_samples = 0.0;  // samples uniform needs for target_error (log-log interpolation)
  double uniform_seconds = 0.0;  // acquisition + fit time uniform needs for it (same interpolation)
  double sample_ratio = 0.0;     // uniform_samples / adaptive samples
  double time_ratio = 0.0;       // uniform_seconds / adaptive (acquisition + fit) seconds
};

// uniform_sweep: uniform runs at increasing sample counts over the same texels. Between the two
// sweep runs whose validation errors enclose the target, log(samples) and log(seconds) are
// interpolated linearly in log(error). Throws std::invalid_argument on an empty sweep or
// non-positive errors.
EqualErrorComparison compare_at_equal_error(const AcquisitionRun& adaptive,
                                            std::span<const AcquisitionRun> uniform_sweep);

std::string to_string(Bracket b);

}  // namespace svbrdf
