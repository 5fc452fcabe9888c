#pragma once
// Shaded scenes for the light-field tests: the Utah teapot (tessellated) or a square, a material
// from the shader registry, and the demo scene's three lights.
#include <string>

#include "lightfield/shading_scene.hpp"

namespace lightfield::test {

// The demo scene's lights: ambient 0.2, a distant light along (-0.4, -1, -0.6), a point light at
// (3, 4, 3) of intensity 12.
std::vector<shading::LightSpec> demo_lights();

// The teapot (scale 1, base at y = 0) tessellated with `mesh_resolution` quads per patch side.
ShadingScene teapot_scene(const std::string& shader, int mesh_resolution, double footprint,
                          const nlohmann::json& params = nlohmann::json::object());

// The square [-1, 1]^2 in the plane z = 0, facing +z, texture coordinates over [0, 1]^2.
ShadingScene square_scene(const std::string& shader, double footprint);

}  // namespace lightfield::test
