// The viewer's lights for lit display modes (svbrdf): distant lights by azimuth and elevation, in
// the camera's convention (azimuth about +Y from +Z towards +X, elevation above the XZ plane), of
// the direction *towards* the light; the manifest stores where the light travels (the opposite).
#pragma once

#include "render/svbrdf_scene.hpp"

#include <glm/glm.hpp>

#include <vector>

namespace viewer {

struct LightSpec {  // --light AZ,EL[,INTENSITY]
  double azimuth_deg = 0.0, elevation_deg = 0.0, intensity = 1.0;
};

render::SceneLight distant_light(double azimuth_deg, double elevation_deg, double intensity);

// Azimuth and elevation (degrees) of the direction towards a distant light.
glm::dvec2 light_angles(const render::SceneLight& light);
void set_light_angles(render::SceneLight& light, double azimuth_deg, double elevation_deg);

// The scene's lights with its distant and point lights replaced by `specs` (when any are given);
// ambient lights are kept.
std::vector<render::SceneLight> lights_for(const std::vector<render::SceneLight>& scene_lights,
                                           const std::vector<LightSpec>& specs);

// The first distant light (the one mouse and keys move), or nullptr.
render::SceneLight* first_distant(std::vector<render::SceneLight>& lights);

}  // namespace viewer
