#pragma once
// Which cells of the first two axes (s, t) belong to the object: texels inside its UV charts, and
// for texels that a chart's edge crosses, how much of them lies on the charts (ChartArea).
// The sampler skips regions that touch no covered cell, and the texture writes covered cells only.
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "sample/domain.hpp"

namespace sample {

enum class Overlap { Outside, Partial, Inside };

struct UvTriangle {
  double s[3];
  double t[3];
};

// The part of a texture-space rectangle that lies on the charts: its area as a fraction of the
// rectangle, and its centroid in the rectangle's own coordinates ([0, 1] on each side), with a
// bound on the centroid's rounding error (same coordinates). The box-filtered value of a texel
// that is only partly on a chart is the mean over that part; the linear part of an affine form
// averages to its value at the centroid, so the centroid is all the bound on the mean needs.
struct ChartMoments {
  double area = 0.0;
  std::array<double, 2> centroid{0.5, 0.5};
  double centroid_error = 0.0;
};

class ChartArea {
 public:
  virtual ~ChartArea() = default;
  virtual ChartMoments moments(double s0, double t0, double s1, double t1) const = 0;
};

class ChartMask {
 public:
  // Every cell covered (parametric surfaces: the whole (s, t) square is one chart).
  static ChartMask full(std::int64_t width, std::int64_t height);
  // Conservative rasterisation: a texel is covered when its closed box meets the triangle.
  // Triangles with zero UV area cover nothing (they have no texels to shade).
  // From one byte per texel (row-major, nonzero = covered).
  static ChartMask from_texels(std::int64_t width, std::int64_t height, std::vector<std::uint8_t> covered);
  static ChartMask from_triangles(const std::vector<UvTriangle>& triangles, std::int64_t width, std::int64_t height);

  std::int64_t width() const { return width_; }
  std::int64_t height() const { return height_; }
  bool covered(std::int64_t i, std::int64_t j) const { return mask_[static_cast<std::size_t>(j * width_ + i)] != 0; }
  // Where a chart's edge may cross the texel, the texture is clipped to the charts with area()
  // (null: every covered texel counts as wholly on its chart, as for from_texels).
  bool on_chart_edge(std::int64_t i, std::int64_t j) const {
    return area_ && mask_[static_cast<std::size_t>(j * width_ + i)] == kEdge;
  }
  const ChartArea* area() const { return area_.get(); }
  // The part of cell (i, j) that the region covers, clipped to the charts (the cell must be on a
  // chart's edge): its area as a fraction of that part, and its centroid in the part's own
  // coordinates. The texture sink weights a piece's mean with it, the sampler its error.
  ChartMoments piece_moments(const Domain& domain, const Region& region, std::int64_t i, std::int64_t j) const;
  // From per-texel states (0 outside, kEdge covered and crossed by a chart's edge, kInterior
  // covered and wholly inside one piece) and the charts' geometry.
  static constexpr std::uint8_t kEdge = 1, kInterior = 2;
  static ChartMask from_states(std::int64_t width, std::int64_t height, std::vector<std::uint8_t> states,
                               std::shared_ptr<const ChartArea> area);
  // The same charts with only the texels where keep is nonzero covered (tests bake a few windows).
  ChartMask keep_only(const std::vector<std::uint8_t>& keep) const;
  std::int64_t covered_count() const { return count(0, 0, width_, height_); }
  // Covered cells in [i0, i1) x [j0, j1), in O(1) from a summed-area table.
  std::int64_t count(std::int64_t i0, std::int64_t j0, std::int64_t i1, std::int64_t j1) const;
  // How the region's cells on axes 0 and 1 meet the mask.
  Overlap classify(const Domain& domain, const Region& region) const;

 private:
  ChartMask(std::int64_t w, std::int64_t h, std::vector<std::uint8_t> mask);
  std::int64_t width_ = 0, height_ = 0;
  std::vector<std::uint8_t> mask_;
  std::vector<std::int64_t> sat_;  // (w+1) x (h+1) prefix sums
  std::shared_ptr<const ChartArea> area_;
};

// Whether the closed axis-aligned box [s0, s1] x [t0, t1] meets the closed triangle (separating
// axis test, widened by a relative epsilon so that rounding can only add texels, never drop one).
bool box_meets_triangle(const UvTriangle& tri, double s0, double t0, double s1, double t1);

}  // namespace sample
