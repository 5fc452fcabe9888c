#include "scene/bake_object.hpp"

#include <glm/gtc/matrix_inverse.hpp>
#include <stdexcept>

#include "shaders/registry.hpp"
#include "surface/gltf_io.hpp"
#include "surface/mesh_surface.hpp"
#include "surface/parametric_surface.hpp"
#include "surface/teapot.hpp"
#include "scene/world_surface.hpp"

namespace bake {

std::vector<std::string> builtin_surface_names() { return {"teapot", "sphere", "plane", "cylinder", "torus"}; }

std::shared_ptr<const surface::TextureSurface> make_builtin_surface(const std::string& name) {
  if (name == "teapot") return surface::make_teapot();
  if (name == "sphere") return surface::make_sphere_surface();
  if (name == "plane") return surface::make_plane_surface();
  if (name == "cylinder") return surface::make_cylinder_surface();
  if (name == "torus") return surface::make_torus_surface();
  return nullptr;
}

std::vector<shading::LightSpec> to_light_specs(const std::vector<io::Light>& lights) {
  std::vector<shading::LightSpec> out;
  for (const io::Light& l : lights) {
    shading::LightSpec s;
    s.type = l.type == io::LightType::Ambient   ? shading::LightType::Ambient
             : l.type == io::LightType::Distant ? shading::LightType::Distant
                                                : shading::LightType::Point;
    s.color = shading::Color<double>(l.color[0], l.color[1], l.color[2]);
    s.intensity = l.intensity;
    s.direction = shading::Vec3<double>(l.direction[0], l.direction[1], l.direction[2]);
    s.position = shading::Vec3<double>(l.position[0], l.position[1], l.position[2]);
    out.push_back(s);
  }
  return out;
}

BakeObject make_bake_object(const io::Scene& scene, const io::Model& model) {
  const std::string file = scene.file.empty() ? std::string("command line") : scene.file.string();
  auto fail = [&](const std::string& where, const std::string& what) -> void {
    throw io::InputError(file + ": " + where + ": " + what);
  };
  BakeObject o;
  o.name = model.name;
  std::shared_ptr<const surface::TextureSurface> object_surface;
  if (!model.surface.empty()) {
    o.model = model.surface;
    object_surface = make_builtin_surface(model.surface);
    if (!object_surface) {
      std::string list;
      for (const auto& n : builtin_surface_names()) list += (list.empty() ? "" : ", ") + n;
      fail(model.where + ".surface", "unknown builtin surface \"" + model.surface + "\" (known: " + list + ")");
    }
  } else {
    o.model = model.gltf.string();
    o.is_mesh = true;
    try {
      object_surface =
          std::make_shared<surface::MeshSurface>(surface::load_gltf_mesh(model.gltf.string(), nullptr, &o.model_notes));
    } catch (const std::exception& e) {
      fail(model.where + ".gltf", e.what());
    }
    if (object_surface->piece_count() == 0)
      fail(model.where + ".gltf", "no triangle with a non-degenerate TEXCOORD_0 image");
  }
  o.surface = std::make_shared<WorldSurface>(object_surface, model.world_from_object);
  // Shader space follows the object: shader_from_world = shader_from_object * object_from_world.
  const glm::dmat4 shader_from_world = model.material.shader_from_object * glm::inverse(model.world_from_object);
  try {
    o.material = std::make_shared<shaders::Material>(
        shaders::make_material(model.material.shader, model.material.params, to_shading_transform(shader_from_world)));
  } catch (const std::exception& e) {
    fail(model.material.where, e.what());
  }
  o.material_name = model.material.name;
  o.lights = to_light_specs(scene.lights);
  o.eye = shading::Vec3<double>(scene.camera.eye[0], scene.camera.eye[1], scene.camera.eye[2]);
  return o;
}

}  // namespace bake
