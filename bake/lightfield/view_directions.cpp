#include "lightfield/view_directions.hpp"

#include <algorithm>
#include <cmath>

namespace lightfield {

FaceCoord face_coord(const glm::dvec3& view) {
  // The ray travels along -view; its slab is the face (same tie rule).
  const SlabId face = slab_for_direction(-view);
  const double major = std::abs(view[face.axis]);
  FaceCoord c;
  c.face = face;
  // |v_i| <= |v_k| makes the quotients lie in [-1, 1]; the clamp only removes rounding.
  c.a = std::clamp(view[face_axis_a(face)] / major, -1.0, 1.0);
  c.b = std::clamp(view[face_axis_b(face)] / major, -1.0, 1.0);
  return c;
}

}  // namespace lightfield
