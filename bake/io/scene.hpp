#pragma once
// Scene files (assets/scenes/*.json): what to bake and under which lights and camera.
//
// {
//   "format": "shadebake-scene", "version": 1, "name": "demo",
//   "camera": {"eye": [x,y,z], "target": [x,y,z], "up": [0,1,0], "fov_y_deg": 45,
//              "distance": [closest, farthest], "viewport": [1280, 720]},   // last two optional
//   "lights": [ {"type": "ambient", "color": [1,1,1], "intensity": 0.2},
//               {"type": "distant", "color": [1,1,1], "intensity": 1, "direction": [dx,dy,dz]},
//               {"type": "point", "color": [1,1,1], "intensity": 10, "position": [x,y,z]} ],
//   "bake": {"resolution": 512 | [w,h], "tolerance": 0.004 | [r,g,b,a], "arith": "aa"|"ia"|"ps",
//            "spp": 16, "subtexel": 0, "dilate": 4},                      // all optional
//   "models": [ {"name": "teapot",
//                "surface": "teapot"  |  "gltf": "../models/x.gltf",      // exactly one
//                "transform": {"translate": [..], "rotate": [deg, ax, ay, az] | [[..], ..],
//                              "scale": s | [sx,sy,sz]}  |  {"matrix": [16 numbers, column-major]},
//                "material": {"name": "blue_marble", "shader": "marble",
//                             "params": {"txtscale": 2, "specularcolor": [1,1,1], "Cs": [1,1,1], "Os": 1},
//                             "shader_transform": {same as transform}},
//                "bake": {same keys as the scene's bake, overriding it for this model}} ] }
//
// The transform maps object space to world space (T * R * S: scale first; several rotations apply
// in the order listed). shader_transform maps object space to shader space. Paths are relative to
// the scene file. Keys starting with '_' are comments; any other unknown key is an error (a typo
// must not be ignored silently). Shader names, parameters (each a number or an array of numbers;
// Cs and Os are parameters too) and builtin surface names are checked against the registries by
// the bake command, not here.
#include <array>
#include <cstdint>
#include <filesystem>
#include <glm/mat4x4.hpp>
#include <optional>
#include <string>
#include <vector>

#include "io/json_io.hpp"

namespace io {

enum class LightType { Ambient, Distant, Point };

struct Light {
  LightType type = LightType::Ambient;
  std::array<double, 3> color{1, 1, 1};
  double intensity = 1.0;
  std::array<double, 3> direction{0, 0, -1};  // distant: the direction the light travels
  std::array<double, 3> position{0, 0, 0};    // point
};

struct Camera {
  std::array<double, 3> eye{0, 0, 5};
  std::array<double, 3> target{0, 0, 0};
  std::array<double, 3> up{0, 1, 0};
  double fov_y_deg = 45.0;
  std::optional<std::array<double, 2>> distance;  // closest and farthest eye distance
  std::optional<std::array<std::int64_t, 2>> viewport;
};

// Bake settings; unset fields fall back to the scene's, then to the command line's defaults.
struct BakeSettings {
  std::optional<std::array<std::int64_t, 2>> resolution;
  std::optional<std::array<double, 4>> tolerance;
  std::optional<std::string> arith;
  std::optional<std::int64_t> spp;
  std::optional<std::int64_t> subtexel;
  std::optional<std::int64_t> texel_budget;  // area samples one texel's refinement may take
  std::optional<std::int64_t> dilate;

  // Fields set here win over `base`.
  BakeSettings over(const BakeSettings& base) const;
};

// What the scene file says of a material; shaders::Material is the shader bound to it.
struct MaterialSpec {
  std::string name;  // defaults to the shader's name
  std::string shader;
  Json params = Json::object();  // name -> number or array of numbers (comments removed)
  glm::dmat4 shader_from_object{1.0};
  std::string where;  // "models[i].material", for messages
};

struct Model {
  std::string name;
  std::string surface;         // builtin parametric surface, or empty
  std::filesystem::path gltf;  // glTF file (absolute), or empty
  glm::dmat4 world_from_object{1.0};
  MaterialSpec material;
  BakeSettings bake;
  std::string where;  // "models[i]"
};

struct Scene {
  std::filesystem::path file;  // where it was read from (empty when built in memory)
  std::string name;
  Camera camera;
  std::vector<Light> lights;
  BakeSettings bake;
  std::vector<Model> models;
};

// Reads and validates a scene file; throws InputError with a one-line message.
Scene read_scene(const std::filesystem::path& path);
// Same from an already parsed document (`file` names it in messages and anchors relative paths).
Scene parse_scene(const Json& document, const std::filesystem::path& file);

// Names used as folder names: letters, digits, '_', '-', '.', not starting with '.'.
bool is_safe_name(const std::string& name);

// The lights and camera used when a single object is baked from the command line.
std::vector<Light> default_lights();
Camera default_camera();

const char* light_type_name(LightType t);

// Parses a transform object (exposed for tests).
glm::dmat4 parse_transform(const JsonNode& node);

}  // namespace io
