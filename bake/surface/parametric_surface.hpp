#pragma once
// A surface made of parametric patches, each mapped to a rectangular chart of texture space.
// The atlas lays the charts out on a grid of ceil(sqrt(n)) columns with a gutter of `gutter`
// (texture units) inside each grid cell, so the baker can dilate into it. In chart c with
// rectangle [s0, s1] x [t0, t1]:  u = (s - s0) / (s1 - s0),  v = (t - t0) / (t1 - t0).
#include <memory>
#include <vector>

#include "surface/patch.hpp"
#include "surface/texture_surface.hpp"

namespace surface {

// Grid layout of n charts (row-major, first chart top-left).
std::vector<Rect> grid_atlas(std::size_t n, double gutter);

class ParametricSurface final : public TextureSurface {
 public:
  // One chart per patch. gutter defaults to 1/256 of texture space.
  explicit ParametricSurface(std::vector<std::shared_ptr<const Patch>> patches, double gutter = 1.0 / 256.0);
  ParametricSurface(std::vector<std::shared_ptr<const Patch>> patches, std::vector<Rect> charts);

  std::size_t piece_count() const override { return patches_.size(); }
  Rect piece_bounds(PieceId piece) const override { return charts_.at(piece); }
  void pieces_overlapping(const Rect& r, std::vector<PieceId>& out) const override;
  std::optional<PieceId> piece_at(double s, double t) const override;
  using TextureSurface::geometry;
#define SHADEBAKE_X(S)                                                         \
  Geometry<S> geometry(PieceId piece, const S& s, const S& t) const override { \
    return geometry(piece, s, t, Derivatives::Normal);                         \
  }                                                                            \
  Geometry<S> geometry(PieceId piece, const S& s, const S& t, Derivatives need) const override;
  SHADEBAKE_FOR_EACH_NUMBER_TYPE(SHADEBAKE_X)
#undef SHADEBAKE_X
  TriangleMesh tessellate(int resolution) const override;

  const Patch& patch(PieceId piece) const { return *patches_.at(piece); }
  const std::vector<Rect>& charts() const { return charts_; }

  // Geometry for any number type, given a patch evaluation function (used by the overrides and by
  // tests with MPFR floats through the concrete ShapePatch).
  template <class S, class EvalPatch>
  Geometry<S> geometry_with(PieceId piece, const S& s, const S& t, EvalPatch&& eval) const {
    const Rect& c = charts_.at(piece);
    const double w = c.s1 - c.s0, h = c.t1 - c.t0;
    Geometry<S> g;
    g.u = (s - c.s0) / w;
    g.v = (t - c.t0) / h;
    PatchPoint<S> p = eval(g.u, g.v);
    g.P = p.P;
    g.N = p.N;
    g.Ng = shading::value_of(p.N);
    g.s = Dual<S>(s, S(w), S(0.0));
    g.t = Dual<S>(t, S(0.0), S(h));
    g.du_per_ds = 1.0 / w;
    g.dv_per_dt = 1.0 / h;
    g.orientation = patches_[piece]->orientation();
    return g;
  }

 private:
  std::vector<std::shared_ptr<const Patch>> patches_;
  std::vector<Rect> charts_;
};

// Single-patch surfaces, one chart each.
std::shared_ptr<ParametricSurface> make_plane_surface(double size_x = 2.0, double size_z = 2.0);
std::shared_ptr<ParametricSurface> make_sphere_surface(double radius = 1.0);
std::shared_ptr<ParametricSurface> make_cylinder_surface(double radius = 1.0, double height = 2.0);
std::shared_ptr<ParametricSurface> make_torus_surface(double major = 1.0, double minor = 0.35);

}  // namespace surface
