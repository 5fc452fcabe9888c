#pragma once
// A triangle mesh (from glTF) baked in UV space. Each triangle with a non-degenerate TEXCOORD_0
// image is one piece; inside it position and normal are affine functions of (s, t):
//   X(s, t) = c + a s + b t,  from the barycentric coordinates of (s, t) in the UV triangle,
// with the coefficients computed once in double (they define the piece). So range types represent
// them exactly (up to rounding). The surface parameters are u = s, v = t; N is the interpolated
// (unnormalised) vertex normal, Ng the face normal of the winding (counter-clockwise = front).
// A uniform grid over the UV bounds finds the triangles overlapping a rectangle or a point.
#include <array>
#include <vector>

#include "surface/texture_surface.hpp"

namespace surface {

// One piece of a MeshSurface: a triangle with a non-degenerate UV image, with position and normal
// as affine functions of (s, t).
struct MeshPiece {
  std::array<std::array<double, 2>, 3> uv;  // texture coordinates of the corners
  Vec3<double> Pc, Pa, Pb;                  // P = Pc + Pa s + Pb t
  Vec3<double> Nc, Na, Nb;                  // N = Nc + Na s + Nb t
  Vec3<double> Ng;                          // unit face normal
  double orientation = 1.0;                 // sign of (Pa x Pb) . Ng
  Rect bounds;
  uint32_t source_triangle = 0;  // index in the input mesh
};

class MeshSurface final : public TextureSurface {
 public:
  explicit MeshSurface(TriangleMesh mesh);

  std::size_t piece_count() const override { return tris_.size(); }
  Rect piece_bounds(PieceId piece) const override { return tris_.at(piece).bounds; }
  void pieces_overlapping(const Rect& r, std::vector<PieceId>& out) const override;
  std::optional<PieceId> piece_at(double s, double t) const override;
  std::vector<std::array<double, 2>> piece_outline(PieceId piece) const override {
    const auto& uv = tris_.at(piece).uv;
    return {uv[0], uv[1], uv[2]};
  }
  using TextureSurface::geometry;
#define SHADEBAKE_X(S) Geometry<S> geometry(PieceId piece, const S& s, const S& t) const override;
  SHADEBAKE_FOR_EACH_NUMBER_TYPE(SHADEBAKE_X)
#undef SHADEBAKE_X
  TriangleMesh tessellate(int resolution) const override { return mesh_; }

  const MeshPiece& piece(PieceId piece) const { return tris_.at(piece); }
  const TriangleMesh& mesh() const { return mesh_; }
  std::size_t skipped_degenerate() const { return skipped_; }

  template <class S>
  Geometry<S> geometry_any(PieceId piece, const S& s, const S& t) const {
    const MeshPiece& T = tris_.at(piece);
    auto affine = [&](double c, double a, double b) { return Dual<S>(s * a + t * b + c, S(a), S(b)); };
    Geometry<S> g;
    g.P = Vec3<Dual<S>>(affine(T.Pc.x, T.Pa.x, T.Pb.x), affine(T.Pc.y, T.Pa.y, T.Pb.y), affine(T.Pc.z, T.Pa.z, T.Pb.z));
    g.N = Vec3<Dual<S>>(affine(T.Nc.x, T.Na.x, T.Nb.x), affine(T.Nc.y, T.Na.y, T.Nb.y), affine(T.Nc.z, T.Na.z, T.Nb.z));
    g.Ng = Vec3<S>(S(T.Ng.x), S(T.Ng.y), S(T.Ng.z));
    g.s = Dual<S>(s, S(1.0), S(0.0));
    g.t = Dual<S>(t, S(0.0), S(1.0));
    g.u = s;
    g.v = t;
    g.orientation = T.orientation;
    return g;
  }

 private:
  void cells_of(const Rect& r, int& i0, int& j0, int& i1, int& j1) const;
  TriangleMesh mesh_;
  std::vector<MeshPiece> tris_;
  std::size_t skipped_ = 0;
  // Grid over [lo, hi] of the UV bounds, grid_n x grid_n cells of triangle lists.
  double lo_s_ = 0, lo_t_ = 0, cell_s_ = 1, cell_t_ = 1;
  int grid_n_ = 1;
  std::vector<std::vector<PieceId>> cells_;
};

// Exact closed-set overlap of a triangle and a rectangle in the plane (separating axes).
bool triangle_overlaps_rect(const std::array<std::array<double, 2>, 3>& tri, const Rect& r);
bool triangle_contains(const std::array<std::array<double, 2>, 3>& tri, double s, double t);

}  // namespace surface
