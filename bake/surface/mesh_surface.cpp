#include "surface/mesh_surface.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace surface {

namespace {
double orient2d(const std::array<double, 2>& a, const std::array<double, 2>& b, double s, double t) {
  return (b[0] - a[0]) * (t - a[1]) - (b[1] - a[1]) * (s - a[0]);
}
}  // namespace

bool triangle_contains(const std::array<std::array<double, 2>, 3>& tri, double s, double t) {
  double d0 = orient2d(tri[0], tri[1], s, t), d1 = orient2d(tri[1], tri[2], s, t), d2 = orient2d(tri[2], tri[0], s, t);
  bool has_neg = d0 < 0 || d1 < 0 || d2<0, has_pos = d0> 0 || d1 > 0 || d2 > 0;
  return !(has_neg && has_pos);
}

bool triangle_overlaps_rect(const std::array<std::array<double, 2>, 3>& tri, const Rect& r) {
  // Axes of the rectangle.
  double smin = std::min({tri[0][0], tri[1][0], tri[2][0]}), smax = std::max({tri[0][0], tri[1][0], tri[2][0]});
  double tmin = std::min({tri[0][1], tri[1][1], tri[2][1]}), tmax = std::max({tri[0][1], tri[1][1], tri[2][1]});
  if (smax < r.s0 || smin > r.s1 || tmax < r.t0 || tmin > r.t1) return false;
  // Edge normals of the triangle.
  const double cs[4] = {r.s0, r.s1, r.s1, r.s0}, ct[4] = {r.t0, r.t0, r.t1, r.t1};
  for (int e = 0; e < 3; ++e) {
    const auto& a = tri[e];
    const auto& b = tri[(e + 1) % 3];
    const auto& c = tri[(e + 2) % 3];
    double side_c = orient2d(a, b, c[0], c[1]);
    if (side_c == 0) continue;  // degenerate
    bool all_outside = true;
    for (int k = 0; k < 4 && all_outside; ++k) {
      double d = orient2d(a, b, cs[k], ct[k]);
      if ((side_c > 0 && d >= 0) || (side_c < 0 && d <= 0)) all_outside = false;
    }
    if (all_outside) return false;
  }
  return true;
}

