// The viewer's command line.
#pragma once

#include "light_controls.hpp"

#include <glm/glm.hpp>

#include <filesystem>
#include <optional>
#include <string>

namespace viewer {

struct Options {
  std::filesystem::path input;  // scene file, bake output folder, manifest.json, .gltf or .glb
  std::optional<std::filesystem::path> bake_dir;

  bool headless = false;
  int width = 1280;
  int height = 720;
  std::optional<glm::dvec3> camera;  // azimuth (deg), elevation (deg), distance
  std::optional<glm::dvec3> target;  // orbit centre; default: the manifest's, else the bounding box centre
  std::optional<double> fov_y_deg;
  std::filesystem::path out = "shot.png";  // headless output
  std::optional<std::string> mode;         // display mode for every object that has it
  bool error_overlay = false;
  std::optional<glm::vec4> background;  // linear RGBA, straight alpha
  std::vector<LightSpec> lights;        // --light: replace the scene's distant and point lights

  int samples = 0;  // 0: the renderer's default (4 on a GPU, 1 on a CPU device)
  int oit_layers = 8;
#ifdef NDEBUG
  bool validate = false;
#else
  bool validate = true;  // debug builds run under the validation layer
#endif
  std::string device;
  bool vsync = true;

  // Headless: frames rendered (the last is written; several give a frame-time median).
  // Window: stop after this many presented frames (0 = run until closed).
  int frames = 0;
  std::optional<std::filesystem::path> screenshot_path;
};

// Parses argv. On --help prints usage and returns nullopt with exit_code 0; on a bad command
// line prints one line to stderr and returns nullopt with exit_code 1.
std::optional<Options> parse_options(int argc, char** argv, int& exit_code);

}  // namespace viewer
