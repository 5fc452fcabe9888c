#pragma once
// A surface placed in the world: wraps a surface given in object space and applies the model's
// transform to its geometry (P by the affine map, N and Ng by the inverse transpose, orientation
// flipped by a mirroring transform). Shaders see world space (baked objects are in world
// space). Texture space, pieces and charts are the wrapped surface's.
#include <glm/mat4x4.hpp>
#include <memory>

#include "shading/vec.hpp"
#include "surface/texture_surface.hpp"

namespace bake {

shading::Transform to_shading_transform(const glm::dmat4& m);  // the 3x4 part

class WorldSurface final : public surface::TextureSurface {
 public:
  WorldSurface(std::shared_ptr<const surface::TextureSurface> object, const glm::dmat4& world_from_object);

  std::size_t piece_count() const override { return object_->piece_count(); }
  surface::Rect piece_bounds(surface::PieceId p) const override { return object_->piece_bounds(p); }
  void pieces_overlapping(const surface::Rect& r, std::vector<surface::PieceId>& out) const override {
    object_->pieces_overlapping(r, out);
  }
  std::optional<surface::PieceId> piece_at(double s, double t) const override { return object_->piece_at(s, t); }
  std::vector<std::array<double, 2>> piece_outline(surface::PieceId p) const override {
    return object_->piece_outline(p);
  }
  // Both forms pass on to the wrapped surface, the second with the level of derivatives asked for
  // (a wrapper that only overrode the first would make every shader pay for Derivatives::Normal).
#define SHADEBAKE_X(S)                                                                                     \
  surface::Geometry<S> geometry(surface::PieceId piece, const S& s, const S& t) const override;            \
  surface::Geometry<S> geometry(surface::PieceId piece, const S& s, const S& t, surface::Derivatives need) \
      const override;
  SHADEBAKE_FOR_EACH_NUMBER_TYPE(SHADEBAKE_X)
#undef SHADEBAKE_X
  surface::TriangleMesh tessellate(int resolution) const override;

  const surface::TextureSurface& object() const { return *object_; }
  // Transforms object-space geometry (any number type; used by the overrides and by tests).
  template <class S>
  surface::Geometry<S> to_world(surface::Geometry<S> g) const {
    if (identity_) return g;
    g.P = point_.point(g.P);
    g.N = normal_.vector(g.N);
    g.Ng = normal_.vector(g.Ng);
    g.orientation *= orientation_sign_;
    return g;
  }

 private:
  std::shared_ptr<const surface::TextureSurface> object_;
  shading::Transform point_;
  shading::Transform normal_;  // inverse transpose of the linear part
  double orientation_sign_ = 1.0;
  bool identity_ = true;
};

}  // namespace bake
