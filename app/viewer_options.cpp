#include "viewer_options.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <sstream>
#include <vector>

namespace viewer {
namespace {

// "a,b,c[,d]" into exactly n numbers.
bool parse_numbers(const std::string& text, std::size_t n, std::vector<double>& out) {
  out.clear();
  std::stringstream s(text);
  std::string item;
  while (std::getline(s, item, ',')) {
    try {
      std::size_t used = 0;
      out.push_back(std::stod(item, &used));
      if (used != item.size()) return false;
    } catch (...) {
      return false;
    }
  }
  return out.size() == n;
}

}  // namespace

std::optional<Options> parse_options(int argc, char** argv, int& exit_code) {
  Options o;
  CLI::App app{"shadebake viewer: shows baked shaders (or any glTF model) with Vulkan"};
  std::string input, bake_dir, camera, target, mode, background, out, screenshot;
  std::vector<std::string> light_args;
  double fov = 0.0;
  bool no_validate = false, validate = false, no_vsync = false;
  app.add_option("input", input, "scene file (.json), bake output folder, manifest.json, or .gltf/.glb")->required();
  app.add_option("--bake-dir", bake_dir, "where a scene file's bake output is (DIR or DIR/<scene name>)");
  app.add_flag("--headless", o.headless, "render without a window and write --out");
  app.add_option("--width", o.width, "image or window width")->check(CLI::Range(1, 16384));
  app.add_option("--height", o.height, "image or window height")->check(CLI::Range(1, 16384));
  app.add_option("--camera", camera, "AZIMUTH,ELEVATION,DISTANCE (degrees, degrees, world units)");
  app.add_option("--target", target, "X,Y,Z orbit centre (default: the scene's)");
  app.add_option("--fov", fov, "vertical field of view in degrees (default 45)")->check(CLI::Range(1.0, 170.0));
  app.add_option("--out", out, "headless output PNG (default shot.png)");
  app.add_option("--mode", mode, "display mode for every object that has it: texture, gltf, svbrdf, lightfield");
  app.add_option("--light", light_args,
                 "AZIMUTH,ELEVATION[,INTENSITY]: a distant light from that direction (degrees, the camera's "
                 "convention; repeatable); replaces the scene's distant and point lights in lit modes (svbrdf)")
      ->allow_extra_args(false);
  app.add_flag("--overlay", o.error_overlay, "show the baked error map as a heat map");
  app.add_option("--background", background, "R,G,B,A linear background (straight alpha)");
  app.add_option(
         "--samples", o.samples,
         "multisampling (1 = off; clamped to the device; default 4 on a GPU, 1 on a CPU device such as lavapipe)")
      ->check(CLI::Range(1, 64));
  app.add_option("--oit-layers", o.oit_layers, "translucent fragments kept per pixel")->check(CLI::Range(1, 16));
  app.add_flag("--validate", validate, "Khronos validation layer on; any message makes the exit status 3");
  app.add_flag("--no-validate", no_validate, "validation layer off (debug builds default to on)");
  app.add_option("--device", o.device, "use the first Vulkan device whose name contains this");
  app.add_flag("--no-vsync", no_vsync, "present without waiting for vertical blank (mailbox/immediate)");
  app.add_option("--frames", o.frames, "headless: frames to render; window: exit after N presented frames")
      ->check(CLI::Range(0, 1000000));
  app.add_option("--screenshot-path", screenshot, "where the screenshot key saves (default screenshot-N.png)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    exit_code = app.exit(e);
    return std::nullopt;
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "viewer: %s (see --help)\n", e.what());
    exit_code = 2;  // bad command line, as bake's status 2
    return std::nullopt;
  }
  auto bad = [&](const std::string& what) {
    std::fprintf(stderr, "viewer: %s (see --help)\n", what.c_str());
    exit_code = 2;  // bad command line, as bake's status 2
    return std::nullopt;
  };
  o.input = input;
  if (!bake_dir.empty()) o.bake_dir = bake_dir;
  std::vector<double> v;
  if (!camera.empty()) {
    if (!parse_numbers(camera, 3, v)) return bad("--camera wants AZIMUTH,ELEVATION,DISTANCE, got '" + camera + "'");
    if (!(v[2] > 0.0)) return bad("--camera distance must be positive");
    if (v[1] < -90.0 || v[1] > 90.0) return bad("--camera elevation must be within [-90, 90] degrees");
    o.camera = glm::dvec3(v[0], v[1], v[2]);
  }
  if (!target.empty()) {
    if (!parse_numbers(target, 3, v)) return bad("--target wants X,Y,Z, got '" + target + "'");
    o.target = glm::dvec3(v[0], v[1], v[2]);
  }
  if (!background.empty()) {
    if (!parse_numbers(background, 4, v)) return bad("--background wants R,G,B,A, got '" + background + "'");
    o.background = glm::vec4(float(v[0]), float(v[1]), float(v[2]), float(v[3]));
  }
  for (const std::string& l : light_args) {
    if (!parse_numbers(l, 2, v) && !parse_numbers(l, 3, v))
      return bad("--light wants AZIMUTH,ELEVATION[,INTENSITY], got '" + l + "'");
    if (v[1] < -90.0 || v[1] > 90.0) return bad("--light elevation must be within [-90, 90] degrees");
    if (v.size() == 3 && !(v[2] >= 0.0)) return bad("--light intensity must not be negative");
    o.lights.push_back({v[0], v[1], v.size() == 3 ? v[2] : 1.0});
  }
  if (fov > 0.0) o.fov_y_deg = fov;
  if (!mode.empty()) o.mode = mode;
  // An image goes into a folder that exists: say so now, not after rendering.
  for (const auto& [option, path] : {std::pair{"--out", out}, std::pair{"--screenshot-path", screenshot}}) {
    const std::filesystem::path folder = std::filesystem::path(path).parent_path();
    if (!path.empty() && !folder.empty() && !std::filesystem::is_directory(folder))
      return bad(std::string(option) + " " + path + ": the folder " + folder.string() + " does not exist");
  }
  if (!out.empty()) o.out = out;
  if (!screenshot.empty()) o.screenshot_path = screenshot;
  if (validate) o.validate = true;
  if (no_validate) o.validate = false;
  if (no_vsync) o.vsync = false;
  return o;
}

}  // namespace viewer
