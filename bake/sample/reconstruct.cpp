#include "sample/reconstruct.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sample {

namespace {
constexpr double kUnitRoundoff = std::numeric_limits<double>::epsilon() * 0.5;
constexpr double kInf = std::numeric_limits<double>::infinity();

double down(double x) { return std::nextafter(x, -kInf); }
double up(double x) { return std::nextafter(x, kInf); }

// A cell's normalised half-size: a cell spans units_per_cell units of the region's span (capped at
// the region itself when the region is smaller than a cell).
double half_size(const Domain& domain, const Region& region, int d) {
  const auto span = static_cast<double>(region.span(d));
  const auto upc = static_cast<double>(domain.units_per_cell());
  return std::min(upc, span) / span;
}

// Radius of the slopes over a cell plus rest, and a bound on the rounding of the whole
// reconstruction (value and radius). About 4(n + 2) roundings happen, each relative <= u of the
// magnitudes summed; 4(n + 4)u of those magnitudes bounds them all.
struct Radius {
  double slopes = 0.0;
  double rounding = 0.0;
};
Radius radius(const Domain& domain, const ChannelForm& form, const CellPlace& place) {
  Radius r;
  double magnitude = std::abs(form.centre) + form.rest;
  for (int d = 0; d < domain.axes; ++d) {
    r.slopes += std::abs(form.slope[d]) * place.half_size[d];
    magnitude += std::abs(form.slope[d]) * (std::abs(place.centre[d]) + place.half_size[d]);
  }
  r.rounding = 4.0 * (domain.axes + 4) * kUnitRoundoff * magnitude + std::numeric_limits<double>::denorm_min();
  return r;
}
}  // namespace

CellPlace cell_place(const Domain& domain, const Region& region, const std::array<std::int64_t, kMaxAxes>& cell) {
  CellPlace p;
  const std::int64_t upc = domain.units_per_cell();
  for (int d = 0; d < domain.axes; ++d) {
    // The part of the cell inside the region, in units (exact integers), then normalised.
    const std::int64_t a = std::max(region.lo[d], cell[d] * upc);
    const std::int64_t b = std::min(region.hi[d], (cell[d] + 1) * upc);
    const auto span = static_cast<double>(region.span(d));
    p.centre[d] = static_cast<double>(a + b - region.lo[d] - region.hi[d]) / span;
    p.half_size[d] = static_cast<double>(b - a) / span;
  }
  return p;
}

CellBound reconstruct_cell(const Domain& domain, const ChannelForm& form, const CellPlace& place) {
  double value = form.centre;
  for (int d = 0; d < domain.axes; ++d) value += form.slope[d] * place.centre[d];
  const Radius r = radius(domain, form, place);
  CellBound c;
  c.lower = std::max(down(value - (r.slopes + form.rest) - r.rounding), form.lower);
  c.upper = std::min(up(value + (r.slopes + form.rest) + r.rounding), form.upper);
  c.mean_lower = std::max(down(value - form.rest - r.rounding), form.lower);
  c.mean_upper = std::min(up(value + form.rest + r.rounding), form.upper);
  if (!(c.lower <= c.upper)) {  // a NaN somewhere: nothing is known
    c.lower = c.mean_lower = -kInf;
    c.upper = c.mean_upper = kInf;
  }
  c.value = std::isfinite(value) ? std::clamp(value, c.mean_lower, c.mean_upper) : 0.0;
  return c;
}

