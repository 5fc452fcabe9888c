#include "scene/chart_coverage.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

namespace bake {

namespace {

using Point = std::array<double, 2>;

double cross(const Point& o, const Point& a, const Point& b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

// Twice the signed area of a polygon.
double signed_area2(const std::vector<Point>& p) {
  double a = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Point &u = p[k], &v = p[(k + 1) % p.size()];
    a += u[0] * v[1] - v[0] * u[1];
  }
  return a;
}

// Whether the convex polygon holds the point (on its edge counts as inside).
bool convex_holds(const std::vector<Point>& poly, double orientation, const Point& q) {
  for (std::size_t k = 0; k < poly.size(); ++k)
    if (orientation * cross(poly[k], poly[(k + 1) % poly.size()], q) < 0.0) return false;
  return true;
}

// Sutherland-Hodgman against one side of the unit square: keep where coordinate `axis` is >= 0
// (keep_above) or <= 1.
std::vector<Point> clip_side(const std::vector<Point>& in, int axis, bool keep_above) {
  std::vector<Point> out;
  if (in.empty()) return out;
  auto inside = [&](const Point& p) { return keep_above ? p[axis] >= 0.0 : p[axis] <= 1.0; };
  const double edge = keep_above ? 0.0 : 1.0;
  for (std::size_t k = 0; k < in.size(); ++k) {
    const Point &a = in[k], &b = in[(k + 1) % in.size()];
    const bool ia = inside(a), ib = inside(b);
    if (ia) out.push_back(a);
    if (ia != ib) {
      const double f = (edge - a[axis]) / (b[axis] - a[axis]);
      Point x{a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1])};
      x[axis] = edge;
      out.push_back(x);
    }
  }
  return out;
}

// The surface's pieces clipped to a rectangle. Coordinates are the rectangle's own ([0, 1] on each
// side), so the shoelace sums add numbers of order one and round by a few ulps each.
class SurfaceChartArea final : public sample::ChartArea {
 public:
  explicit SurfaceChartArea(const surface::TextureSurface& surface) : surface_(surface) {}

  sample::ChartMoments moments(double s0, double t0, double s1, double t1) const override {
    thread_local std::vector<surface::PieceId> pieces;
    pieces.clear();
    surface_.pieces_overlapping(surface::Rect{s0, t0, s1, t1}, pieces);
    double area = 0.0, mx = 0.0, my = 0.0;
    for (const surface::PieceId piece : pieces) {
      std::vector<Point> poly;
      for (const Point& p : surface_.piece_outline(piece))
        poly.push_back({(p[0] - s0) / (s1 - s0), (p[1] - t0) / (t1 - t0)});
      for (int axis = 0; axis < 2; ++axis) {
        poly = clip_side(poly, axis, true);
        poly = clip_side(poly, axis, false);
      }
      if (poly.size() < 3) continue;
      const double a2 = signed_area2(poly);
      const double sign = a2 < 0.0 ? -1.0 : 1.0;
      double px = 0.0, py = 0.0;
      for (std::size_t k = 0; k < poly.size(); ++k) {
        const Point &u = poly[k], &v = poly[(k + 1) % poly.size()];
        const double c = u[0] * v[1] - v[0] * u[1];
        px += (u[0] + v[0]) * c;
        py += (u[1] + v[1]) * c;
      }
      area += sign * a2 / 2.0;
      mx += sign * px / 6.0;
      my += sign * py / 6.0;
    }
    sample::ChartMoments m;
    m.area = std::clamp(area, 0.0, 1.0);
    if (!(area > 0.0)) return m;
    m.centroid = {std::clamp(mx / area, 0.0, 1.0), std::clamp(my / area, 0.0, 1.0)};
    // Each piece's area and moments round by at most ~20 ulps of numbers of order one; the
    // centroid's error is then below 4e-15 per piece divided by the area: 25 times that here.
    m.centroid_error = std::min(1.0, 1e-13 * static_cast<double>(pieces.size()) / area);
    return m;
  }

 private:
  const surface::TextureSurface& surface_;
};

}  // namespace

sample::ChartMask chart_mask(const surface::TextureSurface& surface, std::int64_t width, std::int64_t height) {
  std::vector<std::uint8_t> states(static_cast<std::size_t>(width * height), 0);
  std::vector<surface::PieceId> pieces;
  const auto w = static_cast<double>(width), h = static_cast<double>(height);
  for (std::int64_t j = 0; j < height; ++j)
    for (std::int64_t i = 0; i < width; ++i) {
      pieces.clear();
      const surface::Rect r{static_cast<double>(i) / w, static_cast<double>(j) / h, static_cast<double>(i + 1) / w,
                            static_cast<double>(j + 1) / h};
      surface.pieces_overlapping(r, pieces);
      if (pieces.empty()) continue;
      // Wholly inside one piece: its four corners are.
      const Point corners[4] = {{r.s0, r.t0}, {r.s1, r.t0}, {r.s1, r.t1}, {r.s0, r.t1}};
      bool interior = false;
      for (std::size_t k = 0; k < pieces.size() && !interior; ++k) {
        const std::vector<Point> poly = surface.piece_outline(pieces[k]);
        const double orientation = signed_area2(poly) < 0.0 ? -1.0 : 1.0;
        interior = std::all_of(std::begin(corners), std::end(corners),
                               [&](const Point& c) { return convex_holds(poly, orientation, c); });
      }
      states[static_cast<std::size_t>(j * width + i)] =
          interior ? sample::ChartMask::kInterior : sample::ChartMask::kEdge;
    }
  return sample::ChartMask::from_states(width, height, std::move(states), std::make_shared<SurfaceChartArea>(surface));
}

}  // namespace bake
