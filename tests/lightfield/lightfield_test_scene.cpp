#include "lightfield_test_scene.hpp"

#include "shaders/registry.hpp"
#include "surface/teapot.hpp"

namespace lightfield::test {

std::vector<shading::LightSpec> demo_lights() {
  std::vector<shading::LightSpec> l(3);
  l[0].type = shading::LightType::Ambient;
  l[0].intensity = 0.2;
  l[1].type = shading::LightType::Distant;
  l[1].intensity = 1.0;
  l[1].direction = shading::Vec3<double>(-0.4, -1.0, -0.6);
  l[2].type = shading::LightType::Point;
  l[2].intensity = 12.0;
  l[2].color = shading::Color<double>(1.0, 0.9, 0.8);
  l[2].position = shading::Vec3<double>(3.0, 4.0, 3.0);
  return l;
}

ShadingScene teapot_scene(const std::string& shader, int mesh_resolution, double footprint,
                          const nlohmann::json& params) {
  const surface::TriangleMesh mesh = surface::make_teapot()->tessellate(mesh_resolution);
  ShadingScene s = make_shading_scene(mesh, std::make_shared<shaders::Material>(shaders::make_material(shader, params)),
                                      demo_lights());
  s.ds = s.dt = footprint;
  return s;
}

ShadingScene square_scene(const std::string& shader, double footprint) {
  surface::TriangleMesh m;
  m.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  m.normals.assign(4, shading::Vec3<double>(0, 0, 1));
  m.texcoords = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
  m.indices = {0, 1, 2, 0, 2, 3};
  ShadingScene s =
      make_shading_scene(m, std::make_shared<shaders::Material>(shaders::make_material(shader)), demo_lights());
  s.ds = s.dt = footprint;
  return s;
}

}  // namespace lightfield::test
