#include "sample/coverage.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace sample {

ChartMask::ChartMask(std::int64_t w, std::int64_t h, std::vector<std::uint8_t> mask)
    : width_(w), height_(h), mask_(std::move(mask)) {
  sat_.assign(static_cast<std::size_t>((w + 1) * (h + 1)), 0);
  for (std::int64_t j = 0; j < h; ++j) {
    std::int64_t row = 0;
    for (std::int64_t i = 0; i < w; ++i) {
      row += mask_[static_cast<std::size_t>(j * w + i)] ? 1 : 0;
      sat_[static_cast<std::size_t>((j + 1) * (w + 1) + i + 1)] =
          sat_[static_cast<std::size_t>(j * (w + 1) + i + 1)] + row;
    }
  }
}

ChartMask ChartMask::full(std::int64_t width, std::int64_t height) {
  return ChartMask(width, height, std::vector<std::uint8_t>(static_cast<std::size_t>(width * height), 1));
}

ChartMask ChartMask::from_texels(std::int64_t width, std::int64_t height, std::vector<std::uint8_t> covered) {
  covered.resize(static_cast<std::size_t>(width * height), 0);
  return ChartMask(width, height, std::move(covered));
}

ChartMask ChartMask::from_states(std::int64_t width, std::int64_t height, std::vector<std::uint8_t> states,
                                 std::shared_ptr<const ChartArea> area) {
  states.resize(static_cast<std::size_t>(width * height), 0);
  ChartMask m(width, height, std::move(states));
  m.area_ = std::move(area);
  return m;
}

ChartMask ChartMask::keep_only(const std::vector<std::uint8_t>& keep) const {
  std::vector<std::uint8_t> states = mask_;
  for (std::size_t k = 0; k < states.size(); ++k)
    if (k >= keep.size() || !keep[k]) states[k] = 0;
  ChartMask m(width_, height_, std::move(states));
  m.area_ = area_;
  return m;
}

std::int64_t ChartMask::count(std::int64_t i0, std::int64_t j0, std::int64_t i1, std::int64_t j1) const {
  const std::int64_t w1 = width_ + 1;
  auto at = [&](std::int64_t i, std::int64_t j) { return sat_[static_cast<std::size_t>(j * w1 + i)]; };
  return at(i1, j1) - at(i0, j1) - at(i1, j0) + at(i0, j0);
}

Overlap ChartMask::classify(const Domain& domain, const Region& region) const {
  const std::int64_t upc = domain.units_per_cell();
  const std::int64_t i0 = region.lo[0] / upc, i1 = (region.hi[0] - 1) / upc + 1;
  const std::int64_t j0 = region.lo[1] / upc, j1 = (region.hi[1] - 1) / upc + 1;
  const std::int64_t n = count(i0, j0, i1, j1);
  if (n == 0) return Overlap::Outside;
  if (n == (i1 - i0) * (j1 - j0)) return Overlap::Inside;
  return Overlap::Partial;
}

ChartMoments ChartMask::piece_moments(const Domain& domain, const Region& region, std::int64_t i,
                                      std::int64_t j) const {
  const std::int64_t upc = domain.units_per_cell();
  std::array<double, 2> lo{}, hi{};
  for (int d = 0; d < 2; ++d) {
    const std::int64_t cell = d == 0 ? i : j;
    const auto units = static_cast<double>(domain.units(d));
    // Unit counts are exact integers and units a power of two times the cells: exact quotients
    // for power-of-two sizes, one rounding otherwise (the centroid bound allows for it).
    lo[static_cast<std::size_t>(d)] = static_cast<double>(std::max(region.lo[d], cell * upc)) / units;
    hi[static_cast<std::size_t>(d)] = static_cast<double>(std::min(region.hi[d], (cell + 1) * upc)) / units;
  }
  return area_->moments(lo[0], lo[1], hi[0], hi[1]);
}

