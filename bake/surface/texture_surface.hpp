#pragma once
// Where the shading inputs come from. Every surface maps texture space (s, t) in [0, 1]^2 (glTF
// TEXCOORD_0, t = 0 at the top image row) to its pieces: the rectangular charts of a parametric
// surface's patches, or the TEXCOORD_0 triangles of a glTF mesh. Inside one piece the geometry is
// an exact function of (s, t) over any number type S; the sampler evaluates each piece that a
// region overlaps and joins (or splits first), and skips regions outside every chart.
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "shading/dual.hpp"
#include "shading/number_types.hpp"
#include "shading/vec.hpp"
#include "surface/triangle_mesh.hpp"

namespace surface {

using shading::Dual;
using shading::Vec3;

// A closed rectangle of texture space.
struct Rect {
  double s0 = 0, t0 = 0, s1 = 1, t1 = 1;
  bool overlaps(const Rect& o) const { return s0 <= o.s1 && o.s0 <= s1 && t0 <= o.t1 && o.t0 <= t1; }
  bool contains(double s, double t) const { return s0 <= s && s <= s1 && t0 <= t && t <= t1; }
};

using PieceId = uint32_t;

// How much geometry a shader needs (the sampler passes the material's level): TexcoordsOnly gives
// s, t, u, v and leaves P, N, Ng zero; None gives P and N values (their derivative parts are 0);
// Position adds dPdu and dPdv; Normal also the derivatives of N (for calculatenormal of a
// displaced P). Cheaper levels skip real work on parametric surfaces; meshes always provide
// everything (their geometry is affine, its derivatives constants).
enum class Derivatives : uint8_t { TexcoordsOnly = 0, None = 1, Position = 2, Normal = 3 };

// The geometry at texture coordinates (s, t) on one piece, with derivatives with respect to the
// surface parameters (u, v) of that piece.
template <class S>
struct Geometry {
  Vec3<Dual<S>> P;         // position
  Vec3<Dual<S>> N;         // shading normal (outward, not necessarily unit)
  Vec3<S> Ng;              // geometric normal (outward, not necessarily unit)
  Dual<S> s, t;            // texture coordinates as functions of (u, v)
  S u, v;                  // the piece's surface parameters
  double du_per_ds = 1.0;  // du = ds * du_per_ds (the chart's scale)
  double dv_per_dt = 1.0;
  double orientation = 1.0;  // sign of (dPdu x dPdv) . N
};

class TextureSurface {
 public:
  virtual ~TextureSurface() = default;

  virtual std::size_t piece_count() const = 0;
  // The bounding rectangle of a piece in texture space.
  virtual Rect piece_bounds(PieceId piece) const = 0;
  // Appends the pieces that overlap the closed rectangle r (exact for triangles, no false
  // positives beyond touching).
  virtual void pieces_overlapping(const Rect& r, std::vector<PieceId>& out) const = 0;
  // The piece containing the point (s, t), if any (on shared edges, one of them).
  virtual std::optional<PieceId> piece_at(double s, double t) const = 0;

  // The piece's domain in texture space as a convex polygon, counter-clockwise or clockwise
  // (a chart's rectangle by default; a mesh's UV triangle). Texels are clipped to it, so that a
  // texel's box-filtered value is the mean over the part of it that lies on the charts.
  virtual std::vector<std::array<double, 2>> piece_outline(PieceId piece) const {
    const Rect r = piece_bounds(piece);
    return {{r.s0, r.t0}, {r.s1, r.t0}, {r.s1, r.t1}, {r.s0, r.t1}};
  }

  bool outside_all_charts(const Rect& r) const {
    std::vector<PieceId> tmp;
    pieces_overlapping(r, tmp);
    return tmp.empty();
  }
  bool outside_all_charts(double s, double t) const { return !piece_at(s, t).has_value(); }

  // The geometry of a piece at (s, t); s and t may lie a little outside the piece (the piece's
  // formula extends smoothly), so a region can be evaluated whole. The three-argument form gives
  // everything (Derivatives::Normal); the four-argument form may skip what `need` leaves out, and
  // by default (a surface that only overrides the first, such as a wrapper) gives everything too.
  // Classes that override one of them add `using TextureSurface::geometry;`.
#define SHADEBAKE_GEOMETRY_VIRTUAL(S)                                                           \
  virtual Geometry<S> geometry(PieceId piece, const S& s, const S& t) const = 0;                \
  virtual Geometry<S> geometry(PieceId piece, const S& s, const S& t, Derivatives need) const { \
    (void)need;                                                                                 \
    return geometry(piece, s, t);                                                               \
  }
  SHADEBAKE_FOR_EACH_NUMBER_TYPE(SHADEBAKE_GEOMETRY_VIRTUAL)
#undef SHADEBAKE_GEOMETRY_VIRTUAL

  // A triangle mesh of the surface with TEXCOORD_0 (parametric surfaces: `resolution` quads
  // along each side of each chart; meshes: the mesh itself).
  virtual TriangleMesh tessellate(int resolution) const = 0;
};

}  // namespace surface
