// Acquiring a texel's response to one distant light: which (light, view) directions the shader is
// sampled at, what that cost, and how two strategies are compared at equal error.
//
// The shader side is abstract (TexelShader): whoever drives the bake binds a texel of a surface
// and a shader to it (phase B, on the bakeio sampler and the shading branch's shaders). Both
// methods answer for a distant light of intensity 1 and colour (1, 1, 1) from `light` (towards the
// light, world space), seen from `view` (towards the eye, world space), with no ambient light:
// that is the texel's Ci(l, v) of ward.hpp. Directions are sampled in the texel's reference frame
// (frame.hpp) and handed to the shader in world space.
#pragma once

#include "svbrdf/directions.hpp"
#include "svbrdf/frame.hpp"
#include "svbrdf/sample.hpp"

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace svbrdf {

// A box of one texel's acquisition domain: the sub-texel area ([0, 1]^2 = the whole texel) and the
// light and view directions as boxes of the (z, phi) parameterisation of directions.hpp
// (z = cos(theta) in [0, 1], phi in [0, 2 pi) as the fraction w = phi / 2 pi in [0, 1]).
struct UnitBox2 {
  double u0 = 0, u1 = 1, w0 = 0, w1 = 1;
};
struct BrdfDomainBox {
  UnitBox2 texel;  // (s, t) offsets inside the texel
  UnitBox2 light;  // (z, w) of the light direction
  UnitBox2 view;   // (z, w) of the view direction
};

// Guaranteed bounds of Ci over a box (from an affine or interval evaluation of the shader) and the
// value the affine form's linear part reconstructs at the box centre.
struct AreaResponse {
  Rgb lower, upper, centre;
};

class TexelShader {
 public:
  virtual ~TexelShader() = default;
  // Ci at the point `texel_offset` in [0, 1]^2 of the texel (0.5, 0.5 = its centre).
  virtual Rgb point(const Eigen::Vector2d &texel_offset, const Vec3 &light_world,
                    const Vec3 &view_world) const = 0;
  // Bounds over a box of the texel's domain (directions of the box mapped through the texel's
  // reference frame), or nullopt where the shader has no area evaluation.
  virtual std::optional<AreaResponse> area(const BrdfDomainBox &box) const = 0;
};

// What an acquisition spent.
struct AcquisitionCounters {
  std::uint64_t samples = 0;            // samples handed to the fit
  std::uint64_t point_evaluations = 0;  // TexelShader::point calls
  std::uint64_t area_evaluations = 0;   // TexelShader::area calls
  double seconds = 0.0;                 // wall time inside acquire()
  AcquisitionCounters &operator+=(const AcquisitionCounters &o);
};

// A strategy for one texel. The uniform one is below; the adaptive one (issue 6, phase B) refines
// BrdfDomainBoxes with TexelShader::area where the bounds are wider than a tolerance (the
// highlights), on the project's n-dimensional sampler over UV x light x view, and implements this
// same interface so the comparison below treats both alike.
class DirectionAcquisition {
 public:
  virtual ~DirectionAcquisition() = default;
  virtual std::string name() const = 0;      // "uniform", "adaptive"
  virtual std::string setting() const = 0;   // its parameters in words, for tables
  virtual std::vector<BrdfSample> acquire(const TexelFrame &frame, const TexelShader &shader,
                                          AcquisitionCounters &counters) const = 0;
};

struct UniformAcquisitionOptions {
  int light_z = 6, light_phi = 12;  // stratified light set: light_z x light_phi cells
  int view_z = 6, view_phi = 12;    // stratified view set
  std::uint64_t seed = 1;
  bool jitter_in_texel = true;      // each sample at a random point of the texel (else the centre)
};

// Every light of a stratified uniform set with every view of another one (directions.hpp), weight
// 1 each (equal solid angle cells). Samples whose light or view lies below the geometric horizon
// of the reference frame cannot occur (both sets are upper-hemisphere sets).
class UniformAcquisition final : public DirectionAcquisition {
 public:
  explicit UniformAcquisition(const UniformAcquisitionOptions &options);
  std::string name() const override { return "uniform"; }
  std::string setting() const override;
  std::vector<BrdfSample> acquire(const TexelFrame &frame, const TexelShader &shader,
                                  AcquisitionCounters &counters) const override;
  std::size_t samples_per_texel() const { return pairs_.size(); }

 private:
  UniformAcquisitionOptions options_;
  std::vector<DirectionPair> pairs_;
};

// The comparison of issue 6's "Must show 4": samples and time, adaptive against uniform, at equal
// fit error. The fit error compared is not the error over each strategy's own samples (fewer,
// cleverly placed samples are easier to fit and would flatter either side) but the validation
// error: the relative RMS (sample.hpp) of each fitted texel against one common, dense, independent
// validation set of the shader, averaged over the texels.
struct AcquisitionRun {
  std::string strategy;        // DirectionAcquisition::name()
  std::string setting;         // DirectionAcquisition::setting()
  AcquisitionCounters acquisition;  // summed over texels
  double fit_seconds = 0.0;    // summed over texels
  double fit_error = 0.0;      // mean over texels of the error over the texel's own samples
  double validation_error = 0.0;  // mean over texels of the error over the validation set
  int texels = 0;
};

enum class Bracket {
  inside,       // the uniform sweep reaches the adaptive run's error: interpolated
  below_sweep,  // adaptive is more accurate than every uniform run: the ratios are lower bounds
  above_sweep,  // adaptive is less accurate than every uniform run: the ratios are upper bounds
};

struct EqualErrorComparison {
  double target_error = 0.0;     // the adaptive run's validation error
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
EqualErrorComparison compare_at_equal_error(const AcquisitionRun &adaptive,
                                            std::span<const AcquisitionRun> uniform_sweep);

std::string to_string(Bracket b);

}  // namespace svbrdf