MeshSurface::MeshSurface(TriangleMesh mesh) : mesh_(std::move(mesh)) {
  const auto& P = mesh_.positions;
  const auto& N = mesh_.normals;
  const auto& UV = mesh_.texcoords;
  if (UV.size() != P.size() || N.size() != P.size())
    throw std::invalid_argument("MeshSurface: positions, normals and texcoords must have equal counts");
  for (std::size_t f = 0; f < mesh_.triangle_count(); ++f) {
    uint32_t i0 = mesh_.indices[3 * f], i1 = mesh_.indices[3 * f + 1], i2 = mesh_.indices[3 * f + 2];
    if (i0 >= P.size() || i1 >= P.size() || i2 >= P.size())
      throw std::invalid_argument("MeshSurface: index out of range");
    MeshPiece T;
    T.uv = {UV[i0], UV[i1], UV[i2]};
    double s0 = UV[i0][0], t0 = UV[i0][1];
    double e1s = UV[i1][0] - s0, e1t = UV[i1][1] - t0, e2s = UV[i2][0] - s0, e2t = UV[i2][1] - t0;
    double det = e1s * e2t - e2s * e1t;
    double scale = std::max({std::abs(e1s), std::abs(e1t), std::abs(e2s), std::abs(e2t)});
    Vec3<double> face = shading::cross(P[i1] - P[i0], P[i2] - P[i0]);
    double face_len = shading::length(face);
    if (!(std::abs(det) > 1e-14 * scale * scale) || !(scale > 0) || !(face_len > 0)) {
      ++skipped_;
      continue;
    }
    // Barycentric coordinates as affine functions of (s, t).
    double a1 = e2t / det, b1 = -e2s / det, a2 = -e1t / det, b2 = e1s / det;
    double c1 = -(a1 * s0 + b1 * t0), c2 = -(a2 * s0 + b2 * t0);
    auto fit = [&](const Vec3<double>& x0, const Vec3<double>& x1, const Vec3<double>& x2, Vec3<double>& c,
                   Vec3<double>& a, Vec3<double>& b) {
      Vec3<double> d1 = x1 - x0, d2 = x2 - x0;
      a = d1 * a1 + d2 * a2;
      b = d1 * b1 + d2 * b2;
      c = x0 + d1 * c1 + d2 * c2;
    };
    fit(P[i0], P[i1], P[i2], T.Pc, T.Pa, T.Pb);
    fit(N[i0], N[i1], N[i2], T.Nc, T.Na, T.Nb);
    T.Ng = face / face_len;
    T.orientation = shading::dot(shading::cross(T.Pa, T.Pb), T.Ng) < 0 ? -1.0 : 1.0;
    T.bounds = {std::min({UV[i0][0], UV[i1][0], UV[i2][0]}), std::min({UV[i0][1], UV[i1][1], UV[i2][1]}),
                std::max({UV[i0][0], UV[i1][0], UV[i2][0]}), std::max({UV[i0][1], UV[i1][1], UV[i2][1]})};
    T.source_triangle = uint32_t(f);
    tris_.push_back(T);
  }
  // The grid.
  if (tris_.empty()) return;
  double ls = tris_[0].bounds.s0, lt = tris_[0].bounds.t0, hs = tris_[0].bounds.s1, ht = tris_[0].bounds.t1;
  for (const auto& T : tris_) {
    ls = std::min(ls, T.bounds.s0);
    lt = std::min(lt, T.bounds.t0);
    hs = std::max(hs, T.bounds.s1);
    ht = std::max(ht, T.bounds.t1);
  }
  grid_n_ = std::clamp(int(std::sqrt(double(tris_.size()))), 1, 512);
  lo_s_ = ls;
  lo_t_ = lt;
  cell_s_ = std::max(hs - ls, 1e-12) / grid_n_;
  cell_t_ = std::max(ht - lt, 1e-12) / grid_n_;
  cells_.assign(std::size_t(grid_n_) * grid_n_, {});
  for (std::size_t k = 0; k < tris_.size(); ++k) {
    int i0, j0, i1, j1;
    cells_of(tris_[k].bounds, i0, j0, i1, j1);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) cells_[std::size_t(j) * grid_n_ + i].push_back(PieceId(k));
  }
}

void MeshSurface::cells_of(const Rect& r, int& i0, int& j0, int& i1, int& j1) const {
  auto cell = [](double x, double lo, double w, int n) {
    double c = std::floor((x - lo) / w);
    return int(std::clamp(c, 0.0, double(n - 1)));
  };
  i0 = cell(r.s0, lo_s_, cell_s_, grid_n_);
  i1 = cell(r.s1, lo_s_, cell_s_, grid_n_);
  j0 = cell(r.t0, lo_t_, cell_t_, grid_n_);
  j1 = cell(r.t1, lo_t_, cell_t_, grid_n_);
}

void MeshSurface::pieces_overlapping(const Rect& r, std::vector<PieceId>& out) const {
  if (tris_.empty()) return;
  int i0, j0, i1, j1;
  cells_of(r, i0, j0, i1, j1);
  const std::size_t first = out.size();
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i)
      for (PieceId k : cells_[std::size_t(j) * grid_n_ + i])
        if (tris_[k].bounds.overlaps(r) && triangle_overlaps_rect(tris_[k].uv, r)) out.push_back(k);
  std::sort(out.begin() + std::ptrdiff_t(first), out.end());
  out.erase(std::unique(out.begin() + std::ptrdiff_t(first), out.end()), out.end());
}

std::optional<PieceId> MeshSurface::piece_at(double s, double t) const {
  if (tris_.empty()) return std::nullopt;
  int i0, j0, i1, j1;
  cells_of(Rect{s, t, s, t}, i0, j0, i1, j1);
  for (PieceId k : cells_[std::size_t(j0) * grid_n_ + i0])
    if (tris_[k].bounds.contains(s, t) && triangle_contains(tris_[k].uv, s, t)) return k;
  return std::nullopt;
}

#define SHADEBAKE_X(S) \
  Geometry<S> MeshSurface::geometry(PieceId piece, const S& s, const S& t) const { return geometry_any(piece, s, t); }
SHADEBAKE_FOR_EACH_NUMBER_TYPE(SHADEBAKE_X)
#undef SHADEBAKE_X

}  // namespace surface
