#include "surface/parametric_surface.hpp"

#include <cmath>
#include <stdexcept>

namespace surface {

std::vector<Rect> grid_atlas(std::size_t n, double gutter) {
  if (n == 0) return {};
  const std::size_t cols = std::size_t(std::ceil(std::sqrt(double(n))));
  const std::size_t rows = (n + cols - 1) / cols;
  const double w = 1.0 / double(cols), h = 1.0 / double(rows);
  if (!(gutter >= 0.0) || 2.0 * gutter >= std::min(w, h))
    throw std::invalid_argument("grid_atlas: gutter too large for the number of charts");
  std::vector<Rect> out;
  for (std::size_t i = 0; i < n; ++i) {
    double col = double(i % cols), row = double(i / cols);
    out.push_back({col * w + gutter, row * h + gutter, (col + 1.0) * w - gutter, (row + 1.0) * h - gutter});
  }
  return out;
}

ParametricSurface::ParametricSurface(std::vector<std::shared_ptr<const Patch>> patches, double gutter)
    : patches_(std::move(patches)), charts_(grid_atlas(patches_.size(), gutter)) {}

ParametricSurface::ParametricSurface(std::vector<std::shared_ptr<const Patch>> patches, std::vector<Rect> charts)
    : patches_(std::move(patches)), charts_(std::move(charts)) {
  if (patches_.size() != charts_.size()) throw std::invalid_argument("ParametricSurface: one chart per patch");
}

void ParametricSurface::pieces_overlapping(const Rect& r, std::vector<PieceId>& out) const {
  for (std::size_t i = 0; i < charts_.size(); ++i)
    if (charts_[i].overlaps(r)) out.push_back(PieceId(i));
}

std::optional<PieceId> ParametricSurface::piece_at(double s, double t) const {
  for (std::size_t i = 0; i < charts_.size(); ++i)
    if (charts_[i].contains(s, t)) return PieceId(i);
  return std::nullopt;
}

#define SHADEBAKE_X(S)                                                                                     \
  Geometry<S> ParametricSurface::geometry(PieceId piece, const S& s, const S& t, Derivatives need) const { \
    const Patch& p = *patches_.at(piece);                                                                  \
    return geometry_with(piece, s, t, [&](const S& u, const S& v) { return p.eval(u, v, need); });         \
  }
SHADEBAKE_FOR_EACH_NUMBER_TYPE(SHADEBAKE_X)
#undef SHADEBAKE_X

TriangleMesh ParametricSurface::tessellate(int resolution) const {
  if (resolution < 1) throw std::invalid_argument("tessellate: resolution must be >= 1");
  TriangleMesh m;
  const int n = resolution;
  for (std::size_t c = 0; c < patches_.size(); ++c) {
    const Rect& r = charts_[c];
    const uint32_t base = uint32_t(m.positions.size());
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        double s = r.s0 + (r.s1 - r.s0) * i / n, t = r.t0 + (r.t1 - r.t0) * j / n;
        Geometry<double> g = geometry(PieceId(c), s, t);
        Vec3<double> N = g.Ng;
        double len = shading::length(N);
        if (!(len > 1e-300)) {
          // Degenerate edge (a pole, the teapot's lid tip): take the normal slightly inside.
          double s2 = r.s0 + (r.s1 - r.s0) * (0.5 + (i / double(n) - 0.5) * 0.999);
          double t2 = r.t0 + (r.t1 - r.t0) * (0.5 + (j / double(n) - 0.5) * 0.999);
          N = geometry(PieceId(c), s2, t2).Ng;
          len = shading::length(N);
        }
        m.positions.push_back(shading::value_of(g.P));
        m.normals.push_back(len > 0 ? N / len : Vec3<double>(0.0, 1.0, 0.0));
        m.texcoords.push_back({s, t});
      }
    const double orient = patches_[c]->orientation();
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        uint32_t a = base + uint32_t(j * (n + 1) + i), b = a + 1, d = a + uint32_t(n + 1), e = d + 1;
        // Counter-clockwise seen from the side N points to.
        if (orient > 0) {
          m.indices.insert(m.indices.end(), {a, b, e, a, e, d});
        } else {
          m.indices.insert(m.indices.end(), {a, e, b, a, d, e});
        }
      }
  }
  return m;
}

std::shared_ptr<ParametricSurface> make_plane_surface(double size_x, double size_z) {
  return std::make_shared<ParametricSurface>(std::vector{make_plane(size_x, size_z)});
}
std::shared_ptr<ParametricSurface> make_sphere_surface(double radius) {
  return std::make_shared<ParametricSurface>(std::vector{make_sphere(radius)});
}
std::shared_ptr<ParametricSurface> make_cylinder_surface(double radius, double height) {
  return std::make_shared<ParametricSurface>(std::vector{make_cylinder(radius, height)});
}
std::shared_ptr<ParametricSurface> make_torus_surface(double major, double minor) {
  return std::make_shared<ParametricSurface>(std::vector{make_torus(major, minor)});
}

}  // namespace surface
