#include "scene/world_surface.hpp"

#include <cmath>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/mat3x3.hpp>

namespace bake {

shading::Transform to_shading_transform(const glm::dmat4& m) {
  shading::Transform t;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c)
      t.m[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)] = m[c][r];  // glm is column-major
  return t;
}

WorldSurface::WorldSurface(std::shared_ptr<const surface::TextureSurface> object, const glm::dmat4& world_from_object)
    : object_(std::move(object)) {
  point_ = to_shading_transform(world_from_object);
  identity_ = point_.is_identity();
  const glm::dmat3 linear(world_from_object);
  normal_ = to_shading_transform(glm::dmat4(glm::inverseTranspose(linear)));
  orientation_sign_ = glm::determinant(linear) < 0 ? -1.0 : 1.0;
}

#define SHADEBAKE_X(S)                                                                                \
  surface::Geometry<S> WorldSurface::geometry(surface::PieceId piece, const S& s, const S& t) const { \
    return to_world(object_->geometry(piece, s, t));                                                  \
  }                                                                                                   \
  surface::Geometry<S> WorldSurface::geometry(surface::PieceId piece, const S& s, const S& t,         \
                                              surface::Derivatives need) const {                      \
    return to_world(object_->geometry(piece, s, t, need));                                            \
  }
SHADEBAKE_FOR_EACH_NUMBER_TYPE(SHADEBAKE_X)
#undef SHADEBAKE_X

surface::TriangleMesh WorldSurface::tessellate(int resolution) const {
  surface::TriangleMesh m = object_->tessellate(resolution);
  if (identity_) return m;
  for (auto& p : m.positions) p = point_.point(p);
  for (auto& n : m.normals) {
    n = normal_.vector(n);
    const double l = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
    if (l > 0) n = shading::Vec3<double>(n.x / l, n.y / l, n.z / l);
  }
  if (orientation_sign_ < 0)  // a mirror turns the winding inside out: keep counter-clockwise = front
    for (std::size_t k = 0; k + 2 < m.indices.size(); k += 3) std::swap(m.indices[k + 1], m.indices[k + 2]);
  return m;
}

}  // namespace bake
