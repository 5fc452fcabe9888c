#include "lightfield/leaf_store.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <tuple>

#include "sample/reconstruct.hpp"

namespace lightfield {

LeafForms leaf_forms(const sample::AreaSample& s) {
  LeafForms out;
  for (std::size_t c = 0; c < 4; ++c) {
    const sample::ChannelForm& f = s.channel[c];
    LeafChannel& l = out[c];
    l.centre = f.centre;
    for (std::size_t d = 0; d < kAcquisitionAxes; ++d) l.slope[d] = f.slope[d];
    l.rest = f.rest;
    l.lower = f.lower;
    l.upper = f.upper;
  }
  return out;
}

LeafRecord LeafRecord::from(const sample::Region& region, const sample::AreaSample& joined,
                            std::vector<PieceForms> pieces) {
  LeafRecord r;
  for (int d = 0; d < kAcquisitionAxes; ++d) {
    r.leaf.lo[std::size_t(d)] = region.lo[std::size_t(d)];
    r.leaf.hi[std::size_t(d)] = region.hi[std::size_t(d)];
  }
  r.leaf.channel = leaf_forms(joined);
  if (pieces.size() > 1) r.pieces = std::move(pieces);
  return r;
}

LeafStore::LeafStore(const sample::Domain& domain, std::vector<LeafRecord> records) : domain_(domain) {
  if (domain.axes != kAcquisitionAxes || domain.sub_levels != 0)
    throw std::invalid_argument("LeafStore: expects a 4-axis domain without sub-cell levels");
  std::sort(records.begin(), records.end(), [](const LeafRecord& ra, const LeafRecord& rb) {
    const Leaf &a = ra.leaf, &b = rb.leaf;
    return std::tie(a.lo[1], a.lo[0], a.lo[3], a.lo[2]) < std::tie(b.lo[1], b.lo[0], b.lo[3], b.lo[2]);
  });
  leaves_.reserve(records.size());
  for (LeafRecord& r : records) {
    r.leaf.pieces_begin = std::uint32_t(pieces_.size());
    r.leaf.pieces_count = std::uint32_t(r.pieces.size());
    pieces_.insert(pieces_.end(), r.pieces.begin(), r.pieces.end());
    leaves_.push_back(r.leaf);
  }
  if (leaves_.size() > std::numeric_limits<std::uint32_t>::max()) throw std::length_error("LeafStore: too many leaves");
  const std::int64_t w = domain.axis[0].cells, h = domain.axis[1].cells;
  row_begin_.assign(std::size_t(w * h) + 1, 0);
  for (const Leaf& l : leaves_)
    for (std::int64_t j = l.lo[1]; j < l.hi[1]; ++j)
      for (std::int64_t i = l.lo[0]; i < l.hi[0]; ++i) ++row_begin_[std::size_t(j * w + i) + 1];
  for (std::size_t k = 1; k < row_begin_.size(); ++k) row_begin_[k] += row_begin_[k - 1];
  if (row_begin_.back() > std::numeric_limits<std::uint32_t>::max() - 1)
    throw std::length_error("LeafStore: index too large");
  entries_.resize(row_begin_.back());
  std::vector<std::uint32_t> fill(row_begin_.begin(), row_begin_.end() - 1);
  for (std::size_t n = 0; n < leaves_.size(); ++n) {
    const Leaf& l = leaves_[n];
    for (std::int64_t j = l.lo[1]; j < l.hi[1]; ++j)
      for (std::int64_t i = l.lo[0]; i < l.hi[0]; ++i) entries_[fill[std::size_t(j * w + i)]++] = std::uint32_t(n);
  }
}

namespace {

// Continuous unit coordinate of x on axis d (0 .. units).
double unit_coordinate(const sample::Domain& domain, int d, double x) {
  const sample::Axis& a = domain.axis[std::size_t(d)];
  return (x - a.lo) / (a.hi - a.lo) * double(domain.units(d));
}

}  // namespace

const Leaf* LeafStore::find(const std::array<double, kAcquisitionAxes>& x) const {
  if (leaves_.empty()) return nullptr;
  std::array<std::int64_t, kAcquisitionAxes> cell{};
  for (int d = 0; d < kAcquisitionAxes; ++d) {
    const double u = unit_coordinate(domain_, d, x[std::size_t(d)]);
    if (!(u >= 0.0 && u <= double(domain_.units(d)))) return nullptr;  // outside (or NaN)
    cell[std::size_t(d)] = std::min<std::int64_t>(std::int64_t(std::floor(u)), domain_.units(d) - 1);
  }
  const std::size_t row = std::size_t(cell[1] * domain_.axis[0].cells + cell[0]);
  for (std::uint32_t k = row_begin_[row]; k < row_begin_[row + 1]; ++k) {
    const Leaf& l = leaves_[entries_[k]];
    if (l.lo[2] <= cell[2] && cell[2] < l.hi[2] && l.lo[3] <= cell[3] && cell[3] < l.hi[3]) return &l;
  }
  return nullptr;
}

std::optional<PointValue> LeafStore::evaluate(const std::array<double, kAcquisitionAxes>& x,
                                              std::uint32_t piece) const {
  const Leaf* leaf = find(x);
  if (!leaf) return std::nullopt;
  const LeafForms* forms = &leaf->channel;
  for (std::uint32_t k = leaf->pieces_begin; k < leaf->pieces_begin + leaf->pieces_count; ++k)
    if (pieces_[k].piece == piece) forms = &pieces_[k].channel;
  // The point's place in the leaf's normalised coordinates, as a tiny cell around it.
  sample::CellPlace place;
  for (int d = 0; d < kAcquisitionAxes; ++d) {
    const auto lo = double(leaf->lo[std::size_t(d)]), hi = double(leaf->hi[std::size_t(d)]);
    const double u = std::clamp(unit_coordinate(domain_, d, x[std::size_t(d)]), lo, hi);
    place.centre[std::size_t(d)] = std::clamp((2.0 * u - lo - hi) / (hi - lo), -1.0, 1.0);
    place.half_size[std::size_t(d)] = 1e-9;
  }
  PointValue out;
  for (std::size_t c = 0; c < 4; ++c) {
    const LeafChannel& l = (*forms)[c];
    sample::ChannelForm f;
    f.centre = l.centre;
    for (std::size_t d = 0; d < kAcquisitionAxes; ++d) f.slope[d] = l.slope[d];
    f.rest = l.rest;
    f.lower = l.lower;
    f.upper = l.upper;
    const sample::CellBound b = sample::reconstruct_cell(domain_, f, place);
    out.value[c] = b.value;
    out.bound[c] = std::max(b.upper - b.value, b.value - b.lower);
    if (!(out.bound[c] >= 0.0)) out.bound[c] = std::numeric_limits<double>::infinity();
  }
  return out;
}

}  // namespace lightfield