CellBound reconstruct_cell(const Domain& domain, const ChannelForm& form, const CellPlace& place,
                           const MeanPoint& mean) {
  CellBound c = reconstruct_cell(domain, form, place);
  if (!std::isfinite(c.lower) || !std::isfinite(c.upper)) return c;
  double value = form.centre, slack = 0.0;
  for (int d = 0; d < domain.axes; ++d) {
    value += form.slope[d] * mean.at[d];
    slack += std::abs(form.slope[d]) * mean.error[d];
  }
  // The centroid lies inside the cell: the rounding bound of the cell's reconstruction covers
  // this sum too; the slack's own rounding is a few ulps of it.
  const Radius r = radius(domain, form, place);
  slack = up(slack * (1.0 + 8.0 * kUnitRoundoff));
  c.mean_lower = std::max(down(value - form.rest - r.rounding - slack), form.lower);
  c.mean_upper = std::min(up(value + form.rest + r.rounding + slack), form.upper);
  // The mean over any part of the cell lies within the cell's range bound as well.
  c.mean_lower = std::max(c.mean_lower, c.lower);
  c.mean_upper = std::min(c.mean_upper, c.upper);
  if (!(c.mean_lower <= c.mean_upper)) c.mean_lower = c.lower, c.mean_upper = c.upper;  // both hold the mean
  c.value = std::isfinite(value) ? std::clamp(value, c.mean_lower, c.mean_upper) : 0.0;
  return c;
}

namespace {
// Width of value +- (slopes over a cell, if counted, + rest + rounding), capped by the region's own
// bound; +infinity where a NaN is involved (nothing is known). The rounding term depends on the
// cell's position only through |c_d| <= 1: the worst case is used.
double bound_width(const Domain& domain, const Region& region, const ChannelForm& form, bool with_slopes) {
  CellPlace worst;
  for (int d = 0; d < domain.axes; ++d) {
    worst.half_size[d] = half_size(domain, region, d);
    worst.centre[d] = 1.0;
  }
  const Radius r = radius(domain, form, worst);
  const double w = 2.0 * ((with_slopes ? r.slopes : 0.0) + form.rest + r.rounding);
  const double region_width = form.upper - form.lower;
  if (std::isnan(w) || !(region_width >= 0.0)) return kInf;
  return std::min(w, region_width);
}
}  // namespace

double cell_bound_width(const Domain& domain, const Region& region, const ChannelForm& form) {
  return bound_width(domain, region, form, true);
}

double mean_bound_width(const Domain& domain, const Region& region, const ChannelForm& form) {
  return bound_width(domain, region, form, false);
}

ChannelForm join_forms(const ChannelForm& a, const ChannelForm& b, int axes) {
  ChannelForm j;
  j.centre = 0.5 * (a.centre + b.centre);
  double ra = std::abs(a.centre - j.centre) + a.rest, rb = std::abs(b.centre - j.centre) + b.rest;
  double magnitude = std::abs(a.centre) + std::abs(b.centre) + a.rest + b.rest;
  for (int d = 0; d < axes; ++d) {
    j.slope[d] = 0.5 * (a.slope[d] + b.slope[d]);
    ra += std::abs(a.slope[d] - j.slope[d]);
    rb += std::abs(b.slope[d] - j.slope[d]);
    magnitude += std::abs(a.slope[d]) + std::abs(b.slope[d]);
  }
  // Each of the ~3(axes + 2) operations above rounds by at most u of the magnitudes involved.
  j.rest =
      up(std::max(ra, rb) + 4.0 * (axes + 3) * kUnitRoundoff * magnitude) + std::numeric_limits<double>::denorm_min();
  if (std::isnan(j.rest)) j.rest = kInf;
  j.lower = std::min(a.lower, b.lower);
  j.upper = std::max(a.upper, b.upper);
  for (std::size_t g = 0; g < j.group_width.size(); ++g)
    j.group_width[g] = std::max(a.group_width[g], b.group_width[g]);
  return j;
}

void join_into(AreaSample& a, const AreaSample& b, int channels, int axes) {
  for (int c = 0; c < channels; ++c)
    a.channel[static_cast<std::size_t>(c)] =
        join_forms(a.channel[static_cast<std::size_t>(c)], b.channel[static_cast<std::size_t>(c)], axes);
  a.flags |= b.flags;
  a.evaluations += b.evaluations;
}

}  // namespace sample
