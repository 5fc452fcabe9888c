#pragma once
// One object of a scene made ready to bake: its surface in world space, its material from the
// shader registry, the lights and the eye. Everything the scene file names is checked here, before
// any output is touched.
#include <memory>
#include <string>
#include <vector>

#include "io/scene.hpp"
#include "shaders/material.hpp"
#include "shading/light.hpp"
#include "surface/texture_surface.hpp"

namespace bake {

struct BakeObject {
  std::string name;
  std::string model;                                       // builtin surface name, or the glTF path
  std::shared_ptr<const surface::TextureSurface> surface;  // world space
  bool is_mesh = false;
  std::vector<std::string> model_notes;  // how the glTF was read (a skinned mesh in its bind pose)
  std::string material_name;
  std::shared_ptr<const shaders::Material> material;
  std::vector<shading::LightSpec> lights;
  shading::Vec3<double> eye;
};

// The builtin parametric surfaces by name: teapot, sphere, plane, cylinder, torus.
std::vector<std::string> builtin_surface_names();
// nullptr when unknown.
std::shared_ptr<const surface::TextureSurface> make_builtin_surface(const std::string& name);

// Throws io::InputError ("<scene file>: models[i].material: ...") for unknown shaders, bad
// parameters, unknown surfaces or unreadable glTF files.
BakeObject make_bake_object(const io::Scene& scene, const io::Model& model);

std::vector<shading::LightSpec> to_light_specs(const std::vector<io::Light>& lights);

}  // namespace bake
