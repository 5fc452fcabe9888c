#pragma once
// Ray casting against a triangle mesh: a bounding volume hierarchy (binned SAH build) and the
// watertight ray-triangle test of Woop, Benthin and Wald (JCGT 2013), both in double precision.
// The brute-force loop uses the same triangle test and the same tie rule, so the two return
// identical hits; the tests rely on that.
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "lightfield/slab_geometry.hpp"
#include "lightfield/triangle_mesh.hpp"

namespace lightfield {

// A ray's hit on one triangle: distance along the ray and the weights of the triangle's vertices.
struct TriangleHit {
  double t = 0;
  glm::dvec3 barycentric{0.0};  // weights of vertices 0, 1, 2; they sum to 1
};

// Watertight test: rays through a shared edge or vertex hit at least one of the triangles there.
// Both sides of the triangle count. Hits need 0 < t <= t_max; degenerate triangles are never hit.
std::optional<TriangleHit> intersect_triangle(const Ray& ray, const glm::dvec3& p0, const glm::dvec3& p1,
                                              const glm::dvec3& p2, double t_max);

// What a ray sees on the mesh: the nearest hit and the vertex attributes interpolated there.
struct SurfaceHit {
  std::uint32_t triangle = 0;
  double t = 0;                      // hit = ray.origin + t * ray.direction
  glm::dvec3 barycentric{0.0};       // weights of the triangle's vertices 0, 1, 2
  glm::dvec3 position{0.0};          // interpolated from the vertices (lies on the triangle)
  glm::dvec3 normal{0.0};            // interpolated vertex normal, unit (geometric if the mesh has none)
  glm::dvec3 geometric_normal{0.0};  // unit, cross(p1 - p0, p2 - p0) normalised
  glm::dvec2 texcoord{0.0};          // interpolated TEXCOORD_0; (0, 0) if the mesh has none
};

// The attributes of `mesh` at a triangle hit.
SurfaceHit make_surface_hit(const TriangleMesh& mesh, std::uint32_t triangle, const TriangleHit& hit);

// Nearest hit by testing every triangle (the reference the BVH is tested against). Equal distances
// go to the lower triangle index. Empty on a miss.
std::optional<SurfaceHit> intersect_brute_force(const TriangleMesh& mesh, const Ray& ray,
                                                double t_max = std::numeric_limits<double>::infinity());

class Bvh {
 public:
  // Validates the mesh (TriangleMesh::validate) and builds the hierarchy.
  explicit Bvh(TriangleMesh mesh);

  // Nearest hit with 0 < t <= t_max; equal distances go to the lower triangle index. Empty on a
  // miss (a missed ray is transparent in a light-field slab). Thread-safe.
  std::optional<SurfaceHit> intersect(const Ray& ray, double t_max = std::numeric_limits<double>::infinity()) const;

  const TriangleMesh& mesh() const { return mesh_; }
  std::size_t node_count() const { return nodes_.size(); }
  int depth() const { return depth_; }

 private:
  struct Node {
    glm::dvec3 min{0.0}, max{0.0};
    std::uint32_t offset = 0;  // leaf: first entry in order_; interior: index of the second child
    std::uint32_t count = 0;   // triangles in a leaf; 0 for an interior node (first child follows it)
    int axis = 0;              // split axis of an interior node
  };
  struct Triangle {
    glm::dvec3 p0, p1, p2;
    std::uint32_t index;
  };
  std::uint32_t build(std::vector<std::uint32_t>& tris, std::size_t begin, std::size_t end,
                      const std::vector<glm::dvec3>& centroids, int depth);

  TriangleMesh mesh_;
  std::vector<Node> nodes_;
  std::vector<Triangle> triangles_;  // in leaf order
  int depth_ = 0;
};

}  // namespace lightfield
