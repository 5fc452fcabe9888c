#include "sample/domain.hpp"

#include <cmath>
#include <limits>

namespace sample {

Region root_region(const Domain& domain) {
  Region r;
  for (int d = 0; d < domain.axes; ++d) {
    r.lo[d] = 0;
    r.hi[d] = domain.units(d);
  }
  return r;
}

std::int64_t cells_touched(const Domain& domain, const Region& region) {
  const std::int64_t upc = domain.units_per_cell();
  std::int64_t n = 1;
  for (int d = 0; d < domain.axes; ++d) {
    const std::int64_t first = region.lo[d] / upc;
    const std::int64_t last = (region.hi[d] - 1) / upc;
    n *= last - first + 1;
  }
  return n;
}

bool is_finest(const Domain& domain, const Region& region) {
  for (int d = 0; d < domain.axes; ++d)
    if (region.span(d) > 1) return false;
  return true;
}

bool covers_whole_cells(const Domain& domain, const Region& region) {
  for (int d = 0; d < domain.axes; ++d)
    if (region.span(d) < domain.units_per_cell()) return false;
  return true;
}

namespace {
bool is_power_of_two(std::int64_t n) { return n > 0 && (n & (n - 1)) == 0; }
}  // namespace

AxisRange axis_range(const Domain& domain, const Region& region, int d) {
  const Axis& axis = domain.axis[d];
  const auto units = static_cast<double>(domain.units(d));  // exact: units < 2^53
  const double width = axis.hi - axis.lo;
  const auto lo = static_cast<double>(region.lo[d]);
  const auto hi = static_cast<double>(region.hi[d]);
  AxisRange r;
  // x(u) = axis.lo + (u / units) * width, so centre = x((lo+hi)/2) and half_width = (hi-lo)/2/units*width.
  r.centre = axis.lo + ((lo + hi) * 0.5 / units) * width;
  r.half_width = ((hi - lo) * 0.5 / units) * width;
  // Exact when the axis is [0, 1] (or any range whose ends and width are exact powers-of-two
  // multiples) and units is a power of two: every step above is then a scaling by 2^k.
  const bool exact = is_power_of_two(domain.units(d)) && axis.lo == 0.0 && axis.hi == 1.0;
  if (!exact) {
    // Each of the few operations above rounds once with relative error <= 2^-53; 16 ulps of the
    // magnitudes involved is a generous bound for all of them together.
    constexpr double u = std::numeric_limits<double>::epsilon() * 0.5;
    r.error = 16.0 * u * (std::abs(axis.lo) + std::abs(width) + std::abs(r.centre) + r.half_width) +
              std::numeric_limits<double>::denorm_min();
  }
  r.lo = std::nextafter(r.centre - r.half_width - r.error, -std::numeric_limits<double>::infinity());
  r.hi = std::nextafter(r.centre + r.half_width + r.error, std::numeric_limits<double>::infinity());
  if (exact) {
    r.lo = lo / units;
    r.hi = hi / units;
  }
  return r;
}

double normalised_coordinate(const Region& region, int d, double unit_coordinate) {
  const auto lo = static_cast<double>(region.lo[d]);
  const auto hi = static_cast<double>(region.hi[d]);
  return (2.0 * unit_coordinate - lo - hi) / (hi - lo);
}

}  // namespace sample
