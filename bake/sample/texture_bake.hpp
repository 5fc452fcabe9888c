#pragma once
// The texture product: a 2-D domain over (s, t) sampled adaptively into per-texel values, guaranteed
// per-texel bounds and box-filter bounds, then dilated a few texels beyond the charts.
//
// Texel (i, j) covers s in [i/W, (i+1)/W], t in [j/H, (j+1)/H] (t = 0 is the top row, glTF).
#include <array>
#include <cstdint>
#include <vector>

#include "sample/adaptive_sampler.hpp"
#include "sample/area_evaluator.hpp"
#include "sample/coverage.hpp"

namespace sample {

enum class TexelState : std::uint8_t { Empty = 0, Baked = 1, Dilated = 2 };

// RGBA float planes, 4 floats per texel whatever the evaluator's channel count (unused channels 0).
struct TextureBuffers {
  std::int64_t width = 0, height = 0;
  int channels = 4;
  std::vector<float> value;       // the box-filtered estimate
  std::vector<float> lower;       // every value of the shader inside the texel is >= lower
  std::vector<float> upper;       // ... and <= upper (rounded outward to float)
  std::vector<float> mean_lower;  // bound on the texel's box-filtered (mean) value
  std::vector<float> mean_upper;
  std::vector<TexelState> state;
  std::vector<std::uint8_t> depth;  // depth of the deepest leaf that produced the texel

  TextureBuffers(std::int64_t w, std::int64_t h, int channels);
  std::size_t index(std::int64_t i, std::int64_t j) const { return static_cast<std::size_t>(j * width + i); }
  // max over channels of (upper - lower) at a baked texel (the range bound); 0 elsewhere.
  float bound_width(std::int64_t i, std::int64_t j) const;
  std::vector<float> range_width_plane() const;
  // max over channels of (mean_upper - mean_lower) at a baked texel: the guaranteed error of the
  // texel's value (error.exr); 0 elsewhere.
  float mean_width(std::int64_t i, std::int64_t j) const;
  std::vector<float> mean_width_plane() const;
  // One value per texel from a per-texel width above, row-major.
  std::vector<float> plane(float (TextureBuffers::*texel)(std::int64_t, std::int64_t) const) const;
  // Whether a baked texel's mean bound is within the tolerance on every channel (certified).
  bool certified(std::int64_t i, std::int64_t j, const std::array<double, 4>& tolerance) const;
};

// What `bake texture` uses: the tolerance bounds each texel's value (Acceptance::MeanBound),
// texels are halved at most kDefaultSubLevels times and take at most kDefaultTexelBudget area
// samples each below their own.
inline constexpr int kDefaultSubLevels = 8;
inline constexpr int kDefaultTexelBudget = 512;

struct TextureSettings {
  std::int64_t width = 256, height = 256;
  // Sub-texel levels: how often a texel may be halved on each axis (box-filter bounds tighten
  // with each). With Acceptance::MeanBound the sampler's cell_budget limits the pieces taken.
  int sub_levels = 0;
  int dilate = 4;  // texels to grow the result beyond the charts
  SamplerSettings sampler;
};

struct TextureSummary {
  SamplerStats sampler;
  std::int64_t chart_texels = 0;    // texels the chart mask covers (what the sampler may bake)
  std::int64_t covered_texels = 0;  // texels baked (chart texels where the object was found)
  std::int64_t dilated_texels = 0;
  double largest_bound = 0.0;  // max over baked texels of the bound width
  double mean_bound = 0.0;
  double largest_mean_bound = 0.0;  // max over baked texels of the box-filter bound width
  int max_depth = 0;                // the finest depth the sampler was allowed
  std::uint64_t non_finite_texels = 0;
  // Baked texels whose mean bound is within the tolerance on every channel, and the others.
  std::int64_t certified_texels = 0;
  std::int64_t uncertified_texels = 0;
};

// The 2-D domain of a W x H texture: axes s and t, both in provenance group surface_group.
Domain texture_domain(std::int64_t width, std::int64_t height, int sub_levels, int surface_group);

// The finest depth a quadtree over the domain can reach.
int max_depth(const Domain& domain);

// Bakes the evaluator into buffers; coverage null means the whole square is one chart.
TextureSummary bake_texture(const AreaEvaluator& evaluator, const ChartMask* coverage, const TextureSettings& settings,
                            int surface_group, TextureBuffers& out, Progress* progress = nullptr);

// Grows the baked texels `rings` times into empty neighbours (8-neighbourhood, mean of the
// neighbours' values, join of their bounds). Deterministic. Returns the texels filled.
std::int64_t dilate(TextureBuffers& buffers, int rings);

// Rounding a double bound to float without losing it.
float float_down(double x);
float float_up(double x);
// A value estimate to float, saturated at the largest finite float (never infinite).
float float_value(double x);

}  // namespace sample
