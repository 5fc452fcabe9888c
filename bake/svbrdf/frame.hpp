// The texel reference frame: where a texel's BRDF parameters are expressed.
//
// From the surface at the texel: N0 = the shading normal (unit, world space, before any bump a
// shader applies), T0 = dP/ds made orthogonal to N0 and normalised (the direction of increasing
// texture coordinate s), B0 = N0 x T0. Reference coordinates (x, y, z) = components along
// (T0, B0, N0). The fitted normal and tangent angle (ward.hpp) are relative to this frame, so the
// maps are tangent-space maps; the viewer rebuilds (T0, B0, N0) per pixel from the mesh's
// interpolated normal and dP/ds (for the glTF copy: TANGENT = (T0, w = +1), so glTF's bitangent
// N x T * w equals B0).
#pragma once

#include "svbrdf/brdf_params.hpp"

#include <Eigen/Geometry>

namespace svbrdf {

class TexelFrame {
 public:
  // Identity: reference coordinates are world coordinates.
  TexelFrame() = default;

  // From the shading normal and dP/ds (any length, not parallel to the normal). Throws
  // std::invalid_argument on a degenerate pair.
  static TexelFrame from_normal_tangent(const Vec3& normal, const Vec3& dp_ds);

  const Vec3& tangent() const { return t_; }
  const Vec3& bitangent() const { return b_; }
  const Vec3& normal() const { return n_; }

  Vec3 to_local(const Vec3& world) const { return {t_.dot(world), b_.dot(world), n_.dot(world)}; }
  Vec3 to_world(const Vec3& local) const { return local.x() * t_ + local.y() * b_ + local.z() * n_; }

 private:
  Vec3 t_ = Vec3::UnitX(), b_ = Vec3::UnitY(), n_ = Vec3::UnitZ();
};

// Ci for world-space directions (l towards the light, v towards the eye).
inline Rgb radiance_world(const BrdfParams& p, const TexelFrame& frame, const Vec3& l_world, const Vec3& v_world) {
  return radiance(p, frame.to_local(l_world), frame.to_local(v_world));
}

}  // namespace svbrdf
