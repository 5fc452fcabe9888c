#include "light_controls.hpp"

#include <algorithm>
#include <cmath>

namespace viewer {

render::SceneLight distant_light(double azimuth_deg, double elevation_deg, double intensity) {
  render::SceneLight l;
  l.type = render::SceneLight::Type::Distant;
  l.intensity = float(intensity);
  set_light_angles(l, azimuth_deg, elevation_deg);
  return l;
}

glm::dvec2 light_angles(const render::SceneLight& light) {
  const glm::dvec3 d = glm::length(light.direction) > 0.0 ? glm::normalize(-light.direction) : glm::dvec3(0, 1, 0);
  return {glm::degrees(std::atan2(d.x, d.z)), glm::degrees(std::asin(std::clamp(d.y, -1.0, 1.0)))};
}

void set_light_angles(render::SceneLight& light, double azimuth_deg, double elevation_deg) {
  const double az = glm::radians(azimuth_deg), el = glm::radians(std::clamp(elevation_deg, -90.0, 90.0));
  light.direction = -glm::dvec3(std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az));
}

std::vector<render::SceneLight> lights_for(const std::vector<render::SceneLight>& scene_lights,
                                           const std::vector<LightSpec>& specs) {
  if (specs.empty()) return scene_lights;
  std::vector<render::SceneLight> out;
  for (const render::SceneLight& l : scene_lights)
    if (l.type == render::SceneLight::Type::Ambient) out.push_back(l);
  for (const LightSpec& s : specs) out.push_back(distant_light(s.azimuth_deg, s.elevation_deg, s.intensity));
  return out;
}

render::SceneLight* first_distant(std::vector<render::SceneLight>& lights) {
  for (render::SceneLight& l : lights)
    if (l.type == render::SceneLight::Type::Distant) return &l;
  return nullptr;
}

}  // namespace viewer
