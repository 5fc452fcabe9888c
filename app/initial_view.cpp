#include "initial_view.hpp"

#include "render/load_error.hpp"

#include <algorithm>
#include <cmath>

namespace viewer {

render::OrbitCamera initial_camera(const render::ViewScene& scene, const Options& options) {
  render::OrbitCamera cam;
  cam.target = options.target ? *options.target : scene.camera ? scene.camera->target : scene.bounds.centre();
  cam.fov_y_deg = options.fov_y_deg ? *options.fov_y_deg : scene.camera ? scene.camera->fov_y_deg : 45.0;
  if (options.camera) {
    cam.azimuth_deg = options.camera->x;
    cam.elevation_deg = options.camera->y;
    cam.distance = options.camera->z;
  } else if (scene.camera) {
    cam.look_from(scene.camera->eye);
  } else {
    // Frame the bounding sphere with a little margin, from the front-right and slightly above.
    const double radius = std::max(scene.bounds.radius(), 1e-3);
    cam.azimuth_deg = 30.0;
    cam.elevation_deg = 20.0;
    cam.distance = 1.1 * radius / std::sin(glm::radians(cam.fov_y_deg) * 0.5);
  }
  return cam;
}

std::vector<render::DisplayMode> modes_for(const render::Renderer& renderer, std::size_t objects,
                                           render::DisplayMode mode) {
  std::vector<render::DisplayMode> out;
  for (std::size_t i = 0; i < objects; ++i) {
    const auto available = renderer.object_modes(i);
    out.push_back(std::find(available.begin(), available.end(), mode) != available.end() ? mode : available.front());
  }
  return out;
}

render::FrameView initial_view(const render::ViewScene& scene, const render::Renderer& renderer,
                               const Options& options) {
  render::FrameView view;
  view.camera = initial_camera(scene, options);
  if (options.background) view.background = *options.background;
  view.error_overlay = options.error_overlay;
  view.lights = lights_for(scene.lights, options.lights);
  for (std::size_t i = 0; i < scene.objects.size(); ++i) view.modes.push_back(renderer.object_modes(i).front());
  if (options.mode) {
    const auto mode = render::parse_display_mode(*options.mode);
    if (!mode)
      throw render::LoadError("--mode: unknown display mode '" + *options.mode +
                              "' (texture, gltf, svbrdf, lightfield)");
    view.modes = modes_for(renderer, scene.objects.size(), *mode);
  }
  return view;
}

}  // namespace viewer
