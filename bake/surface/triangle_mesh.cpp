#include "surface/triangle_mesh.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace surface {

void TriangleMesh::validate() const {
  if (indices.empty()) throw std::invalid_argument("mesh has no triangles");
  if (indices.size() % 3 != 0)
    throw std::invalid_argument("mesh index count " + std::to_string(indices.size()) + " is not a multiple of 3");
  if (!normals.empty() && normals.size() != positions.size())
    throw std::invalid_argument("mesh has " + std::to_string(normals.size()) + " normals for " +
                                std::to_string(positions.size()) + " positions");
  if (!texcoords.empty() && texcoords.size() != positions.size())
    throw std::invalid_argument("mesh has " + std::to_string(texcoords.size()) + " texcoords for " +
                                std::to_string(positions.size()) + " positions");
  for (std::uint32_t index : indices) {
    if (index >= positions.size())
      throw std::invalid_argument("mesh index " + std::to_string(index) + " out of range (" +
                                  std::to_string(positions.size()) + " vertices)");
  }
  for (const shading::Vec3<double>& p : positions) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw std::invalid_argument("mesh has a non-finite vertex position");
  }
}

}  // namespace surface
