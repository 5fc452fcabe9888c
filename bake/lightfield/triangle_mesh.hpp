#pragma once
// A triangle mesh in world space, the geometry the light-field resampler casts rays against.
// Loaders (glTF, parametric surfaces) fill it; it has no opinion on where the data came from.
// Double precision, like surface::TriangleMesh (what the surfaces tessellate into), so that an
// adapter copies without rounding.
#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "lightfield/slab_geometry.hpp"

namespace lightfield {

struct TriangleMesh {
  std::vector<glm::dvec3> positions;   // world space
  std::vector<glm::dvec3> normals;     // per vertex; empty: the geometric normal is used
  std::vector<glm::dvec2> texcoords;   // per vertex TEXCOORD_0; empty: (0, 0)
  std::vector<std::uint32_t> indices;  // three per triangle

  std::size_t triangle_count() const { return indices.size() / 3; }
  // The bounding box of the vertices that triangles use.
  Box3 bounds() const;
  // Throws std::invalid_argument with a one-line reason when the arrays do not fit together:
  // indices not a multiple of 3 or out of range, attribute arrays of the wrong length, non-finite
  // positions, no triangles.
  void validate() const;
};

}  // namespace lightfield
