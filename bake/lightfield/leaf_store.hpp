#pragma once
// The leaves of one hierarchical acquisition over (s, t, a, b), kept so that the resampler can ask
// for the radiance at any point: the leaf that contains it, and the value of its affine form there
// with a guaranteed bound.
//
// Leaves partition the sampled domain (half-open unit boxes), so a point lies in exactly one: the
// one whose boxes contain the unit cell floor(x * units) on every axis. The store indexes leaves by
// the (s, t) cell they touch (compressed rows), and a query scans the few leaves of its cell (one
// per view region there) for the one that holds (a, b).
//
// Pieces: a leaf over several surface pieces (triangles) holds their join, which is valid for
// every one of them, and each piece's own forms, which are tighter (the linear parts of adjacent
// triangles differ, and the join's rest covers the difference); a query names its piece.
//
// Value at a point: the leaf's linear part at the point's normalised coordinates, bounded by
// reconstruct_cell (bake/sample/reconstruct.hpp) over a box of half-size 1e-9 (normalised) around
// it, which covers the rounding of the point's coordinates; the bound is intersected with the
// leaf's own range.
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "sample/area_sample.hpp"
#include "sample/domain.hpp"

namespace lightfield {

inline constexpr int kAcquisitionAxes = 4;  // s, t, a, b

struct LeafChannel {
  double centre = 0;
  std::array<double, kAcquisitionAxes> slope{};
  double rest = 0;
  double lower = 0, upper = 0;
};

using LeafForms = std::array<LeafChannel, 4>;
LeafForms leaf_forms(const sample::AreaSample& sample);

// The form of one surface piece over a leaf (where the leaf overlaps several pieces).
struct PieceForms {
  std::uint32_t piece = 0;
  LeafForms channel{};
};

struct Leaf {
  std::array<std::int64_t, kAcquisitionAxes> lo{}, hi{};  // units (= cells: no sub-cell levels)
  LeafForms channel{};                                    // valid for every piece the leaf overlaps (their join)
  // Where the leaf overlaps several pieces, each piece's own forms (tighter than the join), in
  // LeafStore::piece_forms(); empty for a single piece.
  std::uint32_t pieces_begin = 0, pieces_count = 0;
};

// A leaf as the sampler delivered it, with its per-piece forms.
struct LeafRecord {
  Leaf leaf;
  std::vector<PieceForms> pieces;
  static LeafRecord from(const sample::Region& region, const sample::AreaSample& joined,
                         std::vector<PieceForms> pieces);
};

// Value and bound of every channel at a point: |true - value[c]| <= bound[c].
struct PointValue {
  std::array<double, 4> value{};
  std::array<double, 4> bound{};
};

class LeafStore {
 public:
  LeafStore() = default;
  // `leaves` in any order; they must partition the covered part of the domain. Sorts them (so the
  // store does not depend on the order the sampler's threads delivered them in) and builds the index.
  LeafStore(const sample::Domain& domain, std::vector<LeafRecord> leaves);

  const sample::Domain& domain() const { return domain_; }
  const std::vector<Leaf>& leaves() const { return leaves_; }

  // The leaf holding the point x (domain coordinates: s, t in [0, 1], a, b in [-1, 1]), or null.
  const Leaf* find(const std::array<double, kAcquisitionAxes>& x) const;
  // The value there on `piece`, or empty when no leaf holds the point (outside what was
  // acquired). Uses the piece's own forms where the leaf has them, else the leaf's join.
  std::optional<PointValue> evaluate(const std::array<double, kAcquisitionAxes>& x, std::uint32_t piece) const;
  const std::vector<PieceForms>& piece_forms() const { return pieces_; }

 private:
  sample::Domain domain_;
  std::vector<Leaf> leaves_;
  std::vector<PieceForms> pieces_;
  std::vector<std::uint32_t> row_begin_;  // per (s, t) cell, into entries_; size cells + 1
  std::vector<std::uint32_t> entries_;    // leaf indices
};

}  // namespace lightfield
