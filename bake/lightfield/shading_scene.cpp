#include "lightfield/shading_scene.hpp"

#include <cmath>
#include <stdexcept>

#include "shaders/evaluate.hpp"

namespace lightfield {

ShadingScene make_shading_scene(const surface::TriangleMesh& mesh, std::shared_ptr<const shaders::Material> material,
                                std::vector<shading::LightSpec> lights) {
  if (!material) throw std::invalid_argument("light field: no material");
  ShadingScene scene;
  scene.material = std::move(material);
  scene.lights = std::move(lights);
  auto surf = std::make_shared<surface::MeshSurface>(mesh);
  if (surf->piece_count() == 0)
    throw std::invalid_argument("light field: the mesh has no triangle with a non-degenerate texture image");
  scene.piece_of_triangle.assign(mesh.triangle_count(), -1);
  for (std::size_t p = 0; p < surf->piece_count(); ++p)
    scene.piece_of_triangle[surf->piece(surface::PieceId(p)).source_triangle] = std::int32_t(p);
  scene.surface = std::move(surf);

  scene.mesh = mesh;
  scene.mesh.validate();
  return scene;
}

std::optional<ShadingPoint> shading_point(const ShadingScene& scene, const SurfaceHit& hit,
                                          const glm::dvec3& incident) {
  if (hit.triangle >= scene.piece_of_triangle.size()) return std::nullopt;
  const std::int32_t piece = scene.piece_of_triangle[hit.triangle];
  if (piece < 0) return std::nullopt;
  ShadingPoint p;
  p.piece = surface::PieceId(piece);
  p.s = hit.texcoord.x;
  p.t = hit.texcoord.y;
  p.view = -incident / std::sqrt(incident.x * incident.x + incident.y * incident.y + incident.z * incident.z);
  // faceforward(N, I, Ng) keeps N where dot(I, Ng) <= 0, with I = -view (shaders/evaluate.hpp).
  const shading::Vec3<double> I(-p.view.x, -p.view.y, -p.view.z);
  p.front = !(shading::dot(I, scene.surface->piece(p.piece).Ng) > 0.0);
  return p;
}

Radiance shade_point(const ShadingScene& scene, const ShadingPoint& point) {
  thread_local std::vector<shading::Light<double>> lights;
  lights = shading::make_lights<double>(scene.lights);
  const shading::Vec3<double> view(point.view.x, point.view.y, point.view.z);
  shaders::ShadeInput<double> in{point.s, point.t, scene.ds, scene.dt};
  in.view = &view;
  const shading::Shaded<double> r = shaders::evaluate<double>(
      *scene.material, *scene.surface, point.piece, std::span<const shading::Light<double>>(lights), scene.eye, in);
  return Radiance{glm::dvec4(r.Ci.r, r.Ci.g, r.Ci.b, r.Oi), 0.0};
}

RadianceSource point_shading_source(const ShadingScene& scene) {
  return [&scene](const SurfaceHit& hit, const glm::dvec3& incident) -> Radiance {
    const std::optional<ShadingPoint> p = shading_point(scene, hit, incident);
    if (!p) return {};
    return shade_point(scene, *p);
  };
}

}  // namespace lightfield
