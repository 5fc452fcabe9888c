#include "lightfield/triangle_mesh.hpp"

#include <limits>

#include <glm/common.hpp>

namespace lightfield {

Box3 bounds(const TriangleMesh& mesh) {
  Box3 box{glm::dvec3(std::numeric_limits<double>::infinity()), glm::dvec3(-std::numeric_limits<double>::infinity())};
  for (std::uint32_t index : mesh.indices) {
    const glm::dvec3 p = to_glm(mesh.positions.at(index));
    box.min = glm::min(box.min, p);
    box.max = glm::max(box.max, p);
  }
  return box;
}

}  // namespace lightfield
