#pragma once
// What a light field shows: a triangle mesh with texture coordinates, a material and lights. The
// same triangles serve two purposes:
//  - ray casting (lightfield::TriangleMesh, through the BVH): which surface point a slab sample's
//    ray sees;
//  - shading (surface::MeshSurface): one piece per triangle with a non-degenerate UV image, with
//    position and normal affine in (s, t), so the shaders run over it with any number type.
// A parametric surface (the teapot) is tessellated first: the light field is the radiance of the
// mesh the viewer draws as its proxy (model.gltf), shaded with the exact vertex normals of the
// surface. On a flat triangle the geometric normal is a constant, which the acquisition relies on
// (acquisition.hpp).
//
// The radiance function every product here samples:
//   f(piece, s, t, v) = the material's (Ci, Oi) at texture coordinates (s, t) of the piece, seen
//   from the unit direction v (surface -> eye; shaders::ShadeInput::view), footprint (ds, dt).
// The hierarchical acquisition bounds it over regions; brute force and the tests' CPU references
// evaluate it at points (shade_point).
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <glm/vec3.hpp>

#include "lightfield/bvh.hpp"
#include "lightfield/resample.hpp"
#include "lightfield/triangle_mesh.hpp"
#include "shaders/material.hpp"
#include "shading/light.hpp"
#include "surface/mesh_surface.hpp"

namespace lightfield {

struct ShadingScene {
  std::shared_ptr<const surface::MeshSurface> surface;
  TriangleMesh mesh;                            // the same triangles, for the BVH
  std::vector<std::int32_t> piece_of_triangle;  // -1: no piece (degenerate texture coordinates)
  std::shared_ptr<const shaders::Material> material;
  std::vector<shading::LightSpec> lights;
  shading::Vec3<double> eye{0.0, 0.0, 0.0};  // the shaders' E (unused when a view is given)
  double ds = 1.0 / 128, dt = 1.0 / 128;     // footprint in texture space (the acquisition's cell)
};

// Builds the surface and the ray-casting mesh from one triangle mesh (world space, with normals
// and texture coordinates). Throws std::invalid_argument when no triangle can be shaded.
ShadingScene make_shading_scene(const surface::TriangleMesh& mesh, std::shared_ptr<const shaders::Material> material,
                                std::vector<shading::LightSpec> lights);

// Where a ray meets the shaded surface, in the radiance function's terms.
struct ShadingPoint {
  surface::PieceId piece = 0;
  double s = 0, t = 0;
  glm::dvec3 view{0.0};  // unit, surface -> eye
  // Which side of the piece the eye is on, decided exactly as the shaders' faceforward decides
  // it: front when dot(-view, Ng) <= 0 (Ng the piece's face normal).
  bool front = true;
};

// Empty when the hit triangle has no piece.
std::optional<ShadingPoint> shading_point(const ShadingScene& scene, const SurfaceHit& hit, const glm::dvec3& incident);

// The shader at a point (double precision): premultiplied RGBA, bound 0.
Radiance shade_point(const ShadingScene& scene, const ShadingPoint& point);

// A radiance source (resample.hpp) that shades every hit directly: brute force. Counts nothing
// itself (the resampler counts source evaluations).
RadianceSource point_shading_source(const ShadingScene& scene);

}  // namespace lightfield