bool box_meets_triangle(const UvTriangle& tri, double s0, double t0, double s1, double t1) {
  // Widen the box a little so that rounding in the projections below can only keep a texel.
  const double pad = 1e-9 * std::max({1.0, std::abs(s0), std::abs(s1), std::abs(t0), std::abs(t1)});
  s0 -= pad, t0 -= pad, s1 += pad, t1 += pad;
  // Box axes.
  if (std::max({tri.s[0], tri.s[1], tri.s[2]}) < s0 || std::min({tri.s[0], tri.s[1], tri.s[2]}) > s1) return false;
  if (std::max({tri.t[0], tri.t[1], tri.t[2]}) < t0 || std::min({tri.t[0], tri.t[1], tri.t[2]}) > t1) return false;
  // Edge normals.
  const double cs[4] = {s0, s1, s1, s0};
  const double ct[4] = {t0, t0, t1, t1};
  for (int e = 0; e < 3; ++e) {
    const int a = e, b = (e + 1) % 3;
    const double ns = -(tri.t[b] - tri.t[a]);
    const double nt = tri.s[b] - tri.s[a];
    if (ns == 0.0 && nt == 0.0) continue;
    double tmin = 0, tmax = 0;
    for (int k = 0; k < 3; ++k) {
      const double p = ns * tri.s[k] + nt * tri.t[k];
      tmin = k == 0 ? p : std::min(tmin, p);
      tmax = k == 0 ? p : std::max(tmax, p);
    }
    double bmin = 0, bmax = 0;
    for (int k = 0; k < 4; ++k) {
      const double p = ns * cs[k] + nt * ct[k];
      bmin = k == 0 ? p : std::min(bmin, p);
      bmax = k == 0 ? p : std::max(bmax, p);
    }
    if (bmax < tmin || bmin > tmax) return false;
  }
  return true;
}

ChartMask ChartMask::from_triangles(const std::vector<UvTriangle>& triangles, std::int64_t width, std::int64_t height) {
  std::vector<std::uint8_t> mask(static_cast<std::size_t>(width * height), 0);
  const auto w = static_cast<double>(width), h = static_cast<double>(height);
  for (const UvTriangle& tri : triangles) {
    const double area2 = (tri.s[1] - tri.s[0]) * (tri.t[2] - tri.t[0]) - (tri.t[1] - tri.t[0]) * (tri.s[2] - tri.s[0]);
    if (!(std::abs(area2) > 0.0)) continue;  // zero area, or NaN coordinates
    const double smin = std::min({tri.s[0], tri.s[1], tri.s[2]});
    const double smax = std::max({tri.s[0], tri.s[1], tri.s[2]});
    const double tmin = std::min({tri.t[0], tri.t[1], tri.t[2]});
    const double tmax = std::max({tri.t[0], tri.t[1], tri.t[2]});
    if (!std::isfinite(smin) || !std::isfinite(smax) || !std::isfinite(tmin) || !std::isfinite(tmax)) continue;
    // Texels whose closed box may meet the bounding box (one texel of slack each way).
    const auto i0 = static_cast<std::int64_t>(std::clamp(std::floor(smin * w) - 1, 0.0, w - 1));
    const auto i1 = static_cast<std::int64_t>(std::clamp(std::floor(smax * w) + 1, 0.0, w - 1));
    const auto j0 = static_cast<std::int64_t>(std::clamp(std::floor(tmin * h) - 1, 0.0, h - 1));
    const auto j1 = static_cast<std::int64_t>(std::clamp(std::floor(tmax * h) + 1, 0.0, h - 1));
    if (smax < 0 || tmax < 0 || smin > 1 || tmin > 1) continue;
    for (std::int64_t j = j0; j <= j1; ++j)
      for (std::int64_t i = i0; i <= i1; ++i) {
        auto& m = mask[static_cast<std::size_t>(j * width + i)];
        if (m) continue;
        if (box_meets_triangle(tri, static_cast<double>(i) / w, static_cast<double>(j) / h,
                               static_cast<double>(i + 1) / w, static_cast<double>(j + 1) / h))
          m = 1;
      }
  }
  return ChartMask(width, height, std::move(mask));
}

}  // namespace sample
