#pragma once
// Per-cell values and guaranteed bounds from a region's area sample.
//
// Inside a region the channel lies within centre + sum_d slope[d] e_d +- rest (e_d in [-1, 1]).
// A cell occupies e_d in [c_d - h_d, c_d + h_d], so over the cell the channel lies within
//   (centre + sum_d slope[d] c_d)  +-  (sum_d |slope[d]| h_d + rest),
// intersected with the region's own bound. The box-filtered mean over the cell lies within
//   (centre + sum_d slope[d] c_d)  +-  rest,
// because the linear part averages to its value at the cell centre. Rounding in these few
// operations is bounded and added outward, so the results stay guaranteed.
#include "sample/area_sample.hpp"
#include "sample/domain.hpp"

namespace sample {

struct CellBound {
  double value = 0.0;       // the reconstruction at the cell centre (the box-filtered estimate)
  double lower = 0.0;       // every value inside the cell is >= lower
  double upper = 0.0;       // ... and <= upper
  double mean_lower = 0.0;  // the box-filtered mean over the part of the cell inside the region
  double mean_upper = 0.0;
};

// Where one cell (or the region's part of it, when the region is smaller than a cell) lies in the
// region's normalised coordinates: centre c_d and half-size h_d on each axis.
struct CellPlace {
  std::array<double, kMaxAxes> centre{};
  std::array<double, kMaxAxes> half_size{};
};

// cell: the cell's index on each axis; the region must touch it.
CellPlace cell_place(const Domain& domain, const Region& region, const std::array<std::int64_t, kMaxAxes>& cell);

CellBound reconstruct_cell(const Domain& domain, const ChannelForm& form, const CellPlace& place);

// Where the mean is taken over only a part of the cell (a texel on a chart's edge): that part's
// centroid in the region's normalised coordinates (inside the cell), and a bound on its error on
// each axis. The linear part averages to its value at the centroid.
struct MeanPoint {
  std::array<double, kMaxAxes> at{};
  std::array<double, kMaxAxes> error{};
};
// As above, with value and mean bounds taken at `mean` (lower/upper still bound the whole cell).
CellBound reconstruct_cell(const Domain& domain, const ChannelForm& form, const CellPlace& place,
                           const MeanPoint& mean);

// Width (upper - lower) of the per-cell bound every cell of the region gets; the sampler's
// acceptance test. All cells of a region have the same half-sizes, so this does not depend on
// which cell. Used with the same rounding as reconstruct_cell.
double cell_bound_width(const Domain& domain, const Region& region, const ChannelForm& form);

// Width (mean_upper - mean_lower) of the bound every cell of the region gets on its box-filtered
// mean (a piece of a cell: on the mean over that piece): value +- (rest + rounding), capped by the
// region's own bound. Same rounding as reconstruct_cell; +infinity where a NaN is involved.
double mean_bound_width(const Domain& domain, const Region& region, const ChannelForm& form);

}  // namespace sample
