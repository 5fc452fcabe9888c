#pragma once
// A triangle mesh with texture coordinates, in world space: what tessellation produces, what glTF
// reading and writing exchange, and what the light-field ray caster intersects. Double precision,
// so that every consumer sees the same vertices without rounding.
#include <array>
#include <cstdint>
#include <vector>

#include "shading/vec.hpp"

namespace surface {

struct TriangleMesh {
  std::vector<shading::Vec3<double>> positions;
  std::vector<shading::Vec3<double>> normals;    // one per position (unit); empty: the face normal
  std::vector<std::array<double, 2>> texcoords;  // one per position (TEXCOORD_0); empty: (0, 0)
  std::vector<std::uint32_t> indices;            // three per triangle, counter-clockwise = front

  std::size_t triangle_count() const { return indices.size() / 3; }
  // Throws std::invalid_argument with a one-line reason when the arrays do not fit together:
  // no triangles, indices not a multiple of 3 or out of range, attribute arrays of the wrong
  // length, non-finite positions.
  void validate() const;
};

}  // namespace surface
