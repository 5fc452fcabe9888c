#pragma once
// The sampled input domain and its regions.
//
// A domain has up to six axes (s, t for textures; two more for the view direction of light fields;
// two more for the light direction of BRDF maps). Each axis is a real input range cut into `cells`
// output cells (texels, direction samples); each cell may be halved `sub_levels` more times. Regions
// are half-open boxes of whole "units" (1/2^sub_levels of a cell), so every region boundary is exact
// in integers and the tree does not depend on floating-point rounding.
#include <array>
#include <cstdint>

namespace sample {

inline constexpr int kMaxAxes = 6;      // UV x light direction x view direction
inline constexpr int kMaxGroups = 16;   // provenance groups (aa::kGroupCount)
inline constexpr int kMaxChannels = 4;  // RGBA
inline constexpr int kMaxDepth = 64;    // per-level statistics size; real trees are far shallower

// One input of the sampled function.
struct Axis {
  std::int64_t cells = 1;  // output cells along this axis (texels along s, ...)
  double lo = 0.0;         // the real input range the axis covers
  double hi = 1.0;
  int group = 0;  // provenance group of the axis's input symbol (splitting follows it)
};

struct Domain {
  int axes = 2;
  std::array<Axis, kMaxAxes> axis{};
  int sub_levels = 0;  // how many times a cell may still be halved (sub-texel levels)

  std::int64_t units_per_cell() const { return std::int64_t{1} << sub_levels; }
  std::int64_t units(int d) const { return axis[d].cells << sub_levels; }
  std::int64_t cell_count() const {
    std::int64_t n = 1;
    for (int d = 0; d < axes; ++d) n *= axis[d].cells;
    return n;
  }
};

// A box of units, half-open: [lo[d], hi[d]) on each axis. depth = splits from the root.
struct Region {
  std::array<std::int64_t, kMaxAxes> lo{};
  std::array<std::int64_t, kMaxAxes> hi{};
  int depth = 0;

  std::int64_t span(int d) const { return hi[d] - lo[d]; }
};

// The whole domain as one region.
Region root_region(const Domain& domain);

// Number of cells the region touches (partially or wholly).
std::int64_t cells_touched(const Domain& domain, const Region& region);

// Whether the region is a single unit on every axis (it can no longer be split).
bool is_finest(const Domain& domain, const Region& region);

// Whether the region is at least one cell wide on every axis (it then covers whole cells only).
bool covers_whole_cells(const Domain& domain, const Region& region);

// The region's input range on axis d in the form the evaluator builds its input symbol from:
// x = centre + half_width * e with e in [-1, 1], where e is the exact affine image of the unit
// coordinate, e = (2u - lo - hi) / (hi - lo). `error` bounds the rounding of centre and half_width
// (zero when the range is exactly representable): the true input lies within x +- error.
struct AxisRange {
  double centre = 0.0;
  double half_width = 0.0;
  double error = 0.0;
  double lo = 0.0;  // the range itself, rounded outward
  double hi = 0.0;
};
AxisRange axis_range(const Domain& domain, const Region& region, int d);

// Position of a unit coordinate in the region's normalised coordinate e in [-1, 1].
double normalised_coordinate(const Region& region, int d, double unit_coordinate);

}  // namespace sample
