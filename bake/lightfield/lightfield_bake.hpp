#pragma once
// The light-field product end to end, for one shaded mesh:
//   1. visibility: cast every ray the resampler will cast (slab samples and, with the
//      interpolation estimate, cell centres) and mark, per view face and side, the (s, t) cells
//      they hit;
//   2. hierarchical acquisition over those cells x view direction (acquisition.hpp);
//   3. resampling into slabs (resample.hpp) with the acquisition as the radiance source: each
//      sample gets the acquired value at (hit piece, s, t, view direction) and R = its bound plus
//      the rounding to the value format; G estimates the interpolation error;
//   4. block compression (optional, compress_lightfield.hpp);
//   5. brute force (optional): the same slabs with the shader evaluated directly for every
//      sample's ray, and the error of the hierarchical result against it.
// Without the acquisition (`acquire` false) the slabs are that brute force itself: every sample's
// ray shaded directly (point samples, R = the rounding only), no visibility pass, no comparison.
// A hit that the acquisition does not hold (texture coordinates outside [0, 1]^2) is shaded
// directly and counted (`direct_fallbacks`).
#include <cstdint>
#include <optional>

#include "lightfield/acquisition.hpp"
#include "lightfield/compress_lightfield.hpp"
#include "lightfield/container.hpp"
#include "lightfield/resample.hpp"
#include "lightfield/shading_scene.hpp"

namespace lightfield {

struct LightFieldBakeOptions {
  AcquisitionSettings acquisition;
  ResampleOptions resample;  // grid, camera distance, value format, which slabs
  bool acquire = true;       // false: no acquisition, every slab sample shaded directly
  bool brute_force = true;   // with the acquisition: also shade every sample directly and compare
  bool compress = false;     // block-compress the slabs (resample.value_format should then be rgba32f)
};

// Hierarchical against brute force, over every slab sample (both with the same rays).
struct BruteForceComparison {
  std::uint64_t samples = 0;
  std::uint64_t covered = 0;             // samples whose ray hits the mesh
  double max_abs_error = 0;              // max over samples and channels of |hierarchical - brute|
  double mean_abs_error = 0;             // mean over covered samples of the max over channels
  double rms_error = 0;                  // over covered samples and the four channels
  std::uint64_t outside_bound = 0;       // samples with |hier - brute| > R_hier + R_brute (must be 0)
  double max_bound = 0, mean_bound = 0;  // R of the hierarchical samples (covered)
};

struct LightFieldBakeStats {
  // Visibility pass.
  ResampleStats visibility;
  // Acquisition.
  double acquisition_seconds = 0;
  std::uint64_t area_samples = 0;
  std::uint64_t acquisition_evaluations = 0;  // shader evaluations over regions
  std::uint32_t flags = 0;
  // Resampling from the acquisition.
  ResampleStats resample;
  std::uint64_t direct_fallbacks = 0;  // hits shaded directly (not acquired)
  std::uint64_t unshaded_hits = 0;     // hits on triangles without a piece (shown transparent)
  // Brute force (zero when not run).
  bool brute_force_run = false;
  ResampleStats brute_force;
  BruteForceComparison comparison;
  std::optional<CompressionStats> compression;

  double hierarchical_seconds() const { return visibility.seconds + acquisition_seconds + resample.seconds; }
};

struct LightFieldBake {
  LightField field;
  std::optional<Acquisition> acquisition;
  LightFieldBakeStats stats;
};

LightFieldBake bake_light_field(const ShadingScene& scene, const LightFieldBakeOptions& options);

// The comparison of two light fields with the same grid and slabs (a = hierarchical, b = brute).
BruteForceComparison compare_fields(const LightField& hierarchical, const LightField& brute);

}  // namespace lightfield
